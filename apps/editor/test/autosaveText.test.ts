import { describe, expect, it } from 'vitest';
import { autosaveText } from '../src/panels/autosaveText';

describe('the status bar on the autosave', () => {
  const at = (ms: number) => `t${ms}`;
  it('says a restored session was restored, with the time it was saved', () => {
    expect(autosaveText({ state: 'restored', at: 5 }, at)).toBe('Restored from autosave (saved at t5)');
    expect(autosaveText({ state: 'restored', at: null }, at)).toBe('Restored from autosave');
  });
  it('gives the time of the last write, and what to do when it fails', () => {
    expect(autosaveText({ state: 'saved', at: 7 }, at)).toBe('Autosaved at t7');
    expect(autosaveText({ state: 'failed', at: null }, at)).toMatch(/^Autosave failed: export/);
    expect(autosaveText({ state: 'none', at: null }, at)).toBe('Not autosaved yet');
  });
  it('says when storage is full (with the last time it saved) and when another tab edits', () => {
    expect(autosaveText({ state: 'full', at: 9 }, at)).toBe('Autosave failed: storage full (last saved at t9)');
    expect(autosaveText({ state: 'full', at: null }, at)).toBe('Autosave failed: storage full');
    expect(autosaveText({ state: 'elsewhere', at: 3 }, at)).toBe('Not autosaved here: another tab is editing');
  });
});
