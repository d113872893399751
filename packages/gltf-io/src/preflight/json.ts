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

/**
 * How deep JSON may nest. glTF itself nests about 8 levels (a texture in a material extension); `extras` can
 * hold anything, but no tool writes more than a few dozen levels. Loaders copy extras recursively
 * (JSON.stringify), which overflows the stack somewhere between 10,000 and 200,000 levels depending on the engine.
 */
export const MAX_JSON_DEPTH = 1000;

/** Refuses JSON nested deeper than MAX_JSON_DEPTH, walking it without recursion. */
export function checkJsonDepth(root: unknown): void {
  type Entry = {
    readonly value: unknown;
    readonly depth: number;
    readonly key: string | number;
    readonly up: Entry | null;
  };
  const stack: Entry[] = [{ value: root, depth: 0, key: '', up: null }];
  while (stack.length > 0) {
    const entry = stack.pop()!;
    const { value, depth } = entry;
    if (typeof value !== 'object' || value === null) continue;
    if (depth >= MAX_JSON_DEPTH)
      fail('too-deep', pathOf(entry), `nests more than ${MAX_JSON_DEPTH} levels of JSON, deeper than any real file`);
    if (Array.isArray(value)) {
      for (let i = 0; i < value.length; i++) stack.push({ value: value[i], depth: depth + 1, key: i, up: entry });
    } else {
      for (const key in value) stack.push({ value: (value as Json)[key], depth: depth + 1, key, up: entry });
    }
  }

  /** The first levels of the path (`nodes[0].extras.a…`): that is where the user can find it. */
  function pathOf(entry: Entry): string {
    const keys: (string | number)[] = [];
    for (let e: Entry | null = entry; e && e.up; e = e.up) keys.push(e.key);
    keys.reverse();
    const head = keys
      .slice(0, 4)
      .map((k, i) => (typeof k === 'number' ? `[${k}]` : i === 0 ? k : `.${k}`))
      .join('');
    return keys.length > 4 ? `${head}…` : head;
  }
}
