// A shader program compiled and linked without waiting for it. Asking whether a compile succeeded blocks the page
// until the driver is done (0.6–1.1 s for the mesh shader under SwiftShader), so the status is read only when the
// program is first drawn with. Until then the GPU process compiles (on threads of its own where the browser has
// KHR_parallel_shader_compile) while the page goes on loading the document.
import * as twgl from 'twgl.js';

export class LazyProgram {
  private readonly program: WebGLProgram;
  private shaders: WebGLShader[];
  private linked: twgl.ProgramInfo | null = null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    sources: readonly [vertex: string, fragment: string],
    /** Attribute names bound to locations 0, 1, … (so vertex arrays can be made before the program links). */
    attributes: readonly string[] = [],
    /** The error to throw for a program that does not link, given the driver's logs. */
    private readonly failure: (log: string) => Error = (log) => new Error(`shader failed to compile: ${log}`),
  ) {
    const program = gl.createProgram();
    this.shaders = ([gl.VERTEX_SHADER, gl.FRAGMENT_SHADER] as const).map((type, i) => {
      const shader = gl.createShader(type)!;
      gl.shaderSource(shader, sources[i]);
      gl.compileShader(shader);
      gl.attachShader(program, shader);
      return shader;
    });
    attributes.forEach((name, location) => gl.bindAttribLocation(program, location, name));
    gl.linkProgram(program);
    this.program = program;
  }

  /** The linked program with its uniform setters; waits for the driver the first time. */
  get info(): twgl.ProgramInfo {
    if (this.linked) return this.linked;
    const gl = this.gl;
    if (!gl.getProgramParameter(this.program, gl.LINK_STATUS)) {
      const log = [...this.shaders.map((s) => gl.getShaderInfoLog(s) ?? ''), gl.getProgramInfoLog(this.program) ?? '']
        .filter(Boolean)
        .join('\n');
      throw this.failure(log || 'no log');
    }
    for (const shader of this.shaders) {
      gl.detachShader(this.program, shader);
      gl.deleteShader(shader);
    }
    this.shaders = [];
    this.linked = twgl.createProgramInfoFromProgram(gl, this.program);
    return this.linked;
  }

  dispose(): void {
    for (const shader of this.shaders) this.gl.deleteShader(shader);
    this.gl.deleteProgram(this.program);
  }
}
