import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { findBoneMap, templateSkeleton } from '@bonework/skeleton';
import { readBvh } from '@bonework/gltf-io';
import { retargetClipsCommand } from '../src/commands/retargetCommands';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';

const bvhText = readFileSync(
  new URL('../../../packages/gltf-io/test/fixtures/bvh/walk_zxy_30fps_cm.bvh', import.meta.url),
  'utf8',
);

function humanoidDocument() {
  return {
    ...makeRig(),
    skins: [],
    meshes: [],
    instances: [],
    skeleton: templateSkeleton('humanoid', { height: 1.8 }),
  };
}

describe('import animations (retarget clips command)', () => {
  it('appends the retargeted clips, named as in the source, as one undo step', async () => {
    const motion = await readBvh(bvhText, 'walk');
    const store = createEditorStore();
    const s = () => store.getState();
    s().load(humanoidDocument(), null, null);
    const report = findBoneMap(motion.skeleton, s().edit.rig.skeleton);
    expect(report.mapped.length).toBeGreaterThan(10);
    const before = s().edit;
    expect(s().run(retargetClipsCommand(motion.skeleton, motion.clips, report.map, { inPlace: true }))).toBe(true);
    const clips = s().edit.rig.clips;
    expect(clips.map((c) => c.name)).toEqual(['Wave', 'walk']);
    expect(clips[1].duration).toBeGreaterThan(0);
    expect(clips[1].tracks.length).toBeGreaterThan(10);
    const targets = new Set(s().edit.rig.skeleton.bones.map((b) => b.name));
    for (const track of clips[1].tracks) expect(targets.has(track.target)).toBe(true);
    expect(s().history.past.length).toBe(1);
    // A second import of the same file gets a unique name.
    s().run(retargetClipsCommand(motion.skeleton, motion.clips, report.map));
    expect(s().edit.rig.clips.map((c) => c.name)).toEqual(['Wave', 'walk', 'walk.001']);
    s().undo();
    s().undo();
    expect(s().edit).toBe(before);
  });

  it('changes nothing on a source that cannot be mapped or has no clips', async () => {
    const motion = await readBvh(bvhText, 'walk');
    const store = createEditorStore();
    const s = () => store.getState();
    s().load(humanoidDocument(), null, null);
    const before = s().edit;
    expect(s().run(retargetClipsCommand(motion.skeleton, motion.clips, {}))).toBe(false);
    expect(s().error).toMatch(/No bone of the document could be mapped/);
    const map = findBoneMap(motion.skeleton, s().edit.rig.skeleton).map;
    expect(s().run(retargetClipsCommand(motion.skeleton, [], map))).toBe(false);
    expect(s().error).toMatch(/no animation clips/);
    expect(s().edit).toBe(before);
    expect(s().history.past.length).toBe(0);
  });
});
