// Markers mode's state and the refit it drives: markers are UI state (placing moves on to the next one not
// placed), and Fit with markers replaces the fit just made, so the fit stays one undo step with the marked
// joints exactly on the markers.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { restWorldMatrices, type Vec3 } from '@bonework/skeleton';
import { handleFit, type FitReply, type FitRequest } from '../src/commands/fitCommands';
import { runFit } from '../src/bind/runBind';
import { editorStore } from '../src/store/store';
import { markersStore } from '../src/fit/markersState';
import { unriggedHumanoid } from '../../../scripts/make-unrigged-sample';

class FakeWorker {
  onmessage: ((event: { data: FitReply }) => void) | null = null;
  onerror: ((event: { message: string }) => void) | null = null;
  postMessage(request: FitRequest): void {
    setTimeout(() => this.onmessage?.({ data: handleFit(structuredClone(request)) }), 0);
  }
  terminate(): void {}
}

describe('markers state', () => {
  it('a click places the marker being placed and moves on to the next unplaced one; remove takes it away', () => {
    const m = () => markersStore.getState();
    m().openMarkers();
    expect(m().placing).toBe('chin');
    m().place('chin', [0, 1.6, 0], true);
    expect(m().placing).toBe('wristL');
    m().place('elbowL', [0.5, 1.42, 0]);
    m().place('wristL', [0.8, 1.42, 0], true);
    expect(m().placing).toBe('wristR'); // elbowL is placed: the next unplaced after the wrist
    m().remove('chin');
    expect(m().markers.chin).toBeUndefined();
    m().closeMarkers();
    expect(m().open).toBe(false);
    expect(m().markers.elbowL).toEqual([0.5, 1.42, 0]);
  });
});

describe('Fit with markers', () => {
  beforeEach(() => vi.stubGlobal('Worker', FakeWorker));
  afterEach(() => vi.unstubAllGlobals());

  it('replaces the fit just made: one undo step, the marked joints exactly on the markers, their confidence 1', async () => {
    const s = () => editorStore.getState();
    s().load(unriggedHumanoid(), null, null);
    expect(await runFit('humanoid')).toBe(true);
    const first = s().edit;
    const elbow: Vec3 = [0.5, 1.41, 0.01],
      knee: Vec3 = [0.1, 0.52, 0];
    expect(await runFit('humanoid', { markers: { elbowL: elbow, kneeR: knee } }, true)).toBe(true);
    expect(s().history.past.map((h) => h.label)).toEqual(['Fit humanoid']);
    const { skeleton } = s().edit.rig;
    expect(skeleton.bones.filter((b) => b.name === 'Hips')).toHaveLength(1);
    const world = restWorldMatrices(skeleton);
    const at = (name: string) => {
      const b = skeleton.bones.findIndex((bone) => bone.name === name);
      return [world[16 * b + 12], world[16 * b + 13], world[16 * b + 14]];
    };
    for (const [name, marker] of [
      ['LowerArm.L', elbow],
      ['LowerLeg.R', knee],
    ] as const)
      for (let a = 0; a < 3; a++) expect(at(name)[a]).toBeCloseTo(marker[a], 6);
    const confidence = markersStore.getState().confidence!;
    expect(confidence.find((j) => j.name === 'LowerArm.L')!.confidence).toBe(1);
    // Undo goes back to before any fit, not to the first fit.
    s().undo();
    expect(s().edit).not.toBe(first);
    expect(s().edit.rig.skeleton.bones.some((b) => b.name === 'Hips')).toBe(false);
  });

  it('without asking to replace, a second fit is a second step (as before)', async () => {
    const s = () => editorStore.getState();
    s().load(unriggedHumanoid(), null, null);
    await runFit('humanoid');
    await runFit('humanoid', { markers: { elbowL: [0.5, 1.42, 0] } });
    expect(s().history.past.map((h) => h.label)).toEqual(['Fit humanoid', 'Fit humanoid']);
  });
});
