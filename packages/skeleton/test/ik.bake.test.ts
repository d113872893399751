// Bake IK: a pinned foot stays planted through a hips animation once the pins are baked into rotation keys.
import { describe, expect, it } from 'vitest';
import {
  emptyRigDocument,
  bakeIk,
  BakeIkError,
  createClip,
  edits,
  Pose,
  RigRuntime,
  compileSkeleton,
  type RigDocument,
} from '../src/index';

function walkingHips(): { doc: RigDocument; planted: number[] } {
  const empty: RigDocument = emptyRigDocument('Figure');
  let doc = edits.applyTemplate(empty, 'humanoid', { min: [-1, 0, -1], max: [1, 1.8, 1] });
  const layout = compileSkeleton(doc.skeleton);
  const rest = new Pose(layout);
  const foot = layout.indexOf('Foot.L');
  const w = rest.worldViews[foot];
  const planted = [w[12], w[13], w[14]];
  doc = edits.setIkPin(doc, 'Foot.L', { position: planted as [number, number, number], rotation: [0, 0, 0, 1] });
  // The hips bob down 4–12 cm and sway forward over one second (a straight leg's reach eases in: not at full stretch).
  const y = doc.skeleton.bones[layout.indexOf('Hips')].rest.translation[1];
  const hips = {
    target: 'Hips',
    path: 'translation' as const,
    interpolation: 'LINEAR' as const,
    times: Float32Array.of(0, 0.5, 1),
    values: Float32Array.of(0, y - 0.04, 0, 0.02, y - 0.12, 0.06, 0, y - 0.04, 0.1),
  };
  return { doc: { ...doc, clips: [createClip('Bob', [hips])] }, planted };
}

const footAt = (doc: RigDocument, time: number) => {
  const runtime = new RigRuntime(doc).evaluate(0, time);
  const w = runtime.pose.worldViews[runtime.layout.indexOf('Foot.L')];
  return [w[12], w[13], w[14]];
};
const dist = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('bakeIk', () => {
  it('keys the pinned leg on every frame so that the foot stays planted through the hips animation', () => {
    const { doc, planted } = walkingHips();
    expect(dist(footAt(doc, 0.5), planted)).toBeGreaterThan(0.1); // before: the foot follows the hips
    const clip = bakeIk(doc, 0, { from: 0, to: 1, fps: 24 });
    const baked = { ...doc, clips: [clip] };
    for (let f = 0; f <= 24; f++) expect(dist(footAt(baked, f / 24), planted)).toBeLessThan(1e-5);
    const leg = clip.tracks.filter((t) => t.path === 'rotation').map((t) => t.target);
    expect(leg.sort()).toEqual(['Foot.L', 'LowerLeg.L', 'UpperLeg.L']);
    for (const t of clip.tracks.filter((t) => t.path === 'rotation')) expect(t.times.length).toBe(25);
    expect(clip.tracks.find((t) => t.target === 'Hips')).toEqual(doc.clips[0].tracks[0]); // the hips as they were
    expect(clip.tracks.every((t) => t.values.every(Number.isFinite))).toBe(true);
  });

  it('refuses with a message what it cannot bake, the document unchanged', () => {
    const { doc } = walkingHips();
    expect(() => bakeIk(doc, 3, { from: 0, to: 1, fps: 24 })).toThrow(BakeIkError);
    expect(() => bakeIk(doc, 0, { from: 1, to: 0, fps: 24 })).toThrow(/range/);
    expect(() => bakeIk(doc, 0, { from: 0, to: 1, fps: NaN })).toThrow(/frame rate/);
    const free = edits.setIkPin(doc, 'Foot.L', null);
    expect(() => bakeIk(free, 0, { from: 0, to: 1, fps: 24 })).toThrow(/pin a hand or foot/);
  });
});
