// What the autosave must tell at once: a session set aside on start, writes that fail, another tab editing.
import { useEffect, useRef } from 'react';
import { downloadDamagedSession } from '../files/damagedSession';
import { exportDocument } from '../files/fileActions';
import { takeOver } from '../files/session';
import { useEditor } from '../store/store';
import { Banner } from './Banner';

export function DamagedSessionAlert() {
  const notice = useEditor((s) => s.damagedSession);
  const dismiss = useEditor((s) => s.setDamagedSession);
  if (!notice) return null;
  return (
    <Banner
      label="Autosaved session set aside"
      urgent
      cause={<>The autosaved session could not be restored: {notice.problem}.</>}
      hint="It was set aside, not overwritten, and Bonework started without it. Download it to keep it or to report the problem."
      actions={[
        ['Download damaged session', () => void downloadDamagedSession()],
        ['Dismiss', () => dismiss(null)],
      ]}
    />
  );
}

export function AutosaveProblemAlert() {
  const problem = useEditor((s) => s.autosaveProblem);
  const dismiss = useEditor((s) => s.setAutosaveProblem);
  if (!problem) return null;
  return (
    <Banner
      label="Autosave problem"
      urgent
      cause={
        problem.kind === 'full'
          ? "Autosave failed: the browser's storage for this site is full, so your latest changes are not saved."
          : `Autosave failed (${problem.message}): your latest changes are not saved in this browser.`
      }
      hint={
        (problem.kind === 'full'
          ? 'Export now to keep your work, and free space (close other tabs of large sites, or clear the data of sites you no longer need in the browser settings). '
          : 'Export now to keep your work. ') + 'Autosave tries again every few seconds.'
      }
      actions={[
        ['Export GLB now', () => void exportDocument('glb')],
        ['Dismiss', () => dismiss(null)],
      ]}
    />
  );
}

/** Another tab edits: this one says so, and offers to take over. Nothing behind it can be used meanwhile. */
export function OtherTabDialog() {
  const tab = useEditor((s) => s.editingTab);
  const button = useRef<HTMLButtonElement>(null);
  useEffect(() => button.current?.focus(), [tab]);
  if (tab === 'here') return null;
  const title = tab === 'moved' ? 'Bonework is now editing in another tab' : 'Bonework is open in another tab';
  return (
    <div className="backdrop">
      <div className="dialog" role="alertdialog" aria-modal="true" aria-label={title}>
        <h2>{title}</h2>
        <p>
          {tab === 'moved'
            ? 'Another tab took over. Your changes here were saved before it did; this tab no longer autosaves.'
            : 'Only one tab edits at a time, so that neither overwrites the work the other autosaved.'}
        </p>
        <div className="dialog-buttons">
          <button ref={button} type="button" disabled={tab === 'taking-over'} onClick={() => void takeOver()}>
            {tab === 'taking-over' ? 'Taking over…' : 'Edit here instead'}
          </button>
        </div>
      </div>
    </div>
  );
}
