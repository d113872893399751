import {
  Document,
  type Accessor,
  type Animation,
  type AnimationChannel,
  type AnimationSampler,
  type Material as GltfMaterial,
  type Mesh as GltfMesh,
  type Node,
  type Primitive as GltfPrimitive,
  type Texture,
} from '@gltf-transform/core';
import {
  edits,
  limitInfluences,
  renamePoseLibraryBones,
  type Clip,
  type Primitive,
  type RigDocument,
  type Skin,
} from '@bonework/skeleton';
import { cloneKeepingFileFacts } from '../fidelity';
import { commonRoot, isAncestorOrSelf } from '../skinRoot';
import type { GltfSource } from '../source';
import { AccessorWriter, disposeUnused } from './accessors';
import { extrasWithIkChains } from '../ikExtras';
import { extrasWithPoseLibrary } from '../poseExtras';
import { extrasWithSpringChains } from '../springExtras';

export interface WriteOptions {
  /** Influences per vertex written at most; absent: as many as the model has (4 or 8). */
  readonly maxInfluences?: 4 | 8;
  readonly warn: (message: string) => void;
  /** Write into the source's Document itself (its last use) rather than a copy. */
  readonly inPlace?: boolean;
  /** Bone name → node name written (a preset's unique or engine names); absent: the file's names. */
  readonly names?: ReadonlyMap<string, string> | null;
}

/**
 * Writes the edited model into a copy of the glTF-Transform Document it came from (or into a new one).
 * Model element i corresponds to file element i; an element the editor did not replace (same object as
 * imported) keeps its glTF data exactly, so materials, textures, cameras, extras and extensions stay.
 */
export async function writeBack(doc: RigDocument, source: GltfSource | null, options: WriteOptions): Promise<Document> {
  const original = source ? await source.gltf() : null;
  const gltf = original ? (options.inPlace ? original : cloneKeepingFileFacts(original)) : new Document();
  const context = new WriteContext(gltf, doc, source, options, !original?.getRoot().getDefaultScene());
  context.writeNodes();
  context.writeScenes();
  context.writeImagesAndMaterials();
  context.writeSkins();
  context.writeMeshes();
  context.writeInstances();
  context.writeClips();
  // The chains and poses name bones as the nodes are written (a preset's engine names), so they reopen.
  const names = options.names;
  const named = names
    ? {
        ...doc,
        ikChains: edits.renameIkChainBones(doc.ikChains, (n) => names.get(n) ?? n),
        poseLibrary: renamePoseLibraryBones(doc.poseLibrary, (n) => names.get(n) ?? n),
        springChains: edits.renameSpringChainBones(doc.springChains, (n) => names.get(n) ?? n),
      }
    : doc;
  const extras = extrasWithPoseLibrary(extrasWithIkChains(gltf.getRoot().getExtras(), named), named);
  gltf.getRoot().setExtras(extrasWithSpringChains(extras, named));
  disposeUnused(context.replaced);
  return gltf;
}

class WriteContext {
  readonly root;
  readonly accessors: AccessorWriter;
  readonly imported: RigDocument | null;
  /** Node of every bone of the edited skeleton, by bone index. */
  boneNodes: Node[] = [];
  textures: (Texture | null)[] = [];
  materials: GltfMaterial[] = [];
  meshes: GltfMesh[] = [];
  /** Accessors detached by the write-back, disposed at the end when nothing else uses them. */
  readonly replaced: (Accessor | null)[] = [];

  constructor(
    readonly gltf: Document,
    readonly doc: RigDocument,
    readonly source: GltfSource | null,
    readonly options: WriteOptions,
    /** The file had no default scene (then none is written unless the editor chose one). */
    readonly fileHadNoDefault: boolean,
  ) {
    this.root = gltf.getRoot();
    this.accessors = new AccessorWriter(gltf);
    this.imported = source?.imported ?? null;
  }

  /**
   * Bones → nodes: matched by name with the imported bones, then a bone whose name is new takes the node of
   * the imported bone at its index when that name is gone (a rename keeps the node, its camera and extras).
   * Matched nodes get the file's original name back (names were made unique on import).
   */
  writeNodes(): void {
    const fileNodes = this.root.listNodes();
    const importedBones = this.imported?.skeleton.bones ?? [];
    const bones = this.doc.skeleton.bones;
    const byName = new Map<string, number>();
    importedBones.forEach((bone, i) => byName.set(bone.name, i));
    const names = new Set(bones.map((bone) => bone.name));
    const importedOf = bones.map((bone, i) => {
      const same = byName.get(bone.name);
      if (same !== undefined) return same;
      return i < importedBones.length && !names.has(importedBones[i].name) ? i : -1;
    });
    const used = new Set<Node>();
    this.boneNodes = bones.map((bone, i) => {
      const from = importedOf[i];
      const fileIndex = from >= 0 ? this.source!.nodeOfBone[from] : -1;
      const node = fileIndex >= 0 ? fileNodes[fileIndex] : this.gltf.createNode();
      used.add(node);
      const renamed = from < 0 || importedBones[from].name !== bone.name;
      const name = this.options.names?.get(bone.name) ?? (renamed ? bone.name : this.source!.nodeNames[fileIndex]);
      if (node.getName() !== name) node.setName(name);
      // A rest the editor did not replace keeps the file's values (and costs no graph event per node).
      if (fileIndex < 0 || bone.rest !== importedBones[from].rest)
        node
          .setTranslation([...bone.rest.translation])
          .setRotation([...bone.rest.rotation])
          .setScale([...bone.rest.scale]);
      return node;
    });
    fileNodes.forEach((node, i) => {
      if (used.has(node)) return;
      // The editor removed this bone; say so when the node carried something the model does not show.
      const carried = [
        node.getCamera() && 'camera',
        Object.keys(node.getExtras()).length > 0 && 'extras',
        node.listExtensions().length > 0 && 'extensions',
      ].filter(Boolean);
      if (carried.length > 0)
        this.options.warn(`nodes[${i}] "${node.getName()}" was removed with its ${carried.join(', ')}`);
      node.dispose();
    });
    // Re-parent only what moved: a 100,000-node file that was not restructured is not rebuilt edge by edge.
    this.doc.skeleton.bones.forEach((bone, i) => {
      const node = this.boneNodes[i];
      const parent = bone.parent >= 0 ? this.boneNodes[bone.parent] : null;
      const current = node.getParentNode();
      if (current === parent) return;
      current?.removeChild(node);
      parent?.addChild(node);
    });
  }

  writeScenes(): void {
    const fileScenes = this.root.listScenes();
    const boneIndex = new Map(this.doc.skeleton.bones.map((bone, i) => [bone.name, i]));
    const scenes = this.doc.scenes.map((scene, i) => {
      const target = fileScenes[i] ?? this.gltf.createScene();
      for (const child of target.listChildren()) target.removeChild(child);
      target.setName(scene.name);
      for (const name of scene.roots) {
        const bone = boneIndex.get(name);
        if (bone === undefined || this.doc.skeleton.bones[bone].parent >= 0) {
          this.options.warn(`scene "${scene.name}": "${name}" is not a root bone; left out`);
          continue;
        }
        target.addChild(this.boneNodes[bone]);
      }
      return target;
    });
    fileScenes.slice(scenes.length).forEach((scene) => scene.dispose());
    const keepNoDefault = this.source && this.fileHadNoDefault && this.doc.scene === this.imported!.scene;
    this.root.setDefaultScene(keepNoDefault ? null : (scenes[this.doc.scene] ?? null));
  }

  writeImagesAndMaterials(): void {
    const fileTextures = this.root.listTextures();
    this.textures = this.doc.images.map((image, i) => {
      const texture = fileTextures[i] ?? this.gltf.createTexture();
      // An image file that was missing on import has no bytes, and glTF has no empty images: leave it out.
      if (image.data.length === 0) {
        this.options.warn(
          `image ${i}${image.name ? ` "${image.name}"` : ''} has no data (its file was missing); left out`,
        );
        texture.dispose();
        return null;
      }
      if (image === this.imported?.images[i]) return texture;
      return texture.setName(image.name).setMimeType(image.mimeType).setImage(image.data.slice());
    });
    fileTextures.slice(this.textures.length).forEach((texture) => texture.dispose());

    const fileMaterials = this.root.listMaterials();
    this.materials = this.doc.materials.map((material, i) => {
      const target = fileMaterials[i] ?? this.gltf.createMaterial();
      if (material === this.imported?.materials[i]) return target;
      return target
        .setName(material.name)
        .setBaseColorFactor([...material.baseColorFactor])
        .setBaseColorTexture(this.textures[material.baseColorTexture] ?? null)
        .setDoubleSided(material.doubleSided);
    });
    fileMaterials.slice(this.materials.length).forEach((material) => material.dispose());
  }

  writeSkins(): void {
    const fileSkins = this.root.listSkins();
    const boneIndex = new Map(this.doc.skeleton.bones.map((bone, i) => [bone.name, i]));
    const node = (name: string) => this.boneNodes[boneIndex.get(name)!];
    const skins = this.doc.skins.map((skin, i) => {
      const target = fileSkins[i] ?? this.gltf.createSkin();
      const missing = skin.joints.filter((joint) => !boneIndex.has(joint));
      if (missing.length > 0) throw new RangeError(`skin "${skin.name}": joints ${missing.join(', ')} are not bones`);
      const joints = skin.joints.map(node);
      const written = target.listJoints();
      if (written.length !== joints.length || written.some((joint, j) => joint !== joints[j])) {
        for (const joint of written) target.removeJoint(joint);
        for (const joint of joints) target.addJoint(joint);
      }
      const root = this.skeletonRootOf(skin, boneIndex);
      target.setSkeleton(root >= 0 ? this.boneNodes[root] : null);
      if (skin !== this.imported?.skins[i] || !target.getInverseBindMatrices()) {
        this.replaced.push(target.getInverseBindMatrices());
        target.setName(skin.name).setInverseBindMatrices(this.accessors.floats(skin.inverseBindMatrices, 'MAT4'));
      }
      return target;
    });
    fileSkins.slice(skins.length).forEach((skin) => {
      this.replaced.push(skin.getInverseBindMatrices());
      skin.dispose();
    });
  }

  /**
   * The bone written as the skin's `skeleton`: the document's root when it is above every joint (glTF requires
   * a common root; the Khronos validator's SKIN_SKELETON_INVALID), else the joints' deepest common root, or
   * none (-1) when the joints lie in separate trees. A root named by the document and not written is reported.
   */
  private skeletonRootOf(skin: Skin, boneIndex: ReadonlyMap<string, number>): number {
    const named = skin.skeletonRoot === null ? undefined : boneIndex.get(skin.skeletonRoot);
    if (named === undefined) return -1;
    const parents = this.doc.skeleton.bones.map((bone) => bone.parent);
    const common = commonRoot(
      parents,
      skin.joints.map((joint) => boneIndex.get(joint)!),
    );
    if (common >= 0 && isAncestorOrSelf(parents, named, common)) return named;
    this.options.warn(
      common < 0
        ? `skin "${skin.name}": skeleton root "${skin.skeletonRoot}" left out, the joints have no common root (they are in separate trees)`
        : `skin "${skin.name}": skeleton root "${skin.skeletonRoot}" is not above every joint; "${this.doc.skeleton.bones[common].name}", the joints' common root, written instead`,
    );
    return common;
  }

  writeMeshes(): void {
    const fileMeshes = this.root.listMeshes();
    this.meshes = this.doc.meshes.map((mesh, i) => {
      const target = fileMeshes[i] ?? this.gltf.createMesh();
      const importedMesh = this.imported?.meshes[i];
      const primitiveOf = importedMesh ? this.source!.primitiveOf[i] : [];
      const filePrimitives = target.listPrimitives();
      const keep = new Set<GltfPrimitive>(filePrimitives.filter((_, p) => !primitiveOf.includes(p)));
      mesh.primitives.forEach((primitive, k) => {
        const existing = k < primitiveOf.length ? filePrimitives[primitiveOf[k]] : null;
        const where = `mesh "${mesh.name}" primitive ${k}`;
        keep.add(this.writePrimitive(target, existing, primitive, primitive === importedMesh?.primitives[k], where));
      });
      for (const primitive of filePrimitives) if (!keep.has(primitive)) this.disposePrimitive(primitive);
      if (mesh !== importedMesh) target.setName(mesh.name).setWeights([...mesh.morphWeights]);
      return target;
    });
    fileMeshes.slice(this.meshes.length).forEach((mesh) => {
      for (const primitive of mesh.listPrimitives()) this.disposePrimitive(primitive);
      mesh.dispose();
    });
  }

  /** Removes a primitive and its morph targets; their accessors go at the end if nothing else uses them. */
  private disposePrimitive(primitive: GltfPrimitive): void {
    this.replaced.push(primitive.getIndices(), ...primitive.listAttributes());
    for (const target of primitive.listTargets()) {
      this.replaced.push(...target.listAttributes());
      target.dispose();
    }
    primitive.dispose();
  }

  private writePrimitive(
    mesh: GltfMesh,
    existing: GltfPrimitive | null,
    primitive: Primitive,
    untouched: boolean,
    where: string,
  ): GltfPrimitive {
    const limit = this.options.maxInfluences ?? 8;
    const tooMany = primitive.skin !== null && primitive.skin.influences > limit;
    if (existing && untouched && !tooMany) return existing;
    const target = existing ?? this.gltf.createPrimitive();
    if (!existing) mesh.addPrimitive(target);
    if (!untouched || !existing) this.writeGeometry(target, primitive, where);
    this.writeSkinWeights(target, primitive, where);
    return target;
  }

  private writeGeometry(target: GltfPrimitive, primitive: Primitive, where: string): void {
    const set = (semantic: string, accessor: Accessor | null) => {
      this.replaced.push(target.getAttribute(semantic));
      target.setAttribute(semantic, accessor);
    };
    for (const semantic of target.listSemantics()) {
      const attribute = target.getAttribute(semantic)!;
      if (attribute.getCount() !== primitive.vertexCount && !/^(JOINTS|WEIGHTS)_/.test(semantic)) {
        this.options.warn(
          `${where}: ${semantic} has ${attribute.getCount()} vertices, the edit ${primitive.vertexCount}; dropped`,
        );
        set(semantic, null);
      }
    }
    set('POSITION', this.accessors.floats(primitive.positions, 'VEC3'));
    set('NORMAL', primitive.normals ? this.accessors.floats(primitive.normals, 'VEC3') : null);
    set('TEXCOORD_0', primitive.uvs ? this.accessors.floats(primitive.uvs, 'VEC2') : null);
    this.replaced.push(target.getIndices());
    target.setIndices(primitive.indices ? this.accessors.indices(primitive.indices, primitive.vertexCount) : null);
    target.setMode(4);
    target.setMaterial(this.materials[primitive.material] ?? null);
    // The model does not carry target names (mesh.extras.targetNames): rewritten targets keep the file's.
    const names = target.listTargets().map((old) => old.getName());
    for (const old of target.listTargets()) {
      target.removeTarget(old);
      this.replaced.push(...old.listAttributes());
      old.dispose();
    }
    for (const [k, morph] of primitive.morphTargets.entries()) {
      const t = this.gltf.createPrimitiveTarget(names[k] ?? '');
      if (morph.positions) t.setAttribute('POSITION', this.accessors.floats(morph.positions, 'VEC3'));
      if (morph.normals) t.setAttribute('NORMAL', this.accessors.floats(morph.normals, 'VEC3'));
      target.addTarget(t);
    }
  }

  /** JOINTS_0/WEIGHTS_0, and _1 when the model has 8; above a limit asked for, the largest ones, renormalized. */
  private writeSkinWeights(target: GltfPrimitive, primitive: Primitive, where: string): void {
    for (const semantic of ['JOINTS_0', 'WEIGHTS_0', 'JOINTS_1', 'WEIGHTS_1']) {
      this.replaced.push(target.getAttribute(semantic));
      target.setAttribute(semantic, null);
    }
    let skin = primitive.skin;
    if (!skin) return;
    const limit = this.options.maxInfluences ?? 8;
    if (skin.influences > limit) {
      this.options.warn(`${where}: ${skin.influences} influences limited to ${limit} and renormalized`);
      skin = limitInfluences(skin, limit);
    }
    const sets: (0 | 1)[] = skin.influences === 8 ? [0, 1] : [0];
    for (const set of sets) {
      const { joints, weights } = this.accessors.skinSet(skin, set);
      target.setAttribute(`JOINTS_${set}`, joints).setAttribute(`WEIGHTS_${set}`, weights);
    }
  }

  /** Mesh, skin and morph weights of every node, from the document's instances. */
  writeInstances(): void {
    const boneIndex = new Map(this.doc.skeleton.bones.map((bone, i) => [bone.name, i]));
    const skins = this.root.listSkins();
    for (const node of this.boneNodes) node.setMesh(null).setSkin(null).setWeights([]);
    for (const instance of this.doc.instances) {
      const node = this.boneNodes[boneIndex.get(instance.node) ?? -1];
      if (!node) throw new RangeError(`mesh instance on "${instance.node}", which is not a bone`);
      node.setMesh(this.meshes[instance.mesh]).setSkin(instance.skin >= 0 ? skins[instance.skin] : null);
      node.setWeights(instance.morphWeights ? [...instance.morphWeights] : []);
    }
  }

  /**
   * Clips → animations. A clip the editor did not touch (the same object as imported) keeps its animation as
   * it was, wherever it now stands in the list; an edited clip rewrites the tracks of the animation it came
   * from (the imported clip of its name, else of its index, when no untouched clip keeps that one), a new clip
   * gets a new animation. Animations no clip keeps are removed with their samplers, and the accessors that
   * only they used go too (a deleted clip leaves nothing behind).
   */
  writeClips(): void {
    const fileAnimations = this.root.listAnimations();
    const importedClips = this.imported?.clips ?? [];
    const claimed = new Set<number>();
    const untouched = this.doc.clips.map((clip) => {
      const k = importedClips.indexOf(clip);
      if (k < 0 || claimed.has(k)) return -1;
      claimed.add(k);
      return k;
    });
    const origins = this.doc.clips.map((clip, i) => {
      if (untouched[i] >= 0) return untouched[i];
      const byName = importedClips.findIndex((c, k) => c.name === clip.name && !claimed.has(k));
      const k = byName >= 0 ? byName : i < importedClips.length && !claimed.has(i) ? i : -1;
      if (k >= 0) claimed.add(k);
      return k;
    });
    const animations = this.doc.clips.map((clip, i) => {
      const from = origins[i];
      if (untouched[i] >= 0) return fileAnimations[from];
      const target = from >= 0 ? fileAnimations[from] : this.gltf.createAnimation();
      const channels = target.listChannels();
      for (const channel of from >= 0 ? this.source!.channelsOf[from].map((c) => channels[c]) : [])
        this.disposeChannel(channel);
      const fileName =
        from >= 0 && clip.name === importedClips[from].name ? this.source!.animationNames[from] : clip.name;
      this.writeTracks(target.setName(fileName), clip);
      return target;
    });
    fileAnimations.forEach((animation, k) => {
      if (claimed.has(k)) return;
      for (const channel of animation.listChannels()) this.disposeChannel(channel);
      for (const sampler of animation.listSamplers()) this.disposeSampler(sampler);
      animation.dispose();
    });
    // A channel whose node the editor removed cannot be written.
    for (const animation of animations) {
      for (const channel of animation.listChannels()) {
        if (channel.getTargetNode()) continue;
        this.options.warn(`clip "${animation.getName()}": a ${channel.getTargetPath()} channel lost its node; dropped`);
        this.disposeChannel(channel);
      }
    }
    this.inClipOrder(animations);
  }

  /**
   * New animations are appended to the file's list: from the first one out of the clips' order on, each is
   * moved to the end (a copy that takes over its channels and samplers), so the file lists them as the clips.
   */
  private inClipOrder(animations: readonly Animation[]): void {
    const listed = this.root.listAnimations();
    const first = animations.findIndex((animation, i) => listed[i] !== animation);
    if (first < 0) return;
    for (const animation of animations.slice(first)) {
      this.gltf.createAnimation().copy(animation);
      animation.dispose();
    }
  }

  /** Removes a channel and its sampler; their accessors are disposed at the end if nothing else uses them. */
  private disposeChannel(channel: AnimationChannel): void {
    const sampler = channel.getSampler();
    channel.dispose();
    if (sampler) this.disposeSampler(sampler);
  }

  private disposeSampler(sampler: AnimationSampler): void {
    this.replaced.push(sampler.getInput(), sampler.getOutput());
    sampler.dispose();
  }

  private writeTracks(animation: Animation, clip: Clip): void {
    const boneIndex = new Map(this.doc.skeleton.bones.map((bone, i) => [bone.name, i]));
    const components = { translation: 'VEC3', rotation: 'VEC4', scale: 'VEC3', weights: 'SCALAR' } as const;
    for (const track of clip.tracks) {
      const bone = boneIndex.get(track.target);
      if (bone === undefined) {
        this.options.warn(`clip "${clip.name}": track on "${track.target}", which is not a bone; dropped`);
        continue;
      }
      const sampler = this.gltf
        .createAnimationSampler()
        .setInterpolation(track.interpolation)
        .setInput(this.accessors.floats(track.times, 'SCALAR'))
        .setOutput(this.accessors.floats(track.values, components[track.path]));
      const channel = this.gltf
        .createAnimationChannel()
        .setTargetNode(this.boneNodes[bone])
        .setTargetPath(track.path)
        .setSampler(sampler);
      animation.addSampler(sampler).addChannel(channel);
    }
  }
}
