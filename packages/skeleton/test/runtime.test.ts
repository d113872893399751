import { mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createSkeleton, RigRuntime, skinFromRest, type Mesh, type Primitive, type RigDocument } from '../src/index';
import { identity64, maxAbsDiff } from './fixtures';

// scene ─ armature (moved, scaled) ─ hips ─ knee ─ hat (a rigid attachment)
//                                 └─ body (the skinned mesh node, with a transform glTF ignores)
const skeleton = createSkeleton([
  { name: 'scene', parent: null },
  { name: 'armature', parent: 'scene', rest: { translation: [0, 1, 0], rotation: [0, 0, 0, 1], scale: [2, 2, 2] } },
  { name: 'hips', parent: 'armature', rest: { translation: [0, 0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
  { name: 'knee', parent: 'hips', rest: { translation: [0, -0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
  { name: 'hat', parent: 'knee', rest: { translation: [0, -0.25, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
  {
    name: 'body',
    parent: 'armature',
    rest: { translation: [3, 0, 0], rotation: [0, 0, Math.SQRT1_2, Math.SQRT1_2], scale: [1, 1, 1] },
  },
]);

// Two vertices in mesh space (= bind space): one on the hips, one blended at the knee.
const legPositions = Float32Array.of(0, 2, 0, 0, 1.5, 0.1);
const leg: Primitive = {
  vertexCount: 2,
  positions: legPositions,
  normals: Float32Array.of(0, 0, 1, 0, 0, 1),
  uvs: null,
  indices: null,
  skin: {
    influences: 4,
    joints: Uint16Array.of(0, 0, 0, 0, 0, 1, 0, 0),
    weights: Float32Array.of(1, 0, 0, 0, 0.5, 0.5, 0, 0),
  },
  morphTargets: [{ positions: Float32Array.of(0, 0, 1, 0, 0, 0), normals: null }],
  material: -1,
};
const hatMesh: Mesh = {
  name: 'hat',
  primitives: [{ ...leg, skin: null, morphTargets: [], positions: Float32Array.of(0, 0, 0, 1, 0, 0) }],
  morphWeights: [],
};
const doc: RigDocument = {
  name: 'test',
  skeleton,
  skins: [skinFromRest(skeleton, 'legs', ['hips', 'knee'])],
  meshes: [{ name: 'leg', primitives: [leg], morphWeights: [0.25] }, hatMesh],
  instances: [
    { node: 'body', mesh: 0, skin: 0, morphWeights: null },
    { node: 'hat', mesh: 1, skin: -1, morphWeights: null },
  ],
  materials: [],
  images: [],
  clips: [
    {
      name: 'kneel',
      duration: 1,
      tracks: [
        {
          target: 'knee',
          path: 'rotation',
          interpolation: 'LINEAR',
          times: Float32Array.of(0, 1),
          values: Float32Array.of(0, 0, 0, 1, ...quat.setAxisAngle(quat.create(), [1, 0, 0], Math.PI / 2)),
        },
        {
          target: 'body',
          path: 'weights',
          interpolation: 'LINEAR',
          times: Float32Array.of(0, 1),
          values: Float32Array.of(0, 1),
        },
      ],
    },
  ],
  scenes: [{ name: 'scene', roots: ['scene'] }],
  scene: 0,
};

describe('RigRuntime', () => {
  it('at rest puts skinned vertices where the bind pose has them (the mesh node transform does not apply)', () => {
    const rt = new RigRuntime(doc).evaluate(null, 0);
    const out = new Float32Array(6),
      outN = new Float32Array(6);
    rt.skinPrimitive(0, 0, out, outN);
    // Mesh defaults weight the morph by 0.25: vertex 0 moves 0.25 in z.
    expect(maxAbsDiff(out, [0, 2, 0.25, 0, 1.5, 0.1])).toBeLessThan(1e-6);
    expect(maxAbsDiff(outN, [0, 0, 1, 0, 0, 1])).toBeLessThan(1e-6);
    // The instance root moves the whole rig, skinned and attached alike.
    mat4.fromTranslation(rt.pose.root, [10, 0, 0]);
    rt.evaluate(null, 0).skinPrimitive(0, 0, out, outN);
    expect(maxAbsDiff(out, [10, 2, 0.25, 10, 1.5, 0.1])).toBeLessThan(1e-6);
    const hat = new Float32Array(6);
    rt.skinPrimitive(1, 0, hat, null);
    // hat world: root · armature · hips · knee · hat = (10, 1 + 2·(0.5 - 0.5 - 0.25), 0), scaled by 2.
    expect(maxAbsDiff(hat, [10, 0.5, 0, 12, 0.5, 0])).toBeLessThan(1e-6);
  });

  it('evaluates a clip: world = B_j · IBM_j · p, and animated morph weights replace the defaults', () => {
    const rt = new RigRuntime(doc).evaluate(0, 1);
    const out = new Float32Array(6);
    rt.skinPrimitive(0, 0, out, null);
    const world = (bone: number) => rt.pose.worldMatrix(bone);
    const ibm = doc.skins[0].inverseBindMatrices;
    const skinned = (j: number, p: vec3) =>
      vec3.transformMat4(
        vec3.create(),
        p,
        mat4.multiply(
          identity64(),
          world(rt.layout.indexOf(doc.skins[0].joints[j])),
          ibm.subarray(16 * j, 16 * j + 16),
        ),
      );
    // Morph weight animated to 1: vertex 0 moves 1 in z before skinning.
    expect(maxAbsDiff(out, skinned(0, [0, 2, 1]))).toBeLessThan(1e-5);
    const blended = vec3.scale(
      vec3.create(),
      vec3.add(vec3.create(), skinned(0, [0, 1.5, 0.1]), skinned(1, [0, 1.5, 0.1])),
      0.5,
    );
    expect(maxAbsDiff(out, blended, 3)).toBeLessThan(1e-5);
    // The knee turned 90° about x carries the hat: hat at knee + 2·(0, 0, -0.25).
    const hat = new Float32Array(6);
    rt.skinPrimitive(1, 0, hat, null);
    expect(maxAbsDiff(hat, [0, 1, -0.5])).toBeLessThan(1e-6);
    // Halfway, the knee is at 45° (slerp): the hat is 0.5 from the knee at 45°.
    rt.evaluate(0, 0.5).skinPrimitive(1, 0, hat, null);
    expect(maxAbsDiff(hat, [0, 1 - 0.5 * Math.SQRT1_2, -0.5 * Math.SQRT1_2])).toBeLessThan(1e-6);
  });

  it('gives T_j = N⁻¹ · B_j · IBM_j for the renderer, and N · T_j · p equals the CPU result', () => {
    const rt = new RigRuntime(doc).evaluate(0, 0.7);
    const T = rt.skinMatrices(0);
    const N = rt.pose.worldMatrix(rt.layout.indexOf('body'));
    const out = new Float32Array(6);
    rt.skinPrimitive(0, 0, out, null, 'dualQuaternion');
    // Vertex 0 is bound rigidly to hips: DQS and the renderer's path agree exactly.
    const morphed = vec3.fromValues(0, 2, 0.7);
    const viaT = vec3.transformMat4(vec3.create(), vec3.transformMat4(vec3.create(), morphed, T.subarray(0, 16)), N);
    expect(maxAbsDiff(out, viaT)).toBeLessThan(1e-5);
    expect(rt.skinMatrices(1)).toHaveLength(0); // a rigid instance has no skin matrices
  });
});
