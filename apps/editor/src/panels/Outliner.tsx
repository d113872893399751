// The outliner: the node/bone hierarchy as an ARIA tree (flat rows with aria-level), with the meshes
// hanging under their nodes. Click selects, double-click or F2 renames, drag and drop reparents; subtrees
// collapse, deep ones indent less and scroll sideways, and the active bone is kept in sight.
import { HidePanelButton } from './PanelToggle';
import { useEffect, useMemo, useRef, useState, type DragEvent, type KeyboardEvent } from 'react';
import { renameBoneCommand, reparentBoneCommand } from '../commands/boneCommands';
import { editorStore, useEditor } from '../store/store';
import { ancestorsOf, collapseAllExcept, indentOf, ROW_HEIGHT, rowWindow, rowsOf, type Row } from './outlinerRows';

const DRAG_TYPE = 'application/x-bonework-bone';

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
  const meshSelection = useEditor((s) => s.meshSelection);
  const renaming = useEditor((s) => s.renaming);
  const [collapsed, setCollapsed] = useState<ReadonlySet<string>>(new Set());
  const [dropTarget, setDropTarget] = useState<string | null>(null);
  const rows = useMemo(() => rowsOf(rig, collapsed), [rig, collapsed]);
  const selected = useMemo(() => new Set(selection), [selection]);
  const focusName = active ?? rows[0]?.bone ?? null;
  const panel = useRef<HTMLElement>(null);
  const tree = useRef<HTMLDivElement>(null);
  const [view, setView] = useState({ top: 0, height: 800 });
  const { first, end } = rowWindow(rows.length, view.top, view.height);

  // The scroll position, for the row window of a huge hierarchy (read on scroll and resize, once a frame).
  useEffect(() => {
    const el = panel.current;
    if (!el) return;
    let frame = 0;
    const read = () => {
      frame = 0;
      setView({ top: el.scrollTop - (tree.current?.offsetTop ?? 0), height: el.clientHeight });
    };
    const onScroll = () => (frame ||= requestAnimationFrame(read));
    read();
    el.addEventListener('scroll', onScroll, { passive: true });
    const resize = new ResizeObserver(onScroll);
    resize.observe(el);
    return () => {
      el.removeEventListener('scroll', onScroll);
      resize.disconnect();
      cancelAnimationFrame(frame);
    };
  }, []);

  // The rows as last drawn, for reveal() called a frame after a render that opened a subtree.
  const drawnRows = useRef(rows);
  useEffect(() => {
    drawnRows.current = rows;
  }, [rows]);

  /** Scrolls a row into the panel's view; rows outside the window are not in the DOM, so by its index. */
  const reveal = (bone: string) => {
    const row = document.querySelector<HTMLElement>(`[data-row="${CSS.escape(bone)}"]`);
    if (row) return row.scrollIntoView?.({ block: 'nearest', inline: 'nearest' });
    const el = panel.current;
    const index = drawnRows.current.findIndex((r) => r.kind === 'bone' && r.bone === bone);
    if (el && index >= 0) el.scrollTop = (tree.current?.offsetTop ?? 0) + index * ROW_HEIGHT - el.clientHeight / 2;
  };

  // A newly active bone comes into sight: picked in the viewport inside a collapsed subtree, the subtree opens
  // (only when the active bone changes, so that collapsing its parent afterwards is still possible).
  useEffect(() => {
    if (!active) return;
    const path = new Set(ancestorsOf(editorStore.getState().edit.rig, active)); // 50,000 in a deep chain
    // eslint-disable-next-line react-hooks/set-state-in-effect -- opens the subtree once per newly active bone
    setCollapsed((c) =>
      [...path].some((name) => c.has(name)) ? new Set([...c].filter((name) => !path.has(name))) : c,
    );
    const frame = requestAnimationFrame(() => reveal(active));
    return () => cancelAnimationFrame(frame);
  }, [active]);

  const collapseAll = () => setCollapsed(collapseAllExcept(rig, active));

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
      // Two frames: the select scrolls a windowed list first, then the row exists to be focused.
      requestAnimationFrame(() =>
        requestAnimationFrame(() =>
          document.querySelector<HTMLElement>(`[data-row="${CSS.escape(target.bone)}"]`)?.focus(),
        ),
      );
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
    <nav className="outliner panel" aria-label="Outliner panel" ref={panel}>
      <div className="panel-head outliner-head">
        <HidePanelButton panel="outliner" />
        <h2 className="panel-title">Outliner</h2>
        <button
          type="button"
          aria-label="Collapse all"
          onClick={collapseAll}
          disabled={rows.length === 0}
          title="Collapse all (the selected bone stays in sight)"
        >
          <span aria-hidden="true">⊟</span>
        </button>
        <button
          type="button"
          aria-label="Expand all"
          onClick={() => setCollapsed(new Set())}
          disabled={collapsed.size === 0}
          title="Expand all"
        >
          <span aria-hidden="true">⊞</span>
        </button>
      </div>
      <div
        ref={tree}
        className={`tree${dropTarget === '' ? ' drop-root' : ''}`}
        role="tree"
        aria-label="Outliner"
        aria-multiselectable="true"
        onDragOver={(e) => allowDrop(e, '')}
        onDragLeave={() => setDropTarget(null)}
        onDrop={(e) => onDrop(e, null)}
      >
        {rows.length === 0 && <p className="empty">No nodes. Import a model or drop a .glb here.</p>}
        {first > 0 && <div style={{ height: first * ROW_HEIGHT }} aria-hidden="true" />}
        {rows.slice(first, end).map((row, i) => {
          const index = first + i;
          return row.kind === 'mesh' ? (
            <div
              key={`mesh:${row.bone}:${row.label}:${index}`}
              role="treeitem"
              aria-level={row.level}
              aria-label={`${row.label} (mesh)`}
              aria-selected={meshSelection.includes(row.instance ?? -1)}
              className={`tree-row mesh${meshSelection.includes(row.instance ?? -1) ? ' selected' : ''}`}
              style={{ paddingLeft: `${indentOf(row.level)}px` }}
              onClick={(e) => {
                // Ctrl/Shift+click adds the mesh to the mesh selection (Transfer weights' pair) and leaves the bones.
                const extend = e.ctrlKey || e.metaKey || e.shiftKey;
                if (!extend) editorStore.getState().select([row.bone]);
                editorStore.getState().selectMesh(row.instance ?? -1, extend);
              }}
            >
              <span className="icon" aria-hidden="true">
                ▣
              </span>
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
              style={{ paddingLeft: `${indentOf(row.level)}px` }}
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
                // A real button for the pointer and assistive tech (named apart from the dope sheet's "Expand <bone>");
                // keyboard users have ←/→ on the row.
                <button
                  type="button"
                  className="twisty"
                  tabIndex={-1}
                  aria-label={`${collapsed.has(row.bone) ? 'Show' : 'Hide'} children of ${row.label}`}
                  onClick={(e) => {
                    e.stopPropagation();
                    toggle(row.bone);
                  }}
                  onDoubleClick={(e) => e.stopPropagation()}
                >
                  {collapsed.has(row.bone) ? '▸' : '▾'}
                </button>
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
                <span className="name" title={row.label}>
                  {row.label}
                </span>
              )}
            </div>
          );
        })}
        {end < rows.length && <div style={{ height: (rows.length - end) * ROW_HEIGHT }} aria-hidden="true" />}
      </div>
    </nav>
  );
}
