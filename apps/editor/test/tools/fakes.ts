// A viewport session without a browser: a fake renderer (a real OrbitCamera, draws nothing), a picker that
// answers what the test sets, a surface and a clock that runs frames when asked, the app's stores.
import { vi } from 'vitest';
import { OrbitCamera, type MeshHit } from '@bonework/renderer';
import type { RigDocument, Vec3 } from '@bonework/skeleton';
import { DEFAULT_PAINT_SETTINGS, paintSettings } from '../../src/paint/paintSettings';
import { rigOptionsStore } from '../../src/rigging/rigOptions';
import { createEditorStore } from '../../src/store/store';
import type { Mode } from '../../src/store/uiSlice';
import type { ToolKeyEvent, ToolPointerEvent } from '../../src/tools/stateNode';
import { ViewportSession } from '../../src/tools/viewportSession';

export const WIDTH = 800;
export const HEIGHT = 600;

export interface Picks {
  mesh: MeshHit | null;
  bone: string | null;
  joint: string | null;
}

export function meshHit(point: Vec3, exit: Vec3 | null = null, more: Partial<MeshHit> = {}): MeshHit {
  return {
    instance: 0,
    primitive: 0,
    triangle: 0,
    barycentric: [1, 0, 0],
    point,
    nearestVertex: 0,
    exitPoint: exit,
    distance: 1,
    ...more,
  };
}

/** A started session on `rig` in `mode`, with its first frame drawn (so it has a runtime). */
export function fakeSession(rig: RigDocument, mode: Mode) {
  paintSettings.setState({ ...DEFAULT_PAINT_SETTINGS });
  rigOptionsStore.getState().setMirror(false);
  const store = createEditorStore();
  store.getState().load(rig, null, null);
  store.getState().setMode(mode);
  const camera = new OrbitCamera();
  camera.aspect = WIDTH / HEIGHT;
  camera.update();
  const picks: Picks = { mesh: null, bone: null, joint: null };
  const renderer = {
    camera,
    setDocument: vi.fn(),
    whenReady: () => new Promise<void>(() => {}),
    render: vi.fn(),
    frameBones: vi.fn(() => false),
    updateSkinWeights: vi.fn(),
  };
  const picker = {
    pick: vi.fn(() => picks.mesh),
    pickBone: vi.fn(() => picks.bone),
    pickJoint: vi.fn(() => picks.joint),
  };
  const surface = {
    width: WIDTH,
    height: HEIGHT,
    capturePointer: vi.fn(),
    releasePointer: vi.fn(),
    focus: vi.fn(),
    drawn: vi.fn(),
  };
  const frames: ((now: number) => void)[] = [];
  const clock = {
    requestFrame: (callback: (now: number) => void) => frames.push(callback),
    cancelFrame: vi.fn(),
  };
  const cursor = { show: vi.fn() };
  const session = new ViewportSession({ renderer, picker, surface, clock, cursor, store, paint: paintSettings });
  session.start();
  /** Runs the frames asked for so far. */
  const flush = () => {
    for (const f of frames.splice(0)) f(0);
  };
  flush();
  return { session, store, camera, picks, picker, renderer, surface, cursor, flush };
}

/** A pointer event at canvas point (x, y); the canvas sits at the page's origin. */
export function at(x: number, y: number, more: Partial<ToolPointerEvent> = {}): ToolPointerEvent {
  return {
    pointerId: 1,
    button: 0,
    clientX: x,
    clientY: y,
    x,
    y,
    inside: x >= 0 && x < WIDTH && y >= 0 && y < HEIGHT,
    shift: false,
    ctrl: false,
    alt: false,
    ...more,
  };
}

export function key(k: string, more: Partial<ToolKeyEvent> = {}): ToolKeyEvent {
  return { key: k, shift: false, ctrl: false, alt: false, ...more };
}

/** Presses and releases the left button at (x, y) on the canvas. */
export function click(session: ViewportSession, x: number, y: number, more: Partial<ToolPointerEvent> = {}): void {
  session.pointerDown(at(x, y, more), true);
  session.pointerUp(at(x, y, more));
}
