// Modal dialogs: the confirmation before losing unsaved work, the shortcut list, About, Export and Import animations.
import { useEffect, useRef, type ReactNode } from 'react';
import {
  applyAnimationImport,
  boneMapJson,
  cancelAnimationImport,
  chooseClip,
  loadBoneMap,
  setBonePair,
  setImportOptions,
  usePendingImport,
} from '../files/animationImport';
import { Trans, useTranslation } from 'react-i18next';
import { LanguageSetting } from '../i18n/LanguageSetting';
import { SHORTCUTS } from '../keyboard/shortcuts';
import { ExportDialogBody } from './ExportDialog';
import { useEditor } from '../store/store';
import { downloadBlob } from '../files/download';

function Dialog({
  label,
  onClose,
  children,
  initialFocus,
}: {
  label: string;
  onClose(): void;
  children: ReactNode;
  initialFocus?: string;
}) {
  const ref = useRef<HTMLDivElement>(null);
  useEffect(() => {
    const previous = document.activeElement as HTMLElement | null;
    const first =
      (initialFocus && ref.current?.querySelector<HTMLElement>(initialFocus)) ||
      ref.current?.querySelector<HTMLElement>('button');
    first?.focus();
    return () => previous?.focus?.();
  }, [initialFocus]);
  return (
    <div className="backdrop" onMouseDown={(e) => e.target === e.currentTarget && onClose()}>
      <div
        ref={ref}
        className="dialog"
        role="dialog"
        aria-modal="true"
        aria-label={label}
        onKeyDown={(e) => {
          e.stopPropagation();
          if (e.key === 'Escape') onClose();
          if (e.key === 'Tab') {
            // Keep the focus inside the dialog.
            const items = [...(ref.current?.querySelectorAll<HTMLElement>('button, a[href], input, select') ?? [])];
            const i = items.indexOf(document.activeElement as HTMLElement);
            const next = items[(i + (e.shiftKey ? items.length - 1 : 1)) % items.length];
            next?.focus();
            e.preventDefault();
          }
        }}
      >
        {children}
      </div>
    </div>
  );
}

export function ConfirmDialog() {
  const { t } = useTranslation();
  const question = useEditor((s) => s.confirmation);
  const answer = useEditor((s) => s.answer);
  if (!question) return null;
  return (
    <Dialog label={question.title} onClose={() => answer(false)} initialFocus=".cancel">
      <h2>{question.title}</h2>
      <p>{question.message}</p>
      <div className="dialog-buttons">
        <button type="button" className="cancel" onClick={() => answer(false)}>
          {t('dialog.cancel')}
        </button>
        <button type="button" className="danger" onClick={() => answer(true)}>
          {question.confirmLabel}
        </button>
      </div>
    </Dialog>
  );
}

export function PanelDialogs() {
  const { t } = useTranslation();
  const panel = useEditor((s) => s.panel);
  const openPanel = useEditor((s) => s.openPanel);
  const close = () => openPanel(null);
  if (panel === 'shortcuts') {
    return (
      <Dialog label={t('shortcutsDialog.title')} onClose={close}>
        <h2>{t('shortcutsDialog.title')}</h2>
        <table className="shortcuts">
          <tbody>
            {SHORTCUTS.map((s) => (
              <tr key={s.keys}>
                <th scope="row">
                  <kbd>{s.keys}</kbd>
                </th>
                <td>{s.action}</td>
              </tr>
            ))}
          </tbody>
        </table>
        <p className="hint">{t('shortcutsDialog.viewport')}</p>
        <div className="dialog-buttons">
          <button type="button" onClick={close}>
            {t('dialog.close')}
          </button>
        </div>
      </Dialog>
    );
  }
  if (panel === 'export') {
    return (
      <Dialog label="Export" onClose={close}>
        <ExportDialogBody onClose={close} />
      </Dialog>
    );
  }
  if (panel === 'about') {
    return (
      <Dialog label={t('about.title')} onClose={close}>
        <h2>{t('about.title')}</h2>
        <p>{t('about.summary')}</p>
        <h3>{t('about.settings')}</h3>
        <LanguageSetting />
        <h3>{t('about.samples')}</h3>
        <p>
          <Trans i18nKey="about.fox" components={[<strong key="name" />, <code key="license" />]} />
        </p>
        <p>
          <Trans
            i18nKey="about.unrigged"
            components={[<strong key="name" />, <code key="script" />, <code key="license" />]}
          />
        </p>
        <p>
          <Trans
            i18nKey="about.apose"
            components={[<strong key="name" />, <code key="script" />, <code key="license" />]}
          />
        </p>
        <p>
          <Trans
            i18nKey="about.layered"
            components={[<strong key="name" />, <code key="script" />, <code key="license" />]}
          />
        </p>
        <div className="dialog-buttons">
          <button type="button" onClick={close}>
            {t('dialog.close')}
          </button>
        </div>
      </Dialog>
    );
  }
  return null;
}

/** Import animations… and the Library: the clips, and the bone map for checking and fixing before Apply. */
export function ImportAnimationsDialog() {
  const pending = usePendingImport();
  const targets = useEditor((s) => s.edit.rig.skeleton.bones);
  if (!pending) return null;
  const { motion, report, map, chosen, inPlace, plantFeet, kind, previewProblem } = pending;
  const found = new Map(report.mapped.map((m) => [m.target, m]));
  const sources = motion.skeleton.bones.map((b) => b.name);
  const mappedCount = Object.keys(map).length;
  const title = kind === 'library' ? 'Clip library' : 'Import animations';
  return (
    <Dialog label={title} onClose={cancelAnimationImport} initialFocus=".apply">
      <h2>
        {kind !== 'library'
          ? `Import animations from ${motion.name}`
          : pending.library === 'quadruped'
            ? 'Clip library: starter clips for quadrupeds (CC0)'
            : 'Clip library: starter clips for humanoids (CC0)'}
      </h2>
      <h3>Clips</h3>
      <ul aria-label={kind === 'library' ? 'Library clips' : 'Clips to import'} className="clip-choices">
        {motion.clips.map((clip, i) => (
          <li key={i}>
            <label className="check">
              <input
                type="checkbox"
                checked={chosen[i]}
                aria-label={`Add ${clip.name || `clip ${i}`}`}
                onChange={(e) => chooseClip(i, e.currentTarget.checked)}
              />{' '}
              {clip.name || `clip ${i}`} <span className="hint">({clip.duration.toFixed(2)} s)</span>
            </label>
          </li>
        ))}
      </ul>
      <p className="hint" role="status">
        {previewProblem ??
          `Playing ${motion.clips[chosen.indexOf(true)]?.name ?? ''} on your rig (a preview: nothing is added until Apply)`}
      </p>
      <h3>
        Bone map: {mappedCount} mapped, {targets.length - mappedCount} unmapped
      </h3>
      <div className="bone-map">
        <table aria-label="Mapped bones">
          <thead>
            <tr>
              <th scope="col">Target bone</th>
              <th scope="col">Source bone</th>
              <th scope="col">Found by</th>
              <th scope="col">
                <span className="visually-hidden">Clear</span>
              </th>
            </tr>
          </thead>
          <tbody>
            {targets.map(({ name }) => {
              const auto = found.get(name);
              const source = map[name] ?? '';
              const by = !source
                ? (report.unmapped.find((u) => u.bone === name)?.reason ?? (auto ? 'cleared' : 'unmapped'))
                : auto && auto.source === source
                  ? auto.role
                    ? `${auto.by} (${auto.role})`
                    : auto.by
                  : 'edited';
              return (
                <tr key={name}>
                  <th scope="row">{name}</th>
                  <td>
                    <select
                      aria-label={`Source bone for ${name}`}
                      value={source}
                      onChange={(e) => setBonePair(name, e.currentTarget.value || null)}
                    >
                      <option value="">(none: keeps its rest)</option>
                      {sources.map((b) => (
                        <option key={b} value={b}>
                          {b}
                        </option>
                      ))}
                    </select>
                  </td>
                  <td>{by}</td>
                  <td>
                    <button
                      type="button"
                      aria-label={`Clear ${name}`}
                      disabled={!source}
                      onClick={() => setBonePair(name, null)}
                    >
                      Clear
                    </button>
                  </td>
                </tr>
              );
            })}
          </tbody>
        </table>
      </div>
      <div className="dialog-row">
        <button type="button" onClick={() => downloadBlob('bone-map.json', boneMapJson(map), 'application/json')}>
          Save map…
        </button>
        <label className="button file-button" title="A bone map saved here or written for rig retarget --map">
          Load map…
          <input
            type="file"
            accept=".json,application/json"
            aria-label="Load bone map"
            onChange={(e) => {
              const file = e.currentTarget.files?.[0];
              e.currentTarget.value = '';
              if (file) void file.text().then(loadBoneMap);
            }}
          />
        </label>
      </div>
      {motion.warnings.length > 0 && (
        <ul className="hint" aria-label="Warnings about the file">
          {motion.warnings.map((w, i) => (
            <li key={i}>{w}</li>
          ))}
        </ul>
      )}
      <label className="field">
        <input
          type="checkbox"
          checked={inPlace}
          onChange={(e) => setImportOptions({ inPlace: e.currentTarget.checked })}
        />
        In place
      </label>
      <label className="field">
        <input
          type="checkbox"
          checked={plantFeet}
          onChange={(e) => setImportOptions({ plantFeet: e.currentTarget.checked })}
        />
        Plant feet
      </label>
      <div className="dialog-buttons">
        <button type="button" className="cancel" onClick={cancelAnimationImport}>
          Cancel
        </button>
        <button type="button" className="apply" onClick={() => applyAnimationImport()}>
          Apply
        </button>
      </div>
    </Dialog>
  );
}

export function ErrorBanner() {
  const { t } = useTranslation();
  const error = useEditor((s) => s.error);
  const hint = useEditor((s) => s.errorHint);
  const showError = useEditor((s) => s.showError);
  if (!error) return null;
  return (
    <div className="banner error" role="alert">
      <div className="banner-text">
        <span className="cause">{error}</span>
        {hint && <span className="hint">{hint}</span>}
      </div>
      <button type="button" onClick={() => showError(null)}>
        {t('dialog.dismiss')}
      </button>
    </div>
  );
}

/** Warnings of the last open, e.g. a texture that was left out: the model opened, but not all of it. */
export function WarningBanner() {
  const { t } = useTranslation();
  const warnings = useEditor((s) => s.warnings);
  const showWarnings = useEditor((s) => s.showWarnings);
  if (warnings.length === 0) return null;
  return (
    <section className="banner warning" aria-label={t('dialog.warningsLabel')}>
      <ul className="banner-text">
        {warnings.map((warning, i) => (
          <li key={i}>{warning}</li>
        ))}
      </ul>
      <button type="button" onClick={() => showWarnings([])}>
        {t('dialog.dismissWarnings')}
      </button>
    </section>
  );
}

export function LoadingProgress() {
  const { t } = useTranslation();
  const progress = useEditor((s) => s.progress);
  if (progress === null) return null;
  return (
    <div className="loading">
      <div
        role="progressbar"
        aria-label={t('dialog.loading')}
        aria-valuemin={0}
        aria-valuemax={100}
        aria-valuenow={Math.round(progress * 100)}
        className="progress"
      >
        <div className="progress-fill" style={{ width: `${Math.round(progress * 100)}%` }} />
      </div>
    </div>
  );
}
