// X-mirror: the twin of every vertex across x = 0, and the twin of every bone by name.
import { buildVertexGrid, nearestVertex, type VertexGrid } from './grid';
import { PaintError } from './errors';
import { boundingDiagonal } from './adjacency';

/** What X-mirror painting needs: per vertex its twin (-1 = none), per joint its twin (itself when unsided). */
export interface PaintMirror {
  readonly vertices: Int32Array;
  readonly joints: Int32Array;
}

// Side markers, tried in order; the first that matches is swapped. Suffixes like ".L" must end the name.
const SIDES: readonly [RegExp, (m: string) => string][] = [
  [/([._\- ])([LlRr])$/, (m) => m[0] + swapLetter(m[1])],
  [/^([LlRr])([._\- ])/, (m) => swapLetter(m[0]) + m[1]],
  [/(Left|Right|LEFT|RIGHT|left|right)/, swapWord],
];

function swapLetter(c: string): string {
  return ({ L: 'R', R: 'L', l: 'r', r: 'l' } as Record<string, string>)[c];
}

function swapWord(w: string): string {
  return (
    { Left: 'Right', Right: 'Left', LEFT: 'RIGHT', RIGHT: 'LEFT', left: 'right', right: 'left' } as Record<
      string,
      string
    >
  )[w];
}

/**
 * The name of a bone's mirror twin, or null for an unsided name: `hand.L` ↔ `hand.R`, `hand_l` ↔
 * `hand_r`, `L_hand` ↔ `R_hand`, `mixamorig:LeftHand` ↔ `mixamorig:RightHand`.
 */
export function mirrorBoneName(name: string): string | null {
  for (const [pattern, swap] of SIDES) {
    const m = pattern.exec(name);
    if (m) return name.slice(0, m.index) + swap(m[0]) + name.slice(m.index + m[0].length);
  }
  return null;
}

/** Per joint the index of its twin in `jointNames`, or the joint itself when it has none. */
export function mirrorJointTable(jointNames: readonly string[]): Int32Array {
  const index = new Map(jointNames.map((name, j) => [name, j]));
  return Int32Array.from(jointNames, (name, j) => {
    const twin = mirrorBoneName(name);
    return twin === null ? j : (index.get(twin) ?? j);
  });
}

/**
 * Per vertex the vertex nearest its mirror image (-x, y, z) within `tolerance` (default 1e-4 of the
 * bounding box diagonal), or -1. Vertices on the plane are their own twins.
 */
export function mirrorVertexTable(positions: Float32Array, tolerance?: number, grid?: VertexGrid): Int32Array {
  if (positions.length % 3 !== 0)
    throw new PaintError('bad-length', `positions length ${positions.length} is not a multiple of 3`);
  const n = positions.length / 3;
  const tol = tolerance ?? 1e-4 * boundingDiagonal(positions);
  const g =
    grid && grid.positions === positions ? grid : buildVertexGrid(positions, Math.max(tol * 4, Number.MIN_VALUE));
  const twins = new Int32Array(n);
  for (let v = 0; v < n; v++)
    twins[v] = nearestVertex(g, -positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], tol);
  return twins;
}

/** The mirror tables for `positions` and `jointNames`. */
export function buildPaintMirror(
  positions: Float32Array,
  jointNames: readonly string[],
  tolerance?: number,
): PaintMirror {
  return { vertices: mirrorVertexTable(positions, tolerance), joints: mirrorJointTable(jointNames) };
}
