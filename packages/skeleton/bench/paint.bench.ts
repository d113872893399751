// Weight painting: one brush dab on a 100k-vertex mesh, end to end: find the vertices under the brush
// (hash grid), update the weights with auto-normalize and the influence limit, and write the changed
// vertices back into the joints/weights arrays the GPU uploads (stroke.live). Median over 400 dabs
// along a helix, one stroke, after a warm-up stroke. No comparable peer runs in-process (three.js has
// no weight painting), so peer is null; the issue's target is a median ≤ 4 ms.
import type { Benchmark, BenchResult } from '../../../scripts/bench-types';
import type { SkinWeights } from '../src/mesh/mesh.types';
import {
  beginStroke,
  buildPaintMirror,
  buildPaintSurface,
  dab,
  endStroke,
  paintableFromSkin,
  reposeSurface,
  type Brush,
  type PaintMirror,
  type PaintSurface,
} from '../src/paint';

const RADIUS = 0.3; // the tube's radius; the body is 2 units tall
const BONES = 8; // per side, along the height: b0.L … b7.L and b0.R … b7.R

/** A closed tube of (around+1)·(rings+1) vertices (the seam column duplicated, as UV seams are). */
function tube(around: number, rings: number): { positions: Float32Array; indices: Uint32Array } {
  const positions = new Float32Array(3 * (around + 1) * (rings + 1));
  const indices = new Uint32Array(6 * around * rings);
  let p = 0;
  for (let r = 0; r <= rings; r++) {
    for (let a = 0; a <= around; a++) {
      const t = (2 * Math.PI * a) / around;
      positions[p++] = RADIUS * Math.sin(t);
      positions[p++] = (2 * r) / rings - 1;
      positions[p++] = RADIUS * Math.cos(t);
    }
  }
  let i = 0;
  for (let r = 0; r < rings; r++) {
    for (let a = 0; a < around; a++) {
      const v = r * (around + 1) + a;
      indices.set([v, v + 1, v + around + 2, v, v + around + 2, v + around + 1], i);
      i += 6;
    }
  }
  return { positions, indices };
}

/** Each vertex on its side's two nearest bones along the height (linear blend), as automatic weights give. */
function tubeSkin(positions: Float32Array): SkinWeights {
  const n = positions.length / 3;
  const joints = new Uint16Array(4 * n);
  const weights = new Float32Array(4 * n);
  for (let v = 0; v < n; v++) {
    const side = positions[3 * v] >= 0 ? 0 : BONES;
    const s = ((positions[3 * v + 1] + 1) / 2) * (BONES - 1);
    const b = Math.min(BONES - 2, Math.floor(s));
    joints[4 * v] = side + b;
    joints[4 * v + 1] = side + b + 1;
    weights[4 * v + 1] = s - b;
    weights[4 * v] = 1 - weights[4 * v + 1];
  }
  return { influences: 4, joints, weights };
}

const jointNames = [
  ...Array.from({ length: BONES }, (_, b) => `b${b}.L`),
  ...Array.from({ length: BONES }, (_, b) => `b${b}.R`),
];

interface Setup {
  readonly surface: PaintSurface;
  readonly skin: SkinWeights;
  readonly mirror: PaintMirror;
  readonly vertexCount: number;
}

let cached: Setup | null = null;
function setup(): Setup {
  if (cached) return cached;
  const { positions, indices } = tube(316, 316);
  cached = {
    surface: buildPaintSurface(positions, indices),
    skin: tubeSkin(positions),
    mirror: buildPaintMirror(positions, jointNames),
    vertexCount: positions.length / 3,
  };
  return cached;
}

/** The k-th dab centre: a helix on the tube's surface (so dabs overlap, as along a stroke). */
function centre(k: number, out: Float32Array): Float32Array {
  const t = k * 0.05;
  out[0] = RADIUS * Math.sin(t);
  out[1] = -0.8 + ((k * 0.004) % 1.6);
  out[2] = RADIUS * Math.cos(t);
  return out;
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[sorted.length >> 1];
}

function run(brush: Brush, withMirror: boolean): BenchResult {
  const { surface, skin, mirror, vertexCount } = setup();
  const weights = paintableFromSkin(skin);
  const settings = { joint: 3, mirror: withMirror ? mirror : null };
  const c = new Float32Array(3);
  const warm = beginStroke(weights, settings);
  for (let k = 0; k < 100; k++) dab(warm, surface, brush, centre(k, c));
  const stroke = beginStroke(weights, settings);
  const times: number[] = [];
  let changed = 0;
  for (let k = 0; k < 400; k++) {
    centre(100 + k, c);
    const start = performance.now();
    const result = dab(stroke, surface, brush, c);
    times.push(performance.now() - start);
    changed += result.vertices.length;
  }
  return {
    ours: median(times),
    peer: null,
    unit: 'ms',
    higherIsBetter: false,
    note: `median of 400 dabs, ${vertexCount} vertices, radius ${brush.radius} (${Math.round(changed / 400)} vertices changed per dab), ${brush.tool}${brush.tool === 'draw' ? `/${brush.blend}` : ''}${withMirror ? ', X-mirror' : ''}, auto-normalize, limit 4; target ≤ 4 ms; no peer`,
  };
}

const draw: Brush = { tool: 'draw', blend: 'add', weight: 1, radius: 0.15, strength: 0.3, falloff: 'smooth' };

/** Rebuilding the grid for a new pose (what painting on an animated, posed mesh costs per pose change). */
function repose(): BenchResult {
  const { surface, vertexCount } = setup();
  const moved = surface.positions.map((x, i) => (i % 3 === 1 ? x * 1.01 : x));
  const times: number[] = [];
  for (let k = 0; k < 60; k++) {
    const start = performance.now();
    reposeSurface(surface, moved);
    times.push(performance.now() - start);
  }
  return {
    ours: median(times.slice(10)),
    peer: null,
    unit: 'ms',
    higherIsBetter: false,
    note: `reposeSurface (grid rebuild), ${vertexCount} vertices, median of 50; no peer`,
  };
}

/** Stroke start and end (copies of the document's skin for before/live/after, and the dab scratch). */
function strokeEnds(): BenchResult {
  const { skin, vertexCount } = setup();
  const weights = paintableFromSkin(skin);
  const times: number[] = [];
  for (let k = 0; k < 60; k++) {
    const start = performance.now();
    endStroke(beginStroke(weights, { joint: 3 }, skin));
    times.push(performance.now() - start);
  }
  return {
    ours: median(times.slice(10)),
    peer: null,
    unit: 'ms',
    higherIsBetter: false,
    note: `beginStroke + endStroke, ${vertexCount} vertices, median of 50; no peer`,
  };
}

export const benchmarks: Benchmark[] = [
  { name: 'paint.dab.100k', run: () => run(draw, false) },
  { name: 'paint.dab.100k.mirror', run: () => run(draw, true) },
  { name: 'paint.dab.100k.smooth', run: () => run({ ...draw, tool: 'smooth', strength: 0.5 }, false) },
  { name: 'paint.grid.100k', run: repose },
  { name: 'paint.stroke.100k', run: strokeEnds },
  { name: 'paint.dab.100k.large', run: () => run({ ...draw, blend: 'mix', weight: 0.5, radius: 0.5 }, false) },
];
