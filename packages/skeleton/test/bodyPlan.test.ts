// bodyPlan: two legs or four, from the skeleton alone (which starter library the editor offers). Held to rigs
// whose answer is known by construction: the templates, a humanoid with its arms hanging at its sides and foot
// IK controls on the ground, the quadruped with names that say nothing, and a Fox-like quadruped (Khronos
// Fox's joints, in cm) whose fore legs hang from the spine well forward of where shoulders would be.
import { describe, expect, it } from 'vitest';
import { bodyPlan, createSkeleton, templateSkeleton, type BoneSpec, type Skeleton } from '../src/index';

type V = [number, number, number];

/** A skeleton from world joint positions (rest rotations identity). */
function fromJoints(joints: readonly [string, string | null, V][]): Skeleton {
  const at = new Map(joints.map(([name, , p]) => [name, p]));
  const specs: BoneSpec[] = joints.map(([name, parent, p]) => {
    const q = parent ? at.get(parent)! : ([0, 0, 0] as V);
    return {
      name,
      parent,
      rest: { translation: [p[0] - q[0], p[1] - q[1], p[2] - q[2]], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
    };
  });
  return createSkeleton(specs);
}

const renamed = (skeleton: Skeleton): Skeleton => {
  const names = new Map(skeleton.bones.map((b, i) => [b.name, `joint${i}`]));
  return createSkeleton(
    skeleton.bones.map((b) => ({
      name: names.get(b.name)!,
      parent: b.parent < 0 ? null : names.get(skeleton.bones[b.parent].name)!,
      rest: b.rest,
    })),
  );
};

describe('bodyPlan', () => {
  it('reads the templates: the humanoid stands on two legs, the quadruped on four', () => {
    expect(bodyPlan(templateSkeleton('humanoid'))).toBe('humanoid');
    expect(bodyPlan(templateSkeleton('humanoid', { fingers: 5, height: 170 }))).toBe('humanoid');
    expect(bodyPlan(templateSkeleton('quadruped'))).toBe('quadruped');
    expect(bodyPlan(templateSkeleton('quadruped', { length: 3, origin: [2, 1, -4] }))).toBe('quadruped');
  });

  it('reads a quadruped whose names say nothing by its shape', () => {
    expect(bodyPlan(renamed(templateSkeleton('quadruped')))).toBe('quadruped');
    expect(bodyPlan(renamed(templateSkeleton('humanoid')))).toBe('humanoid');
  });

  it('keeps a humanoid with its arms down and foot IK controls on the ground a humanoid', () => {
    const h = 1.8;
    const joints: [string, string | null, V][] = [
      ['root', null, [0, 0, 0]],
      ['foot_ik.L', 'root', [0.1, 0.07, 0]],
      ['heel_ik.L', 'foot_ik.L', [0.1, 0, -0.05]],
      ['foot_ik.R', 'root', [-0.1, 0.07, 0]],
      ['heel_ik.R', 'foot_ik.R', [-0.1, 0, -0.05]],
      ['Hips', 'root', [0, 0.53 * h, 0]],
      ['Spine', 'Hips', [0, 0.62 * h, 0]],
      ['Chest', 'Spine', [0, 0.72 * h, 0]],
      ['Neck', 'Chest', [0, 0.83 * h, 0]],
      ['Head', 'Neck', [0, 0.88 * h, 0]],
    ];
    for (const [s, x] of [
      ['L', 1],
      ['R', -1],
    ] as const) {
      // Arms hanging straight down at the sides: the hands at 0.42 of the height.
      joints.push(
        [`UpperArm.${s}`, 'Chest', [x * 0.11 * h, 0.8 * h, 0]],
        [`LowerArm.${s}`, `UpperArm.${s}`, [x * 0.12 * h, 0.62 * h, 0]],
        [`Hand.${s}`, `LowerArm.${s}`, [x * 0.12 * h, 0.45 * h, 0]],
        [`Finger.${s}`, `Hand.${s}`, [x * 0.12 * h, 0.4 * h, 0]],
        [`UpperLeg.${s}`, 'Hips', [x * 0.06 * h, 0.5 * h, 0]],
        [`LowerLeg.${s}`, `UpperLeg.${s}`, [x * 0.06 * h, 0.27 * h, 0]],
        [`Foot.${s}`, `LowerLeg.${s}`, [x * 0.06 * h, 0.04 * h, 0]],
        [`Toe.${s}`, `Foot.${s}`, [x * 0.06 * h, 0.01 * h, 0.08 * h]],
      );
    }
    expect(bodyPlan(fromJoints(joints))).toBe('humanoid');
  });

  it("reads a Fox-like quadruped (fore legs from the spine, forward of the role finder's arms) as four-legged", () => {
    const fox = fromJoints([
      ['b_Root_00', null, [0, 0, 0]],
      ['b_Hip_01', 'b_Root_00', [0, 42.9, -26.7]],
      ['b_Spine01_02', 'b_Hip_01', [0, 55, -22.2]],
      ['b_Spine02_03', 'b_Spine01_02', [0, 53.7, -0.6]],
      ['b_Neck_04', 'b_Spine02_03', [0, 53.2, 25.1]],
      ['b_Head_05', 'b_Neck_04', [0, 60.7, 36.2]],
      ['b_RightUpperArm_06', 'b_Spine02_03', [-7, 49.1, 18]],
      ['b_RightForeArm_07', 'b_RightUpperArm_06', [-7, 26, 17.2]],
      ['b_RightHand_08', 'b_RightForeArm_07', [-7, 6.7, 17.8]],
      ['b_LeftUpperArm_09', 'b_Spine02_03', [7, 49.1, 18]],
      ['b_LeftForeArm_010', 'b_LeftUpperArm_09', [7, 26, 17.2]],
      ['b_LeftHand_011', 'b_LeftForeArm_010', [6.9, 6.7, 17.8]],
      ['b_Tail01_012', 'b_Hip_01', [0, 52.6, -40.2]],
      ['b_Tail02_013', 'b_Tail01_012', [0, 43.5, -48.6]],
      ['b_Tail03_014', 'b_Tail02_013', [0, 28.1, -67.3]],
      ['b_LeftLeg01_015', 'b_Hip_01', [7, 49.3, -29.9]],
      ['b_LeftLeg02_016', 'b_LeftLeg01_015', [7, 30.5, -27.4]],
      ['b_LeftFoot01_017', 'b_LeftLeg02_016', [7, 15.9, -38]],
      ['b_LeftFoot02_018', 'b_LeftFoot01_017', [7, 1, -32.9]],
      ['b_RightLeg01_019', 'b_Hip_01', [-7, 49.3, -29.9]],
      ['b_RightLeg02_020', 'b_RightLeg01_019', [-7, 30.5, -27.4]],
      ['b_RightFoot01_021', 'b_RightLeg02_020', [-7, 15.9, -37.9]],
      ['b_RightFoot02_022', 'b_RightFoot01_021', [-7, 1, -32.9]],
    ]);
    expect(bodyPlan(fox)).toBe('quadruped');
  });

  it('calls a rig with no legs at all (a chain, no bones) humanoid, the default library', () => {
    expect(bodyPlan(templateSkeleton('chain'))).toBe('humanoid');
    expect(bodyPlan({ bones: [] })).toBe('humanoid');
  });
});
