// The outliner's rows: the hierarchy flattened in tree order, with what the tree needs to draw each row.
import type { RigDocument } from '@bonework/skeleton';

export interface Row {
  readonly kind: 'bone' | 'mesh';
  /** The bone name (for a mesh row: the bone it hangs under). */
  readonly bone: string;
  readonly label: string;
  readonly level: number;
  readonly hasChildren: boolean;
  readonly isJoint: boolean;
  /** For a mesh row: its instance in the document. */
  readonly instance?: number;
}

/**
 * Left padding of a row: a full step for the first levels, then a narrow one, so that a chain 30 deep
 * (RecursiveSkeletons) still leaves its names readable; rows scroll sideways beyond that.
 */
export function indentOf(level: number): number {
  const FULL_LEVELS = 8;
  return Math.min(level, FULL_LEVELS) * 14 + Math.max(0, level - FULL_LEVELS) * 4;
}

/** Bones that must be open for `bone` to be shown: its ancestors. */
export function ancestorsOf(rig: RigDocument, bone: string): string[] {
  const bones = rig.skeleton.bones;
  const out: string[] = [];
  for (let i = bones.findIndex((b) => b.name === bone); i >= 0 && bones[i].parent >= 0; i = bones[i].parent)
    out.push(bones[bones[i].parent].name);
  return out;
}

export function rowsOf(rig: RigDocument, collapsed: ReadonlySet<string>): Row[] {
  const bones = rig.skeleton.bones;
  const children: number[][] = bones.map(() => []);
  const roots: number[] = [];
  bones.forEach((b, i) => (b.parent < 0 ? roots : children[b.parent]).push(i));
  const meshesOf = new Map<string, { label: string; instance: number }[]>();
  rig.instances.forEach((inst, instance) => {
    const list = meshesOf.get(inst.node) ?? [];
    list.push({ label: rig.meshes[inst.mesh]?.name || `mesh ${inst.mesh}`, instance });
    meshesOf.set(inst.node, list);
  });
  const joints = new Set(rig.skins.flatMap((s) => s.joints));
  const rows: Row[] = [];
  // Depth first with an explicit stack (a file can nest its nodes 50,000 deep): children are pushed in
  // reverse so that they come off in order.
  const stack: { bone: number; level: number }[] = [];
  for (let r = roots.length - 1; r >= 0; r--) stack.push({ bone: roots[r], level: 1 });
  while (stack.length > 0) {
    const { bone: i, level } = stack.pop()!;
    const name = bones[i].name;
    const meshes = meshesOf.get(name) ?? [];
    rows.push({
      kind: 'bone',
      bone: name,
      label: name,
      level,
      hasChildren: children[i].length + meshes.length > 0,
      isJoint: joints.has(name),
    });
    if (collapsed.has(name)) continue;
    for (const m of meshes)
      rows.push({
        kind: 'mesh',
        bone: name,
        label: m.label,
        level: level + 1,
        hasChildren: false,
        isJoint: false,
        instance: m.instance,
      });
    for (let c = children[i].length - 1; c >= 0; c--) stack.push({ bone: children[i][c], level: level + 1 });
  }
  return rows;
}

/** "Collapse all": every bone with children or meshes, except the path down to `keepOpenFor`. */
export function collapseAllExcept(rig: RigDocument, keepOpenFor: string | null): Set<string> {
  const open = new Set(keepOpenFor ? ancestorsOf(rig, keepOpenFor) : []);
  const bones = rig.skeleton.bones;
  const parents = new Set(bones.filter((b) => b.parent >= 0).map((b) => bones[b.parent].name));
  for (const inst of rig.instances) parents.add(inst.node);
  return new Set([...parents].filter((name) => !open.has(name)));
}

/** Row height in px (styles.css `.tree-row`): the window below relies on rows of one height. */
export const ROW_HEIGHT = 22;
/** Up to this many rows every row is in the DOM; above, only those in view (a 20,000-node file froze the page). */
export const WINDOW_FROM_ROWS = 1500;

/**
 * The rows to draw for a scroll position: those in view plus `overscan` on each side, as [first, end).
 * `top` is the scroll offset from the first row, `height` the height of the view.
 */
export function rowWindow(count: number, top: number, height: number, overscan = 30): { first: number; end: number } {
  if (count <= WINDOW_FROM_ROWS) return { first: 0, end: count };
  const first = Math.max(0, Math.min(count, Math.floor(top / ROW_HEIGHT)) - overscan);
  const end = Math.min(count, Math.ceil((top + Math.max(height, 0)) / ROW_HEIGHT) + overscan);
  return { first, end: Math.max(first, end) };
}
