// Runs every benchmark of the project: `npm run bench [-- [--json] [name-prefix ...]]`.
// Benchmarks live in packages/*/bench/*.bench.ts and e2e/bench/*.bench.ts and export `benchmarks`.
import { readdirSync, existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Benchmark, BenchResult } from './bench-types';

const root = resolve(import.meta.dirname, '..');
const args = process.argv.slice(2);
const json = args.includes('--json');
const prefixes = args.filter((a) => !a.startsWith('--'));

function benchFiles(): string[] {
  const dirs = [
    ...readdirSync(join(root, 'packages')).map((p) => join(root, 'packages', p, 'bench')),
    join(root, 'e2e', 'bench'),
  ];
  return dirs
    .filter((d) => existsSync(d))
    .flatMap((d) =>
      readdirSync(d)
        .filter((f) => f.endsWith('.bench.ts'))
        .map((f) => join(d, f)),
    )
    .sort();
}

function format(n: number): string {
  if (!Number.isFinite(n)) return String(n);
  const abs = Math.abs(n);
  if (abs >= 1e6) return (n / 1e6).toFixed(2) + 'M';
  if (abs >= 1e4) return (n / 1e3).toFixed(1) + 'k';
  return abs >= 100 ? n.toFixed(0) : abs >= 1 ? n.toFixed(2) : n.toPrecision(3);
}

async function main() {
  let failures = 0;
  for (const file of benchFiles()) {
    const mod = (await import(pathToFileURL(file).href)) as { benchmarks: Benchmark[] };
    for (const bench of mod.benchmarks) {
      if (prefixes.length && !prefixes.some((p) => bench.name.startsWith(p))) continue;
      let result: BenchResult;
      try {
        result = await bench.run();
      } catch (error) {
        failures++;
        console.error(`${bench.name}: failed: ${(error as Error).message}`);
        continue;
      }
      const ratio = result.peer ? result.ours / result.peer : null;
      if (json) {
        console.log(
          JSON.stringify({
            bench: bench.name,
            ours: result.ours,
            peer: result.peer,
            unit: result.unit,
            higher_is_better: result.higherIsBetter,
            ratio,
          }),
        );
      } else {
        const peer = result.peer === null ? '—' : format(result.peer);
        const r = ratio === null ? '' : `  ratio ${ratio.toFixed(2)}${result.higherIsBetter ? '×' : ''}`;
        console.log(
          `${bench.name.padEnd(44)} ours ${format(result.ours).padStart(9)} ${result.unit}  peer ${peer.padStart(9)}${r}` +
            (result.note ? `  (${result.note})` : ''),
        );
      }
    }
  }
  process.exitCode = failures ? 1 : 0;
}

await main();
