import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { boneIndex, type RigDocument } from '@bonework/skeleton';
import { fitRequestOf, handleFit, lowConfidence, type FitReply, type FitRequest } from '../src/commands/fitCommands';
import { meshBounds } from '../src/commands/rigCommands';
import { bindStore } from '../src/bind/bindState';
import { cancelBind, runFit } from '../src/bind/runBind';
import { editorStore } from '../src/store/store';
import { unriggedHumanoid } from '../../../scripts/make-unrigged-sample';

/** The sample squashed to z = 0: a flat plane the fit must refuse. */
function flatHumanoid(): RigDocument {
  const doc = unriggedHumanoid();
  const meshes = doc.meshes.map((m) => ({
    ...m,
    primitives: m.primitives.map((p) => ({
      ...p,
      positions: Float32Array.from(p.positions, (v, i) => (i % 3 === 2 ? 0 : v)),
    })),
  }));
  return { ...doc, meshes };
}

/** Stands in for the browser's Worker in Node: runs the fit worker's handler on the next tick. */
class FakeWorker {
  onmessage: ((event: { data: FitReply }) => void) | null = null;
  onerror: ((event: { message: string }) => void) | null = null;
  terminated = false;
  static made: URL[] = [];
  constructor(url: URL) {
    FakeWorker.made.push(url);
  }
  postMessage(request: FitRequest): void {
    setTimeout(() => {
      const send = (data: FitReply) => {
        if (!this.terminated) this.onmessage?.({ data });
      };
      send(handleFit(structuredClone(request), (done) => send({ type: 'progress', done })));
    }, 0);
  }
  terminate(): void {
    this.terminated = true;
  }
}

describe('the fit worker’s handler', () => {
  it('fits the humanoid inside the shipped unrigged sample with the template’s names, every joint in its box', () => {
    const doc = unriggedHumanoid();
    const reply = handleFit(fitRequestOf(doc, 'humanoid'));
    if (reply.type !== 'done') throw new Error(`expected a fit, got ${JSON.stringify(reply)}`);
    const names = reply.fit.joints.map((j) => j.name);
    for (const n of ['Hips', 'Spine', 'Head', 'Hand.L', 'Hand.R', 'Foot.L', 'Foot.R']) expect(names).toContain(n);
    const box = meshBounds(doc)!;
    for (const j of reply.fit.joints)
      for (let a = 0; a < 3; a++) {
        expect(j.at[a]).toBeGreaterThanOrEqual(box.min[a]);
        expect(j.at[a]).toBeLessThanOrEqual(box.max[a]);
      }
    expect(Array.isArray(reply.outside)).toBe(true);
  });

  it('fits the A-pose sample (arms lowered 45°): each arm joint on its own arm, the legs left and right', () => {
    // The sample's arms by construction: from (±0.2, 1.42, 0), 0.65 long, 45° down, radius 0.055. The figure is
    // as symmetric front to back as left to right, so the mirror plane must be told by the body's width.
    const reply = handleFit(fitRequestOf(unriggedHumanoid(45), 'humanoid'));
    if (reply.type !== 'done') throw new Error(`expected a fit, got ${JSON.stringify(reply)}`);
    const at = (name: string) => reply.fit.joints.find((j) => j.name === name)!.at;
    for (const [suffix, side] of [
      ['.L', 1],
      ['.R', -1],
    ] as const) {
      const from = [0.2 * side, 1.42, 0],
        axis = [side * Math.SQRT1_2, -Math.SQRT1_2, 0];
      for (const [bone, lo, hi] of [
        ['UpperArm', 0, 0.25],
        ['LowerArm', 0.3, 0.7],
        ['Hand', 0.75, 1],
      ] as const) {
        const p = at(bone + suffix);
        const d = [0, 1, 2].map((a) => p[a] - from[a]);
        const along = (d[0] * axis[0] + d[1] * axis[1]) / 0.65;
        const off = Math.hypot(d[0] - along * 0.65 * axis[0], d[1] - along * 0.65 * axis[1], d[2]);
        expect(along, `${bone}${suffix} along its arm`).toBeGreaterThanOrEqual(lo - 0.1);
        expect(along, `${bone}${suffix} along its arm`).toBeLessThanOrEqual(hi);
        expect(off, `${bone}${suffix} off its arm's axis`).toBeLessThan(0.055);
      }
      expect(Math.sign(at('UpperLeg' + suffix)[0])).toBe(side);
    }
  });

  it('names why a mesh cannot be fitted: a flat plane, no mesh at all', () => {
    const flat = handleFit(fitRequestOf(flatHumanoid(), 'humanoid'));
    expect(flat).toEqual({ type: 'error', message: expect.stringMatching(/flat/) });
    const none = handleFit({ kind: 'quadruped', surfaces: [] });
    expect(none).toEqual({ type: 'error', message: expect.stringMatching(/no mesh/) });
  });
});

describe('runFit', () => {
  beforeEach(() => {
    FakeWorker.made = [];
    vi.stubGlobal('Worker', FakeWorker);
  });
  afterEach(() => vi.unstubAllGlobals());

  it('adds the fitted bones and the template’s IK chains as one undo step named for the fit; Undo removes them', async () => {
    const s = () => editorStore.getState();
    s().load(unriggedHumanoid(), null, null);
    const before = s().edit;
    const bones = before.rig.skeleton.bones.length;
    const running = runFit('humanoid');
    expect(bindStore.getState().progress).toMatchObject({ task: 'fit' });
    expect(await running).toBe(true);
    expect(FakeWorker.made[0].pathname).toMatch(/fitWorker\.ts$/);
    expect(bindStore.getState().progress).toBeNull();
    expect(s().history.past.map((h) => h.label)).toEqual(['Fit humanoid']);
    const skeleton = s().edit.rig.skeleton;
    for (const n of ['Hips', 'Hand.L', 'Foot.R']) expect(boneIndex(skeleton, n)).toBeGreaterThanOrEqual(0);
    expect(s().edit.rig.ikChains?.length ?? 0).toBeGreaterThan(before.rig.ikChains?.length ?? 0);
    s().undo();
    expect(s().edit.rig.skeleton.bones.length).toBe(bones);
    expect(boneIndex(s().edit.rig.skeleton, 'Hips')).toBe(-1);
  });

  it('a fit that fails shows why in the error banner and leaves the document and its history as they were', async () => {
    const s = () => editorStore.getState();
    s().load(flatHumanoid(), null, null);
    s().showError(null);
    const before = s().edit;
    expect(await runFit('humanoid')).toBe(false);
    expect(s().error).toMatch(/^Fit humanoid failed: .*flat/);
    expect(s().edit).toBe(before);
    expect(s().history.past).toHaveLength(0);
    expect(bindStore.getState().progress).toBeNull();
  });

  it('Cancel stops the fit: nothing is added', async () => {
    const s = () => editorStore.getState();
    s().load(unriggedHumanoid(), null, null);
    const before = s().edit;
    const running = runFit('quadruped');
    cancelBind();
    expect(await running).toBe(false);
    expect(s().edit).toBe(before);
    expect(s().status).toBe('Fit cancelled');
  });
});

describe('the fit’s options in the editor', () => {
  it('fingers per hand cross to the worker: the fit brings each hand’s finger bones, and says which it guessed', () => {
    const doc = unriggedHumanoid();
    const reply = handleFit(structuredClone(fitRequestOf(doc, 'humanoid', { fingers: 3 })));
    if (reply.type !== 'done') throw new Error(`expected a fit, got ${JSON.stringify(reply)}`);
    const names = reply.fit.joints.map((j) => j.name);
    for (const n of ['Thumb1.L', 'Index3.R', 'Middle2.L']) expect(names).toContain(n);
    expect(names).not.toContain('Ring1.L');
    // Every listed guess is a joint the fit gave a confidence under a half.
    for (const name of lowConfidence(reply.fit))
      expect(reply.fit.joints.find((j) => j.name === name)!.confidence).toBeLessThan(0.5);
  });
});
