// Every index between top-level objects names an object that exists, and the objects a loader dereferences
// have the shape it expects.
import { readAccessor, type AccessorLayout } from './accessors';
import type { BufferData } from './buffers';
import {
  arrayAt,
  describe,
  fail,
  indexAt,
  isObject,
  list,
  numberAt,
  numbersAt,
  objectAt,
  oneOf,
  optIndex,
  reqIndex,
  type Json,
} from './json';

/**
 * Checks every mesh. `budget` bounds the bytes a loader copies for the primitives: an accessor counts once for
 * every primitive that reads it, since each primitive gets its own arrays (a 12 MB file whose one accessor
 * 2,000 primitives share expands to 24 GB).
 */
export function checkMeshes(
  root: Json,
  accessors: readonly AccessorLayout[],
  buffers: BufferData,
  budget: number,
): void {
  const materialCount = list(root, 'materials').length;
  // KHR_mesh_primitive_restart: the largest index value of strips, loops and fans restarts the primitive.
  const restartIndices = ((root.extensionsUsed as string[] | undefined) ?? []).includes('KHR_mesh_primitive_restart');
  // Index values checked once per accessor, vertex count and restart value, however many primitives share them.
  const checkedIndices = new Set<string>();
  const expansion = { bytes: 0, budget };
  list(root, 'meshes').forEach((mesh, m) => {
    const path = `meshes[${m}]`;
    const primitives = arrayAt(mesh.primitives, `${path}.primitives`);
    if (primitives.length === 0) fail('invalid', `${path}.primitives`, 'is empty');
    numbersAt(mesh, 'weights', path);
    let targetCount: number | undefined;
    primitives.forEach((value, p) => {
      const at = `${path}.primitives[${p}]`;
      const primitive = objectAt(value, at);
      const vertexCount = checkAttributes(primitive.attributes, accessors, `${at}.attributes`, undefined);
      countExpansion(primitive, accessors, expansion, at);
      if (primitive.indices !== undefined) {
        const a = indexAt(primitive.indices, accessors.length, `${at}.indices`, 'accessors');
        const layout = accessors[a];
        if (layout.type !== 'SCALAR' || ![5121, 5123, 5125].includes(layout.componentType)) {
          fail(
            'invalid',
            `${at}.indices`,
            `accessors[${a}] is ${layout.type} of componentType ${layout.componentType}, not unsigned integer scalars`,
          );
        }
        const restart =
          restartIndices && [2, 3, 5, 6].includes((primitive.mode as number | undefined) ?? 4)
            ? 2 ** (8 * layout.componentSize) - 1
            : -1;
        const key = `${a} ${vertexCount} ${restart}`;
        if (vertexCount !== undefined && !checkedIndices.has(key)) {
          checkIndexValues(layout, buffers, vertexCount, restart, `${at}.indices`);
          checkedIndices.add(key);
        }
      }
      if (primitive.targets === undefined && (targetCount ?? 0) > 0)
        fail('count-mismatch', `${at}.targets`, `is missing but primitives[0] has ${targetCount} morph targets`);
      targetCount ??= primitive.targets === undefined ? 0 : undefined;
      optIndex(primitive, 'material', materialCount, at, 'materials');
      oneOf(primitive, 'mode', [0, 1, 2, 3, 4, 5, 6], at);
      if (primitive.targets !== undefined) {
        const targets = arrayAt(primitive.targets, `${at}.targets`);
        targets.forEach((target, t) => checkAttributes(target, accessors, `${at}.targets[${t}]`, vertexCount));
        targetCount ??= targets.length;
        if (targets.length !== targetCount)
          fail(
            'count-mismatch',
            `${at}.targets`,
            `has ${targets.length} morph targets but primitives[0] has ${targetCount}`,
          );
        if (Array.isArray(mesh.weights) && mesh.weights.length !== targets.length) {
          fail(
            'count-mismatch',
            `${path}.weights`,
            `has ${mesh.weights.length} weights for ${targets.length} morph targets`,
          );
        }
      }
    });
  });
}

/**
 * Adds the bytes a primitive's accessors expand to (attributes, indices, morph targets; indices and attribute
 * maps must be valid already, targets are skipped when malformed: they are checked next).
 */
function countExpansion(
  primitive: Json,
  accessors: readonly AccessorLayout[],
  expansion: { bytes: number; readonly budget: number },
  path: string,
): void {
  const sizeOf = (index: unknown) => {
    const layout = typeof index === 'number' ? accessors[index] : undefined;
    return layout ? layout.count * layout.components * layout.componentSize : 0;
  };
  let bytes = sizeOf(primitive.indices);
  for (const index of Object.values(primitive.attributes as Json)) bytes += sizeOf(index);
  if (Array.isArray(primitive.targets))
    for (const target of primitive.targets)
      if (isObject(target)) for (const i of Object.values(target)) bytes += sizeOf(i);
  expansion.bytes += bytes;
  if (expansion.bytes > expansion.budget) {
    const mb = (n: number) => `${Math.round(n / 2 ** 20)} MB`;
    fail(
      'absurd-count',
      path,
      `the primitives up to here read ${mb(expansion.bytes)} of vertex data (an accessor counts once for each ` +
        `primitive that uses it), far beyond the ${mb(expansion.budget)} this file can back`,
    );
  }
}

/** Every vertex index of a primitive names a vertex: importers index attribute arrays with them. */
function checkIndexValues(
  layout: AccessorLayout,
  buffers: BufferData,
  vertexCount: number,
  restart: number,
  path: string,
): void {
  const indices = readAccessor(layout, buffers);
  if (!indices) return;
  for (let i = 0; i < indices.length; i++) {
    if (indices[i] >= vertexCount && indices[i] !== restart)
      fail('out-of-bounds', path, `index ${indices[i]} at position ${i} is not below the vertex count ${vertexCount}`);
  }
}

/** Accessor types of the standard vertex attributes (spec 3.7.2.1); morph targets carry VEC3 deltas. */
const ATTRIBUTE_TYPES: readonly [RegExp, readonly string[]][] = [
  [/^(POSITION|NORMAL)$/, ['VEC3']],
  [/^TANGENT$/, ['VEC4']],
  [/^TEXCOORD_\d+$/, ['VEC2']],
  [/^COLOR_\d+$/, ['VEC3', 'VEC4']],
  [/^(JOINTS|WEIGHTS)_\d+$/, ['VEC4']],
];
const TARGET_TYPES: readonly [RegExp, readonly string[]][] = [[/^(POSITION|NORMAL|TANGENT)$/, ['VEC3']]];

/** Checks an attribute (or morph target) map; all its accessors must have the same count, which it returns. */
function checkAttributes(
  value: unknown,
  accessors: readonly AccessorLayout[],
  path: string,
  expected: number | undefined,
): number | undefined {
  const attributes = objectAt(value, path);
  const types = expected === undefined ? ATTRIBUTE_TYPES : TARGET_TYPES;
  let count = expected;
  let first = '';
  for (const [name, index] of Object.entries(attributes)) {
    const at = `${path}.${name}`;
    const a = indexAt(index, accessors.length, at, 'accessors');
    const allowed = types.find(([pattern]) => pattern.test(name))?.[1];
    if (allowed && !allowed.includes(accessors[a].type))
      fail('invalid', at, `accessors[${a}] is ${accessors[a].type}, not ${allowed.join(' or ')}`);
    const n = accessors[a].count;
    if (count === undefined) {
      count = n;
      first = name;
    } else if (n !== count) {
      fail('count-mismatch', at, `has ${n} elements but ${first || 'POSITION'} has ${count}`);
    }
  }
  return count;
}

export function checkMaterials(root: Json): void {
  const sourced = texturesWithSource(root);
  list(root, 'materials').forEach((material, m) => {
    const path = `materials[${m}]`;
    oneOf(material, 'alphaMode', ['OPAQUE', 'MASK', 'BLEND'], path);
    numberAt(material, 'alphaCutoff', path, false);
    if (material.doubleSided !== undefined && typeof material.doubleSided !== 'boolean')
      fail('invalid', `${path}.doubleSided`, `must be a boolean, is ${describe(material.doubleSided)}`);
    numbersAt(material, 'emissiveFactor', path, 3);
    if (material.pbrMetallicRoughness !== undefined) {
      const pbr = objectAt(material.pbrMetallicRoughness, `${path}.pbrMetallicRoughness`);
      numbersAt(pbr, 'baseColorFactor', `${path}.pbrMetallicRoughness`, 4);
      numberAt(pbr, 'metallicFactor', `${path}.pbrMetallicRoughness`, false);
      numberAt(pbr, 'roughnessFactor', `${path}.pbrMetallicRoughness`, false);
    }
    checkTextureInfos(material, sourced, path, 0);
  });
}

/** Extensions that give a texture its image instead of `source`, when they are in `extensionsUsed`. */
const SOURCE_EXTENSIONS = ['KHR_texture_basisu', 'EXT_texture_webp', 'EXT_texture_avif'];

/** Per texture: whether it has an image for a loader to attach (a material naming one without crashes loaders). */
function texturesWithSource(root: Json): boolean[] {
  const used = new Set((root.extensionsUsed as string[] | undefined) ?? []);
  return list(root, 'textures').map((texture) => {
    if (texture.source !== undefined) return true;
    const extensions = isObject(texture.extensions) ? texture.extensions : {};
    return SOURCE_EXTENSIONS.some(
      (name) => used.has(name) && isObject(extensions[name]) && extensions[name].source !== undefined,
    );
  });
}

/**
 * Texture references sit in `…Texture` objects, in the core material and in material extensions alike
 * (clearcoatTexture, sheenColorTexture, diffuseTexture, …): each `index` must name a texture.
 */
function checkTextureInfos(obj: Json, sourced: readonly boolean[], path: string, depth: number): void {
  if (depth > 4) return; // textureInfo objects sit at most materials[i].extensions.EXT.someTexture deep
  for (const [key, value] of Object.entries(obj)) {
    if (!isObject(value) || key === 'extras') continue;
    const at = `${path}.${key}`;
    if (key.endsWith('Texture')) {
      const t = reqIndex(value, 'index', sourced.length, at, 'textures');
      if (!sourced[t]) fail('bad-reference', `${at}.index`, `names textures[${t}], which has no image source`);
      if (value.texCoord !== undefined && !(Number.isInteger(value.texCoord) && (value.texCoord as number) >= 0)) {
        fail('invalid', `${at}.texCoord`, `must be an integer ≥ 0, is ${describe(value.texCoord)}`);
      }
    } else {
      checkTextureInfos(value, sourced, at, depth + 1);
    }
  }
}

export function checkTextures(root: Json): void {
  const imageCount = list(root, 'images').length;
  const samplerCount = list(root, 'samplers').length;
  list(root, 'textures').forEach((texture, t) => {
    const path = `textures[${t}]`;
    optIndex(texture, 'source', imageCount, path, 'images');
    optIndex(texture, 'sampler', samplerCount, path, 'samplers');
    // KHR_texture_basisu, EXT_texture_webp, EXT_texture_avif carry their own image source.
    if (isObject(texture.extensions)) {
      for (const [name, ext] of Object.entries(texture.extensions)) {
        if (isObject(ext)) optIndex(ext, 'source', imageCount, `${path}.extensions.${name}`, 'images');
      }
    }
  });
}

export function checkCameras(root: Json): void {
  list(root, 'cameras').forEach((camera, c) => {
    const path = `cameras[${c}]`;
    const type = oneOf(camera, 'type', ['perspective', 'orthographic'], path);
    if (type === undefined) fail('invalid', `${path}.type`, 'is required');
    const at = `${path}.${type}`;
    const projection = objectAt(camera[type], at);
    if (type === 'perspective') {
      numberAt(projection, 'yfov', at, true);
      numberAt(projection, 'znear', at, true);
      numberAt(projection, 'zfar', at, false);
      numberAt(projection, 'aspectRatio', at, false);
    } else {
      for (const key of ['xmag', 'ymag', 'zfar', 'znear']) numberAt(projection, key, at, true);
    }
  });
}

export function checkNodes(root: Json): void {
  const nodeCount = list(root, 'nodes').length;
  const counts = {
    meshes: list(root, 'meshes').length,
    skins: list(root, 'skins').length,
    cameras: list(root, 'cameras').length,
  };
  list(root, 'nodes').forEach((node, n) => {
    const path = `nodes[${n}]`;
    if (node.children !== undefined) {
      arrayAt(node.children, `${path}.children`).forEach((child, i) =>
        indexAt(child, nodeCount, `${path}.children[${i}]`, 'nodes'),
      );
    }
    optIndex(node, 'mesh', counts.meshes, path, 'meshes');
    optIndex(node, 'skin', counts.skins, path, 'skins');
    optIndex(node, 'camera', counts.cameras, path, 'cameras');
    numbersAt(node, 'matrix', path, 16);
    numbersAt(node, 'translation', path, 3);
    numbersAt(node, 'rotation', path, 4);
    if (Array.isArray(node.rotation) && node.rotation.every((q) => q === 0))
      fail('invalid', `${path}.rotation`, 'is the zero quaternion');
    numbersAt(node, 'scale', path, 3);
    numbersAt(node, 'weights', path);
    if (Array.isArray(node.weights) && node.mesh !== undefined) {
      const targets = morphTargetCount(list(root, 'meshes')[node.mesh as number]);
      if (node.weights.length !== targets)
        fail(
          'count-mismatch',
          `${path}.weights`,
          `has ${node.weights.length} weights for ${targets} morph targets of meshes[${node.mesh as number}]`,
        );
    }
  });
}

/** Morph targets of a mesh (checked by checkMeshes to be the same in every primitive). */
export function morphTargetCount(mesh: Json): number {
  const targets = (mesh.primitives as Json[])[0].targets;
  return Array.isArray(targets) ? targets.length : 0;
}

export function checkSkins(root: Json, accessors: readonly AccessorLayout[], buffers: BufferData): void {
  const nodeCount = list(root, 'nodes').length;
  list(root, 'skins').forEach((skin, s) => {
    const path = `skins[${s}]`;
    const joints = arrayAt(skin.joints, `${path}.joints`);
    if (joints.length === 0) fail('invalid', `${path}.joints`, 'is empty');
    const seen = new Set<number>();
    joints.forEach((joint, j) => {
      const node = indexAt(joint, nodeCount, `${path}.joints[${j}]`, 'nodes');
      if (seen.has(node)) fail('bad-reference', `${path}.joints[${j}]`, `repeats nodes[${node}]`);
      seen.add(node);
    });
    optIndex(skin, 'skeleton', nodeCount, path, 'nodes');
    const ibm = optIndex(skin, 'inverseBindMatrices', accessors.length, path, 'accessors');
    if (ibm !== undefined) {
      const layout = accessors[ibm];
      const at = `${path}.inverseBindMatrices`;
      if (layout.type !== 'MAT4' || layout.componentType !== 5126)
        fail(
          'invalid',
          at,
          `accessors[${ibm}] is ${layout.type} of componentType ${layout.componentType}, not float MAT4`,
        );
      if (layout.count < joints.length)
        fail('count-mismatch', at, `accessors[${ibm}] has ${layout.count} matrices for ${joints.length} joints`);
      const matrices = readAccessor(layout, buffers);
      if (matrices) {
        for (let i = 0; i < matrices.length; i++) {
          if (!Number.isFinite(matrices[i])) fail('invalid', at, `matrix ${i >> 4} has the value ${matrices[i]}`);
        }
      }
    }
  });
}

/** Scenes list root nodes, each once. `parent` comes from checkHierarchy. */
export function checkScenes(root: Json, parent: Int32Array): void {
  const nodeCount = list(root, 'nodes').length;
  const scenes = list(root, 'scenes');
  scenes.forEach((scene, s) => {
    const path = `scenes[${s}]`;
    if (scene.nodes === undefined) return;
    const seen = new Set<number>();
    arrayAt(scene.nodes, `${path}.nodes`).forEach((value, i) => {
      const at = `${path}.nodes[${i}]`;
      const node = indexAt(value, nodeCount, at, 'nodes');
      if (parent[node] !== -1)
        fail('multiple-parents', at, `nodes[${node}] is a child of nodes[${parent[node]}], not a root`);
      if (seen.has(node)) fail('multiple-parents', at, `lists nodes[${node}] a second time`);
      seen.add(node);
    });
  });
  if (root.scene !== undefined) indexAt(root.scene, scenes.length, 'scene', 'scenes');
}
