// The GPU copy of a document, kept in step with edits by identity (as gltf-io's export does): a primitive,
// skin or image object seen before keeps what was uploaded for it, so a rename uploads nothing, a joint move
// only the skeleton's matrices (every frame anyway), and a paint stroke only its weights.
import type { Image, Primitive, RigDocument, Skin } from '@bonework/skeleton';
import { DUAL_QUATERNION_FLOATS } from './dualQuaternion';
import { PrimitiveGpu } from './primitiveGpu';
import { AFFINE_TEXELS, SkinTexture } from './skinTexture';

/** GPU state of one skinned instance. */
export interface InstanceGpu {
  readonly node: number;
  readonly skin: Skin | null;
  readonly jointCount: number;
  readonly matrices: SkinTexture | null;
  readonly dualQuaternions: SkinTexture | null;
  readonly dqScratch: Float32Array;
  /** The skin matrices as 3×4 affine rows, as the linear shader reads them (reused every frame). */
  readonly affineScratch: Float32Array;
  readonly jointIndex: ReadonlyMap<string, number>;
}

/** A document image: decoded once, uploaded once per context. */
interface ImageGpu {
  bitmap: ImageBitmap | null;
  texture: WebGLTexture | null;
  readonly decoded: Promise<void>;
}

/** What one sync did, for tests and the editor.update benchmark. */
export interface SyncCounts {
  primitivesUploaded: number;
  skinsReuploaded: number;
  imagesDecoded: number;
}

export class DocumentGpu {
  /** [mesh][primitive] of the current document. */
  primitives: PrimitiveGpu[][] = [];
  instances: InstanceGpu[] = [];
  /** GL texture per document image, null until decoded (or when decoding failed). */
  textures: (WebGLTexture | null)[] = [];
  private byPrimitive = new Map<Primitive, PrimitiveGpu>();
  private byImage = new Map<Image, ImageGpu>();
  private doc: RigDocument | null = null;
  readonly counts: SyncCounts = { primitivesUploaded: 0, skinsReuploaded: 0, imagesDecoded: 0 };

  constructor(private readonly gl: WebGL2RenderingContext) {}

  /** Makes the GPU copy match `doc`, re-creating only what `doc` does not share with the previous one. */
  sync(doc: RigDocument, nodeIndex: ReadonlyMap<string, number>): Promise<void> {
    const previous = this.doc;
    this.doc = doc;
    this.syncPrimitives(doc, previous);
    this.syncInstances(doc, nodeIndex);
    return this.syncImages(doc);
  }

  private syncPrimitives(doc: RigDocument, previous: RigDocument | null): void {
    const byPrimitive = new Map<Primitive, PrimitiveGpu>();
    const kept = new Set<PrimitiveGpu>();
    this.primitives = doc.meshes.map((mesh, m) =>
      mesh.primitives.map((primitive, p) => {
        let gpu = this.byPrimitive.get(primitive);
        if (!gpu) {
          // An edit that gave the primitive new weights only (a bind, a paint stroke) keeps its geometry.
          const before = previous?.meshes[m]?.primitives[p];
          const old = before && this.byPrimitive.get(before);
          if (old && !kept.has(old) && sameGeometry(before, primitive) && old.influences === influencesOf(primitive)) {
            gpu = old;
            if (gpu.skin !== primitive.skin) {
              gpu.updateSkinWeights(primitive, 0, primitive.vertexCount);
              this.counts.skinsReuploaded++;
            }
          } else {
            gpu = new PrimitiveGpu(this.gl, primitive);
            this.counts.primitivesUploaded++;
          }
        }
        kept.add(gpu);
        byPrimitive.set(primitive, gpu);
        return gpu;
      }),
    );
    for (const gpu of new Set(this.byPrimitive.values())) if (!kept.has(gpu)) gpu.dispose();
    this.byPrimitive = byPrimitive;
  }

  private syncInstances(doc: RigDocument, nodeIndex: ReadonlyMap<string, number>): void {
    const old = new Map<Skin | null, InstanceGpu[]>();
    for (const gpu of this.instances) old.set(gpu.skin, [...(old.get(gpu.skin) ?? []), gpu]);
    const instances = doc.instances.map((instance): InstanceGpu => {
      const skin = instance.skin >= 0 ? (doc.skins[instance.skin] ?? null) : null;
      const node = nodeIndex.get(instance.node) ?? -1;
      const reusable = old.get(skin);
      const match = reusable?.findIndex((gpu) => gpu.node === node) ?? -1;
      if (reusable && match >= 0) return reusable.splice(match, 1)[0];
      return createInstanceGpu(this.gl, skin, node);
    });
    for (const list of old.values()) for (const gpu of list) disposeInstance(gpu);
    this.instances = instances;
  }

  private syncImages(doc: RigDocument): Promise<void> {
    const byImage = new Map<Image, ImageGpu>();
    for (const image of doc.images) {
      if (byImage.has(image)) continue;
      byImage.set(image, this.byImage.get(image) ?? this.decode(image));
    }
    for (const [image, gpu] of this.byImage) if (!byImage.has(image)) this.releaseImage(gpu);
    this.byImage = byImage;
    this.textures = doc.images.map((image) => byImage.get(image)!.texture);
    return Promise.all(doc.images.map((image) => byImage.get(image)!.decoded)).then(() => {
      if (this.doc === doc) this.textures = doc.images.map((image) => byImage.get(image)!.texture);
    });
  }

  private decode(image: Image): ImageGpu {
    this.counts.imagesDecoded++;
    const gpu: ImageGpu = { bitmap: null, texture: null, decoded: Promise.resolve() };
    const decoded = (async () => {
      try {
        const blob = new Blob([image.data as Uint8Array<ArrayBuffer>], { type: image.mimeType });
        const bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
        if (this.byImage.get(image) !== gpu) return bitmap.close();
        gpu.bitmap = bitmap;
        gpu.texture = imageTexture(this.gl, bitmap);
        const at = this.doc?.images.indexOf(image) ?? -1;
        if (at >= 0) this.textures[at] = gpu.texture;
      } catch {
        // An undecodable image draws as white (the material factor alone).
      }
    })();
    return Object.assign(gpu, { decoded });
  }

  private releaseImage(gpu: ImageGpu): void {
    if (gpu.texture) this.gl.deleteTexture(gpu.texture);
    gpu.bitmap?.close();
    gpu.texture = null;
    gpu.bitmap = null;
  }

  /**
   * Uploads the weights of vertices [first, first + count) of `primitive` (painting), which takes the place
   * of the primitive drawn at [mesh][index]: a later sync that brings `primitive` again uploads nothing.
   */
  updateSkinWeights(
    mesh: number,
    index: number,
    primitive: Primitive,
    first: number,
    count: number,
    doc: RigDocument,
  ): void {
    const gpu = this.primitives[mesh]?.[index];
    if (!gpu) return;
    // The buffer now holds `primitive`'s weights, not those of the primitive it was made for: a later sync that
    // brings that one back (a cancelled stroke, an undo) must upload its weights again.
    for (const [key, value] of this.byPrimitive) if (value === gpu) this.byPrimitive.delete(key);
    this.doc = doc;
    if (influencesOf(primitive) !== gpu.influences) {
      // Influence count changed (4 ↔ 8, or a skin appeared): the vertex layout changes, so re-create.
      const fresh = new PrimitiveGpu(this.gl, primitive);
      this.counts.primitivesUploaded++;
      gpu.dispose();
      this.primitives[mesh][index] = fresh;
      this.byPrimitive.set(primitive, fresh);
      return;
    }
    gpu.updateSkinWeights(primitive, first, count);
    this.byPrimitive.set(primitive, gpu);
  }

  /** Frees everything (a new document of another renderer, or dispose). */
  dispose(): void {
    for (const gpu of new Set(this.byPrimitive.values())) gpu.dispose();
    for (const gpu of this.instances) disposeInstance(gpu);
    for (const gpu of this.byImage.values()) this.releaseImage(gpu);
    this.byPrimitive.clear();
    this.byImage.clear();
    this.primitives = [];
    this.instances = [];
    this.textures = [];
    this.doc = null;
  }

  /**
   * After a lost context: the GL objects are gone, the decoded bitmaps are not. Forgets the GL objects and
   * uploads `doc` again, textures straight from the kept bitmaps.
   */
  restore(doc: RigDocument, nodeIndex: ReadonlyMap<string, number>): void {
    this.byPrimitive.clear();
    this.primitives = [];
    this.instances = [];
    this.doc = null;
    // The same entries, so that an image still decoding when the context was lost lands in the new context.
    for (const gpu of this.byImage.values()) gpu.texture = gpu.bitmap ? imageTexture(this.gl, gpu.bitmap) : null;
    void this.sync(doc, nodeIndex);
  }
}

function influencesOf(primitive: Primitive): 0 | 4 | 8 {
  return primitive.skin ? primitive.skin.influences : 0;
}

/** Same vertex data apart from the skin weights. */
function sameGeometry(a: Primitive, b: Primitive): boolean {
  return (
    a.positions === b.positions &&
    a.normals === b.normals &&
    a.uvs === b.uvs &&
    a.indices === b.indices &&
    a.vertexCount === b.vertexCount &&
    a.morphTargets.length === b.morphTargets.length &&
    a.morphTargets.every(
      (t, i) => t.positions === b.morphTargets[i].positions && t.normals === b.morphTargets[i].normals,
    )
  );
}

function createInstanceGpu(gl: WebGL2RenderingContext, skin: Skin | null, node: number): InstanceGpu {
  const jointCount = skin ? skin.joints.length : 0;
  return {
    node,
    skin,
    jointCount,
    matrices: skin ? new SkinTexture(gl, jointCount, AFFINE_TEXELS) : null,
    dualQuaternions: skin ? new SkinTexture(gl, jointCount, DUAL_QUATERNION_FLOATS / 4) : null,
    dqScratch: new Float32Array(DUAL_QUATERNION_FLOATS * jointCount),
    affineScratch: new Float32Array(4 * AFFINE_TEXELS * jointCount),
    jointIndex: new Map(skin ? skin.joints.map((name, j) => [name, j]) : []),
  };
}

function disposeInstance(gpu: InstanceGpu): void {
  gpu.matrices?.dispose();
  gpu.dualQuaternions?.dispose();
}

function imageTexture(gl: WebGL2RenderingContext, bitmap: ImageBitmap): WebGLTexture {
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, bitmap);
  gl.generateMipmap(gl.TEXTURE_2D);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  return texture;
}
