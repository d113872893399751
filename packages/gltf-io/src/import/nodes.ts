import type { Node } from '@gltf-transform/core';
import type { Bone, Skeleton, Quat, Vec3 } from '@bonework/skeleton';

export interface NodeMapping {
  readonly skeleton: Skeleton;
  /** Bone index → index of the glTF node (in the file's node list). */
  readonly nodeOfBone: readonly number[];
  /** glTF node index → bone index. */
  readonly boneOfNode: readonly number[];
}

/**
 * Every glTF node becomes a bone. Order: the file's own node order, except that a parent is moved in front
 * of its children when the file lists it later, so a file already written parents-first keeps its order.
 */
export function mapNodes(nodes: readonly Node[]): NodeMapping {
  const indexOf = new Map<Node, number>();
  nodes.forEach((node, index) => indexOf.set(node, index));
  const names = uniqueNames(nodes.map((node) => node.getName()), 'node');

  const nodeOfBone: number[] = [];
  const boneOfNode = new Array<number>(nodes.length).fill(-1);
  const place = (index: number): void => {
    // Walk up to the first placed ancestor, then place the chain top-down (iterative: deep chains are fine).
    const chain: number[] = [];
    for (let at: number = index; at >= 0 && boneOfNode[at] < 0; ) {
      chain.push(at);
      boneOfNode[at] = -2; // in progress: a cycle (caught by the preflight) cannot loop here
      const parent = nodes[at].getParentNode();
      at = parent ? (indexOf.get(parent) ?? -1) : -1;
    }
    for (let i = chain.length - 1; i >= 0; i--) {
      boneOfNode[chain[i]] = nodeOfBone.length;
      nodeOfBone.push(chain[i]);
    }
  };
  for (let i = 0; i < nodes.length; i++) place(i);

  const bones: Bone[] = nodeOfBone.map((nodeIndex) => {
    const node = nodes[nodeIndex];
    const parent = node.getParentNode();
    return {
      name: names[nodeIndex],
      parent: parent ? boneOfNode[indexOf.get(parent)!] : -1,
      rest: {
        translation: [...node.getTranslation()] as Vec3,
        rotation: [...node.getRotation()] as Quat,
        scale: [...node.getScale()] as Vec3,
      },
    };
  });
  return { skeleton: { bones }, nodeOfBone, boneOfNode };
}

/**
 * Makes names unique, deterministically: the first holder of a name keeps it; an empty name becomes
 * `<fallback><index>`, a repeated one `<name>.<n>` with the smallest free n.
 */
export function uniqueNames(names: readonly string[], fallback: string): string[] {
  const taken = new Set(names.filter((name) => name !== ''));
  const used = new Set<string>();
  return names.map((name, index) => {
    let unique = name === '' ? `${fallback}${index}` : name;
    if (used.has(unique) || (name === '' && taken.has(unique))) {
      const base = unique;
      for (let n = 1; used.has(unique) || taken.has(unique); n++) unique = `${base}.${n}`;
    }
    used.add(unique);
    return unique;
  });
}
