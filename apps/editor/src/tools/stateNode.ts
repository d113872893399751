// A tool is a state of the viewport, in the shape of tldraw's StateNode: the root holds one state per mode, a
// mode holds child states for its modal actions (orbiting, a G drag, a paint stroke). Exactly one path from the
// root is active. An event goes to the deepest active state that has a handler for it (a mode with no active
// child is its own idle state); a handler returns true when the event is its own (the DOM event then stops).
import type { EditorStore } from '../store/store';
import type { ViewportSession } from './viewportSession';

/** A pointer event in the viewport's terms (CSS pixels; `x`, `y` relative to the canvas). */
export interface ToolPointerEvent {
  readonly pointerId: number;
  /** 0 left, 1 middle, 2 right (as DOM `button`). */
  readonly button: number;
  readonly clientX: number;
  readonly clientY: number;
  readonly x: number;
  readonly y: number;
  /** Whether the pointer is over the viewport (a press outside it is a click on a panel). */
  readonly inside: boolean;
  readonly shift: boolean;
  /** Ctrl, or ⌘ on a Mac. */
  readonly ctrl: boolean;
  readonly alt: boolean;
  /** As DOM `pointerType`; absent means a mouse. */
  readonly pointerType?: 'mouse' | 'pen' | 'touch';
  /** A pen's pressure, 0–1 (a mouse or finger: absent, as full). */
  readonly pressure?: number;
  /** The pen's eraser end (its button is then the left one). */
  readonly eraser?: boolean;
  /** When the input happened (ms, performance.now's clock: DOM `timeStamp`), not when it was handled. */
  readonly time?: number;
}

export interface ToolKeyEvent {
  /** As DOM `key`. */
  readonly key: string;
  readonly shift: boolean;
  readonly ctrl: boolean;
  readonly alt: boolean;
}

export interface ToolWheelEvent {
  readonly deltaY: number;
}

/** What a handler returns: true when the event was its own. */
export type Handled = boolean | void;

/** The handlers a state may have; a missing one lets the event go to the state's parent. */
// eslint-disable-next-line @typescript-eslint/no-unsafe-declaration-merging -- optional handlers of the class below
export interface StateNode {
  onEnter?(info: unknown): void;
  onExit?(): void;
  onPointerDown?(e: ToolPointerEvent): Handled;
  onPointerMove?(e: ToolPointerEvent): Handled;
  onPointerUp?(e: ToolPointerEvent): Handled;
  onWheel?(e: ToolWheelEvent): Handled;
  onKeyDown?(e: ToolKeyEvent): Handled;
  /** The store changed (a draft replaced elsewhere, a setting): the state may end itself. */
  onStoreChange?(s: EditorStore, prev: EditorStore): void;
}

export type StateClass = new (session: ViewportSession, parent: StateNode | null) => StateNode;

// eslint-disable-next-line @typescript-eslint/no-unsafe-declaration-merging -- the optional handlers above
export abstract class StateNode {
  abstract readonly id: string;
  /** A modal state owns the viewport until it confirms or cancels (see ModalTool). */
  readonly modal: boolean = false;
  readonly children = new Map<string, StateNode>();
  /** The active child, or null when this state is idle. */
  current: StateNode | null = null;

  constructor(
    readonly session: ViewportSession,
    readonly parent: StateNode | null,
  ) {}

  /** Registers the child states (one class per tool file); call from the subclass constructor. */
  protected adopt(children: readonly StateClass[]): void {
    for (const Child of children) {
      const child = new Child(this.session, this);
      this.children.set(child.id, child);
    }
  }

  /** Makes child `id` the active one (null: back to idle), exiting the one before. */
  transition(id: string | null, info?: unknown): void {
    const before = this.current;
    this.current = null; // set first: an exit that changes the store sees no active child here
    if (before) exitTree(before);
    if (id === null) return;
    const next = this.children.get(id);
    if (!next) throw new Error(`"${this.id}" has no tool "${id}"`);
    this.current = next;
    next.onEnter?.(info);
  }

  /** Ends this state: its parent goes back to idle (and this state's onExit runs). */
  back(): void {
    if (this.parent?.current === this) this.parent.transition(null);
  }

  /** Whether this state is on the active path. */
  get active(): boolean {
    return this.parent === null || (this.parent.current === this && this.parent.active);
  }

  /** The editor's store now. */
  protected get store(): EditorStore {
    return this.session.deps.store.getState();
  }
}

function exitTree(node: StateNode): void {
  const child = node.current;
  node.current = null;
  if (child) exitTree(child);
  node.onExit?.();
}
