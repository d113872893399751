import { basename, extname } from 'node:path';
import {
  findBoneMap,
  readBoneMap,
  Retargeter,
  type BoneMap,
  type BoneMapReport,
  type Clip,
  type Skeleton,
} from '@bonework/skeleton';
import { exportGltf } from '../../export/exportGltf';
import { importGltfFile, readRegularFile, writeExport } from '../../node';
import { readBvh } from '../../bvh/readBvh';
import { readFbx } from '../../fbx/readFbx';
import { parseArgs, UsageError, type Command } from '../args';

export const retarget: Command = {
  name: 'retarget',
  summary: "append SOURCE's clips, retargeted, to TARGET's rig (.glb or .gltf by OUT)",
  usage: `rig retarget SOURCE TARGET OUT [--map auto|FILE] [--clip NAME] [--in-place] [--plant-feet] [--print-map]

Writes TARGET to OUT with SOURCE's clips retargeted onto TARGET's skeleton and appended after TARGET's own
clips, named as in SOURCE. TARGET's meshes, skeleton and clips are kept as they are. SOURCE is a glTF/GLB
with clips, an FBX (a Mixamo character or animation) or a BVH motion capture file (its one clip named after the file). The bone map is found automatically (by the bones' names in the
common conventions, else by the skeleton's shape), or read from FILE: a JSON object of TARGET bone name →
SOURCE bone name (the "map" that --print-map prints is one). --clip NAME retargets that clip only;
--in-place removes the motion across the ground; --plant-feet holds the feet where the source's rest on the
ground; --print-map prints the map used, what was left unmapped and why, as JSON.`,
  async run(argv, output) {
    const { positional, options } = parseArgs(argv, ['map', 'clip'], ['in-place', 'plant-feet', 'print-map']);
    if (positional.length !== 3) throw new UsageError('retarget needs SOURCE, TARGET and OUT');
    const [sourcePath, targetPath, out] = positional;
    const format =
      extname(out).toLowerCase() === '.gltf' ? 'gltf' : extname(out).toLowerCase() === '.glb' ? 'glb' : null;
    if (!format) throw new UsageError(`OUT must end in .glb or .gltf: ${out}`);
    const mapOption = (options.get('map') ?? 'auto') as string;
    const clipName = options.get('clip') as string | undefined;

    const motion = await readMotion(sourcePath);
    const { document, source, warnings, resources } = await importGltfFile(targetPath);
    if (document.skins.length === 0)
      throw new Error(`TARGET ${basename(targetPath)} has no skeleton: no skin binds its meshes; nothing written`);
    if (motion.clips.length === 0) throw new Error(`SOURCE ${basename(sourcePath)} has no clips; nothing written`);
    const clips = clipName === undefined ? motion.clips : motion.clips.filter((c) => c.name === clipName);
    if (clips.length === 0)
      throw new UsageError(
        `SOURCE has no clip "${clipName}" (it has ${motion.clips.map((c) => `"${c.name}"`).join(', ')})`,
      );

    const report = findBoneMap(motion.skeleton, document.skeleton);
    let map: BoneMap = report.map;
    if (mapOption !== 'auto') {
      let json: unknown;
      try {
        json = JSON.parse(new TextDecoder().decode(await readRegularFile(mapOption)));
      } catch (error) {
        throw new Error(`--map ${mapOption}: ${(error as Error).message}; nothing written`, { cause: error });
      }
      map = readBoneMap(json, motion.skeleton, document.skeleton);
    }
    if (Object.keys(map).length === 0)
      throw new Error(
        `no bone of TARGET could be mapped to one of SOURCE (neither names nor shapes match; give --map FILE); nothing written`,
      );
    if (options.has('print-map')) output.out(JSON.stringify(mapReport(report, map), null, 2));

    const retargeter = new Retargeter(motion.skeleton, document.skeleton, map);
    const made = clips.map((clip) =>
      retargeter.retarget(clip, { inPlace: options.has('in-place'), plantFeet: options.has('plant-feet') }),
    );
    const result = await exportGltf({ ...document, clips: [...document.clips, ...made] }, source, {
      format,
      basename: basename(out, extname(out)),
      lastUseOfSource: true,
    });
    for (const warning of [...motion.warnings, ...warnings, ...result.warnings]) output.err(`warning: ${warning}`);
    const written = await writeExport(result, out, { keep: resources });
    output.err(`retargeted ${made.map((c) => `"${c.name}"`).join(', ')}: ${Object.keys(map).length} bones mapped`);
    output.out(`wrote ${written.join(', ')}`);
    return 0;
  },
};

interface Motion {
  readonly skeleton: Skeleton;
  readonly clips: readonly Clip[];
  readonly warnings: readonly string[];
}

/** A glTF/GLB's skeleton (every node) and clips, an FBX's, or a BVH's (its clip named after the file). */
async function readMotion(path: string): Promise<Motion> {
  const kind = extname(path).toLowerCase();
  if (kind === '.fbx' || kind === '.bvh') {
    let bytes: Uint8Array;
    try {
      bytes = await readRegularFile(path);
    } catch (error) {
      throw new Error(`cannot read ${path}: ${(error as NodeJS.ErrnoException).code ?? (error as Error).message}`, {
        cause: error,
      });
    }
    const name = basename(path, extname(path));
    if (kind === '.bvh') return readBvh(new TextDecoder().decode(bytes), name);
    const { document, warnings } = await readFbx(bytes, name);
    return { skeleton: document.skeleton, clips: document.clips, warnings };
  }
  const { document, warnings } = await importGltfFile(path);
  return { skeleton: document.skeleton, clips: document.clips, warnings };
}

function mapReport(report: BoneMapReport, map: BoneMap) {
  const given = map !== report.map;
  return {
    map,
    mapped: given ? Object.entries(map).map(([target, source]) => ({ target, source, by: 'given' })) : report.mapped,
    unmapped: given ? [] : report.unmapped,
    unused: given ? [] : report.unused,
  };
}
