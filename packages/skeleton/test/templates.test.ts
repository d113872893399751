import { describe, expect, it } from 'vitest';
import { restWorldMatrices, templateSkeleton, type Skeleton } from '../src';

function heads(s: Skeleton): Map<string, [number, number, number]> {
  const world = restWorldMatrices(s);
  return new Map(s.bones.map((b, i) => [b.name, [world[16 * i + 12], world[16 * i + 13], world[16 * i + 14]]]));
}

describe('templateSkeleton', () => {
  it('humanoid: mirrored .L/.R pairs, scaled to the height and placed at the origin', () => {
    const s = templateSkeleton('humanoid', { height: 2, origin: [1, 0.5, -1] });
    const at = heads(s);
    const sided = s.bones.filter((b) => b.name.endsWith('.L'));
    expect(sided.length).toBeGreaterThan(5);
    for (const bone of sided) {
      const l = at.get(bone.name)!;
      const r = at.get(bone.name.replace(/\.L$/, '.R'))!;
      expect(r[0] - 1).toBeCloseTo(-(l[0] - 1), 6);
      expect(r[1]).toBeCloseTo(l[1], 6);
      expect(l[0]).toBeGreaterThan(1); // the character's left is +X
    }
    const ys = [...at.values()].map((p) => p[1]);
    expect(Math.min(...ys)).toBeGreaterThanOrEqual(0.5);
    expect(Math.max(...ys)).toBeLessThanOrEqual(0.5 + 2);
    expect(Math.max(...ys) - Math.min(...ys)).toBeGreaterThan(1.5); // spans most of the height
    expect(at.get('Hips')![0]).toBeCloseTo(1, 6);
    expect(s.bones.every((b, i) => b.parent < i)).toBe(true);
    const hand = s.bones.find((b) => b.name === 'Hand.R')!;
    expect(s.bones[hand.parent].name).toBe('LowerArm.R');
  });

  it('quadruped: four legs reaching the ground, length along Z', () => {
    const s = templateSkeleton('quadruped', { length: 3 });
    const at = heads(s);
    const feet = s.bones.filter((b) => /Foot\.[LR]$/.test(b.name));
    expect(feet).toHaveLength(4);
    for (const f of feet) expect(at.get(f.name)![1]).toBeLessThan(0.3);
    const zs = [...at.values()].map((p) => p[2]);
    expect(Math.max(...zs) - Math.min(...zs)).toBeGreaterThan(2);
  });

  it('chain: n bones in a line up +Y', () => {
    const s = templateSkeleton('chain', { length: 2, bones: 5, origin: [0, 1, 0] });
    expect(s.bones).toHaveLength(5);
    const at = heads(s);
    s.bones.forEach((b, i) => {
      expect(b.parent).toBe(i - 1);
      expect(at.get(b.name)![1]).toBeCloseTo(1 + (2 * i) / 5, 6);
    });
  });
});
