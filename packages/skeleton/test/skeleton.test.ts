import { describe, expect, it } from 'vitest';
import {
  addBone,
  boneIndex,
  createSkeleton,
  getBone,
  removeBone,
  renameBone,
  reparentBone,
  restWorldMatrices,
  setRest,
  SkeletonError,
  type Skeleton,
} from '../src/index';
import { maxAbsDiff, random, randomTransform, referenceWorld, worldOfName } from './fixtures';

function expectParentsFirst(s: Skeleton): void {
  s.bones.forEach((b, i) => expect(b.parent).toBeLessThan(i));
}

function expectCode(f: () => unknown, code: string): void {
  try {
    f();
  } catch (error) {
    expect(error).toBeInstanceOf(SkeletonError);
    expect((error as SkeletonError).code).toBe(code);
    return;
  }
  throw new Error(`expected SkeletonError ${code}`);
}

const rand = random(7);
// hips ─ spine ─ chest ─ neck ─ head
//                     └─ arm ─ hand
const rig = createSkeleton([
  { name: 'hand', parent: 'arm', rest: randomTransform(rand) },
  { name: 'hips', parent: null, rest: randomTransform(rand) },
  { name: 'spine', parent: 'hips', rest: randomTransform(rand) },
  { name: 'chest', parent: 'spine', rest: randomTransform(rand) },
  { name: 'neck', parent: 'chest', rest: randomTransform(rand) },
  { name: 'head', parent: 'neck', rest: randomTransform(rand) },
  { name: 'arm', parent: 'chest', rest: randomTransform(rand) },
]);

describe('skeleton', () => {
  it('orders bones given in any order parents first, and looks them up by name', () => {
    expectParentsFirst(rig);
    expect(rig.bones).toHaveLength(7);
    expect(rig.bones[boneIndex(rig, 'hand')].parent).toBe(boneIndex(rig, 'arm'));
    expect(boneIndex(rig, 'tail')).toBe(-1);
    expect(getBone(rig, 'neck').name).toBe('neck');
    expectCode(() => getBone(rig, 'tail'), 'unknown-bone');
  });

  it('rejects duplicate names, unknown parents, empty names and cycles', () => {
    expectCode(
      () =>
        createSkeleton([
          { name: 'a', parent: null },
          { name: 'a', parent: null },
        ]),
      'duplicate-name',
    );
    expectCode(() => createSkeleton([{ name: 'a', parent: 'b' }]), 'unknown-parent');
    expectCode(() => createSkeleton([{ name: '', parent: null }]), 'empty-name');
    expectCode(
      () =>
        createSkeleton([
          { name: 'a', parent: 'b' },
          { name: 'b', parent: 'a' },
        ]),
      'cycle',
    );
    expectCode(() => addBone(rig, { name: 'head', parent: null }), 'duplicate-name');
    expectCode(() => addBone(rig, { name: 'tail', parent: 'nope' }), 'unknown-parent');
    expectCode(() => renameBone(rig, 'head', 'neck'), 'duplicate-name');
    expectCode(() => reparentBone(rig, 'chest', 'hand'), 'cycle');
    expectCode(() => reparentBone(rig, 'chest', 'chest'), 'cycle');
  });

  it('adds a bone under its parent without touching the others', () => {
    const s = addBone(rig, { name: 'tail', parent: 'hips' });
    expect(s.bones).toHaveLength(8);
    expect(s.bones[7]).toMatchObject({ name: 'tail', parent: boneIndex(s, 'hips') });
    expect(rig.bones).toHaveLength(7); // pure
    expectParentsFirst(s);
  });

  it('removes a bone: children move to its parent and keep their world rest transform', () => {
    const s = removeBone(rig, 'chest');
    expectParentsFirst(s);
    expect(boneIndex(s, 'chest')).toBe(-1);
    expect(s.bones[boneIndex(s, 'neck')].parent).toBe(boneIndex(s, 'spine'));
    expect(s.bones[boneIndex(s, 'arm')].parent).toBe(boneIndex(s, 'spine'));
    for (const name of ['hips', 'spine', 'neck', 'head', 'arm', 'hand']) {
      expect(maxAbsDiff(worldOfName(s, name), worldOfName(rig, name)), name).toBeLessThan(1e-9);
    }
    // Removing a root makes its children roots, still in place.
    const t = removeBone(rig, 'hips');
    expect(t.bones[boneIndex(t, 'spine')].parent).toBe(-1);
    expect(maxAbsDiff(worldOfName(t, 'hand'), worldOfName(rig, 'hand'))).toBeLessThan(1e-9);
  });

  it('reparents a bone with its subtree, keeping world rest, and re-sorts parents first', () => {
    // hips is bone 0 and chest is later: moving neck under hand needs a re-sort.
    const s = reparentBone(rig, 'neck', 'hand');
    expectParentsFirst(s);
    expect(s.bones[boneIndex(s, 'neck')].parent).toBe(boneIndex(s, 'hand'));
    expect(boneIndex(s, 'neck')).toBeGreaterThan(boneIndex(s, 'hand'));
    expect(boneIndex(s, 'head')).toBeGreaterThan(boneIndex(s, 'neck'));
    for (const b of rig.bones)
      expect(maxAbsDiff(worldOfName(s, b.name), worldOfName(rig, b.name)), b.name).toBeLessThan(1e-9);
    const root = reparentBone(rig, 'arm', null);
    expect(root.bones[boneIndex(root, 'arm')].parent).toBe(-1);
    expect(maxAbsDiff(worldOfName(root, 'hand'), worldOfName(rig, 'hand'))).toBeLessThan(1e-9);
  });

  it('renames a bone in place and changes a rest pose that children follow', () => {
    const s = renameBone(rig, 'head', 'skull');
    expect(boneIndex(s, 'skull')).toBe(boneIndex(rig, 'head'));
    expect(boneIndex(s, 'head')).toBe(-1);
    const rest = randomTransform(random(99));
    const t = setRest(rig, 'neck', rest);
    expect(getBone(t, 'neck').rest).toBe(rest);
    expect(getBone(t, 'head').rest).toBe(getBone(rig, 'head').rest);
    expect(maxAbsDiff(worldOfName(t, 'head'), worldOfName(rig, 'head'))).toBeGreaterThan(1e-3);
  });

  it('computes rest world matrices like the reference walk', () => {
    const world = restWorldMatrices(rig);
    rig.bones.forEach((_, i) => expect(maxAbsDiff(world, referenceWorld(rig, i), 16 * i)).toBeLessThan(1e-5));
  });

  it('keeps 1,000 bones consistent through a long series of edits', () => {
    const r = random(1);
    const specs = Array.from({ length: 1000 }, (_, i) => ({
      name: `b${i}`,
      parent: i === 0 ? null : `b${Math.floor(r() * i)}`,
      rest: randomTransform(r),
    }));
    let s = createSkeleton(specs);
    const before = new Map(s.bones.map((b, i) => [b.name, referenceWorld(s, i)]));
    const started = performance.now();
    for (let e = 0; e < 200; e++) {
      const a = s.bones[Math.floor(r() * s.bones.length)].name;
      const b = s.bones[Math.floor(r() * s.bones.length)].name;
      if (e % 2 === 0) {
        try {
          s = reparentBone(s, a, b);
        } catch (error) {
          expect((error as SkeletonError).code).toBe('cycle');
        }
      } else if (a !== 'b0') {
        s = removeBone(s, a);
        before.delete(a);
      }
    }
    // O(n) per edit: 200 edits of 1,000 bones take well under a second even on a busy machine.
    expect(performance.now() - started).toBeLessThan(5000);
    expectParentsFirst(s);
    expect(s.bones.length).toBe(before.size);
    s.bones.forEach((b, i) => expect(maxAbsDiff(referenceWorld(s, i), before.get(b.name)!), b.name).toBeLessThan(1e-6));
  });
});
