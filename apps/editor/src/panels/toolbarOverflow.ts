// Which toolbar controls give way to the More menu: as many as it takes, in a fixed order, for the bar to keep one
// row. Measured on the real layout (no width tables), so it holds for any language and font: after each render, if
// the bar still takes a second row, one more control goes; when the bar's width or the language changes, everything
// comes back and the count starts again. Layout effects run before paint, so the passes are not seen.
import { useEffect, useLayoutEffect, useState, type RefObject } from 'react';
import { flushSync } from 'react-dom';

/**
 * True when the bar's children take more than one row, or one reaches past its right edge. (The bar wraps rather
 * than spills for the moment between a resize and the next pass: see .toolbar.)
 */
export function overflows(bar: HTMLElement): boolean {
  const right = bar.getBoundingClientRect().right - parseFloat(getComputedStyle(bar).paddingRight || '0');
  const boxes = [...bar.children].map((c) => c.getBoundingClientRect()).filter((r) => r.width > 0);
  const centres = boxes.map((r) => r.top + r.height / 2);
  return (
    boxes.some((r) => r.right > right + 0.5) || (centres.length > 0 && Math.max(...centres) - Math.min(...centres) > 10)
  );
}

/**
 * The ids (taken from the front of `order`) that are in the More menu now. `resetKey` changes when the controls'
 * widths do (the language).
 */
export function useToolbarOverflow(
  bar: RefObject<HTMLElement | null>,
  order: readonly string[],
  resetKey: string,
): ReadonlySet<string> {
  const [{ count, key, pass }, setFit] = useState({ count: 0, key: resetKey, pass: 0 });
  // New widths (a language switch): everything back in place, then measured again (React's "state from props").
  if (key !== resetKey) setFit({ count: 0, key: resetKey, pass: pass + 1 });

  useLayoutEffect(() => {
    const el = bar.current;
    // Measuring the layout before it is painted is what a layout effect is for: one more control out per pass.
    // eslint-disable-next-line react-hooks/set-state-in-effect -- the next pass measures the row it leaves
    if (el && count < order.length && overflows(el)) setFit((f) => ({ ...f, count: f.count + 1 }));
  }, [bar, count, order.length, key, pass]);

  useEffect(() => {
    const el = bar.current;
    if (!el || typeof ResizeObserver === 'undefined') return;
    // A new width, or a second row (a text that grew, a font that loaded late): measure again from the start.
    let size = [el.clientWidth, el.clientHeight];
    const observer = new ResizeObserver(() => {
      if (el.clientWidth === size[0] && el.clientHeight === size[1]) return;
      // Start from everything in place; the layout effect then moves controls out until the row fits.
      flushSync(() => setFit((f) => ({ ...f, count: 0, pass: f.pass + 1 })));
      size = [el.clientWidth, el.clientHeight];
    });
    observer.observe(el);
    return () => observer.disconnect();
  }, [bar]);

  return new Set(order.slice(0, count));
}
