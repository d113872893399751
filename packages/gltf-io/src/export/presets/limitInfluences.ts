// Influences limited for an engine (4 per vertex), with what that changes said before anything is written:
// the largest distance a vertex moves between the file's weights and the limited ones, at the rest pose and
// at five times of every clip, as a share of the model's size. Over the tolerance asked for, an ExportError.
import { limitInfluences, RigRuntime, type Mesh, type RigDocument } from '@bonework/skeleton';
import { ExportError } from './exportError';

export interface InfluenceChange {
  readonly mesh: string;
  readonly vertices: number;
  /** Vertices whose weights changed. */
  readonly changed: number;
  /** The largest move of a vertex, as a share of the bounding-box diagonal, and when. */
  readonly worst: number;
  readonly at: string;
}

const FRACTIONS = [0.1, 0.3, 0.5, 0.7, 0.9];

export function limitTo(
  doc: RigDocument,
  count: 4,
  options: { readonly tolerance?: number; readonly warn: (message: string) => void },
): { document: RigDocument; changes: InfluenceChange[] } {
  const over = doc.meshes.map((mesh) => mesh.primitives.some((p) => p.skin !== null && p.skin.influences > count));
  if (!over.includes(true)) return { document: doc, changes: [] };
  const changedPerMesh = new Map<number, number>();
  const meshes: Mesh[] = doc.meshes.map((mesh, m) => {
    if (!over[m]) return mesh;
    let changed = 0;
    const primitives = mesh.primitives.map((p) => {
      if (!p.skin || p.skin.influences <= count) return p;
      const skin = p.skin;
      for (let v = 0; v < p.vertexCount; v++)
        for (let k = count; k < skin.influences; k++)
          if (skin.weights[v * skin.influences + k] > 0) {
            changed++;
            break;
          }
      return { ...p, skin: limitInfluences(skin, count) };
    });
    changedPerMesh.set(m, changed);
    return { ...mesh, primitives };
  });
  const limited = { ...doc, meshes };
  const changes = measure(doc, limited, over).map((c) => ({ ...c, changed: changedPerMesh.get(c.index) ?? 0 }));
  for (const c of changes) {
    const text = `mesh "${c.mesh}": influences limited to ${count} and renormalized; ${c.changed} of ${c.vertices} vertices lose weight, moving by up to ${c.worst.toExponential(1)} of the model's size (${c.at})`;
    if (options.tolerance !== undefined && c.worst > options.tolerance)
      throw new ExportError(
        'influence-loss',
        `mesh "${c.mesh}"`,
        `${text.slice(text.indexOf(': ') + 2)}, more than the ${options.tolerance} allowed`,
      );
    options.warn(text);
  }
  return { document: limited, changes };
}

function measure(before: RigDocument, after: RigDocument, over: readonly boolean[]) {
  const a = new RigRuntime(before);
  const b = new RigRuntime(after);
  const times: { clip: number | null; time: number; label: string }[] = [{ clip: null, time: 0, label: 'rest pose' }];
  before.clips.forEach((clip, c) =>
    FRACTIONS.forEach((f) =>
      times.push({
        clip: c,
        time: clip.duration * f,
        label: `clip "${clip.name}" at ${(clip.duration * f).toFixed(2)} s`,
      }),
    ),
  );
  const results = new Map<
    number,
    { index: number; mesh: string; vertices: number; worst: number; at: string; diagonal: number }
  >();
  before.instances.forEach((instance, i) => {
    if (!over[instance.mesh] || instance.skin < 0) return;
    const mesh = before.meshes[instance.mesh];
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (const p of mesh.primitives)
      for (let v = 0; v < p.positions.length; v++) {
        min[v % 3] = Math.min(min[v % 3], p.positions[v]);
        max[v % 3] = Math.max(max[v % 3], p.positions[v]);
      }
    const diagonal = Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) || 1;
    results.set(i, {
      index: instance.mesh,
      mesh: mesh.name || `meshes[${instance.mesh}]`,
      vertices: mesh.primitives.reduce((n, p) => n + p.vertexCount, 0),
      worst: 0,
      at: 'rest pose',
      diagonal,
    });
  });
  for (const { clip, time, label } of times) {
    a.evaluate(clip, time);
    b.evaluate(clip, time);
    for (const [i, r] of results) {
      before.meshes[before.instances[i].mesh].primitives.forEach((p, k) => {
        const pa = new Float32Array(3 * p.vertexCount);
        const pb = new Float32Array(3 * p.vertexCount);
        a.skinPrimitive(i, k, pa, null);
        b.skinPrimitive(i, k, pb, null);
        for (let v = 0; v < pa.length; v += 3) {
          const d = Math.hypot(pa[v] - pb[v], pa[v + 1] - pb[v + 1], pa[v + 2] - pb[v + 2]) / r.diagonal;
          if (d > r.worst) {
            r.worst = d;
            r.at = label;
          }
        }
      });
    }
  }
  return [...results.values()];
}
