// Skin files: {format: "bonework.skin", version: 1, name, joints, skeletonRoot, inverseBindMatrices,
// weights}: inverse bind matrices as 16 numbers per joint, and optionally the per-vertex weights of
// the primitives the skin deforms, as plain arrays.
import { SkinWeightsError } from '../errors';
import type { SkinWeights } from '../mesh/mesh.types';
import { validateWeights } from '../skin/skin';
import type { Skin } from '../skin/skin.types';
import {
  at,
  fail,
  member,
  parseJson,
  readArray,
  readHeader,
  readInteger,
  readNullableString,
  readNumbers,
  readObject,
  readString,
  toNumbers,
} from './json';

export const SKIN_FORMAT = 'bonework.skin';
export const SKIN_VERSION = 1;

export interface SkinWeightsJson {
  influences: 4 | 8;
  joints: number[];
  weights: number[];
}

export interface SkinFile {
  format: typeof SKIN_FORMAT;
  version: typeof SKIN_VERSION;
  name: string;
  joints: string[];
  skeletonRoot: string | null;
  inverseBindMatrices: number[][];
  weights: SkinWeightsJson[];
}

/** A skin and the weights of the primitives it deforms (possibly none). */
export interface SkinData {
  readonly skin: Skin;
  readonly weights: readonly SkinWeights[];
}

export function skinToJson(skin: Skin, weights: readonly SkinWeights[] = []): SkinFile {
  return {
    format: SKIN_FORMAT,
    version: SKIN_VERSION,
    name: skin.name,
    joints: [...skin.joints],
    skeletonRoot: skin.skeletonRoot,
    inverseBindMatrices: skin.joints.map((_, j) => toNumbers(skin.inverseBindMatrices.subarray(16 * j, 16 * j + 16))),
    weights: weights.map((w) => ({
      influences: w.influences,
      joints: toNumbers(w.joints),
      weights: toNumbers(w.weights),
    })),
  };
}

function weightsFromJson(value: unknown, path: string, jointCount: number): SkinWeights {
  const object = readObject(value, path);
  const influences = readInteger(member(object, 'influences', path), at(path, 'influences'));
  if (influences !== 4 && influences !== 8) fail(at(path, 'influences'), `expected 4 or 8, got ${influences}`);
  const joints = readNumbers(member(object, 'joints', path), at(path, 'joints'));
  joints.forEach((j, i) => readInteger(j, at(at(path, 'joints'), i), 0, 65535));
  const weights = readNumbers(member(object, 'weights', path), at(path, 'weights'));
  if (joints.length % influences !== 0) fail(at(path, 'joints'), `expected a multiple of ${influences} numbers`);
  if (weights.length !== joints.length)
    fail(at(path, 'weights'), `expected ${joints.length} numbers, as many as joints`);
  const result: SkinWeights = { influences, joints: Uint16Array.from(joints), weights: Float32Array.from(weights) };
  try {
    return validateWeights(result, jointCount);
  } catch (error) {
    if (!(error instanceof SkinWeightsError)) throw error;
    return fail(at(path, error.code === 'index-out-of-range' ? 'joints' : 'weights'), error.message);
  }
}

export function skinFromJson(value: unknown): SkinData {
  const file = readHeader(value, SKIN_FORMAT, SKIN_VERSION);
  const name = readString(member(file, 'name', ''), 'name');
  const joints = readArray(member(file, 'joints', ''), 'joints').map((j, i) => readString(j, at('joints', i)));
  const skeletonRoot = readNullableString(member(file, 'skeletonRoot', ''), 'skeletonRoot');
  const matrices = readArray(member(file, 'inverseBindMatrices', ''), 'inverseBindMatrices');
  if (matrices.length !== joints.length)
    fail('inverseBindMatrices', `expected ${joints.length} matrices, one per joint`);
  const inverseBindMatrices = new Float32Array(16 * joints.length);
  matrices.forEach((m, j) => inverseBindMatrices.set(readNumbers(m, at('inverseBindMatrices', j), 16), 16 * j));
  const weights =
    'weights' in file
      ? readArray(file.weights, 'weights').map((w, i) => weightsFromJson(w, at('weights', i), joints.length))
      : [];
  return { skin: { name, joints, inverseBindMatrices, skeletonRoot }, weights };
}

export function stringifySkin(skin: Skin, weights: readonly SkinWeights[] = []): string {
  return JSON.stringify(skinToJson(skin, weights));
}

export function parseSkin(text: string): SkinData {
  return skinFromJson(parseJson(text));
}
