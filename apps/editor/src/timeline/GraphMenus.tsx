// The graph editor's two menus, Blender's T (interpolation and easing presets) and V (handle type): on
// the selected keys, each item one undo step. Opened from their buttons or by the shortcut.
import { useEffect, useRef } from 'react';
import { HANDLE_TYPES } from '@bonework/skeleton';
import { EASING_LABEL, HANDLE_LABEL, type EasingPreset } from '../commands/handleCommands';
import { easeSelected, setSelectedHandleType } from './graphActions';

export type GraphMenu = 'interpolation' | 'handles' | null;

const PRESETS: readonly EasingPreset[] = ['ease-in', 'ease-out', 'ease-in-out', 'linear', 'constant'];

function Menu(props: { label: string; items: readonly { label: string; run(): void }[]; onClose(): void }) {
  const first = useRef<HTMLButtonElement>(null);
  useEffect(() => first.current?.focus(), []);
  return (
    <div
      role="menu"
      aria-label={props.label}
      className="insert-menu graph-menu"
      onKeyDown={(e) => {
        if (e.key === 'Escape') {
          e.preventDefault();
          e.stopPropagation();
          props.onClose();
        }
      }}
    >
      {props.items.map((item, i) => (
        <button
          key={item.label}
          ref={i === 0 ? first : undefined}
          type="button"
          role="menuitem"
          onClick={() => {
            props.onClose();
            item.run();
          }}
        >
          {item.label}
        </button>
      ))}
    </div>
  );
}

export function GraphMenus(props: { open: GraphMenu; onOpen(menu: GraphMenu): void }) {
  const { open, onOpen } = props;
  const close = () => onOpen(null);
  return (
    <div className="graph-tools">
      <div className="insert-key">
        <button
          type="button"
          aria-haspopup="menu"
          aria-expanded={open === 'interpolation'}
          title="Interpolation and easing of the selected keys (T)"
          onClick={() => onOpen(open === 'interpolation' ? null : 'interpolation')}
        >
          Interpolation
        </button>
        {open === 'interpolation' && (
          <Menu
            label="Interpolation"
            onClose={close}
            items={PRESETS.map((p) => ({ label: EASING_LABEL[p], run: () => easeSelected(p) }))}
          />
        )}
      </div>
      <div className="insert-key">
        <button
          type="button"
          aria-haspopup="menu"
          aria-expanded={open === 'handles'}
          title="Handle type of the selected keys (V)"
          onClick={() => onOpen(open === 'handles' ? null : 'handles')}
        >
          Handles
        </button>
        {open === 'handles' && (
          <Menu
            label="Handle type"
            onClose={close}
            items={HANDLE_TYPES.map((h) => ({ label: HANDLE_LABEL[h], run: () => setSelectedHandleType(h) }))}
          />
        )}
      </div>
    </div>
  );
}
