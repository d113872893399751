// The clip Library and the bone map editing of the Import animations… dialog: the chosen clip plays on the
// user's rig as a draft (nothing recorded), a pair changed or cleared changes what plays, the map saved is
// the one `rig retarget --map FILE` reads, and Apply is one undo step (Cancel none).
import { readFileSync } from 'node:fs';
import { beforeEach, describe, expect, it } from 'vitest';
import { compileClip, compileSkeleton, Pose, readBoneMap, sampleClip, templateSkeleton } from '@bonework/skeleton';
import {
  animationImportStore,
  applyAnimationImport,
  boneMapJson,
  cancelAnimationImport,
  chooseClip,
  loadBoneMap,
  openClipLibrary,
  setBonePair,
} from '../src/files/animationImport';
import { shownState } from '../src/store/documentSlice';
import { editorStore } from '../src/store/store';
import { makeRig } from './fixtures';

const libraryText = readFileSync(new URL('../../../public/clips/humanoid.json', import.meta.url), 'utf8');
const quadrupedText = readFileSync(new URL('../../../public/clips/quadruped.json', import.meta.url), 'utf8');
/** Serves the shipped libraries by URL, as the app's fetch does, and keeps the URLs asked for. */
function served() {
  const asked: string[] = [];
  const files: Record<string, string> = { 'clips/humanoid.json': libraryText, 'clips/quadruped.json': quadrupedText };
  const load = (url: string) => {
    asked.push(url);
    return url in files ? Promise.resolve(files[url]) : Promise.reject(new Error(`HTTP 404 for ${url}`));
  };
  return { asked, load };
}
const load = () => Promise.resolve(libraryText);
const s = () => editorStore.getState();
const pending = () => animationImportStore.getState().pending!;

/** A rig of other proportions than the library's (1.5 m), as a fitted template would be. */
function open() {
  const skeleton = templateSkeleton('humanoid', { height: 1.5 });
  s().load({ ...makeRig(), skins: [], meshes: [], instances: [], clips: [], skeleton }, null, null);
}

/** World position of `bone` in the shown (previewed) state's last clip at `time`. */
function shownJoint(bone: string, time: number): number[] {
  const rig = shownState(s()).rig;
  const layout = compileSkeleton(rig.skeleton);
  const pose = new Pose(layout);
  sampleClip(compileClip(rig.clips[rig.clips.length - 1], layout), time, pose.resetToRest());
  pose.computeWorld();
  const i = 16 * layout.indexOf(bone);
  return [pose.world[i + 12], pose.world[i + 13], pose.world[i + 14]];
}

describe('the clip Library', () => {
  beforeEach(() => {
    cancelAnimationImport();
    open();
  });

  it('opens with the Walk chosen and playing on the rig as a preview, recording nothing', async () => {
    const before = s().edit;
    expect(await openClipLibrary(load)).toBe(true);
    expect(pending().kind).toBe('library');
    expect(pending().motion.clips[pending().chosen.indexOf(true)].name).toBe('Walk');
    expect(pending().report.unmapped).toEqual([]);
    expect(s().edit).toBe(before);
    expect(s().history.past).toHaveLength(0);
    expect(s().draft).not.toBeNull();
    expect(shownState(s()).rig.clips.map((c) => c.name)).toEqual(['Walk']);
    expect(s().playback).toMatchObject({ clip: 0, playing: true });
  });

  it('Apply adds the chosen clips retargeted, as one undo step; Cancel adds nothing', async () => {
    await openClipLibrary(load);
    cancelAnimationImport();
    expect(s().draft).toBeNull();
    expect(s().edit.rig.clips).toHaveLength(0);
    expect(s().playback.clip).toBeNull();
    await openClipLibrary(load);
    const wave = pending().motion.clips.findIndex((c) => c.name === 'Wave');
    chooseClip(wave, true);
    expect(applyAnimationImport()).toBe(true);
    expect(s().draft).toBeNull();
    expect(s().edit.rig.clips.map((c) => c.name)).toEqual(['Walk', 'Wave']);
    expect(s().history.past).toHaveLength(1);
    expect(s().playback.clip).toBe(0);
    s().undo();
    expect(s().edit.rig.clips).toHaveLength(0);
  });

  it('a pair cleared or changed from the list changes the preview; a source drives one bone', async () => {
    await openClipLibrary(load);
    const t = 0.3;
    const knee = shownJoint('LowerLeg.L', t);
    // Cleared, the left thigh keeps its rest: the knee hangs below the hip.
    setBonePair('UpperLeg.L', null);
    expect(pending().map['UpperLeg.L']).toBeUndefined();
    const cleared = shownJoint('LowerLeg.L', t);
    expect(Math.hypot(cleared[0] - knee[0], cleared[2] - knee[2])).toBeGreaterThan(0.01);
    // The left thigh follows the right one's source: the right thigh loses it.
    setBonePair('UpperLeg.L', 'UpperLeg.R');
    expect(pending().map['UpperLeg.L']).toBe('UpperLeg.R');
    expect(pending().map['UpperLeg.R']).toBeUndefined();
    const swapped = shownJoint('LowerLeg.L', t);
    expect(Math.hypot(swapped[2] - knee[2], swapped[1] - knee[1])).toBeGreaterThan(0.01);
    // Applied, the clip is the one previewed.
    applyAnimationImport();
    const applied = s().edit.rig.clips[0];
    expect(applied.tracks.find((k) => k.target === 'UpperLeg.L')).toBeDefined();
  });

  it('saves the map as the JSON rig retarget --map reads, and loads it back', async () => {
    await openClipLibrary(load);
    setBonePair('Hand.L', null);
    const text = boneMapJson(pending().map);
    // The CLI's reader (readBoneMap) takes the file as it is.
    const read = readBoneMap(JSON.parse(text), pending().motion.skeleton, s().edit.rig.skeleton);
    expect(read).toEqual(pending().map);
    expect(read['Hand.L']).toBeUndefined();
    setBonePair('Hand.L', 'Hand.L');
    expect(pending().map['Hand.L']).toBe('Hand.L');
    expect(loadBoneMap(text)).toBe(true);
    expect(pending().map['Hand.L']).toBeUndefined();
  });

  it('a map that does not fit shows why and changes nothing', async () => {
    await openClipLibrary(load);
    const map = pending().map;
    expect(loadBoneMap('{"Hand.L": "mixamorig:LeftHand"}')).toBe(false);
    expect(s().error).toMatch(/the source has no bone "mixamorig:LeftHand"/);
    expect(loadBoneMap('not json')).toBe(false);
    expect(pending().map).toBe(map);
  });

  it('a rig without a skeleton gets a clear message, and a broken library too', async () => {
    s().load({ ...makeRig(), skeleton: { bones: [] }, skins: [], meshes: [], instances: [] }, null, null);
    expect(await openClipLibrary(load)).toBe(false);
    expect(s().error).toMatch(/needs a skeleton/);
    open();
    expect(await openClipLibrary(() => Promise.resolve('{"format": "bonework.clip-library", "version": 9}'))).toBe(
      false,
    );
    expect(s().error).toMatch(/Cannot load the clip library: .*version/);
    expect(animationImportStore.getState().pending).toBeNull();
  });
});

describe('the clip Library for the rig it is opened on', () => {
  beforeEach(() => cancelAnimationImport());

  it('offers a four-legged rig the quadruped library: Idle, Walk, Trot, Sit, every bone mapped, the Walk playing', async () => {
    const skeleton = templateSkeleton('quadruped', { length: 1.3 });
    s().load({ ...makeRig(), skins: [], meshes: [], instances: [], clips: [], skeleton }, null, null);
    const { asked, load } = served();
    expect(await openClipLibrary(load)).toBe(true);
    expect(asked).toEqual(['clips/quadruped.json']);
    expect(pending().library).toBe('quadruped');
    expect(pending().motion.clips.map((c) => c.name)).toEqual(['Idle', 'Walk', 'Trot', 'Sit']);
    expect(pending().motion.clips[pending().chosen.indexOf(true)].name).toBe('Walk');
    expect(pending().report.unmapped).toEqual([]);
    expect(shownState(s()).rig.clips.map((c) => c.name)).toEqual(['Walk']);
    // Applied, the rig's own feet stay on its ground through the trot.
    chooseClip(
      pending().motion.clips.findIndex((c) => c.name === 'Trot'),
      true,
    );
    expect(applyAnimationImport()).toBe(true);
    expect(s().edit.rig.clips.map((c) => c.name)).toEqual(['Walk', 'Trot']);
    expect(s().history.past).toHaveLength(1);
    const layout = compileSkeleton(skeleton);
    const trot = compileClip(s().edit.rig.clips[1], layout);
    const pose = new Pose(layout);
    const feet = ['FrontFoot.L', 'FrontFoot.R', 'BackFoot.L', 'BackFoot.R'].map((f) => layout.indexOf(f));
    for (let t = 0; t <= s().edit.rig.clips[1].duration; t += 1 / 60) {
      sampleClip(trot, t, pose.resetToRest());
      pose.computeWorld();
      const lowest = Math.min(...feet.map((f) => pose.world[16 * f + 13]));
      expect(Math.abs(lowest - 0.04 * 1.3), `t = ${t}`).toBeLessThan(0.01 * 1.3);
    }
  });

  it('offers a two-legged rig the humanoid library', async () => {
    open();
    const { asked, load } = served();
    expect(await openClipLibrary(load)).toBe(true);
    expect(asked).toEqual(['clips/humanoid.json']);
    expect(pending().library).toBe('humanoid');
    expect(pending().motion.clips.map((c) => c.name)).toContain('Sit down');
  });
});
