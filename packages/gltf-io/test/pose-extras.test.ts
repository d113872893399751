// The pose library in the exported glTF's extras: Bonework reopens it exactly, the file stays valid, a
// document without poses writes none, and an unreadable library opens as none with a warning.
import { describe, expect, it } from 'vitest';
import { edits, emptyRigDocument, savePose, type RigDocument } from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos } from '../src/index';

function figure(): RigDocument {
  const empty: RigDocument = emptyRigDocument('Figure');
  const doc = edits.applyTemplate(empty, 'humanoid', { min: [-1, 0, -1], max: [1, 1.8, 1] });
  const nod = {
    translation: [0, 0.01, 0],
    rotation: [0, 0, 0.25881904510252074, 0.9659258262890683],
    scale: [1, 1, 1],
  };
  return { ...doc, poseLibrary: savePose([], { name: 'Nod', bones: { Head: nod as never, Neck: nod as never } }) };
}

const glbJson = (glb: Uint8Array) => {
  const length = new DataView(glb.buffer, glb.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + length)));
};

describe('pose library in glTF extras', () => {
  it('round-trips through GLB beside the IK chains, and the file stays valid', async () => {
    const doc = figure();
    const glb = await exportGltf(doc, null, { format: 'glb' });
    if (glb.format !== 'glb') throw new Error('glb expected');
    const extras = glbJson(glb.glb).extras.bonework;
    expect(extras.poseLibrary.map((p: { name: string }) => p.name)).toEqual(['Nod']);
    expect(extras.ikChains.length).toBeGreaterThan(0);
    const back = await importGltf(glb.glb);
    expect(back.document.poseLibrary).toEqual(doc.poseLibrary);
    expect(back.document.ikChains).toEqual(doc.ikChains);
    expect(back.warnings).toEqual([]);
    expect((await validateWithKhronos(glb.glb)).errors).toBe(0);

    // Through the write-back path, with the pose removed: the extras lose it.
    const again = await exportGltf({ ...back.document, poseLibrary: [] }, back.source, { format: 'glb' });
    if (again.format !== 'glb') throw new Error('glb expected');
    expect(glbJson(again.glb).extras.bonework.poseLibrary).toBeUndefined();
    expect((await importGltf(again.glb)).document.poseLibrary).toBeUndefined();
  });

  it('an unreadable library opens as none, with a warning naming the field', async () => {
    const glb = await exportGltf(figure(), null, { format: 'gltf' });
    if (glb.format !== 'gltf') throw new Error('gltf expected');
    const json = JSON.parse(new TextDecoder().decode(glb.files.get('model.gltf')));
    json.extras.bonework.poseLibrary[0].bones.Head.rotation = [0, 0];
    const back = await importGltf({ json, resources: glb.files });
    expect(back.document.poseLibrary).toBeUndefined();
    expect(back.warnings.join('\n')).toMatch(/poseLibrary\[0\]\.bones\.Head\.rotation/);
  });
});

describe('pose thumbnails in glTF extras', () => {
  it('a saved pose’s thumbnail reopens with it', async () => {
    const png =
      'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==';
    const doc = figure();
    const withPicture = { ...doc, poseLibrary: doc.poseLibrary!.map((p) => ({ ...p, thumbnail: png })) };
    const glb = await exportGltf(withPicture, null, { format: 'glb' });
    if (glb.format !== 'glb') throw new Error('glb expected');
    const back = await importGltf(glb.glb);
    expect(back.document.poseLibrary![0].thumbnail).toBe(png);
    expect((await validateWithKhronos(glb.glb)).errors).toBe(0);
  });
});
