// Where the vertices a weight report line selected are drawn: their posed world positions, as the renderer's
// vertex marks (small dots over the mesh). Posed on the CPU for the selected primitives only, again whenever the
// pose drawn changes (so the dots follow the clip), not on every frame; capped, since each is one instanced sphere.
import type { RigDocument, RigRuntime } from '@bonework/skeleton';
import type { VertexSelection } from './paintSettings';

/** More marks than this are thinned evenly: a few thousand dots already show where a line's vertices are. */
export const MAX_MARKS = 4000;

export function vertexMarksOf(
  rig: RigDocument,
  runtime: RigRuntime,
  selection: VertexSelection,
  method: 'linear' | 'dualQuaternion',
): Float32Array {
  const step = Math.max(1, Math.ceil(selection.count / MAX_MARKS));
  const out: number[] = [];
  let seen = 0;
  for (const part of selection.parts) {
    const prim = rig.meshes[part.mesh]?.primitives[part.primitive];
    if (!prim || !rig.instances[part.instance]) continue;
    const posed = new Float32Array(prim.positions.length);
    runtime.skinPrimitive(part.instance, part.primitive, posed, null, method);
    for (const v of part.vertices) {
      if (seen++ % step !== 0 || v >= prim.vertexCount) continue;
      out.push(posed[3 * v], posed[3 * v + 1], posed[3 * v + 2]);
    }
  }
  return Float32Array.from(out);
}

/**
 * The marks of the last frame, kept while the document, selection and skinning stay the same and the pose is
 * made from the same things (`posedBy`: clip, time, layers, hand-set pose: what the session poses from).
 */
export class VertexMarks {
  private key: readonly unknown[] = [];
  private marks: Float32Array = new Float32Array(0);

  update(
    rig: RigDocument,
    runtime: RigRuntime,
    selection: VertexSelection,
    method: 'linear' | 'dualQuaternion',
    posedBy: readonly unknown[],
  ): Float32Array {
    const key = [rig, runtime, selection, method, ...posedBy];
    if (key.length !== this.key.length || key.some((k, i) => k !== this.key[i])) {
      this.key = key;
      this.marks = vertexMarksOf(rig, runtime, selection, method);
    }
    return this.marks;
  }
}
