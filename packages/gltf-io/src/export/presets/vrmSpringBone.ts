// VRMC_springBone 1.0 for the chains the document marks (RigDocument.springChains): one spring per chain, its
// joints the chain's bones from root to tip, each with the chain's settings (VRM applies a joint's settings to
// the bone from it to the next joint; the tip's are unused but written alike, as the schema asks for a joint).
// No colliders: Bonework marks none yet.
import { Extension, type Document, type Node, type ReaderContext, type WriterContext } from '@gltf-transform/core';
import type { SpringChainSpec } from '@bonework/skeleton';
import { ExportError } from './exportError';

interface Spring {
  readonly chain: SpringChainSpec;
  readonly nodes: readonly Node[];
}

export class VrmSpringBoneExtension extends Extension {
  static override EXTENSION_NAME = 'VRMC_springBone';
  override readonly extensionName = 'VRMC_springBone';
  springs: readonly Spring[] = [];

  override read(_context: ReaderContext): this {
    return this; // never registered for reading: the chains come back from extras.bonework.springChains
  }

  override write(context: WriterContext): this {
    if (this.springs.length === 0) return this;
    const index = (node: Node) => context.nodeIndexMap.get(node)!;
    const json = context.jsonDoc.json;
    json.extensions ??= {};
    json.extensions.VRMC_springBone = {
      specVersion: '1.0',
      springs: this.springs.map(({ chain, nodes }) => ({
        name: chain.name,
        joints: nodes.map((node) => ({
          node: index(node),
          hitRadius: chain.hitRadius,
          stiffness: chain.stiffness,
          gravityPower: chain.gravityPower,
          gravityDir: [...chain.gravityDir],
          dragForce: chain.dragForce,
        })),
      })),
    };
    return this;
  }
}

/** Adds VRMC_springBone to a written Document; `chains` name bones as they were written. */
export function attachVrmSpringBones(gltf: Document, chains: readonly SpringChainSpec[]): void {
  if (chains.length === 0) return;
  const nodes = new Map(
    gltf
      .getRoot()
      .listNodes()
      .map((node) => [node.getName(), node]),
  );
  const extension = gltf.createExtension(VrmSpringBoneExtension);
  extension.springs = chains.map((chain) => ({
    chain,
    nodes: chain.bones.map((name) => {
      const node = nodes.get(name);
      if (!node)
        throw new ExportError('vrm-bad-spring', `spring chain "${chain.name}"`, `bone "${name}" was not written`);
      return node;
    }),
  }));
}
