// IK chains as document data: template chains, edits with clear refusals, the stored form, solving them.
import { describe, expect, it } from 'vitest';
import {
  emptyRigDocument,
  compileSkeleton,
  createSkeleton,
  edits,
  EditError,
  IkRig,
  Pose,
  readRigDocument,
  SerializeError,
  type RigDocument,
} from '../src/index';

function empty(): RigDocument {
  return emptyRigDocument('Test');
}

const humanoid = () => edits.applyTemplate(empty(), 'humanoid', { min: [-1, 0, -1], max: [1, 1.8, 1] });
const at = (pose: Pose, bone: number) => Array.from(pose.worldViews[bone].subarray(12, 15));
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('IK chains of templates', () => {
  it('gives the humanoid two-bone arms and legs with poles and a spine chain, all solvable', () => {
    const doc = humanoid();
    const chains = doc.ikChains!;
    expect(chains.map((c) => `${c.tip}/${c.length}/${c.kind}`).sort()).toEqual(
      ['Foot.L/2/two-bone', 'Foot.R/2/two-bone', 'Hand.L/2/two-bone', 'Hand.R/2/two-bone', 'Neck/2/chain'].sort(),
    );
    for (const c of chains) expect(edits.ikChainProblem(doc.skeleton, c)).toBeNull();
    const rig = new IkRig(compileSkeleton(doc.skeleton), chains);
    expect(rig.problems).toEqual([]);
    // The left elbow bends back (−Z), the knee forward (+Z): the poles say so.
    const pose = new Pose(rig.layout);
    const hand = rig.chainOf('Hand.L')!;
    const shoulder = at(pose, hand.bones[0]);
    const target = [shoulder[0] + 0.3, shoulder[1] - 0.2, shoulder[2]];
    expect(rig.solve(pose, hand, target)).toBe('reached');
    expect(dist(at(pose, hand.tip), target)).toBeLessThan(1e-5);
    expect(at(pose, hand.bones[1])[2]).toBeLessThan(-0.01);
    const foot = rig.chainOf('Foot.L')!;
    const hip = at(pose, foot.bones[0]);
    rig.solve(pose, foot, [hip[0], hip[1] - 0.6, hip[2] + 0.1]);
    expect(at(pose, foot.bones[1])[2]).toBeGreaterThan(0.01);
  });

  it('gives the quadruped four legs and its tail; names taken get the template chains renamed too', () => {
    const box = { min: [-1, 0, -1] as [number, number, number], max: [1, 1, 1] as [number, number, number] };
    const doc = edits.applyTemplate(edits.applyTemplate(empty(), 'quadruped', box), 'quadruped', box);
    const tips = doc.ikChains!.map((c) => c.tip);
    expect(tips).toHaveLength(10);
    expect(tips).toContain('Tail.001');
    expect(tips).toContain('BackFoot.001.L');
    for (const c of doc.ikChains!) expect(edits.ikChainProblem(doc.skeleton, c)).toBeNull();
  });
});

describe('IK chain edits', () => {
  it('adds a chain from a tip and length, and removes it', () => {
    const doc = edits.applyTemplate(empty(), 'chain', { min: [0, 0, 0], max: [1, 1, 1] });
    expect(doc.ikChains).toEqual([]);
    const added = edits.addIkChain(doc, { tip: 'Chain.003', length: 3 });
    expect(added.ikChains).toEqual([
      { tip: 'Chain.003', length: 3, kind: 'chain', pole: null, poleBone: null, poleAngle: 0, ik: true, pin: null },
    ]);
    expect(edits.removeIkChain(added, 'Chain.003').ikChains).toEqual([]);
    expect(doc.ikChains).toEqual([]); // the document it was given is unchanged
  });

  it('refuses a chain longer than the hierarchy, a zero-length bone, a bad length or unknown names, clearly', () => {
    const doc = edits.applyTemplate(empty(), 'chain', { min: [0, 0, 0], max: [1, 1, 1] });
    const refusal = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        expect(e).toBeInstanceOf(EditError);
        return `${(e as EditError).code}: ${(e as Error).message}`;
      }
      throw new Error('not refused');
    };
    expect(refusal(() => edits.addIkChain(doc, { tip: 'Chain.003', length: 4 }))).toBe(
      'chain-too-long: "Chain.003" has 3 bones above it: an IK chain of 4 does not fit',
    );
    expect(refusal(() => edits.addIkChain(doc, { tip: 'Chain.003', length: 0 }))).toMatch(
      /^bad-ik-chain: .*at least 1/,
    );
    expect(refusal(() => edits.addIkChain(doc, { tip: 'Nope', length: 1 }))).toMatch(/^unknown-bone: "Nope"/);
    expect(refusal(() => edits.addIkChain(doc, { tip: 'Chain.003', length: 3, kind: 'two-bone' }))).toMatch(
      /^bad-ik-chain: A two-bone IK chain has 2 bones/,
    );
    expect(refusal(() => edits.removeIkChain(doc, 'Chain'))).toMatch(/^unknown-ik-chain/);
    const zero: RigDocument = {
      ...empty(),
      skeleton: createSkeleton([
        { name: 'A', parent: null },
        { name: 'B', parent: 'A', rest: { translation: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
        { name: 'C', parent: 'B', rest: { translation: [0, 1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
      ]),
    };
    expect(refusal(() => edits.addIkChain(zero, { tip: 'C', length: 2 }))).toBe(
      `zero-length-bone: "A" has no length (its joint and "B"'s coincide): it cannot be part of an IK chain`,
    );
    expect(() => edits.addIkChain(doc, { tip: 'Chain.003', length: 2, pole: [NaN, 0, 0] })).toThrow(/pole/);
  });

  it('pins, poles and switches IK/FK; renaming and deleting bones keep the chains true', () => {
    let doc = humanoid();
    doc = edits.setIkPin(doc, 'Foot.L', { position: [0.1, 0.07, 0], rotation: [0, 0, 0, 1] });
    doc = edits.setIkMode(doc, 'Hand.L', false);
    doc = edits.setIkPole(doc, 'Hand.R', [0, 0, -2]);
    const find = (d: RigDocument, tip: string) => d.ikChains!.find((c) => c.tip === tip);
    expect(find(doc, 'Foot.L')!.pin).toEqual({ position: [0.1, 0.07, 0], rotation: [0, 0, 0, 1] });
    expect(find(doc, 'Hand.L')!.ik).toBe(false);
    expect(find(doc, 'Hand.R')!.pole).toEqual([0, 0, -2]);
    expect(() => edits.setIkPin(doc, 'Foot.L', { position: [NaN, 0, 0], rotation: [0, 0, 0, 1] })).toThrow(EditError);
    const renamed = edits.renameBone(doc, 'Foot.L', 'Heel.L');
    expect(find(renamed, 'Heel.L')!.pin).not.toBeNull();
    const removed = edits.removeBone(doc, 'Hand.L'); // the left arm chain loses its tip
    expect(find(removed, 'Hand.L')).toBeUndefined();
    expect(removed.ikChains!.length).toBe(4);
  });
});

describe('IK chains stored', () => {
  it('reads a document with chains, and one from before IK without them', () => {
    const doc = humanoid();
    expect(readRigDocument(structuredClone(doc)).ikChains).toEqual(doc.ikChains);
    const { ikChains: _, ...old } = doc;
    expect(readRigDocument(structuredClone(old)).ikChains).toBeUndefined();
  });

  it('names the wrong field of a damaged chain', () => {
    const doc = humanoid();
    const bad = (change: Record<string, unknown>) => ({ ...doc, ikChains: [{ ...doc.ikChains![0], ...change }] });
    expect(() => readRigDocument(bad({ tip: 'Gone' }), 'rig')).toThrow(
      new SerializeError('rig.ikChains[0].tip', '"Gone" is not a bone of the skeleton'),
    );
    expect(() => readRigDocument(bad({ length: 0 }), 'rig')).toThrow(/rig\.ikChains\[0\]\.length/);
    expect(() => readRigDocument(bad({ pin: { position: [0, 0], rotation: [0, 0, 0, 1] } }), 'rig')).toThrow(
      /rig\.ikChains\[0\]\.pin\.position/,
    );
    expect(() => readRigDocument({ ...doc, ikChains: [doc.ikChains![0], doc.ikChains![0]] }, 'rig')).toThrow(
      /earlier chain/,
    );
  });
});

describe('IkRig pins', () => {
  it('holds a pinned foot in world space while the hips move; an FK chain is not solved', () => {
    let doc = humanoid();
    const layout = compileSkeleton(doc.skeleton);
    const rest = new Pose(layout);
    const foot = layout.indexOf('Foot.L');
    const planted = at(rest, foot);
    doc = edits.setIkPin(doc, 'Foot.L', { position: planted as [number, number, number], rotation: [0, 0, 0, 1] });
    doc = edits.setIkPin(doc, 'Foot.R', {
      position: at(rest, layout.indexOf('Foot.R')) as [number, number, number],
      rotation: [0, 0, 0, 1],
    });
    doc = edits.setIkMode(doc, 'Foot.R', false);
    const rig = new IkRig(layout, doc.ikChains!);
    const pose = new Pose(layout);
    const hips = layout.indexOf('Hips');
    pose.translations[3 * hips + 1] -= 0.15;
    pose.translations[3 * hips + 2] += 0.05;
    pose.computeWorld();
    const right = at(pose, layout.indexOf('Foot.R'));
    rig.solvePins(pose);
    expect(dist(at(pose, foot), planted)).toBeLessThan(1e-5);
    expect(at(pose, layout.indexOf('Foot.R'))).toEqual(right);
    expect(pose.rotations.every(Number.isFinite)).toBe(true);
  });
});
