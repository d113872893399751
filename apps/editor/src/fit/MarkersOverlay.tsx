// Markers mode over the 3D view: a click on the mesh places the marker being placed, a marker can be dragged
// over the mesh. A marker sits halfway through the body under the pointer (between where the view ray enters
// and leaves the mesh), so in the front view it marks the joint's place, not the skin's.
import { useEffect, useRef, useState, type PointerEvent as ReactPointerEvent } from 'react';
import type { Vec3 } from '@bonework/skeleton';
import { viewportBridge } from '../viewport/viewportBridge';
import { MARKERS, markersStore, useMarkers, type MarkerKey } from './markersState';

/** The point inside the mesh under canvas point (x, y), or null off the mesh. */
function inside(x: number, y: number): Vec3 | null {
  const session = viewportBridge.session;
  if (!session?.runtime) return null;
  const hit = session.deps.picker.pick(x, y, session.runtime, 'both');
  if (!hit) return null;
  const exit = hit.exitPoint ?? hit.point;
  return [0, 1, 2].map((a) => (hit.point[a] + exit[a]) / 2) as Vec3;
}

/** Where a world point is drawn, in canvas CSS pixels (null with no viewport). */
function onScreen(p: Vec3): { x: number; y: number } | null {
  const session = viewportBridge.session;
  if (!session) return null;
  const [x, y] = session.toScreen(p);
  return { x, y };
}

/** Redraws every animation frame while mounted: the camera can move (zoom, a resize) under the markers. */
function useEveryFrame(): void {
  const [, setTick] = useState(0);
  useEffect(() => {
    let id = requestAnimationFrame(function tick() {
      setTick((t) => (t + 1) % 1e6);
      id = requestAnimationFrame(tick);
    });
    return () => cancelAnimationFrame(id);
  }, []);
}

function Marker({ markerKey, at }: { markerKey: MarkerKey; at: Vec3 }) {
  const label = MARKERS.find((m) => m.key === markerKey)!.label;
  const dragging = useRef(false);
  const where = onScreen(at);
  if (!where) return null;
  const move = (e: ReactPointerEvent<HTMLButtonElement>) => {
    if (!dragging.current) return;
    const box = e.currentTarget.parentElement!.getBoundingClientRect();
    const p = inside(e.clientX - box.left, e.clientY - box.top);
    // Off the mesh the marker stays where it was: a marker is always inside the body.
    if (p) markersStore.getState().place(markerKey, p);
  };
  return (
    <button
      type="button"
      className="fit-marker"
      aria-label={`${label} marker`}
      title={`${label}: drag to move it over the mesh`}
      style={{ left: where.x, top: where.y }}
      // A click on a marker (the end of a drag) must not place the next marker under it.
      onClick={(e) => e.stopPropagation()}
      onPointerDown={(e) => {
        e.stopPropagation();
        dragging.current = true;
        e.currentTarget.setPointerCapture(e.pointerId);
      }}
      onPointerMove={move}
      onPointerUp={(e) => {
        dragging.current = false;
        e.currentTarget.releasePointerCapture(e.pointerId);
      }}
    >
      <span aria-hidden="true">{label}</span>
    </button>
  );
}

export function MarkersOverlay() {
  const open = useMarkers((s) => s.open);
  if (!open) return null;
  return <OpenOverlay />;
}

function OpenOverlay() {
  const placing = useMarkers((s) => s.placing);
  const markers = useMarkers((s) => s.markers);
  useEveryFrame();
  const label = MARKERS.find((m) => m.key === placing)?.label;
  return (
    <div
      className="fit-markers-overlay"
      role="application"
      aria-label={label ? `Click on the mesh to place the ${label} marker` : 'Markers on the mesh'}
      onClick={(e) => {
        if (!placing) return;
        const box = e.currentTarget.getBoundingClientRect();
        const p = inside(e.clientX - box.left, e.clientY - box.top);
        if (p) markersStore.getState().place(placing, p, true);
      }}
    >
      {MARKERS.map(({ key }) => {
        const at = markers[key];
        return at ? <Marker key={key} markerKey={key} at={at} /> : null;
      })}
    </div>
  );
}
