// The thesis's own example (chapter 5, Codeblocks 5, 9–12, Figure 17): a cylinder over two bones,
// LowerBone at the origin and UpperBone one unit above it. The root moves up and grows while the
// child turns about z by 0° → 45° → 0° at 0, 1 and 2 s; higher vertices follow the child more.
// Expected vertex positions are worked out by hand below (scalar trigonometry, no matrices), then
// compared with the whole chain: compact clip → Player → Pose.computeWorld → skin matrices → LBS.
import { describe, expect, it } from 'vitest';
import { createSkeleton } from '../src/rig/skeleton';
import { compileSkeleton } from '../src/rig/layout';
import { Pose } from '../src/pose/pose';
import { skinFromRest } from '../src/skin/skin';
import { bindSkin, computeSkinMatrices } from '../src/skin/skinMatrices';
import { skinLinear } from '../src/skin/cpuSkinning';
import { clipFromCompact } from '../src/animation/compact';
import { compileClip } from '../src/animation/binding';
import { Player } from '../src/animation/player';
import type { SkinWeights } from '../src/mesh/mesh.types';

const skeleton = createSkeleton([
  { name: 'LowerBone', parent: null },
  {
    name: 'UpperBone',
    parent: 'LowerBone',
    rest: { translation: [0, 1, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] },
  },
]);

// The animation: the thesis's sequence (0 ms: 0°, 1000 ms: 45°, 2000 ms: 0°) written per bone, in
// seconds; the root rises 2 units and doubles in size over the 2 s.
const clip = clipFromCompact('Animation', {
  UpperBone: {
    rotation: {
      z: [
        [0, 0],
        [1, 45],
        [2, 0],
      ],
    },
  },
  LowerBone: {
    translation: [
      [0, [0, 0, 0]],
      [2, [0, 2, 0]],
    ],
    scale: [
      [0, [1, 1, 1]],
      [2, [2, 2, 2]],
    ],
  },
});

// A cylinder of radius 0.5 from y = 0 to y = 2: 5 rings of 8 vertices. UpperBone's weight grows
// linearly with height (w = y / 2), LowerBone has the rest.
const RINGS = 5,
  SEGMENTS = 8,
  RADIUS = 0.5;
const positions = new Float32Array(RINGS * SEGMENTS * 3);
const joints = new Uint16Array(RINGS * SEGMENTS * 4);
const weights = new Float32Array(RINGS * SEGMENTS * 4);
for (let r = 0; r < RINGS; r++) {
  for (let s = 0; s < SEGMENTS; s++) {
    const v = r * SEGMENTS + s;
    const a = (2 * Math.PI * s) / SEGMENTS;
    const y = (2 * r) / (RINGS - 1);
    positions.set([RADIUS * Math.cos(a), y, RADIUS * Math.sin(a)], 3 * v);
    joints.set([0, 1, 0, 0], 4 * v); // skin joint 0 = LowerBone, 1 = UpperBone
    weights.set([1 - y / 2, y / 2, 0, 0], 4 * v);
  }
}
const skinWeights: SkinWeights = { influences: 4, joints, weights };

/**
 * By hand, for a vertex p = (x, y, z) with child weight w at time t ≤ 1:
 *   LowerBone: h = t (height), s = 1 + t/2 (scale); UpperBone turns by θ = 45°·t.
 *   Skin matrix of LowerBone (rest world = identity): M_L·p = (s·x, h + s·y, s·z).
 *   Skin matrix of UpperBone: L · T(0,1,0) · Rz(θ) · T(0,−1,0), so in the child's frame the vertex
 *   is (x, y − 1, z); turned: (x cosθ − (y−1) sinθ, x sinθ + (y−1) cosθ, z); lifted by 1, then L:
 *   M_U·p = (s·(x cosθ − (y−1) sinθ), h + s·(1 + x sinθ + (y−1) cosθ), s·z).
 *   p' = (1 − w)·M_L·p + w·M_U·p.
 */
function expectedVertex(x: number, y: number, z: number, w: number, t: number): [number, number, number] {
  const h = t,
    s = 1 + t / 2,
    theta = (Math.PI / 4) * t;
  const c = Math.cos(theta),
    sn = Math.sin(theta);
  const lower = [s * x, h + s * y, s * z];
  const upper = [s * (x * c - (y - 1) * sn), h + s * (1 + x * sn + (y - 1) * c), s * z];
  return [0, 1, 2].map((i) => (1 - w) * lower[i] + w * upper[i]) as [number, number, number];
}

describe('the thesis example: a bending, rising, growing cylinder', () => {
  const layout = compileSkeleton(skeleton);
  const binding = bindSkin(skinFromRest(skeleton, 'CylinderSkin', ['LowerBone', 'UpperBone']), layout);
  const pose = new Pose(layout);
  const skinMatrices = new Float32Array(16 * 2);
  const out = new Float32Array(positions.length);

  /** A player on the pose, played for the given update steps (seconds), looping. */
  function played(...steps: number[]): Player {
    const player = new Player(pose, compileClip(clip, layout)).play();
    for (const dt of steps) player.update(dt);
    return player;
  }

  function skinAt(): Float32Array {
    pose.computeWorld();
    computeSkinMatrices(pose, binding, -1, skinMatrices);
    skinLinear(positions, null, skinWeights, skinMatrices, out, null);
    return out;
  }

  function expectAllVertices(t: number): void {
    for (let v = 0; v < RINGS * SEGMENTS; v++) {
      const [x, y, z] = positions.subarray(3 * v, 3 * v + 3);
      const expected = expectedVertex(x, y, z, weights[4 * v + 1], t);
      for (let i = 0; i < 3; i++) expect(out[3 * v + i]).toBeCloseTo(expected[i], 5);
    }
  }

  it('at 0 s it is the rest cylinder', () => {
    played();
    skinAt();
    for (let i = 0; i < positions.length; i++) expect(out[i]).toBeCloseTo(positions[i], 6);
  });

  it('at 0.5 s: risen by 0.5, scaled by 1.25, bent by 22.5°', () => {
    expect(played(0.25, 0.25).time).toBe(0.5);
    skinAt();
    expectAllVertices(0.5);
    // Top vertex (0.5, 2, 0), all UpperBone: (1.25·(0.5 cos22.5° − sin22.5°), 0.5 + 1.25·(1 + 0.5 sin22.5° + cos22.5°), 0)
    // = (1.25·(0.46194 − 0.38268), 0.5 + 1.25·(1 + 0.19134 + 0.92388)) = (0.09907, 3.14403)
    expect(out[3 * 4 * SEGMENTS]).toBeCloseTo(0.09907, 4);
    expect(out[3 * 4 * SEGMENTS + 1]).toBeCloseTo(3.14403, 4);
  });

  it('at 1 s: risen by 1, scaled by 1.5, bent by 45°, the middle ring shrinks (collapsing elbow)', () => {
    played(0.5, 0.5);
    skinAt();
    expectAllVertices(1);
    // Top vertex (0.5, 2, 0): x' = 1.5·(0.5·cos45° − sin45°) = −0.53033, y' = 1 + 1.5·(1 + 1.5·sin45°) = 4.09099
    expect(out[3 * 4 * SEGMENTS]).toBeCloseTo(-0.53033, 4);
    expect(out[3 * 4 * SEGMENTS + 1]).toBeCloseTo(4.09099, 4);
    expect(out[3 * 4 * SEGMENTS + 2]).toBeCloseTo(0, 6);
    // Middle ring (y = 1, w = 1/2), vertex (0.5, 1, 0): x' = 1.5·0.5·(1 + cos45°)/2 = 0.64017, short of
    // the 0.75 a rigid ring would keep; y' = 1 + 1.5·(1 + ½·0.5·sin45°) = 2.76517
    const middle = 3 * 2 * SEGMENTS;
    expect(out[middle]).toBeCloseTo(0.64017, 4);
    expect(out[middle + 1]).toBeCloseTo(2.76517, 4);
  });

  it('at 2 s the child is straight again, the cylinder risen by 2 and doubled', () => {
    const player = played(1, 1);
    expect(player.time).toBe(0); // the loop wrapped: 2 s is 0 s of the next round
    player.mode = 'clamp';
    player.setTime(2);
    skinAt();
    for (let v = 0; v < RINGS * SEGMENTS; v++) {
      expect(out[3 * v]).toBeCloseTo(2 * positions[3 * v], 5);
      expect(out[3 * v + 1]).toBeCloseTo(2 + 2 * positions[3 * v + 1], 5);
      expect(out[3 * v + 2]).toBeCloseTo(2 * positions[3 * v + 2], 5);
    }
  });
});
