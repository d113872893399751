import { describe, expect, it } from 'vitest';
import { createSkeleton, edits, EditError, TriangleBvh, unboundBones, type RigDocument } from '../src/index';
import { random } from './fixtures';

function doc(specs: Parameters<typeof createSkeleton>[0], carriers: string[]): RigDocument {
  const skeleton = createSkeleton(specs);
  return {
    name: 'Test',
    skeleton,
    skins: [],
    meshes: carriers.map((c) => ({ name: c, morphWeights: [], primitives: [] })),
    instances: carriers.map((node, mesh) => ({ node, mesh, skin: -1, morphWeights: null })),
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: skeleton.bones.filter((b) => b.parent < 0).map((b) => b.name) }],
    scene: 0,
  };
}
const names = (d: RigDocument, bones: number[]) => bones.map((i) => d.skeleton.bones[i].name);

describe('unboundBones', () => {
  it('leaves out plain transform nodes above a mesh, but not a bone carrying a prop below the skeleton', () => {
    const d = doc(
      [
        { name: 'Z_UP', parent: null },
        { name: 'Armature', parent: 'Z_UP' },
        { name: 'Body', parent: 'Armature' },
        { name: 'Hips', parent: null },
        { name: 'Spine', parent: 'Hips' },
        { name: 'Head', parent: 'Spine' },
        { name: 'Arm', parent: 'Spine' },
        { name: 'Hand', parent: 'Arm' },
        { name: 'Sword', parent: 'Hand' },
      ],
      ['Body', 'Sword'],
    );
    expect(names(d, unboundBones(d))).toEqual(['Hips', 'Spine', 'Head', 'Arm', 'Hand']);
  });
});

describe('edits', () => {
  it('deleteMesh drops its instances and a skin only it used, and shifts the later indices', () => {
    const d = doc(
      [
        { name: 'A', parent: null },
        { name: 'B', parent: null },
        { name: 'C', parent: null },
      ],
      ['A', 'B', 'C'],
    );
    const skin = { name: 'S', joints: ['A'], inverseBindMatrices: new Float32Array(16), skeletonRoot: null };
    const skinned: RigDocument = {
      ...d,
      skins: [skin, { ...skin, name: 'T' }],
      instances: [
        { ...d.instances[0], skin: 0 },
        { ...d.instances[1], skin: 1 },
        { ...d.instances[2], skin: 1 },
      ],
    };
    const next = edits.deleteMesh(skinned, 0);
    expect(next.meshes.map((m) => m.name)).toEqual(['B', 'C']);
    expect(next.skins.map((s) => s.name)).toEqual(['T']);
    expect(next.instances.map((i) => [i.node, i.mesh, i.skin])).toEqual([
      ['B', 0, 0],
      ['C', 1, 0],
    ]);
    expect(() => edits.deleteMesh(skinned, 3)).toThrow(EditError);
    expect(() => edits.deleteClip(skinned, 0)).toThrow(EditError);
  });
});

describe('TriangleBvh (one copy: picking and the weights visibility test)', () => {
  it('segmentCrosses agrees with testing every triangle', () => {
    const rand = random(11);
    const triangles = 400;
    const positions = new Float64Array(9 * triangles);
    for (let t = 0; t < triangles; t++) {
      const c = [rand() * 6 - 3, rand() * 6 - 3, rand() * 6 - 3];
      for (let k = 0; k < 9; k++) positions[9 * t + k] = c[k % 3] + (rand() - 0.5);
    }
    const indices = Uint32Array.from({ length: 3 * triangles }, (_, i) => i);
    const bvh = new TriangleBvh(positions, indices);
    const crosses = (a: number[], d: number[]) => {
      for (let t = 0; t < triangles; t++) {
        const hit = { t: Infinity, triangle: -1, u: 0, v: 0 };
        const one = new TriangleBvh(positions.subarray(9 * t, 9 * t + 9), null);
        if (one.raycast(a[0], a[1], a[2], d[0], d[1], d[2], 1e-5, 'any', hit) && hit.t < 1 - 1e-5) return true;
      }
      return false;
    };
    let hits = 0;
    for (let r = 0; r < 200; r++) {
      const a = [rand() * 8 - 4, rand() * 8 - 4, rand() * 8 - 4];
      const d = [rand() * 4 - 2, rand() * 4 - 2, rand() * 4 - 2];
      const expected = crosses(a, d);
      expect(bvh.segmentCrosses(a[0], a[1], a[2], d[0], d[1], d[2], -1)).toBe(expected);
      if (expected) hits++;
    }
    expect(hits).toBeGreaterThan(20);
    expect(hits).toBeLessThan(180);
  });
});
