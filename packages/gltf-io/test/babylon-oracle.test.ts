// Babylon.js as a second real client (issue 21 §1): every Khronos sample after `rig convert`, and Blender's
// 8-influence rig, loaded by Babylon's glTF loader in a NullEngine; for each clip at three times, Babylon's
// CPU-skinned world positions (getPositionData with the skeleton and morph targets applied, times the mesh's
// world matrix) against our runtime's, the ones `rig pose` prints, within 1e-4 of the bounding-box diagonal.
// Every mesh Babylon draws must be matched by one of ours and the other way round: nothing is skipped.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import {
  LoadAssetContainerAsync,
  Logger,
  NullEngine,
  Scene,
  Vector3,
  type AbstractMesh,
  type Node as BabylonNode,
  type TransformNode,
} from '@babylonjs/core';
import '@babylonjs/loaders/glTF/index.js';
import { runRig } from '../src/cli/rig';
import { sampleFile, sampleFiles } from './support/assets';
import { loadInBonework } from './support/scenePoses';

Logger.LogLevels = Logger.ErrorLogLevel;
const work = mkdtempSync(join(tmpdir(), 'bonework-babylon-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

const TOLERANCE = 1e-4;
const BLENDER_EIGHT = fileURLToPath(new URL('./fixtures/blender/eight-influences.glb', import.meta.url));
const files = [
  ...[...new Set(sampleFiles().map((f) => f.model))].map((model) => [model, sampleFile(model).path]),
  ['Blender eight-influences', BLENDER_EIGHT],
];

/** "/nodes/3" → 3 from the JSON pointers Babylon's loader records on what it creates. */
function pointerIndex(node: BabylonNode, pattern: RegExp): number | undefined {
  const pointers = (node as { _internalMetadata?: { gltf?: { pointers?: string[] } } })._internalMetadata?.gltf
    ?.pointers;
  for (const pointer of pointers ?? []) {
    const match = pattern.exec(pointer);
    if (match) return Number(match[1]);
  }
  return undefined;
}

/**
 * The glTF node of a Babylon mesh: itself or the first ancestor that a node became. A skinned mesh is created
 * apart from its node (placed beside the skeleton root); `skinNodes` maps it to the node's own TransformNode.
 */
function gltfNodeOf(mesh: AbstractMesh, skinNodes: ReadonlyMap<BabylonNode, BabylonNode>): number | undefined {
  for (let node: BabylonNode | null = mesh; node; node = node.parent) {
    const index = pointerIndex(skinNodes.get(node) ?? node, /^\/nodes\/(\d+)$/);
    if (index !== undefined) return index;
  }
  return undefined;
}

async function loadInBabylon(bytes: Uint8Array) {
  const scene = new Scene(new NullEngine());
  // glTF is right-handed: no handedness flip under the loader's root, so world positions compare as they are.
  scene.useRightHandedSystem = true;
  const skinNodes = new Map<BabylonNode, BabylonNode>();
  const container = await LoadAssetContainerAsync(bytes, scene, {
    pluginExtension: '.glb',
    pluginOptions: { gltf: { onSkinLoaded: (node, skinnedNode) => void skinNodes.set(skinnedNode, node) } },
  });
  container.addAllToScene();
  const nodes = [...scene.transformNodes, ...scene.meshes] as TransformNode[];
  const depth = (node: BabylonNode) => {
    let d = 0;
    for (let p = node.parent; p; p = p.parent) d++;
    return d;
  };
  nodes.sort((a, b) => depth(a) - depth(b));
  // Babylon leaves a stopped group's values where they were: every sample starts again from the file's rest.
  const rest = nodes.map((node) => ({
    node,
    position: node.position.clone(),
    rotation: node.rotationQuaternion?.clone() ?? null,
    scaling: node.scaling.clone(),
  }));
  const targets = scene.morphTargetManagers.flatMap((manager) =>
    Array.from({ length: manager.numTargets }, (_, i) => manager.getTarget(i)),
  );
  const influences = targets.map((target) => target.influence);
  const drawn = scene.meshes.filter((mesh) => mesh.getTotalVertices() > 0);
  return {
    clips: container.animationGroups,
    /** World positions of every drawn mesh at `time` of group `clip`, by glTF node and primitive. */
    pose(clip: number | null, time: number): Map<string, Float32Array> {
      for (const r of rest) {
        r.node.position.copyFrom(r.position);
        if (r.rotation) r.node.rotationQuaternion!.copyFrom(r.rotation);
        r.node.scaling.copyFrom(r.scaling);
      }
      targets.forEach((target, i) => (target.influence = influences[i]));
      for (const group of container.animationGroups) group.stop();
      if (clip !== null) {
        const group = container.animationGroups[clip];
        group.start(false);
        group.pause();
        group.goToFrame(time * 60); // the loader keys glTF seconds at 60 frames per second
      }
      for (const node of nodes) node.computeWorldMatrix(true);
      for (const skeleton of scene.skeletons) skeleton.prepare(true);
      const out = new Map<string, Float32Array>();
      for (const mesh of drawn) {
        const local = mesh.getPositionData(true, true)!;
        const world = mesh.getWorldMatrix();
        const positions = new Float32Array(local.length);
        const v = new Vector3();
        for (let i = 0; i < local.length; i += 3) {
          Vector3.TransformCoordinatesFromFloatsToRef(local[i], local[i + 1], local[i + 2], world, v);
          positions.set([v.x, v.y, v.z], i);
        }
        const primitive = pointerIndex(mesh, /^\/meshes\/\d+\/primitives\/(\d+)$/) ?? 0;
        out.set(`${gltfNodeOf(mesh, skinNodes)}/${primitive}`, positions);
      }
      return out;
    },
    dispose: () => scene.getEngine().dispose(),
  };
}

function diagonalOf(all: Iterable<Float32Array>): number {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (const positions of all) {
    for (let i = 0; i < positions.length; i++) {
      min[i % 3] = Math.min(min[i % 3], positions[i]);
      max[i % 3] = Math.max(max[i % 3], positions[i]);
    }
  }
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

describe('Babylon.js poses every export as we do', () => {
  it.each(files)('%s after rig convert', { timeout: 60_000 }, async (label, path) => {
    const out = join(work, `${label.replace(/\W+/g, '_')}.glb`);
    expect(await runRig(['convert', path, out], { out: () => {}, err: () => {} })).toBe(0);
    const bytes = new Uint8Array(readFileSync(out));
    const [babylon, ours] = await Promise.all([loadInBabylon(bytes), loadInBonework(bytes)]);
    try {
      expect(babylon.clips.map((group) => group.name)).toEqual(ours.clips.map((clip) => clip.name));
      // Each clip at three times; a file without clips at its rest pose.
      const samples = ours.clips.flatMap((clip, c) => {
        const duration = Math.max(0, ...clip.tracks.map((track) => track.times[track.times.length - 1] ?? 0));
        return [0.13, 0.5, 0.87].map((fraction) => ({ clip: c, name: clip.name, time: duration * fraction }));
      });
      if (samples.length === 0) samples.push({ clip: null as unknown as number, name: 'rest pose', time: 0 });
      for (const { clip, name, time } of samples) {
        {
          const theirs = babylon.pose(clip, time);
          const mine = ours.pose(clip, time);
          const where = `${label} "${name}" at ${time.toFixed(3)} s`;
          expect([...theirs.keys()].sort(), where).toEqual([...mine.keys()].sort());
          const limit = TOLERANCE * diagonalOf(mine.values());
          for (const [key, positions] of mine) {
            const other = theirs.get(key)!;
            expect(other.length, `${where} ${key}`).toBe(positions.length);
            let worst = 0;
            for (let i = 0; i < positions.length; i++) worst = Math.max(worst, Math.abs(other[i] - positions[i]));
            expect(worst, `${where}, node/primitive ${key}`).toBeLessThanOrEqual(limit);
          }
        }
      }
    } finally {
      babylon.dispose();
    }
  });
});
