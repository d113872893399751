// A small rigged document built in code: Root → Hip → Spine → Head, Hip → Leg; a skinned mesh under "Body".
import { mat4, quat } from 'gl-matrix';
import { createSkeleton, restWorldMatrices, type Quat, type RigDocument } from '@bonework/skeleton';

const turn = (deg: number): Quat => {
  const q = quat.setAxisAngle(quat.create(), [0, 0, 1], (deg * Math.PI) / 180);
  return [q[0], q[1], q[2], q[3]];
};

export function makeRig(): RigDocument {
  const skeleton = createSkeleton([
    { name: 'Body', parent: null },
    { name: 'Root', parent: null, rest: { translation: [0, 1, 0], rotation: turn(10), scale: [1, 1, 1] } },
    { name: 'Hip', parent: 'Root', rest: { translation: [0, 0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    { name: 'Spine', parent: 'Hip', rest: { translation: [0, 1, 0.2], rotation: turn(20), scale: [1, 1, 1] } },
    { name: 'Head', parent: 'Spine', rest: { translation: [0, 1, 0], rotation: turn(-15), scale: [1.1, 1.1, 1.1] } },
    { name: 'Leg', parent: 'Hip', rest: { translation: [0.3, -0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
  ]);
  const joints = ['Hip', 'Spine', 'Head', 'Leg'];
  const world = restWorldMatrices(skeleton);
  const inverseBindMatrices = new Float32Array(16 * joints.length);
  joints.forEach((name, j) => {
    const b = skeleton.bones.findIndex((bone) => bone.name === name);
    mat4.invert(inverseBindMatrices.subarray(16 * j, 16 * j + 16), world.subarray(16 * b, 16 * b + 16));
  });
  // Six vertices with different mixes of the four joints.
  const positions = Float32Array.from([0, 1.5, 0, 0.1, 2.4, 0, 0, 3.5, 0.1, 0.3, 1, 0, 0.2, 2, 0, -0.1, 3, 0]);
  const skinJoints = Uint16Array.from([0, 0, 0, 0, 1, 0, 0, 0, 2, 1, 0, 0, 3, 0, 0, 0, 1, 0, 3, 0, 2, 1, 0, 0]);
  const skinWeights = Float32Array.from([
    1, 0, 0, 0, 0.7, 0.3, 0, 0, 0.6, 0.4, 0, 0, 1, 0, 0, 0, 0.5, 0.3, 0.2, 0, 0.5, 0.5, 0, 0,
  ]);
  return {
    name: 'Fixture',
    skeleton,
    skins: [{ name: 'Skin', joints, inverseBindMatrices, skeletonRoot: 'Hip' }],
    meshes: [
      {
        name: 'BodyMesh',
        morphWeights: [],
        primitives: [
          {
            vertexCount: 6,
            positions,
            normals: null,
            uvs: null,
            indices: Uint32Array.from([0, 1, 2, 3, 4, 5]),
            skin: { influences: 4, joints: skinJoints, weights: skinWeights },
            morphTargets: [],
            material: -1,
          },
        ],
      },
    ],
    instances: [{ node: 'Body', mesh: 0, skin: 0, morphWeights: null }],
    materials: [],
    images: [],
    clips: [
      {
        name: 'Wave',
        duration: 1,
        tracks: [
          {
            target: 'Spine',
            path: 'rotation',
            interpolation: 'LINEAR',
            times: Float32Array.from([0, 1]),
            values: Float32Array.from([0, 0, 0, 1, ...turn(30)]),
          },
          {
            target: 'Head',
            path: 'rotation',
            interpolation: 'LINEAR',
            times: Float32Array.from([0, 1]),
            values: Float32Array.from([0, 0, 0, 1, ...turn(-30)]),
          },
        ],
      },
    ],
    scenes: [{ name: 'Scene', roots: ['Body', 'Root'] }],
    scene: 0,
  };
}
