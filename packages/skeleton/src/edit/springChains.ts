// Spring chains of the document (spring/springChain.types.ts): mark, change, unmark. Checked against the
// skeleton so that a chain in the document always simulates and exports: an EditError naming the part for bad
// input, the document unchanged.
import type { RigDocument } from '../document';
import { boneIndex, restWorldMatrices } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import { SPRING_DEFAULTS, type SpringChainSpec, type SpringSettings } from '../spring/springChain.types';
import { EditError } from './editError';

const chainsOf = (doc: RigDocument) => doc.springChains ?? [];
const withChains = (doc: RigDocument, springChains: readonly SpringChainSpec[]): RigDocument => ({
  ...doc,
  springChains,
});

/** The bones from `root` down to `tip` (tip below root), or an EditError saying why there is no such chain. */
export function springChainBones(skeleton: Skeleton, root: string, tip: string): string[] {
  const r = boneIndex(skeleton, root);
  if (r < 0) throw new EditError('unknown-bone', `"${root}" is not a bone of the skeleton`);
  const t = boneIndex(skeleton, tip);
  if (t < 0) throw new EditError('unknown-bone', `"${tip}" is not a bone of the skeleton`);
  const bones: string[] = [];
  for (let b = t; b >= 0; b = skeleton.bones[b].parent) {
    bones.unshift(skeleton.bones[b].name);
    if (b === r) break;
  }
  if (bones[0] !== root)
    throw new EditError('bad-spring-chain', `"${tip}" is not below "${root}": a spring chain runs down from its root`);
  if (bones.length < 2)
    throw new EditError('bad-spring-chain', `A spring chain needs a bone below "${root}" to swing toward`);
  return bones;
}

/** The bones from `root` down through only children, to the first bone with none or several. */
export function springChainDown(skeleton: Skeleton, root: string): string[] {
  let b = boneIndex(skeleton, root);
  if (b < 0) throw new EditError('unknown-bone', `"${root}" is not a bone of the skeleton`);
  const bones = [root];
  for (;;) {
    const children = skeleton.bones.flatMap((bone, i) => (bone.parent === b ? [i] : []));
    if (children.length !== 1) break;
    b = children[0];
    bones.push(skeleton.bones[b].name);
  }
  if (bones.length < 2)
    throw new EditError('bad-spring-chain', `"${root}" has no bone below it for a spring chain to swing toward`);
  return bones;
}

function settingsProblem(s: SpringSettings, where: string): EditError | null {
  const bad = (what: string) => new EditError('bad-spring-chain', `${where}: ${what}`);
  for (const key of ['stiffness', 'gravityPower', 'hitRadius'] as const)
    if (!(Number.isFinite(s[key]) && s[key] >= 0)) return bad(`${key} must be a number ≥ 0, not ${s[key]}`);
  if (!(Number.isFinite(s.dragForce) && s.dragForce >= 0 && s.dragForce <= 1))
    return bad(`dragForce must be between 0 and 1, not ${s.dragForce}`);
  const g = s.gravityDir;
  if (g.length !== 3 || !g.every(Number.isFinite) || Math.abs(Math.hypot(...g) - 1) > 1e-4)
    return bad(`gravityDir must be a unit vector, not (${g.join(', ')})`);
  return null;
}

/** Why `spec` cannot be a spring chain of `doc` (besides the chains named in `others`), or null. */
export function springChainProblem(
  skeleton: Skeleton,
  spec: SpringChainSpec,
  others: readonly SpringChainSpec[] = [],
): EditError | null {
  const where = `spring chain "${spec.name}"`;
  if (!spec.name.trim()) return new EditError('bad-spring-chain', 'A spring chain needs a name');
  if (others.some((c) => c.name === spec.name))
    return new EditError('bad-spring-chain', `There is already a spring chain called "${spec.name}"`);
  if (spec.bones.length < 2)
    return new EditError('bad-spring-chain', `${where} needs at least 2 bones (a bone and one to swing toward)`);
  const indices = spec.bones.map((name) => boneIndex(skeleton, name));
  const missing = spec.bones.find((_, k) => indices[k] < 0);
  if (missing !== undefined)
    return new EditError('unknown-bone', `${where}: "${missing}" is not a bone of the skeleton`);
  const world = restWorldMatrices(skeleton);
  for (let k = 1; k < indices.length; k++) {
    if (skeleton.bones[indices[k]].parent !== indices[k - 1])
      return new EditError(
        'bad-spring-chain',
        `${where}: "${spec.bones[k]}" is not a child of "${spec.bones[k - 1]}"; a chain runs down one bone at a time`,
      );
    const [a, b] = [16 * indices[k - 1] + 12, 16 * indices[k] + 12];
    if (!(Math.hypot(world[b] - world[a], world[b + 1] - world[a + 1], world[b + 2] - world[a + 2]) > 1e-9))
      return new EditError(
        'zero-length-bone',
        `${where}: "${spec.bones[k - 1]}" has no length (its joint and "${spec.bones[k]}"'s coincide), so it has no direction to swing`,
      );
  }
  const taken = new Map(others.flatMap((c) => c.bones.map((b) => [b, c.name] as const)));
  const shared = spec.bones.find((b) => taken.has(b));
  if (shared !== undefined)
    return new EditError(
      'bad-spring-chain',
      `${where}: "${shared}" is already in the spring chain "${taken.get(shared)}"; a bone swings in one chain`,
    );
  return settingsProblem(spec, where);
}

export interface NewSpringChain extends Partial<SpringSettings> {
  readonly name: string;
  readonly bones: readonly string[];
}

/** Marks a chain (settings default to SPRING_DEFAULTS). Throws EditError when it does not fit. */
export function addSpringChain(doc: RigDocument, chain: NewSpringChain): RigDocument {
  const spec: SpringChainSpec = { ...SPRING_DEFAULTS, ...chain, bones: [...chain.bones] };
  const problem = springChainProblem(doc.skeleton, spec, chainsOf(doc));
  if (problem) throw problem;
  return withChains(doc, [...chainsOf(doc), spec]);
}

export function removeSpringChain(doc: RigDocument, name: string): RigDocument {
  if (!chainsOf(doc).some((c) => c.name === name))
    throw new EditError('unknown-spring-chain', `There is no spring chain called "${name}"`);
  return withChains(
    doc,
    chainsOf(doc).filter((c) => c.name !== name),
  );
}

/** Changes a chain's settings; the same checks as marking it. */
export function setSpringSettings(doc: RigDocument, name: string, settings: Partial<SpringSettings>): RigDocument {
  const chains = chainsOf(doc);
  const i = chains.findIndex((c) => c.name === name);
  if (i < 0) throw new EditError('unknown-spring-chain', `There is no spring chain called "${name}"`);
  const next = { ...chains[i], ...settings };
  const problem = springChainProblem(
    doc.skeleton,
    next,
    chains.filter((_, k) => k !== i),
  );
  if (problem) throw problem;
  return withChains(
    doc,
    chains.map((c, k) => (k === i ? next : c)),
  );
}

/** The chains that still fit after a skeleton edit (a bone deleted, reparented); the same document when all do. */
export function pruneSpringChains(doc: RigDocument): RigDocument {
  const chains = chainsOf(doc);
  const kept = chains.filter((c, i) => springChainProblem(doc.skeleton, c, chains.slice(0, i)) === null);
  return kept.length === chains.length ? doc : withChains(doc, kept);
}

/** The chains with every bone name passed through `rename` (a rename, or the names an export writes). */
export function renameSpringChainBones(
  chains: readonly SpringChainSpec[] | undefined,
  rename: (name: string) => string,
): readonly SpringChainSpec[] | undefined {
  return chains?.map((c) => (c.bones.some((b) => rename(b) !== b) ? { ...c, bones: c.bones.map(rename) } : c));
}
