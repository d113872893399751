// A skin's common root, as glTF defines `skin.skeleton`: a node that is each joint or an ancestor of it.
// Shared by the checks (on the file's nodes) and by export (on the model's bones), so they agree.

/**
 * The deepest node that is every joint or an ancestor of it, or -1 when the joints lie in different trees.
 * `parents[i]` is node i's parent (-1 for a root); the hierarchy is a forest (no cycles).
 */
export function commonRoot(parents: ArrayLike<number>, joints: readonly number[]): number {
  if (joints.length === 0) return -1;
  // The first joint's chain from the joint up; each further joint cuts it at the first node they share.
  const chain: number[] = [];
  for (let n = joints[0]; n >= 0; n = parents[n]) chain.push(n);
  const placeInChain = new Map(chain.map((n, i) => [n, i]));
  let root = 0; // index into chain of the common root so far (higher is further up)
  for (let j = 1; j < joints.length; j++) {
    let n = joints[j];
    while (n >= 0 && !placeInChain.has(n)) n = parents[n];
    if (n < 0) return -1;
    root = Math.max(root, placeInChain.get(n)!);
  }
  return chain[root];
}

/** Whether `node` is `descendant` or one of its ancestors. */
export function isAncestorOrSelf(parents: ArrayLike<number>, node: number, descendant: number): boolean {
  for (let n = descendant; n >= 0; n = parents[n]) if (n === node) return true;
  return false;
}
