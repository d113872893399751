// Painting a real model end to end: CesiumMan imported with gltf-io, a stroke of dabs on its surface,
// exported and imported again: the weights changed under the stroke and nowhere else, and sum to 1.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { exportGltf, importGltf } from '@bonework/gltf-io';
import type { Primitive, RigDocument } from '../src/index';
import { beginStroke, buildPaintSurface, dab, endStroke, paintableFromSkin, type Brush } from '../src/paint';

const FILE = fileURLToPath(
  new URL('../../../../shared/assets/gltf/CesiumMan/glTF-Binary/CesiumMan.glb', import.meta.url),
);

function withSkin(document: RigDocument, primitive: Primitive, skin: Primitive['skin']): RigDocument {
  return {
    ...document,
    meshes: document.meshes.map((m) => ({
      ...m,
      primitives: m.primitives.map((p) => (p === primitive ? { ...p, skin } : p)),
    })),
  };
}

describe('painting CesiumMan', () => {
  it('changes the exported weights under the stroke only, keeping every vertex summing to 1', async () => {
    const { document, source } = await importGltf(new Uint8Array(readFileSync(FILE)));
    const primitive = document.meshes[0].primitives[0];
    const skin = primitive.skin!;
    const surface = buildPaintSurface(primitive.positions, primitive.indices);
    const weights = paintableFromSkin(skin);
    const brush: Brush = { tool: 'draw', blend: 'add', weight: 1, radius: 0.05, strength: 0.4, falloff: 'smooth' };
    const joint = 5;
    const stroke = beginStroke(weights, { joint }, skin);
    const centres: number[][] = [];
    for (let k = 0; k < 20; k++) {
      const v = 1000 + 7 * k;
      const c = Array.from(primitive.positions.subarray(3 * v, 3 * v + 3));
      centres.push(c);
      dab(stroke, surface, brush, c);
    }
    const { before, after } = endStroke(stroke);
    const back = (await importGltf(await exportGltfGlb(withSkin(document, primitive, after), source))).document;
    const exported = back.meshes[0].primitives[0].skin!;
    const inf = exported.influences;
    expect(exported.weights.length).toBe(primitive.vertexCount * inf);
    let changed = 0;
    for (let v = 0; v < primitive.vertexCount; v++) {
      const p = primitive.positions.subarray(3 * v, 3 * v + 3);
      const under = centres.some((c) => Math.hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]) < brush.radius);
      let same = true;
      let sum = 0;
      for (let k = 0; k < inf; k++) {
        sum += exported.weights[v * inf + k];
        // Compared per joint against the skin before the stroke (slot order is not part of the contract).
        const j = exported.joints[v * inf + k];
        const w = exported.weights[v * inf + k];
        let wb = 0;
        for (let s = 0; s < before.influences; s++)
          if (before.joints[v * before.influences + s] === j) wb += before.weights[v * before.influences + s];
        if (w > 0 && Math.abs(w - wb) > 1e-6) same = false;
      }
      expect(Math.abs(sum - 1)).toBeLessThan(1e-5);
      if (!same) {
        changed++;
        expect(under).toBe(true);
      }
    }
    expect(changed).toBeGreaterThan(20);
  });
});

async function exportGltfGlb(document: RigDocument, source: Parameters<typeof exportGltf>[1]): Promise<Uint8Array> {
  const result = await exportGltf(document, source, { format: 'glb' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  return result.glb;
}
