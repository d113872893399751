import { expect } from 'vitest';

/** Deep equality where numbers (plain or in typed arrays) may differ by `tolerance`; reports the first path. */
export function expectClose(actual: unknown, expected: unknown, tolerance: number, path = '$'): void {
  if (typeof expected === 'number') {
    expect(typeof actual, path).toBe('number');
    const ok = Math.abs((actual as number) - expected) <= tolerance || (Number.isNaN(actual) && Number.isNaN(expected));
    if (!ok) expect(actual, path).toBe(expected);
    return;
  }
  if (ArrayBuffer.isView(expected) || Array.isArray(expected)) {
    const a = Array.from(actual as ArrayLike<number>);
    const e = Array.from(expected as ArrayLike<number>);
    expect(a.length, `${path}.length`).toBe(e.length);
    e.forEach((value, i) => expectClose(a[i], value, tolerance, `${path}[${i}]`));
    return;
  }
  if (expected && typeof expected === 'object') {
    expect(actual, path).toBeTypeOf('object');
    expect(Object.keys(actual as object).sort(), path).toEqual(Object.keys(expected).sort());
    for (const key of Object.keys(expected)) {
      expectClose(
        (actual as Record<string, unknown>)[key],
        (expected as Record<string, unknown>)[key],
        tolerance,
        `${path}.${key}`,
      );
    }
    return;
  }
  expect(actual, path).toEqual(expected);
}
