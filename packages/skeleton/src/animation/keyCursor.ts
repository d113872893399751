/**
 * Finds the key interval a time falls in. It remembers the last answer, so playing forward or
 * backward costs a comparison or two per sample; a jump falls back to binary search.
 */
export class KeyCursor {
  private last = 0;

  constructor(private readonly times: Float32Array) {}

  /**
   * The largest key index k with times[k] <= time; -1 before the first key, and the last index
   * at or after the last key.
   */
  seek(time: number): number {
    const times = this.times;
    const n = times.length;
    if (!(time >= times[0])) return -1; // NaN clamps to the start too
    if (time >= times[n - 1]) return (this.last = n - 1);
    const k = this.last;
    if (this.contains(k, time)) return k;
    if (this.contains(k + 1, time)) return (this.last = k + 1);
    if (this.contains(k - 1, time)) return (this.last = k - 1);
    // Binary search for the interval [times[lo], times[lo + 1]) holding time.
    let lo = 0;
    let hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >>> 1;
      if (times[mid] <= time) lo = mid;
      else hi = mid;
    }
    return (this.last = lo);
  }

  private contains(k: number, time: number): boolean {
    const times = this.times;
    return k >= 0 && k < times.length - 1 && times[k] <= time && time < times[k + 1];
  }
}
