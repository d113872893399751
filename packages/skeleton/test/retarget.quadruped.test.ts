// The automatic bone map on a real quadruped: the Khronos Fox (its bones numbered b_…_00 … _022, fore legs named
// as arms, hind legs Leg01/Leg02/Foot01/Foot02, the hip joint below the spine's root) against the quadruped
// template. Held to a map written by hand from the Fox's bone list, read here straight from the GLB's JSON
// (no glTF reader of ours in between).
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  bodyPlan,
  compileClip,
  compileSkeleton,
  createSkeleton,
  findBoneMap,
  parseClipLibrary,
  Pose,
  Retargeter,
  sampleClip,
  readBoneName,
  templateSkeleton,
  type BoneSpec,
  type Skeleton,
} from '../src/index';
import { withoutRunningIndex } from '../src/retarget/names';

const FOX = resolve(import.meta.dirname, '../../..', '../shared/assets/gltf/Fox/glTF-Binary/Fox.glb');

/** The skin's joints as a skeleton: names, parents and rest TRS exactly as the file's nodes give them. */
function readFoxSkeleton(): Skeleton {
  const glb = readFileSync(FOX);
  const json = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString('utf8'));
  const joints: number[] = json.skins[0].joints;
  const parentOf = new Map<number, number>();
  json.nodes.forEach((node: { children?: number[] }, i: number) => node.children?.forEach((c) => parentOf.set(c, i)));
  const specs: BoneSpec[] = joints.map((i) => {
    const node = json.nodes[i];
    const parent = parentOf.get(i);
    return {
      name: node.name,
      parent: parent !== undefined && joints.includes(parent) ? json.nodes[parent].name : null,
      rest: {
        translation: node.translation ?? [0, 0, 0],
        rotation: node.rotation ?? [0, 0, 0, 1],
        scale: node.scale ?? [1, 1, 1],
      },
    };
  });
  return createSkeleton(specs);
}

/**
 * Fox bone → template bone, by reading the file: the fore legs are UpperArm → ForeArm → Hand; the hind legs
 * Leg01 (thigh) → Leg02 (shin) → Foot01 (the hock, 16 cm up) → Foot02 (the paw, on the ground). The template's
 * hind leg runs hip → knee → the joint on the ground, so its BackFoot is the paw and the hock, which the template
 * does not have, rides with the shin. Two spine bones, neck, head; three tail bones against the template's two.
 */
const EXPECTED: Record<string, string> = {
  b_Hip_01: 'Hips',
  b_Spine01_02: 'Spine',
  b_Spine02_03: 'Chest',
  b_Neck_04: 'Neck',
  b_Head_05: 'Head',
  b_RightUpperArm_06: 'FrontUpperLeg.R',
  b_RightForeArm_07: 'FrontLowerLeg.R',
  b_RightHand_08: 'FrontFoot.R',
  b_LeftUpperArm_09: 'FrontUpperLeg.L',
  b_LeftForeArm_010: 'FrontLowerLeg.L',
  b_LeftHand_011: 'FrontFoot.L',
  b_Tail01_012: 'Tail',
  b_Tail02_013: 'Tail.001',
  b_LeftLeg01_015: 'BackUpperLeg.L',
  b_LeftLeg02_016: 'BackLowerLeg.L',
  b_LeftFoot02_018: 'BackFoot.L',
  b_RightLeg01_019: 'BackUpperLeg.R',
  b_RightLeg02_020: 'BackLowerLeg.R',
  b_RightFoot02_022: 'BackFoot.R',
};

describe('the automatic bone map on the Fox', () => {
  const fox = readFoxSkeleton();
  const template = templateSkeleton('quadruped');

  it('maps every template bone that has a Fox counterpart, each to the bone the Fox names for it', () => {
    expect(bodyPlan(fox)).toBe('quadruped');
    const report = findBoneMap(template, fox);
    expect(report.map).toEqual(EXPECTED);
    const used = new Set(Object.values(report.map));
    expect(template.bones.filter((b) => used.has(b.name)).length / template.bones.length).toBeGreaterThanOrEqual(0.95);
    expect(report.unmapped.map((u) => u.bone).sort()).toEqual(
      ['_rootJoint', 'b_Root_00', 'b_Tail03_014', 'b_LeftFoot01_017', 'b_RightFoot01_021'].sort(),
    );
  });

  it('maps the Fox back onto the template the same way', () => {
    const inverse = Object.fromEntries(Object.entries(EXPECTED).map(([f, t]) => [t, f]));
    expect(findBoneMap(fox, template).map).toEqual(inverse);
  });
});

describe('the quadruped library on the Fox', () => {
  it('trots with its paws on its ground: the lowest paw within 4 % of its height of where the paws rest', () => {
    const fox = readFoxSkeleton();
    const library = parseClipLibrary(
      readFileSync(new URL('../../../public/clips/quadruped.json', import.meta.url), 'utf8'),
    );
    const trot = library.clips.find((c) => c.name === 'Trot')!;
    const map = findBoneMap(library.skeleton, fox).map;
    const clip = new Retargeter(library.skeleton, fox, map).retarget(trot);
    const layout = compileSkeleton(fox);
    const binding = compileClip(clip, layout);
    const pose = new Pose(layout);
    const paws = ['b_LeftHand_011', 'b_RightHand_08', 'b_LeftFoot02_018', 'b_RightFoot02_022'].map((p) =>
      layout.indexOf(p),
    );
    const height = (p: number) => pose.world[16 * p + 13];
    pose.resetToRest().computeWorld();
    const rest = paws.map(height);
    const standing = height(layout.indexOf('b_Head_05'));
    const lowest = paws.map(() => Infinity);
    for (let t = 0; t <= clip.duration; t += 1 / 60) {
      sampleClip(binding, t, pose.resetToRest());
      pose.computeWorld();
      const y = paws.map(height);
      y.forEach((v, k) => (lowest[k] = Math.min(lowest[k], v)));
      expect(Math.abs(Math.min(...y) - Math.min(...rest)), `t = ${t}`).toBeLessThan(0.04 * standing);
    }
    // Every paw comes down to where it rests at some time in the cycle.
    lowest.forEach((v, k) => expect(Math.abs(v - rest[k]), layout.names[paws[k]]).toBeLessThan(0.04 * standing));
  });
});

describe('names of animal rigs', () => {
  it('takes a running index off the names only where it numbers the bones, not segments', () => {
    expect(withoutRunningIndex(['b_Root_00', 'b_Hip_01', 'b_Tail01_012', '_rootJoint'])).toEqual([
      'b_Root',
      'b_Hip',
      'b_Tail01',
      '_rootJoint',
    ]);
    // A left and a right share their segment numbers: kept.
    const generic = ['arm_joint_L_1', 'arm_joint_R_1', 'Left_leg_2', 'R_leg_2'];
    expect(withoutRunningIndex(generic)).toEqual(generic);
    const rigify = ['upper_arm.L', 'upper_arm.L.001', 'upper_arm.R.001', 'spine'];
    expect(withoutRunningIndex(rigify)).toEqual(rigify);
  });

  it('reads b_-prefixed limbs, neck and head, and tail segments', () => {
    expect(readBoneName('b_LeftForeArm').role).toBe('leftLowerArm');
    expect(readBoneName('b_RightHand').role).toBe('rightHand');
    expect(readBoneName('b_Neck').role).toBe('neck');
    expect(readBoneName('b_Head').role).toBe('head');
    expect(readBoneName('b_Tail02').tail).toBe(true);
    expect(readBoneName('Tail.001').tail).toBe(true);
    expect(readBoneName('b_LeftLeg01').role).toBeNull();
  });
});
