// Unit shapes for bones, flat-shaded (unindexed, one normal per face).

export interface Shape {
  readonly positions: Float32Array;
  readonly normals: Float32Array;
}

function flatShape(vertices: readonly number[][], triangles: readonly number[][]): Shape {
  const positions = new Float32Array(triangles.length * 9);
  const normals = new Float32Array(triangles.length * 9);
  triangles.forEach(([a, b, c], t) => {
    const [p, q, r] = [vertices[a], vertices[b], vertices[c]];
    const u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    const v = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const len = Math.hypot(n[0], n[1], n[2]) || 1;
    [p, q, r].forEach((vertex, k) => {
      positions.set(vertex, t * 9 + k * 3);
      normals.set([n[0] / len, n[1] / len, n[2] / len], t * 9 + k * 3);
    });
  });
  return { positions, normals };
}

/** Blender's octahedral bone: head at the origin, tail at (0, 1, 0), widest (0.1) at y = 0.1. */
export function octahedron(): Shape {
  const w = 0.1;
  const vertices = [
    [0, 0, 0],
    [w, w, w],
    [w, w, -w],
    [-w, w, -w],
    [-w, w, w],
    [0, 1, 0],
  ];
  const triangles = [
    [0, 2, 1],
    [0, 3, 2],
    [0, 4, 3],
    [0, 1, 4],
    [5, 1, 2],
    [5, 2, 3],
    [5, 3, 4],
    [5, 4, 1],
  ];
  return flatShape(vertices, triangles);
}

/** A thin square rod from the origin to (0, 1, 0). */
export function stick(): Shape {
  const w = 0.025;
  const vertices = [
    [-w, 0, -w],
    [w, 0, -w],
    [w, 0, w],
    [-w, 0, w],
    [-w, 1, -w],
    [w, 1, -w],
    [w, 1, w],
    [-w, 1, w],
  ];
  const triangles = [
    [0, 1, 2],
    [0, 2, 3],
    [4, 6, 5],
    [4, 7, 6],
    [0, 4, 5],
    [0, 5, 1],
    [1, 5, 6],
    [1, 6, 2],
    [2, 6, 7],
    [2, 7, 3],
    [3, 7, 4],
    [3, 4, 0],
  ];
  return flatShape(vertices, triangles);
}

/** A unit-radius sphere (subdivided octahedron). */
export function sphere(subdivisions = 2): Shape {
  let triangles: number[][][];
  const axes = [
    [1, 0, 0],
    [-1, 0, 0],
    [0, 1, 0],
    [0, -1, 0],
    [0, 0, 1],
    [0, 0, -1],
  ];
  const faces = [
    [0, 2, 4],
    [2, 1, 4],
    [1, 3, 4],
    [3, 0, 4],
    [2, 0, 5],
    [1, 2, 5],
    [3, 1, 5],
    [0, 3, 5],
  ];
  triangles = faces.map((f) => f.map((i) => axes[i]));
  const unit = (v: number[]) => {
    const l = Math.hypot(v[0], v[1], v[2]);
    return [v[0] / l, v[1] / l, v[2] / l];
  };
  const mid = (a: number[], b: number[]) => unit([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2]);
  for (let s = 0; s < subdivisions; s++) {
    triangles = triangles.flatMap(([a, b, c]) => {
      const ab = mid(a, b),
        bc = mid(b, c),
        ca = mid(c, a);
      return [
        [a, ab, ca],
        [ab, b, bc],
        [ca, bc, c],
        [ab, bc, ca],
      ];
    });
  }
  const positions = new Float32Array(triangles.flat(2));
  // Smooth normals: on a unit sphere the normal is the position.
  return { positions, normals: positions.slice() };
}
