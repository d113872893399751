// Binding several meshes together (issue 19): the messy character's body and jacket as two meshes on two nodes
// bind as one input, so the jacket's sleeves and hem follow the limbs they were built over (the character's
// limbAt, an oracle by construction), where bound alone a fifth of the jacket took another limb.
import { describe, expect, it } from 'vitest';
import { edits, limbsBorder, limbsOfJoints, type Limb, type RigDocument } from '../src';
import { makeMessyCharacter } from './messyCharacter';

const character = makeMessyCharacter({ resolution: 48 });
const [bodyPrimitive, jacketPrimitive] = character.document.meshes[0].primitives;
/** Body and jacket as meshes of their own, both under the armature's node. */
const twoMeshes: RigDocument = {
  ...character.document,
  meshes: [
    { name: 'Body', primitives: [bodyPrimitive], morphWeights: [] },
    { name: 'Jacket', primitives: [jacketPrimitive], morphWeights: [] },
  ],
  instances: [
    { node: 'Armature', mesh: 0, skin: -1, morphWeights: null },
    { node: 'Armature', mesh: 1, skin: -1, morphWeights: null },
  ],
};

/** Jacket vertices (clear of a contact) whose strongest bone is of a limb they were not built over. */
function jacketOffLimb(doc: RigDocument): { wrong: number; counted: number } {
  const instance = doc.instances[1];
  const limbs = limbsOfJoints(doc.skeleton, doc.skins[instance.skin].joints);
  const p = doc.meshes[instance.mesh].primitives[0];
  const w = p.skin!;
  let wrong = 0,
    counted = 0;
  for (let v = 0; v < p.vertexCount; v++) {
    const truth = character.limbAt([p.positions[3 * v], p.positions[3 * v + 1], p.positions[3 * v + 2]]);
    if (truth.clearance < 0.01) continue;
    counted++;
    let own: Limb | null = null,
      best = 0;
    for (let s = w.influences * v; s < w.influences * (v + 1); s++) {
      const limb = limbs[w.joints[s]];
      if (limb && w.weights[s] > best) [best, own] = [w.weights[s], limb];
    }
    if (!own || !limbsBorder(own, truth.limb)) wrong++;
  }
  return { wrong, counted };
}

describe('edits.bindGroup', () => {
  it('merges the instances into one input over the union of their joints and splits the weights back', () => {
    const group = edits.bindGroup(twoMeshes, [0, 1]);
    expect(group.members.map((m) => m.instance)).toEqual([0, 1]);
    expect(group.firstVertex).toEqual([0, bodyPrimitive.vertexCount]);
    expect(group.target.input.positions.length / 3).toBe(bodyPrimitive.vertexCount + jacketPrimitive.vertexCount);
    for (const m of group.members) expect(m.joints).toEqual(group.target.joints);
    const weights = edits.bindWeights(group.target, 'nearest');
    const parts = edits.splitGroupWeights(group, weights);
    expect(parts[1].joints).toEqual(weights.joints.slice(4 * bodyPrimitive.vertexCount));
    expect(() => edits.bindGroup(twoMeshes, [])).toThrow(/no mesh/i);
  });

  it('binds a separate jacket with the body under it: its vertices take the limbs they lie over', () => {
    const together = jacketOffLimb(edits.bind(twoMeshes, { method: 'automatic' }));
    // Each alone, as the editor did: the jacket shell without the body's solid.
    const alone = [0, 1]
      .map((i) => edits.bindTarget(twoMeshes, i))
      .reduce((d, t) => edits.applyBind(d, t, edits.bindWeights(t, 'automatic')), twoMeshes);
    const apart = jacketOffLimb(alone);
    expect(together.counted).toBeGreaterThan(0.8 * jacketPrimitive.vertexCount);
    expect(together.wrong / together.counted).toBeLessThan(0.02);
    expect(apart.wrong / apart.counted).toBeGreaterThan(0.05);
  });
});
