// Blender → Bonework: a rig Blender built and exported (scripts/blender/rig-to-bonework.py), posed by our
// runtime and held against the deformed meshes Blender evaluated in its own scene at the same frames. The
// exporter splits vertices (by normal) and reorders them, so each of our vertices is paired once, at the rest
// pose, with the Blender vertex at the same place; the poses are then compared pair by pair, not by nearest
// point (which could hide a vertex that moved onto another's place). Shared by the unit test, which reads the
// committed output, and the interop bench, which runs Blender again.
import { loadInBonework } from './scenePoses';

export interface BlenderRigReport {
  readonly blender: string;
  readonly fps: number;
  readonly frames: readonly number[];
  readonly times: readonly number[];
  readonly objects: readonly { name: string; rest: number[]; poses: number[][] }[];
}

export interface RigComparison {
  /** Per time of the report: the largest distance between paired vertices, over Blender's mesh diagonal. */
  readonly deviations: readonly number[];
  /** The same with our runtime one frame late: it must fail, or the comparison proves nothing. */
  readonly lateDeviations: readonly number[];
  /** Our vertices paired (every one of `ourVertices` must be), Blender vertices reached (every one must be). */
  readonly ourVertices: number;
  readonly paired: number;
  readonly reached: number;
  readonly blenderVertices: number;
}

function jsonChunk(glb: Uint8Array): { nodes?: { name?: string }[] } {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + view.getUint32(12, true))));
}

function diagonalOf(all: Iterable<ArrayLike<number>>): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (const points of all)
    for (let i = 0; i < points.length; i++) {
      min[i % 3] = Math.min(min[i % 3], points[i]);
      max[i % 3] = Math.max(max[i % 3], points[i]);
    }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

/** For each point of `ours`, the index of the point of `theirs` within `within` of it (the nearest), or -1. */
function pairByPlace(ours: ArrayLike<number>, theirs: ArrayLike<number>, within: number): Int32Array {
  const pairs = new Int32Array(ours.length / 3).fill(-1);
  for (let i = 0; i < ours.length; i += 3) {
    let best = within;
    for (let j = 0; j < theirs.length; j += 3) {
      const d = Math.hypot(theirs[j] - ours[i], theirs[j + 1] - ours[i + 1], theirs[j + 2] - ours[i + 2]);
      if (d <= best) {
        best = d;
        pairs[i / 3] = j / 3;
      }
    }
  }
  return pairs;
}

export async function compareWithBlender(glb: Uint8Array, report: BlenderRigReport): Promise<RigComparison> {
  const ours = await loadInBonework(glb);
  const nodes = jsonChunk(glb).nodes ?? [];
  const keyOf = (name: string) => {
    const node = nodes.findIndex((n) => n.name === name);
    if (node < 0) throw new Error(`Blender's object "${name}" is no node of the file`);
    return `${node}/0`;
  };
  const rest = ours.pose(null, 0);
  const restDiagonal = diagonalOf(report.objects.map((o) => o.rest));
  let ourVertices = 0;
  let paired = 0;
  let reached = 0;
  let blenderVertices = 0;
  const pairing = report.objects.map((object) => {
    const mine = rest.get(keyOf(object.name));
    if (!mine) throw new Error(`our runtime draws no mesh at "${object.name}"`);
    const pairs = pairByPlace(mine, object.rest, 1e-5 * restDiagonal);
    ourVertices += pairs.length;
    paired += pairs.filter((p) => p >= 0).length;
    reached += new Set(pairs.filter((p) => p >= 0)).size;
    blenderVertices += object.rest.length / 3;
    return { key: keyOf(object.name), pairs, object };
  });
  const deviation = (time: number, k: number) => {
    const posed = ours.pose(0, time);
    const diagonal = diagonalOf(report.objects.map((o) => o.poses[k]));
    let worst = 0;
    for (const { key, pairs, object } of pairing) {
      const mine = posed.get(key)!;
      const theirs = object.poses[k];
      pairs.forEach((j, i) => {
        if (j < 0) return;
        const d = Math.hypot(
          mine[3 * i] - theirs[3 * j],
          mine[3 * i + 1] - theirs[3 * j + 1],
          mine[3 * i + 2] - theirs[3 * j + 2],
        );
        worst = Math.max(worst, d / diagonal);
      });
    }
    return worst;
  };
  return {
    deviations: report.times.map((t, k) => deviation(t, k)),
    lateDeviations: report.times.map((t, k) => deviation(t + 1 / report.fps, k)),
    ourVertices,
    paired,
    reached,
    blenderVertices,
  };
}
