// IK chains in the exported glTF's extras: Bonework reopens them; the file stays valid; files without them,
// or with chains that no longer fit, open with none (and a warning).
import { describe, expect, it } from 'vitest';
import { edits, emptyRigDocument, type RigDocument, type Transform } from '@bonework/skeleton';
import { exportGltf, importGltf, validateWithKhronos } from '../src/index';

function figure(): RigDocument {
  const empty: RigDocument = emptyRigDocument('Figure');
  let doc = edits.applyTemplate(empty, 'humanoid', { min: [-1, 0, -1], max: [1, 1.8, 1] });
  doc = edits.setIkPin(doc, 'Foot.L', { position: [0.1, 0.07, 0.02], rotation: [0, 0, 0, 1] });
  return edits.setIkMode(doc, 'Hand.R', false);
}

const glbJson = (glb: Uint8Array) => {
  const length = new DataView(glb.buffer, glb.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + length)));
};

describe('IK chains in glTF extras', () => {
  it('round-trip through GLB and .gltf, and the file stays valid', async () => {
    const doc = figure();
    const glb = await exportGltf(doc, null, { format: 'glb' });
    if (glb.format !== 'glb') throw new Error('glb expected');
    expect(glbJson(glb.glb).extras.bonework.ikChains).toHaveLength(5);
    const back = await importGltf(glb.glb);
    expect(back.document.ikChains).toEqual(doc.ikChains);
    expect(back.warnings).toEqual([]);
    const report = await validateWithKhronos(glb.glb);
    expect(report.errors).toBe(0);

    // Export again from the imported source (write-back path), after removing a chain.
    const fewer = edits.removeIkChain(back.document, 'Hand.R');
    const again = await exportGltf(fewer, back.source, { format: 'gltf' });
    if (again.format !== 'gltf') throw new Error('gltf expected');
    const json = JSON.parse(new TextDecoder().decode(again.files.get('model.gltf')));
    expect(json.extras.bonework.ikChains.map((c: { tip: string }) => c.tip)).not.toContain('Hand.R');
    const reread = await importGltf({ json, resources: again.files });
    expect(reread.document.ikChains).toEqual(fewer.ikChains);
  });

  it('writes no extras for a document without chains, and reads a file without them as none', async () => {
    const { ikChains: _, ...plain } = figure();
    const glb = await exportGltf(plain, null, { format: 'glb' });
    if (glb.format !== 'glb') throw new Error('glb expected');
    expect(glbJson(glb.glb).extras).toBeUndefined();
    expect((await importGltf(glb.glb)).document.ikChains).toBeUndefined();
  });

  it('leaves out, with a warning, chains that do not fit the file’s skeleton or cannot be read', async () => {
    const doc = figure();
    const glb = await exportGltf(doc, null, { format: 'gltf' });
    if (glb.format !== 'gltf') throw new Error('gltf expected');
    const json = JSON.parse(new TextDecoder().decode(glb.files.get('model.gltf')));
    Object.assign(json.extras.bonework.ikChains[0], { length: 10, kind: 'chain' });
    const read = await importGltf({ json, resources: glb.files });
    expect(read.document.ikChains).toHaveLength(4);
    expect(read.warnings.join('\n')).toMatch(/IK chain at "Hand.L" left out: .*does not fit/);
    json.extras.bonework.ikChains = 'nonsense';
    const broken = await importGltf({ json, resources: glb.files });
    expect(broken.document.ikChains).toBeUndefined();
    expect(broken.warnings.join('\n')).toMatch(/IK chains cannot be read/);
  });

  it('name their bones as a preset writes the nodes (Unity names), so they reopen; saved poses too', async () => {
    const pose: Transform = { translation: [0, 0, 0], rotation: [0, 0, 0.3826834, 0.9238795], scale: [1, 1, 1] };
    const doc: RigDocument = { ...figure(), poseLibrary: [{ name: 'Wave', bones: { 'Hand.L': pose } }] };
    const result = await exportGltf(doc, null, { format: 'glb', preset: 'unity', presetOptions: { naming: 'unity' } });
    if (result.format !== 'glb') throw new Error('glb expected');
    const json = glbJson(result.glb);
    const nodeNames = new Set((json.nodes as { name: string }[]).map((n) => n.name));
    const back = await importGltf(result.glb);
    expect(back.warnings.filter((w) => /IK|pose/i.test(w))).toEqual([]);
    expect(back.document.ikChains).toHaveLength(doc.ikChains!.length);
    for (const chain of back.document.ikChains!) expect(nodeNames.has(chain.tip)).toBe(true);
    expect(back.document.ikChains!.map((c) => c.tip)).not.toContain('Hand.L'); // renamed, as the node
    const [saved] = back.document.poseLibrary!;
    expect(Object.keys(saved.bones).every((bone) => nodeNames.has(bone))).toBe(true);
    expect(Object.keys(saved.bones)).not.toContain('Hand.L');
  });
});
