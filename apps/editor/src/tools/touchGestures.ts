// Touch and pen before the tools see them. One finger is the mouse's left button (it orbits, paints or drags as
// the mode says); a second finger ends what the first began (cancelled exactly) and the fingers then pan (their
// middle) and pinch-zoom (their spread); two fingers tapped undo, three redo; a finger held still for a moment is
// a right click where no stroke or drag is under way. While a pen is down, touches are a palm resting on the
// screen: ignored.
import type { ToolPointerEvent } from './stateNode';

/** What the gestures act on: the session's tools and camera, the store's undo (an interface for the tests). */
export interface GestureTarget {
  /** Ends whatever the first finger began, as if it never was (a draft cancelled, an orbit stopped). */
  abandon(): void;
  /** Whether a modal tool owns the viewport (a stroke, a drag): a finger held still there is no long press. */
  busy(): boolean;
  /** Sends a pointer event on to the tools. */
  pointerDown(e: ToolPointerEvent): void;
  pointerUp(e: ToolPointerEvent): void;
  pan(dx: number, dy: number): void;
  /** Zoom by a factor (> 1: closer). */
  zoom(factor: number): void;
  undo(): void;
  redo(): void;
}

/** How long (ms) fingers may rest for a tap, and how far (CSS px) they may wander. */
export const TAP_MS = 350;
export const TAP_SLOP = 10;
/** A finger held this long (ms) within the slop is a long press. */
export const LONG_PRESS_MS = 550;

interface Finger {
  x: number;
  y: number;
  readonly startX: number;
  readonly startY: number;
}

export class TouchGestures {
  private readonly fingers = new Map<number, Finger>();
  private readonly pens = new Set<number>();
  /** Fingers seen since the first went down, at most (2 = a two-finger gesture). */
  private most = 0;
  private gestureStart = 0;
  private moved = false;
  /** The fingers' middle and spread at the last move of a two-finger gesture. */
  private centre: [number, number] = [0, 0];
  private spread = 0;
  private longPress: ReturnType<typeof setTimeout> | null = null;
  /** The one finger whose press became a long press: its moves and release are used up. */
  private spent = -1;

  constructor(
    private readonly target: GestureTarget,
    private readonly now: () => number = () => performance.now(),
  ) {}

  /** Whether a gesture took the press (the tools must not see it). */
  down(e: ToolPointerEvent): boolean {
    if (e.pointerType === 'pen') {
      this.pens.add(e.pointerId);
      if (this.fingers.size) this.reset(); // the hand came first: the pen wins
      return false;
    }
    if (e.pointerType !== 'touch') return false;
    if (this.pens.size) return true; // palm rejection
    this.fingers.set(e.pointerId, { x: e.x, y: e.y, startX: e.x, startY: e.y });
    this.most = Math.max(this.most, this.fingers.size);
    if (this.fingers.size === 1) {
      this.gestureStart = this.timeOf(e);
      this.moved = false;
      this.armLongPress(e);
      return false; // one finger: the left button
    }
    this.disarmLongPress();
    if (this.fingers.size === 2 && this.spent < 0) this.target.abandon();
    [this.centre, this.spread] = this.shape();
    return true;
  }

  move(e: ToolPointerEvent): boolean {
    if (e.pointerType !== 'touch') return false;
    const finger = this.fingers.get(e.pointerId);
    if (!finger) return this.pens.size > 0;
    finger.x = e.x;
    finger.y = e.y;
    if (Math.hypot(e.x - finger.startX, e.y - finger.startY) > TAP_SLOP) {
      this.moved = true;
      this.disarmLongPress();
    }
    if (this.most < 2) return e.pointerId === this.spent;
    if (this.fingers.size >= 2) {
      const [centre, spread] = this.shape();
      this.target.pan(centre[0] - this.centre[0], centre[1] - this.centre[1]);
      if (this.spread > 0 && spread > 0) this.target.zoom(spread / this.spread);
      this.centre = centre;
      this.spread = spread;
    }
    return true;
  }

  up(e: ToolPointerEvent): boolean {
    if (e.pointerType === 'pen') {
      this.pens.delete(e.pointerId);
      return false;
    }
    if (e.pointerType !== 'touch') return false;
    if (!this.fingers.delete(e.pointerId)) return this.pens.size > 0;
    this.disarmLongPress();
    const spent = e.pointerId === this.spent;
    if (this.most < 2) {
      if (!this.fingers.size) this.reset();
      return spent;
    }
    if (this.fingers.size === 0) {
      const tap = !this.moved && this.timeOf(e) - this.gestureStart <= TAP_MS;
      if (tap && this.most === 2) this.target.undo();
      if (tap && this.most >= 3) this.target.redo();
      this.reset();
    } else [this.centre, this.spread] = this.shape(); // the rest go on from where they are
    return true;
  }

  /** When the input happened: a busy page handles events late, and a tap is a matter of the fingers' timing. */
  private timeOf(e: ToolPointerEvent): number {
    return e.time ?? this.now();
  }

  private reset(): void {
    this.disarmLongPress();
    this.fingers.clear();
    this.most = 0;
    this.moved = false;
    this.spent = -1;
  }

  private armLongPress(e: ToolPointerEvent): void {
    this.disarmLongPress();
    this.longPress = setTimeout(() => {
      this.longPress = null;
      const finger = this.fingers.get(e.pointerId);
      if (!finger || this.fingers.size !== 1 || this.moved || this.target.busy()) return;
      this.target.abandon();
      this.spent = e.pointerId;
      const at = { ...e, x: finger.x, y: finger.y, button: 2 };
      this.target.pointerDown(at);
      this.target.pointerUp(at);
    }, LONG_PRESS_MS);
  }

  private disarmLongPress(): void {
    if (this.longPress !== null) clearTimeout(this.longPress);
    this.longPress = null;
  }

  /** The fingers' middle and their mean distance from it. */
  private shape(): [[number, number], number] {
    let x = 0,
      y = 0;
    for (const f of this.fingers.values()) {
      x += f.x;
      y += f.y;
    }
    const n = this.fingers.size || 1;
    x /= n;
    y /= n;
    let spread = 0;
    for (const f of this.fingers.values()) spread += Math.hypot(f.x - x, f.y - y);
    return [[x, y], spread / n];
  }
}
