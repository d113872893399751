// Nearest-point queries over a fixed set of points, by a uniform grid.

/**
 * A uniform grid over some of a mesh's vertices, answering "which of them is
 * nearest to this point?" by searching shells of cells outwards until no closer point can be left.
 */
export class PointGrid {
  private readonly minX: number;
  private readonly minY: number;
  private readonly minZ: number;
  private readonly cell: number;
  private readonly size: [number, number, number];
  /** Per cell, its points' range in `order` (CSR). */
  private readonly start: Int32Array;
  private readonly order: Int32Array;

  constructor(
    private readonly positions: Float64Array,
    points: ArrayLike<number>,
    count: number,
  ) {
    let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
    for (let i = 0; i < count; i++) {
      const o = 3 * points[i];
      minX = Math.min(minX, positions[o]);
      minY = Math.min(minY, positions[o + 1]);
      minZ = Math.min(minZ, positions[o + 2]);
      maxX = Math.max(maxX, positions[o]);
      maxY = Math.max(maxY, positions[o + 1]);
      maxZ = Math.max(maxZ, positions[o + 2]);
    }
    const extent = Math.max(maxX - minX, maxY - minY, maxZ - minZ, 0);
    // About 2n cells in all (memory linear in n); a surface occupies some (2n)^(2/3) of them, so an occupied
    // cell holds a handful of points (4 at n = 50 000).
    const perAxis = Math.max(1, Math.round(Math.cbrt(2 * count)));
    this.cell = extent > 0 ? extent / perAxis : 1;
    this.minX = minX;
    this.minY = minY;
    this.minZ = minZ;
    const axis = (span: number) => Math.max(1, Math.min(perAxis, Math.floor(span / this.cell) + 1));
    this.size = [axis(maxX - minX), axis(maxY - minY), axis(maxZ - minZ)];
    const cells = this.size[0] * this.size[1] * this.size[2];
    this.start = new Int32Array(cells + 1);
    this.order = new Int32Array(count);
    const cellOf = new Int32Array(count);
    for (let i = 0; i < count; i++) {
      const o = 3 * points[i];
      cellOf[i] = this.cellIndex(this.coord(positions[o], minX, 0), this.coord(positions[o + 1], minY, 1), this.coord(positions[o + 2], minZ, 2));
      this.start[cellOf[i] + 1]++;
    }
    for (let c = 0; c < cells; c++) this.start[c + 1] += this.start[c];
    const fill = this.start.slice(0, cells);
    for (let i = 0; i < count; i++) this.order[fill[cellOf[i]]++] = points[i];
  }

  /** The nearest of the grid's points to (x, y, z), or -1 when the grid is empty. */
  nearest(x: number, y: number, z: number): number {
    if (this.order.length === 0) return -1;
    const [sx, sy, sz] = this.size;
    const cx = this.coord(x, this.minX, 0), cy = this.coord(y, this.minY, 1), cz = this.coord(z, this.minZ, 2);
    // How far (x, y, z) lies outside the grid: shells nearer than that hold nothing closer.
    let best = -1, bestDistance2 = Infinity;
    const maxShell = Math.max(sx, sy, sz);
    for (let shell = 0; shell <= maxShell; shell++) {
      // Every point in shell k is at least (k - 1) cells away from a point in the query's cell.
      if (best >= 0 && shell > 0) {
        const reach = (shell - 1) * this.cell;
        if (reach * reach > bestDistance2) break;
      }
      for (let ix = cx - shell; ix <= cx + shell; ix++) {
        if (ix < 0 || ix >= sx) continue;
        for (let iy = cy - shell; iy <= cy + shell; iy++) {
          if (iy < 0 || iy >= sy) continue;
          const onFace = ix === cx - shell || ix === cx + shell || iy === cy - shell || iy === cy + shell;
          for (let iz = cz - shell; iz <= cz + shell; iz += onFace ? 1 : Math.max(1, 2 * shell)) {
            if (iz < 0 || iz >= sz) continue;
            const c = this.cellIndex(ix, iy, iz);
            for (let k = this.start[c]; k < this.start[c + 1]; k++) {
              const p = this.order[k], o = 3 * p;
              const dx = this.positions[o] - x, dy = this.positions[o + 1] - y, dz = this.positions[o + 2] - z;
              const d2 = dx * dx + dy * dy + dz * dz;
              if (d2 < bestDistance2) {
                bestDistance2 = d2;
                best = p;
              }
            }
          }
        }
      }
    }
    return best;
  }

  /** Grid coordinate along one axis, clamped into the grid (a query outside searches from the border). */
  private coord(value: number, min: number, axis: 0 | 1 | 2): number {
    const c = Math.floor((value - min) / this.cell);
    return c < 0 ? 0 : c >= this.size[axis] ? this.size[axis] - 1 : c;
  }

  private cellIndex(x: number, y: number, z: number): number {
    return x + this.size[0] * (y + this.size[1] * z);
  }
}
