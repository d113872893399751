// Bonework's spring chains in a glTF: plain glTF has no springs (a VRM export writes VRMC_springBone), so the
// marks travel in the root's `extras.bonework.springChains`, by bone (node) name, beside the IK chains
// (ikExtras.ts), and `rig convert --preset vrm` of a saved file still writes them. A mark that cannot be read
// or no longer fits the skeleton (the file was edited elsewhere) is left out with a warning, never an error.
import { readSpringChains, springChainsToJson, type RigDocument, type SpringChainSpec } from '@bonework/skeleton';

type Extras = Record<string, unknown>;

/** The root extras with the document's spring chains written (and none left over when it has none). */
export function extrasWithSpringChains(extras: Extras, doc: RigDocument): Extras {
  const { bonework, ...rest } = extras;
  const others = bonework && typeof bonework === 'object' ? { ...(bonework as Extras) } : {};
  delete others.springChains;
  const chains = doc.springChains ?? [];
  const next = chains.length > 0 ? { ...others, springChains: springChainsToJson(chains) } : others;
  return Object.keys(next).length > 0 ? { ...rest, bonework: next } : rest;
}

/** The spring chains a file's root extras carry for `doc`'s skeleton, or undefined (then maybe a warning). */
export function springChainsFromExtras(
  extras: unknown,
  doc: RigDocument,
  warn: (message: string) => void,
): SpringChainSpec[] | undefined {
  const value = (extras as { bonework?: { springChains?: unknown } } | undefined)?.bonework?.springChains;
  if (value === undefined) return undefined;
  try {
    return readSpringChains(value, 'extras.bonework.springChains', doc.skeleton);
  } catch (error) {
    warn(`the file's spring chains cannot be read (${(error as Error).message}); the model opens without them`);
    return undefined;
  }
}
