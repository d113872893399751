// Lines and dots with a colour per vertex (the ghost bones and the motion paths): one position and one colour
// buffer, read by a line program and a point program through a vertex array each.
import type * as twgl from 'twgl.js';

/** A vertex array reading `a_position` (xyz) and `a_color` (rgba) from the two buffers, for `program`. */
export function colorVertexArray(
  gl: WebGL2RenderingContext,
  program: twgl.ProgramInfo,
  positions: WebGLBuffer,
  colors: WebGLBuffer,
): WebGLVertexArrayObject {
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  for (const [name, buffer, size] of [
    ['a_position', positions, 3],
    ['a_color', colors, 4],
  ] as const) {
    const loc = gl.getAttribLocation(program.program, name);
    if (loc < 0) continue;
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, size, gl.FLOAT, false, 0, 0);
  }
  gl.bindVertexArray(null);
  return vao;
}
