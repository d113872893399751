// Weight Paint mode's panel: brush, options, the bones with their lock toggles, the weight tools and the
// vertex inspector. Shown only in Weight Paint mode.
import { useEffect, useMemo, useRef } from 'react';
import { edits, paintableFromSkin, vertexInfluences, type BlendMode, type Falloff } from '@bonework/skeleton';
import {
  cleanWeightsCommand,
  limitTotalCommand,
  mirrorWeightsCommand,
  normalizeAllCommand,
  setVertexWeightCommand,
  smoothAllCommand,
  type PaintTarget,
} from '../commands/paintCommands';
import type { Command } from '../commands/command';
import { NumberField } from '../panels/NumberField';
import { editorStore, useEditor } from '../store/store';
import { clampRadius, clampUnit, usePaintSettings, type PaintTool, type PenPressure } from './paintSettings';
import './paint.css';

const TOOLS: readonly [PaintTool, string][] = [
  ['draw', 'Draw'],
  ['smooth', 'Smooth'],
  ['sample', 'Sample'],
];
const BLENDS: readonly [BlendMode, string][] = [
  ['mix', 'Mix'],
  ['add', 'Add'],
  ['subtract', 'Subtract'],
];
const FALLOFFS: readonly [Falloff, string][] = [
  ['smooth', 'Smooth'],
  ['linear', 'Linear'],
  ['constant', 'Constant'],
];

const PEN_PRESSURE: readonly [PenPressure, string][] = [
  ['strength', 'Strength'],
  ['radius', 'Radius'],
  ['off', 'Off'],
];

/** Every skinned primitive of the document: what the tools work on. */
function skinnedTargets(): PaintTarget[] {
  const rig = editorStore.getState().edit.rig;
  const seen = new Set<string>();
  const out: PaintTarget[] = [];
  rig.instances.forEach((inst, instance) => {
    if (inst.skin < 0) return;
    rig.meshes[inst.mesh].primitives.forEach((p, primitive) => {
      const key = `${inst.mesh}/${primitive}`;
      if (!p.skin || seen.has(key)) return;
      seen.add(key);
      out.push({ instance, mesh: inst.mesh, primitive });
    });
  });
  return out;
}

/** Runs one tool over every skinned primitive as a single undo step. */
function runOnAll(label: string, make: (t: PaintTarget) => Command) {
  const targets = skinnedTargets();
  if (targets.length === 0) return editorStore.getState().setStatus('No skinned mesh to work on');
  editorStore.getState().run({ label, apply: (state) => targets.reduce((s, t) => make(t).apply(s), state) });
}

function Choice<T extends string>({
  label,
  options,
  value,
  onChange,
}: {
  label: string;
  options: readonly [T, string][];
  value: T;
  onChange(v: T): void;
}) {
  return (
    <div className="paint-choice" role="radiogroup" aria-label={label}>
      <span className="vector-label">{label}</span>
      {options.map(([id, name]) => (
        <button
          key={id}
          type="button"
          role="radio"
          aria-checked={value === id}
          className={value === id ? 'on' : ''}
          onClick={() => onChange(id)}
        >
          {name}
        </button>
      ))}
    </div>
  );
}

function Inspector() {
  const inspected = usePaintSettings((p) => p.inspected);
  const locked = usePaintSettings((p) => p.locked);
  const autoNormalize = usePaintSettings((p) => p.autoNormalize);
  const rig = useEditor((s) => s.edit.rig);
  const active = useEditor((s) => s.active);
  const rows = useMemo(() => {
    if (!inspected) return null;
    const inst = rig.instances[inspected.target.instance];
    const skin = rig.meshes[inspected.target.mesh]?.primitives[inspected.target.primitive]?.skin;
    const joints = inst ? rig.skins[inst.skin]?.joints : undefined;
    if (!skin || !joints || inspected.vertex >= skin.weights.length / skin.influences) return null;
    // Every influence the vertex has, even above the document's limit (the weight report flags those).
    const rows = vertexInfluences(paintableFromSkin(skin, skin.influences), inspected.vertex).map((i) => ({
      bone: joints[i.joint],
      weight: i.weight,
    }));
    // The active bone is always listed, so a weight can be typed for a bone the vertex does not have yet.
    if (active && joints.includes(active) && !rows.some((r) => r.bone === active))
      rows.push({ bone: active, weight: 0 });
    return rows;
  }, [inspected, rig, active]);
  // The inspector is below the bone list, often out of sight: bring it into view for each new vertex
  // (scrolling only; the focus stays where it is, e.g. on the viewport).
  const section = useRef<HTMLElement>(null);
  // Only the panel scrolls (scrollIntoView would scroll every ancestor, the page too, and hung the headless
  // browser in the journey test while the viewport held the pointer).
  useEffect(() => {
    const el = section.current;
    const panel = el?.closest('.properties');
    if (!el || !panel) return;
    const box = el.getBoundingClientRect(),
      view = panel.getBoundingClientRect();
    if (box.bottom > view.bottom) panel.scrollTop += Math.min(box.bottom - view.bottom, box.top - view.top);
    else if (box.top < view.top) panel.scrollTop -= view.top - box.top;
  }, [inspected]);
  if (!inspected || !rows) return <p className="hint">Alt+click the mesh to inspect a vertex.</p>;
  return (
    <section aria-label="Vertex inspector" ref={section}>
      <h3>Vertex {inspected.vertex}</h3>
      {rows.map(({ bone, weight }) => (
        <div className="vector-row" key={bone}>
          <span className="vector-label">{bone}</span>
          <NumberField
            label={`Weight of ${bone}`}
            value={weight}
            step={0.05}
            onCommit={(w) =>
              editorStore.getState().run(
                setVertexWeightCommand(inspected.target, inspected.vertex, bone, w, {
                  locked: new Set(locked),
                  autoNormalize,
                }),
              )
            }
          />
        </div>
      ))}
    </section>
  );
}

export function PaintPanel() {
  const mode = useEditor((s) => s.mode);
  const active = useEditor((s) => s.active);
  const rig = useEditor((s) => s.edit.rig);
  const p = usePaintSettings((s) => s);
  const bones = useMemo(() => [...new Set(rig.skins.flatMap((s) => s.joints))], [rig.skins]);
  if (mode !== 'weight-paint') return null;
  const limit = edits.influenceLimitOf(rig);
  const lockedSet = new Set(p.locked);

  return (
    <section className="paint-panel" aria-label="Weight paint">
      <h3>Weight paint{active ? `: ${active}` : ''}</h3>
      {bones.length === 0 && (
        <p className="hint">
          Nothing is bound yet, so there are no weights to paint: bind the mesh first (Bind, above).
        </p>
      )}
      {bones.length > 0 && !active && (
        <p className="hint">Choose a bone in the outliner (or Shift+click it) to see and paint its weights.</p>
      )}
      <Choice label="Brush" options={TOOLS} value={p.tool} onChange={(tool) => p.set({ tool })} />
      <Choice label="Blend" options={BLENDS} value={p.blend} onChange={(blend) => p.set({ blend })} />
      <Choice label="Falloff" options={FALLOFFS} value={p.falloff} onChange={(falloff) => p.set({ falloff })} />
      <Choice
        label="Pen pressure"
        options={PEN_PRESSURE}
        value={p.penPressure}
        onChange={(penPressure) => p.set({ penPressure })}
      />
      <div className="vector-row">
        <span className="vector-label">Weight</span>
        <NumberField
          label="Brush weight"
          value={p.weight}
          step={0.05}
          onCommit={(v) => p.set({ weight: clampUnit(v) })}
        />
      </div>
      <div className="vector-row">
        <span className="vector-label">Radius px</span>
        <NumberField
          label="Brush radius"
          value={p.radiusPx}
          step={1}
          onCommit={(v) => p.set({ radiusPx: clampRadius(v) })}
        />
      </div>
      <div className="vector-row">
        <span className="vector-label">Strength</span>
        <NumberField
          label="Brush strength"
          value={p.strength}
          step={0.05}
          onCommit={(v) => p.set({ strength: clampUnit(v) })}
        />
      </div>
      {(
        [
          ['frontFacesOnly', 'Front faces only'],
          ['autoNormalize', 'Auto-normalize'],
          ['xMirror', 'X-mirror'],
          ['restPose', 'Paint in rest pose'],
        ] as const
      ).map(([key, label]) => (
        <label className="check-row" key={key}>
          <input type="checkbox" checked={p[key]} onChange={(e) => p.set({ [key]: e.currentTarget.checked })} /> {label}
        </label>
      ))}
      <p className="hint">
        F: radius, Shift+F: strength, Ctrl: invert Add/Subtract, Alt+click: inspect a vertex. A pen's eraser end
        subtracts.
      </p>

      <h3>Tools</h3>
      <div className="paint-tools">
        <button type="button" onClick={() => runOnAll('Normalize all', (t) => normalizeAllCommand(t, lockedSet))}>
          Normalize all
        </button>
        <button
          type="button"
          onClick={() => runOnAll(`Limit total to ${limit}`, (t) => limitTotalCommand(t, limit, lockedSet))}
        >
          Limit total
        </button>
        <button type="button" onClick={() => runOnAll('Clean weights', (t) => cleanWeightsCommand(t, 0.01, lockedSet))}>
          Clean
        </button>
        <button type="button" onClick={() => runOnAll('Smooth all', (t) => smoothAllCommand(t, lockedSet))}>
          Smooth all
        </button>
        <button type="button" onClick={() => runOnAll('Mirror weights', (t) => mirrorWeightsCommand(t))}>
          Mirror weights
        </button>
      </div>

      <h3>Bones</h3>
      <ul className="paint-bones" aria-label="Paint bones">
        {bones.map((bone) => (
          <li key={bone} className={bone === active ? 'active' : ''}>
            <button type="button" aria-pressed={bone === active} onClick={() => editorStore.getState().select([bone])}>
              {bone}
            </button>
            <button
              type="button"
              aria-label={`Lock ${bone}`}
              aria-pressed={lockedSet.has(bone)}
              onClick={() => p.toggleLock(bone)}
            >
              {lockedSet.has(bone) ? 'Locked' : 'Lock'}
            </button>
          </li>
        ))}
      </ul>
      <Inspector />
    </section>
  );
}
