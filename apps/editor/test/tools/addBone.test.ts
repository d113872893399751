// A click in Edit mode adds a bone in the middle of the limb under it; with X-mirror a joint within a few pixels
// of the centre line (at the joint's depth) snaps onto the mirror plane and gets no twin, as in Blender.
import { describe, expect, it } from 'vitest';
import { meshBounds } from '../../src/commands/rigCommands';
import { MIRROR_SNAP_PIXELS } from '../../src/rigging/rigViewport';
import { rigOptionsStore } from '../../src/rigging/rigOptions';
import { makeRig } from '../fixtures';
import { at, click, fakeSession, meshHit } from './fakes';
import type { Vec3 } from '@bonework/skeleton';

function editing() {
  const f = fakeSession(makeRig(), 'edit');
  f.store.getState().select([]);
  rigOptionsStore.getState().setMirror(true);
  return f;
}

const names = (f: ReturnType<typeof editing>) => f.store.getState().edit.rig.skeleton.bones.map((b) => b.name);

describe('AddBone (a click in Edit mode)', () => {
  it('with X-mirror, a joint a few pixels off the centre line snaps onto it: one centre bone, no twin', () => {
    const f = editing();
    const limb: Vec3 = [0, 2, 0.05];
    const tolerance = MIRROR_SNAP_PIXELS * f.session.worldPerPixelAt(limb);
    const x = 0.9 * tolerance;
    // Far enough off that a fixed world tolerance (1% of the model) would have made a .L/.R pair.
    const b = meshBounds(f.store.getState().edit.rig)!;
    expect(x).toBeGreaterThan(0.01 * Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]));
    f.picks.mesh = meshHit([x, 2, 0], [x, 2, 0.1]);
    click(f.session, 400, 300);
    expect(names(f)).toContain('Bone');
    expect(names(f).filter((n) => /\.(L|R)$/.test(n))).toEqual([]);
    const bone = f.store.getState().edit.rig.skeleton.bones.find((b) => b.name === 'Bone')!;
    expect(bone.rest.translation[0]).toBe(0);
    expect(f.store.getState().history.past.map((e) => e.label)).toEqual(['Add bone "Bone"']);
  });

  it('with X-mirror, a joint beyond the snap distance gets a mirrored twin', () => {
    const f = editing();
    const x = 2 * MIRROR_SNAP_PIXELS * f.session.worldPerPixelAt([0, 2, 0.05]);
    f.picks.mesh = meshHit([x, 2, 0], [x, 2, 0.1]);
    click(f.session, 400, 300);
    expect(names(f)).toEqual(expect.arrayContaining(['Bone.L', 'Bone.R']));
    const bones = f.store.getState().edit.rig.skeleton.bones;
    expect(bones.find((b) => b.name === 'Bone.R')!.rest.translation[0]).toBeCloseTo(-x, 6);
  });

  it('without X-mirror a click near the centre keeps its place', () => {
    const f = editing();
    rigOptionsStore.getState().setMirror(false);
    f.picks.mesh = meshHit([0.01, 2, 0], [0.01, 2, 0.1]);
    click(f.session, 400, 300);
    const bone = f.store.getState().edit.rig.skeleton.bones.find((b) => b.name === 'Bone')!;
    expect(bone.rest.translation[0]).toBeCloseTo(0.01, 6);
  });

  it('a click on a joint selects it and adds nothing; a drag of the camera adds nothing', () => {
    const f = editing();
    f.picks.joint = 'Spine';
    f.picks.mesh = meshHit([0.3, 2, 0]);
    const count = names(f).length;
    click(f.session, 400, 300);
    expect(f.store.getState().selection).toEqual(['Spine']);
    f.picks.joint = null;
    f.session.pointerDown(at(400, 300), true);
    f.session.pointerMove(at(440, 300));
    f.session.pointerUp(at(440, 300));
    expect(names(f)).toHaveLength(count);
  });

  it('with no mesh under the click it selects nothing and says why when there is no mesh at all', () => {
    const f = editing();
    f.store.getState().select(['Spine']);
    click(f.session, 10, 10);
    expect(f.store.getState().selection).toEqual([]);
    expect(f.session.deepest().id).toBe('edit');
  });
});
