// IK chains of the document: add, remove, pin, pole, IK/FK. Checked against the skeleton so that a chain in
// the document always solves: a clear EditError for bad input, never a chain that writes NaN.
import type { RigDocument } from '../document';
import type { IkChainKind, IkChainSpec, IkPin } from '../ik/ikChain.types';
import { restWorldMatrices, boneIndex } from '../rig/skeleton';
import type { Skeleton } from '../rig/skeleton.types';
import type { Vec3 } from '../rig/transform';
import { EditError } from './editError';

export interface NewIkChain {
  readonly tip: string;
  readonly length: number;
  /** Default: two-bone for a length of 2, else chain. */
  readonly kind?: IkChainKind;
  readonly pole?: Vec3 | null;
  readonly poleBone?: string | null;
  readonly poleAngle?: number;
}

const finite = (v: readonly number[]) => v.every((x) => typeof x === 'number' && Number.isFinite(x));

/** Why `spec` cannot be a chain of `skeleton` (an EditError), or null. */
export function ikChainProblem(skeleton: Skeleton, spec: IkChainSpec): EditError | null {
  const tip = boneIndex(skeleton, spec.tip);
  if (tip < 0) return new EditError('unknown-bone', `"${spec.tip}" is not a bone of the skeleton`);
  const { length } = spec;
  if (!Number.isInteger(length) || length < 1)
    return new EditError(
      'bad-ik-chain',
      `An IK chain at "${spec.tip}" needs a length of at least 1 bone, not ${length}`,
    );
  if (spec.kind === 'two-bone' && length !== 2)
    return new EditError('bad-ik-chain', `A two-bone IK chain has 2 bones, not ${length}`);
  const bones: number[] = [tip];
  for (let k = 0; k < length; k++) {
    const parent = skeleton.bones[bones[0]].parent;
    if (parent < 0)
      return new EditError(
        'chain-too-long',
        `"${spec.tip}" has ${k} bone${k === 1 ? '' : 's'} above it: an IK chain of ${length} does not fit`,
      );
    bones.unshift(parent);
  }
  // Every bone of the chain must have a length (its joint apart from the next one), or its direction is undefined.
  const world = restWorldMatrices(skeleton);
  for (let k = 0; k < length; k++) {
    const a = 16 * bones[k] + 12,
      b = 16 * bones[k + 1] + 12;
    const d = Math.hypot(world[b] - world[a], world[b + 1] - world[a + 1], world[b + 2] - world[a + 2]);
    if (!(d > 1e-9))
      return new EditError(
        'zero-length-bone',
        `"${skeleton.bones[bones[k]].name}" has no length (its joint and "${skeleton.bones[bones[k + 1]].name}"'s coincide): it cannot be part of an IK chain`,
      );
  }
  if (spec.pole && (spec.pole.length !== 3 || !finite(spec.pole)))
    return new EditError('bad-ik-chain', `The pole of the IK chain at "${spec.tip}" must be three finite numbers`);
  if (spec.poleBone !== null && boneIndex(skeleton, spec.poleBone) < 0)
    return new EditError('unknown-bone', `The pole bone "${spec.poleBone}" is not a bone of the skeleton`);
  if (!Number.isFinite(spec.poleAngle))
    return new EditError('bad-ik-chain', `The pole angle of the IK chain at "${spec.tip}" must be a finite number`);
  if (spec.pin && (!finite(spec.pin.position) || !finite(spec.pin.rotation)))
    return new EditError('bad-ik-chain', `The pin of the IK chain at "${spec.tip}" must be finite numbers`);
  return null;
}

const chainsOf = (doc: RigDocument) => doc.ikChains ?? [];

function withChains(doc: RigDocument, ikChains: readonly IkChainSpec[]): RigDocument {
  return { ...doc, ikChains };
}

/** Adds a chain (replacing the one at the same tip). Throws EditError when it does not fit the skeleton. */
export function addIkChain(doc: RigDocument, chain: NewIkChain): RigDocument {
  const spec: IkChainSpec = {
    tip: chain.tip,
    length: chain.length,
    kind: chain.kind ?? (chain.length === 2 ? 'two-bone' : 'chain'),
    pole: chain.pole ?? null,
    poleBone: chain.poleBone ?? null,
    poleAngle: chain.poleAngle ?? 0,
    ik: true,
    pin: null,
  };
  const problem = ikChainProblem(doc.skeleton, spec);
  if (problem) throw problem;
  return withChains(doc, [...chainsOf(doc).filter((c) => c.tip !== spec.tip), spec]);
}

function changeChain(doc: RigDocument, tip: string, change: (c: IkChainSpec) => IkChainSpec): RigDocument {
  const chains = chainsOf(doc);
  const i = chains.findIndex((c) => c.tip === tip);
  if (i < 0) throw new EditError('unknown-ik-chain', `"${tip}" is not the tip of an IK chain`);
  const next = change(chains[i]);
  const problem = ikChainProblem(doc.skeleton, next);
  if (problem) throw problem;
  return withChains(
    doc,
    chains.map((c, k) => (k === i ? next : c)),
  );
}

export function removeIkChain(doc: RigDocument, tip: string): RigDocument {
  if (!chainsOf(doc).some((c) => c.tip === tip))
    throw new EditError('unknown-ik-chain', `"${tip}" is not the tip of an IK chain`);
  return withChains(
    doc,
    chainsOf(doc).filter((c) => c.tip !== tip),
  );
}

/** Pins the chain's tip at `pin` (world), or with null frees it. */
export const setIkPin = (doc: RigDocument, tip: string, pin: IkPin | null): RigDocument =>
  changeChain(doc, tip, (c) => ({ ...c, pin }));

/** The pole, in the frame of the chain's first bone's parent (see IkChainSpec.pole). */
export const setIkPole = (doc: RigDocument, tip: string, pole: Vec3 | null): RigDocument =>
  changeChain(doc, tip, (c) => ({ ...c, pole }));

/** IK (true) or FK (false) posing of the chain. */
export const setIkMode = (doc: RigDocument, tip: string, ik: boolean): RigDocument =>
  changeChain(doc, tip, (c) => ({ ...c, ik }));

/**
 * The chains that still fit after a skeleton edit (a bone deleted, reparented): the others are dropped, so
 * that every chain in a document solves. The same document when all fit.
 */
export function pruneIkChains(doc: RigDocument): RigDocument {
  const chains = chainsOf(doc);
  const kept = chains.filter((c) => ikChainProblem(doc.skeleton, c) === null);
  return kept.length === chains.length ? doc : withChains(doc, kept);
}

/** The chains with bone `from` called `to`. */
export function renameInIkChains(chains: readonly IkChainSpec[] | undefined, from: string, to: string) {
  return renameIkChainBones(chains, (name) => (name === from ? to : name));
}

/** The chains with every bone name passed through `rename` (a rename, or the names an export writes). */
export function renameIkChainBones(chains: readonly IkChainSpec[] | undefined, rename: (name: string) => string) {
  if (!chains) return chains;
  return chains.map((c) => {
    const tip = rename(c.tip);
    const poleBone = c.poleBone && rename(c.poleBone);
    return tip === c.tip && poleBone === c.poleBone ? c : { ...c, tip, poleBone };
  });
}
