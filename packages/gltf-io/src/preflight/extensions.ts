// Required extensions must be ones the importer reads; extension data glTF-Transform dereferences must point
// at objects that exist.
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { arrayAt, fail, indexAt, isObject, list, objectAt, type Json } from './json';

/** These decode geometry with a codec (draco3d, meshoptimizer) the importer must register explicitly. */
const NEEDS_DECODER = new Set(['KHR_draco_mesh_compression', 'EXT_meshopt_compression']);

/** Extensions glTF-Transform reads without extra dependencies. */
export const SUPPORTED_EXTENSIONS: ReadonlySet<string> = new Set(
  ALL_EXTENSIONS.map((extension) => extension.EXTENSION_NAME).filter((name) => !NEEDS_DECODER.has(name)),
);

export function checkRequiredExtensions(root: Json, supported: ReadonlySet<string>): void {
  (root.extensionsRequired as string[] | undefined)?.forEach((name, i) => {
    if (!supported.has(name)) fail('unsupported-extension', `extensionsRequired[${i}]`, `"${name}" is required but not supported`);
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
      if (ext !== undefined) indexAt(objectAt(ext, `nodes[${n}].extensions.KHR_lights_punctual`).light, lightCount, `nodes[${n}].extensions.KHR_lights_punctual.light`, 'lights');
    });
  }

  if (used.has('EXT_mesh_gpu_instancing')) {
    const accessorCount = list(root, 'accessors').length;
    nodes.forEach((node, n) => {
      const ext = isObject(node.extensions) ? node.extensions.EXT_mesh_gpu_instancing : undefined;
      if (ext === undefined) return;
      const path = `nodes[${n}].extensions.EXT_mesh_gpu_instancing.attributes`;
      for (const [name, index] of Object.entries(objectAt(objectAt(ext, path.replace(/\.attributes$/, '')).attributes, path))) {
        indexAt(index, accessorCount, `${path}.${name}`, 'accessors');
      }
    });
  }

  if (used.has('KHR_materials_variants')) {
    const variants = isObject(rootExtensions.KHR_materials_variants) ? rootExtensions.KHR_materials_variants.variants : undefined;
    const variantCount = variants === undefined ? 0 : arrayAt(variants, 'extensions.KHR_materials_variants.variants').length;
    const materialCount = list(root, 'materials').length;
    list(root, 'meshes').forEach((mesh, m) => {
      (mesh.primitives as Json[]).forEach((primitive, p) => {
        const ext = isObject(primitive.extensions) ? primitive.extensions.KHR_materials_variants : undefined;
        if (ext === undefined) return;
        const path = `meshes[${m}].primitives[${p}].extensions.KHR_materials_variants`;
        arrayAt(objectAt(ext, path).mappings, `${path}.mappings`).forEach((value, i) => {
          const mapping = objectAt(value, `${path}.mappings[${i}]`);
          indexAt(mapping.material, materialCount, `${path}.mappings[${i}].material`, 'materials');
          arrayAt(mapping.variants, `${path}.mappings[${i}].variants`).forEach((v, j) => indexAt(v, variantCount, `${path}.mappings[${i}].variants[${j}]`, 'variants'));
        });
      });
    });
  }
}
