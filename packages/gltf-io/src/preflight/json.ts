// Small typed readers over untrusted glTF JSON: each returns the value or throws a GltfError naming the path.
import { GltfError, type GltfErrorCode } from '../errors';

export type Json = Record<string, unknown>;

export function fail(code: GltfErrorCode, path: string, detail: string): never {
  throw new GltfError(code, path, detail);
}

export function isObject(value: unknown): value is Json {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

export function describe(value: unknown): string {
  if (value === undefined) return 'missing';
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'string')
    return `the string ${JSON.stringify(value.length > 40 ? value.slice(0, 40) + '…' : value)}`;
  if (typeof value === 'object') return 'an object';
  return typeof value === 'number' || typeof value === 'boolean' ? String(value) : typeof value;
}

export function objectAt(value: unknown, path: string): Json {
  if (!isObject(value)) fail('invalid', path, `must be an object, is ${describe(value)}`);
  return value;
}

export function arrayAt(value: unknown, path: string): unknown[] {
  if (!Array.isArray(value)) fail('invalid', path, `must be an array, is ${describe(value)}`);
  return value;
}

/** A top-level collection such as `accessors`: [] when absent; the shape was checked by checkShape. */
export function list(root: Json, key: string): Json[] {
  return (root[key] as Json[] | undefined) ?? [];
}

function isIndex(value: unknown): value is number {
  return typeof value === 'number' && Number.isInteger(value) && value >= 0;
}

/** An index into `target` (a top-level collection name or a path such as `animations[0].samplers`). */
export function indexAt(value: unknown, count: number, path: string, target: string): number {
  if (!isIndex(value)) fail('bad-reference', path, `must be an index into ${target}, is ${describe(value)}`);
  if (value >= count)
    fail('bad-reference', path, `names ${target}[${value}] but there ${count === 1 ? 'is 1' : `are ${count}`}`);
  return value;
}

export function optIndex(obj: Json, key: string, count: number, path: string, target: string): number | undefined {
  return obj[key] === undefined ? undefined : indexAt(obj[key], count, `${path}.${key}`, target);
}

export function reqIndex(obj: Json, key: string, count: number, path: string, target: string): number {
  if (obj[key] === undefined) fail('invalid', `${path}.${key}`, `is required (an index into ${target})`);
  return indexAt(obj[key], count, `${path}.${key}`, target);
}

/** A non-negative integer field; `fallback` when absent (or required when fallback is undefined). */
export function intAt(obj: Json, key: string, path: string, fallback?: number, min = 0): number {
  const value = obj[key];
  if (value === undefined) {
    if (fallback === undefined) fail('invalid', `${path}.${key}`, 'is required');
    return fallback;
  }
  if (typeof value !== 'number' || !Number.isInteger(value) || value < min) {
    fail('invalid', `${path}.${key}`, `must be an integer ≥ ${min}, is ${describe(value)}`);
  }
  return value;
}

export function oneOf<T extends string | number>(
  obj: Json,
  key: string,
  allowed: readonly T[],
  path: string,
  code: GltfErrorCode = 'invalid',
): T | undefined {
  const value = obj[key];
  if (value === undefined) return undefined;
  if (!allowed.includes(value as T))
    fail(code, `${path}.${key}`, `must be one of ${allowed.join(', ')}, is ${describe(value)}`);
  return value as T;
}

/** An optional array of finite numbers, of a fixed length when `length` is given. */
export function numbersAt(obj: Json, key: string, path: string, length?: number): void {
  const value = obj[key];
  if (value === undefined) return;
  const at = `${path}.${key}`;
  const array = arrayAt(value, at);
  if (length !== undefined && array.length !== length)
    fail('invalid', at, `must have ${length} numbers, has ${array.length}`);
  for (let i = 0; i < array.length; i++) {
    const n = array[i];
    if (typeof n !== 'number' || !Number.isFinite(n))
      fail('invalid', `${at}[${i}]`, `must be a finite number, is ${describe(n)}`);
  }
}

export function numberAt(obj: Json, key: string, path: string, required: boolean): void {
  const value = obj[key];
  if (value === undefined && !required) return;
  if (typeof value !== 'number' || !Number.isFinite(value))
    fail('invalid', `${path}.${key}`, `must be a finite number, is ${describe(value)}`);
}
