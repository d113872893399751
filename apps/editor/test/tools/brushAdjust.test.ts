// F / Shift+F in Weight Paint mode: the mouse sets the brush radius / strength; it ends as every modal tool does.
import { describe, expect, it } from 'vitest';
import { paintSettings } from '../../src/paint/paintSettings';
import { makeRig } from '../fixtures';
import { at, fakeSession, key } from './fakes';

function adjusting(shift = false) {
  const f = fakeSession(makeRig(), 'weight-paint');
  f.session.hover(true);
  f.session.pointerMove(at(400, 300));
  expect(f.session.keyDown(key(shift ? 'F' : 'f', { shift }))).toBe(true);
  f.session.pointerMove(at(430, 300));
  return f;
}

describe('BrushAdjust (F / Shift+F)', () => {
  it('F follows the mouse and a left click in the view keeps the radius (the click paints nothing)', () => {
    const f = adjusting();
    expect(paintSettings.getState().radiusPx).toBe(70);
    expect(f.cursor.show).toHaveBeenLastCalledWith({ x: 430, y: 300, radius: 70 });
    expect(f.session.pointerDown(at(430, 300), true)).toBe(true);
    expect(f.session.deepest().id).toBe('weight-paint');
    f.session.pointerMove(at(480, 300));
    expect(paintSettings.getState().radiusPx).toBe(70);
    expect(f.store.getState().draft).toBeNull();
  });

  it('a click outside the viewport, Tab, Esc, a right click or a mode switch put the radius back', () => {
    const ends: [string, (f: ReturnType<typeof adjusting>) => boolean | void][] = [
      ['outside', (f) => f.session.pointerDown(at(900, 300), false)],
      ['Tab', (f) => f.session.keyDown(key('Tab'))],
      ['Escape', (f) => f.session.keyDown(key('Escape'))],
      ['right click', (f) => f.session.pointerDown(at(430, 300, { button: 2 }), true)],
      ['mode switch', (f) => f.store.getState().setMode('object')],
    ];
    for (const [name, end] of ends) {
      const f = adjusting();
      expect(paintSettings.getState().radiusPx, name).toBe(70);
      const handled = end(f);
      expect(paintSettings.getState().radiusPx, name).toBe(40);
      // A click elsewhere and Tab go on to the page (the row is selected, the mode switches).
      if (name === 'outside' || name === 'Tab') expect(handled, name).toBe(false);
      f.session.pointerMove(at(500, 300));
      expect(paintSettings.getState().radiusPx, name).toBe(40);
      expect(f.store.getState().history.past, name).toHaveLength(0);
    }
  });

  it('Shift+F drags the strength (1 per 200 px); Enter keeps it, Esc puts it back', () => {
    const kept = adjusting(true);
    expect(paintSettings.getState().strength).toBeCloseTo(0.65, 6);
    kept.session.keyDown(key('Enter'));
    expect(paintSettings.getState().strength).toBeCloseTo(0.65, 6);
    const dropped = adjusting(true);
    dropped.session.keyDown(key('Escape'));
    expect(paintSettings.getState().strength).toBe(0.5);
  });

  it('F works in Weight Paint mode only (elsewhere it is the frame shortcut)', () => {
    const f = fakeSession(makeRig(), 'pose');
    expect(f.session.keyDown(key('f'))).toBe(false);
    expect(f.session.deepest().id).toBe('pose');
  });
});
