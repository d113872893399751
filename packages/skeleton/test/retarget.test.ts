// Retargeting, measured on rigs built for it (test/humanoidRigs.ts): the automatic map in every naming
// convention and by shape alone, A-pose onto T-pose with other bone axes (same joints at every frame), and
// planted feet between different proportions.
import { describe, expect, it } from 'vitest';
import { quat, vec3 } from 'gl-matrix';
import {
  compileClip,
  compileSkeleton,
  createClip,
  createTwoBoneChain,
  findBoneMap,
  humanoidRoles,
  Pose,
  retargetClip,
  RetargetError,
  readBoneMap,
  sampleClip,
  templateSkeleton,
  type Clip,
  type Skeleton,
  type Track,
} from '../src/index';
import {
  aPose,
  buildRig,
  CONVENTIONS,
  humanoidJoints,
  nameless,
  reproportion,
  type Convention,
  type Joint,
} from './humanoidRigs';
import { random } from './fixtures';

/** Share of the role-carrying joints whose bone humanoidRoles gives the right role. */
function roleScore(joints: readonly Joint[], name: Convention): { found: number; total: number; wrong: string[] } {
  const rig = buildRig(joints, name);
  const roles = humanoidRoles(rig);
  const byBone = new Map([...roles].map(([role, r]) => [rig.bones[r.bone].name, role]));
  const wrong: string[] = [];
  let found = 0;
  const withRole = joints.filter((j) => j.role);
  for (const j of withRole) {
    if (byBone.get(name(j.id)) === j.id) found++;
    else wrong.push(`${name(j.id)}: ${byBone.get(name(j.id)) ?? 'none'} (is ${j.id})`);
  }
  return { found, total: withRole.length, wrong };
}

describe('the automatic bone map', () => {
  const joints = humanoidJoints();
  for (const [convention, name] of Object.entries(CONVENTIONS)) {
    it(`finds ≥ 95 % of the bones named by ${convention}`, () => {
      const { found, total, wrong } = roleScore(joints, name);
      expect(found / total, wrong.join('\n')).toBeGreaterThanOrEqual(0.95);
    });
  }

  it('finds ≥ 95 % of the bones by shape alone (names that say nothing, other bone axes, A-pose)', () => {
    const { found, total, wrong } = roleScore(aPose(joints, 30), nameless);
    expect(found / total, wrong.join('\n')).toBeGreaterThanOrEqual(0.95);
  });

  it("reads Bonework's humanoid template", () => {
    const roles = humanoidRoles(templateSkeleton('humanoid'));
    const named = Object.fromEntries(
      [...roles].map(([role, r]) => [role, templateSkeleton('humanoid').bones[r.bone].name]),
    );
    expect(named).toMatchObject({
      hips: 'Hips',
      spine: 'Spine',
      chest: 'Chest',
      neck: 'Neck',
      head: 'Head',
      leftShoulder: 'Shoulder.L',
      leftUpperArm: 'UpperArm.L',
      rightHand: 'Hand.R',
      leftUpperLeg: 'UpperLeg.L',
      rightLowerLeg: 'LowerLeg.R',
      leftToes: 'Toe.L',
    });
  });

  it('maps Mixamo onto Unreal bone for bone, and reports what it could not map and why', () => {
    const source = buildRig(joints, CONVENTIONS.mixamo);
    const unreal = (id: string) => (id === 'prop' ? 'sword' : CONVENTIONS.unreal(id));
    const target = buildRig([...joints, { id: 'prop', parent: 'rightHand', at: [-0.8, 1.5, 0], role: false }], unreal);
    const report = findBoneMap(source, target);
    for (const j of joints.filter((j) => j.role))
      expect(report.map[CONVENTIONS.unreal(j.id)]).toBe(CONVENTIONS.mixamo(j.id));
    const unmapped = new Map(report.unmapped.map((u) => [u.bone, u.reason]));
    expect(unmapped.get('sword')).toMatch(/neither its name nor its place/);
    expect(report.unused).toContain('mixamorig:HeadTop_End');
  });

  it('says which role the source lacks', () => {
    const source = buildRig(humanoidJoints({ fingers: false }), CONVENTIONS.mixamo);
    const target = buildRig(joints, CONVENTIONS.vrm);
    const report = findBoneMap(source, target);
    expect(report.unmapped.find((u) => u.bone === 'leftIndexProximal')?.reason).toMatch(
      /source has no leftIndexProximal/,
    );
  });

  it('reads a map file and names the bone that is wrong', () => {
    const source = buildRig(joints, CONVENTIONS.mixamo);
    const target = buildRig(joints, CONVENTIONS.vrm);
    expect(readBoneMap({ map: { hips: 'mixamorig:Hips' } }, source, target)).toEqual({ hips: 'mixamorig:Hips' });
    expect(() => readBoneMap({ hips: 'Pelvis' }, source, target)).toThrow(/source has no bone "Pelvis"/);
    expect(() => readBoneMap({ knee: 'mixamorig:Hips' }, source, target)).toThrow(/target has no bone "knee"/);
    expect(() => readBoneMap({ hips: 'mixamorig:Hips', spine: 'mixamorig:Hips' }, source, target)).toThrow(
      RetargetError,
    );
    expect(() => readBoneMap([1], source, target)).toThrow(/JSON object/);
  });
});

/** A clip turning every bone of `rig` by smooth seeded wobbles, the hips travelling. */
function wobbleClip(rig: Skeleton, seconds: number, fps: number, seed: number): Clip {
  const rand = random(seed);
  const frames = Math.round(seconds * fps) + 1;
  const times = Float32Array.from({ length: frames }, (_, f) => f / fps);
  const tracks: Track[] = [];
  for (const bone of rig.bones) {
    const axis = vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
    const amplitude = 0.2 + 0.5 * rand();
    const speed = 1 + 3 * rand();
    const phase = 6 * rand();
    const values = new Float32Array(4 * frames);
    const q = quat.create();
    for (let f = 0; f < frames; f++) {
      quat.setAxisAngle(q, axis, amplitude * Math.sin(speed * times[f] + phase));
      quat.multiply(q, bone.rest.rotation, q);
      values.set(q, 4 * f);
    }
    tracks.push({ target: bone.name, path: 'rotation', interpolation: 'LINEAR', times, values });
  }
  const hips = rig.bones[0];
  const values = new Float32Array(3 * frames);
  for (let f = 0; f < frames; f++) {
    const t = times[f];
    values.set(
      [
        hips.rest.translation[0] + 0.3 * t,
        hips.rest.translation[1] - 0.05 * Math.sin(3 * t),
        hips.rest.translation[2] + 0.1 * Math.sin(t),
      ],
      3 * f,
    );
  }
  tracks.push({ target: hips.name, path: 'translation', interpolation: 'LINEAR', times, values });
  return createClip('wobble', tracks);
}

function worldJoints(rig: Skeleton, clip: Clip, time: number): Map<string, vec3> {
  const layout = compileSkeleton(rig);
  const pose = new Pose(layout);
  sampleClip(compileClip(clip, layout), time, pose);
  pose.computeWorld();
  return new Map(
    layout.names.map((n, i) => [
      n,
      vec3.fromValues(pose.world[16 * i + 12], pose.world[16 * i + 13], pose.world[16 * i + 14]),
    ]),
  );
}

describe('retargetClip', () => {
  it('an A-pose clip on the same character re-rested in a T-pose, Mixamo names and other bone axes: the same joints at every frame within 0.1 % of the height', () => {
    const joints = humanoidJoints();
    const source = buildRig(aPose(joints), CONVENTIONS.unity, { seed: 3 });
    const target = buildRig(joints, CONVENTIONS.mixamo, { seed: 11 });
    const clip = wobbleClip(source, 2, 30, 5);
    const report = findBoneMap(source, target);
    const out = retargetClip(source, target, clip, report.map);
    expect(out.name).toBe('wobble');
    const height = 1.85;
    let worst = 0;
    for (const time of clip.tracks[0].times) {
      const s = worldJoints(source, clip, time);
      const t = worldJoints(target, out, time);
      for (const j of joints)
        worst = Math.max(worst, vec3.distance(s.get(CONVENTIONS.unity(j.id))!, t.get(CONVENTIONS.mixamo(j.id))!));
    }
    expect(worst).toBeLessThan(0.001 * height);
  });

  it('scales the hips by the legs and keeps them in place on request', () => {
    const joints = humanoidJoints({ fingers: false });
    const source = buildRig(joints, CONVENTIONS.vrm);
    const target = buildRig(reproportion(joints, 0.5, 0.5, 0.5), CONVENTIONS.mixamo);
    const clip = wobbleClip(source, 1, 30, 2);
    const map = findBoneMap(source, target).map;
    const moved = retargetClip(source, target, clip, map);
    const still = retargetClip(source, target, clip, map, { inPlace: true });
    const s = worldJoints(source, clip, 1);
    const t = worldJoints(target, moved, 1);
    expect(vec3.distance(t.get('mixamorig:Hips')!, vec3.scale(vec3.create(), s.get('hips')!, 0.5))).toBeLessThan(1e-4);
    const inPlace = worldJoints(target, still, 1).get('mixamorig:Hips')!;
    expect([inPlace[0], inPlace[2]]).toEqual([expect.closeTo(0, 5), expect.closeTo(0, 5)]);
    expect(inPlace[1]).toBeCloseTo(t.get('mixamorig:Hips')![1], 5);
  });

  it('refuses a map that moves nothing', () => {
    const source = buildRig(humanoidJoints(), CONVENTIONS.mixamo);
    expect(() => retargetClip(source, source, wobbleClip(source, 1, 10, 1), {})).toThrow(/no target bone is mapped/);
  });
});

/** A walk on `rig` made with two-bone IK: feet held on the ground in stance, known contact frames. */
function walkClip(rig: Skeleton, name: Convention, fps: number, cycles: number) {
  const layout = compileSkeleton(rig);
  const pose = new Pose(layout);
  const hips = layout.indexOf(name('hips'));
  const frames = Math.round(cycles * fps) + 1;
  const times = Float32Array.from({ length: frames }, (_, f) => f / fps);
  const legs = (['left', 'right'] as const).map((side, k) => ({
    foot: layout.indexOf(name(`${side}Foot`)),
    chain: createTwoBoneChain(layout, layout.indexOf(name(`${side}Foot`)), { bendDirection: [0, 0, 1] }),
    x: pose.world[16 * layout.indexOf(name(`${side}Foot`)) + 12],
    phase: k * 0.5,
  }));
  const speed = 0.7;
  const stance = 0.6;
  const contacts: { leg: number; frames: number[] }[] = [];
  const bones = layout.names.map((_, i) => i);
  const rotations = bones.map(() => new Float32Array(4 * frames));
  const translation = new Float32Array(3 * frames);
  for (let f = 0; f < frames; f++) {
    const t = times[f];
    pose.resetToRest();
    const h = [0, 0.9 + 0.015 * Math.cos(4 * Math.PI * t), speed * t];
    pose.translations.set(h, 3 * hips);
    pose.computeWorld();
    legs.forEach((leg, k) => {
      const cycle = t + leg.phase;
      const n = Math.floor(cycle);
      const u = cycle - n;
      // Stance: still at the place the foot landed; swing: to the next place, eased, lifted.
      const land = speed * (n - leg.phase) + speed * stance * 0.5;
      let z: number, y: number;
      if (u < stance) {
        z = land;
        y = 0.08;
        const c = contacts.find((c) => c.leg === k && c.frames[c.frames.length - 1] === f - 1 && f > 0);
        if (c) c.frames.push(f);
        else contacts.push({ leg: k, frames: [f] });
      } else {
        const s = (u - stance) / (1 - stance);
        const e = 0.5 - 0.5 * Math.cos(Math.PI * s);
        z = land + speed * e;
        y = 0.08 + 0.08 * Math.sin(Math.PI * s);
      }
      leg.chain.solve(pose, [leg.x, y, z], null);
    });
    for (const b of bones) rotations[b].set(pose.rotations.subarray(4 * b, 4 * b + 4), 4 * f);
    translation.set(h, 3 * f);
  }
  const tracks: Track[] = bones.map((b) => ({
    target: layout.names[b],
    path: 'rotation',
    interpolation: 'LINEAR',
    times,
    values: rotations[b],
  }));
  tracks.push({ target: layout.names[hips], path: 'translation', interpolation: 'LINEAR', times, values: translation });
  return { clip: createClip('walk', tracks), contacts: contacts.filter((c) => c.frames.length > 3), times };
}

describe('foot planting', () => {
  it('between different proportions, planted feet slide < 0.5 % of the leg length per contact', () => {
    const joints = humanoidJoints({ fingers: false });
    const source = buildRig(joints, CONVENTIONS.vrm);
    const targetJoints = reproportion(joints, 1.2, 1.45, 1.0);
    const target = buildRig(targetJoints, CONVENTIONS.mixamo, { seed: 7 });
    const { clip, contacts, times } = walkClip(source, CONVENTIONS.vrm, 60, 3);
    expect(contacts.length).toBeGreaterThanOrEqual(4);
    const map = findBoneMap(source, target).map;
    const at = (id: string) => targetJoints.find((j) => j.id === id)!.at;
    const legLength =
      vec3.distance(at('leftUpperLeg'), at('leftLowerLeg')) + vec3.distance(at('leftLowerLeg'), at('leftFoot'));
    const slide = (out: Clip) => {
      let worst = 0;
      for (const contact of contacts) {
        const foot = CONVENTIONS.mixamo(contact.leg === 0 ? 'leftFoot' : 'rightFoot');
        const places = contact.frames.map((f) => worldJoints(target, out, times[f]).get(foot)!);
        for (const p of places) worst = Math.max(worst, vec3.distance(p, places[0]));
      }
      return worst / legLength;
    };
    const free = slide(retargetClip(source, target, clip, map));
    const planted = slide(retargetClip(source, target, clip, map, { plantFeet: true }));
    // Without planting these proportions make the feet slide; planted, they hold.
    expect(free).toBeGreaterThan(0.005);
    expect(planted).toBeLessThan(0.005);
  });
});
