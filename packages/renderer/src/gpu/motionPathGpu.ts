// Motion paths on the GPU: each path a line strip through its frames, a small dot per frame, a larger dot per key
// and one at the playhead. The vertex data is rebuilt only when a path's arrays or playhead index change.
import * as twgl from 'twgl.js';
import { colorVertexArray } from './colorVertices';
import type { MotionPathView } from '../types';

const KEY_COLOR = [1, 0.85, 0.35, 1] as const;
const CURRENT_COLOR = [1, 1, 1, 1] as const;
const FRAME_DOT_PIXELS = 4;
/** Small enough that a key on every frame (a baked clip) leaves the line between them seen. */
const KEY_DOT_PIXELS = 6;

interface Range {
  readonly first: number;
  readonly count: number;
}

interface PathRanges {
  readonly line: Range;
  readonly keys: Range;
  readonly current: Range;
}

export class MotionPathGpu {
  private readonly positions: WebGLBuffer;
  private readonly colors: WebGLBuffer;
  private readonly lineVao: WebGLVertexArrayObject;
  private readonly pointVao: WebGLVertexArrayObject;
  /** What the vertex data was built from: each path's points, keys and colour (the playhead is not in it). */
  private builtFrom: unknown[] = [];
  private ranges: PathRanges[] = [];
  /** The playhead index each path's dot was last written for (-1: none). */
  private currents: number[] = [];
  private readonly dot = new Float32Array(3);

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly line: twgl.ProgramInfo,
    private readonly point: twgl.ProgramInfo,
  ) {
    this.positions = gl.createBuffer()!;
    this.colors = gl.createBuffer()!;
    this.lineVao = colorVertexArray(gl, line, this.positions, this.colors);
    this.pointVao = colorVertexArray(gl, point, this.positions, this.colors);
  }

  /** Whether the paths are the ones the buffers hold (by identity; allocates nothing). */
  private same(paths: readonly MotionPathView[]): boolean {
    const from = this.builtFrom;
    if (from.length !== 3 * paths.length) return false;
    for (let i = 0; i < paths.length; i++) {
      const p = paths[i];
      if (from[3 * i] !== p.points || from[3 * i + 1] !== p.keys || from[3 * i + 2] !== p.color) return false;
    }
    return true;
  }

  /**
   * The lines, frame dots and key dots of every path, then one playhead dot per path at the end; rebuilt only
   * when a path's arrays or colour change. The playhead moving only rewrites its dot (see placeCurrent).
   */
  private build(paths: readonly MotionPathView[]): void {
    if (this.same(paths)) return;
    this.builtFrom = paths.flatMap((p) => [p.points, p.keys, p.color]);
    let dots = 0; // where the playhead dots start: after every line and key dot
    for (const p of paths) dots += p.points.length / 3 + p.keys.length / 3;
    const total = dots + paths.length;
    const positions = new Float32Array(3 * total);
    const colors = new Float32Array(4 * total);
    let at = 0;
    const put = (source: ArrayLike<number>, i: number, c0: number, c1: number, c2: number, c3: number) => {
      positions[3 * at] = source[3 * i];
      positions[3 * at + 1] = source[3 * i + 1];
      positions[3 * at + 2] = source[3 * i + 2];
      colors[4 * at] = c0;
      colors[4 * at + 1] = c1;
      colors[4 * at + 2] = c2;
      colors[4 * at + 3] = c3;
      at++;
    };
    const [kr, kg, kb, ka] = KEY_COLOR;
    this.ranges = paths.map((p, index) => {
      const n = p.points.length / 3;
      const lineFirst = at;
      for (let i = 0; i < n; i++) put(p.points, i, p.color[0], p.color[1], p.color[2], 0.9);
      const keyFirst = at;
      for (let i = 0; i < p.keys.length / 3; i++) put(p.keys, i, kr, kg, kb, ka);
      return {
        line: { first: lineFirst, count: n },
        keys: { first: keyFirst, count: p.keys.length / 3 },
        current: { first: dots + index, count: 0 },
      };
    });
    for (let i = 0; i < paths.length; i++) colors.set(CURRENT_COLOR, 4 * (dots + i));
    this.currents = paths.map(() => -1);
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.positions);
    gl.bufferData(gl.ARRAY_BUFFER, positions, gl.DYNAMIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.colors);
    gl.bufferData(gl.ARRAY_BUFFER, colors, gl.DYNAMIC_DRAW);
  }

  /** Moves each path's playhead dot to its current frame's point (a path without one draws no dot). */
  private placeCurrent(paths: readonly MotionPathView[]): void {
    const gl = this.gl;
    let bound = false;
    for (let i = 0; i < paths.length; i++) {
      const p = paths[i];
      const c = p.current ?? -1;
      const valid = c >= 0 && c < p.points.length / 3 ? c : -1;
      if (valid === this.currents[i]) continue;
      this.currents[i] = valid;
      const range = this.ranges[i];
      this.ranges[i] = { ...range, current: { first: range.current.first, count: valid < 0 ? 0 : 1 } };
      if (valid < 0) continue;
      this.dot.set(p.points.subarray(3 * valid, 3 * valid + 3));
      if (!bound) gl.bindBuffer(gl.ARRAY_BUFFER, this.positions);
      bound = true;
      gl.bufferSubData(gl.ARRAY_BUFFER, 12 * range.current.first, this.dot);
    }
  }

  /** Draws the paths with `viewProjection`, over what is drawn already (the caller sets depth and blending). */
  draw(
    paths: readonly MotionPathView[],
    viewProjection: ArrayLike<number>,
    model: ArrayLike<number>,
    pixelRatio: number,
  ): void {
    if (paths.length === 0) return;
    this.build(paths);
    this.placeCurrent(paths);
    const gl = this.gl;
    gl.useProgram(this.line.program);
    twgl.setUniforms(this.line, { u_viewProjection: viewProjection, u_model: model });
    gl.bindVertexArray(this.lineVao);
    for (const r of this.ranges) if (r.line.count > 1) gl.drawArrays(gl.LINE_STRIP, r.line.first, r.line.count);
    gl.useProgram(this.point.program);
    gl.bindVertexArray(this.pointVao);
    twgl.setUniforms(this.point, { u_viewProjection: viewProjection, u_pointSize: FRAME_DOT_PIXELS * pixelRatio });
    for (const r of this.ranges) if (r.line.count) gl.drawArrays(gl.POINTS, r.line.first, r.line.count);
    twgl.setUniforms(this.point, { u_pointSize: KEY_DOT_PIXELS * pixelRatio });
    for (const r of this.ranges) {
      if (r.keys.count) gl.drawArrays(gl.POINTS, r.keys.first, r.keys.count);
      if (r.current.count) gl.drawArrays(gl.POINTS, r.current.first, 1);
    }
    gl.bindVertexArray(null);
  }

  dispose(): void {
    const gl = this.gl;
    gl.deleteVertexArray(this.lineVao);
    gl.deleteVertexArray(this.pointVao);
    gl.deleteBuffer(this.positions);
    gl.deleteBuffer(this.colors);
  }
}
