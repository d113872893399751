// Spring chains as stored (autosave) or written in a glTF's extras: checked field by field (a SerializeError
// names the first field that is wrong), then against the skeleton by the same rule the edits use.
import { springChainProblem } from '../edit/springChains';
import type { Skeleton } from '../rig/skeleton.types';
import type { SpringChainSpec } from '../spring/springChain.types';
import { at, fail, member, readArray, readNumber, readNumbers, readObject, readString } from './json';

/** Spring chains of `skeleton`; the first chain that does not fit it fails with what is wrong. */
export function readSpringChains(value: unknown, path: string, skeleton: Skeleton): SpringChainSpec[] {
  const chains: SpringChainSpec[] = [];
  readArray(value, path).forEach((item, i) => {
    const p = at(path, i);
    const o = readObject(item, p);
    const get = <T>(key: string, read: (v: unknown, q: string) => T): T => read(member(o, key, p), at(p, key));
    const spec: SpringChainSpec = {
      name: get('name', readString),
      bones: get('bones', (v, q) => readArray(v, q).map((b, k) => readString(b, at(q, k)))),
      stiffness: get('stiffness', readNumber),
      gravityPower: get('gravityPower', readNumber),
      gravityDir: get('gravityDir', (v, q) => readNumbers(v, q, 3) as [number, number, number]),
      dragForce: get('dragForce', readNumber),
      hitRadius: get('hitRadius', readNumber),
    };
    const problem = springChainProblem(skeleton, spec, chains);
    if (problem) fail(p, problem.message);
    chains.push(spec);
  });
  return chains;
}

/** The chains as plain JSON (autosave, a glTF's extras). */
export function springChainsToJson(chains: readonly SpringChainSpec[]): unknown[] {
  return chains.map((c) => ({
    name: c.name,
    bones: [...c.bones],
    stiffness: c.stiffness,
    gravityPower: c.gravityPower,
    gravityDir: [...c.gravityDir],
    dragForce: c.dragForce,
    hitRadius: c.hitRadius,
  }));
}
