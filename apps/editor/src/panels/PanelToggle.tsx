// Hide and show the side panels: a button in each panel's head, and a slim strip where a hidden panel was.
import { useEditor } from '../store/store';

type SidePanel = 'outliner' | 'properties';
const NAMES: Record<SidePanel, string> = { outliner: 'Outliner', properties: 'Properties' };

export function HidePanelButton({ panel }: { panel: SidePanel }) {
  const setLayout = useEditor((s) => s.setPanelLayout);
  return (
    <button
      type="button"
      className="panel-hide"
      aria-label={`Hide ${NAMES[panel]}`}
      title={`Hide ${NAMES[panel]} (the viewport takes the room)`}
      onClick={() => setLayout({ [panel]: false })}
    >
      <span aria-hidden="true">{panel === 'outliner' ? '⟨' : '⟩'}</span>
    </button>
  );
}

export function HiddenPanelStrip({ panel }: { panel: SidePanel }) {
  const setLayout = useEditor((s) => s.setPanelLayout);
  return (
    <div className={`panel-strip strip-${panel}`}>
      <button
        type="button"
        aria-label={`Show ${NAMES[panel]}`}
        title={`Show ${NAMES[panel]}`}
        onClick={() => setLayout({ [panel]: true })}
      >
        <span aria-hidden="true">{NAMES[panel]}</span>
      </button>
    </div>
  );
}
