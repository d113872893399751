// The one rule for "the user is typing in a field": while they are, keys are text, never shortcuts or tools.
// Checkboxes, radios, buttons, sliders and file pickers take no text, so shortcuts still work on them.

const NOT_TEXT = new Set(['checkbox', 'radio', 'button', 'submit', 'reset', 'range', 'file', 'color', 'image']);

/** Whether a key pressed on `target` is typed into a field (text or number input, text area, select, editable). */
export function isTypingInField(target: EventTarget | null): boolean {
  if (typeof HTMLElement === 'undefined' || !(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement)
    return true;
  return target instanceof HTMLInputElement && !NOT_TEXT.has(target.type);
}
