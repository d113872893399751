// The editing session of this tab: claim the autosave, restore (or open the sample), keep saving, and hand the
// autosave to another tab that asks for it, having written everything first. What the user must know is in the
// store: `editingTab`, `autosave`, `autosaveProblem`.
import { editorStore } from '../store/store';
import { startAutosave, type Autosave, type SaveOutcome } from './autosave';
import { askToLetGo, claimEditing, onAskedToLetGo, type EditingLock } from './editingTab';
import { startSession } from './fileActions';
import { watchStorage } from '../offline/storage';

const store = editorStore;
/** On start, how long a tab that holds the autosave has to let go (a reload's old page does within this). */
const START_WAIT_MS = 3000;
/** How long a tab that is asked to hand over has to write what it has and let go before the lock is stolen. */
const HAND_OVER_WAIT_MS = 3000;

let lock: EditingLock | null = null;
let autosave: Autosave | null = null;

/** Starts this tab: it edits, or it says that another tab does. */
export async function startEditor(): Promise<void> {
  onAskedToLetGo(() => void letGo());
  lock = await claimEditing({ waitMs: START_WAIT_MS, onLost });
  if (lock) await edit();
  else showElsewhere('elsewhere');
}

/** "Edit here": the tab that edits writes what it has and lets go; then this tab restores that and edits. */
export async function takeOver(): Promise<void> {
  if (lock) return;
  store.getState().setEditingTab('taking-over');
  askToLetGo();
  lock =
    (await claimEditing({ waitMs: HAND_OVER_WAIT_MS, onLost })) ??
    (await claimEditing({ waitMs: 0, steal: true, onLost }));
  if (lock) await edit();
  else showElsewhere('elsewhere');
}

/** Everything pending is in storage (for tests and the benchmark). */
export const flushAutosave = async (): Promise<void> => autosave?.flush();

async function edit(): Promise<void> {
  store.getState().setEditingTab('here');
  store.getState().setAutosave({ state: 'none', at: null });
  await startSession();
  if (lock) autosave = startAutosave(store, reportOutcome);
}

async function letGo(): Promise<void> {
  const held = lock;
  if (!held) return;
  lock = null;
  const stopping = autosave;
  autosave = null;
  if (stopping) {
    store.getState().cancelDraft(); // an unfinished drag is not part of the document
    await stopping.flush();
    stopping.stop();
  }
  showElsewhere('moved');
  held.release();
}

/** Another tab stole the lock (this one did not answer in time): stop writing, at once. */
function onLost(): void {
  lock = null;
  autosave?.stop();
  autosave = null;
  showElsewhere('moved');
}

function showElsewhere(tab: 'elsewhere' | 'moved'): void {
  const s = store.getState();
  s.setEditingTab(tab);
  s.setAutosave({ state: 'elsewhere', at: s.autosave.at });
  s.setAutosaveProblem(null);
}

function reportOutcome(outcome: SaveOutcome): void {
  const s = store.getState();
  const was = s.autosave.state;
  const failing = was === 'full' || was === 'failed';
  if (outcome.ok) {
    s.setAutosave({ state: 'saved', at: outcome.at });
    void watchStorage();
    if (failing) {
      s.setAutosaveProblem(null);
      s.setStatus('Autosave works again: your changes are saved in this browser');
    }
    return;
  }
  s.setAutosave({ state: outcome.full ? 'full' : 'failed', at: s.autosave.at });
  // Alert once per run of failures (every retry would bring a dismissed alert back).
  if (!failing || (was === 'full') !== outcome.full)
    s.setAutosaveProblem(outcome.full ? { kind: 'full' } : { kind: 'failed', message: outcome.message });
}
