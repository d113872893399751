// What the keyboard shortcuts ask of the mounted viewport (the renderer and camera live there).
import type { PoseDragKind } from './poseDrag';

export interface ViewportActions {
  startPoseDrag(kind: PoseDragKind): void;
}

let current: ViewportActions | null = null;

export const viewportBridge = {
  attach(actions: ViewportActions | null): void {
    current = actions;
  },
  startPoseDrag(kind: PoseDragKind): void {
    current?.startPoseDrag(kind);
  },
};
