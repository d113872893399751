import { basename, extname } from 'node:path';
import { edits } from '@bonework/skeleton';
import { recomputeSkinWeights, type AutoWeightsMethod } from '../autoweights';
import { exportGltf } from '../export/exportGltf';
import { importGltfFile, writeExport } from '../node';
import { parseArgs, UsageError, type Command } from './args';

const METHODS: readonly AutoWeightsMethod[] = ['heat', 'nearest'];

export const autoweights: Command = {
  name: 'autoweights',
  summary: 'recompute the weights of every skinned mesh from its skeleton (bone heat)',
  usage: `rig autoweights IN OUT [--method heat|nearest] [--debug]

Recomputes JOINTS_0/WEIGHTS_0 of every skinned mesh in IN from its skin's joints at bind time alone (the
weights in IN are ignored) and writes OUT (.glb, or .gltf with its .bin beside it). Nodes, meshes,
primitives, joint order, vertex order and positions are kept; every vertex gets at most 4 influences that
sum to 1. All primitives of a mesh are bound together.
  --method heat      bone heat (Baran & Popović 2007, as Blender's automatic weights; default)
  --method nearest   every vertex to its nearest bone (fast, hard edges)
Joints that only place the rig are left without weight: a zero-length joint whose children sit on it,
and a root-chain joint outside the mesh (a root bone on the ground). Each mesh is reported on stdout.`,
  async run(argv, output) {
    const { positional, options } = parseArgs(argv, ['method'], []);
    if (positional.length !== 2) throw new UsageError('autoweights needs IN and OUT');
    const [input, out] = positional;
    const format =
      extname(out).toLowerCase() === '.gltf' ? 'gltf' : extname(out).toLowerCase() === '.glb' ? 'glb' : null;
    if (!format) throw new UsageError(`OUT must end in .glb or .gltf: ${out}`);
    const method = (options.get('method') ?? 'heat') as AutoWeightsMethod;
    if (!METHODS.includes(method)) throw new UsageError(`--method must be heat or nearest, not "${method}"`);

    const { document, source, warnings, resources } = await importGltfFile(input);
    // Documented as at most 4 influences: the bind keeps 4 even when IN carries 8.
    const bound = recomputeSkinWeights(edits.setInfluenceLimit(document, 4), { method });
    if (bound.meshes.length === 0) throw new Error(`${input} has no skinned mesh to weight`);
    const result = await exportGltf(bound.document, source, {
      format,
      maxInfluences: 4,
      basename: basename(out, extname(out)),
      lastUseOfSource: true,
    });
    for (const warning of [...warnings, ...bound.warnings, ...result.warnings]) output.err(`warning: ${warning}`);
    for (const mesh of bound.meshes) {
      const skipped = mesh.nonDeforming.length > 0 ? ` (no weight: ${mesh.nonDeforming.join(', ')})` : '';
      output.out(
        `mesh "${mesh.mesh}": ${mesh.vertices} vertices, ${mesh.deforming} of ${mesh.deforming + mesh.nonDeforming.length} ` +
          `joints${mesh.skin ? ` of skin "${mesh.skin}"` : ''} deform${skipped}; ${method}, ${mesh.ms.toFixed(0)} ms`,
      );
    }
    const written = await writeExport(result, out, { keep: resources });
    output.out(`wrote ${written.join(', ')}`);
    return 0;
  },
};
