import type { Node } from '@gltf-transform/core';
import type { Bone, Skeleton, Quat, Vec3 } from '@bonework/skeleton';

export interface NodeMapping {
  readonly skeleton: Skeleton;
  /** Bone index → index of the glTF node (in the file's node list). */
  readonly nodeOfBone: readonly number[];
  /** glTF node index → bone index. */
  readonly boneOfNode: readonly number[];
}

/** What the skeleton needs of one glTF node. */
export interface NodeDescription {
  readonly name: string;
  /** Index of the parent node, -1 for none. */
  readonly parent: number;
  readonly translation: readonly number[];
  readonly rotation: readonly number[];
  readonly scale: readonly number[];
}

/** The descriptions of glTF-Transform nodes, in the Document's order. */
export function describeNodes(nodes: readonly Node[]): NodeDescription[] {
  const indexOf = new Map<Node, number>();
  nodes.forEach((node, index) => indexOf.set(node, index));
  return nodes.map((node) => {
    const parent = node.getParentNode();
    return {
      name: node.getName(),
      parent: parent ? (indexOf.get(parent) ?? -1) : -1,
      translation: node.getTranslation(),
      rotation: node.getRotation(),
      scale: node.getScale(),
    };
  });
}

/**
 * Every glTF node becomes a bone. Order: the file's own node order, except that a parent is moved in front
 * of its children when the file lists it later, so a file already written parents-first keeps its order.
 */
export function mapNodes(nodes: readonly NodeDescription[]): NodeMapping {
  const names = uniqueNames(
    nodes.map((node) => node.name),
    'node',
  );
  const nodeOfBone: number[] = [];
  const boneOfNode = new Array<number>(nodes.length).fill(-1);
  const place = (index: number): void => {
    // Walk up to the first placed ancestor, then place the chain top-down (iterative: deep chains are fine).
    const chain: number[] = [];
    for (let at: number = index; at >= 0 && boneOfNode[at] < 0; at = nodes[at].parent) {
      chain.push(at);
      boneOfNode[at] = -2; // in progress: a cycle (refused by the preflight) cannot loop here
    }
    for (let i = chain.length - 1; i >= 0; i--) {
      boneOfNode[chain[i]] = nodeOfBone.length;
      nodeOfBone.push(chain[i]);
    }
  };
  for (let i = 0; i < nodes.length; i++) place(i);

  const bones: Bone[] = nodeOfBone.map((nodeIndex) => {
    const node = nodes[nodeIndex];
    return {
      name: names[nodeIndex],
      parent: node.parent >= 0 ? boneOfNode[node.parent] : -1,
      rest: {
        translation: [...node.translation] as Vec3,
        rotation: [...node.rotation] as Quat,
        scale: [...node.scale] as Vec3,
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
