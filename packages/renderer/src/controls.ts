// Mouse controls for a Renderer's OrbitCamera: left/middle drag orbits, shift+middle or right drag pans,
// the wheel zooms. Returns a function that removes the listeners.
import type { Renderer } from './renderer';

export interface CameraControlOptions {
  /** Called after every camera change, e.g. to request a frame. */
  readonly onChange?: () => void;
}

export function attachCameraControls(
  canvas: HTMLCanvasElement,
  renderer: Renderer,
  options: CameraControlOptions = {},
): () => void {
  const camera = renderer.camera;
  let drag: 'orbit' | 'pan' | null = null;
  let lastX = 0;
  let lastY = 0;

  const down = (e: PointerEvent) => {
    if (e.button === 2 || (e.button === 1 && e.shiftKey)) drag = 'pan';
    else if (e.button === 0 || e.button === 1) drag = 'orbit';
    else return;
    lastX = e.clientX;
    lastY = e.clientY;
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  };
  const move = (e: PointerEvent) => {
    if (!drag) return;
    const dx = e.clientX - lastX,
      dy = e.clientY - lastY;
    lastX = e.clientX;
    lastY = e.clientY;
    if (drag === 'orbit') camera.orbit(dx, dy);
    else camera.pan(dx, dy, canvas.clientHeight || canvas.height);
    options.onChange?.();
  };
  const up = (e: PointerEvent) => {
    if (!drag) return;
    drag = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
  };
  const wheel = (e: WheelEvent) => {
    e.preventDefault();
    camera.zoom(Math.exp(e.deltaY * 0.001));
    options.onChange?.();
  };
  const menu = (e: Event) => e.preventDefault();

  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('wheel', wheel, { passive: false });
  canvas.addEventListener('contextmenu', menu);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', up);
    canvas.removeEventListener('wheel', wheel);
    canvas.removeEventListener('contextmenu', menu);
  };
}
