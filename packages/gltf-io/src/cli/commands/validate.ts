import { basename, extname } from 'node:path';
import { validateWeights, type Skeleton } from '@bonework/skeleton';
import { isGltfError } from '../../errors';
import { importGltf } from '../../import/importGltf';
import { readGltfFile, type GltfFile } from '../../node';
import { skinErrors, validateWithKhronos, type KhronosReport } from '../../validate';
import { parseArgs, UsageError, type Command } from '../args';

export const validate: Command = {
  name: 'validate',
  summary: "Bonework's checks and the Khronos glTF validator's summary",
  usage: `rig validate FILE

Runs Bonework's checks (structure, references, skins and weights, the import into the rig model) and the
Khronos glTF validator, prints a summary, and exits with 1 when either finds an error. The Khronos validator is
not run on a node hierarchy deeper than 1,000 levels (its time grows with the square of the depth); that exits 1.`,
  async run(argv, output) {
    const { positional } = parseArgs(argv, [], []);
    if (positional.length !== 1) throw new UsageError('validate needs exactly one FILE');
    const path = positional[0];
    let file: GltfFile;
    try {
      // Read once, for both checks: the Khronos validator sees only the files Bonework's rules let it read.
      file = await readGltfFile(path);
    } catch (error) {
      output.out(`bonework error: ${(error as Error).message}`);
      output.out('bonework: 1 error(s)');
      output.out('khronos: not run, the file could not be read');
      return 1;
    }
    let ownErrors = 0;
    // Why the Khronos validator is not run, when it would overflow its stack or take minutes.
    let skipKhronos = '';
    try {
      const { document, warnings } = await importGltf(file.input, { name: basename(path, extname(path)) });
      const depth = hierarchyDepth(document.skeleton);
      if (depth > KHRONOS_MAX_DEPTH)
        skipKhronos = `the node hierarchy is ${depth} levels deep; the validator's time grows with the square of the depth (49 s at 5,000) and it overflows its stack near 8,000`;
      for (const warning of warnings) output.out(`bonework warning: ${warning}`);
      for (const error of skinErrors(file.input)) {
        ownErrors++;
        output.out(`bonework error: ${error.message}`);
      }
      document.instances.forEach((instance) => {
        if (instance.skin < 0) return;
        const jointCount = document.skins[instance.skin].joints.length;
        document.meshes[instance.mesh].primitives.forEach((primitive, p) => {
          if (!primitive.skin) return;
          try {
            validateWeights(primitive.skin, jointCount);
          } catch (error) {
            ownErrors++;
            output.out(
              `bonework error: node "${instance.node}" mesh ${instance.mesh} primitive ${p}: ${(error as Error).message}`,
            );
          }
        });
      });
    } catch (error) {
      ownErrors++;
      output.out(`bonework error: ${(error as Error).message}`);
      if (isGltfError(error) && error.code === 'too-deep')
        skipKhronos = 'the file nests deeper than the validator can follow without overflowing its stack';
    }
    output.out(`bonework: ${ownErrors} error(s)`);
    if (skipKhronos) {
      output.out(`khronos: not run: ${skipKhronos}`);
      return 1;
    }
    let khronos: KhronosReport;
    try {
      khronos = await runKhronos(file, basename(path));
    } catch (error) {
      output.out(`khronos: the validator failed: ${String((error as Error)?.message ?? error).split('\n')[0]}`);
      return 1;
    }
    for (const message of khronos.messages) output.out(`khronos: ${message}`);
    output.out(
      `khronos: ${khronos.errors} error(s), ${khronos.warnings} warning(s), ${khronos.infos} info(s), ${khronos.hints} hint(s)`,
    );
    return ownErrors > 0 || khronos.errors > 0 ? 1 : 0;
  },
};

/** Deeper than this, `rig validate` does not run the Khronos validator (1.8 s at 1,000 levels, 49 s at 5,000). */
const KHRONOS_MAX_DEPTH = 1000;

/** Levels of the deepest bone (bones come parents first). */
function hierarchyDepth(skeleton: Skeleton): number {
  const depth = new Int32Array(skeleton.bones.length);
  let deepest = 0;
  skeleton.bones.forEach((bone, i) => {
    depth[i] = bone.parent < 0 ? 1 : depth[bone.parent] + 1;
    deepest = Math.max(deepest, depth[i]);
  });
  return deepest;
}

async function runKhronos({ input, bytes }: GltfFile, main: string): Promise<KhronosReport> {
  if (input instanceof Uint8Array) return validateWithKhronos(bytes);
  const files = new Map<string, Uint8Array>();
  if (input.resources && typeof input.resources !== 'function') for (const [k, v] of input.resources) files.set(k, v);
  files.set(main, bytes);
  return validateWithKhronos({ files, main });
}
