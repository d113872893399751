import type { Track } from './clip.types';
import { trackComponents } from './clip';
import { KeyCursor } from './keyCursor';
import { copyValue, hermiteValues, lerpValues, normalizeQuatAt, slerpValues } from './interpolate';

/** How a sampler blends two keys, decided once per track. */
const enum Mode {
  Step,
  Lerp,
  Slerp,
  Cubic,
  CubicRotation,
}

function modeOf(track: Track): Mode {
  const rotation = track.path === 'rotation';
  switch (track.interpolation) {
    case 'STEP':
      return Mode.Step;
    case 'LINEAR':
      return rotation ? Mode.Slerp : Mode.Lerp;
    case 'CUBICSPLINE':
      return rotation ? Mode.CubicRotation : Mode.Cubic;
  }
}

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
  private readonly mode: Mode;
  private readonly cursor: KeyCursor;
  /** Floats per stored key: components, or 3 × components for CUBICSPLINE (in, value, out). */
  private readonly keyStride: number;
  /** Offset of the value inside a stored key (past the in-tangent for CUBICSPLINE). */
  private readonly valueOffset: number;

  constructor(track: Track) {
    this.components = trackComponents(track);
    this.times = track.times;
    this.values = track.values;
    this.mode = modeOf(track);
    this.cursor = new KeyCursor(track.times);
    const cubic = track.interpolation === 'CUBICSPLINE';
    this.keyStride = cubic ? 3 * this.components : this.components;
    this.valueOffset = cubic ? this.components : 0;
  }

  /** Writes the value at `time` (seconds) to out[offset .. offset + components). */
  sample(time: number, out: Float32Array, offset: number): void {
    const { times, values, components, keyStride, mode } = this;
    const k = this.cursor.seek(time);
    if (k < 0 || k === times.length - 1 || mode === Mode.Step) {
      copyValue(values, (k < 0 ? 0 : k) * keyStride + this.valueOffset, components, out, offset);
      return;
    }
    const dt = times[k + 1] - times[k];
    const u = (time - times[k]) / dt;
    switch (mode) {
      case Mode.Lerp:
        lerpValues(values, k * keyStride, (k + 1) * keyStride, components, u, out, offset);
        break;
      case Mode.Slerp:
        slerpValues(values, k * keyStride, (k + 1) * keyStride, u, out, offset);
        break;
      case Mode.Cubic:
        hermiteValues(values, k, components, u, dt, out, offset);
        break;
      case Mode.CubicRotation:
        hermiteValues(values, k, components, u, dt, out, offset);
        normalizeQuatAt(out, offset);
        break;
    }
  }
}
