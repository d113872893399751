import { importGltfFile } from '../../node';
import { findClip, posePrimitives } from '../../pose';
import { parseArgs, UsageError, type Command } from '../args';

export const pose: Command = {
  name: 'pose',
  summary: 'world-space skinned vertex positions of a clip at a time, as JSON',
  usage: `rig pose FILE [--clip NAME|INDEX|none] [--time SECONDS]

Prints {"time", "clip", "primitives": [{"node", "primitive", "count", "positions": [x0, y0, z0, ...]}]}
with one entry per skinned mesh node of the default scene and primitive of its mesh, sorted by node then
primitive: world-space skinned positions with morph targets applied. The clip (default: the first clip;
none: the rest pose) is sampled at --time (default 0).`,
  async run(argv, output) {
    const { positional, options } = parseArgs(argv, ['clip', 'time'], []);
    if (positional.length !== 1) throw new UsageError('pose needs exactly one FILE');
    const time = Number(options.get('time') ?? '0');
    if (!Number.isFinite(time))
      throw new UsageError(`--time must be a number of seconds, not "${options.get('time')}"`);
    const clipArg = options.get('clip');
    const { document, source } = await importGltfFile(positional[0]);
    let clip: number | null | undefined;
    try {
      clip = clipArg === undefined ? undefined : clipArg === 'none' ? null : findClip(document, clipArg as string);
    } catch (error) {
      throw new UsageError((error as Error).message);
    }
    output.out(JSON.stringify(posePrimitives(document, source, { clip, time })));
    return 0;
  },
};
