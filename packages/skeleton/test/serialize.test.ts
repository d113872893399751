import { describe, expect, it } from 'vitest';
import {
  createSkeleton,
  parseSkeleton,
  parseSkin,
  SerializeError,
  skeletonToJson,
  skinFromRest,
  stringifySkeleton,
  stringifySkin,
  type SkinWeights,
} from '../src/index';
import { random, randomTransform } from './fixtures';

const rand = random(31);
const skeleton = createSkeleton([
  { name: 'root', parent: null, rest: randomTransform(rand) },
  { name: 'spine', parent: 'root', rest: randomTransform(rand, false) },
  { name: 'head', parent: 'spine', rest: randomTransform(rand) },
  { name: 'arm.L', parent: 'spine', rest: randomTransform(rand) },
  { name: 'hand.L', parent: 'arm.L', rest: randomTransform(rand) },
]);

function errorOf(f: () => unknown): SerializeError {
  try {
    f();
  } catch (error) {
    expect(error).toBeInstanceOf(SerializeError);
    return error as SerializeError;
  }
  throw new Error('expected a SerializeError');
}

/** A valid skeleton file with one change made by `edit`, as text. */
function skeletonFileWith(edit: (file: any) => void): string {
  const file = JSON.parse(stringifySkeleton(skeleton));
  edit(file);
  return JSON.stringify(file);
}

describe('skeleton files', () => {
  it('round-trip to an identical skeleton', () => {
    const text = stringifySkeleton(skeleton);
    expect(JSON.parse(text)).toMatchObject({ format: 'bonework.skeleton', version: 1 });
    const back = parseSkeleton(text);
    expect(back).toEqual(skeleton);
    expect(stringifySkeleton(back)).toBe(text);
    expect(skeletonToJson(skeleton).bones[4]).toMatchObject({ name: 'hand.L', parent: 'arm.L' });
  });

  it('name the field of malformed input', () => {
    const cases: [(file: any) => void, string][] = [
      [(f) => (f.bones[3].rest.rotation = [0, 0, 1]), 'bones[3].rest.rotation: expected 4 numbers'],
      [
        (f) => (f.bones[2].rest.translation[1] = 'up'),
        'bones[2].rest.translation[1]: expected a number, got string "up"',
      ],
      [(f) => delete f.bones[1].name, 'bones[1].name: missing'],
      [(f) => delete f.bones[0].rest.scale, 'bones[0].rest.scale: missing'],
      [(f) => (f.bones[4].parent = 'leg'), 'bones[4].parent: parent "leg" of "hand.L" does not exist'],
      [(f) => (f.bones[3].name = 'head'), 'bones[3].name: a bone named "head" already exists'],
      [(f) => (f.bones[1].rest.rotation = [0, 0, 0, 2]), 'bones[1].rest.rotation: expected a unit quaternion'],
      [(f) => (f.bones = {}), 'bones: expected an array, got an object'],
      [(f) => (f.format = 'bonework.skin'), 'format: expected "bonework.skeleton", got string "bonework.skin"'],
      [(f) => (f.version = 2), 'version: expected an integer in 1..1, got number 2'],
    ];
    for (const [edit, message] of cases)
      expect(errorOf(() => parseSkeleton(skeletonFileWith(edit))).message).toBe(message);
    const cycle = skeletonFileWith((f) => (f.bones[1].parent = 'hand.L'));
    expect(errorOf(() => parseSkeleton(cycle)).path).toMatch(/^bones\[\d\]\.parent$/);
    expect(errorOf(() => parseSkeleton('{"format": ')).message).toMatch(/^not valid JSON/);
    expect(errorOf(() => parseSkeleton('[]')).message).toBe('expected an object, got an array');
  });
});

describe('skin files', () => {
  const skin = skinFromRest(skeleton, 'body', ['spine', 'head', 'arm.L', 'hand.L']);
  const weights: SkinWeights[] = [
    {
      influences: 4,
      joints: Uint16Array.of(0, 1, 0, 0, 2, 3, 1, 0),
      weights: Float32Array.of(0.7, 0.3, 0, 0, 0.1, 0.2, 0.3, 0.4),
    },
    {
      influences: 8,
      joints: Uint16Array.of(0, 1, 2, 3, 0, 0, 0, 0),
      weights: Float32Array.of(0.1, 0.1, 0.1, 0.1, 0.6, 0, 0, 0),
    },
  ];

  it('round-trip inverse bind matrices and weights exactly', () => {
    const text = stringifySkin({ ...skin, skeletonRoot: 'root' }, weights);
    const back = parseSkin(text);
    expect(back.skin).toEqual({ ...skin, skeletonRoot: 'root' });
    expect(back.skin.inverseBindMatrices).toBeInstanceOf(Float32Array);
    expect(back.weights).toEqual(weights);
    expect(stringifySkin(back.skin, back.weights)).toBe(text);
    expect(parseSkin(stringifySkin(skin)).weights).toEqual([]);
  });

  it('name the field of malformed input', () => {
    const withEdit = (edit: (file: any) => void) => {
      const file = JSON.parse(stringifySkin(skin, weights));
      edit(file);
      return JSON.stringify(file);
    };
    const cases: [(file: any) => void, string][] = [
      [(f) => f.inverseBindMatrices[2].pop(), 'inverseBindMatrices[2]: expected 16 numbers'],
      [(f) => f.inverseBindMatrices.pop(), 'inverseBindMatrices: expected 4 matrices, one per joint'],
      [(f) => (f.joints[1] = 7), 'joints[1]: expected a string, got number 7'],
      [(f) => (f.weights[1].influences = 5), 'weights[1].influences: expected 4 or 8, got 5'],
      [(f) => f.weights[0].weights.pop(), 'weights[0].weights: expected 8 numbers, as many as joints'],
      [
        (f) => (f.weights[0].joints[5] = 4),
        'weights[0].joints: vertex 1: joint index 4 (influence 1) is not below the joint count 4',
      ],
      [(f) => (f.weights[0].joints[2] = 1.5), 'weights[0].joints[2]: expected an integer in 0..65535, got number 1.5'],
      [(f) => (f.weights[0].weights[6] = -0.5), 'weights[0].weights: vertex 1: weight 2 is negative (-0.5)'],
      [(f) => delete f.name, 'name: missing'],
    ];
    for (const [edit, message] of cases) expect(errorOf(() => parseSkin(withEdit(edit))).message).toBe(message);
  });
});
