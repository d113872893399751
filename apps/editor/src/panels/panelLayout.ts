// Which side panels are shown, kept per device (localStorage): a small laptop hides what a big screen shows.
export interface PanelLayout {
  readonly outliner: boolean;
  readonly properties: boolean;
}

const KEY = 'bonework.layout';
/** Below this width (a tablet in portrait) the panels are drawers over the viewport, closed at first. */
export const DRAWER_WIDTH = 820;

export function loadPanelLayout(width = globalThis.innerWidth ?? 1280): PanelLayout {
  const open = width > DRAWER_WIDTH;
  const fallback = { outliner: open, properties: open };
  try {
    const stored = JSON.parse(globalThis.localStorage?.getItem(KEY) ?? 'null') as Partial<PanelLayout> | null;
    if (!stored || typeof stored !== 'object') return fallback;
    return {
      outliner: typeof stored.outliner === 'boolean' ? stored.outliner : fallback.outliner,
      properties: typeof stored.properties === 'boolean' ? stored.properties : fallback.properties,
    };
  } catch {
    return fallback; // no storage (private mode) or a damaged value: the defaults
  }
}

export function savePanelLayout(layout: PanelLayout): void {
  try {
    globalThis.localStorage?.setItem(KEY, JSON.stringify(layout));
  } catch {
    // Storage refused: the layout holds for this visit only.
  }
}
