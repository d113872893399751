// The document's influence limit through import and export (issue 19 §4): a file with 8 influences opens
// with the limit at 8 and exports its second set unchanged (the editor exports with no options); a document
// set to 4 exports 4; a 4-influence document set to 8 and bound exports JOINTS_1/WEIGHTS_1.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { edits } from '@bonework/skeleton';
import { exportGltf, importGltf } from '../src/index';
import { sampleFile } from './support/assets';

const BLENDER_EIGHT = fileURLToPath(new URL('./fixtures/blender/eight-influences.glb', import.meta.url));

type Json = { [key: string]: any };
function jsonOf(glb: Uint8Array): Json {
  const view = new DataView(glb.buffer, glb.byteOffset);
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + view.getUint32(12, true))));
}
async function exported(doc: Parameters<typeof exportGltf>[0], source: Parameters<typeof exportGltf>[1]) {
  const result = await exportGltf(doc, source, { format: 'glb' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  return { glb: result.glb, warnings: result.warnings };
}

describe('influence limit through import and export', () => {
  it('a file with 8 opens with the limit at 8 and round-trips its weights unchanged', async () => {
    const { document, source } = await importGltf(readFileSync(BLENDER_EIGHT));
    expect(edits.influenceLimitOf(document)).toBe(8);
    const { glb, warnings } = await exported(document, source);
    expect(warnings.join('\n')).not.toMatch(/limited/);
    const again = await importGltf(glb);
    expect(edits.influenceLimitOf(again.document)).toBe(8);
    const a = document.meshes[0].primitives[0].skin!;
    const b = again.document.meshes[0].primitives[0].skin!;
    expect(b.influences).toBe(8);
    expect([...b.joints]).toEqual([...a.joints]);
    expect([...b.weights]).toEqual([...a.weights]);
  });

  it('the same file set to 4 exports 4, the largest kept', async () => {
    const { document, source } = await importGltf(readFileSync(BLENDER_EIGHT));
    const { glb, warnings } = await exported(edits.setInfluenceLimit(document, 4), source);
    expect(warnings.join('\n')).toMatch(/limited to 4/);
    expect(Object.keys(jsonOf(glb).meshes[0].primitives[0].attributes)).not.toContain('JOINTS_1');
  });

  it('a 4-influence character set to 8 binds with 8 and exports JOINTS_1/WEIGHTS_1', async () => {
    const { document, source } = await importGltf(readFileSync(sampleFile('CesiumMan').path));
    expect(edits.influenceLimitOf(document)).toBe(4);
    const eight = edits.setInfluenceLimit(document, 8);
    const target = edits.bindTarget(eight, 0, 'reweight');
    expect(target.influences).toBe(8);
    const bound = edits.applyBind(eight, target, edits.bindWeights(target, 'automatic'));
    expect(bound.meshes[0].primitives[0].skin!.influences).toBe(8);
    const { glb } = await exported(bound, source);
    expect(Object.keys(jsonOf(glb).meshes[0].primitives[0].attributes)).toContain('JOINTS_1');
    expect(edits.influenceLimitOf((await importGltf(glb)).document)).toBe(8);
  });
});
