import { basename, extname } from 'node:path';
import { exportGltf } from '../../export/exportGltf';
import { importGltfFile, writeExport } from '../../node';
import { parseArgs, UsageError, type Command } from '../args';

export const convert: Command = {
  name: 'convert',
  summary: 'import into the Bonework model and export again (.glb or .gltf by OUT)',
  usage: `rig convert IN OUT [--max-influences 4|8]

Imports IN into the Bonework rig model and exports it to OUT: a .glb, or a .gltf with its .bin (and images)
beside it, named after OUT (out.bin, out_img0.png). Each mesh keeps its joint influences per vertex (4, or 8
as JOINTS_1/WEIGHTS_1); --max-influences 4 keeps the 4 largest, renormalized. What could not be kept is
printed as a warning.
Only files inside IN's folder are read (a URI out of it is refused) and none of them is overwritten.`,
  async run(argv, output) {
    const { positional, options } = parseArgs(argv, ['max-influences'], []);
    if (positional.length !== 2) throw new UsageError('convert needs IN and OUT');
    const [input, out] = positional;
    const format =
      extname(out).toLowerCase() === '.gltf' ? 'gltf' : extname(out).toLowerCase() === '.glb' ? 'glb' : null;
    if (!format) throw new UsageError(`OUT must end in .glb or .gltf: ${out}`);
    const max = options.get('max-influences');
    if (max !== undefined && max !== '4' && max !== '8') throw new UsageError('--max-influences must be 4 or 8');
    const { document, source, warnings, resources } = await importGltfFile(input);
    const result = await exportGltf(document, source, {
      format,
      maxInfluences: max === undefined ? undefined : max === '8' ? 8 : 4,
      basename: basename(out, extname(out)),
      lastUseOfSource: true,
    });
    for (const warning of [...warnings, ...result.warnings]) output.err(`warning: ${warning}`);
    const written = await writeExport(result, out, { keep: resources });
    output.out(`wrote ${written.join(', ')}`);
    return 0;
  },
};
