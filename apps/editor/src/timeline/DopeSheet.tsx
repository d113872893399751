// The dope sheet: a ruler in seconds and frames with the playhead (drag to scrub), a row per bone
// (expandable to its translation, rotation and scale tracks) and its keys as diamonds. Click, Shift-click
// or drag a box to select keys; drag them in time (snapped to frames); X/Delete, Ctrl+C, Ctrl+V when focused.
import {
  useEffect,
  useMemo,
  useRef,
  useState,
  type KeyboardEvent,
  type PointerEvent as ReactPointerEvent,
  type RefObject,
} from 'react';
import { keyedTrack, type Clip, type TrackPath } from '@bonework/skeleton';
import { useEditor } from '../store/store';
import {
  copySelectedKeys,
  deleteSelectedKeys,
  moveSelectedKeys,
  pasteCopiedKeys,
  selectKeys,
  setTime,
} from './actions';
import { EMPTY_CLIP_SPAN, playRange, snapToFrame } from './playback';
import { frameLabel, rulerLabel, rulerTicks } from './ruler';
import { timelineStore, useTimeline, type KeyId } from './timelineStore';

const PATH_LABEL: Record<TrackPath, string> = {
  translation: 'location',
  rotation: 'rotation',
  scale: 'scale',
  weights: 'weights',
};

interface Diamond {
  readonly id: string;
  readonly name: string;
  readonly time: number;
  readonly keys: readonly KeyId[];
  readonly interpolation: string;
}

interface Row {
  readonly bone: string;
  readonly path: TrackPath | null;
  readonly diamonds: readonly Diamond[];
}

/** A key as one string, for set lookups (the same fields sameKey compares). */
const keyIdText = (k: KeyId) => `${k.target}\u0000${k.path}\u0000${k.time}`;

function rowsOf(clip: Clip | undefined, bones: readonly string[], expanded: readonly string[]): Row[] {
  const rows: Row[] = [];
  for (const bone of bones) {
    const tracks = clip ? clip.tracks.filter((t) => t.target === bone) : [];
    const byTime = new Map<number, KeyId[]>();
    const modes = new Map<number, Set<string>>();
    const channels: Row[] = [];
    for (const track of tracks) {
      const keys = keyedTrack(track).keys;
      channels.push({
        bone,
        path: track.path,
        diamonds: keys.map((k) => ({
          id: `${bone}\u0000${track.path}\u0000${k.time}`,
          name: `Key ${bone} ${PATH_LABEL[track.path]} at ${k.time.toFixed(2)} s`,
          time: k.time,
          keys: [{ target: bone, path: track.path, time: k.time }],
          interpolation: k.interpolation,
        })),
      });
      for (const k of keys) {
        const atTime = byTime.get(k.time) ?? [];
        atTime.push({ target: bone, path: track.path, time: k.time });
        byTime.set(k.time, atTime);
        modes.set(k.time, (modes.get(k.time) ?? new Set()).add(k.interpolation));
      }
    }
    const summary = [...byTime.entries()]
      .sort((a, b) => a[0] - b[0])
      .map(([time, keys]) => ({
        id: `${bone}\u0000\u0000${time}`,
        name: `Key ${bone} at ${time.toFixed(2)} s`,
        time,
        keys,
        interpolation: modes.get(time)!.size === 1 ? [...modes.get(time)!][0] : 'mixed',
      }));
    rows.push({ bone, path: null, diamonds: summary });
    if (expanded.includes(bone)) rows.push(...channels);
  }
  return rows;
}

export function DopeSheet() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const skeleton = useEditor((s) => s.edit.rig.skeleton);
  const selection = useEditor((s) => s.selection);
  // Not the playback time: the rows are redrawn on edits, not on every frame that plays (Ruler and PlayheadLine are).
  const clipIndex = useEditor((s) => s.playback.clip);
  const { fps, expanded, selectedKeys, range } = useTimeline((t) => t);
  const clip = clipIndex !== null ? clips[clipIndex] : undefined;
  const rulerRef = useRef<HTMLDivElement>(null);
  const bodyRef = useRef<HTMLDivElement>(null);
  const [width, setWidth] = useState(600);
  const [drag, setDrag] = useState<{ offset: number } | null>(null);
  const [box, setBox] = useState<{ x0: number; y0: number; x1: number; y1: number } | null>(null);

  useEffect(() => {
    const ruler = rulerRef.current!;
    const observer = new ResizeObserver(() => setWidth(Math.max(100, ruler.clientWidth)));
    observer.observe(ruler);
    return () => observer.disconnect();
  }, []);

  const selectedBones = useMemo(() => new Set(selection), [selection]);
  const bones = useMemo(() => {
    const keyed = new Set(clip?.tracks.map((t) => t.target));
    return skeleton.bones.map((b) => b.name).filter((name) => keyed.has(name) || selectedBones.has(name));
  }, [clip, skeleton, selectedBones]);
  const rows = useMemo(() => rowsOf(clip, bones, expanded), [clip, bones, expanded]);
  const span = playRange(clip, { range });
  const viewEnd = Math.max(span.end, clip?.duration ?? 0, EMPTY_CLIP_SPAN) * 1.08; // at least 2 s: room to key ahead
  const pxPerSecond = width / viewEnd;
  const x = (t: number) => t * pxPerSecond;
  const timeAt = (clientX: number) => {
    const rect = rulerRef.current!.getBoundingClientRect();
    return Math.max(0, snapToFrame(((clientX - rect.left) / rect.width) * viewEnd, fps));
  };
  const selectedKeyIds = useMemo(() => new Set(selectedKeys.map(keyIdText)), [selectedKeys]);
  const isSelected = (keys: readonly KeyId[]) => keys.length > 0 && keys.every((k) => selectedKeyIds.has(keyIdText(k)));

  // A diamond: select it (Shift: toggle), and drag the selection in time.
  const pressDiamond = (e: ReactPointerEvent<HTMLButtonElement>, diamond: Diamond) => {
    if (e.button !== 0) return;
    e.stopPropagation();
    if (e.shiftKey) return selectKeys(diamond.keys, true);
    if (!isSelected(diamond.keys)) selectKeys(diamond.keys, false);
    const startX = e.clientX;
    let offset = 0;
    let moved = false;
    const move = (ev: PointerEvent) => {
      if (!moved && Math.abs(ev.clientX - startX) < 3) return;
      moved = true;
      offset = Math.round(((ev.clientX - startX) / pxPerSecond) * fps) / fps;
      setDrag({ offset });
    };
    const up = () => {
      window.removeEventListener('pointermove', move);
      window.removeEventListener('pointerup', up);
      setDrag(null);
      if (moved && offset !== 0) moveSelectedKeys(offset);
      else if (!moved) selectKeys(diamond.keys, false);
    };
    window.addEventListener('pointermove', move);
    window.addEventListener('pointerup', up);
  };

  // The background: drag a box to select the keys inside (Shift adds); a click clears the selection.
  const pressBackground = (e: ReactPointerEvent<HTMLDivElement>) => {
    if (e.button !== 0 || (e.target as HTMLElement).closest('button')) return;
    const body = bodyRef.current!;
    body.focus();
    const extend = e.shiftKey;
    const start = { x0: e.clientX, y0: e.clientY, x1: e.clientX, y1: e.clientY };
    let current = start;
    const move = (ev: PointerEvent) => {
      current = { ...start, x1: ev.clientX, y1: ev.clientY };
      setBox(current);
    };
    const up = () => {
      window.removeEventListener('pointermove', move);
      window.removeEventListener('pointerup', up);
      setBox(null);
      const [left, right] = [Math.min(current.x0, current.x1), Math.max(current.x0, current.x1)];
      const [top, bottom] = [Math.min(current.y0, current.y1), Math.max(current.y0, current.y1)];
      if (right - left < 3 && bottom - top < 3) {
        if (!extend) timelineStore.getState().set({ selectedKeys: [] });
        return;
      }
      const ids: KeyId[] = [];
      const byId = new Map(rows.flatMap((r) => r.diamonds.map((d) => [d.id, d] as const)));
      body.querySelectorAll<HTMLElement>('.key-diamond').forEach((el) => {
        const r = el.getBoundingClientRect();
        const cx = r.left + r.width / 2,
          cy = r.top + r.height / 2;
        if (cx >= left && cx <= right && cy >= top && cy <= bottom) ids.push(...(byId.get(el.dataset.id!)?.keys ?? []));
      });
      selectKeys(ids, extend);
    };
    window.addEventListener('pointermove', move);
    window.addEventListener('pointerup', up);
  };

  const onKeyDown = (e: KeyboardEvent<HTMLDivElement>) => {
    const ctrl = e.ctrlKey || e.metaKey;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    let handled = true;
    if (!ctrl && (key === 'x' || key === 'Delete')) deleteSelectedKeys();
    else if (ctrl && key === 'c') copySelectedKeys();
    else if (ctrl && key === 'v') pasteCopiedKeys();
    else handled = false;
    if (handled) {
      e.preventDefault();
      e.stopPropagation();
    }
  };

  const toggleRow = (bone: string) =>
    timelineStore
      .getState()
      .set({ expanded: expanded.includes(bone) ? expanded.filter((b) => b !== bone) : [...expanded, bone] });

  return (
    <div className="dopesheet">
      <div className="ds-head">
        <div className="ds-label">{clip ? `${bones.length} bone${bones.length === 1 ? '' : 's'}` : 'No clip'}</div>
        <Ruler rulerRef={rulerRef} viewEnd={viewEnd} pxPerSecond={pxPerSecond} fps={fps} span={span} timeAt={timeAt} />
      </div>
      <div
        ref={bodyRef}
        className="ds-body"
        role="group"
        aria-label="Dope sheet"
        tabIndex={0}
        onKeyDown={onKeyDown}
        onPointerDown={pressBackground}
      >
        {rows.length === 0 && (
          <p className="ds-empty">
            {clip ? 'Select bones and press I (Insert keyframe) to key them.' : 'Pick or create a clip to key bones.'}
          </p>
        )}
        {rows.map((row) => (
          <div
            key={`${row.bone}/${row.path ?? ''}`}
            className={`ds-row${row.path ? ' channel' : ''}${selectedBones.has(row.bone) && !row.path ? ' selected-bone' : ''}`}
          >
            <div className="ds-label">
              {row.path === null ? (
                <>
                  <button
                    type="button"
                    className="ds-expand"
                    aria-expanded={expanded.includes(row.bone)}
                    aria-label={`${expanded.includes(row.bone) ? 'Collapse' : 'Expand'} ${row.bone}`}
                    onClick={() => toggleRow(row.bone)}
                  >
                    {expanded.includes(row.bone) ? '▾' : '▸'}
                  </button>
                  <span title={row.bone}>{row.bone}</span>
                </>
              ) : (
                <span className="ds-channel">{PATH_LABEL[row.path]}</span>
              )}
            </div>
            <div className="ds-lane">
              {row.diamonds.map((d) => {
                const selected = isSelected(d.keys);
                const time = selected && drag ? Math.max(0, d.time + drag.offset) : d.time;
                return (
                  <button
                    key={d.id}
                    type="button"
                    className={`key-diamond ${d.interpolation}${selected ? ' selected' : ''}`}
                    data-id={d.id}
                    aria-label={d.name}
                    aria-pressed={selected}
                    title={`${d.name} (${d.interpolation})`}
                    style={{ left: x(time) }}
                    onPointerDown={(e) => pressDiamond(e, d)}
                    onClick={(e) => {
                      if (e.detail === 0) selectKeys(d.keys, e.shiftKey); // keyboard activation
                    }}
                  />
                );
              })}
            </div>
          </div>
        ))}
        <PlayheadLine pxPerSecond={pxPerSecond} />
        {box && (
          <div
            className="ds-box"
            style={{
              position: 'fixed',
              left: Math.min(box.x0, box.x1),
              top: Math.min(box.y0, box.y1),
              width: Math.abs(box.x1 - box.x0),
              height: Math.abs(box.y1 - box.y0),
            }}
          />
        )}
      </div>
    </div>
  );
}

interface RulerProps {
  readonly rulerRef: RefObject<HTMLDivElement | null>;
  readonly viewEnd: number;
  readonly pxPerSecond: number;
  readonly fps: number;
  readonly span: { readonly start: number; readonly end: number };
  timeAt(clientX: number): number;
}

/** The time ruler (seconds above, frames beside) and the playhead handle: press and drag to scrub. */
function Ruler({ rulerRef, viewEnd, pxPerSecond, fps, span, timeAt }: RulerProps) {
  const time = useEditor((s) => s.playback.time);
  const x = (t: number) => t * pxPerSecond;
  const scrub = (e: ReactPointerEvent<HTMLDivElement>) => {
    if (e.type === 'pointerdown') {
      if (e.button !== 0) return;
      e.currentTarget.setPointerCapture(e.pointerId);
    } else if (!e.currentTarget.hasPointerCapture(e.pointerId)) return;
    setTime(timeAt(e.clientX));
  };

  const ticks = rulerTicks(viewEnd, pxPerSecond, fps);
  return (
    <div
      ref={rulerRef}
      className="ds-ruler"
      role="slider"
      tabIndex={0}
      aria-label="Playhead"
      aria-valuemin={0}
      aria-valuemax={Number(viewEnd.toFixed(3))}
      aria-valuenow={Number(time.toFixed(4))}
      aria-valuetext={`${time.toFixed(2)} s, frame ${Math.round(time * fps)}`}
      onPointerDown={scrub}
      onPointerMove={scrub}
      onKeyDown={(e) => {
        const step = e.key === 'ArrowRight' ? 1 : e.key === 'ArrowLeft' ? -1 : 0;
        if (step) setTime(snapToFrame(time, fps) + step / fps);
        else if (e.key === 'Home') setTime(span.start);
        else if (e.key === 'End') setTime(span.end);
        else return;
        e.preventDefault();
        e.stopPropagation();
      }}
    >
      <div className="ds-range" style={{ left: x(span.start), width: x(span.end) - x(span.start) }} />
      {ticks.map((tick) => (
        <div key={tick.frame} className={`ds-tick${tick.major ? ' major' : ''}`} style={{ left: x(tick.time) }}>
          {tick.major && (
            <span>
              {rulerLabel(tick.time)}
              <small>{frameLabel(tick.frame)}</small>
            </span>
          )}
        </div>
      ))}
      <div className="ds-playhead-handle" style={{ left: x(time) }} />
    </div>
  );
}

/** The playhead across the rows. */
function PlayheadLine({ pxPerSecond }: { pxPerSecond: number }) {
  const time = useEditor((s) => s.playback.time);
  return <div className="ds-playhead" style={{ left: `calc(var(--ds-label) + ${time * pxPerSecond}px)` }} />;
}
