import type { AutosaveState } from '../store/uiSlice';

/** The status bar's words for the autosave: true to what is in the browser's storage, with the time. */
export function autosaveText(autosave: AutosaveState, timeOf: (ms: number) => string = clockTime): string {
  const at = autosave.at !== null ? timeOf(autosave.at) : null;
  switch (autosave.state) {
    case 'saved':
      return at ? `Autosaved at ${at}` : 'Autosaved';
    case 'restored':
      return at ? `Restored from autosave (saved at ${at})` : 'Restored from autosave';
    case 'failed':
      return 'Autosave failed: export to keep your work';
    case 'full':
      return at ? `Autosave failed: storage full (last saved at ${at})` : 'Autosave failed: storage full';
    case 'elsewhere':
      return 'Not autosaved here: another tab is editing';
    case 'none':
      return 'Not autosaved yet';
  }
}

const clockTime = (ms: number) => new Date(ms).toLocaleTimeString([], { hour: '2-digit', minute: '2-digit' });
