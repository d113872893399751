// Blender-style modal transforms (G/R/S in Pose mode, G/R on joints in Edit mode) share one interaction.
import { editorStore } from '../store/store';

/**
 * Starts a modal drag: every mouse move calls `update` with the offset from `origin` (which should set the
 * store's draft); a left click or Enter commits the draft as one undo step, Esc or another button cancels it.
 * `refuse`, when given, is asked before a commit: a message keeps the drag going and shows the message.
 */
export function startModalDrag(
  label: string,
  origin: { readonly x: number; readonly y: number },
  update: (dx: number, dy: number) => void,
  refuse?: () => string | null,
): void {
  const { x, y } = origin;
  const move = (e: PointerEvent) => update(e.clientX - x, e.clientY - y);
  const finish = (commit: boolean) => {
    const reason = commit && refuse ? refuse() : null;
    if (reason) return editorStore.getState().setStatus(`${reason} (Esc cancels)`);
    window.removeEventListener('pointermove', move);
    window.removeEventListener('pointerdown', click, true);
    window.removeEventListener('keydown', key, true);
    const st = editorStore.getState();
    if (commit) st.commitDraft();
    else {
      st.cancelDraft();
      st.setStatus(`${label} cancelled`);
    }
  };
  const click = (e: PointerEvent) => {
    e.preventDefault();
    e.stopPropagation();
    finish(e.button === 0);
  };
  const key = (e: KeyboardEvent) => {
    if (e.key === 'Escape' || e.key === 'Enter') {
      e.preventDefault();
      e.stopPropagation();
      finish(e.key === 'Enter');
    }
  };
  window.addEventListener('pointermove', move);
  window.addEventListener('pointerdown', click, true);
  window.addEventListener('keydown', key, true);
}
