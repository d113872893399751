// Skin matrices to dual quaternions for the shader, on the CPU once per joint per frame.
// Why on the CPU: there are far fewer joints than vertices, so converting J matrices here is cheaper than
// converting 4–8 matrices per vertex in the shader, and the shader stays a plain blend. The conversion is
// @bonework/skeleton's writeDualQuaternion, the one its CPU skinDualQuaternion uses, so GPU and CPU agree.
import { writeDualQuaternion } from '@bonework/skeleton';

/** Floats per joint: real part, dual part, then the 3 columns of the stretch, each padded to a texel. */
export const DUAL_QUATERNION_FLOATS = 20;

/**
 * Writes DUAL_QUATERNION_FLOATS per joint into `out`: the rotation quaternion r (x, y, z, w), the dual part
 * ½·(t, 0)·r, and the stretch S = Rᵀ·A (A the matrix's linear part) as three xyz0 columns. The shader blends
 * S linearly and applies it first, then the blended rigid part (Kavan et al.), scale included.
 */
export function matricesToDualQuaternions(matrices: Float32Array, count: number, out: Float32Array): void {
  for (let j = 0; j < count; j++) writeDualQuaternion(matrices, 16 * j, out, DUAL_QUATERNION_FLOATS * j, 4);
}
