// Motion paths of the selected bones: where each joint goes over the clip, one sample per frame, with the bone's
// own keys marked. Sampled by packages/skeleton's sampleMotionPath on a runtime of its own (the layers included),
// again only when the document, clip, layers, selection or frame rate change; the playhead only moves the bright dot.
import type { MotionPathView } from '@bonework/renderer';
import { RigRuntime, sampleMotionPath, type RigDocument, type RuntimeLayer } from '@bonework/skeleton';

/** Paths for at most this many selected bones. */
export const MAX_PATH_BONES = 16;
/** Samples per path at most (a long clip at a high frame rate is thinned to this). */
const MAX_SAMPLES = 2000;
const COLORS: readonly (readonly [number, number, number])[] = [
  [0.35, 0.85, 1.0],
  [1.0, 0.55, 0.85],
  [0.6, 1.0, 0.45],
  [1.0, 0.7, 0.3],
];

export interface MotionPathInput {
  readonly rig: RigDocument;
  readonly clip: number | null;
  readonly layers: readonly RuntimeLayer[];
  readonly selection: readonly string[];
  readonly fps: number;
}

interface Sampled {
  readonly points: Float32Array;
  readonly keys: Float32Array;
  readonly color: readonly [number, number, number];
  /** Seconds between samples. */
  readonly step: number;
  readonly count: number;
}

export class MotionPaths {
  private last: MotionPathInput | null = null;
  private sampled: readonly Sampled[] = [];
  private shown: readonly MotionPathView[] = [];
  private shownFrame = NaN;
  /** How many times paths were sampled (tests). */
  samples = 0;

  /** The paths for this input at playhead `time`. */
  update(input: MotionPathInput, time: number): readonly MotionPathView[] {
    const last = this.last;
    if (
      !last ||
      last.rig !== input.rig ||
      last.clip !== input.clip ||
      last.layers !== input.layers ||
      last.selection !== input.selection ||
      last.fps !== input.fps
    ) {
      this.last = input;
      this.sampled = this.sample(input);
      this.shownFrame = NaN;
    }
    const step = this.sampled[0]?.step ?? 1;
    const frame = Math.round(time / step);
    if (frame !== this.shownFrame) {
      this.shownFrame = frame;
      this.shown = this.sampled.map((s) => ({
        points: s.points,
        keys: s.keys,
        color: s.color,
        current: frame >= 0 && frame < s.count ? frame : -1,
      }));
    }
    return this.shown;
  }

  private sample({ rig, clip, layers, selection, fps }: MotionPathInput): Sampled[] {
    const source = clip !== null ? rig.clips[clip] : undefined;
    if (!source || !(fps > 0)) return [];
    let runtime: RigRuntime;
    try {
      runtime = new RigRuntime(rig);
    } catch {
      return [];
    }
    const bones = selection
      .map((name) => runtime.layout.indexOf(name))
      .filter((b) => b >= 0)
      .slice(0, MAX_PATH_BONES);
    if (bones.length === 0) return [];
    const frames = Math.floor(source.duration * fps + 1e-6) + 1;
    const count = Math.min(MAX_SAMPLES, Math.max(2, frames));
    const step = frames > MAX_SAMPLES ? source.duration / (count - 1) : 1 / fps;
    const times = Float32Array.from({ length: count }, (_, i) => Math.min(source.duration, i * step));
    const poseAt = (t: number) => void runtime.evaluateLayered(clip, layers, t);
    const points = new Float32Array(3 * bones.length * count);
    try {
      sampleMotionPath(runtime.pose, poseAt, bones, times, points);
    } catch {
      return []; // a clip that cannot play draws no path; the viewport says why
    }
    this.samples++;
    return bones.map((bone, b) => {
      const name = runtime.layout.names[bone];
      const keyTimes = new Set<number>();
      for (const track of source.tracks) if (track.target === name) for (const t of track.times) keyTimes.add(t);
      const sorted = Float32Array.from([...keyTimes].sort((x, y) => x - y));
      const keys = new Float32Array(3 * sorted.length);
      if (sorted.length) sampleMotionPath(runtime.pose, poseAt, [bone], sorted, keys);
      return {
        points: points.subarray(3 * b * count, 3 * (b + 1) * count),
        keys,
        color: COLORS[b % COLORS.length],
        step,
        count,
      };
    });
  }
}
