// The WebAssembly SIMD kernel of skinLinear against the JS loop (skinLinearJs), the dispatcher
// between them, and the committed kernel module against a fresh assembly of its .wat source.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { linearSkinningKernel, skinLinear, skinLinearJs, WASM_MIN_VERTICES } from '../src/index';
import { WasmSkinner } from '../src/skin/wasm/wasmSkinner';
import { assembleLbsKernel, MODULE_FILE, renderKernelModule } from '../../../scripts/build-wasm-skinning';
import { maxRelDiff, randomSkin, type Skin } from './randomSkin';

function skinWith(kernel: 'js' | WasmSkinner, s: Skin, withNormals: boolean) {
  const n = s.positions.length / 3;
  const positions = new Float32Array(3 * n).fill(NaN);
  const normals = withNormals ? new Float32Array(3 * n).fill(NaN) : null;
  if (kernel === 'js')
    skinLinearJs(s.positions, withNormals ? s.normals : null, s.weights, s.matrices, positions, normals);
  else
    expect(
      kernel.skinLinear(s.positions, withNormals ? s.normals : null, s.weights, s.matrices, positions, normals),
    ).toBe(true);
  return { positions, normals };
}

const skinner = WasmSkinner.create();

describe('wasm SIMD linear blend skinning', () => {
  it('is available on Node 20', () => {
    expect(skinner).not.toBeNull();
  });

  for (const influences of [4, 8] as const) {
    for (const withNormals of [false, true]) {
      it(`agrees with the JS loop to 1e-5 on random skins: ${influences} influences, normals ${withNormals ? 'on' : 'off'}`, () => {
        for (const [seed, vertexCount, jointCount] of [
          [1, 1, 3],
          [2, 6, 4],
          [3, 7, 4],
          [4, 37, 5],
          [5, 5000, 120],
        ]) {
          const s = randomSkin(seed * 10 + influences, vertexCount, influences, jointCount);
          const js = skinWith('js', s, withNormals);
          const wasm = skinWith(skinner!, s, withNormals);
          expect(maxRelDiff(wasm.positions, js.positions)).toBeLessThan(1e-5);
          if (withNormals) expect(maxRelDiff(wasm.normals!, js.normals!)).toBeLessThan(1e-5);
          // The skin is not trivial: posed positions moved well away from the rest ones.
          expect(maxRelDiff(wasm.positions, s.positions)).toBeGreaterThan(0.1);
        }
      });
    }
  }

  it('puts a vertex whose weights are all zero at the origin with a zero normal, like the JS loop', () => {
    const s = randomSkin(7, 100, 8, 10);
    const wasm = skinWith(skinner!, s, true);
    const js = skinWith('js', s, true);
    for (const out of [wasm, js]) {
      expect(Array.from(out.positions.subarray(3 * 49, 3 * 50))).toEqual([0, 0, 0]);
      expect(Array.from(out.normals!.subarray(3 * 49, 3 * 50))).toEqual([0, 0, 0]);
    }
    // The vertex before it is a regular one, with a unit normal.
    expect(Math.hypot(...wasm.normals!.subarray(3 * 48, 3 * 49))).toBeCloseTo(1, 5);
  });

  it('reads positions and normals afresh on every call (a morphed buffer rewritten in place) and may skin in place', () => {
    const s = randomSkin(8, 300, 4, 12);
    const first = skinWith(skinner!, s, true);
    for (let i = 0; i < s.positions.length; i++) s.positions[i] += 0.25;
    for (let i = 0; i < s.normals.length; i += 3) s.normals.set([s.normals[i + 1], s.normals[i + 2], s.normals[i]], i);
    const second = skinWith(skinner!, s, true);
    expect(maxRelDiff(second.positions, first.positions)).toBeGreaterThan(0.01);
    expect(maxRelDiff(second.positions, skinWith('js', s, true).positions)).toBeLessThan(1e-5);
    expect(maxRelDiff(second.normals!, skinWith('js', s, true).normals!)).toBeLessThan(1e-5);
    // In place: output arrays are the input arrays.
    const expected = skinWith('js', s, true);
    expect(skinner!.skinLinear(s.positions, s.normals, s.weights, s.matrices, s.positions, s.normals)).toBe(true);
    expect(maxRelDiff(s.positions, expected.positions)).toBeLessThan(1e-5);
    expect(maxRelDiff(s.normals, expected.normals!)).toBeLessThan(1e-5);
  });

  it('keeps each skin resident, also across memory growth, and follows new weight arrays', () => {
    const small = randomSkin(9, 500, 4, 20);
    const smallExpected = skinWith('js', small, true);
    expect(maxRelDiff(skinWith(skinner!, small, true).positions, smallExpected.positions)).toBeLessThan(1e-5);
    // A 400k-vertex 8-influence skin needs ~48 MB more wasm memory: the memory grows and its buffer changes.
    const big = randomSkin(10, 400_000, 8, 60);
    expect(maxRelDiff(skinWith(skinner!, big, false).positions, skinWith('js', big, false).positions)).toBeLessThan(
      1e-5,
    );
    const again = skinWith(skinner!, small, true);
    expect(maxRelDiff(again.positions, smallExpected.positions)).toBeLessThan(1e-5);
    expect(maxRelDiff(again.normals!, smallExpected.normals!)).toBeLessThan(1e-5);
    // Edited weights come as new arrays (weight operations copy): the next call uses them.
    const edited: Skin = {
      ...small,
      weights: { ...small.weights, weights: small.weights.weights.map((w, i) => (i % 4 === 0 ? 1 : 0)) },
    };
    expect(
      maxRelDiff(skinWith(skinner!, edited, false).positions, skinWith('js', edited, false).positions),
    ).toBeLessThan(1e-5);
    expect(maxRelDiff(skinWith(skinner!, edited, false).positions, smallExpected.positions)).toBeGreaterThan(0.01);
  });

  it('declines input whose positions and weights disagree on the vertex count, writing nothing', () => {
    const s = randomSkin(11, 64, 4, 4);
    const out = new Float32Array(3 * 65).fill(7);
    expect(skinner!.skinLinear(new Float32Array(3 * 65), null, s.weights, s.matrices, out, null)).toBe(false);
    expect(out.every((x) => x === 7)).toBe(true);
  });
});

describe('skinLinear dispatch', () => {
  it('uses JS for tiny primitives and small primitives of large skeletons, wasm otherwise', () => {
    expect(linearSkinningKernel(WASM_MIN_VERTICES - 1, 2)).toBe('js');
    expect(linearSkinningKernel(WASM_MIN_VERTICES, 2)).toBe('wasm');
    expect(linearSkinningKernel(20, 5000)).toBe('js');
    expect(linearSkinningKernel(100_000, 100)).toBe('wasm');
  });

  it('gives exactly the kernel it picks: the JS loop below the threshold, the wasm kernel above it', () => {
    for (const [vertexCount, jointCount] of [
      [WASM_MIN_VERTICES - 1, 3],
      [2000, 50],
    ]) {
      const s = randomSkin(12 + vertexCount, vertexCount, 4, jointCount);
      const js = skinWith('js', s, true);
      const wasm = skinWith(skinner!, s, true);
      const positions = new Float32Array(3 * vertexCount);
      const normals = new Float32Array(3 * vertexCount);
      skinLinear(s.positions, s.normals, s.weights, s.matrices, positions, normals);
      const picked = linearSkinningKernel(vertexCount, jointCount) === 'wasm' ? wasm : js;
      expect(Array.from(positions)).toEqual(Array.from(picked.positions));
      expect(Array.from(normals)).toEqual(Array.from(picked.normals!));
    }
    // Both kernels ran above: they round differently (f32 vs f64 sums), so the bitwise checks tell them apart.
    const s = randomSkin(99, 2000, 4, 50);
    expect(Array.from(skinWith(skinner!, s, false).positions)).not.toEqual(
      Array.from(skinWith('js', s, false).positions),
    );
  });
});

describe('the committed kernel module', () => {
  it('equals a fresh assembly of lbsKernel.wat', async () => {
    const bytes = await assembleLbsKernel();
    expect(readFileSync(MODULE_FILE, 'utf8')).toBe(renderKernelModule(bytes));
    expect(WebAssembly.validate(bytes)).toBe(true);
  });
});
