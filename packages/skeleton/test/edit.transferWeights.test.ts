// The weight-transfer edit: refusals leave the document as it was; a target bound to another skin is rebound.
import { describe, expect, it } from 'vitest';
import type { RigDocument } from '../src/document';
import { edits, EditError, IDENTITY_TRANSFORM, type Primitive } from '../src/index';

/** A flat strip along x from 0 to 2 (two bones: Root at 0, Tip at 1), `cols` cells, at height z. */
function strip(cols: number, z: number, skinned: boolean): Primitive {
  const positions: number[] = [];
  const indices: number[] = [];
  for (let c = 0; c <= cols; c++) positions.push((2 * c) / cols, 0, z, (2 * c) / cols, 1, z);
  for (let c = 0; c < cols; c++) indices.push(2 * c, 2 * c + 2, 2 * c + 1, 2 * c + 1, 2 * c + 2, 2 * c + 3);
  const n = positions.length / 3;
  const joints = new Uint16Array(4 * n);
  const weights = new Float32Array(4 * n);
  for (let v = 0; v < n; v++) {
    const x = positions[3 * v];
    joints[4 * v + 1] = 1;
    weights[4 * v] = Math.max(0, Math.min(1, 1.5 - x));
    weights[4 * v + 1] = 1 - weights[4 * v];
  }
  return {
    vertexCount: n,
    positions: new Float32Array(positions),
    normals: null,
    uvs: null,
    indices: new Uint32Array(indices),
    skin: skinned ? { influences: 4, joints, weights } : null,
    morphTargets: [],
    material: -1,
  };
}

function document(): RigDocument {
  const skinned: RigDocument = {
    name: 'strip',
    skeleton: {
      bones: [
        { name: 'Root', parent: -1, rest: IDENTITY_TRANSFORM },
        { name: 'Tip', parent: 0, rest: { ...IDENTITY_TRANSFORM, translation: [1, 0, 0] } },
        { name: 'Body', parent: -1, rest: IDENTITY_TRANSFORM },
        { name: 'Sleeve', parent: -1, rest: IDENTITY_TRANSFORM },
      ],
    },
    skins: [],
    meshes: [
      { name: 'Body', primitives: [strip(8, 0, true)], morphWeights: [] },
      { name: 'Sleeve', primitives: [strip(20, 0.001, false)], morphWeights: [] },
    ],
    instances: [
      { node: 'Body', mesh: 0, skin: 0, morphWeights: null },
      { node: 'Sleeve', mesh: 1, skin: -1, morphWeights: null },
    ],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: ['Root', 'Body', 'Sleeve'] }],
    scene: 0,
  };
  return { ...skinned, skins: [skinOf(skinned)] };
}

function skinOf(doc: RigDocument) {
  // Bound at rest over Root and Tip (IBM = inverse rest world).
  return {
    name: 'Body skin',
    joints: ['Root', 'Tip'],
    inverseBindMatrices: Float32Array.from([
      ...[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
      ...[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1],
    ]),
    skeletonRoot: doc.skeleton.bones[0].name,
  };
}

function code(f: () => unknown): string {
  try {
    f();
  } catch (error) {
    expect(error).toBeInstanceOf(EditError);
    return (error as EditError).code;
  }
  return 'none';
}

describe('edits.transferWeights', () => {
  it("binds the target over the source's joints with its weights at each point", () => {
    const doc = document();
    const after = edits.transferWeights(doc, 0, 1);
    const inst = after.instances[1];
    expect(inst.skin).toBeGreaterThanOrEqual(0);
    expect(after.skins[inst.skin].joints).toEqual(['Root', 'Tip']);
    const p = after.meshes[1].primitives[0];
    for (let v = 0; v < p.vertexCount; v++) {
      const x = p.positions[3 * v];
      // The source's weights are linear in x between 0.5 and 1.5: the target's at x are the same closed form.
      const root = p.skin!.joints[4 * v] === 0 ? p.skin!.weights[4 * v] : p.skin!.weights[4 * v + 1];
      const expected = Math.max(0, Math.min(1, 1.5 - x));
      expect(p.skin!.joints[4 * v] === 0 || p.skin!.joints[4 * v + 1] === 0 || expected === 0).toBe(true);
      expect(expected === 0 ? 0 : root).toBeCloseTo(expected, 4);
    }
    expect(doc.instances[1].skin).toBe(-1); // the input is untouched
  });

  it('refuses the same mesh, an unbound source and an unknown instance, naming them', () => {
    const doc = document();
    expect(code(() => edits.transferWeights(doc, 0, 0))).toBe('same-mesh');
    expect(code(() => edits.transferWeights(doc, 1, 0))).toBe('not-bound');
    expect(code(() => edits.transferWeights(doc, 0, 7))).toBe('unknown-mesh');
    expect(() => edits.transferWeights(doc, 1, 0)).toThrow(/"Sleeve" has no skin/);
  });

  it('rebinds a target bound to another skin', () => {
    const doc = edits.transferWeights(document(), 0, 1);
    const other = { ...doc, skins: [...doc.skins, { ...doc.skins[0], name: 'Other', joints: ['Root'] }] };
    const before = { ...other, instances: other.instances.map((i, k) => (k === 1 ? { ...i, skin: 2 } : i)) };
    const after = edits.transferWeights(before, 0, 1);
    expect(after.skins[after.instances[1].skin].joints).toEqual(['Root', 'Tip']);
  });
});

describe('edits.addMeshes', () => {
  it("adds another file's meshes as rigid meshes on new roots, baked where they stood", () => {
    const doc = document();
    const other: RigDocument = {
      ...doc,
      name: 'other',
      skeleton: { bones: [{ name: 'Body', parent: -1, rest: { ...IDENTITY_TRANSFORM, translation: [0, 0, 5] } }] },
      skins: [],
      meshes: [{ name: 'Hat', primitives: [strip(2, 0, false)], morphWeights: [] }],
      instances: [{ node: 'Body', mesh: 0, skin: -1, morphWeights: null }],
      scenes: [{ name: 'Scene', roots: ['Body'] }],
    };
    const { doc: after, instances } = edits.addMeshes(doc, other);
    expect(instances).toEqual([2]);
    const inst = after.instances[2];
    expect(inst).toMatchObject({ node: 'Body.001', skin: -1 });
    expect(after.meshes[inst.mesh].primitives[0].positions[2]).toBe(5);
    expect(after.scenes[0].roots).toContain('Body.001');
    expect(code(() => edits.addMeshes(doc, { ...other, instances: [] }))).toBe('no-mesh');
  });
});
