// Clip files: {format: "bonework.clip", version: 1, name, duration, tracks: [{target, path,
// interpolation, times, values}]}, values in glTF sampler layout (CUBICSPLINE: in, value, out per key).
import { INTERPOLATIONS, PATHS, lastKeyTime, trackComponents } from '../animation/clip';
import type { Clip, Interpolation, Track, TrackPath } from '../animation/clip.types';
import {
  at,
  fail,
  member,
  parseJson,
  readArray,
  readHeader,
  readNumber,
  readNumbers,
  readObject,
  readOneOf,
  readString,
  toNumbers,
} from './json';

export const CLIP_FORMAT = 'bonework.clip';
export const CLIP_VERSION = 1;

export interface TrackJson {
  target: string;
  path: TrackPath;
  interpolation: Interpolation;
  times: number[];
  values: number[];
}

export interface ClipFile {
  format: typeof CLIP_FORMAT;
  version: typeof CLIP_VERSION;
  name: string;
  duration: number;
  tracks: TrackJson[];
}

export function clipToJson(clip: Clip): ClipFile {
  return {
    format: CLIP_FORMAT,
    version: CLIP_VERSION,
    name: clip.name,
    duration: clip.duration,
    tracks: clip.tracks.map((t) => ({
      target: t.target,
      path: t.path,
      interpolation: t.interpolation,
      times: toNumbers(t.times),
      values: toNumbers(t.values),
    })),
  };
}

/** Finite doubles beyond ±3.4e38 become infinite as float32. */
function checkFloat32(stored: Float32Array, path: string): void {
  const i = stored.findIndex((x) => !Number.isFinite(x));
  if (i >= 0) fail(at(path, i), 'out of float32 range');
}

function trackFromJson(value: unknown, path: string): Track {
  const object = readObject(value, path);
  const target = readString(member(object, 'target', path), at(path, 'target'));
  const trackPath = readOneOf(member(object, 'path', path), at(path, 'path'), PATHS);
  const interpolation = readOneOf(member(object, 'interpolation', path), at(path, 'interpolation'), INTERPOLATIONS);
  const timesPath = at(path, 'times');
  const times = readNumbers(member(object, 'times', path), timesPath);
  if (times.length === 0) fail(timesPath, 'expected at least one key');
  // Compare as stored (float32): distinct doubles may round to one float.
  const stored = Float32Array.from(times);
  checkFloat32(stored, timesPath);
  for (let k = 1; k < stored.length; k++) {
    if (!(stored[k] > stored[k - 1])) fail(at(timesPath, k), `not increasing (${times[k]} after ${times[k - 1]})`);
  }
  const valuesPath = at(path, 'values');
  const values = readNumbers(member(object, 'values', path), valuesPath);
  const perKey = interpolation === 'CUBICSPLINE' ? 3 : 1;
  const storedValues = Float32Array.from(values);
  checkFloat32(storedValues, valuesPath);
  const track: Track = { target, path: trackPath, interpolation, times: stored, values: storedValues };
  const components = trackComponents(track);
  if (!Number.isInteger(components) || components < 1 || values.length !== components * times.length * perKey) {
    const width = trackPath === 'weights' ? 'a multiple of' : `${components} ×`;
    fail(
      valuesPath,
      `expected ${width} ${times.length} keys${perKey === 3 ? ' × 3 (in, value, out)' : ''} numbers, got ${values.length}`,
    );
  }
  return track;
}

export function clipFromJson(value: unknown): Clip {
  const file = readHeader(value, CLIP_FORMAT, CLIP_VERSION);
  const name = readString(member(file, 'name', ''), 'name');
  const tracks = readArray(member(file, 'tracks', ''), 'tracks').map((t, i) => trackFromJson(t, at('tracks', i)));
  const duration = readNumber(member(file, 'duration', ''), 'duration');
  const end = lastKeyTime(tracks);
  if (duration < end) fail('duration', `${duration} is before the last key at ${end}`);
  return { name, duration, tracks };
}

export function stringifyClip(clip: Clip): string {
  return JSON.stringify(clipToJson(clip));
}

export function parseClip(text: string): Clip {
  return clipFromJson(parseJson(text));
}
