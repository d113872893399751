import { describe, expect, it } from 'vitest';
import { frameLabel, rulerLabel, rulerTicks } from '../src/timeline/ruler';

describe('dope sheet ruler', () => {
  it('ticks every frame and labels every 5th on a 2 s view 600 px wide at 24 fps', () => {
    const viewEnd = 2.16;
    const ticks = rulerTicks(viewEnd, 600 / viewEnd, 24);
    expect(ticks.map((t) => t.frame)).toEqual(Array.from({ length: 52 }, (_, f) => f));
    expect(ticks.filter((t) => t.major).map((t) => t.frame)).toEqual([0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50]);
    expect(rulerLabel(ticks[48].time)).toBe('2 s');
  });

  it('labels round seconds on a longer view', () => {
    const viewEnd = 60;
    const ticks = rulerTicks(viewEnd, 600 / viewEnd, 30);
    const majors = ticks.filter((t) => t.major).map((t) => t.time);
    expect(majors.slice(0, 3)).toEqual([0, 10, 20]);
    expect(ticks[1].time).toBe(1); // 10 px per second: a tick each second
  });

  it('copes with a key at 1e30 s: a bounded number of ticks, labels on ticks, all on the ruler', () => {
    const viewEnd = 1e30 * 1.08;
    const width = 600;
    const ticks = rulerTicks(viewEnd, width / viewEnd, 24);
    expect(ticks.length).toBeGreaterThan(10);
    expect(ticks.length).toBeLessThanOrEqual(width / 7 + 1);
    expect(ticks.every((t) => Number.isFinite(t.time) && t.time >= 0 && t.time <= viewEnd)).toBe(true);
    const majors = ticks.filter((t) => t.major);
    expect(majors.length).toBeGreaterThan(1);
    expect((majors[1].time - majors[0].time) * (width / viewEnd)).toBeGreaterThanOrEqual(56);
    expect(rulerLabel(majors[1].time)).toMatch(/^\d\.\d\de\+\d+ s$/);
    expect(frameLabel(majors[1].frame)).toMatch(/e\+/);
  });

  it('draws nothing for a view it cannot measure, and one tick for a view shorter than a frame', () => {
    expect(rulerTicks(Infinity, 1, 24)).toEqual([]);
    expect(rulerTicks(Number.NaN, 1, 24)).toEqual([]);
    expect(rulerTicks(2, 0, 24)).toEqual([]);
    expect(rulerTicks(0.001, 600 / 0.001, 24).map((t) => t.frame)).toEqual([0]);
  });
});
