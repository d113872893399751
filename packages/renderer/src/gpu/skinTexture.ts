// Joint data in an RGBA32F texture read with texelFetch: rows of SKIN_TEXTURE_WIDTH texels, so any
// joint count fits (a 1,000-bone skin needs 4 rows of 1,024 texels). Matrices take 4 texels (columns),
// dual quaternions 2.
export const SKIN_TEXTURE_WIDTH = 1024;

export class SkinTexture {
  readonly texture: WebGLTexture;
  private readonly staging: Float32Array;
  readonly rows: number;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    texelCount: number,
  ) {
    this.rows = Math.max(1, Math.ceil(texelCount / SKIN_TEXTURE_WIDTH));
    this.staging = new Float32Array(SKIN_TEXTURE_WIDTH * this.rows * 4);
    this.texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, SKIN_TEXTURE_WIDTH, this.rows);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  }

  /** Uploads `floats` (4 per texel), only the rows it covers. */
  upload(floats: Float32Array): void {
    const gl = this.gl;
    const texels = Math.ceil(floats.length / 4);
    const rows = Math.min(this.rows, Math.max(1, Math.ceil(texels / SKIN_TEXTURE_WIDTH)));
    let data = floats;
    if (floats.length !== rows * SKIN_TEXTURE_WIDTH * 4) {
      this.staging.set(floats.subarray(0, Math.min(floats.length, this.staging.length)));
      data = this.staging.subarray(0, rows * SKIN_TEXTURE_WIDTH * 4);
    }
    gl.bindTexture(gl.TEXTURE_2D, this.texture);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, SKIN_TEXTURE_WIDTH, rows, gl.RGBA, gl.FLOAT, data);
  }

  dispose(): void {
    this.gl.deleteTexture(this.texture);
  }
}
