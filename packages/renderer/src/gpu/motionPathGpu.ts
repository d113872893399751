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
  private built: readonly MotionPathView[] | null = null;
  private builtKey: unknown[] = [];
  private ranges: PathRanges[] = [];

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

  /** What the vertex data depends on: every path's arrays, colour and playhead. */
  private key(paths: readonly MotionPathView[]): unknown[] {
    return paths.flatMap((p) => [p.points, p.keys, p.current ?? -1, p.color]);
  }

  private build(paths: readonly MotionPathView[]): void {
    const key = this.key(paths);
    if (this.built && key.length === this.builtKey.length && key.every((k, i) => k === this.builtKey[i])) return;
    this.built = paths;
    this.builtKey = key;
    let total = 0;
    for (const p of paths) total += p.points.length / 3 + p.keys.length / 3 + 1;
    const positions = new Float32Array(3 * total);
    const colors = new Float32Array(4 * total);
    let at = 0;
    const push = (x: number, y: number, z: number, c: readonly number[]) => {
      positions.set([x, y, z], 3 * at);
      colors.set(c, 4 * at);
      at++;
    };
    this.ranges = paths.map((p) => {
      const n = p.points.length / 3;
      const lineFirst = at;
      for (let i = 0; i < n; i++) push(p.points[3 * i], p.points[3 * i + 1], p.points[3 * i + 2], [...p.color, 0.9]);
      const keyFirst = at;
      for (let i = 0; i < p.keys.length / 3; i++) push(p.keys[3 * i], p.keys[3 * i + 1], p.keys[3 * i + 2], KEY_COLOR);
      const currentFirst = at;
      const c = p.current ?? -1;
      const hasCurrent = c >= 0 && c < n;
      if (hasCurrent) push(p.points[3 * c], p.points[3 * c + 1], p.points[3 * c + 2], CURRENT_COLOR);
      return {
        line: { first: lineFirst, count: n },
        keys: { first: keyFirst, count: p.keys.length / 3 },
        current: { first: currentFirst, count: hasCurrent ? 1 : 0 },
      };
    });
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.positions);
    gl.bufferData(gl.ARRAY_BUFFER, positions.subarray(0, 3 * at), gl.DYNAMIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.colors);
    gl.bufferData(gl.ARRAY_BUFFER, colors.subarray(0, 4 * at), gl.DYNAMIC_DRAW);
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
