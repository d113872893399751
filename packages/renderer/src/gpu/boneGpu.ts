// Instanced bone shapes: one buffer of per-instance (model matrix, colour) for each shape.
import * as twgl from 'twgl.js';
import type { Shape } from './shapes';

const FLOATS_PER_INSTANCE = 20; // mat4 + rgba

export class InstancedShape {
  private readonly vao: twgl.VertexArrayInfo;
  private readonly instanceBuffer: WebGLBuffer;
  private readonly buffers: WebGLBuffer[];
  private capacity: number;
  /** Per-instance data, filled by the caller before `draw`. */
  data: Float32Array;
  private readonly vertexCount: number;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    program: twgl.ProgramInfo,
    shape: Shape,
    capacity: number,
  ) {
    this.capacity = Math.max(1, capacity);
    this.data = new Float32Array(this.capacity * FLOATS_PER_INSTANCE);
    this.instanceBuffer = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.instanceBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, this.data.byteLength, gl.DYNAMIC_DRAW);
    const stride = FLOATS_PER_INSTANCE * 4;
    const column = (k: number) => ({
      buffer: this.instanceBuffer,
      numComponents: 4,
      stride,
      offset: 16 * k,
      divisor: 1,
    });
    const info = twgl.createBufferInfoFromArrays(gl, {
      a_position: { numComponents: 3, data: shape.positions },
      a_normal: { numComponents: 3, data: shape.normals },
      a_m0: column(0),
      a_m1: column(1),
      a_m2: column(2),
      a_m3: column(3),
      a_color: column(4),
    });
    this.vertexCount = shape.positions.length / 3;
    this.vao = twgl.createVertexArrayInfo(gl, program, info);
    this.buffers = [this.instanceBuffer, info.attribs!.a_position.buffer, info.attribs!.a_normal.buffer];
  }

  /** Writes instance `i`: a column-major matrix and a colour. */
  set(i: number, matrix: ArrayLike<number>, r: number, g: number, b: number, a: number): void {
    if (i >= this.capacity) {
      this.capacity = Math.max(i + 1, 2 * this.capacity);
      const grown = new Float32Array(this.capacity * FLOATS_PER_INSTANCE);
      grown.set(this.data);
      this.data = grown;
      const gl = this.gl;
      gl.bindBuffer(gl.ARRAY_BUFFER, this.instanceBuffer);
      gl.bufferData(gl.ARRAY_BUFFER, this.data.byteLength, gl.DYNAMIC_DRAW);
    }
    const o = i * FLOATS_PER_INSTANCE;
    for (let k = 0; k < 16; k++) this.data[o + k] = matrix[k];
    this.data[o + 16] = r;
    this.data[o + 17] = g;
    this.data[o + 18] = b;
    this.data[o + 19] = a;
  }

  draw(count: number): void {
    if (!count) return;
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.instanceBuffer);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, this.data, 0, count * FLOATS_PER_INSTANCE);
    gl.bindVertexArray(this.vao.vertexArrayObject!);
    gl.drawArraysInstanced(gl.TRIANGLES, 0, this.vertexCount, count);
  }

  dispose(): void {
    this.gl.deleteVertexArray(this.vao.vertexArrayObject ?? null);
    for (const b of this.buffers) this.gl.deleteBuffer(b);
  }
}
