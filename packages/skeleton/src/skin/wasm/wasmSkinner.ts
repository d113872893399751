// Owns the WebAssembly memory and instance of the SIMD LBS kernel (lbsKernel.wat) and moves data in
// and out of it. Wasm can only read its own memory, so per skin (SkinWeights) the joints and weights
// are copied in once and stay resident, keyed by the weights array's identity. Two ways to call it:
// - skinLinear (skinLinear's contract in cpuSkinning.ts) copies the skin matrices and the rest
//   positions/normals in per call (positions may be a morphed buffer rewritten in place every frame) and
//   the results out;
// - residentSkin hands out a ResidentSkin whose input and output arrays are views on wasm memory: the
//   caller writes positions there (or leaves them) and reads the results there, so a call copies only the
//   skin matrices (64 bytes per joint). At 100k vertices the two copies cost about as much as the kernel.
// The relaxed-SIMD build (fused multiply-add) is used where the engine validates it, else plain SIMD.
// Views on the memory are made once per skin and per memory growth, so a steady-state call allocates
// nothing.
import type { SkinWeights } from '../../mesh/mesh.types';
import { lbsKernelBase64 } from './lbsKernel.wasm';
import { lbsKernelRelaxedBase64 } from './lbsKernelRelaxed.wasm';

type LbsKernel = (
  count: number,
  groups: number,
  matrices: number,
  jointCount: number,
  joints: number,
  weights: number,
  positions: number,
  normals: number,
  outPositions: number,
  outNormals: number,
) => void;

const PAGE = 65536;
/** Matrix slots for every index a Uint16 joint can hold, so that no joint index reads outside them. */
const MATRIX_SLOTS = 65536;
const MATRIX_BYTES = MATRIX_SLOTS * 64;
/** Resident skin data beyond this is dropped (all of it) before more is added. */
const RESIDENT_BUDGET = 256 * 1024 * 1024;

/** One skin's region of wasm memory: byte offsets, and views on the per-call arrays. */
interface Resident {
  readonly joints: Uint16Array;
  readonly vertexCount: number;
  readonly influences: 4 | 8;
  readonly jointsAt: number;
  readonly weightsAt: number;
  readonly positionsAt: number;
  readonly normalsAt: number;
  readonly outPositionsAt: number;
  readonly outNormalsAt: number;
  buffer: ArrayBuffer | null;
  /** False once clear() has given its memory back: a ResidentSkin on it refuses to run. */
  alive: boolean;
  positions: Float32Array;
  normals: Float32Array;
  outPositions: Float32Array;
  outNormals: Float32Array;
}

const align16 = (n: number): number => (n + 15) & ~15;

function decodeBase64(text: string): Uint8Array<ArrayBuffer> {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/** Which kernel build to instantiate: relaxed SIMD where valid (the default), or plain SIMD. */
export interface WasmSkinnerOptions {
  readonly relaxed?: boolean;
}

/**
 * One skin's vertex arrays living in wasm memory. Write rest (or morphed) positions and normals into
 * `positions`/`normals` once or whenever they change, call skin(), read `outPositions`/`outNormals`.
 * The views are fresh on each read of the property (memory growth detaches old views): do not keep them
 * across a call that may add another skin.
 */
export class ResidentSkin {
  /** @internal */
  constructor(
    private readonly skinner: WasmSkinner,
    private readonly r: Resident,
    readonly influences: 4 | 8,
  ) {}

  get vertexCount(): number {
    return this.r.vertexCount;
  }
  get positions(): Float32Array {
    return this.skinner.views(this.r).positions;
  }
  get normals(): Float32Array {
    return this.skinner.views(this.r).normals;
  }
  get outPositions(): Float32Array {
    return this.skinner.views(this.r).outPositions;
  }
  get outNormals(): Float32Array {
    return this.skinner.views(this.r).outNormals;
  }

  /**
   * Skins the resident positions (and normals when `withNormals`) by `skinMatrices` into the resident
   * outputs. False, having written nothing, when the skin was dropped (WasmSkinner.clear) or the
   * matrices are too many.
   */
  skin(skinMatrices: Float32Array, withNormals: boolean): boolean {
    if (!this.r.alive || skinMatrices.length > MATRIX_SLOTS * 16) return false;
    this.skinner.run(this.r, skinMatrices, withNormals);
    return true;
  }
}

export class WasmSkinner {
  /** Whether this instance runs the relaxed-SIMD (fused multiply-add) build. */
  readonly relaxed: boolean;
  private readonly memory: WebAssembly.Memory;
  private readonly kernel: LbsKernel;
  private residents = new WeakMap<Float32Array, Resident>();
  /** Every live resident, so that clear() can mark them dropped. */
  private all: Resident[] = [];
  private top = MATRIX_BYTES;
  private buffer: ArrayBuffer;
  private heap: Float32Array;

  private constructor(instance: WebAssembly.Instance, relaxed: boolean) {
    this.relaxed = relaxed;
    this.memory = instance.exports.memory as WebAssembly.Memory;
    this.kernel = instance.exports.skinLinear as LbsKernel;
    this.memory.grow(MATRIX_BYTES / PAGE);
    this.buffer = this.memory.buffer;
    this.heap = new Float32Array(this.buffer);
  }

  /**
   * A skinner, or null where WebAssembly or its SIMD proposal is unavailable or compiling is forbidden
   * (a Content-Security-Policy without 'wasm-unsafe-eval'). The module is under 1 KB, small enough
   * for synchronous compilation on a browser's main thread. Relaxed SIMD is tried first (Chromium 114+,
   * Node 22+), unless `options.relaxed` is false.
   */
  static create(options: WasmSkinnerOptions = {}): WasmSkinner | null {
    if (typeof WebAssembly === 'undefined') return null;
    const builds = options.relaxed === false ? [false] : [true, false];
    for (const relaxed of builds) {
      try {
        const bytes = decodeBase64(relaxed ? lbsKernelRelaxedBase64 : lbsKernelBase64);
        if (!WebAssembly.validate(bytes)) continue;
        return new WasmSkinner(new WebAssembly.Instance(new WebAssembly.Module(bytes)), relaxed);
      } catch {
        // This build cannot be compiled here (CSP, or no SIMD): try the next one.
      }
    }
    return null;
  }

  /**
   * The resident arrays of `weights`' skin over `vertexCount` vertices (made on first use; its positions
   * and normals hold whatever was there: write them before the first skin()), or null when the weights do not fit `vertexCount` or memory cannot grow.
   */
  residentSkin(weights: SkinWeights, vertexCount: number): ResidentSkin | null {
    if (weights.weights.length !== vertexCount * weights.influences || weights.joints.length !== weights.weights.length)
      return null;
    const r = this.resident(weights, vertexCount);
    return r && new ResidentSkin(this, r, weights.influences);
  }

  /**
   * skinLinear's contract (see cpuSkinning.ts). Returns false, having written nothing, when it cannot
   * take the input (positions and weights disagree on the vertex count, or memory cannot grow).
   */
  skinLinear(
    positions: Float32Array,
    normals: Float32Array | null,
    weights: SkinWeights,
    skinMatrices: Float32Array,
    outPositions: Float32Array,
    outNormals: Float32Array | null,
  ): boolean {
    const vertexCount = positions.length / 3;
    if (weights.weights.length !== vertexCount * weights.influences || weights.joints.length !== weights.weights.length)
      return false;
    if (skinMatrices.length > MATRIX_SLOTS * 16) return false;
    const r = this.resident(weights, vertexCount);
    if (!r) return false;
    this.views(r);
    const withNormals = normals !== null && outNormals !== null;
    r.positions.set(positions);
    if (withNormals) r.normals.set(normals);
    this.run(r, skinMatrices, withNormals);
    outPositions.set(r.outPositions);
    if (withNormals) outNormals.set(r.outNormals);
    return true;
  }

  /** @internal The kernel over `r`'s resident arrays; the matrices are copied to slot 0. */
  run(r: Resident, skinMatrices: Float32Array, withNormals: boolean): void {
    this.heap.set(skinMatrices, 0);
    this.kernel(
      r.vertexCount,
      r.influences >> 2,
      0,
      skinMatrices.length >> 4,
      r.jointsAt,
      r.weightsAt,
      r.positionsAt,
      withNormals ? r.normalsAt : 0,
      r.outPositionsAt,
      r.outNormalsAt,
    );
  }

  /** Drops every resident skin (the next call per skin copies its joints and weights in again). */
  clear(): void {
    for (const r of this.all) r.alive = false;
    this.all = [];
    this.residents = new WeakMap();
    this.top = MATRIX_BYTES;
  }

  private resident(weights: SkinWeights, vertexCount: number): Resident | null {
    const known = this.residents.get(weights.weights);
    if (
      known &&
      known.joints === weights.joints &&
      known.vertexCount === vertexCount &&
      known.influences === weights.influences
    )
      return known;
    const inf = weights.influences;
    // Each vec3 output is written 16 bytes at a time: 4 spare bytes after it (align16 of 12n + 4).
    const vec3Bytes = align16(12 * vertexCount + 4);
    const sizes = [
      align16(2 * inf * vertexCount),
      align16(4 * inf * vertexCount),
      vec3Bytes,
      vec3Bytes,
      vec3Bytes,
      vec3Bytes,
    ];
    const size = sizes.reduce((a, b) => a + b, 0);
    if (this.top + size - MATRIX_BYTES > RESIDENT_BUDGET) this.clear();
    if (!this.reserve(this.top + size)) return null;
    let at = this.top;
    const offsets = sizes.map((s) => ((at += s), at - s));
    this.top = at;
    const r: Resident = {
      joints: weights.joints,
      vertexCount,
      influences: inf,
      jointsAt: offsets[0],
      weightsAt: offsets[1],
      positionsAt: offsets[2],
      normalsAt: offsets[3],
      outPositionsAt: offsets[4],
      outNormalsAt: offsets[5],
      buffer: null,
      alive: true,
      positions: this.heap,
      normals: this.heap,
      outPositions: this.heap,
      outNormals: this.heap,
    };
    new Uint16Array(this.buffer, r.jointsAt, weights.joints.length).set(weights.joints);
    this.heap.set(weights.weights, r.weightsAt >> 2);
    this.residents.set(weights.weights, r);
    this.all.push(r);
    return r;
  }

  /** Grows the memory to at least `bytes`; false when the engine refuses. */
  private reserve(bytes: number): boolean {
    const have = this.memory.buffer.byteLength;
    if (bytes > have) {
      try {
        this.memory.grow(Math.ceil((bytes - have) / PAGE));
      } catch {
        return false;
      }
    }
    if (this.buffer !== this.memory.buffer) {
      this.buffer = this.memory.buffer;
      this.heap = new Float32Array(this.buffer);
    }
    return true;
  }

  /** @internal `r` with its views on the current memory buffer (remade after growth). */
  views(r: Resident): Resident {
    if (r.buffer === this.buffer) return r;
    const n = 3 * r.vertexCount;
    r.positions = new Float32Array(this.buffer, r.positionsAt, n);
    r.normals = new Float32Array(this.buffer, r.normalsAt, n);
    r.outPositions = new Float32Array(this.buffer, r.outPositionsAt, n);
    r.outNormals = new Float32Array(this.buffer, r.outNormalsAt, n);
    r.buffer = this.buffer;
    return r;
  }
}
