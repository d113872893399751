// Bonework's IK chains in a glTF: glTF has no IK (what plays is the keyed rotations), so the chains travel in
// the root's `extras.bonework.ikChains`, by bone (node) name. Other engines ignore extras; Bonework reopens them.
// A chain that no longer fits (the file was edited elsewhere) is left out with a warning, never an error.
import { edits, ikChainsToJson, readIkChains, type IkChainSpec, type RigDocument } from '@bonework/skeleton';

type Extras = Record<string, unknown>;

/** The root extras with the document's chains written (and none left over when it has none). */
export function extrasWithIkChains(extras: Extras, doc: RigDocument): Extras {
  const { bonework, ...rest } = extras;
  const others = bonework && typeof bonework === 'object' ? { ...(bonework as Extras) } : {};
  delete others.ikChains;
  const chains = doc.ikChains ?? [];
  const next = chains.length > 0 ? { ...others, ikChains: ikChainsToJson(chains) } : others;
  return Object.keys(next).length > 0 ? { ...rest, bonework: next } : rest;
}

/** The chains a file's root extras carry for `doc`'s skeleton; unreadable or unfitting ones are warned about. */
export function ikChainsFromExtras(
  extras: unknown,
  doc: RigDocument,
  warn: (message: string) => void,
): IkChainSpec[] | undefined {
  const value = (extras as { bonework?: { ikChains?: unknown } } | undefined)?.bonework?.ikChains;
  if (value === undefined) return undefined;
  let chains: IkChainSpec[];
  try {
    chains = readIkChains(value, 'extras.bonework.ikChains', new Set(doc.skeleton.bones.map((b) => b.name)));
  } catch (error) {
    warn(`the file's IK chains cannot be read (${(error as Error).message}); the model opens without them`);
    return undefined;
  }
  return chains.filter((chain) => {
    const problem = edits.ikChainProblem(doc.skeleton, chain);
    if (problem) warn(`IK chain at "${chain.tip}" left out: ${problem.message}`);
    return !problem;
  });
}
