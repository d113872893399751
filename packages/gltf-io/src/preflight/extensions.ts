// Required extensions must be ones the importer reads; extension data glTF-Transform dereferences must point
// at objects that exist.
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import type { BufferData } from './buffers';
import { arrayAt, fail, indexAt, intAt, isObject, list, objectAt, oneOf, reqIndex, type Json } from './json';

/**
 * Extensions glTF-Transform knows but cannot read here: Draco and meshopt decode with a codec (draco3d,
 * meshoptimizer) the importer must register; float16 accessors need Float16Array, which Node 20 lacks.
 */
const NEEDS_RUNTIME = new Set([
  'KHR_draco_mesh_compression',
  'EXT_meshopt_compression',
  ...(typeof (globalThis as { Float16Array?: unknown }).Float16Array === 'function' ? [] : ['KHR_accessor_float16']),
]);

const KNOWN_TO_GLTF_TRANSFORM: ReadonlySet<string> = new Set(
  ALL_EXTENSIONS.map((extension) => extension.EXTENSION_NAME),
);

/** Extensions glTF-Transform reads without extra dependencies. */
export const SUPPORTED_EXTENSIONS: ReadonlySet<string> = new Set(
  [...KNOWN_TO_GLTF_TRANSFORM].filter((name) => !NEEDS_RUNTIME.has(name)),
);

/**
 * Required extensions must be supported. So must used ones that glTF-Transform knows: it runs their readers
 * whenever they are listed in `extensionsUsed`, and without their codec those readers throw.
 */
export function checkRequiredExtensions(root: Json, supported: ReadonlySet<string>): void {
  (root.extensionsRequired as string[] | undefined)?.forEach((name, i) => {
    if (!supported.has(name))
      fail('unsupported-extension', `extensionsRequired[${i}]`, `"${name}" is required but not supported`);
  });
  (root.extensionsUsed as string[] | undefined)?.forEach((name, i) => {
    if (KNOWN_TO_GLTF_TRANSFORM.has(name) && !supported.has(name)) {
      fail(
        'unsupported-extension',
        `extensionsUsed[${i}]`,
        `"${name}" is used but cannot be read here (it needs a decoder or a runtime feature that is missing)`,
      );
    }
  });
}

/** Index references inside the extensions glTF-Transform reads when they are in `extensionsUsed`. */
export function checkExtensionReferences(root: Json): void {
  const used = new Set((root.extensionsUsed as string[] | undefined) ?? []);
  const rootExtensions = isObject(root.extensions) ? root.extensions : {};
  const nodes = list(root, 'nodes');

  if (used.has('KHR_lights_punctual')) {
    const lights = isObject(rootExtensions.KHR_lights_punctual) ? rootExtensions.KHR_lights_punctual.lights : undefined;
    const lightCount = lights === undefined ? 0 : arrayAt(lights, 'extensions.KHR_lights_punctual.lights').length;
    nodes.forEach((node, n) => {
      const ext = isObject(node.extensions) ? node.extensions.KHR_lights_punctual : undefined;
      if (ext !== undefined)
        indexAt(
          objectAt(ext, `nodes[${n}].extensions.KHR_lights_punctual`).light,
          lightCount,
          `nodes[${n}].extensions.KHR_lights_punctual.light`,
          'lights',
        );
    });
  }

  if (used.has('EXT_mesh_gpu_instancing')) {
    const accessorCount = list(root, 'accessors').length;
    nodes.forEach((node, n) => {
      const ext = isObject(node.extensions) ? node.extensions.EXT_mesh_gpu_instancing : undefined;
      if (ext === undefined) return;
      const path = `nodes[${n}].extensions.EXT_mesh_gpu_instancing.attributes`;
      for (const [name, index] of Object.entries(
        objectAt(objectAt(ext, path.replace(/\.attributes$/, '')).attributes, path),
      )) {
        indexAt(index, accessorCount, `${path}.${name}`, 'accessors');
      }
    });
  }

  if (used.has('KHR_xmp_json_ld')) checkXmpPackets(root, rootExtensions);
  if (used.has('EXT_structural_metadata')) checkStructuralMetadata(root, rootExtensions);
  if (used.has('EXT_mesh_features')) checkMeshFeatures(root, rootExtensions);

  if (used.has('KHR_materials_variants')) {
    const variants = isObject(rootExtensions.KHR_materials_variants)
      ? rootExtensions.KHR_materials_variants.variants
      : undefined;
    const variantCount =
      variants === undefined ? 0 : arrayAt(variants, 'extensions.KHR_materials_variants.variants').length;
    const materialCount = list(root, 'materials').length;
    list(root, 'meshes').forEach((mesh, m) => {
      (mesh.primitives as Json[]).forEach((primitive, p) => {
        const ext = isObject(primitive.extensions) ? primitive.extensions.KHR_materials_variants : undefined;
        if (ext === undefined) return;
        const path = `meshes[${m}].primitives[${p}].extensions.KHR_materials_variants`;
        arrayAt(objectAt(ext, path).mappings, `${path}.mappings`).forEach((value, i) => {
          const mapping = objectAt(value, `${path}.mappings[${i}]`);
          indexAt(mapping.material, materialCount, `${path}.mappings[${i}].material`, 'materials');
          arrayAt(mapping.variants, `${path}.mappings[${i}].variants`).forEach((v, j) =>
            indexAt(v, variantCount, `${path}.mappings[${i}].variants[${j}]`, 'variants'),
          );
        });
      });
    });
  }
}

const XMP = 'KHR_xmp_json_ld';

/** KHR_xmp_json_ld: packets at the root, referenced by index from the asset and from any object. */
function checkXmpPackets(root: Json, rootExtensions: Json): void {
  const ext = rootExtensions[XMP] === undefined ? {} : objectAt(rootExtensions[XMP], `extensions.${XMP}`);
  const packets = ext.packets === undefined ? [] : arrayAt(ext.packets, `extensions.${XMP}.packets`);
  packets.forEach((packet, i) => objectAt(packet, `extensions.${XMP}.packets[${i}]`));
  const checkRef = (obj: Json, path: string) => {
    const ref = isObject(obj.extensions) ? obj.extensions[XMP] : undefined;
    if (ref !== undefined)
      indexAt(
        objectAt(ref, `${path}.extensions.${XMP}`).packet,
        packets.length,
        `${path}.extensions.${XMP}.packet`,
        'packets',
      );
  };
  checkRef(root.asset as Json, 'asset');
  for (const key of [
    'nodes',
    'meshes',
    'materials',
    'textures',
    'images',
    'animations',
    'scenes',
    'skins',
    'cameras',
    'accessors',
  ]) {
    list(root, key).forEach((obj, i) => checkRef(obj, `${key}[${i}]`));
  }
}

const METADATA = 'EXT_structural_metadata';

/** EXT_structural_metadata: the tables and textures glTF-Transform dereferences while reading. */
function checkStructuralMetadata(root: Json, rootExtensions: Json): void {
  const at = `extensions.${METADATA}`;
  const ext = objectAt(rootExtensions[METADATA], at);
  const viewCount = list(root, 'bufferViews').length;
  const textureCount = list(root, 'textures').length;
  if (ext.schema !== undefined) {
    const schema = objectAt(ext.schema, `${at}.schema`);
    for (const key of ['classes', 'enums']) {
      if (schema[key] === undefined) continue;
      for (const [name, def] of Object.entries(objectAt(schema[key], `${at}.schema.${key}`))) {
        const item = objectAt(def, `${at}.schema.${key}.${name}`);
        if (key === 'classes' && item.properties !== undefined) {
          for (const [p, prop] of Object.entries(objectAt(item.properties, `${at}.schema.classes.${name}.properties`)))
            objectAt(prop, `${at}.schema.classes.${name}.properties.${p}`);
        }
        if (key === 'enums' && item.values !== undefined) {
          arrayAt(item.values, `${at}.schema.enums.${name}.values`).forEach((v, i) =>
            objectAt(v, `${at}.schema.enums.${name}.values[${i}]`),
          );
        }
      }
    }
  }
  const tables = optionalObjects(ext, 'propertyTables', at);
  tables.forEach((table, t) => {
    const path = `${at}.propertyTables[${t}]`;
    for (const [name, def] of Object.entries(
      table.properties === undefined ? {} : objectAt(table.properties, `${path}.properties`),
    )) {
      const prop = objectAt(def, `${path}.properties.${name}`);
      indexAt(prop.values, viewCount, `${path}.properties.${name}.values`, 'bufferViews');
      for (const key of ['arrayOffsets', 'stringOffsets']) {
        if (prop[key] !== undefined) indexAt(prop[key], viewCount, `${path}.properties.${name}.${key}`, 'bufferViews');
      }
    }
  });
  const textures = optionalObjects(ext, 'propertyTextures', at);
  textures.forEach((texture, t) => {
    const path = `${at}.propertyTextures[${t}]`;
    for (const [name, def] of Object.entries(
      texture.properties === undefined ? {} : objectAt(texture.properties, `${path}.properties`),
    )) {
      indexAt(
        objectAt(def, `${path}.properties.${name}`).index,
        textureCount,
        `${path}.properties.${name}.index`,
        'textures',
      );
    }
  });
  const attributes = optionalObjects(ext, 'propertyAttributes', at);
  forEachPrimitiveExtension(root, METADATA, (prim, path) => {
    for (const [key, count] of [
      ['propertyTextures', textures.length],
      ['propertyAttributes', attributes.length],
    ] as const) {
      if (prim[key] === undefined) continue;
      arrayAt(prim[key], `${path}.${key}`).forEach((v, i) => indexAt(v, count, `${path}.${key}[${i}]`, `${at}.${key}`));
    }
  });
}

/** EXT_mesh_features: feature ID textures need an image, property tables must exist. */
function checkMeshFeatures(root: Json, rootExtensions: Json): void {
  const textures = list(root, 'textures');
  const metadata = isObject(rootExtensions[METADATA]) ? rootExtensions[METADATA] : {};
  const tableCount = Array.isArray(metadata.propertyTables) ? metadata.propertyTables.length : 0;
  forEachPrimitiveExtension(root, 'EXT_mesh_features', (ext, path) => {
    optionalObjects(ext, 'featureIds', path).forEach((featureId, f) => {
      const at = `${path}.featureIds[${f}]`;
      if (featureId.texture !== undefined) {
        const t = indexAt(
          objectAt(featureId.texture, `${at}.texture`).index,
          textures.length,
          `${at}.texture.index`,
          'textures',
        );
        if (textures[t].source === undefined)
          fail('bad-reference', `${at}.texture.index`, `names textures[${t}], which has no image source`);
      }
      if (featureId.propertyTable !== undefined)
        indexAt(featureId.propertyTable, tableCount, `${at}.propertyTable`, `extensions.${METADATA}.propertyTables`);
    });
  });
}

function optionalObjects(obj: Json, key: string, path: string): Json[] {
  if (obj[key] === undefined) return [];
  return arrayAt(obj[key], `${path}.${key}`).map((item, i) => objectAt(item, `${path}.${key}[${i}]`));
}

function forEachPrimitiveExtension(root: Json, name: string, visit: (ext: Json, path: string) => void): void {
  list(root, 'meshes').forEach((mesh, m) => {
    (mesh.primitives as Json[]).forEach((primitive, p) => {
      const ext = isObject(primitive.extensions) ? primitive.extensions[name] : undefined;
      const path = `meshes[${m}].primitives[${p}].extensions.${name}`;
      if (ext !== undefined) visit(objectAt(ext, path), path);
    });
  });
}

const MESHOPT = 'EXT_meshopt_compression';
const MESHOPT_MODES = ['ATTRIBUTES', 'TRIANGLES', 'INDICES'] as const;
const MESHOPT_FILTERS = ['NONE', 'OCTAHEDRAL', 'QUATERNION', 'EXPONENTIAL', 'COLOR'] as const;

/**
 * EXT_meshopt_compression: each compressed bufferView reads its compressed bytes from a buffer that has them,
 * and decodes to exactly its own byteLength (`count × byteStride`) with a stride the decoder accepts. The
 * decoded sizes add up against the same budget as the accessors, since the fallback buffer that declares them
 * has no bytes to bound them.
 */
export function checkMeshopt(root: Json, buffers: BufferData, budget: number): void {
  if (!((root.extensionsUsed as string[] | undefined) ?? []).includes(MESHOPT)) return;
  const bufferDefs = list(root, 'buffers');
  let decoded = 0;
  list(root, 'bufferViews').forEach((view, v) => {
    const value = isObject(view.extensions) ? view.extensions[MESHOPT] : undefined;
    if (value === undefined) return;
    const path = `bufferViews[${v}].extensions.${MESHOPT}`;
    const ext = objectAt(value, path);
    const b = reqIndex(ext, 'buffer', bufferDefs.length, path, 'buffers');
    const data = buffers[b];
    if (!data) fail('invalid', `${path}.buffer`, `names buffers[${b}], which has no bytes (a fallback buffer)`);
    const byteOffset = intAt(ext, 'byteOffset', path, 0);
    const byteLength = intAt(ext, 'byteLength', path, undefined, 1);
    if (byteOffset + byteLength > data.length)
      fail('out-of-bounds', path, `reads ${byteOffset + byteLength - data.length} bytes past the end of buffers[${b}]`);
    const stride = intAt(ext, 'byteStride', path, undefined, 1);
    const count = intAt(ext, 'count', path, undefined, 1);
    const mode = oneOf(ext, 'mode', MESHOPT_MODES, path);
    if (mode === undefined) fail('invalid', `${path}.mode`, 'is required');
    const filter = oneOf(ext, 'filter', MESHOPT_FILTERS, path) ?? 'NONE';
    const strideOk = mode === 'ATTRIBUTES' ? stride % 4 === 0 && stride <= 256 : stride === 2 || stride === 4;
    if (!strideOk) fail('invalid', `${path}.byteStride`, `${stride} is not a byte stride meshopt ${mode} can decode`);
    if (mode === 'TRIANGLES' && count % 3 !== 0)
      fail('invalid', `${path}.count`, `${count} is not a whole number of triangles`);
    if (filter !== 'NONE' && mode !== 'ATTRIBUTES')
      fail('invalid', `${path}.filter`, `${filter} applies to ATTRIBUTES only, not ${mode}`);
    const filterStrideOk =
      filter === 'OCTAHEDRAL'
        ? stride === 4 || stride === 8
        : filter === 'QUATERNION'
          ? stride === 8
          : filter === 'COLOR'
            ? stride === 4 || stride === 8
            : true;
    if (!filterStrideOk)
      fail('invalid', `${path}.byteStride`, `${stride} is not a byte stride the ${filter} filter decodes`);
    if (count * stride !== view.byteLength)
      fail(
        'count-mismatch',
        path,
        `decodes ${count} × ${stride} bytes, but bufferViews[${v}] is ${view.byteLength as number} bytes`,
      );
    decoded += count * stride;
    if (decoded > budget)
      fail('absurd-count', path, `decodes ${count * stride} bytes, far beyond the ${budget} bytes this file can back`);
  });
}

/** The part of meshoptimizer's MeshoptDecoder the preflight uses (synchronous once `ready` resolved). */
export interface MeshoptDecoderLike {
  decodeGltfBuffer(
    target: Uint8Array,
    count: number,
    size: number,
    source: Uint8Array,
    mode: string,
    filter?: string,
  ): void;
}

/**
 * The file's buffers with every meshopt fallback buffer filled by decoding its compressed views, so that the
 * value checks (joints, weights, indices, keyframes) read meshopt data as they read any other. Runs after
 * checkMeshopt; the decoded extent of each fallback buffer is bounded by the same budget.
 */
export function decodeMeshopt(
  root: Json,
  buffers: BufferData,
  decoder: MeshoptDecoderLike,
  budget: number,
): BufferData {
  const views = list(root, 'bufferViews');
  const decoded = buffers.slice();
  let allocated = 0;
  for (const [b, data] of buffers.entries()) {
    if (data) continue;
    let extent = 0;
    for (const view of views)
      if (view.buffer === b)
        extent = Math.max(extent, ((view.byteOffset as number | undefined) ?? 0) + (view.byteLength as number));
    allocated += extent;
    if (allocated > budget)
      fail(
        'absurd-count',
        `buffers[${b}]`,
        `its views reach byte ${extent}, far beyond the ${budget} bytes this file can back`,
      );
    decoded[b] = new Uint8Array(extent);
  }
  views.forEach((view, v) => {
    const ext = isObject(view.extensions) ? (view.extensions[MESHOPT] as Json | undefined) : undefined;
    const target = decoded[view.buffer as number];
    if (!ext || buffers[view.buffer as number] || !target) return;
    const offset = (ext.byteOffset as number | undefined) ?? 0;
    const source = buffers[ext.buffer as number]!.subarray(offset, offset + (ext.byteLength as number));
    const start = (view.byteOffset as number | undefined) ?? 0;
    try {
      decoder.decodeGltfBuffer(
        target.subarray(start, start + (view.byteLength as number)),
        ext.count as number,
        ext.byteStride as number,
        source,
        ext.mode as string,
        ext.filter as string | undefined,
      );
    } catch (error) {
      fail(
        'invalid',
        `bufferViews[${v}].extensions.${MESHOPT}`,
        `compressed data does not decode (${(error as Error).message})`,
      );
    }
  });
  return decoded;
}
