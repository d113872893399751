// What glTF-Transform's reader and writer change in parts of a file nobody edited, put back, so that
// open → export → open keeps them. Each item is a default of glTF-Transform 4.5 (worth reporting upstream):
// - a perspective camera without `zfar` (an infinite projection) is read with zfar 100 and written finite;
// - morph targets without `mesh.extras.targetNames` are read as "0", "1", … and written with those names;
// - `textures[i].name` / `.extras` are dropped (glTF-Transform's Texture is the image; texture objects are
//   rebuilt from image + sampler on write);
// - node translation/rotation/scale and material base color/emissive factors within 1e-5 of the default are
//   not written, so a scale of 0.9999999 or a 5 µm offset becomes the default;
// - the writer adds `targetNames` into the Document's own mesh extras object (a write that edits its input).
import { cloneDocument } from '@gltf-transform/functions';
import type { Document, GLTF, Texture } from '@gltf-transform/core';

/** A file texture object (image + sampler) as glTF-Transform does not keep it. */
interface TextureFacts {
  /** The sampler as glTF-Transform writes it back (see samplerKey). */
  readonly sampler: string;
  readonly name?: string;
  readonly extras?: Record<string, unknown>;
}

/** Per glTF-Transform Texture (a glTF image): the file's texture objects that show it with a name or extras. */
const textureFacts = new WeakMap<Texture, readonly TextureFacts[]>();

type Json = GLTF.IGLTF;

/** After glTF-Transform read `json` into `document`: undo the reader's defaults where the file had nothing. */
export function keepWhatTheReaderDefaults(json: Json, document: Document): void {
  const root = document.getRoot();
  const cameras = root.listCameras();
  (json.cameras ?? []).forEach((def, i) => {
    // glTF-Transform's Camera has no "absent": undefined is what JSON.stringify leaves out on write.
    if (def.type === 'perspective' && def.perspective?.zfar === undefined)
      cameras[i]?.setZFar(undefined as unknown as number);
  });
  const meshes = root.listMeshes();
  (json.meshes ?? []).forEach((def, i) => {
    const names = (def.extras as { targetNames?: unknown } | undefined)?.targetNames;
    const named = (k: number) => Array.isArray(names) && typeof names[k] === 'string' && names[k] !== '';
    for (const primitive of meshes[i]?.listPrimitives() ?? [])
      primitive.listTargets().forEach((target, k) => named(k) || target.setName(''));
  });
  const textures = root.listTextures();
  const facts = new Map<number, TextureFacts[]>();
  for (const def of json.textures ?? []) {
    const image = imageOf(def);
    if (image === undefined || (!def.name && !def.extras)) continue;
    const sampler = samplerKey(def.sampler === undefined ? {} : (json.samplers?.[def.sampler] ?? {}));
    const list = facts.get(image) ?? [];
    list.push({ sampler, ...(def.name ? { name: def.name } : {}), ...(def.extras ? { extras: def.extras } : {}) });
    facts.set(image, list);
  }
  for (const [image, list] of facts) if (textures[image]) textureFacts.set(textures[image], list);
}

/** cloneDocument, with what keepWhatTheReaderDefaults recorded beside the Document carried to the copy. */
export function cloneKeepingFileFacts(original: Document): Document {
  const copy = cloneDocument(original);
  const from = original.getRoot().listTextures();
  copy
    .getRoot()
    .listTextures()
    .forEach((texture, i) => {
      const facts = textureFacts.get(from[i]);
      if (facts) textureFacts.set(texture, facts);
    });
  return copy;
}

/**
 * Wraps one glTF-Transform write of `document`: call before the write, and the returned function on the JSON
 * written. (The writer also adds `targetNames` into the Document's own mesh extras object; that is undone.)
 */
export function keepWhatTheWriterDrops(document: Document): (json: Json) => void {
  const root = document.getRoot();
  const hadTargetNames = root.listMeshes().map((mesh) => 'targetNames' in mesh.getExtras());
  return (json) => {
    root.listMeshes().forEach((mesh, i) => {
      if (hadTargetNames[i]) return;
      const def = json.meshes?.[i];
      const names = (def?.extras as { targetNames?: string[] } | undefined)?.targetNames;
      if (!def || !names) return;
      const { targetNames: _, ...rest } = def.extras as Record<string, unknown>;
      void _;
      if (mesh.getExtras() === def.extras) mesh.setExtras({ ...rest });
      if (names.some((name) => name !== '')) return;
      if (Object.keys(rest).length > 0) def.extras = rest;
      else delete def.extras;
    });
    root.listCameras().forEach((camera, i) => {
      const perspective = json.cameras?.[i]?.perspective;
      if (perspective && camera.getZFar() === undefined) delete perspective.zfar;
    });
    const textures = root.listTextures();
    for (const def of json.textures ?? []) {
      const image = imageOf(def);
      const sampler = samplerKey(def.sampler === undefined ? {} : (json.samplers?.[def.sampler] ?? {}));
      const kept = image === undefined ? undefined : textureFacts.get(textures[image]);
      const facts = kept?.find((f) => f.sampler === sampler);
      if (facts?.name !== undefined) def.name = facts.name;
      if (facts?.extras !== undefined) def.extras = facts.extras;
    }
    // 1e-12, not glTF-Transform's 1e-5: float32 steps away from a default (6e-8 near 1) are kept, and only
    // the float64 noise of decomposing an identity-like `matrix` is left out.
    const exact = (value: readonly number[], fallback: readonly number[]) =>
      value.every((v, k) => Math.abs(v - fallback[k]) <= 1e-12) ? undefined : [...value];
    root.listNodes().forEach((node, i) => {
      const def = json.nodes?.[i];
      if (!def || def.matrix) return;
      def.translation ??= exact(node.getTranslation(), [0, 0, 0]);
      def.rotation ??= exact(node.getRotation(), [0, 0, 0, 1]);
      def.scale ??= exact(node.getScale(), [1, 1, 1]);
      for (const key of ['translation', 'rotation', 'scale'] as const) if (def[key] === undefined) delete def[key];
    });
    root.listMaterials().forEach((material, i) => {
      const def = json.materials?.[i];
      if (!def) return;
      const baseColor = exact(material.getBaseColorFactor(), [1, 1, 1, 1]);
      if (baseColor && def.pbrMetallicRoughness?.baseColorFactor === undefined)
        (def.pbrMetallicRoughness ??= {}).baseColorFactor = baseColor;
      const emissive = exact(material.getEmissiveFactor(), [0, 0, 0]);
      if (emissive && def.emissiveFactor === undefined) def.emissiveFactor = emissive;
    });
  };
}

/** The image a texture object shows: `source`, or the `source` of an extension (KHR_texture_basisu, …). */
function imageOf(def: GLTF.ITexture): number | undefined {
  if (def.source !== undefined) return def.source;
  for (const extension of Object.values(def.extensions ?? {})) {
    const source = (extension as { source?: unknown } | null)?.source;
    if (typeof source === 'number') return source;
  }
  return undefined;
}

/** A sampler as glTF-Transform writes it: filters when set, wraps always (REPEAT by default). */
function samplerKey(sampler: GLTF.ISampler): string {
  return JSON.stringify([
    sampler.magFilter || 0,
    sampler.minFilter || 0,
    sampler.wrapS ?? 10497,
    sampler.wrapT ?? 10497,
  ]);
}
