// The node hierarchy is a forest: no node has two parents, none is its own ancestor, and none is absurdly deep.
import { fail, list, type Json } from './json';

/**
 * The deepest node chain a file may have. Real rigs are a few dozen bones deep (a long tail or rope chain a
 * few hundred); Bonework walks hierarchies without recursion, but other tools do not (the Khronos validator
 * overflows its stack near 8,000, three.js recurses per level): 10,000 is far beyond any real file and refuses
 * the hostile ones before anything else reads them.
 */
export const MAX_NODE_DEPTH = 10_000;

/** Returns each node's parent (-1 for roots). Run after checkNodes, so every child index is valid. */
export function checkHierarchy(root: Json): Int32Array {
  const nodes = list(root, 'nodes');
  const parent = new Int32Array(nodes.length).fill(-1);
  nodes.forEach((node, n) => {
    for (const child of (node.children as number[] | undefined) ?? []) {
      if (child === n) fail('node-cycle', `nodes[${n}]`, 'lists itself as a child');
      if (parent[child] === n)
        fail('multiple-parents', `nodes[${child}]`, `is listed twice among the children of nodes[${n}]`);
      if (parent[child] !== -1)
        fail('multiple-parents', `nodes[${child}]`, `is a child of both nodes[${parent[child]}] and nodes[${n}]`);
      parent[child] = n;
    }
  });

  // With one parent per node, a cycle is a walk up the parent links that comes back to a node on the same walk.
  const UNSEEN = 0,
    ON_WALK = 1,
    DONE = 2;
  const state = new Uint8Array(nodes.length);
  for (let start = 0; start < nodes.length; start++) {
    let n = start;
    while (n !== -1 && state[n] === UNSEEN) {
      state[n] = ON_WALK;
      n = parent[n];
    }
    if (n !== -1 && state[n] === ON_WALK)
      fail('node-cycle', `nodes[${n}]`, `is its own ancestor (${describeCycle(parent, n)})`);
    for (let m = start; m !== -1 && state[m] === ON_WALK; m = parent[m]) state[m] = DONE;
  }
  checkDepth(parent);
  return parent;
}

/** Depth of every node (roots 1), each walk up stopping at the first node already known: linear time. */
function checkDepth(parent: Int32Array): void {
  const depth = new Int32Array(parent.length);
  const walk: number[] = [];
  for (let start = 0; start < parent.length; start++) {
    let n = start;
    while (n !== -1 && depth[n] === 0) {
      walk.push(n);
      n = parent[n];
    }
    let d = n === -1 ? 0 : depth[n];
    while (walk.length > 0) {
      const m = walk.pop()!;
      depth[m] = ++d;
      if (d > MAX_NODE_DEPTH)
        fail(
          'too-deep',
          `nodes[${m}]`,
          `is ${d} levels deep in the node hierarchy, more than the ${MAX_NODE_DEPTH} any real file reaches`,
        );
    }
  }
}

function describeCycle(parent: Int32Array, start: number): string {
  const chain = [start];
  for (let n = parent[start]; n !== start && chain.length < 6; n = parent[n]) chain.push(n);
  const truncated = parent[chain[chain.length - 1]] !== start;
  return [...chain.map((n) => `nodes[${n}]`), ...(truncated ? ['…'] : []), `nodes[${start}]`].join(' → ');
}
