// Joint textures of the onion-skin ghosts: one per ghost and skinned instance, filled from the ghost's own skin
// matrices, so each ghost is drawn by the same skinning shader as the model itself (no second skinning path).
// A texture is uploaded only when its ghost's version (or the skinning method) changes.
import type { GhostView } from '../types';
import { DUAL_QUATERNION_FLOATS, matricesToDualQuaternions } from './dualQuaternion';
import type { InstanceGpu } from './documentGpu';
import { AFFINE_TEXELS, matricesToAffine, SkinTexture } from './skinTexture';

interface Slot {
  /** The document's instances the textures were made for. */
  instances: readonly InstanceGpu[];
  textures: (SkinTexture | null)[];
  dqScratch: Float32Array[];
  affineScratch: Float32Array[];
  version: number;
  /** Dual quaternions uploaded, per instance (the view's skinning method). */
  dq: boolean[];
}

export class GhostGpu {
  private slots: Slot[] = [];
  /** How many joint uploads were made, for tests: a still playhead must add none. */
  uploads = 0;

  constructor(private readonly gl: WebGL2RenderingContext) {}

  /**
   * The joint texture of each instance of ghost `g` (null for a rigid instance), uploaded when needed. `dq[i]`:
   * instance i is drawn with dual quaternions.
   */
  prepare(
    g: number,
    ghost: GhostView,
    instances: readonly InstanceGpu[],
    dq: readonly boolean[],
  ): readonly (SkinTexture | null)[] {
    let slot = this.slots[g];
    if (!slot || slot.instances !== instances) {
      if (slot) disposeSlot(slot);
      slot = this.slots[g] = {
        instances,
        // Made on the first upload, with the layout of the skinning method (3 or 5 texels per joint).
        textures: instances.map(() => null),
        dqScratch: instances.map((inst) => new Float32Array(DUAL_QUATERNION_FLOATS * inst.jointCount)),
        affineScratch: instances.map((inst) => new Float32Array(4 * AFFINE_TEXELS * inst.jointCount)),
        version: Number.NaN,
        dq: [],
      };
    }
    const changed = slot.version !== ghost.version || dq.some((d, i) => d !== slot.dq[i]);
    if (changed) {
      slot.version = ghost.version;
      slot.dq = [...dq];
      instances.forEach((inst, i) => {
        const matrices = ghost.skinMatrices[i];
        if (inst.jointCount === 0 || !matrices || matrices.length < 16 * inst.jointCount) return;
        const texels = dq[i] ? DUAL_QUATERNION_FLOATS / 4 : AFFINE_TEXELS;
        let texture = slot.textures[i];
        if (texture?.texelsPerJoint !== texels) {
          texture?.dispose();
          texture = slot.textures[i] = new SkinTexture(this.gl, inst.jointCount, texels);
        }
        if (dq[i]) {
          matricesToDualQuaternions(matrices, inst.jointCount, slot.dqScratch[i]);
          texture.upload(slot.dqScratch[i]);
        } else {
          matricesToAffine(matrices, inst.jointCount, slot.affineScratch[i]);
          texture.upload(slot.affineScratch[i]);
        }
        this.uploads++;
      });
    }
    return slot.textures;
  }

  /** Frees the slots past `count` ghosts (fewer ghosts asked for). */
  trim(count: number): void {
    for (const slot of this.slots.splice(count)) disposeSlot(slot);
  }

  dispose(): void {
    this.trim(0);
  }
}

function disposeSlot(slot: Slot): void {
  for (const texture of slot.textures) texture?.dispose();
}
