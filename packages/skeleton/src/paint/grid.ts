// The paint tools' vertex grid: the shared mesh grid (../mesh/vertexGrid) over every vertex of one pose,
// built once per pose, then queried per brush dab.
import { buildVertexGrid as buildGrid, type VertexGrid } from '../mesh/vertexGrid';
import { PaintError } from './errors';

export { nearestVertex, queryVertexGrid, type VertexGrid } from '../mesh/vertexGrid';

/**
 * A grid over `positions` (xyz per vertex; the grid keeps a reference, rebuild it when they move).
 * Queries are fastest with `cellSize` near the brush radius; the default gives a few dozen vertices
 * per cell on a typical surface mesh.
 */
export function buildVertexGrid(positions: Float32Array, cellSize?: number): VertexGrid {
  if (positions.length % 3 !== 0)
    throw new PaintError('bad-length', `positions length ${positions.length} is not a multiple of 3`);
  return buildGrid(positions, { cellSize });
}
