import { describe, expect, it } from 'vitest';
import { createSkeleton } from '@bonework/skeleton';
import {
  ancestorsOf,
  collapseAllExcept,
  indentOf,
  ROW_HEIGHT,
  rowWindow,
  rowsOf,
  WINDOW_FROM_ROWS,
} from '../src/panels/outlinerRows';
import { makeRig } from './fixtures';

describe('outliner rows', () => {
  it('indents the first levels fully and deeper ones narrowly, so a chain 30 deep stays readable', () => {
    expect(indentOf(1)).toBe(14);
    expect(indentOf(8)).toBe(112);
    expect(indentOf(9) - indentOf(8)).toBe(4);
    expect(indentOf(30)).toBeLessThan(30 * 14 * 0.5);
    for (let level = 1; level < 40; level++) expect(indentOf(level + 1)).toBeGreaterThan(indentOf(level)); // levels stay apart
  });

  it('finds the path to a bone, and Collapse all keeps that path open', () => {
    const rig = makeRig();
    expect(ancestorsOf(rig, 'Head')).toEqual(['Spine', 'Hip', 'Root']);
    expect(ancestorsOf(rig, 'Root')).toEqual([]);
    expect([...collapseAllExcept(rig, null)].sort()).toEqual(['Body', 'Hip', 'Root', 'Spine']);
    const collapsed = collapseAllExcept(rig, 'Head');
    expect([...collapsed].sort()).toEqual(['Body']);
    expect(rowsOf(rig, collapsed).map((r) => r.label)).toEqual(['Body', 'Root', 'Hip', 'Spine', 'Head', 'Leg']);
    expect(rowsOf(rig, collapseAllExcept(rig, null)).map((r) => r.label)).toEqual(['Body', 'Root']);
  });

  it('a deep chain gives one row per level', () => {
    const bones = Array.from({ length: 30 }, (_, i) => ({ name: `b${i}`, parent: i ? `b${i - 1}` : null }));
    const rig = { ...makeRig(), skeleton: createSkeleton(bones), instances: [], skins: [] };
    const rows = rowsOf(rig, new Set());
    expect(rows.map((r) => r.level)).toEqual(bones.map((_, i) => i + 1));
    expect(rowsOf(rig, new Set(['b0']))).toHaveLength(1);
  });

  it('a chain 50,000 deep gives its rows in order without recursing (a stack overflow killed the page)', () => {
    const depth = 50_000;
    const bones = Array.from({ length: depth }, (_, i) => ({ name: `b${i}`, parent: i ? `b${i - 1}` : null }));
    const rig = {
      ...makeRig(),
      skeleton: createSkeleton(bones),
      instances: [{ node: 'b49999', mesh: 0, skin: -1, morphWeights: null }],
      skins: [],
    };
    const rows = rowsOf(rig, new Set());
    expect(rows).toHaveLength(depth + 1);
    expect(rows.slice(0, depth).every((r, i) => r.kind === 'bone' && r.bone === `b${i}` && r.level === i + 1)).toBe(
      true,
    );
    expect(rows[depth]).toMatchObject({ kind: 'mesh', bone: 'b49999', level: depth + 1 });
    expect(ancestorsOf(rig, 'b49999')).toHaveLength(depth - 1);
    expect(rowsOf(rig, collapseAllExcept(rig, null))).toHaveLength(1);
  });

  it('draws every row of a normal file, and only the rows in view (plus a margin) of a huge one', () => {
    expect(rowWindow(WINDOW_FROM_ROWS, 5000, 600)).toEqual({ first: 0, end: WINDOW_FROM_ROWS });
    const count = 20_000;
    const top = 1000 * ROW_HEIGHT;
    const { first, end } = rowWindow(count, top, 30 * ROW_HEIGHT, 10);
    expect({ first, end }).toEqual({ first: 990, end: 1040 });
    expect(rowWindow(count, 0, 600, 10).first).toBe(0);
    expect(rowWindow(count, count * ROW_HEIGHT + 500, 600, 10)).toEqual({ first: count - 10, end: count });
    expect(rowWindow(count, -50, 0, 10)).toEqual({ first: 0, end: 8 }); // the panel head in view: the first rows
  });
});
