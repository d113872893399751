// The mounted viewport's session, for what lives outside the viewport and asks it for something: the keyboard
// shortcuts (G/R/S/E, the numpad views), the view bar and the Rig tools panel (Snap to centre). Null while no viewport is mounted.
import type { ViewSide } from '@bonework/renderer';
import { editorStore, type EditorStore } from '../store/store';
import type { PoseDragKind } from './poseDrag';
import type { ViewportSession } from '../tools/viewportSession';
import { captureThumbnail } from './thumbnail';

let current: ViewportSession | null = null;
let canvas: HTMLCanvasElement | null = null;

export const viewportBridge = {
  attach(session: ViewportSession | null, drawnOn: HTMLCanvasElement | null = null): void {
    current = session;
    canvas = session ? drawnOn : null;
  },
  /** The pose library's thumbnail: the picture the viewport shows now (null without a viewport). */
  thumbnail(): string | null {
    return canvas ? captureThumbnail(canvas) : null;
  },
  get session(): ViewportSession | null {
    return current;
  },
  /** The store of the mounted session (the app's store when none is). */
  store(): EditorStore {
    return (current?.deps.store ?? editorStore).getState();
  },
  /** G / R / S; `extrude`: E in Edit mode (a child of the active bone, then G). */
  startPoseDrag(kind: PoseDragKind, extrude = false): void {
    current?.startTransform(kind, extrude);
  },
  /** Numpad 1 / 3 / 7 and the view bar's buttons. */
  viewFrom(side: ViewSide): void {
    current?.viewFrom(side);
  },
  /** Numpad 5. */
  toggleProjection(): void {
    if (current) current.toggleProjection();
    else editorStore.getState().setView({ orthographic: !editorStore.getState().view.orthographic });
  },
};
