// Draws the transform gizmo over everything, from the layout the editor hit-tests (gizmo/layout.ts): X red,
// Y green, Z blue, the view handles white, the hovered or dragged handle yellow. Lines are thin screen-facing
// quads (WebGL lines are one pixel wide), all in one triangle buffer drawn with the line program.
import * as twgl from 'twgl.js';
import {
  AXIS_HANDLES,
  GIZMO_PIXELS,
  PLANE_HANDLES,
  along,
  axisIndex,
  planeAxes,
  ringPoints,
  type GizmoHandle,
  type GizmoLayout,
  type Vec3Like,
} from '../gizmo/layout';

const COLORS: Record<GizmoHandle, readonly [number, number, number]> = {
  x: [0.93, 0.27, 0.33],
  y: [0.53, 0.83, 0.2],
  z: [0.24, 0.53, 0.96],
  yz: [0.93, 0.27, 0.33],
  zx: [0.53, 0.83, 0.2],
  xy: [0.24, 0.53, 0.96],
  view: [0.92, 0.92, 0.92],
  trackball: [0.92, 0.92, 0.92],
};
const HOVER = [1, 0.85, 0.25] as const;
const LINE_PIXELS = 2.5;
const CAPACITY = 8192; // vertices

export class GizmoGpu {
  private readonly positions = new Float32Array(3 * CAPACITY);
  private readonly colors = new Float32Array(4 * CAPACITY);
  private readonly info: twgl.BufferInfo;
  private readonly vao: twgl.VertexArrayInfo;
  private count = 0;
  private g!: GizmoLayout;
  private color: readonly number[] = HOVER;
  private alpha = 1;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly program: twgl.ProgramInfo,
  ) {
    this.info = twgl.createBufferInfoFromArrays(gl, {
      a_position: { numComponents: 3, data: this.positions, drawType: gl.DYNAMIC_DRAW },
      a_color: { numComponents: 4, data: this.colors, drawType: gl.DYNAMIC_DRAW },
    });
    this.vao = twgl.createVertexArrayInfo(gl, program, this.info);
  }

  private vertex(p: Vec3Like): void {
    if (this.count >= CAPACITY) return;
    this.positions.set(p, 3 * this.count);
    const c = this.color;
    this.colors.set([c[0], c[1], c[2], this.alpha], 4 * this.count);
    this.count++;
  }

  private triangle(a: Vec3Like, b: Vec3Like, c: Vec3Like): void {
    this.vertex(a);
    this.vertex(b);
    this.vertex(c);
  }

  /** A segment as a quad facing the viewer, LINE_PIXELS wide. */
  private line(a: Vec3Like, b: Vec3Like, pixels = LINE_PIXELS): void {
    const t = this.g.toViewer;
    const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const n = [d[1] * t[2] - d[2] * t[1], d[2] * t[0] - d[0] * t[2], d[0] * t[1] - d[1] * t[0]];
    const length = Math.hypot(n[0], n[1], n[2]);
    if (length < 1e-12) return;
    const h = (0.5 * pixels * this.g.worldPerPixel) / length;
    const o = [n[0] * h, n[1] * h, n[2] * h];
    const a0: Vec3Like = [a[0] - o[0], a[1] - o[1], a[2] - o[2]];
    const a1: Vec3Like = [a[0] + o[0], a[1] + o[1], a[2] + o[2]];
    const b0: Vec3Like = [b[0] - o[0], b[1] - o[1], b[2] - o[2]];
    const b1: Vec3Like = [b[0] + o[0], b[1] + o[1], b[2] + o[2]];
    this.triangle(a0, a1, b1);
    this.triangle(a0, b1, b0);
  }

  /** A circle of `pixels` radius in the view plane around the origin. */
  private viewCircle(pixels: number, filled = false): void {
    const { origin: o, right: r, up: u, worldPerPixel } = this.g;
    const R = pixels * worldPerPixel;
    const at = (i: number): Vec3Like => {
      const a = (2 * Math.PI * i) / 48;
      const c = Math.cos(a) * R,
        s = Math.sin(a) * R;
      return [o[0] + r[0] * c + u[0] * s, o[1] + r[1] * c + u[1] * s, o[2] + r[2] * c + u[2] * s];
    };
    for (let i = 0; i < 48; i++) {
      if (filled) this.triangle(o, at(i), at(i + 1));
      else this.line(at(i), at(i + 1));
    }
  }

  private use(h: GizmoHandle, alpha = 1): void {
    this.color = this.g.hover === h ? HOVER : COLORS[h];
    this.alpha = alpha;
  }

  /** A cone (arrow head) or a box (scale handle) at the end of axis k. */
  private tip(k: number, box: boolean): void {
    const g = this.g;
    const u = (k + 1) % 3,
      w = (k + 2) % 3;
    if (box) {
      const s = 0.06;
      const corner = (a: number, b: number, c: number) => {
        const p = along(g, k, 1 + a * s, u, b * s);
        const e = g.axes[w];
        return [p[0] + e[0] * c * s * g.size, p[1] + e[1] * c * s * g.size, p[2] + e[2] * c * s * g.size] as Vec3Like;
      };
      for (const [a, b, c] of [
        [0, 1, 2],
        [1, 2, 0],
        [2, 0, 1],
      ])
        for (const side of [-1, 1]) {
          const q = (i: number, j: number) => {
            const v = [0, 0, 0];
            v[a] = side;
            v[b] = i;
            v[c] = j;
            return corner(v[0], v[1], v[2]);
          };
          this.triangle(q(-1, -1), q(1, -1), q(1, 1));
          this.triangle(q(-1, -1), q(1, 1), q(-1, 1));
        }
      return;
    }
    // A cone: its base a circle of 0.06 arm around the axis at 0.78 of it.
    const apex = along(g, k, 1);
    const base = along(g, k, 0.78);
    const rim = (i: number) => {
      const a = (2 * Math.PI * i) / 10;
      const c = 0.06 * Math.cos(a) * g.size,
        s = 0.06 * Math.sin(a) * g.size;
      const [eu, ew] = [g.axes[u], g.axes[w]];
      return [0, 1, 2].map((j) => base[j] + eu[j] * c + ew[j] * s) as unknown as Vec3Like;
    };
    for (let i = 0; i < 10; i++) {
      this.triangle(apex, rim(i), rim(i + 1));
      this.triangle(base, rim(i + 1), rim(i));
    }
  }

  /** Draws the gizmo laid out for the current camera over what is drawn. */
  draw(g: GizmoLayout, viewProjection: ArrayLike<number>, identity: ArrayLike<number>): void {
    this.g = g;
    this.count = 0;
    if (g.mode === 'rotate') {
      this.use('trackball', 0.08);
      this.viewCircle(GIZMO_PIXELS.arm, true);
      this.use('view');
      this.viewCircle(GIZMO_PIXELS.viewRing);
      for (const h of AXIS_HANDLES) {
        this.use(h);
        const points = ringPoints(g, axisIndex(h));
        for (let i = 1; i < points.length; i++)
          if (points[i - 1].front && points[i].front) this.line(points[i - 1].point, points[i].point);
      }
    } else {
      if (g.mode === 'move')
        for (const h of PLANE_HANDLES) {
          const [a, b] = planeAxes(h);
          const { planeFrom: p0, planeTo: p1 } = GIZMO_PIXELS;
          this.use(h, 0.45);
          this.triangle(along(g, a, p0, b, p0), along(g, a, p1, b, p0), along(g, a, p1, b, p1));
          this.triangle(along(g, a, p0, b, p0), along(g, a, p1, b, p1), along(g, a, p0, b, p1));
        }
      for (const h of AXIS_HANDLES) {
        const k = axisIndex(h);
        this.use(h);
        this.line(along(g, k, GIZMO_PIXELS.shaftFrom), along(g, k, g.mode === 'move' ? 0.8 : 1));
        this.tip(k, g.mode === 'scale');
      }
      this.use('view');
      this.viewCircle(GIZMO_PIXELS.centre);
    }
    const gl = this.gl;
    twgl.setAttribInfoBufferFromArray(gl, this.info.attribs!.a_position, this.positions.subarray(0, 3 * this.count));
    twgl.setAttribInfoBufferFromArray(gl, this.info.attribs!.a_color, this.colors.subarray(0, 4 * this.count));
    gl.useProgram(this.program.program);
    twgl.setUniforms(this.program, { u_viewProjection: viewProjection, u_model: identity });
    gl.disable(gl.DEPTH_TEST); // on top of the mesh and the bones
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    gl.bindVertexArray(this.vao.vertexArrayObject!);
    gl.drawArrays(gl.TRIANGLES, 0, this.count);
    gl.disable(gl.BLEND);
    gl.enable(gl.DEPTH_TEST);
  }

  dispose(): void {
    this.gl.deleteVertexArray(this.vao.vertexArrayObject ?? null);
    for (const a of Object.values(this.info.attribs!)) this.gl.deleteBuffer(a.buffer);
  }
}
