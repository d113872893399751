// Onion skin: the model at frames before and after the playhead, as ghosts for the renderer. A runtime of its own
// (the same RigRuntime the model is drawn with, so the same sampling and skin matrices) is posed at each ghost's
// time and its skin matrices copied out; the renderer skins the mesh with them on the GPU. Nothing is re-sampled
// while the document, clip, layers, time and options stay the same: a still playhead costs no work per frame.
import type { GhostView } from '@bonework/renderer';
import { RigRuntime, type RigDocument, type RuntimeLayer } from '@bonework/skeleton';
import type { OnionSkinOptions } from '../store/uiSlice';

/** Most ghosts on either side: more is unreadable, and each is a draw of every mesh. */
export const MAX_GHOSTS_PER_SIDE = 10;
/** The nearest ghost's opacity; farther ones fade towards 0. */
const NEAREST_OPACITY = 0.5;

interface GhostBuffers {
  world: Float32Array;
  skinMatrices: Float32Array[];
  morphWeights: Map<number, Float32Array>;
  version: number;
  color: [number, number, number];
  opacity: number;
}

/** '#rrggbb' → linear 0..1 RGB (the renderer's colours); a colour that cannot be read is grey. */
export function hexColor(hex: string): [number, number, number] {
  const m = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(hex);
  if (!m) return [0.6, 0.6, 0.6];
  return [parseInt(m[1], 16) / 255, parseInt(m[2], 16) / 255, parseInt(m[3], 16) / 255];
}

/** The ghosts' frame offsets, farthest first (the renderer blends nearer ones over them): −b·step … +a·step. */
export function ghostOffsets(options: OnionSkinOptions): { offset: number; side: 'before' | 'after'; rank: number }[] {
  const count = (n: number) => Math.max(0, Math.min(MAX_GHOSTS_PER_SIDE, Math.floor(n) || 0));
  const step = Math.max(1, Math.floor(options.step) || 1);
  const out: { offset: number; side: 'before' | 'after'; rank: number }[] = [];
  const before = count(options.before);
  const after = count(options.after);
  for (let k = Math.max(before, after); k >= 1; k--) {
    if (k <= before) out.push({ offset: -k * step, side: 'before', rank: k });
    if (k <= after) out.push({ offset: k * step, side: 'after', rank: k });
  }
  return out;
}

export interface OnionSkinInput {
  readonly rig: RigDocument;
  readonly clip: number | null;
  readonly layers: readonly RuntimeLayer[];
  readonly time: number;
  readonly fps: number;
  readonly options: OnionSkinOptions;
}

export class OnionSkin {
  private runtime: RigRuntime | null = null;
  private buffers: GhostBuffers[] = [];
  private last: OnionSkinInput | null = null;
  private ghosts: readonly GhostView[] = [];
  private version = 0;
  /** How many times ghosts were sampled (tests: a still playhead must not re-sample). */
  samples = 0;

  /** The ghosts for this input: the same array as last time when nothing they depend on changed. */
  update(input: OnionSkinInput): readonly GhostView[] {
    const last = this.last;
    if (
      last &&
      last.rig === input.rig &&
      last.clip === input.clip &&
      last.layers === input.layers &&
      last.time === input.time &&
      last.fps === input.fps &&
      last.options === input.options
    )
      return this.ghosts;
    this.last = input;
    const { rig, clip, options } = input;
    if (!options.enabled || clip === null || !rig.clips[clip]) return (this.ghosts = []);
    if (this.runtime?.doc !== rig) {
      this.runtime = new RigRuntime(rig);
      this.buffers = [];
    }
    const runtime = this.runtime;
    const duration = rig.clips[clip].duration;
    const ghosts: GhostView[] = [];
    const offsets = ghostOffsets(options);
    const perSide = { before: 0, after: 0 };
    for (const o of offsets) perSide[o.side] = Math.max(perSide[o.side], o.rank);
    for (const { offset, side, rank } of offsets) {
      const time = input.time + offset / input.fps;
      if (time < -1e-9 || time > duration + 1e-9) continue; // no ghost outside the clip
      try {
        runtime.evaluateLayered(clip, input.layers, time);
      } catch {
        return (this.ghosts = []); // a clip that cannot play shows no ghosts; the viewport says why
      }
      const b = this.buffer(ghosts.length, runtime);
      b.world.set(runtime.pose.world);
      rig.instances.forEach((_, i) => b.skinMatrices[i].set(runtime.skinMatrices(i)));
      for (const [node, weights] of runtime.pose.morphWeights) b.morphWeights.get(node)?.set(weights);
      b.version = ++this.version; // never repeats, even for a new runtime's buffers
      b.color = hexColor(side === 'before' ? options.beforeColor : options.afterColor);
      // Linear fall-off: the nearest ghost at NEAREST_OPACITY, the farthest at a share of it.
      b.opacity = (NEAREST_OPACITY * (perSide[side] - rank + 1)) / perSide[side];
      ghosts.push({ ...b });
    }
    this.samples++;
    return (this.ghosts = ghosts);
  }

  /** Buffers for the n-th ghost of this runtime, made once and reused. */
  private buffer(n: number, runtime: RigRuntime): GhostBuffers {
    return (this.buffers[n] ??= {
      world: new Float32Array(runtime.pose.world.length),
      skinMatrices: runtime.doc.instances.map((_, i) => new Float32Array(runtime.skinMatrices(i).length)),
      morphWeights: new Map([...runtime.pose.morphWeights].map(([node, w]) => [node, new Float32Array(w.length)])),
      version: 0,
      color: [0, 0, 0],
      opacity: 0,
    });
  }
}
