// FBX in the editor: Open takes an .fbx as a document (no glTF source: export writes it afresh), and
// Import animations… takes its clips; a broken .fbx shows the FBX error and its hint, the document unchanged.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { templateSkeleton } from '@bonework/skeleton';
import { animationImportStore, applyAnimationImport, chooseAnimationFiles } from '../src/files/animationImport';
import { importErrorMessage, noModelAmong, openModelSet, readMotion } from '../src/files/gltfFiles';
import { editorStore } from '../src/store/store';
import { makeRig } from './fixtures';

const fbx = new Uint8Array(
  readFileSync(new URL('../../../packages/gltf-io/test/fixtures/fbx/mixamo_walk.fbx', import.meta.url)),
);
const set = (bytes: Uint8Array) => ({ name: 'walker', files: [{ name: 'walker.fbx', bytes }] });

describe('FBX files in the editor', () => {
  it('opens an .fbx as a rigged document with its clip and no glTF source', async () => {
    expect(noModelAmong(['walker.fbx'])).toBeNull();
    const { document, source } = await openModelSet(set(fbx));
    expect(source).toBeNull();
    expect(document.name).toBe('walker');
    expect(document.skeleton.bones.some((b) => b.name === 'mixamorig:Hips')).toBe(true);
    expect(document.skins).toHaveLength(1);
    expect(document.meshes[0].primitives[0].vertexCount).toBeGreaterThan(100);
    expect(document.clips).toHaveLength(1);
  });

  it('reads an .fbx as a source of animations', async () => {
    const motion = await readMotion(set(fbx));
    expect(motion.name).toBe('walker.fbx');
    expect(motion.clips[0].tracks.length).toBeGreaterThan(20);
  });

  it('says what is wrong with a broken .fbx, with an FBX hint', async () => {
    const error = await openModelSet(set(fbx.slice(0, 5000))).catch((e: unknown) => e);
    const { cause, hint } = await importErrorMessage(error, 'walker.fbx');
    expect(cause).toMatch(/^walker\.fbx: FBX node "\w+" \(byte \d+\): ends at byte/);
    expect(hint).toMatch(/binary FBX 7\.4/);
  });

  it('Import animations… maps an .fbx onto the humanoid template and applies it as one undo step', async () => {
    const s = () => editorStore.getState();
    s().load(
      { ...makeRig(), skins: [], meshes: [], instances: [], skeleton: templateSkeleton('humanoid') },
      null,
      null,
    );
    const file = new File([fbx], 'walker.fbx');
    expect(await chooseAnimationFiles([file])).toBe(true);
    const pending = animationImportStore.getState().pending!;
    expect(pending.report.unmapped).toEqual([]);
    const clipsBefore = s().edit.rig.clips.length;
    expect(applyAnimationImport()).toBe(true);
    expect(s().edit.rig.clips).toHaveLength(clipsBefore + 1);
    s().undo();
    expect(s().edit.rig.clips).toHaveLength(clipsBefore);
  });

  it('Import animations… refuses a broken .fbx with the banner, the document unchanged', async () => {
    const s = () => editorStore.getState();
    s().load(
      { ...makeRig(), skins: [], meshes: [], instances: [], skeleton: templateSkeleton('humanoid') },
      null,
      null,
    );
    const before = s().edit;
    const broken = fbx.slice();
    broken[0] = 0;
    expect(await chooseAnimationFiles([new File([broken], 'broken.fbx')])).toBe(false);
    expect(s().error).toMatch(/broken\.fbx: FBX header/);
    expect(s().edit).toBe(before);
  });
});
