// InterpolationTest's nine clips (STEP, LINEAR, CUBICSPLINE × translation, rotation, scale) sampled at many
// times: the node transforms we compute match three.js's AnimationMixer.
import { describe, expect, it } from 'vitest';
import { AnimationMixer, LoopOnce, type Object3D } from 'three';
import { RigRuntime } from '@bonework/skeleton';
import { importGltfFile } from '../src/node';
import { sampleFile } from './support/assets';
import { loadThree } from './support/three-oracle';

const file = sampleFile('InterpolationTest');

describe('InterpolationTest', async () => {
  const { document, source } = await importGltfFile(file.path);
  const three = await loadThree(file.path);
  const byNode = new Map<number, Object3D>();
  three.gltf.scene.traverse((o) => {
    const node = three.nodeIndex(o);
    if (node !== undefined) byNode.set(node, o);
  });

  it('has the nine clips with their interpolations', () => {
    expect(document.clips.map((c) => c.name)).toEqual(three.gltf.animations.map((a) => a.name));
    expect(document.clips.length).toBe(9);
    const modes = document.clips.map((c) => `${c.tracks[0].interpolation} ${c.tracks[0].path}`);
    expect(new Set(modes).size).toBe(9);
  });

  it.each(document.clips.map((clip, index) => [clip.name, index] as const))(
    '%s matches three.js at 97 times',
    (_, index) => {
      const clip = document.clips[index];
      const runtime = new RigRuntime(document);
      three.resetToRest();
      const mixer = new AnimationMixer(three.gltf.scene);
      const action = mixer.clipAction(three.gltf.animations[index]);
      action.setLoop(LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
      const targets = [...new Set(clip.tracks.map((t) => t.target))].map((name) => runtime.layout.indexOf(name));
      let worst = 0;
      let travelled = 0;
      const first = new Map<number, number[]>();
      for (let step = 0; step <= 96; step++) {
        const time = (clip.duration * step) / 96;
        mixer.setTime(time);
        runtime.evaluate(index, time);
        const pose = runtime.pose;
        for (const bone of targets) {
          const object = byNode.get(source.nodeOfBone[bone])!;
          const ours = [
            ...pose.translations.subarray(3 * bone, 3 * bone + 3),
            ...pose.scales.subarray(3 * bone, 3 * bone + 3),
          ];
          const theirs = [...object.position.toArray(), ...object.scale.toArray()];
          const q = pose.rotations.subarray(4 * bone, 4 * bone + 4);
          const t = object.quaternion.toArray();
          const sign = q[0] * t[0] + q[1] * t[1] + q[2] * t[2] + q[3] * t[3] < 0 ? -1 : 1; // q and -q are one rotation
          ours.push(...Array.from(q, (x) => sign * x));
          theirs.push(...t);
          ours.forEach((x, k) => (worst = Math.max(worst, Math.abs(x - theirs[k]))));
          if (!first.has(bone)) first.set(bone, ours);
          first.get(bone)!.forEach((x, k) => (travelled = Math.max(travelled, Math.abs(x - ours[k]))));
        }
      }
      mixer.stopAllAction();
      mixer.uncacheRoot(three.gltf.scene);
      expect(worst).toBeLessThan(1e-5);
      expect(travelled).toBeGreaterThan(0.1); // the clip animates something
    },
  );
});
