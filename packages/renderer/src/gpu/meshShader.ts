// The skinned-mesh program: morph targets, then linear or dual-quaternion skinning, then the node matrix.
export const MAX_MORPH_TARGETS = 64;
export const MORPH_TEXTURE_WIDTH = 1024;

/** Fragment modes (u_mode). */
export const enum ShadeMode {
  Lit = 0,
  Silhouette = 1,
  WeightHeat = 2,
  WeightAll = 3,
  Wire = 4,
}

/** Skinning modes (u_skinMode). */
export const enum SkinMode {
  None = 0,
  Linear = 1,
  DualQuaternion = 2,
}

export const meshVertexShader = /* glsl */ `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler2DArray;

in vec3 a_position;
in vec3 a_normal;
in vec2 a_uv;
in uvec4 a_joints0;
in vec4 a_weights0;
in uvec4 a_joints1;
in vec4 a_weights1;

uniform mat4 u_model;          // N: world matrix of the mesh's node
uniform mat3 u_normalMatrix;   // inverse transpose of N
uniform mat4 u_viewProjection;
uniform int u_skinMode;
uniform int u_influences;      // 4 or 8
uniform sampler2D u_joints;    // matrices (4 texels each) or dual quaternion + stretch (5 texels each)
uniform int u_morphCount;
uniform float u_morphWeights[${MAX_MORPH_TARGETS}];
uniform sampler2DArray u_morphs; // layer 2t: position deltas of target t, 2t+1: normal deltas
uniform int u_weightJoint;     // joint whose weight the heat-map shows (-1: none)

out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
out float v_weight;
out vec3 v_boneColor;

vec4 jointTexel(int i) {
  return texelFetch(u_joints, ivec2(i % 1024, i / 1024), 0);
}

mat4 jointMatrix(uint j) {
  int i = int(j) * 4;
  return mat4(jointTexel(i), jointTexel(i + 1), jointTexel(i + 2), jointTexel(i + 3));
}

vec3 boneColor(uint j) {
  // Golden-ratio hues: neighbouring joint indices get clearly different colours.
  float h = fract(float(j) * 0.61803398875 + 0.1);
  vec3 k = clamp(abs(fract(vec3(h) + vec3(0.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
  return mix(vec3(1.0), k, 0.85);
}

void accumulateLinear(uvec4 joints, vec4 weights, inout mat4 m) {
  m += jointMatrix(joints.x) * weights.x + jointMatrix(joints.y) * weights.y
     + jointMatrix(joints.z) * weights.z + jointMatrix(joints.w) * weights.w;
}

void accumulateDual(uint j, float w, vec4 pivot, inout vec4 real, inout vec4 dual, inout mat3 stretch) {
  if (w == 0.0) return;
  int i = int(j) * 5;
  vec4 r = jointTexel(i);
  vec4 d = jointTexel(i + 1);
  stretch += mat3(jointTexel(i + 2).xyz, jointTexel(i + 3).xyz, jointTexel(i + 4).xyz) * w;
  // Antipodality: q and -q are the same rotation; blend along the shorter arc from the pivot.
  float wq = dot(r, pivot) < 0.0 ? -w : w;
  real += r * wq;
  dual += d * wq;
}

void accumulateDual4(uvec4 joints, vec4 weights, vec4 pivot, inout vec4 real, inout vec4 dual, inout mat3 stretch) {
  accumulateDual(joints.x, weights.x, pivot, real, dual, stretch);
  accumulateDual(joints.y, weights.y, pivot, real, dual, stretch);
  accumulateDual(joints.z, weights.z, pivot, real, dual, stretch);
  accumulateDual(joints.w, weights.w, pivot, real, dual, stretch);
}

vec3 rotate(vec4 q, vec3 v) {
  return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v);
}

float jointWeight(uvec4 joints, vec4 weights) {
  int k = u_weightJoint;
  return (int(joints.x) == k ? weights.x : 0.0) + (int(joints.y) == k ? weights.y : 0.0)
       + (int(joints.z) == k ? weights.z : 0.0) + (int(joints.w) == k ? weights.w : 0.0);
}

void main() {
  vec3 position = a_position;
  vec3 normal = a_normal;
  for (int t = 0; t < u_morphCount; t++) {
    float w = u_morphWeights[t];
    if (w == 0.0) continue;
    ivec3 texel = ivec3(gl_VertexID % ${MORPH_TEXTURE_WIDTH}, gl_VertexID / ${MORPH_TEXTURE_WIDTH}, 2 * t);
    position += w * texelFetch(u_morphs, texel, 0).xyz;
    texel.z += 1;
    normal += w * texelFetch(u_morphs, texel, 0).xyz;
  }

  v_weight = 0.0;
  v_boneColor = vec3(0.0);
  bool eight = u_influences == 8;
  if (u_skinMode != 0) {
    v_weight = jointWeight(a_joints0, a_weights0) + (eight ? jointWeight(a_joints1, a_weights1) : 0.0);
    v_boneColor = boneColor(a_joints0.x) * a_weights0.x + boneColor(a_joints0.y) * a_weights0.y
                + boneColor(a_joints0.z) * a_weights0.z + boneColor(a_joints0.w) * a_weights0.w;
    if (eight) {
      v_boneColor += boneColor(a_joints1.x) * a_weights1.x + boneColor(a_joints1.y) * a_weights1.y
                   + boneColor(a_joints1.z) * a_weights1.z + boneColor(a_joints1.w) * a_weights1.w;
    }
  }

  if (u_skinMode == 1) {
    mat4 m = mat4(0.0);
    accumulateLinear(a_joints0, a_weights0, m);
    if (eight) accumulateLinear(a_joints1, a_weights1, m);
    position = (m * vec4(position, 1.0)).xyz;
    normal = mat3(m) * normal;
  } else if (u_skinMode == 2) {
    // Stretch (scale/shear) blended linearly and applied first, then the blended rigid motion.
    vec4 pivot = jointTexel(int(a_joints0.x) * 5);
    vec4 real = vec4(0.0);
    vec4 dual = vec4(0.0);
    mat3 stretch = mat3(0.0);
    accumulateDual4(a_joints0, a_weights0, pivot, real, dual, stretch);
    if (eight) accumulateDual4(a_joints1, a_weights1, pivot, real, dual, stretch);
    float len = length(real);
    real /= len;
    dual /= len;
    vec3 translation = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
    position = rotate(real, stretch * position) + translation;
    normal = rotate(real, stretch * normal);
  }

  vec4 world = u_model * vec4(position, 1.0);
  v_world = world.xyz;
  v_normal = u_normalMatrix * normal;
  v_uv = a_uv;
  gl_Position = u_viewProjection * world;
}
`;

export const meshFragmentShader = /* glsl */ `#version 300 es
precision highp float;

in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
in float v_weight;
in vec3 v_boneColor;

uniform int u_mode;
uniform vec4 u_baseColor;
uniform sampler2D u_baseTexture;
uniform bool u_hasTexture;
uniform bool u_flat;
uniform vec3 u_eye;
uniform vec4 u_wireColor;

out vec4 outColor;

vec3 heat(float w) {
  // Exactly zero is its own colour, so "no influence" never looks like "a little".
  if (w <= 0.0) return vec3(0.13, 0.14, 0.24);
  w = clamp(w, 0.0, 1.0);
  // blue → cyan → green → yellow → red
  vec3 c = w < 0.25 ? mix(vec3(0.0, 0.0, 1.0), vec3(0.0, 1.0, 1.0), w * 4.0)
         : w < 0.5  ? mix(vec3(0.0, 1.0, 1.0), vec3(0.0, 1.0, 0.0), (w - 0.25) * 4.0)
         : w < 0.75 ? mix(vec3(0.0, 1.0, 0.0), vec3(1.0, 1.0, 0.0), (w - 0.5) * 4.0)
         :            mix(vec3(1.0, 1.0, 0.0), vec3(1.0, 0.0, 0.0), (w - 0.75) * 4.0);
  return c;
}

void main() {
  if (u_mode == 1) { outColor = vec4(1.0); return; }
  if (u_mode == 4) { outColor = u_wireColor; return; }

  vec3 n = u_flat ? cross(dFdx(v_world), dFdy(v_world)) : v_normal;
  n = length(n) > 0.0 ? normalize(n) : vec3(0.0, 1.0, 0.0);
  vec3 toEye = normalize(u_eye - v_world);
  if (dot(n, toEye) < 0.0) n = -n; // two-sided lighting: inner faces stay lit
  // A head light slightly above the eye plus a sky fill: every visible face gets some light.
  vec3 lightDir = normalize(toEye + vec3(0.0, 0.35, 0.0));
  float diffuse = max(dot(n, lightDir), 0.0);
  float fill = 0.5 + 0.5 * n.y;
  vec3 h = normalize(lightDir + toEye);
  float specular = pow(max(dot(n, h), 0.0), 48.0) * 0.25;

  if (u_mode == 2 || u_mode == 3) {
    vec3 c = u_mode == 2 ? heat(v_weight) : v_boneColor;
    outColor = vec4(c * (0.65 + 0.35 * diffuse), 1.0);
    return;
  }

  vec4 base = u_baseColor;
  if (u_hasTexture) base *= texture(u_baseTexture, v_uv);
  vec3 color = base.rgb * (0.18 * fill + 0.82 * diffuse) + vec3(specular);
  outColor = vec4(color, 1.0);
}
`;
