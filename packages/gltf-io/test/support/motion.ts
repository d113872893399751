// Motion sources for the retarget tests: a Mixamo-named humanoid with a seeded wobble clip, as a GLB.
import { writeFileSync } from 'node:fs';
import { quat, vec3 } from 'gl-matrix';
import { createClip, type Clip, type RigDocument, type Skeleton, type Track } from '@bonework/skeleton';
import { exportGltf } from '../../src/index';
import { buildRig, CONVENTIONS, humanoidJoints } from '../../../skeleton/test/humanoidRigs';
import { random } from '../../../skeleton/test/fixtures';

/** Every bone turned by a smooth seeded wobble, the hips travelling forward. */
export function wobble(rig: Skeleton, name: string, seconds: number, fps: number, seed: number): Clip {
  const rand = random(seed);
  const frames = Math.round(seconds * fps) + 1;
  const times = Float32Array.from({ length: frames }, (_, f) => f / fps);
  const tracks: Track[] = rig.bones.map((bone) => {
    const axis = vec3.normalize(vec3.create(), [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
    const amplitude = 0.2 + 0.4 * rand();
    const values = new Float32Array(4 * frames);
    const q = quat.create();
    for (let f = 0; f < frames; f++) {
      quat.setAxisAngle(q, axis, amplitude * Math.sin(2 * times[f] + seed));
      quat.multiply(q, bone.rest.rotation, q);
      values.set(q, 4 * f);
    }
    return { target: bone.name, path: 'rotation', interpolation: 'LINEAR', times, values };
  });
  const hips = rig.bones[0];
  const values = new Float32Array(3 * frames);
  for (let f = 0; f < frames; f++) values.set([0, hips.rest.translation[1], 0.5 * times[f]], 3 * f);
  tracks.push({ target: hips.name, path: 'translation', interpolation: 'LINEAR', times, values });
  return createClip(name, tracks);
}

/** A skeleton-only document (no meshes) with the given clips. */
export function motionDocument(skeleton: Skeleton, clips: readonly Clip[]): RigDocument {
  return {
    name: 'motion',
    skeleton,
    skins: [],
    meshes: [],
    instances: [],
    materials: [],
    images: [],
    clips,
    scenes: [{ name: 'motion', roots: skeleton.bones.filter((b) => b.parent < 0).map((b) => b.name) }],
    scene: 0,
  };
}

/** Writes a GLB of a Mixamo-named humanoid with a "Wobble" clip to `path`. */
export async function writeMixamoMotion(path: string): Promise<RigDocument> {
  const skeleton = buildRig(humanoidJoints(), CONVENTIONS.mixamo, { seed: 4 });
  const doc = motionDocument(skeleton, [wobble(skeleton, 'Wobble', 1, 30, 1)]);
  const result = await exportGltf(doc, null, { format: 'glb' });
  if (result.format !== 'glb') throw new Error('expected a GLB');
  writeFileSync(path, result.glb);
  return doc;
}
