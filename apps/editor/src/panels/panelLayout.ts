// Which panels are shown, kept per device (localStorage): a small laptop hides what a big screen shows.
export interface PanelLayout {
  readonly outliner: boolean;
  readonly properties: boolean;
  /** The timeline's keys (dope sheet or graph editor); the transport stays. */
  readonly timeline: boolean;
  /** The timeline's height (CSS px) while its keys are shown. */
  readonly timelineHeight: number;
}

/** The timeline's height: what it starts at, and the least that still shows a few rows of keys. */
export const TIMELINE_HEIGHT = 210;
export const MIN_TIMELINE_HEIGHT = 120;

/** A height the window can take: the timeline never takes more than 60 % of it. */
export function clampTimelineHeight(height: number, windowHeight = globalThis.innerHeight ?? 800): number {
  const most = Math.max(MIN_TIMELINE_HEIGHT, Math.round(windowHeight * 0.6));
  return Math.min(most, Math.max(MIN_TIMELINE_HEIGHT, Math.round(height)));
}

const KEY = 'bonework.layout';
/** Below this width (a tablet in portrait) the panels are drawers over the viewport, closed at first. */
export const DRAWER_WIDTH = 820;

export function loadPanelLayout(width = globalThis.innerWidth ?? 1280): PanelLayout {
  const open = width > DRAWER_WIDTH;
  const fallback: PanelLayout = { outliner: open, properties: open, timeline: true, timelineHeight: TIMELINE_HEIGHT };
  try {
    const stored = JSON.parse(globalThis.localStorage?.getItem(KEY) ?? 'null') as Partial<PanelLayout> | null;
    if (!stored || typeof stored !== 'object') return fallback;
    const pick = (key: 'outliner' | 'properties' | 'timeline') =>
      typeof stored[key] === 'boolean' ? stored[key] : fallback[key];
    const height = stored.timelineHeight;
    return {
      outliner: pick('outliner'),
      properties: pick('properties'),
      timeline: pick('timeline'),
      timelineHeight: typeof height === 'number' && Number.isFinite(height) ? height : TIMELINE_HEIGHT,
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
