// "Nearest bone (fast)": every vertex to the bone segment closest to it, with an optional short blend.
import type { SkinWeights } from '../mesh/mesh.types';
import { prepareBindInput } from './input';
import { closestOnSegment, packSegments } from './segments';
import type { BindInput } from './weights.types';

export interface NearestBoneOptions {
  /**
   * Blend distance, in mesh units (default 0: a hard split, as Mesh2Motion does). With nearest distance
   * d1 and second nearest d2, a vertex with d2 - d1 < falloff gives the second bone ½·(1 - (d2 - d1)/falloff)
   * and the nearest the rest: an even split where the two are equally near, fading to none at `falloff`.
   */
  falloff?: number;
}

/**
 * Each vertex to its nearest bone segment by straight-line distance, ignoring the mesh (no visibility,
 * no diffusion): instant, and a baseline for automatic weights. Joint index = index in `input.bones`.
 */
export function computeNearestBoneWeights(given: BindInput, options: NearestBoneOptions = {}): SkinWeights {
  const { input, vertexCount: n } = prepareBindInput(given);
  const falloff = options.falloff ?? 0;
  const segments = packSegments(input.bones);
  const boneCount = input.bones.length;
  const joints = new Uint16Array(4 * n);
  const weights = new Float32Array(4 * n);
  const closest = new Float64Array(3);
  const p = input.positions;
  for (let v = 0; v < n; v++) {
    let d1 = Infinity,
      d2 = Infinity,
      j1 = 0,
      j2 = 0;
    for (let j = 0; j < boneCount; j++) {
      const d = closestOnSegment(segments, j, p[3 * v], p[3 * v + 1], p[3 * v + 2], closest);
      if (d < d1) {
        d2 = d1;
        j2 = j1;
        d1 = d;
        j1 = j;
      } else if (d < d2) {
        d2 = d;
        j2 = j;
      }
    }
    const second = falloff > 0 && d2 - d1 < falloff ? 0.5 * (1 - (d2 - d1) / falloff) : 0;
    joints[4 * v] = j1;
    weights[4 * v] = 1 - second;
    if (second > 0) {
      joints[4 * v + 1] = j2;
      weights[4 * v + 1] = second;
    }
  }
  return { influences: 4, joints, weights };
}
