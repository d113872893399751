import { Primitive as GltfPrimitive, type Mesh as GltfMesh, type Accessor } from '@gltf-transform/core';
import type { Mesh, MorphTarget, Primitive, SkinWeights } from '@bonework/skeleton';
import { readFloats, readUint32 } from './accessors';
import { toTriangleList } from './shared';

export interface MeshMapping {
  readonly mesh: Mesh;
  /** Model primitive index → glTF primitive index (points and lines are not in the model). */
  readonly primitiveOf: readonly number[];
}

export interface MeshContext {
  readonly materialIndex: (primitive: GltfPrimitive) => number;
  readonly warn: (message: string) => void;
}

const { Mode } = GltfPrimitive;

export function importMesh(mesh: GltfMesh, meshIndex: number, context: MeshContext): MeshMapping {
  const primitives: Primitive[] = [];
  const primitiveOf: number[] = [];
  mesh.listPrimitives().forEach((primitive, primitiveIndex) => {
    const where = `meshes[${meshIndex}].primitives[${primitiveIndex}]`;
    const mode = primitive.getMode();
    if (mode !== Mode.TRIANGLES && mode !== Mode.TRIANGLE_STRIP && mode !== Mode.TRIANGLE_FAN) {
      context.warn(`${where}: mode ${mode} (points or lines) is not editable; it is kept unchanged on export`);
      return;
    }
    const position = primitive.getAttribute('POSITION');
    if (!position) {
      context.warn(`${where}: no POSITION; it is kept unchanged on export`);
      return;
    }
    primitives.push(importPrimitive(primitive, position, mode, where, context));
    primitiveOf.push(primitiveIndex);
  });
  const targetCount = primitives.reduce((n, p) => Math.max(n, p.morphTargets.length), 0);
  const weights = mesh.getWeights();
  const morphWeights = Array.from({ length: targetCount }, (_, i) => weights[i] ?? 0);
  return { mesh: { name: mesh.getName(), primitives, morphWeights }, primitiveOf };
}

function importPrimitive(
  primitive: GltfPrimitive,
  position: Accessor,
  mode: number,
  where: string,
  context: MeshContext,
): Primitive {
  const vertexCount = position.getCount();
  const normal = primitive.getAttribute('NORMAL');
  const uv = primitive.getAttribute('TEXCOORD_0');
  const indexAccessor = primitive.getIndices();
  let indices = indexAccessor ? readUint32(indexAccessor) : null;
  if (mode !== Mode.TRIANGLES) indices = toTriangleList(indices, vertexCount, mode);
  if (primitive.getAttribute('JOINTS_2') || primitive.getAttribute('WEIGHTS_2')) {
    context.warn(`${where}: more than 8 influences per vertex; only JOINTS_0/1 and WEIGHTS_0/1 are used`);
  }
  return {
    vertexCount,
    positions: readFloats(position),
    normals: normal ? readFloats(normal) : null,
    uvs: uv ? readFloats(uv) : null,
    indices,
    skin: readSkinWeights(primitive, vertexCount),
    morphTargets: primitive.listTargets().map((target): MorphTarget => {
      const dp = target.getAttribute('POSITION');
      const dn = target.getAttribute('NORMAL');
      return { positions: dp ? readFloats(dp) : null, normals: dn ? readFloats(dn) : null };
    }),
    material: context.materialIndex(primitive),
  };
}

/** JOINTS_0/WEIGHTS_0 (and _1) → 4 or 8 influences per vertex, interleaved per vertex. */
function readSkinWeights(primitive: GltfPrimitive, vertexCount: number): SkinWeights | null {
  const j0 = primitive.getAttribute('JOINTS_0');
  const w0 = primitive.getAttribute('WEIGHTS_0');
  if (!j0 || !w0) return null;
  const j1 = primitive.getAttribute('JOINTS_1');
  const w1 = primitive.getAttribute('WEIGHTS_1');
  const sets =
    j1 && w1
      ? [
          [j0, w0],
          [j1, w1],
        ]
      : [[j0, w0]];
  const influences = sets.length === 2 ? 8 : 4;
  const joints = new Uint16Array(vertexCount * influences);
  const weights = new Float32Array(vertexCount * influences);
  sets.forEach(([jointAccessor, weightAccessor], set) => {
    const js = jointAccessor.getArray()!;
    const ws = readFloats(weightAccessor);
    for (let v = 0; v < vertexCount; v++) {
      for (let k = 0; k < 4; k++) {
        joints[v * influences + set * 4 + k] = js[v * 4 + k];
        weights[v * influences + set * 4 + k] = ws[v * 4 + k];
      }
    }
  });
  return { influences, joints, weights };
}
