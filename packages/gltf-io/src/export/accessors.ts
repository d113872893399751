import { Accessor, type Buffer, type Document, type TypedArray } from '@gltf-transform/core';
import type { SkinWeights } from '@bonework/skeleton';

type AccessorType = 'SCALAR' | 'VEC2' | 'VEC3' | 'VEC4' | 'MAT4';

/** Creates accessors in the document's one buffer (created when missing). */
export class AccessorWriter {
  private buffer: Buffer | null = null;
  constructor(private readonly gltf: Document) {}

  floats(array: Float32Array, type: AccessorType): Accessor {
    return this.create(array.slice(), type);
  }

  /** Triangle indices as 16 bits when they fit (65535 is the primitive-restart value, so it is avoided). */
  indices(indices: Uint32Array, vertexCount: number): Accessor {
    const array = vertexCount < 65535 ? Uint16Array.from(indices) : indices.slice();
    return this.create(array, 'SCALAR');
  }

  /** JOINTS_n / WEIGHTS_n pairs: set 0 holds slots 0-3 of each vertex, set 1 slots 4-7. */
  skinSet(weights: SkinWeights, set: 0 | 1): { joints: Accessor; weights: Accessor } {
    const n = weights.joints.length / weights.influences;
    const js = new Uint16Array(n * 4);
    const ws = new Float32Array(n * 4);
    let maxJoint = 0;
    for (let v = 0; v < n; v++) {
      for (let k = 0; k < 4; k++) {
        const from = v * weights.influences + set * 4 + k;
        const w = weights.weights[from];
        // A zero weight says nothing about its joint: write 0 so no joint index repeats within a vertex.
        js[v * 4 + k] = w > 0 ? weights.joints[from] : 0;
        ws[v * 4 + k] = w;
        maxJoint = Math.max(maxJoint, js[v * 4 + k]);
      }
    }
    return {
      joints: this.create(maxJoint < 256 ? Uint8Array.from(js) : js, 'VEC4'),
      weights: this.create(ws, 'VEC4'),
    };
  }

  private create(array: TypedArray, type: AccessorType): Accessor {
    this.buffer ??= this.gltf.getRoot().listBuffers()[0] ?? this.gltf.createBuffer();
    return this.gltf.createAccessor().setType(type).setArray(array).setBuffer(this.buffer);
  }
}

/** Disposes the accessors no property uses anymore (only the ones export replaced, never the file's own). */
export function disposeUnused(accessors: Iterable<Accessor | null>): void {
  for (const accessor of new Set(accessors)) {
    if (!accessor || accessor.isDisposed()) continue;
    if (accessor.listParents().every((parent) => parent.propertyType === 'Root')) accessor.dispose();
  }
}

export { Accessor };
