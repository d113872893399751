import type { Document, Material as GltfMaterial, Node, Primitive as GltfPrimitive } from '@gltf-transform/core';
import type { Clip, Mesh, Skeleton, Skin } from '@bonework/skeleton';
import { GltfError } from './errors';
import { checkInput, documentOf, type GltfInput } from './read';
import { canReadDirectly, DirectFile } from './import/direct';
import { describeNodes, mapNodes, uniqueNames, type NodeMapping } from './import/nodes';
import { importSkin } from './import/skins';
import { importMesh } from './import/meshes';
import { importAnimation } from './import/animations';

/**
 * The thesis's lazy loader: the file is parsed once, and each asset is converted to the Bonework model only
 * when asked for (then cached), by name or by index. Names are the file's names; the first match wins.
 */
export interface GltfFile {
  /** Unique bone names of all nodes, in file order. */
  readonly nodes: readonly string[];
  readonly skins: readonly string[];
  readonly meshes: readonly string[];
  /** Clip names (unique; unnamed animations are `animation<i>`). */
  readonly clips: readonly string[];
  /** A skin with the skeleton of all nodes it lives in. */
  skeleton(nameOrIndex: string | number): { readonly skeleton: Skeleton; readonly skin: Skin };
  mesh(nameOrIndex: string | number): Mesh;
  clip(nameOrIndex: string | number): Clip;
  /** Warnings collected by the conversions done so far. */
  readonly warnings: readonly string[];
}

export async function openGltf(input: GltfInput): Promise<GltfFile> {
  const checked = checkInput(input);
  if (canReadDirectly(checked.json))
    return new DirectLazyFile(new DirectFile(checked.json, checked.bin, checked.resources));
  return new LazyFile(await documentOf(checked));
}

type Named = { readonly name?: string };
const nameOf = (item: Named): string => item.name ?? '';

/** Reads only the accessors of the asset asked for, straight from the file's buffers. */
class DirectLazyFile implements GltfFile {
  readonly nodes: readonly string[];
  readonly skins: readonly string[];
  readonly meshes: readonly string[];
  readonly clips: readonly string[];
  readonly warnings: string[] = [];
  private readonly cache = new Map<string, unknown>();
  private readonly warn = (message: string) => void this.warnings.push(message);

  constructor(private readonly file: DirectFile) {
    const json = file.json as { skins?: Named[]; meshes?: Named[] };
    this.nodes = uniqueNames(file.nodes.map(nameOf), 'node');
    this.skins = (json.skins ?? []).map(nameOf);
    this.meshes = (json.meshes ?? []).map(nameOf);
    this.clips = file.clipNames();
  }

  skeleton(nameOrIndex: string | number): { skeleton: Skeleton; skin: Skin } {
    const index = find('skins', this.skins, nameOrIndex);
    return cached(this.cache, `skin ${index}`, () => ({
      skeleton: this.file.skeleton().skeleton,
      skin: this.file.skin(index, this.warn),
    }));
  }

  mesh(nameOrIndex: string | number): Mesh {
    const index = find('meshes', this.meshes, nameOrIndex);
    return cached(this.cache, `mesh ${index}`, () => this.file.mesh(index, this.warn).mesh);
  }

  clip(nameOrIndex: string | number): Clip {
    const index = find('animations', this.clips, nameOrIndex);
    return cached(this.cache, `clip ${index}`, () => this.file.clip(index, this.clips[index], this.warn).clip);
  }
}

function cached<T>(cache: Map<string, unknown>, key: string, make: () => T): T {
  if (!cache.has(key)) cache.set(key, make());
  return cache.get(key) as T;
}

/** The same, through glTF-Transform, for files whose extensions the direct reader leaves to it. */
class LazyFile implements GltfFile {
  readonly nodes: readonly string[];
  readonly skins: readonly string[];
  readonly meshes: readonly string[];
  readonly clips: readonly string[];
  readonly warnings: string[] = [];
  private mapping: NodeMapping | null = null;
  private readonly cache = new Map<string, unknown>();

  constructor(private readonly gltf: Document) {
    const root = gltf.getRoot();
    this.nodes = uniqueNames(
      root.listNodes().map((node) => node.getName()),
      'node',
    );
    this.skins = root.listSkins().map((skin) => skin.getName());
    this.meshes = root.listMeshes().map((mesh) => mesh.getName());
    this.clips = uniqueNames(
      root.listAnimations().map((a) => a.getName()),
      'animation',
    );
  }

  skeleton(nameOrIndex: string | number): { skeleton: Skeleton; skin: Skin } {
    const index = find('skins', this.skins, nameOrIndex);
    return cached(this.cache, `skin ${index}`, () => {
      const { skeleton } = this.nodeMapping();
      const skin = importSkin(this.gltf.getRoot().listSkins()[index], index, this.boneName, this.warn);
      return { skeleton, skin };
    });
  }

  mesh(nameOrIndex: string | number): Mesh {
    const index = find('meshes', this.meshes, nameOrIndex);
    return cached(this.cache, `mesh ${index}`, () => {
      const root = this.gltf.getRoot();
      const materials = root.listMaterials();
      const materialIndex = (p: GltfPrimitive) => materials.indexOf(p.getMaterial() as GltfMaterial);
      return importMesh(root.listMeshes()[index], index, { materialIndex, warn: this.warn }).mesh;
    });
  }

  clip(nameOrIndex: string | number): Clip {
    const index = find('animations', this.clips, nameOrIndex);
    return cached(this.cache, `clip ${index}`, () => {
      const animation = this.gltf.getRoot().listAnimations()[index];
      return importAnimation(animation, index, this.clips[index], { boneName: this.boneName, warn: this.warn }).clip;
    });
  }

  private readonly warn = (message: string) => void this.warnings.push(message);

  private nodeIndex: Map<Node, number> | null = null;
  private readonly boneName = (node: Node): string => {
    this.nodeIndex ??= new Map(
      this.gltf
        .getRoot()
        .listNodes()
        .map((n, i) => [n, i]),
    );
    return this.nodes[this.nodeIndex.get(node)!];
  };

  private nodeMapping(): NodeMapping {
    this.mapping ??= mapNodes(describeNodes(this.gltf.getRoot().listNodes()));
    return this.mapping;
  }
}

function find(kind: string, names: readonly string[], nameOrIndex: string | number): number {
  if (typeof nameOrIndex === 'number') {
    if (Number.isInteger(nameOrIndex) && nameOrIndex >= 0 && nameOrIndex < names.length) return nameOrIndex;
    throw new GltfError('bad-reference', `${kind}[${nameOrIndex}]`, `there are ${names.length} ${kind}`);
  }
  const index = names.indexOf(nameOrIndex);
  if (index < 0) throw new GltfError('bad-reference', kind, `none is named "${nameOrIndex}"`);
  return index;
}
