// Plays clips into a pose over time: play, pause, seek, loop or clamp, any speed, crossfades.
import type { Pose } from '../pose/pose';
import { prepareMorphWeights, sampleClip, type ClipBinding, type PoseChannels } from './binding';
import { blendPoses, copyPose } from './blend';
import { AnimationError } from './errors';

/** At the ends of a clip: wrap around, or hold the end frame and stop. */
export type PlayMode = 'loop' | 'clamp';

/** A clip binding with its own play head. */
interface Layer {
  binding: ClipBinding;
  time: number;
}

function emptyChannels(like: PoseChannels): PoseChannels {
  const n = like.layout.count;
  const morphWeights = new Map<number, Float32Array>();
  for (const [bone, weights] of like.morphWeights) morphWeights.set(bone, new Float32Array(weights.length));
  return {
    layout: like.layout,
    translations: new Float32Array(3 * n),
    rotations: new Float32Array(4 * n),
    scales: new Float32Array(3 * n),
    morphWeights,
  };
}

/**
 * Writes the animation of its current clip into one pose every `update(dt)`: each update resets
 * the pose to rest and samples the clip at the play head, so bones the clip leaves alone stay at
 * rest. During a crossfade the old clip keeps playing and its pose is blended into the new one's.
 * Bindings are stateful (their key cursors), so give every player its own. An update creates no
 * objects or arrays; `play` with a new clip and `crossfade` may (setup).
 */
export class Player {
  /** Seconds of clip time per second of `update` time; negative plays backwards. */
  speed = 1;
  mode: PlayMode = 'loop';
  private layer: Layer | null = null;
  /** The clip being faded out, and the fade's progress in seconds of update time. */
  private fadingOut: Layer | null = null;
  private fadeElapsed = 0;
  private fadeDuration = 0;
  private running = false;
  private readonly scratchFrom: PoseChannels;
  private readonly scratchTo: PoseChannels;
  /** Morph weight arrays this player added to the pose: Pose.resetToRest does not know them, we zero them. */
  private readonly addedMorphWeights: Float32Array[] = [];

  constructor(
    readonly pose: Pose,
    clip: ClipBinding | null = null,
  ) {
    this.scratchFrom = emptyChannels(pose);
    this.scratchTo = emptyChannels(pose);
    if (clip) this.setClip(clip);
  }

  get clip(): ClipBinding | null {
    return this.layer?.binding ?? null;
  }

  /** Play head of the current clip, in seconds. */
  get time(): number {
    return this.layer?.time ?? 0;
  }

  get playing(): boolean {
    return this.running;
  }

  /** Share of the new clip in the pose: below 1 while a crossfade runs. */
  get fadeWeight(): number {
    return this.fadingOut ? this.fadeElapsed / this.fadeDuration : 1;
  }

  /**
   * Starts playing; with a clip other than the current one, switches to it (no fade) from its
   * start (its end when the speed is negative). A clamped clip that has finished plays again.
   */
  play(clip?: ClipBinding): this {
    if (clip && clip !== this.layer?.binding) this.setClip(clip);
    const layer = this.layer;
    if (layer && this.mode === 'clamp') {
      const duration = layer.binding.clip.duration;
      if (this.speed > 0 && layer.time >= duration) layer.time = 0;
      if (this.speed < 0 && layer.time <= 0) layer.time = duration;
    }
    this.running = layer !== null;
    return this.evaluate();
  }

  pause(): this {
    this.running = false;
    return this;
  }

  /** Moves the play head (wrapped or clamped to the clip) and writes the pose. */
  setTime(time: number): this {
    if (this.layer) this.layer.time = this.wrap(this.layer.binding, time);
    return this.evaluate();
  }

  /**
   * Fades from the current clip to `to` over `duration` seconds of update time. The new clip
   * starts at `startTime` (default 0); the old one keeps playing until the fade is over.
   */
  crossfade(to: ClipBinding, duration: number, startTime = 0): this {
    const from = this.layer;
    this.setClip(to);
    this.layer!.time = this.wrap(to, startTime);
    if (from && duration > 0 && from.binding !== to) {
      this.prepareMorphWeights(from.binding);
      this.fadingOut = from;
      this.fadeElapsed = 0;
      this.fadeDuration = duration;
    }
    return this.evaluate();
  }

  /** Advances by `dt` seconds when playing (the fade advances with it) and writes the pose. */
  update(dt: number): this {
    if (this.running && this.layer) {
      const step = dt * this.speed;
      const layer = this.layer;
      layer.time = this.advance(layer.binding, layer.time, step);
      if (this.fadingOut) {
        this.fadingOut.time = this.advance(this.fadingOut.binding, this.fadingOut.time, step);
        this.fadeElapsed += Math.abs(dt);
        if (this.fadeElapsed >= this.fadeDuration) this.fadingOut = null;
      }
      if (this.mode === 'clamp' && !this.fadingOut && this.atEnd(layer)) this.running = false;
    }
    return this.evaluate();
  }

  /** Writes the pose for the current play heads (update and setTime do it for you). */
  evaluate(): this {
    const { pose, layer, fadingOut, addedMorphWeights } = this;
    pose.resetToRest();
    for (let i = 0; i < addedMorphWeights.length; i++) addedMorphWeights[i].fill(0);
    if (!layer) return this;
    if (!fadingOut) {
      sampleClip(layer.binding, layer.time, pose);
      return this;
    }
    const { scratchFrom, scratchTo } = this;
    copyPose(pose, scratchFrom);
    copyPose(pose, scratchTo);
    sampleClip(fadingOut.binding, fadingOut.time, scratchFrom);
    sampleClip(layer.binding, layer.time, scratchTo);
    blendPoses(scratchFrom, scratchTo, this.fadeWeight, pose);
    return this;
  }

  private setClip(binding: ClipBinding): void {
    if (binding.layout !== this.pose.layout) {
      throw new AnimationError(
        'layout-mismatch',
        `clip "${binding.clip.name}" was compiled for another skeleton than the pose's`,
      );
    }
    this.prepareMorphWeights(binding);
    this.layer = { binding, time: this.speed < 0 ? binding.clip.duration : 0 };
    this.fadingOut = null;
  }

  /** Gives the pose (and the scratch poses) the morph weight arrays the clip animates. */
  private prepareMorphWeights(binding: ClipBinding): void {
    const before = new Set(this.pose.morphWeights.keys());
    prepareMorphWeights(binding, this.pose);
    for (const [bone, weights] of this.pose.morphWeights) if (!before.has(bone)) this.addedMorphWeights.push(weights);
    this.ensureScratch();
  }

  /** The scratch poses need a morph weight array wherever the pose has one. */
  private ensureScratch(): void {
    for (const [bone, weights] of this.pose.morphWeights) {
      for (const scratch of [this.scratchFrom, this.scratchTo]) {
        if (scratch.morphWeights.get(bone)?.length !== weights.length) {
          scratch.morphWeights.set(bone, new Float32Array(weights.length));
        }
      }
    }
  }

  private advance(binding: ClipBinding, time: number, step: number): number {
    return this.wrap(binding, time + step);
  }

  private wrap(binding: ClipBinding, time: number): number {
    const duration = binding.clip.duration;
    if (this.mode === 'clamp' || duration <= 0) return Math.min(Math.max(time, 0), duration);
    const wrapped = time % duration;
    return wrapped < 0 ? wrapped + duration : wrapped;
  }

  private atEnd(layer: Layer): boolean {
    const duration = layer.binding.clip.duration;
    return (this.speed > 0 && layer.time >= duration) || (this.speed < 0 && layer.time <= 0) || duration <= 0;
  }
}
