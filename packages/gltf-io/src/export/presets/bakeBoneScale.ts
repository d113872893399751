// Bone scale baked out (Unity's and Unreal's importers, and VRM, expect bones at scale 1): a uniform scale that
// no clip animates is moved into the translations below it (rest and keys) and into the inverse binds, so every
// skinned and rigid vertex stays where it was at every time. With k the product of the baked scales from the
// root down, a bone's new world is its old world · 1/k: the local translation becomes k(parent) · t and the
// inverse bind k · IBM. Non-uniform or animated scale cannot be moved without shearing or resampling the
// children: it stays, with a warning.
import type { Bone, Clip, Mesh, MeshInstance, RigDocument, Track } from '@bonework/skeleton';

const EPS = 1e-6;

function uniform(scale: readonly number[]): number | null {
  const [x, y, z] = scale;
  return Math.abs(x - y) <= EPS * Math.abs(x) && Math.abs(x - z) <= EPS * Math.abs(x) && x > 0 ? x : null;
}

/** Whether every key of a scale track equals `rest` (the clip does not animate the scale). */
function holdsRest(track: Track, rest: readonly number[]): boolean {
  const step = track.interpolation === 'CUBICSPLINE' ? 9 : 3;
  const offset = track.interpolation === 'CUBICSPLINE' ? 3 : 0;
  for (let i = offset; i < track.values.length; i += step)
    for (let c = 0; c < 3; c++) if (Math.abs(track.values[i + c] - rest[c]) > EPS * Math.abs(rest[c])) return false;
  return true;
}

function scaled(values: Float32Array, factor: number): Float32Array {
  return factor === 1 ? values : values.map((v) => v * factor);
}

export function bakeBoneScale(doc: RigDocument, warn: (message: string) => void): RigDocument {
  const bones = doc.skeleton.bones;
  const scaleTracks = new Map<string, Track[]>();
  for (const clip of doc.clips)
    for (const track of clip.tracks)
      if (track.path === 'scale') scaleTracks.set(track.target, [...(scaleTracks.get(track.target) ?? []), track]);
  /** The scale baked out of each bone (1: none) and the product k from the root down. */
  const baked = new Float64Array(bones.length).fill(1);
  const k = new Float64Array(bones.length).fill(1);
  const kept: string[] = [];
  bones.forEach((bone, i) => {
    const s = uniform(bone.rest.scale);
    const animated = (scaleTracks.get(bone.name) ?? []).some((t) => !holdsRest(t, bone.rest.scale));
    const isUnit = bone.rest.scale.every((c) => Math.abs(c - 1) <= EPS);
    if (!isUnit && (s === null || animated)) kept.push(bone.name);
    else if (!isUnit) baked[i] = s!;
    k[i] = (bone.parent >= 0 ? k[bone.parent] : 1) * baked[i];
  });
  if (kept.length > 0)
    warn(
      `bones ${kept.map((n) => `"${n}"`).join(', ')} keep their scale (non-uniform or animated; it cannot be baked without changing the motion)`,
    );
  if (baked.every((b) => b === 1)) return doc;
  const index = new Map(bones.map((b, i) => [b.name, i]));
  const parentK = (i: number) => (bones[i].parent >= 0 ? k[bones[i].parent] : 1);

  const newBones: Bone[] = bones.map((bone, i) => {
    const f = parentK(i);
    if (f === 1 && baked[i] === 1) return bone;
    const { translation: t, rotation, scale } = bone.rest;
    return {
      ...bone,
      rest: {
        translation: [t[0] * f, t[1] * f, t[2] * f],
        rotation,
        scale: baked[i] === 1 ? scale : [1, 1, 1],
      },
    };
  });
  const clips: Clip[] = doc.clips.map((clip) => {
    let changed = false;
    const tracks = clip.tracks.flatMap((track): Track[] => {
      const b = index.get(track.target);
      if (b === undefined) return [track];
      if (track.path === 'scale' && baked[b] !== 1) {
        changed = true;
        return []; // it held the rest scale, which is now 1
      }
      if (track.path !== 'translation' || parentK(b) === 1) return [track];
      changed = true;
      return [{ ...track, values: scaled(track.values, parentK(b)) }];
    });
    return changed ? { ...clip, tracks } : clip;
  });
  const skins = doc.skins.map((skin) => {
    if (skin.joints.every((j) => k[index.get(j)!] === 1)) return skin;
    const ibm = skin.inverseBindMatrices.slice();
    skin.joints.forEach((j, n) => {
      const f = k[index.get(j)!];
      // k · IBM: the first three rows scaled (the bottom row stays 0 0 0 1).
      for (let c = 0; c < 4; c++) for (let r = 0; r < 3; r++) ibm[16 * n + 4 * c + r] *= f;
    });
    return { ...skin, inverseBindMatrices: ibm };
  });
  // A rigid mesh (no skin) follows its node, now 1/k the size: its vertices take the factor instead.
  const meshes: Mesh[] = [...doc.meshes];
  const factorOfMesh = new Map<number, number>();
  const instances: MeshInstance[] = doc.instances.map((instance) => {
    const f = instance.skin >= 0 ? 1 : (k[index.get(instance.node) ?? -1] ?? 1);
    if (f === 1) return instance;
    const known = factorOfMesh.get(instance.mesh);
    if (known === f) return instance;
    const mesh = doc.meshes[instance.mesh];
    const copy: Mesh = {
      ...mesh,
      primitives: mesh.primitives.map((p) => ({
        ...p,
        positions: scaled(p.positions, f),
        morphTargets: p.morphTargets.map((m) => ({ ...m, positions: m.positions && scaled(m.positions, f) })),
      })),
    };
    const shared = doc.instances.some((other) => other !== instance && other.mesh === instance.mesh);
    if (known === undefined && !shared) {
      meshes[instance.mesh] = copy;
      factorOfMesh.set(instance.mesh, f);
      return instance;
    }
    meshes.push(copy);
    return { ...instance, mesh: meshes.length - 1 };
  });
  return { ...doc, skeleton: { bones: newBones }, clips, skins, meshes, instances };
}
