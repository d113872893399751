// Weight Paint mode's weight report (issue 19 §3): the lines of packages/skeleton's weightReport — bleed into
// other limbs, over the influence limit, unnormalized, unweighted, tiny weights, bones that deform nothing, and
// per bone its vertices and its bleed. A line's Select marks its vertices in the viewport; its fix is one undo
// step. The influence limit (4 or 8, for the bind, painting and export) is chosen here too.
import { useMemo } from 'react';
import { edits, weightReport, type VertexSet, type WeightFix } from '@bonework/skeleton';
import { fixWeightsCommand, setInfluenceLimitCommand } from '../commands/weightReportCommands';
import { paintSettings, usePaintSettings } from '../paint/paintSettings';
import { editorStore, useEditor } from '../store/store';

interface Line {
  readonly label: string;
  readonly vertices: VertexSet;
  readonly fix?: WeightFix;
}

const plural = (n: number) => `${n} vert${n === 1 ? 'ex' : 'ices'}`;

function select(label: string, vertices: VertexSet): void {
  paintSettings.getState().set({ selection: { label, parts: vertices.parts, count: vertices.count } });
}

function runFix(fix: WeightFix): void {
  // The selected vertices were the line's; after the fix they no longer are.
  paintSettings.getState().set({ selection: null });
  editorStore.getState().run(fixWeightsCommand(fix));
}

function LineRow({ line, total }: { line: Line; total: number }) {
  const n = line.vertices.count;
  const share = total > 0 && n > 0 ? ` (${((100 * n) / total).toFixed(1)} %)` : '';
  return (
    <li className={n > 0 && line.fix ? 'weight-line flagged' : 'weight-line'}>
      <span>
        {line.label}: {plural(n)}
        {share}
      </span>
      <button
        type="button"
        aria-label={`Select ${line.label.toLowerCase()}`}
        disabled={n === 0}
        onClick={() => select(line.label, line.vertices)}
      >
        Select
      </button>
      {line.fix && (
        <button type="button" disabled={n === 0} onClick={() => runFix(line.fix!)}>
          {edits.weightFixLabel(line.fix)}
        </button>
      )}
    </li>
  );
}

export function WeightReport() {
  const mode = useEditor((s) => s.mode);
  const rig = useEditor((s) => s.edit.rig);
  const selection = usePaintSettings((p) => p.selection);
  const report = useMemo(() => (mode === 'weight-paint' ? weightReport(rig) : null), [mode, rig]);
  if (!report) return null;
  const limit = report.limit;
  const lines: Line[] = [
    { label: 'Bleed into other limbs', vertices: report.bleeding, fix: { kind: 'remove-bleed' } },
    { label: `Over the limit of ${limit}`, vertices: report.overLimit, fix: { kind: 'limit' } },
    { label: 'Unnormalized', vertices: report.unnormalized, fix: { kind: 'normalize' } },
    { label: 'Unweighted', vertices: report.unweighted },
    { label: 'Tiny weights', vertices: report.tiny, fix: { kind: 'clean' } },
  ];

  return (
    <section className="paint-panel weight-report" aria-label="Weight report">
      <h3>Weight report</h3>
      <div className="paint-choice" role="radiogroup" aria-label="Influences per vertex">
        <span className="vector-label">Influences</span>
        {([4, 8] as const).map((n) => (
          <button
            key={n}
            type="button"
            role="radio"
            aria-checked={limit === n}
            className={limit === n ? 'on' : ''}
            onClick={() => editorStore.getState().run(setInfluenceLimitCommand(n))}
          >
            {n}
          </button>
        ))}
      </div>
      <p className="hint">
        {report.vertexCount === 0
          ? 'Nothing is bound yet: bind a mesh to see its weights here.'
          : `${plural(report.vertexCount)} weighted; at most ${limit} influences each in the bind, painting and export.`}
      </p>
      <ul className="weight-lines" aria-label="Weight problems">
        {lines.map((line) => (
          <LineRow key={line.label} line={line} total={report.vertexCount} />
        ))}
        <li className="weight-line">
          <span>Bones that deform nothing: {report.idle.length ? report.idle.join(', ') : 'none'}</span>
        </li>
      </ul>
      {selection && (
        <div className="weight-selection">
          <span role="status" aria-label="Selected vertices">
            Selected: {plural(selection.count)} ({selection.label})
          </span>
          <button type="button" onClick={() => paintSettings.getState().set({ selection: null })}>
            Clear selection
          </button>
        </div>
      )}
      <h3>Per bone</h3>
      <ul className="weight-lines" aria-label="Weights per bone">
        {report.bones.map((b) => (
          <li key={b.bone} className={b.bleed.count > 0 ? 'weight-line flagged' : 'weight-line'}>
            <span>
              {b.bone}: {plural(b.weighted.count)}
              {b.bleed.count > 0 ? `, bleeds on ${b.bleed.count}` : ''}
            </span>
            <button
              type="button"
              aria-label={`Select the vertices of ${b.bone}`}
              disabled={b.weighted.count === 0}
              onClick={() => {
                editorStore.getState().select([b.bone]); // its weights show as heat
                select(`vertices of ${b.bone}`, b.weighted);
              }}
            >
              Select
            </button>
            {b.bleed.count > 0 && (
              <>
                <button
                  type="button"
                  aria-label={`Select the bleed of ${b.bone}`}
                  onClick={() => {
                    editorStore.getState().select([b.bone]);
                    select(`bleed of ${b.bone}`, b.bleed);
                  }}
                >
                  Bleed
                </button>
                <button type="button" onClick={() => runFix({ kind: 'remove-bleed', bone: b.bone })}>
                  {edits.weightFixLabel({ kind: 'remove-bleed', bone: b.bone })}
                </button>
              </>
            )}
          </li>
        ))}
      </ul>
    </section>
  );
}
