// The `rig` commands export a source once, so they write into its Document instead of a copy (seconds saved
// on 100,000 nodes). The file must be the same either way, and the editor's repeated exports (a copy each
// time) must leave the source as it was.
import { describe, expect, it } from 'vitest';
import { edits } from '@bonework/skeleton';
import { exportGltf } from '../src/index';
import { importGltfFile } from '../src/node';
import { sampleFile } from './support/assets';

const glbOf = async (result: Awaited<ReturnType<typeof exportGltf>>) => {
  if (result.format !== 'glb') throw new Error('expected a GLB');
  return result.glb;
};

describe('export into the source Document (its last use)', () => {
  for (const model of ['CesiumMan', 'Fox', 'RiggedFigure']) {
    it(`${model}: gives the same file as export into a copy, renamed bone and all`, async () => {
      const copy = await importGltfFile(sampleFile(model).path);
      const inPlace = await importGltfFile(sampleFile(model).path);
      const rename = (doc: typeof copy.document) => {
        const bone = doc.skeleton.bones[doc.skeleton.bones.length - 1].name;
        return edits.renameBone(doc, bone, `${bone}-renamed`);
      };
      const viaCopy = await glbOf(await exportGltf(rename(copy.document), copy.source, { format: 'glb' }));
      const again = await glbOf(await exportGltf(copy.document, copy.source, { format: 'glb' }));
      const direct = await glbOf(
        await exportGltf(rename(inPlace.document), inPlace.source, { format: 'glb', lastUseOfSource: true }),
      );
      expect(Buffer.from(direct).equals(Buffer.from(viaCopy))).toBe(true);
      // The copy left the source untouched: exporting the unedited model gives the unedited file.
      const fresh = await importGltfFile(sampleFile(model).path);
      const original = await glbOf(await exportGltf(fresh.document, fresh.source, { format: 'glb' }));
      expect(Buffer.from(again).equals(Buffer.from(original))).toBe(true);
    });
  }
});
