// IK chains as stored (autosave) or written in a glTF's extras: checked field by field, with a SerializeError
// naming the first one that is wrong (`rig.ikChains[0].length: expected an integer in 1..…`).
import type { IkChainSpec } from '../ik/ikChain.types';
import {
  at,
  fail,
  member,
  readArray,
  readInteger,
  readNumber,
  readNumbers,
  readObject,
  readOneOf,
  readString,
} from './json';

const KINDS = ['two-bone', 'chain'] as const;

function readBoolean(value: unknown, path: string): boolean {
  if (typeof value !== 'boolean') fail(path, `expected true or false, got ${typeof value}`);
  return value;
}

/** IK chains whose bones are among `bones` (the skeleton's names). */
export function readIkChains(value: unknown, path: string, bones: ReadonlySet<string>): IkChainSpec[] {
  const bone = (v: unknown, p: string) => {
    const name = readString(v, p);
    if (!bones.has(name)) fail(p, `"${name}" is not a bone of the skeleton`);
    return name;
  };
  const tips = new Set<string>();
  return readArray(value, path).map((item, i): IkChainSpec => {
    const p = at(path, i);
    const c = readObject(item, p);
    const get = <T>(key: string, read: (v: unknown, q: string) => T): T => read(member(c, key, p), at(p, key));
    const tip = get('tip', bone);
    if (tips.has(tip)) fail(at(p, 'tip'), `"${tip}" is the tip of an earlier chain`);
    tips.add(tip);
    const pin = get('pin', (v, q) => {
      if (v === null) return null;
      const o = readObject(v, q);
      return {
        position: readNumbers(member(o, 'position', q), at(q, 'position'), 3) as [number, number, number],
        rotation: readNumbers(member(o, 'rotation', q), at(q, 'rotation'), 4) as [number, number, number, number],
      };
    });
    return {
      tip,
      length: get('length', (v, q) => readInteger(v, q, 1, bones.size)),
      kind: get('kind', (v, q) => readOneOf(v, q, KINDS)),
      pole: get('pole', (v, q) => (v === null ? null : (readNumbers(v, q, 3) as [number, number, number]))),
      poleBone: get('poleBone', (v, q) => (v === null ? null : bone(v, q))),
      poleAngle: get('poleAngle', readNumber),
      ik: get('ik', readBoolean),
      pin,
    };
  });
}

/** The chains as plain JSON (for a glTF's extras). */
export function ikChainsToJson(chains: readonly IkChainSpec[]): unknown[] {
  return chains.map((c) => ({
    tip: c.tip,
    length: c.length,
    kind: c.kind,
    pole: c.pole ? [...c.pole] : null,
    poleBone: c.poleBone,
    poleAngle: c.poleAngle,
    ik: c.ik,
    pin: c.pin ? { position: [...c.pin.position], rotation: [...c.pin.rotation] } : null,
  }));
}
