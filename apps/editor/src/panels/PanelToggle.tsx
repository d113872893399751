// Hide and show the side panels: a button in each panel's head, and a slim strip where a hidden panel was.
import { useTranslation } from 'react-i18next';
import { useEditor } from '../store/store';

type SidePanel = 'outliner' | 'properties';

export function HidePanelButton({ panel }: { panel: SidePanel }) {
  const { t } = useTranslation();
  const name = t(`panels.${panel}`);
  const setLayout = useEditor((s) => s.setPanelLayout);
  return (
    <button
      type="button"
      className="panel-hide"
      aria-label={t('panels.hide', { panel: name })}
      title={t('panels.hideTitle', { panel: name })}
      onClick={() => setLayout({ [panel]: false })}
    >
      <span aria-hidden="true">{panel === 'outliner' ? '⟨' : '⟩'}</span>
    </button>
  );
}

export function HiddenPanelStrip({ panel }: { panel: SidePanel }) {
  const { t } = useTranslation();
  const name = t(`panels.${panel}`);
  const setLayout = useEditor((s) => s.setPanelLayout);
  return (
    <div className={`panel-strip strip-${panel}`}>
      <button
        type="button"
        aria-label={t('panels.show', { panel: name })}
        title={t('panels.show', { panel: name })}
        onClick={() => setLayout({ [panel]: true })}
      >
        <span aria-hidden="true">{name}</span>
      </button>
    </div>
  );
}
