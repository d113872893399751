// Clip layers: other clips played over a base clip at once, each with a weight and an optional bone mask, as an
// override (the layer's pose replaces the base's, slerped by the weight) or additive (the layer's difference from
// rest is added on top: a wave over a walk). glTF has no layers, so `bakeLayers` turns the stack into one clip.
import type { SkeletonLayout } from '../rig/layout';
import { compileClip, sampleClip, type ClipBinding, type PoseChannels } from './binding';
import { createClip } from './clip';
import type { Clip, Track, TrackPath } from './clip.types';
import { AnimationError } from './errors';
import { slerpBetween } from './interpolate';
import { continuousRotations } from './continuity';

export type LayerMode = 'override' | 'additive';

export interface ClipLayer {
  readonly clip: Clip;
  readonly mode: LayerMode;
  /** 0 (no effect) … 1 (the whole layer). */
  readonly weight: number;
  /** Only these bones take the layer (a wave on the upper body); every bone the layer animates when absent. */
  readonly mask?: readonly string[] | null;
}

/** Layer channels: translations, rotations and scales of one skeleton, without morph weights. */
interface Channels {
  readonly translations: Float32Array;
  readonly rotations: Float32Array;
  readonly scales: Float32Array;
}

/**
 * out = base with `layer` over it by `weight`, override: slerp/lerp from base towards the layer, on the bones whose
 * `affected` flag is 1. `out` may be `base`. Allocates nothing.
 */
export function overrideLayer(
  base: Channels,
  layer: Channels,
  affected: Uint8Array,
  weight: number,
  out: Channels,
): void {
  for (let b = 0; b < affected.length; b++) {
    if (!affected[b]) continue;
    for (let k = 3 * b; k < 3 * b + 3; k++) {
      out.translations[k] = base.translations[k] + (layer.translations[k] - base.translations[k]) * weight;
      out.scales[k] = base.scales[k] + (layer.scales[k] - base.scales[k]) * weight;
    }
    slerpBetween(base.rotations, 4 * b, layer.rotations, 4 * b, weight, out.rotations, 4 * b);
  }
}

const IDENTITY = new Float32Array([0, 0, 0, 1]);

/**
 * out = base plus the layer's difference from rest, by `weight`, on the bones flagged in `affected`:
 * rotation base · slerp(1, rest⁻¹ · layer, weight) (the delta in the bone's rest frame, as Blender's pose values),
 * translation base + weight · (layer − rest), scale base · lerp(1, layer / rest, weight). A layer at rest changes
 * nothing. `out` may be `base`; `scratch` holds 8 floats. Allocates nothing.
 */
export function additiveLayer(
  base: Channels,
  layer: Channels,
  rest: SkeletonLayout,
  affected: Uint8Array,
  weight: number,
  out: Channels,
  scratch: Float32Array = new Float32Array(8),
): void {
  const { restTranslations: rt, restRotations: rr, restScales: rs } = rest;
  for (let b = 0; b < affected.length; b++) {
    if (!affected[b]) continue;
    for (let k = 3 * b; k < 3 * b + 3; k++) {
      out.translations[k] = base.translations[k] + weight * (layer.translations[k] - rt[k]);
      const ratio = rs[k] === 0 ? 1 : layer.scales[k] / rs[k];
      out.scales[k] = base.scales[k] * (1 + weight * (ratio - 1));
    }
    const o = 4 * b;
    // delta = conj(rest) · layer (rest rotations are unit quaternions).
    const ax = -rr[o],
      ay = -rr[o + 1],
      az = -rr[o + 2],
      aw = rr[o + 3];
    const bx = layer.rotations[o],
      by = layer.rotations[o + 1],
      bz = layer.rotations[o + 2],
      bw = layer.rotations[o + 3];
    scratch[0] = aw * bx + ax * bw + ay * bz - az * by;
    scratch[1] = aw * by - ax * bz + ay * bw + az * bx;
    scratch[2] = aw * bz + ax * by - ay * bx + az * bw;
    scratch[3] = aw * bw - ax * bx - ay * by - az * bz;
    slerpBetween(IDENTITY, 0, scratch, 0, weight, scratch, 4);
    const cx = base.rotations[o],
      cy = base.rotations[o + 1],
      cz = base.rotations[o + 2],
      cw = base.rotations[o + 3];
    const dx = scratch[4],
      dy = scratch[5],
      dz = scratch[6],
      dw = scratch[7];
    out.rotations[o] = cw * dx + cx * dw + cy * dz - cz * dy;
    out.rotations[o + 1] = cw * dy - cx * dz + cy * dw + cz * dx;
    out.rotations[o + 2] = cw * dz + cx * dy - cy * dx + cz * dw;
    out.rotations[o + 3] = cw * dw - cx * dx - cy * dy - cz * dz;
  }
}

/** One layer compiled for a layout: its binding, its own pose channels, and which bones it may change. */
interface CompiledLayer {
  readonly spec: ClipLayer;
  readonly binding: ClipBinding;
  readonly pose: PoseChannels;
  readonly affected: Uint8Array;
}

/** The time a layer plays at: layers shorter than the base loop over their own length. */
function layerTime(clip: Clip, time: number): number {
  return clip.duration > 0 && time > clip.duration ? time % clip.duration : time;
}

/**
 * A base clip with layers over it, compiled once for one skeleton layout; `sample` writes the layered pose at a
 * time into a pose without allocating. Bad input (a weight that is not a number in 0..1, a mask naming no bone)
 * is refused with an AnimationError when built, never while sampling.
 */
export class LayeredSampler {
  private readonly base: ClipBinding | null;
  private readonly layers: readonly CompiledLayer[];
  private readonly scratch = new Float32Array(8);

  constructor(
    readonly layout: SkeletonLayout,
    base: Clip | null,
    layers: readonly ClipLayer[],
  ) {
    this.base = base ? compileClip(base, layout) : null;
    this.layers = layers.map((spec, i) => compileLayer(spec, i, layout));
  }

  /** The base clip then every layer, in order, at `time` (seconds). Bones nothing animates are left as they are. */
  sample(time: number, pose: PoseChannels): void {
    if (this.base) sampleClip(this.base, time, pose);
    for (const layer of this.layers) {
      const p = layer.pose;
      p.translations.set(this.layout.restTranslations);
      p.rotations.set(this.layout.restRotations);
      p.scales.set(this.layout.restScales);
      sampleClip(layer.binding, layerTime(layer.spec.clip, time), p);
      if (layer.spec.mode === 'override') overrideLayer(pose, p, layer.affected, layer.spec.weight, pose);
      else additiveLayer(pose, p, this.layout, layer.affected, layer.spec.weight, pose, this.scratch);
    }
  }

  /** The bones and paths the base or a layer animates (what a bake must key). */
  animated(): Map<number, Set<TrackPath>> {
    const paths = new Map<number, Set<TrackPath>>();
    const add = (bone: number, path: TrackPath) => {
      let set = paths.get(bone);
      if (!set) paths.set(bone, (set = new Set()));
      set.add(path);
    };
    for (const t of this.base?.tracks ?? []) if (t.path !== 'weights') add(t.bone, t.path);
    for (const layer of this.layers)
      for (const t of layer.binding.tracks) if (t.path !== 'weights' && layer.affected[t.bone]) add(t.bone, t.path);
    return paths;
  }
}

function compileLayer(spec: ClipLayer, index: number, layout: SkeletonLayout): CompiledLayer {
  const label = `layer ${index} ("${spec.clip?.name}")`;
  if (spec.mode !== 'override' && spec.mode !== 'additive')
    throw new AnimationError('bad-value', `${label}: mode "${String(spec.mode)}" is not override or additive`, index);
  if (!(spec.weight >= 0 && spec.weight <= 1))
    throw new AnimationError('bad-value', `${label}: weight ${spec.weight} is not in 0..1`, index);
  const binding = compileClip(spec.clip, layout);
  const affected = new Uint8Array(layout.count);
  for (const t of binding.tracks) affected[t.bone] = 1;
  if (spec.mask) {
    const masked = new Uint8Array(layout.count);
    for (const name of spec.mask) {
      const bone = layout.indexOf(name);
      if (bone < 0) throw new AnimationError('bad-value', `${label}: the mask names no bone "${name}"`, index);
      masked[bone] = 1;
    }
    for (let b = 0; b < layout.count; b++) affected[b] &= masked[b];
  }
  const n = layout.count;
  const pose: PoseChannels = {
    layout,
    translations: new Float32Array(3 * n),
    rotations: new Float32Array(4 * n),
    scales: new Float32Array(3 * n),
    morphWeights: new Map(),
  };
  return { spec, binding, pose, affected };
}

export interface BakeLayersOptions {
  /** Samples per second (the timeline's frame rate). */
  readonly fps: number;
  readonly name: string;
}

/** Beyond this many frames a bake is refused rather than filling memory. */
const MAX_LAYER_BAKE_FRAMES = 1_000_000;

/**
 * The layered animation as one plain clip: every bone and path the base or a layer animates, sampled as LINEAR keys
 * on each frame of the base clip's length (and its last instant), so any glTF engine plays what the layers showed.
 * The base's morph weight tracks are kept as they are (layers do not blend morph weights).
 */
export function bakeLayers(
  layout: SkeletonLayout,
  base: Clip,
  layers: readonly ClipLayer[],
  options: BakeLayersOptions,
): Clip {
  const { fps } = options;
  if (!(fps > 0 && fps <= 1000)) throw new AnimationError('bad-value', `bake: ${fps} frames per second`);
  const duration = Math.max(base.duration, ...layers.map((l) => l.clip.duration));
  const frames = Math.floor(duration * fps + 1e-6) + 1;
  if (frames > MAX_LAYER_BAKE_FRAMES) throw new AnimationError('bad-value', `bake: ${frames} frames is too many`);
  const times: number[] = [];
  for (let f = 0; f < frames; f++) times.push(Math.fround(f / fps));
  if (duration - times[times.length - 1] > 1e-6) times.push(Math.fround(duration));

  const sampler = new LayeredSampler(layout, base, layers);
  const n = layout.count;
  const pose: PoseChannels = {
    layout,
    translations: new Float32Array(3 * n),
    rotations: new Float32Array(4 * n),
    scales: new Float32Array(3 * n),
    morphWeights: new Map(),
  };
  const animated = [...sampler.animated()].sort((a, b) => a[0] - b[0]);
  const values = animated.map(([, paths]) => ({
    translation: paths.has('translation') ? new Float32Array(3 * times.length) : null,
    rotation: paths.has('rotation') ? new Float32Array(4 * times.length) : null,
    scale: paths.has('scale') ? new Float32Array(3 * times.length) : null,
  }));
  times.forEach((time, k) => {
    pose.translations.set(layout.restTranslations);
    pose.rotations.set(layout.restRotations);
    pose.scales.set(layout.restScales);
    sampler.sample(time, pose);
    animated.forEach(([bone], a) => {
      const v = values[a];
      v.translation?.set(pose.translations.subarray(3 * bone, 3 * bone + 3), 3 * k);
      v.scale?.set(pose.scales.subarray(3 * bone, 3 * bone + 3), 3 * k);
      if (v.rotation) {
        const q = pose.rotations.subarray(4 * bone, 4 * bone + 4);
        const length = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
        for (let c = 0; c < 4; c++) v.rotation[4 * k + c] = q[c] / length;
      }
    });
  });
  const keyTimes = new Float32Array(times);
  const tracks: Track[] = [];
  animated.forEach(([bone], a) => {
    for (const path of ['translation', 'rotation', 'scale'] as const) {
      const data = values[a][path];
      if (data && path === 'rotation') continuousRotations(data);
      if (data)
        tracks.push({ target: layout.names[bone], path, interpolation: 'LINEAR', times: keyTimes, values: data });
    }
  });
  for (const t of base.tracks) if (t.path === 'weights') tracks.push(t);
  return createClip(options.name, tracks, Math.max(duration, keyTimes[keyTimes.length - 1]));
}
