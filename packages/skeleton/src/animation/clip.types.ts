export type TrackPath = 'translation' | 'rotation' | 'scale' | 'weights';
export type Interpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';

/**
 * Keyframes of one property of one bone, exactly as a glTF animation sampler stores them.
 * `values` holds `components` floats per key (3 for translation/scale, 4 for rotation, the
 * morph target count for weights); for CUBICSPLINE each key holds in-tangent, value,
 * out-tangent (3 * components floats), as glTF lays it out.
 */
export interface Track {
  /** Name of the bone (node) the track animates. */
  readonly target: string;
  readonly path: TrackPath;
  readonly interpolation: Interpolation;
  /** Key times in seconds, strictly increasing. */
  readonly times: Float32Array;
  readonly values: Float32Array;
}

export interface Clip {
  readonly name: string;
  /** Seconds; at least the last key time of every track. */
  readonly duration: number;
  readonly tracks: readonly Track[];
}
