// The relaxed-SIMD (fused multiply-add) build of the LBS kernel and the resident arrays (inputs and outputs
// living in wasm memory), each held to the JS loop skinLinearJs; the committed relaxed module against a
// fresh assembly; and the lowering of relaxed_madd that makes the plain build from the same source.
// Node 20's V8 has relaxed SIMD behind a flag (Chromium has it on), so this file turns the flag on first.
import { readFileSync } from 'node:fs';
import { setFlagsFromString } from 'node:v8';
import { describe, expect, it } from 'vitest';
import { skinLinearJs } from '../src/index';
import { WasmSkinner } from '../src/skin/wasm/wasmSkinner';
import {
  assembleLbsKernelRelaxed,
  lowerMadd,
  RELAXED_MODULE_FILE,
  renderKernelModule,
} from '../../../scripts/build-wasm-skinning';
import { maxRelDiff, randomSkin, type Skin } from './randomSkin';

setFlagsFromString('--experimental-wasm-relaxed-simd');

function jsSkin(s: Skin, withNormals: boolean) {
  const n = s.positions.length / 3;
  const positions = new Float32Array(3 * n);
  const normals = withNormals ? new Float32Array(3 * n) : null;
  skinLinearJs(s.positions, withNormals ? s.normals : null, s.weights, s.matrices, positions, normals);
  return { positions, normals };
}

describe('the relaxed-SIMD kernel', () => {
  const relaxed = WasmSkinner.create();
  const plain = WasmSkinner.create({ relaxed: false });

  it('is chosen where the engine validates relaxed SIMD, and the plain build can still be asked for', () => {
    expect(relaxed?.relaxed).toBe(true);
    expect(plain?.relaxed).toBe(false);
  });

  for (const influences of [4, 8] as const) {
    it(`agrees with the JS loop to 1e-5 on random skins, ${influences} influences, with normals`, () => {
      for (const [seed, vertexCount, jointCount] of [
        [1, 1, 3],
        [3, 7, 4],
        [5, 5000, 120],
      ]) {
        const s = randomSkin(seed * 10 + influences, vertexCount, influences, jointCount);
        const positions = new Float32Array(3 * vertexCount);
        const normals = new Float32Array(3 * vertexCount);
        expect(relaxed!.skinLinear(s.positions, s.normals, s.weights, s.matrices, positions, normals)).toBe(true);
        const js = jsSkin(s, true);
        expect(maxRelDiff(positions, js.positions)).toBeLessThan(1e-5);
        expect(maxRelDiff(normals, js.normals!)).toBeLessThan(1e-5);
        expect(maxRelDiff(positions, s.positions)).toBeGreaterThan(0.1);
      }
    });
  }

  it('equals, as committed, a fresh assembly of lbsKernel.wat', async () => {
    const bytes = await assembleLbsKernelRelaxed();
    expect(readFileSync(RELAXED_MODULE_FILE, 'utf8')).toBe(renderKernelModule(bytes, 'lbsKernelRelaxedBase64'));
    expect(WebAssembly.validate(bytes)).toBe(true);
  });
});

describe('lowerMadd', () => {
  it('writes each relaxed_madd, nested ones too, as an add of a product, and leaves the rest alone', () => {
    const wat = '(a (f32x4.relaxed_madd (x) (f32x4.relaxed_madd (p) (q) (r)) (z)) (b))';
    expect(lowerMadd(wat)).toBe('(a (f32x4.add (f32x4.mul (x) (f32x4.add (f32x4.mul (p) (q)) (r))) (z)) (b))');
    expect(lowerMadd('(f32x4.add (x) (y))')).toBe('(f32x4.add (x) (y))');
  });

  it('refuses a relaxed_madd without three operands', () => {
    expect(() => lowerMadd('(f32x4.relaxed_madd (x) (y))')).toThrow(/three operands|not an s-expression/);
  });
});

describe('resident skins', () => {
  for (const build of [true, false]) {
    it(`skin in wasm memory without copies, ${build ? 'relaxed' : 'plain'} build, as the JS loop does`, () => {
      const skinner = WasmSkinner.create({ relaxed: build })!;
      const s = randomSkin(21, 3000, 4, 40);
      const resident = skinner.residentSkin(s.weights, 3000)!;
      resident.positions.set(s.positions);
      resident.normals.set(s.normals);
      expect(resident.skin(s.matrices, true)).toBe(true);
      const js = jsSkin(s, true);
      expect(maxRelDiff(resident.outPositions, js.positions)).toBeLessThan(1e-5);
      expect(maxRelDiff(resident.outNormals, js.normals!)).toBeLessThan(1e-5);

      // The inputs stay: a second pose needs only its matrices.
      const other = randomSkin(22, 1, 4, 40).matrices;
      expect(resident.skin(other, false)).toBe(true);
      const js2 = jsSkin({ ...s, matrices: other }, false);
      expect(maxRelDiff(resident.outPositions, js2.positions)).toBeLessThan(1e-5);
      expect(maxRelDiff(resident.outPositions, js.positions)).toBeGreaterThan(0.01);

      // A big second skin grows the memory: the first one's views follow the new buffer, data kept.
      const big = randomSkin(23, 400_000, 8, 60);
      expect(skinner.residentSkin(big.weights, 400_000)).not.toBeNull();
      expect(Array.from(resident.positions.subarray(0, 30))).toEqual(Array.from(s.positions.subarray(0, 30)));
      expect(resident.skin(s.matrices, false)).toBe(true);
      expect(maxRelDiff(resident.outPositions, js.positions)).toBeLessThan(1e-5);

      // Dropped memory is not skinned into.
      skinner.clear();
      expect(resident.skin(s.matrices, false)).toBe(false);
    });
  }

  it('refuses weights that do not fit the vertex count', () => {
    const s = randomSkin(24, 64, 4, 4);
    expect(WasmSkinner.create()!.residentSkin(s.weights, 65)).toBeNull();
  });
});
