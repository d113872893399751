// The browser side of a viewport session: the canvas as its Surface, the brush circle as a DOM element, and one
// set of DOM listeners that turn pointer, wheel and key events into the session's plain events. A handled event
// stops here (the keyboard shortcuts and the page do not see it); keys typed into a field never reach the tools.
import { isTypingInField } from '../keyboard/typing';
import { touchUi } from '../viewport/touchUi';
import type { BrushCursor, Surface } from './deps';
import type { ToolKeyEvent, ToolPointerEvent } from './stateNode';
import type { ViewportSession } from './viewportSession';

export function canvasSurface(canvas: HTMLCanvasElement): Surface {
  return {
    get width() {
      return canvas.clientWidth;
    },
    get height() {
      return canvas.clientHeight;
    },
    capturePointer: (id) => {
      try {
        canvas.setPointerCapture(id);
      } catch {
        // the pointer is already gone (released before the tool asked)
      }
    },
    releasePointer: (id) => {
      if (canvas.hasPointerCapture(id)) canvas.releasePointerCapture(id);
    },
    focus: () => canvas.focus(),
    drawn: (hasMeshes) => {
      if (hasMeshes && !performance.getEntriesByName('bonework:first-frame').length)
        performance.mark('bonework:first-frame');
      canvas.dataset.frames = String(Number(canvas.dataset.frames ?? 0) + 1);
    },
  };
}

/** The brush circle: a ring on the page, above the canvas, that lets the pointer through. */
export function domBrushCursor(): BrushCursor & { remove(): void } {
  const ring = document.createElement('div');
  ring.className = 'paint-cursor';
  ring.setAttribute('aria-hidden', 'true');
  Object.assign(ring.style, {
    position: 'fixed',
    pointerEvents: 'none',
    border: '1px solid rgba(255,255,255,0.85)',
    boxShadow: '0 0 0 1px rgba(0,0,0,0.5)',
    borderRadius: '50%',
    display: 'none',
    zIndex: '5',
  });
  document.body.appendChild(ring);
  return {
    show(circle) {
      ring.style.display = circle ? 'block' : 'none';
      if (!circle) return;
      const r = circle.radius;
      Object.assign(ring.style, {
        left: `${circle.x - r}px`,
        top: `${circle.y - r}px`,
        width: `${2 * r}px`,
        height: `${2 * r}px`,
      });
    },
    remove: () => ring.remove(),
  };
}

/** Connects the session to the canvas and the window; returns the function that disconnects it. */
export function attachDomInput(session: ViewportSession, canvas: HTMLCanvasElement): () => void {
  const pointer = (e: PointerEvent): ToolPointerEvent => {
    const r = canvas.getBoundingClientRect();
    const pen = e.pointerType === 'pen';
    // The pen's eraser end presses button 5 (buttons bit 32): the tools see a left press that subtracts.
    const eraser = pen && (e.button === 5 || (e.buttons & 32) !== 0);
    return {
      pointerId: e.pointerId,
      button: eraser ? 0 : e.button,
      pointerType: pen ? 'pen' : e.pointerType === 'touch' ? 'touch' : 'mouse',
      // A pen touching down at pressure 0 is still drawing (some report 0 on the first event).
      pressure: pen ? (e.pressure > 0 ? e.pressure : e.buttons ? 0.5 : 0) : undefined,
      eraser,
      time: e.timeStamp,
      clientX: e.clientX,
      clientY: e.clientY,
      x: e.clientX - r.left,
      y: e.clientY - r.top,
      inside: e.clientX >= r.left && e.clientX < r.right && e.clientY >= r.top && e.clientY < r.bottom,
      shift: e.shiftKey,
      ctrl: e.ctrlKey || e.metaKey,
      alt: e.altKey,
    };
  };
  const key = (e: KeyboardEvent): ToolKeyEvent => ({
    key: e.key,
    shift: e.shiftKey,
    ctrl: e.ctrlKey || e.metaKey,
    alt: e.altKey,
  });
  const stop = (e: Event) => {
    e.preventDefault();
    e.stopPropagation();
  };

  // Presses are seen first (capture on the window): a modal tool gets every press, inside the viewport or not.
  const down = (e: PointerEvent) => {
    if (e.pointerType === 'touch' || e.pointerType === 'pen') touchUi.getState().sawTouch();
    if (session.pointerDown(pointer(e), e.target === canvas)) stop(e);
  };
  const move = (e: PointerEvent) => void session.pointerMove(pointer(e));
  const up = (e: PointerEvent) => void session.pointerUp(pointer(e));
  const wheel = (e: WheelEvent) => {
    if (session.wheel({ deltaY: e.deltaY })) e.preventDefault();
  };
  const keydown = (e: KeyboardEvent) => {
    if (e.defaultPrevented || isTypingInField(e.target)) return;
    if (session.keyDown(key(e))) stop(e);
  };

  const listening = new AbortController();
  const { signal } = listening;
  window.addEventListener('pointerdown', down, { capture: true, signal });
  window.addEventListener('pointermove', move, { signal });
  window.addEventListener('pointerup', up, { signal });
  window.addEventListener('pointercancel', up, { signal });
  window.addEventListener('keydown', keydown, { capture: true, signal });
  canvas.addEventListener('wheel', wheel, { passive: false, signal });
  canvas.addEventListener('contextmenu', (e) => e.preventDefault(), { signal });
  canvas.addEventListener('pointerenter', () => session.hover(true), { signal });
  canvas.addEventListener('pointerleave', () => session.hover(false), { signal });
  return () => listening.abort();
}
