// Blender → Bonework (issue 21 §1): a rig built and exported by Blender's glTF exporter
// (scripts/blender/rig-to-bonework.py: a placed, turned and scaled armature, rolled bones along every axis,
// automatic weights, a bone-parented prop, a shape key, location / quaternion / Euler / non-uniform scale keys)
// opens in Bonework and poses as Blender showed it: Blender's own evaluated meshes at three frames, written by
// the same script run (Z-up turned to glTF's Y-up there), within 1e-3 of the diagonal. The interop bench
// (`npm run bench -- interop.blender-rig`) runs Blender again to check the committed files still match it.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { compareWithBlender, type BlenderRigReport } from './support/blenderRig';

const fixture = (name: string) => fileURLToPath(new URL(`./fixtures/blender/${name}`, import.meta.url));

describe("a rig from Blender's glTF exporter", () => {
  it('opens and poses as Blender evaluated it, at three frames within 1e-3 of the diagonal', async () => {
    const glb = new Uint8Array(readFileSync(fixture('rig-to-bonework.glb')));
    const report = JSON.parse(readFileSync(fixture('rig-to-bonework.json'), 'utf8')) as BlenderRigReport;
    expect(report.objects.map((o) => o.name).sort()).toEqual(['FinProp', 'TailTube']);
    const result = await compareWithBlender(glb, report);
    // Every vertex of ours has Blender's at its rest place, and every one of Blender's is reached.
    expect(result.paired).toBe(result.ourVertices);
    expect(result.reached).toBe(result.blenderVertices);
    result.deviations.forEach((d, k) => expect(d, `frame ${report.frames[k]}`).toBeLessThanOrEqual(1e-3));
    // One frame late, we would be told: the comparison can fail.
    result.lateDeviations.forEach((d, k) => expect(d, `frame ${report.frames[k]} + 1`).toBeGreaterThan(1e-3));
  });
});
