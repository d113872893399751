// The document's influence limit (issue 19 §4): 4 by default, 8 when chosen; the bind keeps it, a stored
// document with a bad value is refused naming the field, and widening keeps every weight.
import { describe, expect, it } from 'vitest';
import {
  emptyRigDocument,
  EditError,
  SerializeError,
  computeAutomaticWeights,
  edits,
  limitInfluences,
  readRigDocument,
  type BindInput,
  type RigDocument,
  type SkinWeights,
} from '../src/index';

const emptyDocument = (): RigDocument => emptyRigDocument('empty');

/** A closed tube of radius 0.1 along +Y from 0 to 1 and ten bones of 0.1 along its axis: joints close together. */
function tightChain(): BindInput {
  const rings = 40,
    around = 12;
  const positions: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= rings; r++)
    for (let a = 0; a < around; a++) {
      const t = (2 * Math.PI * a) / around;
      positions.push(0.1 * Math.cos(t), r / rings, 0.1 * Math.sin(t));
    }
  for (let r = 0; r < rings; r++)
    for (let a = 0; a < around; a++) {
      const i = r * around + a,
        n = r * around + ((a + 1) % around);
      indices.push(i, i + around, n, n, i + around, n + around);
    }
  const bottom = positions.length / 3;
  positions.push(0, 0, 0, 0, 1, 0);
  for (let a = 0; a < around; a++) {
    indices.push(bottom, a, (a + 1) % around);
    indices.push(bottom + 1, rings * around + ((a + 1) % around), rings * around + a);
  }
  const bones = Array.from({ length: 10 }, (_, b) => ({
    name: `b${b}`,
    head: [0, b / 10, 0] as [number, number, number],
    tail: [0, (b + 1) / 10, 0] as [number, number, number],
  }));
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices), bones };
}

const used = (w: SkinWeights, v: number) =>
  Array.from(w.weights.subarray(w.influences * v, w.influences * (v + 1))).filter((x) => x > 0).length;

describe('influence limit', () => {
  it('is 4 by default and set by an edit that refuses anything but 4 or 8', () => {
    const doc = emptyDocument();
    expect(edits.influenceLimitOf(doc)).toBe(4);
    const eight = edits.setInfluenceLimit(doc, 8);
    expect(edits.influenceLimitOf(eight)).toBe(8);
    expect(edits.setInfluenceLimit(eight, 8)).toBe(eight);
    expect(edits.setInfluenceLimit(doc, 4)).toBe(doc);
    expect(() => edits.setInfluenceLimit(doc, 5)).toThrow(EditError);
    expect(() => edits.setInfluenceLimit(doc, 5)).toThrow(/influence limit 5/);
  });

  it('is checked when a stored document is read', () => {
    const bad = { ...emptyDocument(), influenceLimit: 6 } as unknown as RigDocument;
    expect(() => readRigDocument(bad, 'rig')).toThrow(SerializeError);
    expect(() => readRigDocument(bad, 'rig')).toThrow(/rig\.influenceLimit/);
    expect(readRigDocument({ ...emptyDocument(), influenceLimit: 8 }, 'rig').influenceLimit).toBe(8);
  });

  it('the automatic bind keeps 8 where asked, and its largest 4 are the 4-influence bind', () => {
    const input = tightChain();
    const four = computeAutomaticWeights(input);
    const eight = computeAutomaticWeights(input, { influences: 8 });
    expect(four.influences).toBe(4);
    expect(eight.influences).toBe(8);
    const n = input.positions.length / 3;
    let wide = 0;
    for (let v = 0; v < n; v++) {
      if (used(eight, v) > 4) wide++;
      let sum = 0;
      for (let s = 8 * v; s < 8 * v + 8; s++) sum += eight.weights[s];
      expect(sum).toBeCloseTo(1, 5);
    }
    // Joints 0.1 apart on a tube of radius 0.1: heat from more than four bones reaches the same vertex.
    expect(wide).toBeGreaterThan(0);
    // The same solve: the 8-influence result limited to 4 (export's rule) is the 4-influence bind, up to the
    // 1 % pruning that is relative to each vertex's total.
    const limited = limitInfluences(eight, 4);
    let worst = 0;
    for (let v = 0; v < n; v++) {
      const weightOf = (w: SkinWeights, j: number) => {
        let x = 0;
        for (let s = 4 * v; s < 4 * v + 4; s++) if (w.joints[s] === j && w.weights[s] > 0) x += w.weights[s];
        return x;
      };
      for (let j = 0; j < 10; j++) worst = Math.max(worst, Math.abs(weightOf(limited, j) - weightOf(four, j)));
    }
    expect(worst).toBeLessThan(0.02);
  });

  it('widening to 8 keeps every weight and joint', () => {
    const w: SkinWeights = {
      influences: 4,
      joints: Uint16Array.of(1, 2, 0, 0, 3, 0, 0, 0),
      weights: Float32Array.of(0.75, 0.25, 0, 0, 1, 0, 0, 0),
    };
    const wide = edits.widenWeights(w, 8);
    expect(wide.influences).toBe(8);
    expect([...wide.joints]).toEqual([1, 2, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0]);
    expect([...wide.weights]).toEqual([0.75, 0.25, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0]);
    expect(edits.widenWeights(wide, 8)).toBe(wide);
  });
});
