import type { RigDocument } from '@bonework/skeleton';
import { importGltfFile } from '../../node';
import { parseArgs, UsageError, type Command } from '../args';
import { formatWeights, summarizeWeights, type WeightsSummary } from './weightsInfo';

export const info: Command = {
  name: 'info',
  summary: 'scenes, nodes, skins, meshes and clips of a glTF/GLB file',
  usage: `rig info FILE [--weights] [--json]

Prints the scenes, the node count, every skin (joints, root), every mesh (vertices, influences per vertex,
morph targets) and every clip (name, duration, channels, interpolations). --json prints the same as JSON.
--weights adds the weight report: vertices that bleed into other limbs (> 0.05 from a limb that neither is
nor borders the vertex's own), over the influence limit, unnormalized, unweighted or with tiny weights, the
bones that deform nothing, and per bone its weighted vertices and its bleed.`,
  async run(argv, output) {
    const { positional, options } = parseArgs(argv, [], ['json', 'weights']);
    if (positional.length !== 1) throw new UsageError('info needs exactly one FILE');
    const { document, warnings } = await importGltfFile(positional[0]);
    const summary = summarize(document);
    const weights = options.has('weights') ? summarizeWeights(document) : undefined;
    if (options.has('json'))
      output.out(JSON.stringify({ ...summary, ...(weights ? { weights } : {}), warnings }, null, 2));
    else output.out(formatSummary(summary, warnings, weights));
    return 0;
  },
};

export interface Summary {
  readonly scenes: { name: string; roots: number; default: boolean }[];
  readonly nodes: number;
  readonly skins: { name: string; joints: number; root: string | null }[];
  readonly meshes: { name: string; primitives: number; vertices: number; influences: number; morphTargets: number }[];
  readonly clips: { name: string; duration: number; channels: number; interpolations: string[] }[];
}

export function summarize(document: RigDocument): Summary {
  return {
    scenes: document.scenes.map((scene, i) => ({
      name: scene.name,
      roots: scene.roots.length,
      default: i === document.scene,
    })),
    nodes: document.skeleton.bones.length,
    skins: document.skins.map((skin) => ({ name: skin.name, joints: skin.joints.length, root: skin.skeletonRoot })),
    meshes: document.meshes.map((mesh) => ({
      name: mesh.name,
      primitives: mesh.primitives.length,
      vertices: mesh.primitives.reduce((n, p) => n + p.vertexCount, 0),
      influences: mesh.primitives.reduce((n, p) => Math.max(n, p.skin?.influences ?? 0), 0),
      morphTargets: mesh.primitives.reduce((n, p) => Math.max(n, p.morphTargets.length), 0),
    })),
    clips: document.clips.map((clip) => ({
      name: clip.name,
      duration: clip.duration,
      channels: clip.tracks.length,
      interpolations: [...new Set(clip.tracks.map((t) => t.interpolation))].sort(),
    })),
  };
}

function formatSummary(s: Summary, warnings: readonly string[], weights?: WeightsSummary): string {
  const lines: string[] = [];
  const quote = (name: string | null) => (name === null ? '-' : JSON.stringify(name));
  lines.push(`scenes: ${s.scenes.length}`);
  s.scenes.forEach((scene, i) =>
    lines.push(`  [${i}] ${quote(scene.name)}: ${scene.roots} root node(s)${scene.default ? ' (default)' : ''}`),
  );
  lines.push(`nodes: ${s.nodes}`);
  lines.push(`skins: ${s.skins.length}`);
  s.skins.forEach((skin, i) =>
    lines.push(`  [${i}] ${quote(skin.name)}: ${skin.joints} joints, root ${quote(skin.root)}`),
  );
  lines.push(`meshes: ${s.meshes.length}`);
  s.meshes.forEach((m, i) =>
    lines.push(
      `  [${i}] ${quote(m.name)}: ${m.primitives} primitive(s), ${m.vertices} vertices, ` +
        `${m.influences} influences per vertex, ${m.morphTargets} morph target(s)`,
    ),
  );
  lines.push(`clips: ${s.clips.length}`);
  s.clips.forEach((c, i) =>
    lines.push(
      `  [${i}] ${quote(c.name)}: ${c.duration.toFixed(3)} s, ${c.channels} channel(s), ${c.interpolations.join('/') || '-'}`,
    ),
  );
  if (weights) lines.push(...formatWeights(weights));
  for (const warning of warnings) lines.push(`warning: ${warning}`);
  return lines.join('\n');
}
