// The outliner: the node/bone hierarchy as an ARIA tree (flat rows with aria-level), with the meshes
// hanging under their nodes. Click selects, double-click or F2 renames, drag and drop reparents.
import { useMemo, useState, type DragEvent, type KeyboardEvent } from 'react';
import type { RigDocument } from '@bonework/skeleton';
import { renameBoneCommand, reparentBoneCommand } from '../commands/boneCommands';
import { editorStore, useEditor } from '../store/store';

interface Row {
  readonly kind: 'bone' | 'mesh';
  /** The bone name (for a mesh row: the bone it hangs under). */
  readonly bone: string;
  readonly label: string;
  readonly level: number;
  readonly hasChildren: boolean;
  readonly isJoint: boolean;
}

const DRAG_TYPE = 'application/x-bonework-bone';

function rowsOf(rig: RigDocument, collapsed: ReadonlySet<string>): Row[] {
  const bones = rig.skeleton.bones;
  const children: number[][] = bones.map(() => []);
  const roots: number[] = [];
  bones.forEach((b, i) => (b.parent < 0 ? roots : children[b.parent]).push(i));
  const meshesOf = new Map<string, string[]>();
  for (const inst of rig.instances) {
    const list = meshesOf.get(inst.node) ?? [];
    list.push(rig.meshes[inst.mesh]?.name || `mesh ${inst.mesh}`);
    meshesOf.set(inst.node, list);
  }
  const joints = new Set(rig.skins.flatMap((s) => s.joints));
  const rows: Row[] = [];
  const visit = (i: number, level: number) => {
    const name = bones[i].name;
    const meshes = meshesOf.get(name) ?? [];
    rows.push({ kind: 'bone', bone: name, label: name, level, hasChildren: children[i].length + meshes.length > 0, isJoint: joints.has(name) });
    if (collapsed.has(name)) return;
    for (const m of meshes) rows.push({ kind: 'mesh', bone: name, label: m, level: level + 1, hasChildren: false, isJoint: false });
    for (const c of children[i]) visit(c, level + 1);
  };
  roots.forEach((r) => visit(r, 1));
  return rows;
}

/** Renames through the history, keeping the renamed bone selected. */
function renameBone(from: string, to: string): void {
  const s = editorStore.getState();
  const name = to.trim();
  s.setRenaming(null);
  if (!name || name === from) return;
  const selection = s.selection.map((n) => (n === from ? name : n));
  const active = s.active === from ? name : s.active;
  if (s.run(renameBoneCommand(from, name))) editorStore.getState().select(selection, active);
}

export function Outliner() {
  const rig = useEditor((s) => s.edit.rig);
  const selection = useEditor((s) => s.selection);
  const active = useEditor((s) => s.active);
  const renaming = useEditor((s) => s.renaming);
  const [collapsed, setCollapsed] = useState<ReadonlySet<string>>(new Set());
  const [dropTarget, setDropTarget] = useState<string | null>(null);
  const rows = useMemo(() => rowsOf(rig, collapsed), [rig, collapsed]);
  const selected = useMemo(() => new Set(selection), [selection]);
  const focusName = active ?? rows[0]?.bone ?? null;

  const toggle = (name: string, open?: boolean) => {
    const next = new Set(collapsed);
    if (open ?? next.has(name)) next.delete(name);
    else next.add(name);
    setCollapsed(next);
  };

  const onKeyDown = (e: KeyboardEvent<HTMLElement>, row: Row, index: number) => {
    const s = editorStore.getState();
    const focusRow = (i: number) => {
      const target = rows[Math.max(0, Math.min(rows.length - 1, i))];
      if (!target) return;
      s.select([target.bone]);
      requestAnimationFrame(() => (document.querySelector(`[data-row="${CSS.escape(target.bone)}"]`) as HTMLElement | null)?.focus());
    };
    if (e.key === 'ArrowDown') focusRow(index + 1);
    else if (e.key === 'ArrowUp') focusRow(index - 1);
    else if (e.key === 'ArrowRight' && row.hasChildren) toggle(row.bone, true);
    else if (e.key === 'ArrowLeft' && row.hasChildren) toggle(row.bone, false);
    else if (e.key === 'F2') s.setRenaming(row.bone);
    else if (e.key === 'Enter' || e.key === ' ') s.select([row.bone]);
    else return;
    e.preventDefault();
    e.stopPropagation();
  };

  const onDrop = (e: DragEvent, parent: string | null) => {
    e.preventDefault();
    e.stopPropagation();
    setDropTarget(null);
    const bone = e.dataTransfer.getData(DRAG_TYPE);
    if (bone && bone !== parent) editorStore.getState().run(reparentBoneCommand(bone, parent));
  };
  const allowDrop = (e: DragEvent, target: string | null) => {
    if (!e.dataTransfer.types.includes(DRAG_TYPE)) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'move';
    setDropTarget(target);
  };

  return (
    <nav className="outliner panel" aria-label="Outliner panel">
      <h2 className="panel-title">Outliner</h2>
      <div
        className={`tree${dropTarget === '' ? ' drop-root' : ''}`}
        role="tree"
        aria-label="Outliner"
        aria-multiselectable="true"
        onDragOver={(e) => allowDrop(e, '')}
        onDragLeave={() => setDropTarget(null)}
        onDrop={(e) => onDrop(e, null)}
      >
        {rows.length === 0 && <p className="empty">No nodes. Import a model or drop a .glb here.</p>}
        {rows.map((row, index) =>
          row.kind === 'mesh' ? (
            <div
              key={`mesh:${row.bone}:${row.label}:${index}`}
              role="treeitem"
              aria-level={row.level}
              aria-label={`${row.label} (mesh)`}
              aria-selected={false}
              className="tree-row mesh"
              style={{ paddingLeft: `${row.level * 14}px` }}
              onClick={() => editorStore.getState().select([row.bone])}
            >
              <span className="icon" aria-hidden="true">▣</span>
              {row.label}
            </div>
          ) : (
            <div
              key={row.bone}
              data-row={row.bone}
              role="treeitem"
              aria-level={row.level}
              aria-label={row.label}
              aria-selected={selected.has(row.bone)}
              aria-expanded={row.hasChildren ? !collapsed.has(row.bone) : undefined}
              tabIndex={row.bone === focusName ? 0 : -1}
              draggable={renaming !== row.bone}
              className={`tree-row${selected.has(row.bone) ? ' selected' : ''}${row.bone === active ? ' active' : ''}${dropTarget === row.bone ? ' drop' : ''}`}
              style={{ paddingLeft: `${row.level * 14}px` }}
              onClick={(e) => {
                const s = editorStore.getState();
                if (e.shiftKey || e.ctrlKey || e.metaKey) s.toggleSelect(row.bone);
                else s.select([row.bone]);
              }}
              onDoubleClick={() => editorStore.getState().setRenaming(row.bone)}
              onKeyDown={(e) => onKeyDown(e, row, index)}
              onDragStart={(e) => {
                e.dataTransfer.setData(DRAG_TYPE, row.bone);
                e.dataTransfer.effectAllowed = 'move';
              }}
              onDragOver={(e) => {
                e.stopPropagation();
                allowDrop(e, row.bone);
              }}
              onDrop={(e) => onDrop(e, row.bone)}
            >
              {row.hasChildren ? (
                <span
                  className="twisty"
                  aria-hidden="true"
                  onClick={(e) => {
                    e.stopPropagation();
                    toggle(row.bone);
                  }}
                >
                  {collapsed.has(row.bone) ? '▸' : '▾'}
                </span>
              ) : (
                <span className="twisty" aria-hidden="true" />
              )}
              <span className={`icon ${row.isJoint ? 'joint' : 'node'}`} aria-hidden="true">
                {row.isJoint ? '◆' : '○'}
              </span>
              {renaming === row.bone ? (
                <input
                  className="rename"
                  aria-label="New name"
                  defaultValue={row.bone}
                  autoFocus
                  onFocus={(e) => e.currentTarget.select()}
                  onClick={(e) => e.stopPropagation()}
                  onKeyDown={(e) => {
                    e.stopPropagation();
                    if (e.key === 'Enter') renameBone(row.bone, e.currentTarget.value);
                    if (e.key === 'Escape') editorStore.getState().setRenaming(null);
                  }}
                  onBlur={(e) => {
                    if (editorStore.getState().renaming === row.bone) renameBone(row.bone, e.currentTarget.value);
                  }}
                />
              ) : (
                <span className="name">{row.label}</span>
              )}
            </div>
          ),
        )}
      </div>
    </nav>
  );
}
