import type { Interpolation, Track } from './clip.types';
import { trackComponents } from './clip';
import { KeyCursor } from './keyCursor';
import { copyValue, hermiteValues, lerpValues, normalizeQuatAt, slerpValues } from './interpolate';

/**
 * Samples one track at any time: finds the keys (through a cursor that makes sequential sampling
 * cheap) and interpolates them as glTF says. Before the first and after the last key it holds the
 * end value. It keeps only the cursor as state, so it allocates nothing per sample.
 */
export class TrackSampler {
  /** Floats written per sample. */
  readonly components: number;
  private readonly times: Float32Array;
  private readonly values: Float32Array;
  private readonly interpolation: Interpolation;
  private readonly isRotation: boolean;
  private readonly cursor: KeyCursor;
  /** Floats per stored key: components, or 3 × components for CUBICSPLINE (in, value, out). */
  private readonly keyStride: number;
  /** Offset of the value inside a stored key (past the in-tangent for CUBICSPLINE). */
  private readonly valueOffset: number;

  constructor(track: Track) {
    this.components = trackComponents(track);
    this.times = track.times;
    this.values = track.values;
    this.interpolation = track.interpolation;
    this.isRotation = track.path === 'rotation';
    this.cursor = new KeyCursor(track.times);
    const cubic = track.interpolation === 'CUBICSPLINE';
    this.keyStride = cubic ? 3 * this.components : this.components;
    this.valueOffset = cubic ? this.components : 0;
  }

  /** Writes the value at `time` (seconds) to out[offset .. offset + components). */
  sample(time: number, out: Float32Array, offset: number): void {
    const { times, values, components, keyStride, valueOffset } = this;
    const k = this.cursor.seek(time);
    if (k < 0 || k === times.length - 1 || this.interpolation === 'STEP') {
      copyValue(values, Math.max(k, 0) * keyStride + valueOffset, components, out, offset);
      return;
    }
    const dt = times[k + 1] - times[k];
    const u = (time - times[k]) / dt;
    if (this.interpolation === 'CUBICSPLINE') {
      hermiteValues(values, k, components, u, dt, out, offset);
      if (this.isRotation) normalizeQuatAt(out, offset);
    } else if (this.isRotation) {
      slerpValues(values, k * keyStride, (k + 1) * keyStride, u, out, offset);
    } else {
      lerpValues(values, k * keyStride, (k + 1) * keyStride, components, u, out, offset);
    }
  }
}
