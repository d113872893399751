// World-space bounds of a document, for framing the camera.
import { restWorldMatrices, type RigDocument } from '@bonework/skeleton';
import type { RigRuntimeLike } from './types';

export interface Bounds {
  readonly min: Float64Array;
  readonly max: Float64Array;
}

function emptyBounds(): Bounds {
  return {
    min: new Float64Array([Infinity, Infinity, Infinity]),
    max: new Float64Array([-Infinity, -Infinity, -Infinity]),
  };
}

function extend(b: Bounds, x: number, y: number, z: number): void {
  if (x < b.min[0]) b.min[0] = x;
  if (y < b.min[1]) b.min[1] = y;
  if (z < b.min[2]) b.min[2] = z;
  if (x > b.max[0]) b.max[0] = x;
  if (y > b.max[1]) b.max[1] = y;
  if (z > b.max[2]) b.max[2] = z;
}

/** Rest world matrices of the document's skeleton (16 per bone), parents before children: the skeleton's own. */
export function restWorld(doc: RigDocument): Float32Array {
  return restWorldMatrices(doc.skeleton);
}

/**
 * Bounds of every mesh: posed (through the runtime's CPU skinning) when a runtime is given, else at rest
 * (skinned vertices as stored, which glTF defines in bind pose; rigid ones through their node's rest matrix).
 * Empty documents give the unit box around the origin.
 */
export function documentBounds(doc: RigDocument, runtime?: RigRuntimeLike | null): Bounds {
  const b = emptyBounds();
  const world = runtime ? null : restWorld(doc);
  const nodeIndex = new Map(doc.skeleton.bones.map((bone, i) => [bone.name, i]));
  doc.instances.forEach((instance, i) => {
    const mesh = doc.meshes[instance.mesh];
    mesh?.primitives.forEach((primitive, p) => {
      let positions = primitive.positions;
      if (runtime) {
        positions = new Float32Array(primitive.vertexCount * 3);
        runtime.skinPrimitive(i, p, positions, null);
      } else if (instance.skin < 0 && world) {
        const n = nodeIndex.get(instance.node) ?? -1;
        if (n >= 0) {
          const m = world.subarray(16 * n, 16 * n + 16);
          for (let v = 0; v < primitive.vertexCount; v++) {
            const x = positions[3 * v],
              y = positions[3 * v + 1],
              z = positions[3 * v + 2];
            extend(
              b,
              m[0] * x + m[4] * y + m[8] * z + m[12],
              m[1] * x + m[5] * y + m[9] * z + m[13],
              m[2] * x + m[6] * y + m[10] * z + m[14],
            );
          }
          return;
        }
      }
      for (let v = 0; v < primitive.vertexCount; v++)
        extend(b, positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    });
  });
  if (!(b.min[0] <= b.max[0])) {
    b.min.fill(-1);
    b.max.fill(1);
  }
  return b;
}
