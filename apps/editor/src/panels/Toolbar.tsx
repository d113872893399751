import { Fragment, useRef, type ReactNode } from 'react';
import { useTranslation } from 'react-i18next';
import { exportDocument, newDocument, openFiles, openSample, revertToSaved, SAMPLES } from '../files/fileActions';
import { MODES } from '../store/uiSlice';
import { useEditor } from '../store/store';
import { MoreMenu } from './MoreMenu';
import { useToolbarOverflow } from './toolbarOverflow';

/** What the file inputs accept: a .glb, or a .gltf with its .bin and images. */
export const MODEL_FILE_TYPES =
  '.glb,.gltf,.fbx,.bin,.png,.jpg,.jpeg,.webp,.ktx2,model/gltf-binary,model/gltf+json,image/*';

/** The controls that give way to the More menu when the window is narrow, the least used first. */
const GIVE_WAY = [
  'about',
  'shortcuts',
  'exportGltf',
  'exportGlb',
  'revert',
  'samples',
  'import',
  'export',
  'open',
  'new',
  'redo',
  'undo',
] as const;
type ItemId = (typeof GIVE_WAY)[number];

export function Toolbar() {
  const { t, i18n } = useTranslation();
  const mode = useEditor((s) => s.mode);
  const setMode = useEditor((s) => s.setMode);
  const canUndo = useEditor((s) => s.history.past.length > 0);
  const canRedo = useEditor((s) => s.history.future.length > 0);
  const undoLabel = useEditor((s) => s.history.past[s.history.past.length - 1]?.label);
  const redoLabel = useEditor((s) => s.history.future[0]?.label);
  const undo = useEditor((s) => s.undo);
  const redo = useEditor((s) => s.redo);
  const canRevert = useEditor((s) => s.lastOpened !== null);
  const openPanel = useEditor((s) => s.openPanel);
  const openInput = useRef<HTMLInputElement>(null);
  const bar = useRef<HTMLElement>(null);
  const inMore = useToolbarOverflow(bar, GIVE_WAY, i18n.language);

  const onFiles = (input: HTMLInputElement) => {
    const files = [...(input.files ?? [])];
    input.value = ''; // the same file can be chosen again
    void openFiles(files);
  };

  const controls: Record<ItemId, ReactNode> = {
    new: (
      <button type="button" onClick={() => void newDocument()}>
        {t('toolbar.new')}
      </button>
    ),
    open: (
      <button type="button" onClick={() => openInput.current?.click()}>
        {t('toolbar.open')}
      </button>
    ),
    import: (
      <label className="button file-button">
        {t('toolbar.import')}
        <input
          type="file"
          multiple
          accept={MODEL_FILE_TYPES}
          aria-label={t('toolbar.import')}
          onChange={(e) => onFiles(e.currentTarget)}
        />
      </label>
    ),
    samples: (
      <select
        className="sample-select"
        aria-label={t('toolbar.openSample')}
        value=""
        onChange={(e) => {
          const kind = e.currentTarget.value as keyof typeof SAMPLES;
          if (kind in SAMPLES) void openSample(kind);
        }}
      >
        <option value="">{t('toolbar.samples')}</option>
        {(Object.keys(SAMPLES) as (keyof typeof SAMPLES)[]).map((k) => (
          <option key={k} value={k}>
            {t(`samples.${k}`)}
          </option>
        ))}
      </select>
    ),
    revert: (
      <button type="button" onClick={() => void revertToSaved()} disabled={!canRevert}>
        {t('toolbar.revert')}
      </button>
    ),
    export: (
      <button type="button" onClick={() => openPanel('export')} title={t('toolbar.exportTitle')}>
        {t('toolbar.export')}
      </button>
    ),
    exportGlb: (
      <button type="button" onClick={() => void exportDocument('glb')}>
        {t('toolbar.exportGlb')}
      </button>
    ),
    exportGltf: (
      <button type="button" onClick={() => void exportDocument('gltf')}>
        {t('toolbar.exportGltf')}
      </button>
    ),
    undo: (
      <button
        type="button"
        onClick={undo}
        disabled={!canUndo}
        title={undoLabel ? t('toolbar.undoNamedTitle', { label: undoLabel }) : t('toolbar.undoTitle')}
      >
        {t('toolbar.undo')}
      </button>
    ),
    redo: (
      <button
        type="button"
        onClick={redo}
        disabled={!canRedo}
        title={redoLabel ? t('toolbar.redoNamedTitle', { label: redoLabel }) : t('toolbar.redoTitle')}
      >
        {t('toolbar.redo')}
      </button>
    ),
    shortcuts: (
      <button type="button" onClick={() => openPanel('shortcuts')} title={t('toolbar.shortcutsTitle')}>
        {t('toolbar.shortcuts')}
      </button>
    ),
    about: (
      <button type="button" onClick={() => openPanel('about')}>
        {t('toolbar.about')}
      </button>
    ),
  };
  const groups: readonly { name: string; items: readonly ItemId[]; className?: string }[] = [
    {
      name: t('toolbar.file'),
      items: ['new', 'open', 'import', 'samples', 'revert', 'export', 'exportGlb', 'exportGltf'],
    },
    { name: t('toolbar.history'), items: ['undo', 'redo'] },
    { name: t('toolbar.help'), items: ['shortcuts', 'about'], className: 'end' },
  ];
  const group = (g: (typeof groups)[number]) => {
    const shown = g.items.filter((id) => !inMore.has(id));
    if (shown.length === 0) return null;
    return (
      <div
        key={g.name}
        className={`toolbar-group${g.className ? ` ${g.className}` : ''}`}
        role="group"
        aria-label={g.name}
      >
        {shown.map((id) => (
          <Fragment key={id}>{controls[id]}</Fragment>
        ))}
      </div>
    );
  };

  return (
    <header ref={bar} className="toolbar" role="toolbar" aria-label={t('toolbar.label')}>
      <span className="brand" aria-hidden="true">
        ⟡ Bonework
      </span>
      {/* Open… clicks this input, from the bar or from More. */}
      <input
        ref={openInput}
        type="file"
        multiple
        accept={MODEL_FILE_TYPES}
        hidden
        aria-label={t('toolbar.openFile')}
        onChange={(e) => onFiles(e.currentTarget)}
      />
      {group(groups[0])}
      {group(groups[1])}
      <div className="mode-tabs" role="tablist" aria-label={t('toolbar.mode')}>
        {MODES.map((m) => (
          <button
            key={m.id}
            type="button"
            role="tab"
            aria-selected={mode === m.id}
            aria-controls="viewport-panel"
            tabIndex={mode === m.id ? 0 : -1}
            className={mode === m.id ? 'active' : ''}
            onClick={() => setMode(m.id)}
            onKeyDown={(e) => {
              if (e.key !== 'ArrowRight' && e.key !== 'ArrowLeft') return;
              const i = MODES.findIndex((x) => x.id === mode);
              const next = MODES[(i + (e.key === 'ArrowRight' ? 1 : MODES.length - 1)) % MODES.length];
              setMode(next.id);
              (e.currentTarget.parentElement?.querySelector(`[data-mode="${next.id}"]`) as HTMLElement | null)?.focus();
            }}
            data-mode={m.id}
          >
            {t(`modes.${m.id}`)}
          </button>
        ))}
      </div>
      {group(groups[2])}
      {inMore.size > 0 && (
        <MoreMenu>
          {groups
            .flatMap((g) => g.items.filter((id) => inMore.has(id)))
            .map((id) => (
              <Fragment key={id}>{controls[id]}</Fragment>
            ))}
        </MoreMenu>
      )}
    </header>
  );
}
