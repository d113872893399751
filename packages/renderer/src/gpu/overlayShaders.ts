// Programs for what is drawn over the model: grid and axes lines, and bones as instanced shapes.

export const lineVertexShader = /* glsl */ `#version 300 es
in vec3 a_position;
in vec4 a_color;
uniform mat4 u_viewProjection;
uniform mat4 u_model;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_viewProjection * u_model * vec4(a_position, 1.0);
}
`;

export const lineFragmentShader = /* glsl */ `#version 300 es
precision mediump float;
in vec4 v_color;
out vec4 outColor;
void main() { outColor = v_color; }
`;

/** One instance per bone shape: a_m0..a_m3 are the columns of its model matrix. */
export const boneVertexShader = /* glsl */ `#version 300 es
in vec3 a_position;
in vec3 a_normal;
in vec4 a_m0;
in vec4 a_m1;
in vec4 a_m2;
in vec4 a_m3;
in vec4 a_color;
uniform mat4 u_viewProjection;
// The outline pass: every vertex moves u_outline pixels away from the shape's centre on screen
// (u_pixel: clip units per pixel), so the shape drawn behind the bones shows as a dark rim around each.
uniform float u_outline;
uniform vec2 u_pixel;
uniform vec3 u_centre;
out vec3 v_normal;
out vec4 v_color;
void main() {
  mat4 m = mat4(a_m0, a_m1, a_m2, a_m3);
  v_normal = mat3(m) * a_normal;
  v_color = a_color;
  vec4 clip = u_viewProjection * m * vec4(a_position, 1.0);
  if (u_outline > 0.0) {
    vec4 centre = u_viewProjection * m * vec4(u_centre, 1.0);
    vec2 away = (clip.xy / clip.w - centre.xy / centre.w) / u_pixel;
    float len = length(away);
    if (len > 1e-4) clip.xy += away / len * u_outline * u_pixel * clip.w;
  }
  gl_Position = clip;
}
`;

export const boneFragmentShader = /* glsl */ `#version 300 es
precision mediump float;
in vec3 v_normal;
in vec4 v_color;
uniform vec3 u_viewDir;
uniform float u_alpha;
uniform highp float u_outline; // shared with the vertex shader: the same precision
out vec4 outColor;
void main() {
  if (u_outline > 0.0) {
    outColor = vec4(0.04, 0.04, 0.06, u_alpha);
    return;
  }
  vec3 n = normalize(v_normal);
  float light = 0.55 + 0.45 * abs(dot(n, u_viewDir));
  outColor = vec4(v_color.rgb * light, v_color.a * u_alpha);
}
`;

/** Round dots of a fixed size in pixels (motion path frames and keys). */
export const pointVertexShader = /* glsl */ `#version 300 es
in vec3 a_position;
in vec4 a_color;
uniform mat4 u_viewProjection;
uniform float u_pointSize;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_viewProjection * vec4(a_position, 1.0);
  gl_PointSize = u_pointSize;
}
`;

export const pointFragmentShader = /* glsl */ `#version 300 es
precision mediump float;
in vec4 v_color;
out vec4 outColor;
void main() {
  vec2 d = gl_PointCoord - vec2(0.5);
  if (dot(d, d) > 0.25) discard;
  outColor = v_color;
}
`;
