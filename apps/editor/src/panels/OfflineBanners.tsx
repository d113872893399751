// What the offline app must tell: a new version is ready (reload when you choose), and storage running out.
import { exportDocument } from '../files/fileActions';
import { reloadIntoUpdate } from '../offline/serviceWorker';
import { useEditor } from '../store/store';
import { Banner } from './Banner';

export function UpdateReadyBanner() {
  const ready = useEditor((s) => s.updateReady);
  const later = useEditor((s) => s.setUpdateReady);
  if (!ready) return null;
  return (
    <Banner
      label="Update ready"
      urgent={false}
      cause="A new version of Bonework is ready."
      hint="Your work is saved before the page reloads into it."
      actions={[
        ['Reload', () => void reloadIntoUpdate()],
        ['Later', () => later(false)],
      ]}
    />
  );
}

const megabytes = (bytes: number) => `${Math.round(bytes / 2 ** 20).toLocaleString()} MB`;

export function StorageWarningBanner() {
  const warning = useEditor((s) => s.storageWarning);
  const dismiss = useEditor((s) => s.setStorageWarning);
  if (!warning) return null;
  return (
    <Banner
      label="Storage nearly full"
      urgent
      cause={`The browser's storage for Bonework is nearly full (${megabytes(warning.usage)} of ${megabytes(warning.quota)}): autosave may soon fail.`}
      hint="Export your work to keep a copy, and free space in the browser's site settings."
      actions={[
        ['Export GLB now', () => void exportDocument('glb')],
        ['Dismiss', () => dismiss(null)],
      ]}
    />
  );
}
