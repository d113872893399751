// Export…: the file's format and what it is for (a preset: glTF, Godot, Unity, Unreal, VRM), with what the
// preset does, its bone naming, in-place clips and, for VRM, the meta fields. The presets are gltf-io's own
// data (loaded with gltf-io, which the page loads only to export); the choices are kept per device.
import { useEffect, useState } from 'react';
import type { BoneNaming, ExportPreset, PresetId, VrmMeta } from '@bonework/gltf-io';
import { exportDocument } from '../files/fileActions';
import { loadExportSettings, saveExportSettings, type ExportSettings } from '../files/exportSettings';
import { loadGltfIo } from '../files/gltfFiles';

interface Catalogue {
  readonly presets: readonly ExportPreset[];
  readonly namings: readonly { readonly id: BoneNaming; readonly label: string }[];
}

export function ExportDialogBody({ onClose }: { onClose(): void }) {
  const [catalogue, setCatalogue] = useState<Catalogue | null>(null);
  const [settings, setSettings] = useState<ExportSettings>(loadExportSettings);
  const [error, setError] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);
  useEffect(() => {
    let live = true;
    loadGltfIo().then(
      (io) => live && setCatalogue({ presets: io.PRESETS, namings: io.BONE_NAMINGS }),
      (failure: unknown) => live && setError(`Could not load the exporter: ${String(failure)}`),
    );
    return () => {
      live = false;
    };
  }, []);
  const change = (patch: Partial<ExportSettings>) => {
    const next = { ...settings, ...patch };
    setSettings(next);
    saveExportSettings(next);
    setError(null);
  };
  const changeVrm = (patch: Partial<VrmMeta>) => change({ vrm: { ...settings.vrm, ...patch } });
  const preset = catalogue?.presets.find((p) => p.id === settings.preset) ?? catalogue?.presets[0];
  const naming = preset?.namings.includes(settings.naming) ? settings.naming : 'keep';

  const run = async () => {
    if (!preset) return;
    setBusy(true);
    const refused = await exportDocument(
      settings.format,
      { preset: preset.id, presetOptions: { naming, inPlace: settings.inPlace, vrm: settings.vrm } },
      'return',
    );
    setBusy(false);
    if (refused) setError(refused);
    else onClose();
  };

  if (!catalogue || !preset)
    return error ? (
      <p className="error-text" role="alert">
        {error}
      </p>
    ) : (
      <p role="status">Loading the export presets…</p>
    );
  return (
    <>
      <h2>Export</h2>
      <label className="field">
        Preset
        <select
          aria-label="Export preset"
          value={preset.id}
          onChange={(e) => change({ preset: e.currentTarget.value as PresetId })}
        >
          {catalogue.presets.map((p) => (
            <option key={p.id} value={p.id}>
              {p.label}
            </option>
          ))}
        </select>
      </label>
      <ul className="hint" aria-label="What the preset does">
        {preset.does.map((line) => (
          <li key={line}>{line}</li>
        ))}
      </ul>
      <fieldset className="export-group">
        <legend>Format</legend>
        {(['glb', 'gltf'] as const).map((format) => (
          <label key={format}>
            <input
              type="radio"
              name="export-format"
              checked={settings.format === format}
              onChange={() => change({ format })}
            />
            {format === 'glb' ? 'GLB (one binary file)' : 'glTF (JSON, buffers embedded)'}
          </label>
        ))}
      </fieldset>
      {preset.namings.length > 1 && (
        <label className="field">
          Bone names
          <select
            aria-label="Bone names"
            value={naming}
            onChange={(e) => change({ naming: e.currentTarget.value as BoneNaming })}
          >
            {preset.namings.map((id) => (
              <option key={id} value={id}>
                {catalogue.namings.find((n) => n.id === id)?.label ?? id}
              </option>
            ))}
          </select>
        </label>
      )}
      <label className="field">
        <input
          type="checkbox"
          checked={settings.inPlace}
          onChange={(e) => change({ inPlace: e.currentTarget.checked })}
        />
        In-place clips (the hips keep their height, not their travel)
      </label>
      {preset.vrm && <VrmFields meta={settings.vrm} onChange={changeVrm} />}
      {error && (
        <p className="error-text" role="alert">
          {error}
        </p>
      )}
      <div className="dialog-buttons">
        <button type="button" className="cancel" onClick={onClose}>
          Cancel
        </button>
        <button type="button" className="apply" disabled={busy} onClick={() => void run()}>
          {busy ? 'Exporting…' : 'Export'}
        </button>
      </div>
    </>
  );
}

/** VRM meta: who made the avatar and what others may do with it (VRM 1.0's licence fields). */
function VrmFields({ meta, onChange }: { meta: VrmMeta; onChange(patch: Partial<VrmMeta>): void }) {
  return (
    <fieldset className="export-group">
      <legend>VRM avatar</legend>
      <label>
        Avatar name
        <input type="text" value={meta.name ?? ''} onChange={(e) => onChange({ name: e.currentTarget.value })} />
      </label>
      <label>
        Authors (comma-separated)
        <input
          type="text"
          value={(meta.authors ?? []).join(', ')}
          onChange={(e) => onChange({ authors: e.currentTarget.value.split(',').map((a) => a.trimStart()) })}
        />
      </label>
      <label>
        Commercial use
        <select
          value={meta.commercialUsage ?? 'personalNonProfit'}
          onChange={(e) => onChange({ commercialUsage: e.currentTarget.value as VrmMeta['commercialUsage'] })}
        >
          <option value="personalNonProfit">Personal, non-profit</option>
          <option value="personalProfit">Personal, for profit</option>
          <option value="corporation">Corporations too</option>
        </select>
      </label>
      <label>
        Credit
        <select
          value={meta.creditNotation ?? 'required'}
          onChange={(e) => onChange({ creditNotation: e.currentTarget.value as VrmMeta['creditNotation'] })}
        >
          <option value="required">Credit required</option>
          <option value="unnecessary">Credit not needed</option>
        </select>
      </label>
      <label>
        Modification
        <select
          value={meta.modification ?? 'prohibited'}
          onChange={(e) => onChange({ modification: e.currentTarget.value as VrmMeta['modification'] })}
        >
          <option value="prohibited">Not allowed</option>
          <option value="allowModification">Allowed</option>
          <option value="allowModificationRedistribution">Allowed, and redistributing the changes</option>
        </select>
      </label>
      <label>
        <input
          type="checkbox"
          checked={meta.allowRedistribution ?? false}
          onChange={(e) => onChange({ allowRedistribution: e.currentTarget.checked })}
        />
        Others may redistribute the avatar
      </label>
    </fieldset>
  );
}
