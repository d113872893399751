import { useTranslation } from 'react-i18next';
import { useEditor } from '../store/store';
import { autosaveText } from './autosaveText';

export function StatusBar() {
  const { t } = useTranslation();
  const status = useEditor((s) => s.status);
  const mode = useEditor((s) => s.mode);
  const rig = useEditor((s) => s.edit.rig);
  const dirty = useEditor((s) => s.revision !== s.savedRevision);
  const autosave = useEditor((s) => s.autosave);
  const vertices = rig.meshes.reduce((n, m) => n + m.primitives.reduce((k, p) => k + p.vertexCount, 0), 0);
  return (
    <footer className="statusbar">
      <span role="status" className="status-text">
        {status}
      </span>
      <span>
        {rig.name}
        {dirty ? ' •' : ''}
      </span>
      <span>{t('status.mode', { mode: t(`modes.${mode}`) })}</span>
      <span>
        {t('status.nodes', count(rig.skeleton.bones.length))} · {t('status.vertices', count(vertices))} ·{' '}
        {t('status.clips', count(rig.clips.length))}
      </span>
      <span title={t('status.autosaveTitle')}>
        {autosaveText(autosave)}
        {dirty ? t('status.notExported') : ''}
      </span>
    </footer>
  );
}

/** The plural form follows the count, and `{{count, number}}` writes it as the language does (1,728 / 1.728). */
const count = (n: number) => ({ count: n });
