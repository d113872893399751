// Modal dialogs: the confirmation before losing unsaved work, the shortcut list, and About.
import { useEffect, useRef, type ReactNode } from 'react';
import { SHORTCUTS } from '../keyboard/shortcuts';
import { useEditor } from '../store/store';

function Dialog({ label, onClose, children, initialFocus }: { label: string; onClose(): void; children: ReactNode; initialFocus?: string }) {
  const ref = useRef<HTMLDivElement>(null);
  useEffect(() => {
    const previous = document.activeElement as HTMLElement | null;
    const first = (initialFocus && ref.current?.querySelector<HTMLElement>(initialFocus)) || ref.current?.querySelector<HTMLElement>('button');
    first?.focus();
    return () => previous?.focus?.();
  }, [initialFocus]);
  return (
    <div className="backdrop" onMouseDown={(e) => e.target === e.currentTarget && onClose()}>
      <div
        ref={ref}
        className="dialog"
        role="dialog"
        aria-modal="true"
        aria-label={label}
        onKeyDown={(e) => {
          e.stopPropagation();
          if (e.key === 'Escape') onClose();
          if (e.key === 'Tab') {
            // Keep the focus inside the dialog.
            const items = [...(ref.current?.querySelectorAll<HTMLElement>('button, a[href], input, select') ?? [])];
            const i = items.indexOf(document.activeElement as HTMLElement);
            const next = items[(i + (e.shiftKey ? items.length - 1 : 1)) % items.length];
            next?.focus();
            e.preventDefault();
          }
        }}
      >
        {children}
      </div>
    </div>
  );
}

export function ConfirmDialog() {
  const question = useEditor((s) => s.confirmation);
  const answer = useEditor((s) => s.answer);
  if (!question) return null;
  return (
    <Dialog label={question.title} onClose={() => answer(false)} initialFocus=".cancel">
      <h2>{question.title}</h2>
      <p>{question.message}</p>
      <div className="dialog-buttons">
        <button type="button" className="cancel" onClick={() => answer(false)}>
          Cancel
        </button>
        <button type="button" className="danger" onClick={() => answer(true)}>
          {question.confirmLabel}
        </button>
      </div>
    </Dialog>
  );
}

export function PanelDialogs() {
  const panel = useEditor((s) => s.panel);
  const openPanel = useEditor((s) => s.openPanel);
  const close = () => openPanel(null);
  if (panel === 'shortcuts') {
    return (
      <Dialog label="Keyboard shortcuts" onClose={close}>
        <h2>Keyboard shortcuts</h2>
        <table className="shortcuts">
          <tbody>
            {SHORTCUTS.map((s) => (
              <tr key={s.keys}>
                <th scope="row">
                  <kbd>{s.keys}</kbd>
                </th>
                <td>{s.action}</td>
              </tr>
            ))}
          </tbody>
        </table>
        <p className="hint">Viewport: left-drag orbits, right-drag pans, the wheel zooms, a click selects.</p>
        <div className="dialog-buttons">
          <button type="button" onClick={close}>
            Close
          </button>
        </div>
      </Dialog>
    );
  }
  if (panel === 'about') {
    return (
      <Dialog label="About Bonework" onClose={close}>
        <h2>About Bonework</h2>
        <p>A rigging studio in the browser: glTF in, skeleton, weights and animation, glTF out.</p>
        <h3>Sample model</h3>
        <p>
          <strong>Fox</strong> — low-poly fox by PixelMannen (CC0 1.0); rigging and animation by @tomkranis (CC BY 4.0); glTF conversion by
          @AsoboStudio and @scurest. From the Khronos glTF Sample Models. See <code>models/Fox.LICENSE.md</code>.
        </p>
        <div className="dialog-buttons">
          <button type="button" onClick={close}>
            Close
          </button>
        </div>
      </Dialog>
    );
  }
  return null;
}

export function ErrorBanner() {
  const error = useEditor((s) => s.error);
  const showError = useEditor((s) => s.showError);
  if (!error) return null;
  return (
    <div className="banner error" role="alert">
      <span>{error}</span>
      <button type="button" onClick={() => showError(null)}>
        Dismiss
      </button>
    </div>
  );
}

export function LoadingProgress() {
  const progress = useEditor((s) => s.progress);
  if (progress === null) return null;
  return (
    <div className="loading">
      <div role="progressbar" aria-label="Loading file" aria-valuemin={0} aria-valuemax={100} aria-valuenow={Math.round(progress * 100)} className="progress">
        <div className="progress-fill" style={{ width: `${Math.round(progress * 100)}%` }} />
      </div>
    </div>
  );
}
