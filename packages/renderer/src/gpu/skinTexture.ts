// Joint data in an RGBA32F texture read with texelFetch. A joint's texels sit side by side in one row, and
// joint j is at column block j >> 10, row j & 1023: the vertex shader finds a joint's address with a shift and
// a mask once per influence (no integer division, which SwiftShader and many GPUs do slowly), then reads the
// texels beside it. 1,024 rows stay inside WebGL2's minimum texture size (2,048); 5,000 joints take 5 blocks.
export const JOINT_ROWS = 1024;
export const JOINT_ROW_SHIFT = 10;

/** Texels per joint of linear skinning: the top three rows of the 4×4 skin matrix (an affine 3×4). */
export const AFFINE_TEXELS = 3;

export class SkinTexture {
  readonly texture: WebGLTexture;
  readonly rows: number;
  readonly blocks: number;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly jointCount: number,
    /** Texels per joint (3: an affine matrix, 5: a dual quaternion and its stretch). */
    readonly texelsPerJoint: number,
  ) {
    this.rows = Math.max(1, Math.min(JOINT_ROWS, jointCount));
    this.blocks = Math.max(1, Math.ceil(jointCount / JOINT_ROWS));
    this.texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, texelsPerJoint * this.blocks, this.rows);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  }

  /** Uploads `floats`: 4 × texelsPerJoint per joint, joint after joint (one block of 1,024 joints per call). */
  upload(floats: Float32Array): void {
    const gl = this.gl;
    const perJoint = 4 * this.texelsPerJoint;
    const joints = Math.min(this.jointCount, Math.floor(floats.length / perJoint));
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    for (let first = 0; first < joints; first += JOINT_ROWS) {
      const rows = Math.min(JOINT_ROWS, joints - first);
      const data = floats.subarray(first * perJoint, (first + rows) * perJoint);
      const x = (first >> JOINT_ROW_SHIFT) * this.texelsPerJoint;
      gl.texSubImage2D(gl.TEXTURE_2D, 0, x, 0, this.texelsPerJoint, rows, gl.RGBA, gl.FLOAT, data);
    }
  }

  dispose(): void {
    this.gl.deleteTexture(this.texture);
  }
}

/**
 * Writes the top three rows of each column-major 4×4 matrix of `matrices` (12 floats per joint) into `out`: the
 * bottom row of a skin matrix is (0, 0, 0, 1), so the shader needs 3 texels a joint, not 4.
 */
export function matricesToAffine(matrices: Float32Array, count: number, out: Float32Array): void {
  for (let j = 0; j < count; j++) {
    const m = 16 * j,
      o = 12 * j;
    for (let r = 0; r < 3; r++) {
      out[o + 4 * r] = matrices[m + r];
      out[o + 4 * r + 1] = matrices[m + 4 + r];
      out[o + 4 * r + 2] = matrices[m + 8 + r];
      out[o + 4 * r + 3] = matrices[m + 12 + r];
    }
  }
}
