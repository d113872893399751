// The dope sheet ruler's ticks for any view: a clip may end after a few frames or at 1e30 s (a file can say
// so), so the step grows with the view and the tick count stays bounded by the ruler's width.

export interface Tick {
  /** Frame number at `fps` (not rounded: a tick far out may not be a whole frame in floating point). */
  readonly frame: number;
  readonly time: number;
  /** A labelled tick. */
  readonly major: boolean;
}

/**
 * Steps in frames, smallest first: 1, 2, 5, 10 frames, then round seconds (¼ s to 5 min), then 1, 2, 5 × 10ⁿ
 * seconds up to what a double holds.
 */
function stepsInFrames(fps: number): number[] {
  const seconds = [0.25, 0.5, 1, 2, 5, 10, 30, 60, 300].map((s) => s * fps).filter(Number.isInteger);
  const steps = [1, 2, 5, 10, ...seconds];
  for (let power = 3; power <= 306; power++) for (const m of [1, 2, 5]) steps.push(m * 10 ** power * fps);
  return [...new Set(steps)].filter(Number.isFinite).sort((a, b) => a - b);
}

/** The smallest step at least `minPx` apart on screen (the largest step when none is). */
function stepAtLeast(steps: readonly number[], pxPerFrame: number, minPx: number): number {
  return steps.find((step) => step * pxPerFrame >= minPx) ?? steps[steps.length - 1];
}

/**
 * Ticks from 0 to `viewEnd` seconds: minor ones at least `minorPx` apart, labelled ones at least `labelPx`
 * apart and on a multiple of the minor step. At most about width / minorPx + 1 of them, whatever the view.
 */
export function rulerTicks(viewEnd: number, pxPerSecond: number, fps: number, minorPx = 7, labelPx = 56): Tick[] {
  if (!(viewEnd > 0) || !(pxPerSecond > 0) || !Number.isFinite(viewEnd) || !(fps > 0)) return [];
  const steps = stepsInFrames(fps);
  const pxPerFrame = pxPerSecond / fps;
  const minor = stepAtLeast(steps, pxPerFrame, minorPx);
  // The label step: a multiple of the minor one, so that every label sits on a tick.
  const multiples = steps.filter((s) => s >= minor && isMultiple(s, minor));
  const label = stepAtLeast(multiples, pxPerFrame, labelPx);
  const every = Math.round(label / minor);
  const count = Math.floor((viewEnd * fps) / minor + 1e-9);
  const ticks: Tick[] = [];
  for (let i = 0; i <= count; i++) {
    const frame = i * minor;
    ticks.push({ frame, time: frame / fps, major: i % every === 0 });
  }
  return ticks;
}

function isMultiple(a: number, b: number): boolean {
  const ratio = Math.round(a / b);
  return ratio >= 1 && Math.abs(ratio * b - a) <= 1e-9 * a;
}

/** A time for a ruler label: seconds with up to two decimals, and in exponent form beyond what reads as a number. */
export function rulerLabel(time: number): string {
  if (Math.abs(time) >= 1e6) return `${time.toPrecision(3)} s`;
  return `${Number(time.toFixed(2))} s`;
}

/** A frame number for a ruler label: whole frames as digits, far-out ones in exponent form. */
export function frameLabel(frame: number): string {
  return Math.abs(frame) < 1e6 ? String(Math.round(frame)) : frame.toPrecision(3);
}
