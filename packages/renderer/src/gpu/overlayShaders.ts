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
out vec3 v_normal;
out vec4 v_color;
void main() {
  mat4 m = mat4(a_m0, a_m1, a_m2, a_m3);
  v_normal = mat3(m) * a_normal;
  v_color = a_color;
  gl_Position = u_viewProjection * m * vec4(a_position, 1.0);
}
`;

export const boneFragmentShader = /* glsl */ `#version 300 es
precision mediump float;
in vec3 v_normal;
in vec4 v_color;
uniform vec3 u_viewDir;
uniform float u_alpha;
out vec4 outColor;
void main() {
  vec3 n = normalize(v_normal);
  float light = 0.55 + 0.45 * abs(dot(n, u_viewDir));
  outColor = vec4(v_color.rgb * light, v_color.a * u_alpha);
}
`;
