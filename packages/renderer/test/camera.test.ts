import { describe, expect, it } from 'vitest';
import { vec3, vec4 } from 'gl-matrix';
import { createSkeleton, IDENTITY_TRANSFORM, restWorldMatrices, type RigDocument, type Vec3 } from '@bonework/skeleton';
import { OrbitCamera } from '../src/camera';
import { createBoneLayout, updateBoneSegments } from '../src/boneLayout';

describe('OrbitCamera', () => {
  it('frames a box so that every corner projects inside the view, whatever the aspect', () => {
    for (const aspect of [0.5, 1, 2.5]) {
      const camera = new OrbitCamera();
      camera.aspect = aspect;
      camera.frameBounds([-1, 0, -3], [2, 5, 1]);
      expect(Array.from(camera.target)).toEqual([0.5, 2.5, -1]);
      for (const corner of [
        [-1, 0, -3],
        [2, 5, 1],
        [-1, 5, 1],
        [2, 0, -3],
        [-1, 0, 1],
        [2, 5, -3],
      ]) {
        const clip = vec4.transformMat4(vec4.create(), [corner[0], corner[1], corner[2], 1], camera.viewProjection);
        expect(Math.abs(clip[0] / clip[3])).toBeLessThan(1);
        expect(Math.abs(clip[1] / clip[3])).toBeLessThan(1);
        expect(clip[3]).toBeGreaterThan(0);
      }
    }
  });

  it('orbits at a constant distance, pans in the view plane, zooms by a factor', () => {
    const camera = new OrbitCamera();
    camera.orbit(40, -25);
    expect(vec3.distance(camera.eye, camera.target)).toBeCloseTo(camera.distance, 5);
    const forward = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), camera.target, camera.eye));
    const before = vec3.clone(camera.target);
    camera.pan(30, 10);
    const moved = vec3.subtract(vec3.create(), camera.target, before);
    expect(vec3.length(moved)).toBeGreaterThan(0);
    expect(Math.abs(vec3.dot(moved, forward))).toBeLessThan(1e-5);
    const d = camera.distance;
    camera.zoom(0.5);
    expect(camera.distance).toBeCloseTo(d / 2);
    // Pitch is clamped short of the poles, so lookAt never degenerates.
    camera.orbit(0, 1e5);
    expect(camera.pitch).toBeLessThan(Math.PI / 2);
    expect(Number.isFinite(camera.view[0])).toBe(true);
  });
});

const at = (translation: Vec3) => ({ ...IDENTITY_TRANSFORM, translation });

function documentWith(
  skeleton: RigDocument['skeleton'],
  joints: string[] | null,
  meshNode: string | null,
): RigDocument {
  return {
    name: 't',
    skeleton,
    skins: joints
      ? [{ name: 's', joints, inverseBindMatrices: new Float32Array(16 * joints.length), skeletonRoot: null }]
      : [],
    meshes: [],
    instances: meshNode ? [{ node: meshNode, mesh: 0, skin: joints ? 0 : -1, morphWeights: null }] : [],
    materials: [],
    images: [],
    clips: [],
    scenes: [],
    scene: 0,
  };
}

describe('bone layout', () => {
  const skeleton = createSkeleton([
    { name: 'Armature', parent: null, rest: at([0, 0, 0]) },
    { name: 'Hips', parent: 'Armature', rest: at([0, 1, 0]) },
    { name: 'Spine', parent: 'Hips', rest: at([0, 0.5, 0]) },
    { name: 'LegL', parent: 'Hips', rest: at([0.2, -0.1, 0]) },
    { name: 'LegR', parent: 'Hips', rest: at([-0.2, -0.1, 0]) },
    { name: 'Head', parent: 'Spine', rest: at([0, 0.4, 0]) },
    { name: 'Body', parent: 'Armature', rest: at([0, 0, 0]) },
  ]);
  const world = restWorldMatrices(skeleton);

  it('draws the skin joints, points a bone at its only child, forks and leaves along +Y', () => {
    const layout = createBoneLayout(documentWith(skeleton, ['Hips', 'Spine', 'LegL', 'LegR', 'Head'], 'Body'));
    const names = Array.from(layout.bones, (b) => skeleton.bones[b].name);
    expect(names.sort()).toEqual(['Head', 'Hips', 'LegL', 'LegR', 'Spine']);
    updateBoneSegments(layout, world, 0.1);
    const slot = (name: string) => Array.from(layout.bones).findIndex((b) => skeleton.bones[b].name === name);
    const tail = (name: string) =>
      Array.from(layout.tails.subarray(3 * slot(name), 3 * slot(name) + 3)).map((x) => +x.toFixed(5));
    // Spine → Head (its only child).
    expect(tail('Spine')).toEqual([0, 1.9, 0]);
    // Hips forks into three: along +Y, as long as the mean distance to the children.
    const mean = (0.5 + 2 * Math.hypot(0.2, 0.1)) / 3;
    expect(tail('Hips')[1]).toBeCloseTo(1 + mean, 4);
    // Head is a leaf: half its parent's length (0.4 / 2) along +Y.
    expect(tail('Head')).toEqual([0, 2.1, 0]);
  });

  it('draws bones added after a bind (under a joint, or a new root) but not the armature above the joints', () => {
    const grown = createSkeleton([
      ...skeleton.bones.map((b) => ({
        name: b.name,
        parent: b.parent >= 0 ? skeleton.bones[b.parent].name : null,
        rest: b.rest,
      })),
      { name: 'HeadTop', parent: 'Head', rest: at([0, 0.2, 0]) },
      { name: 'Prop', parent: null, rest: at([1, 1, 0]) },
    ]);
    const layout = createBoneLayout(documentWith(grown, ['Hips', 'Spine', 'LegL', 'LegR', 'Head'], 'Body'));
    const names = Array.from(layout.bones, (b) => grown.bones[b].name);
    expect(names.sort()).toEqual(['Head', 'HeadTop', 'Hips', 'LegL', 'LegR', 'Prop', 'Spine']);
    // The bone is drawn in the hierarchy: Head now points at its new child.
    updateBoneSegments(layout, restWorldMatrices(grown), 0.1);
    const head = Array.from(layout.bones).findIndex((b) => grown.bones[b].name === 'Head');
    expect(Array.from(layout.tails.subarray(3 * head, 3 * head + 3)).map((x) => +x.toFixed(5))).toEqual([0, 2.1, 0]);
  });

  it("a leaf of a rig whose bones do not point along +Y continues its parent's direction", () => {
    // COLLADA-style: the joints' axes say nothing about where the limb goes.
    const arm = createSkeleton([
      { name: 'Shoulder', parent: null, rest: at([0, 1, 0]) },
      { name: 'Hand', parent: 'Shoulder', rest: at([1, 0, 0]) },
    ]);
    const layout = createBoneLayout(documentWith(arm, ['Shoulder', 'Hand'], null));
    updateBoneSegments(layout, restWorldMatrices(arm), 0.1);
    expect(Array.from(layout.tails.subarray(3, 6)).map((x) => +x.toFixed(5))).toEqual([1.5, 1, 0]);
  });

  it('with no skin, draws every node that carries no mesh', () => {
    const layout = createBoneLayout(documentWith(skeleton, null, 'Body'));
    expect(Array.from(layout.bones, (b) => skeleton.bones[b].name)).not.toContain('Body');
    expect(layout.bones.length).toBe(skeleton.bones.length - 1);
  });
});

describe('documentBounds with a RigRuntime', () => {
  it('bounds the posed mesh through RigRuntime.skinPrimitive (RigRuntime satisfies RigRuntimeLike)', async () => {
    const { RigRuntime, skinFromRest } = await import('@bonework/skeleton');
    const { documentBounds } = await import('../src/bounds');
    const skeleton = createSkeleton([
      { name: 'Root', parent: null, rest: at([0, 0, 0]) },
      { name: 'Tip', parent: 'Root', rest: at([0, 1, 0]) },
    ]);
    // One triangle, its top vertex on Tip.
    const doc: RigDocument = {
      ...documentWith(skeleton, null, 'Root'),
      skins: [skinFromRest(skeleton, 's', ['Root', 'Tip'])],
      meshes: [
        {
          name: 'tri',
          morphWeights: [],
          primitives: [
            {
              vertexCount: 3,
              positions: new Float32Array([-1, 0, 0, 1, 0, 0, 0, 2, 0]),
              normals: null,
              uvs: null,
              indices: null,
              skin: {
                influences: 4,
                joints: new Uint16Array([0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]),
                weights: new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]),
              },
              morphTargets: [],
              material: -1,
            },
          ],
        },
      ],
      instances: [{ node: 'Root', mesh: 0, skin: 0, morphWeights: null }],
    };
    const runtime = new RigRuntime(doc);
    runtime.evaluate(null, 0);
    const tip = runtime.layout.indexOf('Tip');
    runtime.pose.translations[3 * tip] = 3; // Tip moves to x = 3: the top vertex goes to (3, 2)
    runtime.pose.translations[3 * tip + 1] = 0;
    runtime.pose.computeWorld();
    const rest = documentBounds(doc);
    const posed = documentBounds(doc, runtime);
    expect(Array.from(rest.max)).toEqual([1, 2, 0]);
    expect(posed.max[0]).toBeCloseTo(3, 5);
    expect(posed.max[1]).toBeCloseTo(1, 5);
  });
});
