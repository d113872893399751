import { basename, extname } from 'node:path';
import { edits, type RigDocument } from '@bonework/skeleton';
import { exportGltf } from '../../export/exportGltf';
import { importGltfFile, writeExport } from '../../node';
import { parseArgs, UsageError, type Command } from '../args';

export const transferWeights: Command = {
  name: 'transfer-weights',
  summary: "bind TARGET's meshes to SOURCE's skeleton with weights copied from SOURCE's mesh",
  usage: `rig transfer-weights SOURCE TARGET OUT [--from MESH] [--replace] [--max-distance D] [--max-angle DEG]

Writes SOURCE to OUT (.glb, or .gltf with its .bin beside it) with every mesh of TARGET added where it
stands in its own file and bound to SOURCE's skeleton, its weights copied from SOURCE's bound mesh: each
vertex takes the weights of the nearest point of that mesh (interpolated across its triangle) when it is
near and faces the same way; the others get weights inpainted from the vertices around them; then the
weights are smoothed and normalized (4 influences). Both files are read in their rest pose, in world space.
  --from MESH         the SOURCE mesh to copy from (default: its bound mesh with the most vertices)
  --replace           drop SOURCE's own meshes from OUT (a new body for the same rig)
  --max-distance D    how far a vertex may be from the source and still take its weights
                      (default 5 % of the source's size; farther ones are inpainted)
  --max-angle DEG     how far its normal may turn from the source's (default 30)
A SOURCE with no bound mesh, or a TARGET with no mesh, exits 1 naming it; nothing is written.`,
  async run(argv, output) {
    const { positional, options } = parseArgs(argv, ['from', 'max-distance', 'max-angle'], ['replace']);
    if (positional.length !== 3) throw new UsageError('transfer-weights needs SOURCE, TARGET and OUT');
    const [sourcePath, targetPath, out] = positional;
    const ext = extname(out).toLowerCase();
    const format = ext === '.gltf' ? 'gltf' : ext === '.glb' ? 'glb' : null;
    if (!format) throw new UsageError(`OUT must end in .glb or .gltf: ${out}`);
    const maxDistance = positiveOption(options.get('max-distance'), 'max-distance');
    const maxAngle = positiveOption(options.get('max-angle'), 'max-angle');

    const { document, source, warnings, resources } = await importGltfFile(sourcePath);
    const from = sourceInstance(document, options.get('from') as string | undefined, basename(sourcePath));
    const target = await importGltfFile(targetPath);
    if (!target.document.instances.some((i) => (target.document.meshes[i.mesh]?.primitives.length ?? 0) > 0))
      throw new Error(`TARGET ${basename(targetPath)} has no mesh to give weights to; nothing written`);

    const t0 = performance.now();
    const added = edits.addMeshes(document, target.document);
    let doc = added.doc;
    for (const i of added.instances) doc = edits.transferWeights(doc, from, i, { maxDistance, maxAngle });
    const ms = performance.now() - t0;
    const fromName = document.meshes[document.instances[from].mesh].name;
    if (options.has('replace')) {
      const own = [...new Set(document.instances.map((i) => i.mesh))].sort((a, b) => b - a);
      for (const mesh of own) doc = edits.deleteMesh(doc, mesh);
    }
    const result = await exportGltf(doc, source, {
      format,
      maxInfluences: 4,
      basename: basename(out, extname(out)),
      lastUseOfSource: true,
    });
    for (const warning of [...warnings, ...target.warnings, ...result.warnings]) output.err(`warning: ${warning}`);
    const vertices = added.instances.reduce(
      (sum, i) => sum + added.doc.meshes[added.doc.instances[i].mesh].primitives.reduce((s, p) => s + p.vertexCount, 0),
      0,
    );
    output.out(
      `transferred weights from "${fromName}" to ${added.instances.length} mesh(es), ${vertices} vertices, in ${ms.toFixed(0)} ms`,
    );
    const written = await writeExport(result, out, { keep: [...resources, ...target.resources] });
    output.out(`wrote ${written.join(', ')}`);
    return 0;
  },
};

function positiveOption(value: string | true | undefined, name: string): number | undefined {
  if (value === undefined) return undefined;
  const x = Number(value);
  if (!(x > 0 && Number.isFinite(x)))
    throw new UsageError(`--${name} must be a positive number, not "${String(value)}"`);
  return x;
}

/** The bound instance named by --from, or the bound one with the most vertices. */
function sourceInstance(doc: RigDocument, name: string | undefined, file: string): number {
  const bound = doc.instances.flatMap((inst, i) => (inst.skin >= 0 && doc.meshes[inst.mesh] ? [i] : []));
  if (bound.length === 0) throw new Error(`SOURCE ${file} has no bound mesh to take weights from; nothing written`);
  const size = (i: number) => doc.meshes[doc.instances[i].mesh].primitives.reduce((s, p) => s + p.vertexCount, 0);
  if (name === undefined) return bound.reduce((best, i) => (size(i) > size(best) ? i : best));
  const named = bound.find((i) => doc.meshes[doc.instances[i].mesh].name === name);
  if (named === undefined)
    throw new UsageError(
      `SOURCE has no bound mesh "${name}" (it has ${bound.map((i) => `"${doc.meshes[doc.instances[i].mesh].name}"`).join(', ')})`,
    );
  return named;
}
