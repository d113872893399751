import { describe, expect, it } from 'vitest';
import { storageLow } from '../../src/offline/storage';

describe('storageLow', () => {
  const MB = 2 ** 20;
  it('warns when less than a tenth of the quota is left', () => {
    expect(storageLow(950 * MB, 1000 * MB)).toBe(true);
    expect(storageLow(800 * MB, 1000 * MB)).toBe(false);
  });
  it('warns when less than 64 MB are left, whatever the share', () => {
    expect(storageLow(150 * MB, 200 * MB)).toBe(true);
    expect(storageLow(100 * MB, 200 * MB)).toBe(false);
  });
  it('never warns without a quota to compare with', () => {
    expect(storageLow(0, 0)).toBe(false);
    expect(storageLow(10, NaN)).toBe(false);
  });
});
