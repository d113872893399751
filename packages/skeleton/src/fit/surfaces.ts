// The surfaces a fit reads from a document: every primitive of every mesh instance in its rest pose, in
// world space. A rigid mesh is placed by its node's rest world matrix; a skinned mesh's positions already
// are where its skin binds them (glTF ignores a skinned mesh's node transform).
import type { RigDocument } from '../document';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import type { FitSurface } from './voxels';

export function fitSurfaces(doc: RigDocument): FitSurface[] {
  const world = restWorldMatrices(doc.skeleton);
  const out: FitSurface[] = [];
  for (const instance of doc.instances) {
    const mesh = doc.meshes[instance.mesh];
    if (!mesh) continue;
    const b = instance.skin >= 0 ? -1 : boneIndex(doc.skeleton, instance.node);
    const m = b >= 0 ? world.subarray(16 * b, 16 * b + 16) : null;
    for (const primitive of mesh.primitives) {
      if (primitive.vertexCount < 3) continue;
      let positions: ArrayLike<number> = primitive.positions;
      if (m) {
        const placed = new Float32Array(primitive.positions.length);
        for (let v = 0; v < placed.length; v += 3) {
          const x = primitive.positions[v],
            y = primitive.positions[v + 1],
            z = primitive.positions[v + 2];
          for (let c = 0; c < 3; c++) placed[v + c] = m[c] * x + m[4 + c] * y + m[8 + c] * z + m[12 + c];
        }
        positions = placed;
      }
      out.push({ positions, indices: primitive.indices });
    }
  }
  return out;
}
