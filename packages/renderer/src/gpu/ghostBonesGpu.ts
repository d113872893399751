// Bones-only onion skin: each ghost's bones as lines head to tail with a dot at each joint, in its tint. Lines and
// dots are a few hundred vertices where the shaded bone shapes fill many pixels (on SwiftShader four ghosts of
// octahedra cost more than the frame itself), so this is the cheap mode. The vertex data is rebuilt only when a
// ghost's version changes.
import * as twgl from 'twgl.js';
import { colorVertexArray } from './colorVertices';
import { updateBoneSegments, type BoneLayout } from '../boneLayout';
import type { GhostView } from '../types';

const JOINT_PIXELS = 5;

export class GhostBonesGpu {
  private readonly positions: WebGLBuffer;
  private readonly colors: WebGLBuffer;
  private readonly lineVao: WebGLVertexArrayObject;
  private readonly pointVao: WebGLVertexArrayObject;
  private builtFor: { layout: BoneLayout; versions: number[] } | null = null;
  private count = 0;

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

  private build(layout: BoneLayout, ghosts: readonly GhostView[], tailLength: number): void {
    const built = this.builtFor;
    if (built && built.layout === layout && built.versions.length === ghosts.length) {
      let same = true;
      for (let i = 0; i < ghosts.length && same; i++) same = ghosts[i].version === built.versions[i];
      if (same) return; // checked every frame: no allocation until something changed
    }
    this.builtFor = { layout, versions: ghosts.map((g) => g.version) };
    const n = layout.bones.length;
    const positions = new Float32Array(6 * n * ghosts.length);
    const colors = new Float32Array(8 * n * ghosts.length);
    ghosts.forEach((ghost, g) => {
      updateBoneSegments(layout, ghost.world, tailLength);
      const [r, gr, b] = ghost.color;
      for (let s = 0; s < n; s++) {
        const v = 2 * (g * n + s);
        positions.set(layout.heads.subarray(3 * s, 3 * s + 3), 3 * v);
        positions.set(layout.tails.subarray(3 * s, 3 * s + 3), 3 * v + 3);
        for (let k = 0; k < 8; k += 4) {
          colors[4 * v + k] = r;
          colors[4 * v + k + 1] = gr;
          colors[4 * v + k + 2] = b;
          colors[4 * v + k + 3] = ghost.opacity;
        }
      }
    });
    this.count = 2 * n * ghosts.length;
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.positions);
    gl.bufferData(gl.ARRAY_BUFFER, positions, gl.DYNAMIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.colors);
    gl.bufferData(gl.ARRAY_BUFFER, colors, gl.DYNAMIC_DRAW);
  }

  /**
   * Draws the ghosts' bones (the caller sets blending). `tailLength`: as the drawn bones (leaves' length). Leaves the
   * layout's heads and tails at the last ghost's pose: whoever reads them next updates them first.
   */
  draw(
    layout: BoneLayout,
    ghosts: readonly GhostView[],
    tailLength: number,
    viewProjection: ArrayLike<number>,
    model: ArrayLike<number>,
    pixelRatio: number,
  ): void {
    if (ghosts.length === 0 || layout.bones.length === 0) return;
    this.build(layout, ghosts, tailLength);
    const gl = this.gl;
    gl.useProgram(this.line.program);
    twgl.setUniforms(this.line, { u_viewProjection: viewProjection, u_model: model });
    gl.bindVertexArray(this.lineVao);
    gl.drawArrays(gl.LINES, 0, this.count);
    gl.useProgram(this.point.program);
    twgl.setUniforms(this.point, { u_viewProjection: viewProjection, u_pointSize: JOINT_PIXELS * pixelRatio });
    gl.bindVertexArray(this.pointVao);
    gl.drawArrays(gl.POINTS, 0, this.count);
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
