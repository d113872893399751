// Which panels are shown, kept per device (localStorage): a small laptop hides what a big screen shows.
export interface PanelLayout {
  readonly outliner: boolean;
  readonly properties: boolean;
  /** The timeline's keys (dope sheet or graph editor); the transport stays. */
  readonly timeline: boolean;
}

const KEY = 'bonework.layout';
/** Below this width (a tablet in portrait) the panels are drawers over the viewport, closed at first. */
export const DRAWER_WIDTH = 820;

export function loadPanelLayout(width = globalThis.innerWidth ?? 1280): PanelLayout {
  const open = width > DRAWER_WIDTH;
  const fallback: PanelLayout = { outliner: open, properties: open, timeline: true };
  try {
    const stored = JSON.parse(globalThis.localStorage?.getItem(KEY) ?? 'null') as Partial<PanelLayout> | null;
    if (!stored || typeof stored !== 'object') return fallback;
    const pick = (key: keyof PanelLayout) => (typeof stored[key] === 'boolean' ? stored[key] : fallback[key]);
    return { outliner: pick('outliner'), properties: pick('properties'), timeline: pick('timeline') };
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
