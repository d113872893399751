// GPU copy of one primitive: vertex buffers, triangle and edge index buffers, morph target texture.
import * as twgl from 'twgl.js';
import type { Primitive, SkinWeights } from '@bonework/skeleton';
import { MESH_ATTRIBUTES, MORPH_TEXTURE_WIDTH } from './meshShader';
import { usedInfluences, type InfluenceCount } from './influences';

export class PrimitiveGpu {
  readonly triangles: twgl.VertexArrayInfo;
  /** Unique edges as a line list, for the wireframe overlay. */
  readonly edges: twgl.VertexArrayInfo;
  readonly morphTexture: WebGLTexture | null;
  readonly morphCount: number;
  readonly influences: 0 | 4 | 8;
  /** The weight slots the shader reads (see usedInfluences): grows when painting weighs a higher slot. */
  usedInfluences: InfluenceCount;
  /** The skin weights the buffers hold (replaced, never edited in place: see @bonework/skeleton). */
  skin: SkinWeights | null;
  private readonly jointBuffer: WebGLBuffer | null;
  private readonly weightBuffer: WebGLBuffer | null;
  private readonly buffers: WebGLBuffer[] = [];

  constructor(
    private readonly gl: WebGL2RenderingContext,
    primitive: Primitive,
  ) {
    const n = primitive.vertexCount;
    const skin = primitive.skin;
    this.influences = skin ? skin.influences : 0;
    this.usedInfluences = skin ? usedInfluences(skin) : 1;
    this.skin = skin;
    const arrays: twgl.Arrays = {
      a_position: { numComponents: 3, data: primitive.positions },
    };
    // Missing attributes use the constant values set once per context (see Renderer.setConstantAttributes).
    if (primitive.normals) arrays.a_normal = { numComponents: 3, data: primitive.normals };
    if (primitive.uvs) arrays.a_uv = { numComponents: 2, data: primitive.uvs };
    this.jointBuffer = null;
    this.weightBuffer = null;
    if (skin) {
      const stride = skin.influences;
      this.jointBuffer = this.makeBuffer(skin.joints);
      this.weightBuffer = this.makeBuffer(skin.weights);
      const joints = { buffer: this.jointBuffer, numComponents: 4, type: gl.UNSIGNED_SHORT, stride: 2 * stride };
      const weights = { buffer: this.weightBuffer, numComponents: 4, type: gl.FLOAT, stride: 4 * stride };
      arrays.a_joints0 = { ...joints, offset: 0 };
      arrays.a_weights0 = { ...weights, offset: 0 };
      if (stride === 8) {
        arrays.a_joints1 = { ...joints, offset: 8 };
        arrays.a_weights1 = { ...weights, offset: 16 };
      }
    }
    const triangleIndices = primitive.indices ?? sequence(n);
    const triangleInfo = twgl.createBufferInfoFromArrays(gl, { ...arrays, indices: triangleIndices });
    this.triangles = meshVertexArray(gl, triangleInfo);
    const edgeInfo = twgl.createBufferInfoFromArrays(
      gl,
      { indices: uniqueEdges(triangleIndices) },
      { ...triangleInfo, indices: undefined },
    );
    this.edges = meshVertexArray(gl, edgeInfo);
    for (const info of [triangleInfo, edgeInfo]) {
      if (info.indices) this.buffers.push(info.indices);
      for (const attrib of Object.values(info.attribs ?? {})) if (attrib.buffer) this.buffers.push(attrib.buffer);
    }

    this.morphCount = primitive.morphTargets.length;
    this.morphTexture = this.morphCount ? this.uploadMorphTargets(primitive) : null;
  }

  private makeBuffer(data: ArrayBufferView): WebGLBuffer {
    const gl = this.gl;
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.DYNAMIC_DRAW);
    this.buffers.push(buffer);
    return buffer;
  }

  /** Layer 2t holds target t's position deltas, 2t+1 its normal deltas (zero when absent); texel = vertex. */
  private uploadMorphTargets(primitive: Primitive): WebGLTexture {
    const gl = this.gl;
    const n = primitive.vertexCount;
    const rows = Math.max(1, Math.ceil(n / MORPH_TEXTURE_WIDTH));
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, texture);
    gl.texStorage3D(gl.TEXTURE_2D_ARRAY, 1, gl.RGBA32F, MORPH_TEXTURE_WIDTH, rows, 2 * this.morphCount);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    const layer = new Float32Array(MORPH_TEXTURE_WIDTH * rows * 4);
    primitive.morphTargets.forEach((target, t) => {
      [target.positions, target.normals].forEach((deltas, k) => {
        layer.fill(0);
        if (deltas) for (let v = 0; v < n; v++) layer.set(deltas.subarray(3 * v, 3 * v + 3), 4 * v);
        gl.texSubImage3D(
          gl.TEXTURE_2D_ARRAY,
          0,
          0,
          0,
          2 * t + k,
          MORPH_TEXTURE_WIDTH,
          rows,
          1,
          gl.RGBA,
          gl.FLOAT,
          layer,
        );
      });
    });
    return texture;
  }

  /** Re-uploads the joints and weights of vertices [first, first + count) from `primitive.skin`. */
  updateSkinWeights(primitive: Primitive, first: number, count: number): void {
    const gl = this.gl;
    const skin = primitive.skin;
    if (!skin || !this.jointBuffer || !this.weightBuffer) return;
    // A whole new skin may use fewer slots; a range only adds to what the rest of the vertices use.
    const whole = first === 0 && count >= primitive.vertexCount;
    const used = usedInfluences(skin, first, count);
    this.usedInfluences = whole ? used : (Math.max(this.usedInfluences, used) as InfluenceCount);
    this.skin = skin;
    const k = skin.influences;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.jointBuffer);
    gl.bufferSubData(gl.ARRAY_BUFFER, first * k * 2, skin.joints, first * k, count * k);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.weightBuffer);
    gl.bufferSubData(gl.ARRAY_BUFFER, first * k * 4, skin.weights, first * k, count * k);
  }

  dispose(): void {
    const gl = this.gl;
    gl.deleteVertexArray(this.triangles.vertexArrayObject ?? null);
    gl.deleteVertexArray(this.edges.vertexArrayObject ?? null);
    for (const buffer of new Set(this.buffers)) gl.deleteBuffer(buffer);
    if (this.morphTexture) gl.deleteTexture(this.morphTexture);
  }
}

/**
 * A vertex array of `info`'s buffers at the mesh shader's fixed attribute locations (MESH_ATTRIBUTES, bound in
 * every variant), so it is made without a linked program: no mesh program is compiled before the first frame
 * asks for the variant it draws.
 */
function meshVertexArray(gl: WebGL2RenderingContext, info: twgl.BufferInfo): twgl.VertexArrayInfo {
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  for (const [name, a] of Object.entries(info.attribs ?? {})) {
    const location = MESH_ATTRIBUTES.indexOf(name);
    if (location < 0 || !a.buffer) continue;
    gl.bindBuffer(gl.ARRAY_BUFFER, a.buffer);
    gl.enableVertexAttribArray(location);
    const size = a.numComponents ?? 4;
    // The joint indices are integers in the shader (uvec4): they need the integer pointer.
    if (name.startsWith('a_joints'))
      gl.vertexAttribIPointer(location, size, a.type ?? gl.UNSIGNED_SHORT, a.stride ?? 0, a.offset ?? 0);
    else gl.vertexAttribPointer(location, size, a.type ?? gl.FLOAT, a.normalize ?? false, a.stride ?? 0, a.offset ?? 0);
  }
  if (info.indices) gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, info.indices);
  gl.bindVertexArray(null);
  return { numElements: info.numElements, elementType: info.elementType, vertexArrayObject: vao };
}

function sequence(n: number): Uint32Array {
  const out = new Uint32Array(n - (n % 3));
  for (let i = 0; i < out.length; i++) out[i] = i;
  return out;
}

/** Each triangle edge once, as pairs of vertex indices. */
export function uniqueEdges(indices: Uint32Array): Uint32Array {
  // Linear time and typed arrays only: the edges grouped by their lower vertex (counting sort), then each
  // group deduplicated with a stamp per vertex. A Set of numeric keys took 10 s on a 1M-vertex mesh.
  const triangles = Math.floor(indices.length / 3);
  let vertices = 0;
  for (let i = 0; i < 3 * triangles; i++) vertices = Math.max(vertices, indices[i] + 1);
  const start = new Uint32Array(vertices + 1);
  for (let t = 0; t < 3 * triangles; t += 3)
    for (let e = 0; e < 3; e++) start[Math.min(indices[t + e], indices[t + ((e + 1) % 3)]) + 1]++;
  for (let v = 0; v < vertices; v++) start[v + 1] += start[v];
  const fill = start.slice(0, vertices);
  const higher = new Uint32Array(3 * triangles);
  for (let t = 0; t < 3 * triangles; t += 3) {
    for (let e = 0; e < 3; e++) {
      const a = indices[t + e],
        b = indices[t + ((e + 1) % 3)];
      higher[fill[Math.min(a, b)]++] = Math.max(a, b);
    }
  }
  const stamp = new Int32Array(vertices).fill(-1);
  const out = new Uint32Array(2 * higher.length);
  let n = 0;
  for (let lo = 0; lo < vertices; lo++) {
    for (let k = start[lo]; k < start[lo + 1]; k++) {
      const hi = higher[k];
      if (stamp[hi] === lo) continue;
      stamp[hi] = lo;
      out[n++] = lo;
      out[n++] = hi;
    }
  }
  return out.slice(0, n);
}
