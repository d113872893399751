// The toolbar's More menu: the controls that do not fit, the same controls as in the bar, in a list under one
// button. A disclosure (aria-expanded), since it holds a select and a file picker beside buttons: Enter or a click
// opens it with the focus on its first control, the arrow keys move between them, Esc closes it and gives the focus
// back, and it closes once a control in it has done its job or the focus leaves it.
import { useEffect, useRef, useState, type ReactNode } from 'react';
import { useTranslation } from 'react-i18next';

const FOCUSABLE = 'button:not(:disabled), select:not(:disabled), label.button input';

export function MoreMenu({ children }: { children: ReactNode }) {
  const { t } = useTranslation();
  const [open, setOpen] = useState(false);
  const button = useRef<HTMLButtonElement>(null);
  const menu = useRef<HTMLDivElement>(null);

  const items = () => [...(menu.current?.querySelectorAll<HTMLElement>(FOCUSABLE) ?? [])];
  const close = (refocus: boolean) => {
    setOpen(false);
    if (refocus) button.current?.focus();
  };

  useEffect(() => {
    if (!open) return;
    items()[0]?.focus();
    const outside = (e: PointerEvent) => {
      const target = e.target as Node;
      if (!menu.current?.contains(target) && !button.current?.contains(target)) setOpen(false);
    };
    document.addEventListener('pointerdown', outside);
    return () => document.removeEventListener('pointerdown', outside);
  }, [open]);

  return (
    <div className="toolbar-more">
      <button
        ref={button}
        type="button"
        aria-expanded={open}
        aria-controls="toolbar-more-menu"
        title={t('toolbar.moreTitle')}
        onClick={() => setOpen(!open)}
        onKeyDown={(e) => {
          if (e.key === 'ArrowDown' && !open) {
            setOpen(true);
            e.preventDefault();
          }
        }}
      >
        {t('toolbar.more')} ▾
      </button>
      {open && (
        <div
          ref={menu}
          id="toolbar-more-menu"
          className="more-menu"
          role="group"
          aria-label={t('toolbar.moreMenu')}
          onKeyDown={(e) => {
            if (e.key === 'Escape') {
              e.stopPropagation(); // the menu's Esc, not the editor's
              close(true);
              return;
            }
            if ((e.key !== 'ArrowDown' && e.key !== 'ArrowUp') || (e.target as HTMLElement).tagName === 'SELECT')
              return;
            const list = items();
            const i = list.indexOf(document.activeElement as HTMLElement);
            list[(i + (e.key === 'ArrowDown' ? 1 : list.length - 1)) % list.length]?.focus();
            e.preventDefault();
          }}
          onClick={(e) => {
            // A button has done its job; a file picker or a select is done when it changes.
            if ((e.target as HTMLElement).closest('button')) close(false);
          }}
          onChange={() => close(true)}
          onBlur={(e) => {
            const next = e.relatedTarget as Node | null;
            if (next && !menu.current?.contains(next) && next !== button.current) setOpen(false);
          }}
        >
          {children}
        </div>
      )}
    </div>
  );
}
