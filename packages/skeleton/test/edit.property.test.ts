// Random sequences of whole-document edits (seeded), with the document's invariants checked after every step:
// parents before children, every skin joint exists, weights sum to 1 (0 on unbound meshes), clips target
// existing bones, one inverse bind matrix per joint, instances point at existing nodes, meshes and skins.
// Edits that keep the bind (Edit mode) must also keep every mesh's rest shape.
import { describe, expect, it } from 'vitest';
import {
  createClip,
  createSkeleton,
  edits,
  EditError,
  RigRuntime,
  SkeletonError,
  type Mesh,
  type RigDocument,
  type Transform,
  type Vec3,
} from '../src/index';
import { random, randomRotation } from './fixtures';

/** A tube of rings × segments vertices along +Y, from y0 to y1, split into two primitives. */
function tube(name: string, y0: number, y1: number): Mesh {
  const rings = 8,
    segments = 8;
  const positions = new Float32Array(3 * rings * segments);
  for (let r = 0; r < rings; r++)
    for (let s = 0; s < segments; s++) {
      const a = (2 * Math.PI * s) / segments,
        o = 3 * (r * segments + s);
      positions.set([0.2 * Math.cos(a), y0 + ((y1 - y0) * r) / (rings - 1), 0.2 * Math.sin(a)], o);
    }
  const triangles: number[] = [];
  for (let r = 0; r + 1 < rings; r++)
    for (let s = 0; s < segments; s++) {
      const a = r * segments + s,
        b = r * segments + ((s + 1) % segments);
      triangles.push(a, b + segments, b, a, a + segments, b + segments);
    }
  // Two primitives over the same vertices: the lower and the upper half of the triangles.
  const half = (triangles.length / 6) * 3;
  const primitive = (indices: number[]) => ({
    vertexCount: rings * segments,
    positions,
    normals: null,
    uvs: null,
    indices: Uint32Array.from(indices),
    skin: null,
    morphTargets: [],
    material: -1,
  });
  return {
    name,
    morphWeights: [],
    primitives: [primitive(triangles.slice(0, half)), primitive(triangles.slice(half))],
  };
}

/** Two meshes, one under a plain transform node, bones not bound yet, and a clip. */
function startDocument(): RigDocument {
  const skeleton = createSkeleton([
    { name: 'Z_UP', parent: null, rest: { translation: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    { name: 'BodyNode', parent: 'Z_UP' },
    { name: 'HatNode', parent: null, rest: { translation: [0, 2, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    { name: 'Hips', parent: null, rest: { translation: [0, 0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    { name: 'Spine', parent: 'Hips', rest: { translation: [0, 0.5, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
    { name: 'Head', parent: 'Spine', rest: { translation: [0, 0.6, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] } },
  ]);
  const track = (target: string) => ({
    target,
    path: 'rotation' as const,
    interpolation: 'LINEAR' as const,
    times: Float32Array.from([0, 1]),
    values: Float32Array.from([0, 0, 0, 1, 0, 0.2, 0, 0.98]),
  });
  return {
    name: 'Property',
    skeleton,
    skins: [],
    meshes: [tube('Body', 0, 2), tube('Hat', 0, 0.3)],
    instances: [
      { node: 'BodyNode', mesh: 0, skin: -1, morphWeights: null },
      { node: 'HatNode', mesh: 1, skin: -1, morphWeights: null },
    ],
    materials: [],
    images: [],
    clips: [createClip('Nod', [track('Head'), track('Spine')]), createClip('Sway', [track('Hips')])],
    scenes: [{ name: 'Scene', roots: ['Z_UP', 'HatNode', 'Hips'] }],
    scene: 0,
  };
}

function checkInvariants(doc: RigDocument, step: string): void {
  const bones = doc.skeleton.bones;
  const names = new Set(bones.map((b) => b.name));
  expect(names.size, `${step}: unique bone names`).toBe(bones.length);
  bones.forEach((b, i) => expect(b.parent, `${step}: parent of ${b.name} before it`).toBeLessThan(i));
  doc.skins.forEach((skin) => {
    for (const joint of skin.joints) expect(names.has(joint), `${step}: joint ${joint} exists`).toBe(true);
    expect(new Set(skin.joints).size, `${step}: joints listed once`).toBe(skin.joints.length);
    expect(skin.inverseBindMatrices.length, `${step}: one IBM per joint`).toBe(16 * skin.joints.length);
    if (skin.skeletonRoot !== null) expect(names.has(skin.skeletonRoot), `${step}: skin root exists`).toBe(true);
  });
  doc.instances.forEach((inst) => {
    expect(names.has(inst.node), `${step}: instance node ${inst.node}`).toBe(true);
    expect(doc.meshes[inst.mesh], `${step}: instance mesh ${inst.mesh}`).toBeDefined();
    expect(inst.skin, `${step}: instance skin`).toBeLessThan(doc.skins.length);
    expect(inst.skin).toBeGreaterThanOrEqual(-1);
    const jointCount = inst.skin >= 0 ? doc.skins[inst.skin].joints.length : 0;
    for (const p of doc.meshes[inst.mesh].primitives) {
      if (inst.skin < 0) {
        expect(p.skin, `${step}: an unbound mesh has no weights`).toBeNull();
        continue;
      }
      const w = p.skin!;
      expect(w.weights.length).toBe(w.influences * p.vertexCount);
      for (let v = 0; v < p.vertexCount; v++) {
        let sum = 0;
        for (let k = 0; k < w.influences; k++) {
          const o = v * w.influences + k;
          if (w.weights[o] > 0) expect(w.joints[o], `${step}: joint index in range`).toBeLessThan(jointCount);
          sum += w.weights[o];
        }
        expect(Math.abs(sum - 1), `${step}: vertex ${v} weights sum to 1`).toBeLessThan(1e-4);
      }
    }
  });
  for (const clip of doc.clips)
    for (const t of clip.tracks) expect(names.has(t.target), `${step}: clip target ${t.target}`).toBe(true);
  for (const scene of doc.scenes)
    for (const root of scene.roots) {
      const i = bones.findIndex((b) => b.name === root);
      expect(i, `${step}: scene root ${root} exists`).toBeGreaterThanOrEqual(0);
      expect(bones[i].parent, `${step}: scene root ${root} is a root`).toBe(-1);
    }
}

/** World-space rest positions of every instance's primitives. */
function restShape(doc: RigDocument): Float32Array[] {
  const runtime = new RigRuntime(doc).evaluate(null, 0);
  return doc.instances.flatMap((inst, i) =>
    doc.meshes[inst.mesh].primitives.map((p, k) => {
      const out = new Float32Array(3 * p.vertexCount);
      runtime.skinPrimitive(i, k, out, null);
      return out;
    }),
  );
}

/** Per primitive (in restShape's order): whether its instance's skin passes `test`. */
function primitivesOf(doc: RigDocument, test: (skin: number) => boolean): boolean[] {
  return doc.instances.flatMap((inst) => doc.meshes[inst.mesh].primitives.map(() => test(inst.skin)));
}

/**
 * What an edit keeps of the rest shape: every mesh (it moves no node that places one), the skinned meshes
 * only (an Edit-mode rest change rebinds them, while a rigid mesh follows its node), the meshes not bound
 * yet (a bind moves nothing: each vertex stays where its node places it), or nothing. A mesh bound again
 * after its node moved takes the place its node gives it, as a first bind does: not checked.
 */
type Keeps = 'all' | 'skinned' | 'unbound' | 'nothing';
type Step = { name: string; keepsShape: Keeps; apply(doc: RigDocument): RigDocument };

function randomStep(doc: RigDocument, rand: () => number, serial: number): Step {
  const pick = <T>(list: readonly T[]): T => list[Math.floor(rand() * list.length)];
  const bone = () => pick(doc.skeleton.bones).name;
  const point = (): Vec3 => [rand() - 0.5, 2.4 * rand(), rand() - 0.5];
  const rest = (): Transform => {
    const s = 0.7 + 0.6 * rand();
    return { translation: [rand() - 0.5, rand(), rand() - 0.5], rotation: randomRotation(rand, 1), scale: [s, s, s] };
  };
  const r = rand();
  if (r < 0.2) {
    const parent = rand() < 0.15 ? null : bone();
    return {
      name: `add under ${parent}`,
      keepsShape: 'all',
      apply: (d) => edits.addBone(d, { name: `B${serial}`, parent, head: point() }),
    };
  }
  if (r < 0.3) {
    const b = bone();
    return { name: `remove ${b}`, keepsShape: 'all', apply: (d) => edits.removeBone(d, b) };
  }
  if (r < 0.38) {
    const b = bone();
    return { name: `rename ${b}`, keepsShape: 'all', apply: (d) => edits.renameBone(d, b, `R${serial}`) };
  }
  if (r < 0.48) {
    const b = bone(),
      p = rand() < 0.2 ? null : bone();
    return { name: `reparent ${b} under ${p}`, keepsShape: 'all', apply: (d) => edits.reparentBone(d, b, p) };
  }
  if (r < 0.58) {
    const b = bone(),
      rebind = rand() < 0.7,
      keepChildren = rand() < 0.5;
    return {
      name: `set rest of ${b}`,
      keepsShape: rebind ? 'skinned' : 'nothing',
      apply: (d) => edits.setRest(d, b, rest(), { rebind, keepChildren }),
    };
  }
  if (r < 0.7) {
    const b = bone(),
      withChildren = rand() < 0.5;
    return { name: `move ${b}`, keepsShape: 'skinned', apply: (d) => edits.moveJoint(d, b, point(), { withChildren }) };
  }
  if (r < 0.82) {
    const method = pick(['nearest', 'empty'] as const);
    const instances = doc.instances.length ? [Math.floor(rand() * doc.instances.length)] : [];
    return {
      name: `bind ${method} ${instances.join(',')}`,
      keepsShape: 'unbound',
      apply: (d) => edits.bind(d, { method, instances }),
    };
  }
  if (r < 0.86) {
    const bound = doc.instances.some((i) => i.skin >= 0);
    return {
      name: 'reweight',
      keepsShape: 'nothing',
      apply: (d) => (bound ? edits.bind(d, { method: 'nearest', mode: 'reweight' }) : d),
    };
  }
  if (r < 0.9) {
    const clip = Math.floor(rand() * (doc.clips.length + 1));
    return { name: `delete clip ${clip}`, keepsShape: 'all', apply: (d) => edits.deleteClip(d, clip) };
  }
  if (r < 0.93) {
    const mesh = Math.floor(rand() * (doc.meshes.length + 1));
    return { name: `delete mesh ${mesh}`, keepsShape: 'nothing', apply: (d) => edits.deleteMesh(d, mesh) };
  }
  const kind = pick(['humanoid', 'quadruped', 'chain'] as const);
  return {
    name: `template ${kind}`,
    keepsShape: 'all',
    apply: (d) =>
      d.skeleton.bones.length > 120 ? d : edits.applyTemplate(d, kind, { min: [-0.3, 0, -0.3], max: [0.3, 2, 0.3] }),
  };
}

describe('whole-document edits keep the document consistent', () => {
  for (const seed of [1, 2, 3]) {
    it(`seed ${seed}: 150 random edits, invariants after every step`, () => {
      const rand = random(seed);
      let doc = startDocument();
      checkInvariants(doc, 'start');
      const applied = new Map<string, number>();
      let refused = 0;
      for (let i = 0; i < 150; i++) {
        const step = randomStep(doc, rand, i);
        let next: RigDocument;
        try {
          next = step.apply(doc);
        } catch (error) {
          // A refusal names the reason in a typed error; the document it was given is kept as it was.
          expect(error instanceof EditError || error instanceof SkeletonError, `${step.name}: ${String(error)}`).toBe(
            true,
          );
          refused++;
          continue;
        }
        checkInvariants(next, `step ${i} (${step.name})`);
        if (step.keepsShape !== 'nothing') {
          const before = restShape(doc),
            after = restShape(next);
          const keeps = step.keepsShape;
          const checked = primitivesOf(doc, (skin) => keeps === 'all' || (keeps === 'skinned' ? skin >= 0 : skin < 0));
          before.forEach((b, k) => {
            if (!checked[k]) return;
            let worst = 0;
            for (let c = 0; c < b.length; c++) worst = Math.max(worst, Math.abs(b[c] - after[k][c]));
            expect(worst, `step ${i} (${step.name}): rest shape kept`).toBeLessThan(1e-3);
          });
        }
        const kind = step.name.split(' ')[0];
        applied.set(kind, (applied.get(kind) ?? 0) + 1);
        doc = next;
      }
      // The run exercised the edits, not only their refusals.
      for (const kind of ['add', 'remove', 'rename', 'reparent', 'set', 'move', 'bind'])
        expect(applied.get(kind) ?? 0, `${kind} applied`).toBeGreaterThan(0);
      expect(refused).toBeLessThan(100);
    });
  }
});
