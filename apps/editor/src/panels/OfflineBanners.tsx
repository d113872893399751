// What the offline app must tell: a new version is ready (reload when you choose), and storage running out.
import { exportDocument } from '../files/fileActions';
import { reloadIntoUpdate } from '../offline/serviceWorker';
import { useEditor } from '../store/store';

export function UpdateReadyBanner() {
  const ready = useEditor((s) => s.updateReady);
  const later = useEditor((s) => s.setUpdateReady);
  if (!ready) return null;
  return (
    <div className="banner" role="status" aria-label="Update ready">
      <div className="banner-text">
        <span className="cause">A new version of Bonework is ready.</span>
        <span className="hint">Your work is saved before the page reloads into it.</span>
      </div>
      <button type="button" onClick={() => void reloadIntoUpdate()}>
        Reload
      </button>
      <button type="button" onClick={() => later(false)}>
        Later
      </button>
    </div>
  );
}

const megabytes = (bytes: number) => `${Math.round(bytes / 2 ** 20).toLocaleString()} MB`;

export function StorageWarningBanner() {
  const warning = useEditor((s) => s.storageWarning);
  const dismiss = useEditor((s) => s.setStorageWarning);
  if (!warning) return null;
  return (
    <div className="banner error" role="alert" aria-label="Storage nearly full">
      <div className="banner-text">
        <span className="cause">
          The browser's storage for Bonework is nearly full ({megabytes(warning.usage)} of {megabytes(warning.quota)}):
          autosave may soon fail.
        </span>
        <span className="hint">Export your work to keep a copy, and free space in the browser's site settings.</span>
      </div>
      <button type="button" onClick={() => void exportDocument('glb')}>
        Export GLB now
      </button>
      <button type="button" onClick={() => dismiss(null)}>
        Dismiss
      </button>
    </div>
  );
}
