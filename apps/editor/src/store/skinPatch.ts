// A weights-only edit (a paint stroke, a weight tool, the vertex inspector) kept in the history as the vertices it
// changed, not as the two full copies of the mesh's weights its before and after states hold. Identity says what
// changed (every other part of the document is the same object); a scan of the two skins says which vertices.
import type { SkinWeights } from '@bonework/skeleton';
import { setSkinWeightsIn } from '../commands/paintCommands';
import type { EditState } from '../model/editState';

export interface SkinPatch {
  readonly mesh: number;
  readonly primitive: number;
  readonly influences: 4 | 8;
  /** The changed vertices, ascending. */
  readonly vertices: Uint32Array;
  /** Their joint indices and weights (`influences` per vertex) before and after the edit. */
  readonly before: { readonly joints: Uint16Array; readonly weights: Float32Array };
  readonly after: { readonly joints: Uint16Array; readonly weights: Float32Array };
}

/** Each own key of `a` and `b` the same object, but `except`. */
function sameBut<T extends object>(a: T, b: T, except: keyof T): boolean {
  const keys = Object.keys(a) as (keyof T)[];
  if (keys.length !== Object.keys(b).length) return false;
  return keys.every((k) => k === except || a[k] === b[k]);
}

/** The one index at which two arrays of the same length hold different objects, or -1 (none, or several). */
function onlyDifference<T>(a: readonly T[], b: readonly T[]): number {
  if (a.length !== b.length) return -1;
  let at = -1;
  for (let i = 0; i < a.length; i++) {
    if (a[i] === b[i]) continue;
    if (at >= 0) return -1;
    at = i;
  }
  return at;
}

/** The patch from `before` to `after` when they differ only in one primitive's skin weights, else null. */
export function skinPatchBetween(before: EditState, after: EditState): SkinPatch | null {
  if (before.pose !== after.pose || !sameBut(before, after, 'rig')) return null;
  if (!sameBut(before.rig, after.rig, 'meshes')) return null;
  const mesh = onlyDifference(before.rig.meshes, after.rig.meshes);
  if (mesh < 0) return null;
  const meshBefore = before.rig.meshes[mesh];
  const meshAfter = after.rig.meshes[mesh];
  if (!sameBut(meshBefore, meshAfter, 'primitives')) return null;
  const primitive = onlyDifference(meshBefore.primitives, meshAfter.primitives);
  if (primitive < 0) return null;
  const a = meshBefore.primitives[primitive];
  const b = meshAfter.primitives[primitive];
  if (!sameBut(a, b, 'skin') || !a.skin || !b.skin) return null;
  if (a.skin.influences !== b.skin.influences || a.skin.weights.length !== b.skin.weights.length) return null;
  return diff(mesh, primitive, a.skin, b.skin);
}

function diff(mesh: number, primitive: number, a: SkinWeights, b: SkinWeights): SkinPatch {
  const n = a.influences;
  const changed: number[] = [];
  for (let v = 0, count = a.weights.length / n; v < count; v++) {
    for (let k = v * n; k < v * n + n; k++) {
      // Bit-exact: a weight rewritten with the same value is no change (NaN never is one: the core rejects it).
      if (a.joints[k] !== b.joints[k] || a.weights[k] !== b.weights[k]) {
        changed.push(v);
        break;
      }
    }
  }
  const vertices = Uint32Array.from(changed);
  const take = (skin: SkinWeights) => {
    const joints = new Uint16Array(vertices.length * n);
    const weights = new Float32Array(vertices.length * n);
    vertices.forEach((v, i) => {
      joints.set(skin.joints.subarray(v * n, v * n + n), i * n);
      weights.set(skin.weights.subarray(v * n, v * n + n), i * n);
    });
    return { joints, weights };
  };
  return { mesh, primitive, influences: n, vertices, before: take(a), after: take(b) };
}

/** `state` (the patch's other side) with the patched primitive's weights set to the patch's `side`. */
export function applySkinPatch(state: EditState, patch: SkinPatch, side: 'before' | 'after'): EditState {
  const skin = state.rig.meshes[patch.mesh]?.primitives[patch.primitive]?.skin;
  if (!skin || skin.influences !== patch.influences)
    throw new Error(`the history's weights edit does not fit mesh ${patch.mesh} primitive ${patch.primitive}`);
  const n = patch.influences;
  const joints = skin.joints.slice();
  const weights = skin.weights.slice();
  const values = patch[side];
  patch.vertices.forEach((v, i) => {
    joints.set(values.joints.subarray(i * n, i * n + n), v * n);
    weights.set(values.weights.subarray(i * n, i * n + n), v * n);
  });
  return setSkinWeightsIn(state, patch.mesh, patch.primitive, { influences: n, joints, weights });
}

/** What the patch holds in memory. */
export function patchBytes(patch: SkinPatch): number {
  return (
    patch.vertices.byteLength +
    patch.before.joints.byteLength +
    patch.before.weights.byteLength +
    patch.after.joints.byteLength +
    patch.after.weights.byteLength
  );
}
