// After a fit: how sure it was of each joint, and markers mode (Mixamo's chin, wrists, elbows, knees, groin)
// for when it guessed. Fit with markers fits again with the marked joints exactly where the markers are, in
// place of the fit just made (one undo step).
import { runFit } from '../bind/runBind';
import { useBind } from '../bind/bindState';
import { viewportBridge } from '../viewport/viewportBridge';
import { hasMarkers, LOW_CONFIDENCE, MARKERS, markersStore, useMarkers } from './markersState';

const format = (p: readonly number[]) => p.map((v) => v.toFixed(3)).join(', ');

function Confidence() {
  const confidence = useMarkers((s) => s.confidence);
  if (!confidence) return null;
  const low = confidence.filter((j) => j.confidence < LOW_CONFIDENCE);
  return (
    <details className="fit-confidence" open={low.length > 0}>
      <summary>
        Fit confidence: {low.length === 0 ? 'every joint seen in the mesh' : `${low.length} joint(s) guessed`}
      </summary>
      {low.length > 0 && (
        <p className="hint" role="note">
          Some joints were placed by proportion, not seen in the mesh. Place markers (chin, wrists, elbows, knees,
          groin) on the mesh and fit again.
        </p>
      )}
      <ul aria-label="Confidence per joint">
        {confidence.map((j) => (
          <li key={j.name} className={j.confidence < LOW_CONFIDENCE ? 'fit-low' : undefined}>
            {j.name}: {Math.round(100 * j.confidence)} %{j.confidence < LOW_CONFIDENCE ? ' (guessed)' : ''}
          </li>
        ))}
      </ul>
    </details>
  );
}

function MarkerList({ fingers }: { fingers: number }) {
  const placing = useMarkers((s) => s.placing);
  const markers = useMarkers((s) => s.markers);
  const busy = useBind((s) => s.progress !== null);
  const store = markersStore.getState();
  return (
    <section className="fit-markers" aria-label="Markers">
      <p className="hint">
        Front view: choose a marker, then click on the mesh where that joint is; drag a marker to move it.
      </p>
      <ul>
        {MARKERS.map(({ key, label }) => {
          const at = markers[key];
          return (
            <li key={key}>
              <button
                type="button"
                aria-pressed={placing === key}
                onClick={() => store.setPlacing(placing === key ? null : key)}
              >
                Place {label}
              </button>{' '}
              <span>{at ? format(at) : 'not placed'}</span>
              {at && (
                <button type="button" aria-label={`Remove ${label} marker`} onClick={() => store.remove(key)}>
                  ×
                </button>
              )}
            </li>
          );
        })}
      </ul>
      <div className="button-row">
        <button
          type="button"
          disabled={busy || !hasMarkers(markers)}
          onClick={() => void runFit('humanoid', { fingers, markers }, true)}
        >
          Fit with markers
        </button>
        <button type="button" onClick={() => store.closeMarkers()}>
          Done with markers
        </button>
      </div>
    </section>
  );
}

/** The confidence of the last fit, and markers mode (humanoid: the markers are Mixamo's). */
export function FitMarkersPanel({ fingers }: { fingers: number }) {
  const open = useMarkers((s) => s.open);
  return (
    <>
      <Confidence />
      {open ? (
        <MarkerList fingers={fingers} />
      ) : (
        <button
          type="button"
          title="Place chin, wrists, elbows, knees and groin on the mesh in the front view, then fit from them"
          onClick={() => {
            markersStore.getState().openMarkers();
            viewportBridge.viewFrom('front');
          }}
        >
          Place markers…
        </button>
      )}
    </>
  );
}
