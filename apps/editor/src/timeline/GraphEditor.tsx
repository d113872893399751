// The graph editor (in the dope sheet's place): the selected bones' channel curves against time, coloured
// per axis (rotations as continuous Euler degrees, see graphCurves.ts), framed to fit. Click a key to select
// it (Shift adds); drag it to move it in time (snapped to frames) and value: one undo step per drag.
import { useEffect, useMemo, useRef, useState, type PointerEvent as ReactPointerEvent } from 'react';
import { findTrack, keyedTrack } from '@bonework/skeleton';
import { editKeyCommand } from '../commands/keyToolCommands';
import { editorStore, useEditor } from '../store/store';
import { selectKeys } from './actions';
import { channelCurves, keyValueWith, type Curve } from './graphCurves';
import { EMPTY_CLIP_SPAN, playRange, snapToFrame } from './playback';
import { sameKey, timelineStore, useTimeline, type KeyId } from './timelineStore';

const PAD = 12;
const COLOURS = ['#e8575a', '#6fc36f', '#5a8ff0', '#d9b84a'];

interface Drag {
  readonly curve: Curve;
  readonly key: number;
  readonly x0: number;
  readonly y0: number;
  dx: number;
  dy: number;
}

export function GraphEditor() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const clipIndex = useEditor((s) => s.playback.clip);
  const time = useEditor((s) => s.playback.time);
  const selection = useEditor((s) => s.selection);
  const { fps, range, selectedKeys } = useTimeline((t) => t);
  const clip = clipIndex !== null ? clips[clipIndex] : undefined;
  const ref = useRef<HTMLDivElement>(null);
  const [{ width, height }, setSize] = useState({ width: 600, height: 160 });
  const [drag, setDrag] = useState<Drag | null>(null);

  useEffect(() => {
    const el = ref.current!;
    // The curves fill the panel: a key drawn below its bottom edge could not be clicked.
    const observer = new ResizeObserver(() =>
      setSize({ width: Math.max(100, el.clientWidth), height: Math.max(60, el.clientHeight) }),
    );
    observer.observe(el);
    return () => observer.disconnect();
  }, []);

  const curves = useMemo(() => (clip ? channelCurves(clip, new Set(selection), fps) : []), [clip, selection, fps]);
  const span = playRange(clip, { range });
  const viewEnd = Math.max(span.end, clip?.duration ?? 0, EMPTY_CLIP_SPAN) * 1.08;
  let lo = Infinity;
  let hi = -Infinity;
  for (const c of curves) {
    for (const p of c.samples) {
      lo = Math.min(lo, p.value);
      hi = Math.max(hi, p.value);
    }
  }
  if (!(hi > lo)) {
    if (!Number.isFinite(lo)) lo = hi = 0;
    lo -= 1;
    hi += 1;
  }
  const x = (t: number) => (t / viewEnd) * width;
  const y = (v: number) => PAD + ((hi - v) / (hi - lo)) * (height - 2 * PAD);
  const perPixel = (hi - lo) / (height - 2 * PAD);

  const press = (e: ReactPointerEvent<SVGCircleElement>, curve: Curve, key: number, id: KeyId) => {
    if (e.button !== 0) return;
    e.stopPropagation();
    selectKeys([id], e.shiftKey);
    if (e.shiftKey) return;
    const start: Drag = { curve, key, x0: e.clientX, y0: e.clientY, dx: 0, dy: 0 };
    setDrag(start);
    const move = (ev: PointerEvent) => setDrag({ ...start, dx: ev.clientX - start.x0, dy: ev.clientY - start.y0 });
    const up = (ev: PointerEvent) => {
      window.removeEventListener('pointermove', move);
      window.removeEventListener('pointerup', up);
      setDrag(null);
      commit(curve, key, ev.clientX - start.x0, ev.clientY - start.y0);
    };
    window.addEventListener('pointermove', move);
    window.addEventListener('pointerup', up);
  };

  /** Writes a drag of (dx, dy) pixels on a key of `curve` as one undo step. */
  const commit = (curve: Curve, key: number, dx: number, dy: number) => {
    if (!clip || clipIndex === null) return;
    const track = findTrack(clip, curve.target, curve.path);
    if (track < 0) return;
    const point = curve.keys[key];
    const dt = Math.max(snapToFrame(point.time + (dx / width) * viewEnd, fps), 0) - point.time;
    const dv = -dy * perPixel;
    const moved = Math.abs(dt) > 1e-6;
    if (!moved && Math.abs(dy) < 1) return;
    let value: number[] | null = null;
    if (Math.abs(dy) >= 1) {
      const shown = curves
        .filter((c) => c.target === curve.target && c.path === curve.path)
        .map((c) => c.keys[key].value);
      const current = keyedTrack(clip.tracks[track]).keys[key].value;
      value = keyValueWith(curve.path, current, shown, curve.axis, point.value + dv);
    }
    if (editorStore.getState().run(editKeyCommand(clipIndex, { track, key }, value, moved ? dt : 0)) && moved) {
      timelineStore.getState().set({
        selectedKeys: [{ target: curve.target, path: curve.path, time: Math.fround(point.time + dt) }],
      });
    }
  };

  return (
    <div className="graph-editor" ref={ref} aria-label="Graph editor" role="group">
      {curves.length === 0 ? (
        <p className="hint">Select bones that the clip animates to see their curves.</p>
      ) : (
        <svg width={width} height={height} onPointerDown={() => timelineStore.getState().set({ selectedKeys: [] })}>
          <line className="graph-playhead" x1={x(time)} x2={x(time)} y1={0} y2={height} />
          {lo < 0 && hi > 0 && <line className="graph-zero" x1={0} x2={width} y1={y(0)} y2={y(0)} />}
          {curves.map((curve) => {
            const colour = COLOURS[curve.axis % COLOURS.length];
            return (
              <g key={curve.label} aria-label={curve.label} role="group">
                <polyline
                  fill="none"
                  stroke={colour}
                  strokeWidth={1.5}
                  points={curve.samples.map((p) => `${x(p.time)},${y(p.value)}`).join(' ')}
                />
                {curve.keys.map((p, k) => {
                  const id: KeyId = { target: curve.target, path: curve.path, time: p.time };
                  const selected = selectedKeys.some((s) => sameKey(s, id));
                  const dragging = drag && drag.curve === curve && drag.key === k;
                  return (
                    <circle
                      key={k}
                      role="button"
                      aria-label={`Key ${curve.label} at ${p.time.toFixed(2)} s`}
                      aria-pressed={selected}
                      className={selected ? 'graph-key selected' : 'graph-key'}
                      cx={x(p.time) + (dragging ? drag.dx : 0)}
                      cy={y(p.value) + (dragging ? drag.dy : 0)}
                      r={4}
                      fill={colour}
                      onPointerDown={(e) => press(e, curve, k, id)}
                    />
                  );
                })}
              </g>
            );
          })}
        </svg>
      )}
    </div>
  );
}
