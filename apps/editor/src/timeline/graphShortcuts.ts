// The graph editor's own shortcuts (with it focused), as docs/getting-started.md lists them; a test holds
// the two together. GraphEditor.tsx's key handler is what they do.
export const GRAPH_SHORTCUTS: readonly { keys: string; action: string }[] = [
  { keys: 'T', action: 'interpolation menu: ease in, ease out, ease in-out, linear, constant for the selected keys' },
  { keys: 'V', action: 'handle type menu: auto clamped, automatic, vector, aligned, free' },
  { keys: 'B', action: 'box select with the next drag (a drag on the empty graph does it too; Shift adds)' },
  { keys: 'Wheel / Ctrl+wheel / Shift+wheel', action: 'zoom around the mouse / pan in time / pan in value' },
  { keys: 'Middle drag', action: 'pan the view' },
  { keys: 'Home / Numpad .', action: 'frame all curves / the selected keys and their handles' },
  { keys: 'X / Delete', action: 'delete the selected keys' },
];
