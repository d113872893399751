// The BVH file checked before three.js's BVHLoader reads it: the loader logs instead of throwing, loops as
// many times as a file's counts say and recurses over its depth, so nothing reaches it that is not a
// well-formed hierarchy with sane counts and finite numbers. One pass over the lines, no recursion.

export type BvhErrorCode = 'bad-structure' | 'bad-number' | 'bad-channels' | 'too-large' | 'truncated';

/** A BVH file that cannot be read; `part` names where (HIERARCHY joint "Hips", MOTION frame 12 …). */
export class BvhError extends Error {
  override readonly name = 'BvhError';
  constructor(
    readonly code: BvhErrorCode,
    readonly part: string,
    message: string,
  ) {
    super(`BVH ${part}: ${message}`);
  }
}

export const BVH_CHANNELS = ['Xposition', 'Yposition', 'Zposition', 'Xrotation', 'Yrotation', 'Zrotation'] as const;
export type BvhChannel = (typeof BVH_CHANNELS)[number];

export interface BvhJoint {
  /** The file's name; an end site has none (null). */
  readonly name: string | null;
  readonly parent: number;
  readonly offset: readonly [number, number, number];
  readonly channels: readonly BvhChannel[];
}

export interface BvhLayout {
  /** Every joint and end site, parents first (the file's order). */
  readonly joints: readonly BvhJoint[];
  readonly frames: number;
  readonly frameTime: number;
}

const MAX_JOINTS = 10_000;
const MAX_DEPTH = 1_000;
const MAX_VALUES = 100_000_000;
/** Beyond this a value is no place or angle (and would not survive as a 32-bit float in glTF). */
const MAX_MAGNITUDE = 1e7;
const sane = (v: number) => Number.isFinite(v) && Math.abs(v) <= MAX_MAGNITUDE;

const isAlone = (words: readonly string[], word: string) => words.length === 1 && words[0] === word;

/** Checks the whole file; returns its hierarchy and counts, or throws a BvhError naming the part. */
export function checkBvh(text: string): BvhLayout {
  const lines = text.split(/\r\n|\r|\n/);
  let at = 0;
  /** The next non-empty line as words, with its line number; null at the end of the file. */
  const next = (): { words: string[]; line: number } | null => {
    while (at < lines.length) {
      const words = lines[at++].trim().split(/\s+/);
      if (words[0] !== '') return { words, line: at };
    }
    return null;
  };
  const expectLine = (part: string, what: string) => {
    const line = next();
    if (!line) throw new BvhError('truncated', part, `the file ends where ${what} was expected`);
    return line;
  };

  if (!isAlone(expectLine('header', '"HIERARCHY"').words, 'HIERARCHY'))
    throw new BvhError('bad-structure', 'header', 'the file does not start with HIERARCHY');
  const joints: BvhJoint[] = [];
  const open: number[] = [];
  let first = expectLine('HIERARCHY', 'ROOT');
  if (first.words[0] !== 'ROOT')
    throw new BvhError('bad-structure', `HIERARCHY line ${first.line}`, `expected ROOT, found "${first.words[0]}"`);
  // Each block: a header line (ROOT/JOINT name, End Site), "{", OFFSET, CHANNELS (not for end sites), children, "}".
  for (;;) {
    const { words, line } = first;
    const end = words[0].toUpperCase() === 'END' && words[1]?.toUpperCase() === 'SITE';
    if (!end && words[0] !== 'ROOT' && words[0] !== 'JOINT')
      throw new BvhError(
        'bad-structure',
        `HIERARCHY line ${line}`,
        `expected JOINT, End Site or "}", found "${words[0]}"`,
      );
    if (words[0] === 'ROOT' && joints.length > 0)
      throw new BvhError(
        'bad-structure',
        `HIERARCHY line ${line}`,
        'a second ROOT: only one skeleton per file is read',
      );
    const parent = open.length > 0 ? open[open.length - 1] : -1;
    if (parent >= 0 && joints[parent].name === null)
      throw new BvhError('bad-structure', `HIERARCHY line ${line}`, 'an End Site has no joints below it');
    const name = end ? null : words.slice(1).join(' ');
    if (name === '') throw new BvhError('bad-structure', `HIERARCHY line ${line}`, `${words[0]} without a name`);
    const part = name === null ? `End Site (line ${line})` : `joint "${name}"`;
    if (joints.length >= MAX_JOINTS) throw new BvhError('too-large', part, `more than ${MAX_JOINTS} joints`);
    if (open.length >= MAX_DEPTH) throw new BvhError('too-large', part, `nested deeper than ${MAX_DEPTH}`);
    // Braces stand alone on their lines, as BVH readers (three.js's among them) compare whole lines.
    if (!isAlone(expectLine(part, '"{"').words, '{'))
      throw new BvhError('bad-structure', part, 'expected "{" alone on the line after its name');
    const offsetLine = expectLine(part, 'OFFSET');
    if (offsetLine.words[0] !== 'OFFSET' || offsetLine.words.length !== 4)
      throw new BvhError('bad-structure', part, 'expected "OFFSET x y z"');
    const offset = offsetLine.words.slice(1).map(Number) as [number, number, number];
    if (!offset.every(sane))
      throw new BvhError(
        'bad-number',
        part,
        `OFFSET ${offsetLine.words.slice(1).join(' ')} is not three numbers (up to 1e7)`,
      );
    let channels: BvhChannel[] = [];
    if (!end) {
      const c = expectLine(part, 'CHANNELS').words;
      const count = Number(c[1]);
      if (c[0] !== 'CHANNELS' || !Number.isInteger(count))
        throw new BvhError('bad-channels', part, 'expected "CHANNELS count names…"');
      if (count < 0 || count > 6)
        throw new BvhError('bad-channels', part, `CHANNELS ${c[1]}: a joint has 0 to 6 channels`);
      channels = c.slice(2) as BvhChannel[];
      if (channels.length !== count)
        throw new BvhError('bad-channels', part, `CHANNELS ${count} lists ${channels.length} channel names`);
      const unknown = channels.find((ch) => !BVH_CHANNELS.includes(ch));
      if (unknown) throw new BvhError('bad-channels', part, `unknown channel "${unknown}"`);
      if (new Set(channels).size !== channels.length)
        throw new BvhError('bad-channels', part, 'a channel is listed twice');
    }
    joints.push({ name, parent, offset, channels });
    open.push(joints.length - 1);
    // Close every block that ends here; stop at the next child, or at MOTION once the root is closed.
    let line2 = expectLine(part, 'a JOINT, End Site or "}"');
    while (line2.words[0] === '}') {
      if (!isAlone(line2.words, '}'))
        throw new BvhError('bad-structure', `HIERARCHY line ${line2.line}`, 'expected "}" alone on its line');
      open.pop();
      if (open.length === 0) break;
      line2 = expectLine('HIERARCHY', '"}"');
    }
    if (open.length === 0) break;
    first = line2;
  }

  const motion = expectLine('MOTION', 'MOTION');
  if (!isAlone(motion.words, 'MOTION'))
    throw new BvhError('bad-structure', `line ${motion.line}`, `expected MOTION, found "${motion.words[0]}"`);
  const framesLine = expectLine('MOTION', '"Frames: N"').words;
  const frames = Number(framesLine[1]);
  if (framesLine[0] !== 'Frames:' || framesLine.length !== 2 || !Number.isInteger(frames) || frames < 1)
    throw new BvhError('bad-number', 'MOTION Frames', `"${framesLine.join(' ')}" is not "Frames: N" with N ≥ 1`);
  const timeLine = expectLine('MOTION', '"Frame Time: seconds"').words;
  const frameTime = Number(timeLine[2]);
  if (timeLine[0] !== 'Frame' || timeLine[1] !== 'Time:' || !(frameTime > 0 && frameTime <= 1))
    throw new BvhError(
      'bad-number',
      'MOTION Frame Time',
      `"${timeLine.join(' ')}" is not "Frame Time: seconds" (0 to 1 s)`,
    );
  const perFrame = joints.reduce((n, j) => n + j.channels.length, 0);
  if (perFrame === 0) throw new BvhError('bad-channels', 'HIERARCHY', 'no joint has a channel: nothing moves');
  if (perFrame * frames > MAX_VALUES)
    throw new BvhError(
      'too-large',
      'MOTION Frames',
      `${frames} frames of ${perFrame} channels is more than ${MAX_VALUES} values`,
    );
  for (let f = 0; f < frames; f++) {
    const line = next();
    if (!line) throw new BvhError('truncated', `MOTION frame ${f}`, `the file ends after ${f} of ${frames} frames`);
    if (line.words.length !== perFrame)
      throw new BvhError(
        'bad-number',
        `MOTION frame ${f} (line ${line.line})`,
        `${line.words.length} values, the joints have ${perFrame} channels`,
      );
    for (let k = 0; k < perFrame; k++) {
      if (!sane(Number(line.words[k])))
        throw new BvhError(
          'bad-number',
          `MOTION frame ${f} (line ${line.line})`,
          `value ${k + 1} "${line.words[k]}" is not a finite number up to 1e7`,
        );
    }
  }
  const extra = next();
  if (extra) throw new BvhError('bad-structure', `line ${extra.line}`, `more lines after the ${frames} frames`);
  return { joints, frames, frameTime };
}
