// Dragging IK handles in Pose mode (no browser): the chain follows the cursor live, one undo step per drag,
// Esc restores exactly, Alt poses by FK instead; the pole is a handle too; pinned feet stay while the hips move.
import { describe, expect, it } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { edits, type RigDocument } from '@bonework/skeleton';
import { emptyDocument } from '../../src/model/editState';
import { ikHandlesOf, ikPinIn, posed } from '../../src/ik/ikPose';
import { setBonePoseCommand } from '../../src/commands/poseCommands';
import { shownState } from '../../src/store/documentSlice';
import { gizmoOptions } from '../../src/viewport/gizmoOptions';
import { at, fakeSession, key } from './fakes';

const figure = (): RigDocument =>
  edits.applyTemplate(emptyDocument('Figure'), 'humanoid', { min: [-1, 0, -0.3], max: [1, 1.8, 0.3] });

type Session = ReturnType<typeof fakeSession>;

/** A bone's joint in world space as the store's shown state poses it. */
function jointOf(s: Session, bone: string): number[] {
  const state = shownState(s.store.getState());
  const { clip, time } = s.store.getState().playback;
  const p = posed(state, clip, time)!;
  const w = p.runtime.pose.worldViews[p.runtime.layout.indexOf(bone)];
  return [w[12], w[13], w[14]];
}

/** The world point under canvas (x, y) on the plane through `through` facing the camera. */
function unproject(s: Session, x: number, y: number, through: number[]): number[] {
  const inv = mat4.invert(mat4.create(), s.camera.viewProjection)!;
  const ndc = [(2 * x) / 800 - 1, 1 - (2 * y) / 600];
  const near = vec3.transformMat4(vec3.create(), [ndc[0], ndc[1], -1], inv);
  const far = vec3.transformMat4(vec3.create(), [ndc[0], ndc[1], 1], inv);
  const dir = vec3.sub(vec3.create(), far, near);
  const v = s.camera.view;
  const n = vec3.fromValues(v[2], v[6], v[10]);
  const t = vec3.dot(vec3.sub(vec3.create(), through, near), n) / vec3.dot(dir, n);
  return Array.from(vec3.scaleAndAdd(vec3.create(), near, dir, t));
}

const dist = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

function handle(s: Session, tip: string, kind: 'tip' | 'pole') {
  const h = ikHandlesOf(s.session.rig!, s.session.runtime!).find((x) => x.tip === tip && x.kind === kind)!;
  const [x, y] = s.session.toScreen(h.position);
  return { ...h, x, y };
}

describe('IK handle drag', () => {
  it('moves the left arm live toward the cursor and records one undo step on release', () => {
    const s = fakeSession(figure(), 'pose');
    const h = handle(s, 'Hand.L', 'tip');
    const before = s.store.getState().edit;
    expect(s.session.pointerDown(at(h.x, h.y), true)).toBe(true);
    for (let k = 1; k <= 5; k++) {
      s.session.pointerMove(at(h.x - 8 * k, h.y + 10 * k));
      const goal = unproject(s, h.x - 8 * k, h.y + 10 * k, h.position);
      expect(dist(jointOf(s, 'Hand.L'), goal)).toBeLessThan(1e-4); // reached, every move
    }
    expect(s.store.getState().edit).toBe(before); // a draft until the release
    s.session.pointerUp(at(h.x - 40, h.y + 50));
    const st = s.store.getState();
    expect(st.history.past.map((e) => e.label)).toEqual(['IK "Hand.L"']);
    expect(Object.keys(st.edit.pose).sort()).toEqual(['LowerArm.L', 'UpperArm.L']);
    expect(st.selection).toEqual(['UpperArm.L', 'LowerArm.L', 'Hand.L']);
    expect(st.active).toBe('Hand.L');
    // The elbow bends toward its pole (behind the figure: −Z).
    expect(jointOf(s, 'LowerArm.L')[2]).toBeLessThan(-0.005);
    st.undo();
    expect(s.store.getState().edit).toBe(before);
  });

  it('Esc cancels exactly: no draft, no undo step, the pose as it was', () => {
    const s = fakeSession(figure(), 'pose');
    const h = handle(s, 'Foot.R', 'tip');
    const before = s.store.getState().edit;
    s.session.pointerDown(at(h.x, h.y), true);
    s.session.pointerMove(at(h.x + 30, h.y - 60));
    expect(s.store.getState().draft?.label).toBe('IK "Foot.R"');
    s.session.keyDown(key('Escape'));
    s.session.pointerUp(at(h.x + 30, h.y - 60));
    const st = s.store.getState();
    expect(st.draft).toBeNull();
    expect(st.edit).toBe(before);
    expect(st.history.past).toHaveLength(0);
    expect(st.status).toBe('IK "Foot.R" cancelled');
  });

  it('with Alt held, a press on the handle does not pose by IK (FK: the camera orbits as usual)', () => {
    const s = fakeSession(figure(), 'pose');
    const h = handle(s, 'Hand.L', 'tip');
    s.session.pointerDown(at(h.x, h.y, { alt: true }), true);
    expect(s.session.deepest().id).toBe('orbiting');
    s.session.pointerMove(at(h.x - 40, h.y + 40, { alt: true }));
    expect(s.store.getState().draft).toBeNull();
  });

  it('an FK chain has no handles; a press and release without a move records nothing', () => {
    const s = fakeSession(edits.setIkMode(figure(), 'Hand.L', false), 'pose');
    expect(ikHandlesOf(s.session.rig!, s.session.runtime!).some((h) => h.tip === 'Hand.L')).toBe(false);
    const h = handle(s, 'Hand.R', 'tip');
    s.session.pointerDown(at(h.x, h.y), true);
    s.session.pointerUp(at(h.x, h.y));
    expect(s.store.getState().history.past).toHaveLength(0);
  });

  it('drags the pole: the elbow swings toward it while the hand stays', () => {
    const s = fakeSession(figure(), 'pose');
    // First bend the arm so that the bend plane shows.
    const h = handle(s, 'Hand.L', 'tip');
    s.session.pointerDown(at(h.x, h.y), true);
    s.session.pointerMove(at(h.x - 40, h.y + 40));
    s.session.pointerUp(at(h.x - 40, h.y + 40));
    const hand = jointOf(s, 'Hand.L');
    const elbowBefore = jointOf(s, 'LowerArm.L');
    s.flush();
    const p = handle(s, 'Hand.L', 'pole');
    s.session.pointerDown(at(p.x, p.y), true);
    s.session.pointerMove(at(p.x, p.y - 200)); // the pole up
    s.session.pointerUp(at(p.x, p.y - 200));
    const st = s.store.getState();
    expect(st.history.past.map((e) => e.label)).toEqual(['IK "Hand.L"', 'IK pole of "Hand.L"']);
    expect(dist(jointOf(s, 'Hand.L'), hand)).toBeLessThan(1e-4);
    expect(jointOf(s, 'LowerArm.L')[1]).toBeGreaterThan(elbowBefore[1] + 0.01);
  });
});

describe('IK handles drawn', () => {
  it('are given to the renderer in Pose mode only: tips and poles, a pinned tip marked', () => {
    const s = fakeSession(
      edits.setIkPin(figure(), 'Foot.L', { position: [0.1, 0.07, 0], rotation: [0, 0, 0, 1] }),
      'pose',
    );
    const view = s.renderer.render.mock.calls.at(-1)![1] as { ikHandles?: { kind: string; pinned: boolean }[] };
    expect(view.ikHandles!.filter((h) => h.kind === 'tip')).toHaveLength(5);
    expect(view.ikHandles!.filter((h) => h.kind === 'pole')).toHaveLength(4); // the spine chain has no pole
    expect(view.ikHandles!.filter((h) => h.pinned)).toHaveLength(1);
    s.store.getState().setMode('object');
    s.flush();
    expect((s.renderer.render.mock.calls.at(-1)![1] as { ikHandles?: unknown }).ikHandles).toBeUndefined();
  });
});

describe('IK pins in the editor', () => {
  it('a pinned foot stays in world space while the hips are moved and turned (draft and commit)', () => {
    const s = fakeSession(figure(), 'pose');
    const st = () => s.store.getState();
    st().run({
      label: 'Pin',
      apply: (e) => ikPinIn(ikPinIn(e, null, 0, 'Foot.L', true), null, 0, 'Foot.R', true),
    });
    const left = jointOf(s, 'Foot.L');
    const right = jointOf(s, 'Foot.R');
    const hips = st().edit.rig.skeleton.bones.find((b) => b.name === 'Hips')!.rest;
    const q = [0, Math.sin(0.1), 0, Math.cos(0.1)] as [number, number, number, number];
    const moved = { ...hips, translation: [0.03, hips.translation[1] - 0.12, 0.04] as [number, number, number] };
    st().setDraft('Grab "Hips"', { ...st().edit, pose: { ...st().edit.pose, Hips: moved } });
    expect(dist(jointOf(s, 'Foot.L'), left)).toBeLessThan(1e-5);
    st().cancelDraft();
    st().run(setBonePoseCommand('Hips', { ...moved, rotation: q }));
    expect(dist(jointOf(s, 'Foot.L'), left)).toBeLessThan(1e-5);
    expect(dist(jointOf(s, 'Foot.R'), right)).toBeLessThan(1e-5);
    expect(jointOf(s, 'Hips')[1]).toBeLessThan(left[1] + 0.9); // the hips did go down
    // Unpinned, the foot follows the hips again.
    st().run({ label: 'Unpin', apply: (e) => ikPinIn(e, null, 0, 'Foot.L', false) });
    st().run(setBonePoseCommand('Hips', { ...moved, translation: [0, 0.5, 0] }));
    expect(dist(jointOf(s, 'Foot.L'), left)).toBeGreaterThan(0.1);
  });

  it('with the move gizmo on the tip bone, a press on its middle drags the IK handle; an arrow still moves', () => {
    gizmoOptions.getState().setMode('move');
    try {
      const s = fakeSession(figure(), 'pose');
      s.store.getState().select(['Hand.L']);
      s.flush();
      const h = handle(s, 'Hand.L', 'tip');
      s.session.pointerMove(at(h.x, h.y));
      s.session.pointerDown(at(h.x, h.y), true);
      expect(s.session.deepest().id).toBe('ikDrag');
      s.session.pointerMove(at(h.x - 20, h.y + 20));
      s.session.pointerUp(at(h.x - 20, h.y + 20));
      expect(s.store.getState().history.past.map((e) => e.label)).toEqual(['IK "Hand.L"']);
      // Away from the middle, on the X arrow (its handle lies along +X on screen in the front view), the gizmo.
      s.flush();
      const tip = handle(s, 'Hand.L', 'tip');
      s.session.pointerMove(at(tip.x + 45, tip.y));
      s.session.pointerDown(at(tip.x + 45, tip.y), true);
      expect(s.session.deepest().id).toBe('gizmoDrag');
      s.session.pointerUp(at(tip.x + 45, tip.y));
    } finally {
      gizmoOptions.getState().setMode('off');
    }
  });
});
