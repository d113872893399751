// CPU skinning over typed arrays: morph targets, linear blend skinning (LBS) and dual-quaternion
// skinning (DQS). Hot loops read and write flat arrays only; nothing is allocated per call
// (DQS keeps a per-joint scratch buffer that grows only when a skin with more joints comes along).
// The inner vertex loops are written out by hand (no gl-matrix calls) because a function call and a
// temporary per vertex would cost more than the arithmetic itself.
import type { SkinWeights } from '../mesh/mesh.types';
import { writeDualQuaternion } from './dualQuaternion';
import { WasmSkinner } from './wasm/wasmSkinner';

/**
 * out = base + Σ weights[t] · targets[t], for one attribute (positions or normals).
 * `targets[t]` is target t's delta array for that attribute, or null when the target does not move it.
 */
export function applyMorphTargets(
  base: Float32Array,
  targets: readonly (Float32Array | null)[],
  weights: ArrayLike<number>,
  out: Float32Array,
): Float32Array {
  if (out !== base) out.set(base);
  const n = base.length;
  for (let t = 0; t < targets.length; t++) {
    const delta = targets[t];
    const w = weights[t] ?? 0;
    if (!delta || w === 0) continue;
    for (let i = 0; i < n; i++) out[i] += w * delta[i];
  }
  return out;
}

/**
 * When skinLinear runs the wasm kernel: a call copies and transposes the skin matrices (64 bytes per
 * joint) in wasm memory, so a small primitive of a large skeleton stays in JS. Measured on Node 20
 * (x64, 4 influences): wasm wins from about 4 vertices with 10 joints, 8 with 100 and 64 with 1,000,
 * and is about 5× faster from a few hundred vertices on (skinning.bench.ts, skinning.kernel.*).
 */
export const WASM_MIN_VERTICES = 8;
export const WASM_MAX_JOINTS_PER_VERTEX = 16;

// Created on first use; null once it is known that this engine cannot run the kernel.
let wasmSkinner: WasmSkinner | null | undefined;

/** Which kernel skinLinear uses for a primitive of `vertexCount` vertices and `jointCount` skin matrices. */
export function linearSkinningKernel(vertexCount: number, jointCount: number): 'wasm' | 'js' {
  if (vertexCount < WASM_MIN_VERTICES || jointCount > WASM_MAX_JOINTS_PER_VERTEX * vertexCount) return 'js';
  wasmSkinner ??= WasmSkinner.create();
  return wasmSkinner ? 'wasm' : 'js';
}

/**
 * Linear blend skinning: p' = (Σ w_k · M_jk) · p, with the blended matrix accumulated per vertex.
 * Normals go through the same blended matrix's 3x3 part and are renormalized (exact for rotation and
 * uniform scale, the usual approximation otherwise). `skinMatrices` holds 16 floats per joint.
 * Runs the WebAssembly SIMD kernel (wasm/lbsKernel.wat, in f32) where the engine has it and the
 * primitive is large enough (linearSkinningKernel), else skinLinearJs; both give the same result to
 * float rounding. The wasm path keeps a copy of each skin's joints and weights, keyed by the weights
 * array: skin data is treated as immutable (every weight operation here returns new arrays).
 */
export function skinLinear(
  positions: Float32Array,
  normals: Float32Array | null,
  weights: SkinWeights,
  skinMatrices: Float32Array,
  outPositions: Float32Array,
  outNormals: Float32Array | null,
): void {
  if (
    linearSkinningKernel(positions.length / 3, skinMatrices.length >> 4) === 'wasm' &&
    wasmSkinner!.skinLinear(positions, normals, weights, skinMatrices, outPositions, outNormals)
  )
    return;
  skinLinearJs(positions, normals, weights, skinMatrices, outPositions, outNormals);
}

/** The JS loop of skinLinear: the fallback where wasm SIMD is missing, and the reference in tests. */
export function skinLinearJs(
  positions: Float32Array,
  normals: Float32Array | null,
  weights: SkinWeights,
  skinMatrices: Float32Array,
  outPositions: Float32Array,
  outNormals: Float32Array | null,
): void {
  const n = positions.length / 3;
  const inf = weights.influences;
  const J = weights.joints;
  const W = weights.weights;
  const M = skinMatrices;
  const withNormals = normals !== null && outNormals !== null;
  for (let v = 0; v < n; v++) {
    const o = v * inf;
    // Blended 3x4 matrix (column-major, rows 0..2 of the four columns).
    let w = W[o];
    let m = J[o] << 4;
    let a0 = w * M[m],
      a1 = w * M[m + 1],
      a2 = w * M[m + 2];
    let a4 = w * M[m + 4],
      a5 = w * M[m + 5],
      a6 = w * M[m + 6];
    let a8 = w * M[m + 8],
      a9 = w * M[m + 9],
      a10 = w * M[m + 10];
    let a12 = w * M[m + 12],
      a13 = w * M[m + 13],
      a14 = w * M[m + 14];
    for (let k = 1; k < inf; k++) {
      w = W[o + k];
      if (w === 0) continue;
      m = J[o + k] << 4;
      a0 += w * M[m];
      a1 += w * M[m + 1];
      a2 += w * M[m + 2];
      a4 += w * M[m + 4];
      a5 += w * M[m + 5];
      a6 += w * M[m + 6];
      a8 += w * M[m + 8];
      a9 += w * M[m + 9];
      a10 += w * M[m + 10];
      a12 += w * M[m + 12];
      a13 += w * M[m + 13];
      a14 += w * M[m + 14];
    }
    const p = 3 * v;
    const x = positions[p],
      y = positions[p + 1],
      z = positions[p + 2];
    outPositions[p] = a0 * x + a4 * y + a8 * z + a12;
    outPositions[p + 1] = a1 * x + a5 * y + a9 * z + a13;
    outPositions[p + 2] = a2 * x + a6 * y + a10 * z + a14;
    if (withNormals) {
      const nx = normals[p],
        ny = normals[p + 1],
        nz = normals[p + 2];
      const tx = a0 * nx + a4 * ny + a8 * nz;
      const ty = a1 * nx + a5 * ny + a9 * nz;
      const tz = a2 * nx + a6 * ny + a10 * nz;
      const len = Math.sqrt(tx * tx + ty * ty + tz * tz);
      const s = len > 0 ? 1 / len : 0;
      outNormals[p] = tx * s;
      outNormals[p + 1] = ty * s;
      outNormals[p + 2] = tz * s;
    }
  }
}

/** Rigid transform of a whole mesh by one matrix (a mesh hanging under a bone without a skin). */
export function transformRigid(
  positions: Float32Array,
  normals: Float32Array | null,
  matrix: ArrayLike<number>,
  outPositions: Float32Array,
  outNormals: Float32Array | null,
): void {
  const a0 = matrix[0],
    a1 = matrix[1],
    a2 = matrix[2];
  const a4 = matrix[4],
    a5 = matrix[5],
    a6 = matrix[6];
  const a8 = matrix[8],
    a9 = matrix[9],
    a10 = matrix[10];
  const a12 = matrix[12],
    a13 = matrix[13],
    a14 = matrix[14];
  const withNormals = normals !== null && outNormals !== null;
  for (let p = 0; p < positions.length; p += 3) {
    const x = positions[p],
      y = positions[p + 1],
      z = positions[p + 2];
    outPositions[p] = a0 * x + a4 * y + a8 * z + a12;
    outPositions[p + 1] = a1 * x + a5 * y + a9 * z + a13;
    outPositions[p + 2] = a2 * x + a6 * y + a10 * z + a14;
    if (withNormals) {
      const nx = normals[p],
        ny = normals[p + 1],
        nz = normals[p + 2];
      const tx = a0 * nx + a4 * ny + a8 * nz;
      const ty = a1 * nx + a5 * ny + a9 * nz;
      const tz = a2 * nx + a6 * ny + a10 * nz;
      const len = Math.sqrt(tx * tx + ty * ty + tz * tz);
      const s = len > 0 ? 1 / len : 0;
      outNormals[p] = tx * s;
      outNormals[p + 1] = ty * s;
      outNormals[p + 2] = tz * s;
    }
  }
}

// Per joint for DQS: unit dual quaternion of the rigid part (8: real xyzw, dual xyzw), then the
// remaining 3x3 "stretch" S_j with M_j = [R_j · S_j | t_j] (9, column-major).
const JOINT_STRIDE = 17;
let jointScratch = new Float64Array(0);

/**
 * Every skin matrix as its rigid part (a unit dual quaternion) and the stretch left of its linear part
 * (see writeDualQuaternion: Kavan et al.'s handling of scale). Returns whether any joint is stretched.
 */
function prepareDualQuaternions(skinMatrices: Float32Array): boolean {
  let stretched = false;
  const count = skinMatrices.length >> 4;
  if (jointScratch.length < count * JOINT_STRIDE) jointScratch = new Float64Array(count * JOINT_STRIDE);
  for (let j = 0; j < count; j++) {
    if (writeDualQuaternion(skinMatrices, 16 * j, jointScratch, j * JOINT_STRIDE, 3)) stretched = true;
  }
  return stretched;
}

/**
 * Dual-quaternion skinning with the antipodality fix (each joint's quaternion is flipped into the
 * hemisphere of the vertex's first influence before blending), so that a bend keeps volume where LBS
 * collapses. Scale and shear are blended linearly before the rigid part (see prepareDualQuaternions).
 * Same arguments as skinLinear.
 */
export function skinDualQuaternion(
  positions: Float32Array,
  normals: Float32Array | null,
  weights: SkinWeights,
  skinMatrices: Float32Array,
  outPositions: Float32Array,
  outNormals: Float32Array | null,
): void {
  // Rigid skin matrices (the usual case) skip the stretch blend; the branch is the same for every vertex.
  const stretched = prepareDualQuaternions(skinMatrices);
  const D = jointScratch;
  const n = positions.length / 3;
  const inf = weights.influences;
  const J = weights.joints;
  const W = weights.weights;
  const withNormals = normals !== null && outNormals !== null;
  for (let v = 0; v < n; v++) {
    const o = v * inf;
    const first = J[o] * JOINT_STRIDE;
    const fx = D[first],
      fy = D[first + 1],
      fz = D[first + 2],
      fw = D[first + 3];
    let rx = 0,
      ry = 0,
      rz = 0,
      rw = 0,
      dx = 0,
      dy = 0,
      dz = 0,
      dw = 0;
    let s0 = 0,
      s1 = 0,
      s2 = 0,
      s3 = 0,
      s4 = 0,
      s5 = 0,
      s6 = 0,
      s7 = 0,
      s8 = 0;
    for (let k = 0; k < inf; k++) {
      const w = W[o + k];
      if (w === 0) continue;
      const j = J[o + k] * JOINT_STRIDE;
      // Antipodality: q and -q are the same rotation; blend the one nearest the first influence.
      const wq = D[j] * fx + D[j + 1] * fy + D[j + 2] * fz + D[j + 3] * fw < 0 ? -w : w;
      rx += wq * D[j];
      ry += wq * D[j + 1];
      rz += wq * D[j + 2];
      rw += wq * D[j + 3];
      dx += wq * D[j + 4];
      dy += wq * D[j + 5];
      dz += wq * D[j + 6];
      dw += wq * D[j + 7];
      if (stretched) {
        s0 += w * D[j + 8];
        s1 += w * D[j + 9];
        s2 += w * D[j + 10];
        s3 += w * D[j + 11];
        s4 += w * D[j + 12];
        s5 += w * D[j + 13];
        s6 += w * D[j + 14];
        s7 += w * D[j + 15];
        s8 += w * D[j + 16];
      }
    }
    if (!stretched) s0 = s4 = s8 = 1;
    const len = Math.sqrt(rx * rx + ry * ry + rz * rz + rw * rw);
    const inv = len > 0 ? 1 / len : 0;
    rx *= inv;
    ry *= inv;
    rz *= inv;
    rw *= inv;
    dx *= inv;
    dy *= inv;
    dz *= inv;
    dw *= inv;
    // Translation of the blended unit dual quaternion: t = 2 · vec(d · conj(r)).
    const tx = 2 * (rw * dx - dw * rx + ry * dz - rz * dy);
    const ty = 2 * (rw * dy - dw * ry + rz * dx - rx * dz);
    const tz = 2 * (rw * dz - dw * rz + rx * dy - ry * dx);

    const p = 3 * v;
    let x = positions[p],
      y = positions[p + 1],
      z = positions[p + 2];
    // Stretch first: (x, y, z) = S · p.
    let sx = s0 * x + s3 * y + s6 * z;
    let sy = s1 * x + s4 * y + s7 * z;
    let sz = s2 * x + s5 * y + s8 * z;
    // Then rotate by r: v' = v + w·c + r×c with c = 2 · (r × v).
    let cx = 2 * (ry * sz - rz * sy),
      cy = 2 * (rz * sx - rx * sz),
      cz = 2 * (rx * sy - ry * sx);
    outPositions[p] = sx + rw * cx + (ry * cz - rz * cy) + tx;
    outPositions[p + 1] = sy + rw * cy + (rz * cx - rx * cz) + ty;
    outPositions[p + 2] = sz + rw * cz + (rx * cy - ry * cx) + tz;
    if (withNormals) {
      x = normals[p];
      y = normals[p + 1];
      z = normals[p + 2];
      sx = s0 * x + s3 * y + s6 * z;
      sy = s1 * x + s4 * y + s7 * z;
      sz = s2 * x + s5 * y + s8 * z;
      cx = 2 * (ry * sz - rz * sy);
      cy = 2 * (rz * sx - rx * sz);
      cz = 2 * (rx * sy - ry * sx);
      const nx = sx + rw * cx + (ry * cz - rz * cy);
      const ny = sy + rw * cy + (rz * cx - rx * cz);
      const nz = sz + rw * cz + (rx * cy - ry * cx);
      const nlen = Math.sqrt(nx * nx + ny * ny + nz * nz);
      const s = nlen > 0 ? 1 / nlen : 0;
      outNormals[p] = nx * s;
      outNormals[p + 1] = ny * s;
      outNormals[p + 2] = nz * s;
    }
  }
}
