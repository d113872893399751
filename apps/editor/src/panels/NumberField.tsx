import { useState } from 'react';

interface Props {
  readonly label: string;
  readonly value: number;
  readonly step?: number;
  /** Called once per finished edit (Enter or leaving the field), never while typing. */
  onCommit(value: number): void;
}

const format = (v: number) => String(Math.round(v * 1e4) / 1e4);

/** A numeric field that commits on Enter or blur, so that each edit is one undo step. */
export function NumberField({ label, value, step = 0.1, onCommit }: Props) {
  // What the user has typed, from the first keystroke until the edit ends; otherwise (focused or not) the field
  // shows the value as it is now: a playing clip changes it every frame, and a copy taken on focus would be
  // written back, as an edit, when the field loses the focus untouched.
  const [text, setText] = useState<string | null>(null);
  const commit = () => {
    if (text === null) return;
    setText(null);
    const v = Number(text);
    if (text.trim() === '' || !Number.isFinite(v)) return;
    if (format(v) !== format(value)) onCommit(v);
  };
  return (
    <input
      className="number"
      type="number"
      step={step}
      aria-label={label}
      value={text ?? format(value)}
      onChange={(e) => setText(e.currentTarget.value)}
      onBlur={commit}
      onKeyDown={(e) => {
        // Enter commits by leaving the field (onBlur), so that shortcuts reach the app again, as in Blender.
        if (e.key === 'Enter') e.currentTarget.blur();
        // Escape drops what was typed: the field shows the live value again and leaving it commits nothing.
        if (e.key === 'Escape') setText(null);
      }}
    />
  );
}
