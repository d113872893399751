// The bone map: which source bone drives each target bone. Found from the humanoid roles both skeletons'
// names or shapes give (names first, the shape for what names do not say, the spine column by its place),
// then bones of the same name; what stays unmapped is reported with the reason.
import type { Skeleton } from '../rig/skeleton.types';
import { restWorldMatrices } from '../rig/skeleton';
import { namesThumbMetacarpal, readBoneName, withoutRunningIndex } from './names';
import { tailRole } from './roles';
import { rolesByStructure } from './structure';
import { RetargetError } from './errors';

/** Target bone name → source bone name. Plain data: what `--map FILE` holds and `--print-map` prints. */
export type BoneMap = Readonly<Record<string, string>>;

export type FoundBy = 'name' | 'structure' | 'same-name' | 'given';

export interface RoleAssignment {
  readonly bone: number;
  readonly by: 'name' | 'structure';
}

export interface MappedBone {
  readonly target: string;
  readonly source: string;
  /** The humanoid role both play (null for a same-name or given pair). */
  readonly role: string | null;
  readonly by: FoundBy;
}

export interface UnmappedBone {
  readonly bone: string;
  readonly reason: string;
}

export interface BoneMapReport {
  readonly map: BoneMap;
  readonly mapped: readonly MappedBone[];
  /** Target bones nothing drives: they keep their rest pose relative to their parent. */
  readonly unmapped: readonly UnmappedBone[];
  /** Source bones no target bone follows. */
  readonly unused: readonly string[];
}

/** World rest joint positions, xyz per bone. */
export function restPositions(skeleton: Skeleton): Float64Array {
  const world = restWorldMatrices(skeleton);
  const out = new Float64Array(3 * skeleton.bones.length);
  for (let i = 0; i < skeleton.bones.length; i++) out.set(world.subarray(16 * i + 12, 16 * i + 15), 3 * i);
  return out;
}

/** The humanoid role of the bones of one skeleton: role → bone. */
export function humanoidRoles(skeleton: Skeleton): Map<string, RoleAssignment> {
  const { bones } = skeleton;
  const names = withoutRunningIndex(bones.map((b) => b.name));
  const metacarpal = namesThumbMetacarpal(names);
  const readings = names.map((name) => readBoneName(name, metacarpal));
  const roles = new Map<string, RoleAssignment>();
  const priority = new Map<string, number>();
  readings.forEach((reading, bone) => {
    const { role } = reading;
    if (role === null) return;
    const held = priority.get(role);
    if (held === undefined || reading.priority < held) {
      roles.set(role, { bone, by: 'name' });
      priority.set(role, reading.priority);
    }
  });
  const taken = new Set([...roles.values()].map((r) => r.bone));
  const parents = bones.map((b) => b.parent);
  const structure = rolesByStructure({ parents, positions: restPositions(skeleton) });
  // The spine column is named alike in every convention (Spine, Spine1 …; Rigify's hips are "spine"):
  // its segments take their roles from their place, unless a name said otherwise.
  for (const [role, bone] of structure) {
    if (roles.has(role) || taken.has(bone)) continue;
    roles.set(role, { bone, by: 'structure' });
    taken.add(bone);
  }
  if (!structure.has('spine')) {
    // No humanoid shape found: the spine-named bones below the neck, parents first.
    const hips = roles.get('hips')?.bone ?? -1;
    const column = readings.flatMap((r, bone) =>
      r.spine && !taken.has(bone) && isBelow(parents, bone, hips) ? [bone] : [],
    );
    const order = column.length >= 3 ? ['spine', 'chest', 'upperChest'] : ['spine', 'chest'];
    if (column.length > 0) roles.set('spine', { bone: column[0], by: 'name' });
    if (column.length >= 2) roles.set(order[order.length - 1], { bone: column[column.length - 1], by: 'name' });
    if (column.length >= 3) roles.set('chest', { bone: column[column.length - 2], by: 'name' });
  }
  // A tail: the tail-named bones from the hips out, parents first, numbered by their place in that chain.
  const tail = readings.flatMap((r, bone) => (r.tail && !taken.has(bone) ? [bone] : []));
  const depth = (bone: number) => tail.filter((other) => isBelow(parents, bone, other)).length;
  for (const bone of tail) roles.set(tailRole(depth(bone)), { bone, by: 'name' });
  return roles;
}

function isBelow(parents: readonly number[], bone: number, ancestor: number): boolean {
  if (ancestor < 0) return true;
  for (let b = parents[bone]; b >= 0; b = parents[b]) if (b === ancestor) return true;
  return false;
}

/** The automatic map from `source`'s bones onto `target`'s, with what was mapped, what was not, and why. */
export function findBoneMap(source: Skeleton, target: Skeleton): BoneMapReport {
  const sourceRoles = humanoidRoles(source);
  const targetRoles = humanoidRoles(target);
  const mapped: MappedBone[] = [];
  const usedSource = new Set<number>();
  const mappedTarget = new Map<number, string>();
  const missingRole = new Map<number, string>();
  for (const [role, t] of targetRoles) {
    const s = sourceRoles.get(role);
    if (!s) {
      missingRole.set(t.bone, role);
      continue;
    }
    mapped.push({
      target: target.bones[t.bone].name,
      source: source.bones[s.bone].name,
      role,
      by: t.by === 'name' && s.by === 'name' ? 'name' : 'structure',
    });
    usedSource.add(s.bone);
    mappedTarget.set(t.bone, role);
  }
  const sourceIndex = new Map(source.bones.map((b, i) => [b.name, i]));
  const unmapped: UnmappedBone[] = [];
  target.bones.forEach((bone, t) => {
    if (mappedTarget.has(t)) return;
    const s = sourceIndex.get(bone.name);
    if (s !== undefined && !usedSource.has(s)) {
      mapped.push({ target: bone.name, source: bone.name, role: null, by: 'same-name' });
      usedSource.add(s);
      return;
    }
    const role = missingRole.get(t);
    unmapped.push({
      bone: bone.name,
      reason: role
        ? `it is the ${role}, and the source has no ${role}`
        : 'neither its name nor its place says which humanoid bone it is, and the source has no bone of that name',
    });
  });
  mapped.sort(
    (a, b) => target.bones.findIndex((x) => x.name === a.target) - target.bones.findIndex((x) => x.name === b.target),
  );
  const map: Record<string, string> = {};
  for (const m of mapped) map[m.target] = m.source;
  const unused = source.bones.filter((_, i) => !usedSource.has(i)).map((b) => b.name);
  return { map, mapped, unmapped, unused };
}

/** A bone map read from JSON ({target: source}, or a report's {"map": {…}}), checked against both skeletons. */
export function readBoneMap(json: unknown, source: Skeleton, target: Skeleton): BoneMap {
  const object = json !== null && typeof json === 'object' && 'map' in json ? json.map : json;
  if (object === null || typeof object !== 'object' || Array.isArray(object))
    throw new RetargetError('bad-map', 'a bone map is a JSON object of target bone name → source bone name');
  const sourceNames = new Set(source.bones.map((b) => b.name));
  const targetNames = new Set(target.bones.map((b) => b.name));
  const used = new Map<string, string>();
  const map: Record<string, string> = {};
  for (const [t, s] of Object.entries(object as Record<string, unknown>)) {
    if (!targetNames.has(t)) throw new RetargetError('unknown-bone', `bone map: the target has no bone "${t}"`, t);
    if (typeof s !== 'string') throw new RetargetError('bad-map', `bone map: "${t}" must name a source bone`, t);
    if (!sourceNames.has(s))
      throw new RetargetError('unknown-bone', `bone map: the source has no bone "${s}" (for "${t}")`, s);
    if (used.has(s)) throw new RetargetError('bad-map', `bone map: "${used.get(s)}" and "${t}" both follow "${s}"`, t);
    used.set(s, t);
    map[t] = s;
  }
  return map;
}
