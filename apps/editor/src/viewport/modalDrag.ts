// Blender-style modal transforms (G/R/S in Pose mode, G/R on joints in Edit mode) share one interaction.
import { editorStore } from '../store/store';

/**
 * Starts a modal drag: every mouse move over `viewport` calls `update` with the offset from `origin` (which should
 * set the store's draft); a left click in the viewport or Enter commits the draft as one undo step, Esc or another
 * button cancels it. `refuse`, when given, is asked before a commit: a message keeps the drag going and shows it.
 *
 * Anything done outside the viewport cancels the drag and then does what it does: a click on a panel (a tab, an
 * outliner row) or Tab (switch mode) restores the value exactly, as Esc would, and the control still acts. The mouse
 * leaving the viewport on its way to a panel does not move the bone, so what is shown is never a far-away value.
 */
export function startModalDrag(
  label: string,
  viewport: HTMLElement,
  origin: { readonly x: number; readonly y: number },
  update: (dx: number, dy: number) => void,
  refuse?: () => string | null,
): void {
  const { x, y } = origin;
  const startLabel = editorStore.getState().draft?.label;
  const inside = (e: PointerEvent) => {
    const r = viewport.getBoundingClientRect();
    return e.clientX >= r.left && e.clientX < r.right && e.clientY >= r.top && e.clientY < r.bottom;
  };
  const move = (e: PointerEvent) => {
    if (inside(e)) update(e.clientX - x, e.clientY - y);
  };
  const stop = () => {
    window.removeEventListener('pointermove', move);
    window.removeEventListener('pointerdown', click, true);
    window.removeEventListener('keydown', key, true);
    unsubscribe();
  };
  const finish = (commit: boolean) => {
    const reason = commit && refuse ? refuse() : null;
    if (reason) return editorStore.getState().setStatus(`${reason} (Esc cancels)`);
    stop();
    const st = editorStore.getState();
    if (commit) st.commitDraft();
    else {
      st.cancelDraft();
      st.setStatus(`${label} cancelled`);
    }
  };
  const click = (e: PointerEvent) => {
    if (!inside(e)) return finish(false); // the click goes on to the control
    e.preventDefault();
    e.stopPropagation();
    finish(e.button === 0);
  };
  const key = (e: KeyboardEvent) => {
    if (e.key === 'Tab') return finish(false); // the key goes on: it switches mode or moves the focus
    if (e.key === 'Escape' || e.key === 'Enter') {
      e.preventDefault();
      e.stopPropagation();
      finish(e.key === 'Enter');
    }
  };
  // A mode switch cancels the drag; a draft ended or replaced elsewhere (a file opened) just ends it.
  const unsubscribe = editorStore.subscribe((s, prev) => {
    if (s.draft?.label !== startLabel) stop();
    else if (s.mode !== prev.mode) finish(false);
  });
  window.addEventListener('pointermove', move);
  window.addEventListener('pointerdown', click, true);
  window.addEventListener('keydown', key, true);
}
