// The Key menu of the timeline: key tools on the active clip (the selected bones' keys, or all of them).
// Simplify and Scale ask for their number in the menu itself; every other item runs at once.
import { useEffect, useRef, useState } from 'react';
import { useEditor } from '../store/store';
import {
  bakeRange,
  cleanKeys,
  loopMatchKeys,
  reverseKeys,
  scaleKeysAroundPlayhead,
  simplifyKeys,
  snapKeys,
} from './keyTools';

type Form = 'simplify' | 'scale' | null;

const TOOLS: readonly { label: string; title: string; run(): unknown }[] = [
  { label: 'Clean', title: 'Remove the keys that their neighbours already give', run: cleanKeys },
  { label: 'Snap to frames', title: 'Move every key to the nearest whole frame', run: snapKeys },
  { label: 'Reverse', title: 'Play the keys of the play range backwards', run: reverseKeys },
  { label: 'Loop-match', title: 'Make the last key of every channel equal its first', run: loopMatchKeys },
  { label: 'Bake range', title: 'A key on every frame of the play range', run: bakeRange },
];

/** A number input that keeps what is typed; `onValue` gets it when it is a number. */
function Amount(props: { label: string; value: number; step: number; onValue(v: number): void }) {
  return (
    <label className="field small">
      <span>{props.label}</span>
      <input
        type="number"
        aria-label={props.label}
        step={props.step}
        min={0}
        defaultValue={props.value}
        onChange={(e) => {
          const v = Number(e.currentTarget.value);
          if (e.currentTarget.value.trim() !== '' && Number.isFinite(v)) props.onValue(v);
        }}
      />
    </label>
  );
}

export function KeyToolsMenu() {
  const hasClip = useEditor((s) => s.playback.clip !== null && s.edit.rig.clips[s.playback.clip] !== undefined);
  const [open, setOpen] = useState(false);
  const [form, setForm] = useState<Form>(null);
  const [rotation, setRotation] = useState(0.5);
  const [location, setLocation] = useState(0.001);
  const [factor, setFactor] = useState(2);
  const first = useRef<HTMLButtonElement>(null);
  useEffect(() => {
    if (open && form === null) first.current?.focus();
  }, [open, form]);
  const close = () => {
    setOpen(false);
    setForm(null);
  };
  const run = (action: () => unknown) => {
    close();
    action();
  };
  return (
    <div className="insert-key">
      <button
        type="button"
        aria-haspopup="menu"
        aria-expanded={open}
        disabled={!hasClip}
        title="Key tools: on the selected bones' keys, or the whole clip when no bone is selected"
        onClick={() => (open ? close() : setOpen(true))}
      >
        Key
      </button>
      {open && (
        <div
          role="menu"
          aria-label="Key tools"
          className="insert-menu key-tools"
          onKeyDown={(e) => {
            if (e.key === 'Escape') {
              e.preventDefault();
              e.stopPropagation();
              close();
            }
          }}
        >
          <button
            ref={first}
            type="button"
            role="menuitem"
            aria-expanded={form === 'simplify'}
            onClick={() => setForm('simplify')}
          >
            Simplify…
          </button>
          {form === 'simplify' && (
            <form
              className="key-tool-form"
              aria-label="Simplify keys"
              onSubmit={(e) => {
                e.preventDefault();
                run(() => simplifyKeys({ rotation, translation: location, scale: location }));
              }}
            >
              <Amount label="Rotation tolerance (°)" value={rotation} step={0.1} onValue={setRotation} />
              <Amount label="Location tolerance" value={location} step={0.001} onValue={setLocation} />
              <button type="submit">Simplify</button>
            </form>
          )}
          {TOOLS.map((tool) => (
            <button key={tool.label} type="button" role="menuitem" title={tool.title} onClick={() => run(tool.run)}>
              {tool.label}
            </button>
          ))}
          <button type="button" role="menuitem" aria-expanded={form === 'scale'} onClick={() => setForm('scale')}>
            Scale around playhead…
          </button>
          {form === 'scale' && (
            <form
              className="key-tool-form"
              aria-label="Scale keys"
              onSubmit={(e) => {
                e.preventDefault();
                run(() => scaleKeysAroundPlayhead(factor));
              }}
            >
              <Amount label="Scale factor" value={factor} step={0.1} onValue={setFactor} />
              <button type="submit">Scale</button>
            </form>
          )}
        </div>
      )}
    </div>
  );
}
