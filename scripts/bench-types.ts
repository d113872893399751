/** What one benchmark measured: our figure, the peer's figure from the same run, and how to read them. */
export interface BenchResult {
  readonly ours: number;
  /** The peer's figure measured in the same run, or null when there is no peer. */
  readonly peer: number | null;
  readonly unit: string;
  readonly higherIsBetter: boolean;
  /** A short human note printed beside the figures (sizes, peer name, targets). */
  readonly note?: string;
}

export interface Benchmark {
  /** Dotted name, e.g. "skinning.lbs.synthetic-100k"; `npm run bench -- <prefix>` filters on it. */
  readonly name: string;
  run(): Promise<BenchResult> | BenchResult;
}
