// Shared helpers for reading versioned JSON files. Each reader takes the value and its field path
// and either returns the typed value or throws a SerializeError naming that path, e.g.
// `bones[3].rest.rotation: expected 4 numbers`. Paths are built with `at(path, key)`.
import { SerializeError } from '../errors';

export type JsonObject = Readonly<Record<string, unknown>>;

/** The path of a member: at('bones', 3) → 'bones[3]', at('bones[3]', 'rest') → 'bones[3].rest'. */
export function at(path: string, key: string | number): string {
  if (typeof key === 'number') return `${path}[${key}]`;
  return path ? `${path}.${key}` : key;
}

export function fail(path: string, problem: string): never {
  throw new SerializeError(path, problem);
}

/** JSON.parse, with a SerializeError for a syntax error. */
export function parseJson(text: string): unknown {
  try {
    return JSON.parse(text);
  } catch (error) {
    return fail('', `not valid JSON (${(error as Error).message})`);
  }
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  return typeof value === 'object' ? 'an object' : `${typeof value} ${JSON.stringify(value)}`;
}

export function readObject(value: unknown, path: string): JsonObject {
  if (typeof value !== 'object' || value === null || Array.isArray(value))
    fail(path, `expected an object, got ${describe(value)}`);
  return value as JsonObject;
}

/** A member that must be present (it may be null if the reader of its value allows that). */
export function member(object: JsonObject, key: string, path: string): unknown {
  if (!(key in object)) fail(at(path, key), 'missing');
  return object[key];
}

export function readArray(value: unknown, path: string): readonly unknown[] {
  if (!Array.isArray(value)) fail(path, `expected an array, got ${describe(value)}`);
  return value;
}

export function readString(value: unknown, path: string): string {
  if (typeof value !== 'string') fail(path, `expected a string, got ${describe(value)}`);
  return value;
}

export function readNullableString(value: unknown, path: string): string | null {
  return value === null ? null : readString(value, path);
}

export function readNumber(value: unknown, path: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) fail(path, `expected a number, got ${describe(value)}`);
  return value;
}

export function readInteger(value: unknown, path: string, min = -Infinity, max = Infinity): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < min || value > max) {
    const range = min > -Infinity || max < Infinity ? ` in ${min}..${max}` : '';
    fail(path, `expected an integer${range}, got ${describe(value)}`);
  }
  return value;
}

/** An array of finite numbers, of exactly `count` elements when given. */
export function readNumbers(value: unknown, path: string, count?: number): number[] {
  const expected = count === undefined ? 'an array of numbers' : `${count} numbers`;
  if (!Array.isArray(value) || (count !== undefined && value.length !== count)) fail(path, `expected ${expected}`);
  value.forEach((v, i) => {
    if (typeof v !== 'number' || !Number.isFinite(v)) fail(at(path, i), `expected a number, got ${describe(v)}`);
  });
  return value as number[];
}

export function readOneOf<T extends string>(value: unknown, path: string, options: readonly T[]): T {
  if (!options.includes(value as T))
    fail(path, `expected one of ${options.map((o) => JSON.stringify(o)).join(', ')}, got ${describe(value)}`);
  return value as T;
}

/**
 * Checks the `format` and `version` members every Bonework file starts with and returns the object.
 * Files from a newer version are refused rather than half-read.
 */
export function readHeader(value: unknown, format: string, version: number): JsonObject {
  const file = readObject(value, '');
  if (member(file, 'format', '') !== format) fail('format', `expected "${format}", got ${describe(file.format)}`);
  readInteger(member(file, 'version', ''), 'version', 1, version);
  return file;
}

/** Float32 values as plain JSON numbers: float32 → double → text → double → float32 is exact. */
export function toNumbers(values: ArrayLike<number>): number[] {
  return Array.from(values);
}
