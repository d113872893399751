// The skinned-mesh program: morph targets, then linear or dual-quaternion skinning, then the node matrix.
// One source, compiled into variants by #define (see MeshPrograms): SwiftShader, and GPUs generally, run
// both sides of a branch on a uniform, so a variant per feature set is much faster than uniform switches.
import { JOINT_ROW_SHIFT, JOINT_ROWS } from './skinTexture';

export const MAX_MORPH_TARGETS = 64;

/** Fixed attribute locations, shared by every variant so one VAO per primitive serves them all. */
export const MESH_ATTRIBUTES = ['a_position', 'a_normal', 'a_uv', 'a_joints0', 'a_weights0', 'a_joints1', 'a_weights1'];
export const MORPH_TEXTURE_WIDTH = 1024;

/** Fragment variants (SHADE). */
export const enum ShadeMode {
  Lit = 0,
  Silhouette = 1,
  WeightHeat = 2,
  WeightAll = 3,
  Wire = 4,
  /** Onion-skin ghost: one tint, lit a little, see-through (u_ghostColor's alpha). */
  Ghost = 5,
}

/** Skinning variants (SKIN_MODE). */
export const enum SkinMode {
  None = 0,
  Linear = 1,
  DualQuaternion = 2,
}

export const meshVertexShader = /* glsl */ `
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
uniform sampler2D u_joints;    // 3×4 affine matrices (3 texels each) or dual quaternion + stretch (5 texels each)
uniform int u_morphCount;       // SKIN_MODE 0 none, 1 linear, 2 dual quaternion; INFLUENCES 1, 2, 4 or 8; MORPH
uniform float u_morphWeights[${MAX_MORPH_TARGETS}];
uniform sampler2DArray u_morphs; // layer 2t: position deltas of target t, 2t+1: normal deltas
uniform int u_weightJoint;     // joint whose weight the heat-map shows (-1: none)
uniform float u_rigidWeight;   // heat-map weight of an unskinned mesh: 1 under the shown bone, else 0

out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
out float v_weight;
out vec3 v_boneColor;

// Joint j's first texel (see SkinTexture): a shift and a mask, computed once per influence.
ivec2 jointAddress(uint j, int texels) {
  return ivec2(int(j >> ${JOINT_ROW_SHIFT}u) * texels, int(j & ${JOINT_ROWS - 1}u));
}

vec4 jointTexel(ivec2 address, int k) {
  return texelFetch(u_joints, address + ivec2(k, 0), 0);
}

vec3 boneColor(uint j) {
  // Golden-ratio hues: neighbouring joint indices get clearly different colours.
  float h = fract(float(j) * 0.61803398875 + 0.1);
  vec3 k = clamp(abs(fract(vec3(h) + vec3(0.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
  return mix(vec3(1.0), k, 0.85);
}

// Linear skinning blends the 3×4 affine rows of the joints' matrices (3 texels each).
void accumulateLinear(uint j, float w, inout vec4 r0, inout vec4 r1, inout vec4 r2) {
  ivec2 a = jointAddress(j, 3);
  r0 += jointTexel(a, 0) * w;
  r1 += jointTexel(a, 1) * w;
  r2 += jointTexel(a, 2) * w;
}

void accumulateLinear4(uvec4 joints, vec4 weights, inout vec4 r0, inout vec4 r1, inout vec4 r2) {
  accumulateLinear(joints.x, weights.x, r0, r1, r2);
  accumulateLinear(joints.y, weights.y, r0, r1, r2);
  accumulateLinear(joints.z, weights.z, r0, r1, r2);
  accumulateLinear(joints.w, weights.w, r0, r1, r2);
}

void accumulateDual(uint j, float w, vec4 pivot, inout vec4 real, inout vec4 dual, inout mat3 stretch) {
  if (w == 0.0) return;
  ivec2 a = jointAddress(j, 5);
  vec4 r = jointTexel(a, 0);
  vec4 d = jointTexel(a, 1);
  stretch += mat3(jointTexel(a, 2).xyz, jointTexel(a, 3).xyz, jointTexel(a, 4).xyz) * w;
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
#if MORPH
  for (int t = 0; t < u_morphCount; t++) {
    float w = u_morphWeights[t];
    if (w == 0.0) continue;
    ivec3 texel = ivec3(gl_VertexID % ${MORPH_TEXTURE_WIDTH}, gl_VertexID / ${MORPH_TEXTURE_WIDTH}, 2 * t);
    position += w * texelFetch(u_morphs, texel, 0).xyz;
    texel.z += 1;
    normal += w * texelFetch(u_morphs, texel, 0).xyz;
  }
#endif

#if SHADE == 2 && SKIN_MODE == 0
  v_weight = u_rigidWeight;
#elif SHADE == 2
  v_weight = jointWeight(a_joints0, a_weights0);
#if INFLUENCES == 8
  v_weight += jointWeight(a_joints1, a_weights1);
#endif
#elif SHADE == 3
  v_boneColor = boneColor(a_joints0.x) * a_weights0.x + boneColor(a_joints0.y) * a_weights0.y
              + boneColor(a_joints0.z) * a_weights0.z + boneColor(a_joints0.w) * a_weights0.w;
#if INFLUENCES == 8
  v_boneColor += boneColor(a_joints1.x) * a_weights1.x + boneColor(a_joints1.y) * a_weights1.y
               + boneColor(a_joints1.z) * a_weights1.z + boneColor(a_joints1.w) * a_weights1.w;
#endif
#endif

#if SKIN_MODE == 1
  // Only the slots the primitive's data uses (INFLUENCES, see usedInfluences): the others weigh exactly 0.
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
#if INFLUENCES == 1
  accumulateLinear(a_joints0.x, a_weights0.x, r0, r1, r2);
#elif INFLUENCES == 2
  accumulateLinear(a_joints0.x, a_weights0.x, r0, r1, r2);
  accumulateLinear(a_joints0.y, a_weights0.y, r0, r1, r2);
#else
  accumulateLinear4(a_joints0, a_weights0, r0, r1, r2);
#endif
#if INFLUENCES == 8
  accumulateLinear4(a_joints1, a_weights1, r0, r1, r2);
#endif
  vec4 p = vec4(position, 1.0);
  position = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
  normal = vec3(dot(r0.xyz, normal), dot(r1.xyz, normal), dot(r2.xyz, normal));
#elif SKIN_MODE == 2
  // Stretch (scale/shear) blended linearly and applied first, then the blended rigid motion.
  vec4 pivot = jointTexel(jointAddress(a_joints0.x, 5), 0);
  vec4 real = vec4(0.0);
  vec4 dual = vec4(0.0);
  mat3 stretch = mat3(0.0);
#if INFLUENCES == 1
  accumulateDual(a_joints0.x, a_weights0.x, pivot, real, dual, stretch);
#elif INFLUENCES == 2
  accumulateDual(a_joints0.x, a_weights0.x, pivot, real, dual, stretch);
  accumulateDual(a_joints0.y, a_weights0.y, pivot, real, dual, stretch);
#else
  accumulateDual4(a_joints0, a_weights0, pivot, real, dual, stretch);
#endif
#if INFLUENCES == 8
  accumulateDual4(a_joints1, a_weights1, pivot, real, dual, stretch);
#endif
  float len = length(real);
  real /= len;
  dual /= len;
  vec3 translation = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
  position = rotate(real, stretch * position) + translation;
  normal = rotate(real, stretch * normal);
#endif

  vec4 world = u_model * vec4(position, 1.0);
  v_world = world.xyz;
  v_normal = u_normalMatrix * normal;
  v_uv = a_uv;
  gl_Position = u_viewProjection * world;
}
`;

export const meshFragmentShader = /* glsl */ `
precision highp float;

in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
in float v_weight;
in vec3 v_boneColor;

// SHADE (a ShadeMode), FLAT, TEXTURE
uniform vec4 u_baseColor;
uniform sampler2D u_baseTexture;
uniform vec3 u_eye;
uniform vec4 u_wireColor;
uniform vec4 u_ghostColor;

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
#if SHADE == 1
  outColor = vec4(1.0);
#elif SHADE == 4
  outColor = u_wireColor;
#else
#if FLAT
  vec3 n = cross(dFdx(v_world), dFdy(v_world));
#else
  vec3 n = v_normal;
#endif
  n = length(n) > 0.0 ? normalize(n) : vec3(0.0, 1.0, 0.0);
  vec3 toEye = normalize(u_eye - v_world);
  if (dot(n, toEye) < 0.0) n = -n; // two-sided lighting: inner faces stay lit
  // A head light slightly above the eye plus a sky fill: every visible face gets some light.
  vec3 lightDir = normalize(toEye + vec3(0.0, 0.35, 0.0));
  float diffuse = max(dot(n, lightDir), 0.0);
#if SHADE == 5
  outColor = vec4(u_ghostColor.rgb * (0.45 + 0.55 * diffuse), u_ghostColor.a);
#elif SHADE == 2 || SHADE == 3
#if SHADE == 2
  vec3 c = heat(v_weight);
#else
  vec3 c = v_boneColor;
#endif
  outColor = vec4(c * (0.65 + 0.35 * diffuse), 1.0);
#else
  float fill = 0.5 + 0.5 * n.y;
  vec3 h = normalize(lightDir + toEye);
  float specular = pow(max(dot(n, h), 0.0), 48.0) * 0.25;
  vec4 base = u_baseColor;
#if TEXTURE
  base *= texture(u_baseTexture, v_uv);
#endif
  outColor = vec4(base.rgb * (0.18 * fill + 0.82 * diffuse) + vec3(specular), 1.0);
#endif
#endif
}
`;

export interface MeshVariant {
  readonly skin: SkinMode;
  /** Weight slots the primitive's data uses: 1, 2, 4 or 8 (see usedInfluences). */
  readonly influences: 1 | 2 | 4 | 8;
  readonly morph: boolean;
  readonly shade: ShadeMode;
  readonly flat: boolean;
  readonly texture: boolean;
}

/** Vertex and fragment sources of one variant. */
export function meshShaderSources(v: MeshVariant): [string, string] {
  const defines =
    `#version 300 es\n#define SKIN_MODE ${v.skin}\n#define INFLUENCES ${v.influences}\n#define MORPH ${+v.morph}\n` +
    `#define SHADE ${v.shade}\n#define FLAT ${+v.flat}\n#define TEXTURE ${+v.texture}\n`;
  return [defines + meshVertexShader, defines + meshFragmentShader];
}
