// The automatic bind: bone heat, and geodesic voxel weights for the parts where heat's result is bad. Heat
// deforms best on clean skins (it beats Blender's on the Khronos characters), but on a messy mesh (a jacket
// shell, a belt through the waist, hands on the hips) its weights bleed across limbs; the voxel bind is made
// for those. Each connected part keeps heat's weights unless heat bleeds badly there and voxels at most half as
// much: on the Khronos characters heat's weights are closer to the artist's, and parts that bleed less than 30 %
// by this measure (CesiumMan 6 %, RiggedFigure 28 %, whose weight error grew from 0.29 to 0.41 with voxels) keep it.
import type { SkinWeights } from '../mesh/mesh.types';
import { boundingDiagonal } from '../mesh/bounds';
import { computeAutomaticWeights } from './automatic';
import { measureBleed, type Limb } from './bleed';
import { keepToOwnLimb } from './limbConstraint';
import { prepareBindInput } from './input';
import { computeVoxelWeights, type VoxelWeightsOptions } from './voxel';
import { weldByPosition } from './weld';
import type { AutomaticWeightsOptions, BindInput } from './weights.types';

/** Heat's result is good enough when at most this share of the vertices bleeds (issue 19's target). */
const GOOD_BLEED = 0.005;
/** A part takes the voxel weights when heat bleeds on more than this share of it … */
const BAD_PART_BLEED = 0.3;
/** … and the voxel bind on at most this share of heat's bleeding vertices there. */
const VOXEL_GAIN = 0.5;

export interface AutomaticChoiceOptions extends AutomaticWeightsOptions {
  /** For the voxel bind, where it runs (progress and cancel come from the options above). */
  readonly voxel?: Omit<VoxelWeightsOptions, 'onProgress' | 'signal'>;
  /** Told which parts (vertex count of each) took the voxel weights; none when heat was kept throughout. */
  onChoice?(voxelParts: number, parts: number): void;
}

/**
 * Bone heat without the limb pairs no rig blends (keepToOwnLimb 'apart'), then, when more than 0.5 % of the vertices bleed (see measureBleed; `limbs[j]` is the limb of
 * bone j of `input.bones`), the voxel bind too; a connected part (welded by position) takes the voxel weights
 * where heat bleeds on more than 30 % of it and the voxel bind (held to every limb) on at most half as many of its
 * vertices. Progress counts both binds: heat's bones are the first
 * half, the voxel bind's the second; when heat is kept, the last call is still (2B − 1, 2B).
 */
export function computeChosenWeights(
  input: BindInput,
  limbs: readonly (Limb | null)[],
  options: AutomaticChoiceOptions = {},
): SkinWeights {
  const boneCount = input.bones.length;
  const report = options.onProgress;
  const raw = computeAutomaticWeights(input, {
    ...options,
    onProgress: report && ((j, n) => report(j, 2 * n)),
  });
  // Where heat bleeds is measured on heat as it is: held to the limbs first, a jacket whose heat took the
  // wrong limb outright (a sleeve's hem on the torso given to the arm) would look clean and keep it.
  const heatBleed = measureBleed(raw, limbs);
  const heat = keepToOwnLimb(raw, limbs, 'apart');
  if (heatBleed.share <= GOOD_BLEED) {
    report?.(2 * boneCount - 1, 2 * boneCount);
    options.onChoice?.(0, 0);
    return heat;
  }
  // Only a part where heat bleeds on more than BAD_PART_BLEED of it can switch: known before any voxel is solved.
  const part = connectedParts(input, options.weldEpsilon);
  const size = new Int32Array(part.count);
  const heatCount = new Int32Array(part.count);
  for (const p of part.of) size[p]++;
  for (const v of heatBleed.bleeding) heatCount[part.of[v]]++;
  let candidates = 0;
  for (let p = 0; p < part.count; p++) if (heatCount[p] > BAD_PART_BLEED * size[p]) candidates++;
  if (candidates === 0) {
    report?.(2 * boneCount - 1, 2 * boneCount);
    options.onChoice?.(0, part.count);
    return heat;
  }
  // The voxel weights are held to the limbs (see keepToOwnLimb) before they are compared with heat's.
  const solved = computeVoxelWeights(input, {
    ...options.voxel,
    weldEpsilon: options.weldEpsilon,
    minWeight: options.minWeight,
    influences: heat.influences === 8 ? 8 : 4, // the same slots as heat's, which the parts are copied into
    signal: options.signal,
    onProgress: report && ((j, n) => report(n + j, 2 * n)),
  });
  const voxel = keepToOwnLimb(solved, limbs);
  const voxelBleed = measureBleed(voxel, limbs);
  const voxelCount = new Int32Array(part.count);
  for (const v of voxelBleed.bleeding) voxelCount[part.of[v]]++;
  const useVoxel = new Uint8Array(part.count);
  let switched = 0;
  for (let p = 0; p < part.count; p++) {
    useVoxel[p] = heatCount[p] > BAD_PART_BLEED * size[p] && voxelCount[p] <= VOXEL_GAIN * heatCount[p] ? 1 : 0;
    switched += useVoxel[p];
  }
  const k = heat.influences;
  const joints = heat.joints.slice();
  const weights = heat.weights.slice();
  for (let v = 0; v < part.of.length; v++) {
    if (!useVoxel[part.of[v]]) continue;
    joints.set(voxel.joints.subarray(k * v, k * v + k), k * v);
    weights.set(voxel.weights.subarray(k * v, k * v + k), k * v);
  }
  options.onChoice?.(switched, part.count);
  return { influences: k, joints, weights };
}

/** The connected part of every vertex, through triangles, with vertices at the same place joined. */
function connectedParts(given: BindInput, weldEpsilon?: number): { of: Int32Array; count: number } {
  const { input, vertexCount } = prepareBindInput(given);
  const scale = boundingDiagonal(input.positions) || 1;
  const mesh = weldByPosition(input.positions, input.indices, weldEpsilon ?? 1e-6 * scale);
  const parent = Int32Array.from({ length: mesh.count }, (_, i) => i);
  const find = (a: number): number => {
    while (parent[a] !== a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const t = mesh.triangles;
  for (let i = 0; i < t.length; i += 3) {
    const a = find(t[i]);
    parent[find(t[i + 1])] = a;
    parent[find(t[i + 2])] = a;
  }
  const id = new Int32Array(mesh.count).fill(-1);
  let count = 0;
  const of = new Int32Array(vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    const root = find(mesh.remap[v]);
    if (id[root] < 0) id[root] = count++;
    of[v] = id[root];
  }
  return { of, count };
}
