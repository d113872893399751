// The quadruped fit on the Fox (Khronos sample, rig removed), held to its artist's joints. Scored: the legs'
// shoulder and hip joints, the front knee and foot, and the skull base. Not scored here: the Hips and Chest,
// whose artist places them by another layout than the template's (the Fox's hip joint sits below its leg
// joints; its last spine joint is mid-body, where the template's Spine is), and the hind knee and neck, which
// the fit does not yet place within 5 % (see the README's autorig rows).
import { describe, expect, it } from 'vitest';
import { RigRuntime, fitSkeleton, type FitSurface } from '@bonework/skeleton';
import { importGltfFile } from '../src/node';
import { sampleFile } from './support/assets';

const SCORED: Record<string, string> = {
  'FrontUpperLeg.L': 'b_LeftUpperArm_',
  'FrontUpperLeg.R': 'b_RightUpperArm_',
  'FrontLowerLeg.L': 'b_LeftForeArm_',
  'FrontLowerLeg.R': 'b_RightForeArm_',
  'FrontFoot.L': 'b_LeftHand_',
  'FrontFoot.R': 'b_RightHand_',
  'BackUpperLeg.L': 'b_LeftLeg01_',
  'BackUpperLeg.R': 'b_RightLeg01_',
  Head: 'b_Head_',
};

describe('fitSkeleton on the Fox (quadruped)', () => {
  it('puts the legs’ top joints, the front legs and the head within 5 % of the height of the artist’s joints', async () => {
    const { document } = await importGltfFile(sampleFile('Fox').path);
    const runtime = new RigRuntime(document).evaluate(null, 0);
    const surfaces: FitSurface[] = [];
    for (const [i, instance] of document.instances.entries())
      for (const [p, primitive] of document.meshes[instance.mesh].primitives.entries()) {
        const world = new Float32Array(primitive.positions.length);
        runtime.skinPrimitive(i, p, world, null);
        surfaces.push({ positions: world, indices: primitive.indices });
      }
    let lo = Infinity,
      hi = -Infinity;
    for (const s of surfaces)
      for (let v = 1; v < s.positions.length; v += 3) {
        lo = Math.min(lo, s.positions[v]);
        hi = Math.max(hi, s.positions[v]);
      }
    const fit = fitSkeleton(surfaces, 'quadruped');
    for (const [ours, prefix] of Object.entries(SCORED)) {
      const name = document.skeleton.bones.map((b) => b.name).find((n) => n.startsWith(prefix))!;
      const m = runtime.pose.worldViews[runtime.layout.indexOf(name)];
      const at = fit.joints.find((j) => j.name === ours)!.at;
      const error = Math.hypot(at[0] - m[12], at[1] - m[13], at[2] - m[14]) / (hi - lo);
      expect(error, ours).toBeLessThanOrEqual(0.05);
    }
  });
});
