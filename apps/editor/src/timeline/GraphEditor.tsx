// The graph editor (in the dope sheet's place): the selected bones' channel curves against time, coloured
// per axis (rotations as continuous Euler degrees, see graphCurves.ts). Click a key to select it (Shift
// adds), drag it in time (snapped to frames) and value; drag on the empty graph (or B, then drag) to box
// select; the selected keys' bezier handles are drawn and dragged. Wheel zooms, Ctrl+wheel / Shift+wheel
// pan in time / value, the middle button drags the view; Home frames all, numpad . the selected keys;
// T and V open the interpolation and handle-type menus; X / Delete deletes. Every edit is one undo step.
// Normalize draws each curve scaled to −1..1 (graphNormalize.ts); drags there are mapped back to the curve's units.
import {
  useEffect,
  useMemo,
  useRef,
  useState,
  type KeyboardEvent,
  type PointerEvent as ReactPointerEvent,
} from 'react';
import { findTrack, handleTypeOf, keyedTrack, type Clip, type Key } from '@bonework/skeleton';
import { dragHandleCommand } from '../commands/handleCommands';
import { editKeyCommand } from '../commands/keyToolCommands';
import { editorStore, useEditor } from '../store/store';
import { deleteSelectedKeys, selectKeys } from './actions';
import { isMarkedFree } from './graphActions';
import { channelCurves, keyValueWith, type Curve } from './graphCurves';
import { handlePoints, keySlopeWith, type HandlePoint, type Side } from './graphHandles';
import { GraphMenus, type GraphMenu } from './GraphMenus';
import { IDENTITY, fromShown, normalizeCurve, normalizerOf, toShown, type Normalizer } from './graphNormalize';
import { fitView, panView, screenOf, zoomView, type GraphPoint, type GraphView } from './graphView';
import { EMPTY_CLIP_SPAN, playRange, snapToFrame } from './playback';
import { sameKey, timelineStore, useTimeline, type KeyId } from './timelineStore';

const PAD = 12;
const COLOURS = ['#e8575a', '#6fc36f', '#5a8ff0', '#d9b84a'];
/** Wheel zoom per notch. */
const ZOOM = 1.2;

type Drag =
  | { kind: 'key'; curve: Curve; key: number; x0: number; y0: number; dx: number; dy: number }
  | { kind: 'handle'; curve: Curve; key: number; side: Side; x: number; y: number }
  | { kind: 'box'; x0: number; y0: number; x1: number; y1: number; extend: boolean }
  | { kind: 'pan'; x: number; y: number; view: GraphView };

const channelId = (c: { target: string; path: string }) => `${c.target}\u0000${c.path}`;

/** The displayed values (every axis) of key k of each channel, for handles of rotations shown as Euler. */
function shownValues(curves: readonly Curve[]): Map<string, number[][]> {
  const shown = new Map<string, number[][]>();
  for (const c of curves) {
    const rows = shown.get(channelId(c)) ?? [];
    c.keys.forEach((p, k) => ((rows[k] ??= [])[c.axis] = p.value));
    shown.set(channelId(c), rows);
  }
  return shown;
}

function trackKeys(clip: Clip, curve: Curve): { track: number; keys: readonly Key[] } | null {
  const track = findTrack(clip, curve.target, curve.path);
  return track < 0 ? null : { track, keys: keyedTrack(clip.tracks[track]).keys };
}

export function GraphEditor() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const clipIndex = useEditor((s) => s.playback.clip);
  const time = useEditor((s) => s.playback.time);
  const selection = useEditor((s) => s.selection);
  const { fps, range, selectedKeys, graphNormalized } = useTimeline((t) => t);
  const clip = clipIndex !== null ? clips[clipIndex] : undefined;
  const ref = useRef<HTMLDivElement>(null);
  const plotRef = useRef<HTMLDivElement>(null);
  const svgRef = useRef<SVGSVGElement>(null);
  const [{ width, height }, setSize] = useState({ width: 600, height: 160 });
  const [drag, setDrag] = useState<Drag | null>(null);
  /** null: frame all (follows the curves). */
  const [view, setView] = useState<GraphView | null>(null);
  const [menu, setMenu] = useState<GraphMenu>(null);
  const [boxArmed, setBoxArmed] = useState(false);

  useEffect(() => {
    const el = plotRef.current!;
    // The curves fill the panel: a key drawn below its bottom edge could not be clicked.
    const observer = new ResizeObserver(() =>
      setSize({ width: Math.max(100, el.clientWidth), height: Math.max(60, el.clientHeight) }),
    );
    observer.observe(el);
    return () => observer.disconnect();
  }, []);

  const sourceCurves = useMemo(
    () => (clip ? channelCurves(clip, new Set(selection), fps) : []),
    [clip, selection, fps],
  );
  /** The shown values of every key, in the curves' own units (what handles and edits start from). */
  const shown = useMemo(() => shownValues(sourceCurves), [sourceCurves]);
  /** The curves as drawn, each with the normalizer that maps its values to the view (identity unless normalized). */
  const [curves, norms] = useMemo(() => {
    const norms = new Map<Curve, Normalizer>();
    const drawn = sourceCurves.map((c) => {
      const n = graphNormalized ? normalizerOf(c.samples) : IDENTITY;
      const d = normalizeCurve(c, n);
      norms.set(d, n);
      return d;
    });
    return [drawn, norms] as const;
  }, [sourceCurves, graphNormalized]);
  const normOf = (curve: Curve) => norms.get(curve) ?? IDENTITY;
  const span = playRange(clip, { range });
  const viewEnd = Math.max(span.end, clip?.duration ?? 0, EMPTY_CLIP_SPAN) * 1.08;
  const all = useMemo((): GraphView => {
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
    return { t0: 0, t1: viewEnd, v0: lo, v1: hi };
  }, [curves, viewEnd]);
  const current = view ?? all;
  const s = screenOf(current, width, height, PAD);

  const isSelected = (curve: Curve, k: number) =>
    selectedKeys.some((id) => sameKey(id, { target: curve.target, path: curve.path, time: curve.keys[k].time }));

  /** The handles to draw: those of the selected keys, on every displayed axis. */
  const handles = useMemo(() => {
    const out: { curve: Curve; key: number; point: HandlePoint }[] = [];
    if (!clip) return out;
    for (const curve of curves) {
      const found = trackKeys(clip, curve);
      if (!found) continue;
      curve.keys.forEach((p, k) => {
        if (!selectedKeys.some((id) => sameKey(id, { target: curve.target, path: curve.path, time: p.time }))) return;
        const values = shown.get(channelId(curve))?.[k];
        if (!values) return;
        const n = norms.get(curve) ?? IDENTITY;
        for (const point of handlePoints(curve.path, found.keys, k, curve.axis, values))
          out.push({ curve, key: k, point: { ...point, value: toShown(n, point.value) } });
      });
    }
    return out;
  }, [clip, curves, norms, shown, selectedKeys]);

  const hasCurves = curves.length > 0;
  // The wheel needs a listener that may prevent the page's scrolling (React's is passive).
  const latest = useRef({ current, s });
  useEffect(() => {
    latest.current = { current, s };
  });
  useEffect(() => {
    const svg = svgRef.current;
    if (!svg) return;
    const wheel = (e: WheelEvent) => {
      e.preventDefault();
      const { current: v, s: screen } = latest.current;
      const r = svg.getBoundingClientRect();
      const at: GraphPoint = { time: screen.time(e.clientX - r.left), value: screen.value(e.clientY - r.top) };
      const notch = Math.sign(e.deltaY || e.deltaX);
      if (e.ctrlKey || e.metaKey) setView(panView(v, notch * 0.1 * (v.t1 - v.t0), 0));
      else if (e.shiftKey) setView(panView(v, 0, -notch * 0.1 * (v.v1 - v.v0)));
      else setView(zoomView(v, notch < 0 ? ZOOM : 1 / ZOOM, at, 'both'));
    };
    svg.addEventListener('wheel', wheel, { passive: false });
    return () => svg.removeEventListener('wheel', wheel);
  }, [hasCurves]);

  const local = (e: { clientX: number; clientY: number }) => {
    const r = svgRef.current!.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  };

  /** Follows the pointer until it is released; `end` gets the last event. */
  const track = (onMove: (e: PointerEvent) => void, end: (e: PointerEvent) => void) => {
    const up = (ev: PointerEvent) => {
      window.removeEventListener('pointermove', onMove);
      window.removeEventListener('pointerup', up);
      end(ev);
    };
    window.addEventListener('pointermove', onMove);
    window.addEventListener('pointerup', up);
  };

  const pressKey = (e: ReactPointerEvent<SVGCircleElement>, curve: Curve, key: number, id: KeyId) => {
    if (e.button !== 0 || boxArmed) return;
    e.stopPropagation();
    ref.current?.focus();
    selectKeys([id], e.shiftKey);
    if (e.shiftKey) return;
    const start = { kind: 'key' as const, curve, key, x0: e.clientX, y0: e.clientY, dx: 0, dy: 0 };
    setDrag(start);
    track(
      (ev) => setDrag({ ...start, dx: ev.clientX - start.x0, dy: ev.clientY - start.y0 }),
      (ev) => {
        setDrag(null);
        commitKey(curve, key, ev.clientX - start.x0, ev.clientY - start.y0);
      },
    );
  };

  /** Writes a drag of (dx, dy) pixels on a key of `curve` as one undo step. */
  const commitKey = (curve: Curve, key: number, dx: number, dy: number) => {
    if (!clip || clipIndex === null) return;
    const found = trackKeys(clip, curve);
    if (!found) return;
    const point = curve.keys[key];
    const dt = Math.max(snapToFrame(point.time + dx * s.perX, fps), 0) - point.time;
    const moved = Math.abs(dt) > 1e-6;
    if (!moved && Math.abs(dy) < 1) return;
    let value: number[] | null = null;
    if (Math.abs(dy) >= 1) {
      const values = shown.get(channelId(curve))![key];
      const to = fromShown(normOf(curve), point.value - dy * s.perY);
      value = keyValueWith(curve.path, found.keys[key].value, values, curve.axis, to);
    }
    const command = editKeyCommand(clipIndex, { track: found.track, key }, value, moved ? dt : 0);
    if (editorStore.getState().run(command) && moved) {
      timelineStore.getState().set({
        selectedKeys: [{ target: curve.target, path: curve.path, time: Math.fround(point.time + dt) }],
      });
    }
  };

  const pressHandle = (e: ReactPointerEvent<SVGCircleElement>, curve: Curve, key: number, side: Side) => {
    if (e.button !== 0) return;
    e.stopPropagation();
    ref.current?.focus();
    const at = local(e);
    const start = { kind: 'handle' as const, curve, key, side, ...at };
    setDrag(start);
    track(
      (ev) => setDrag({ ...start, ...local(ev) }),
      (ev) => {
        setDrag(null);
        commitHandle(curve, key, side, local(ev));
      },
    );
  };

  /** The handle's new slope: from the key to where it was let go (never across the key in time). */
  const commitHandle = (curve: Curve, key: number, side: Side, at: { x: number; y: number }) => {
    if (!clip || clipIndex === null) return;
    const found = trackKeys(clip, curve);
    const values = shown.get(channelId(curve))?.[key];
    if (!found || !values) return;
    const point = curve.keys[key];
    const least = 2 * s.perX; // two pixels: a vertical handle has no slope
    let dt = s.time(at.x) - point.time;
    dt = side === 'out' ? Math.max(dt, least) : Math.min(dt, -least);
    const slope = ((s.value(at.y) - point.value) / dt) * normOf(curve).scale;
    const keySlope = keySlopeWith(curve.path, found.keys, key, side, values, curve.axis, slope);
    if (!keySlope) return;
    const id = { target: curve.target, path: curve.path, time: point.time };
    const free = isMarkedFree(id) || handleTypeOf(found.keys, key) === 'free';
    editorStore.getState().run(dragHandleCommand(clipIndex, { track: found.track, key }, side, keySlope, free));
  };

  /** Keys whose dot lies in the box (screen pixels). */
  const keysIn = (x0: number, y0: number, x1: number, y1: number): KeyId[] => {
    const [l, r, t, b] = [Math.min(x0, x1), Math.max(x0, x1), Math.min(y0, y1), Math.max(y0, y1)];
    const ids: KeyId[] = [];
    for (const c of curves) {
      for (const p of c.keys) {
        const x = s.x(p.time),
          y = s.y(p.value);
        const id = { target: c.target, path: c.path, time: p.time };
        if (x >= l && x <= r && y >= t && y <= b && !ids.some((k) => sameKey(k, id))) ids.push(id);
      }
    }
    return ids;
  };

  const pressBackground = (e: ReactPointerEvent<SVGSVGElement>) => {
    ref.current?.focus();
    setMenu(null);
    const at = local(e);
    if (e.button === 1) {
      e.preventDefault();
      const start = { kind: 'pan' as const, ...at, view: current };
      track(
        (ev) => {
          const p = local(ev);
          setView(panView(start.view, -(p.x - start.x) * s.perX, (p.y - start.y) * s.perY));
        },
        () => undefined,
      );
      return;
    }
    if (e.button !== 0) return;
    const start = { kind: 'box' as const, x0: at.x, y0: at.y, x1: at.x, y1: at.y, extend: e.shiftKey };
    setDrag(start);
    track(
      (ev) => setDrag({ ...start, x1: local(ev).x, y1: local(ev).y }),
      (ev) => {
        const end = local(ev);
        setDrag(null);
        setBoxArmed(false);
        const moved = Math.abs(end.x - start.x0) + Math.abs(end.y - start.y0) > 3;
        if (moved) selectKeys(keysIn(start.x0, start.y0, end.x, end.y), start.extend);
        else if (!start.extend) timelineStore.getState().set({ selectedKeys: [] });
      },
    );
  };

  /** Numpad .: the selected keys and their handles fill the view. */
  const frameSelected = () => {
    const points: GraphPoint[] = handles.map((h) => h.point);
    for (const c of curves) c.keys.forEach((p, k) => isSelected(c, k) && points.push(p));
    const framed = fitView(points, 0.15, (all.v1 - all.v0) * 0.05);
    if (framed) setView(framed);
  };

  const onKeyDown = (e: KeyboardEvent<HTMLDivElement>) => {
    if (e.target instanceof HTMLButtonElement && e.key !== 'Home' && e.code !== 'NumpadDecimal') return;
    const ctrl = e.ctrlKey || e.metaKey;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    let handled = true;
    if (ctrl || e.altKey) handled = false;
    else if (e.code === 'NumpadDecimal') frameSelected();
    else if (key === 'Home') setView(null);
    else if (key === 'b') setBoxArmed(true);
    else if (key === 't') setMenu('interpolation');
    else if (key === 'v') setMenu('handles');
    else if (key === 'x' || key === 'Delete') deleteSelectedKeys();
    else if (key === 'Escape' && (boxArmed || menu)) {
      setBoxArmed(false);
      setMenu(null);
    } else handled = false;
    if (handled) {
      e.preventDefault();
      e.stopPropagation();
    }
  };

  const dragged = drag?.kind === 'handle' ? drag : null;
  return (
    <div
      className={`graph-editor${boxArmed ? ' box-armed' : ''}`}
      ref={ref}
      aria-label="Graph editor"
      role="group"
      tabIndex={0}
      onKeyDown={onKeyDown}
    >
      {curves.length > 0 && (
        <div className="graph-bar">
          <GraphMenus
            open={menu}
            onOpen={(m) => {
              setMenu(m);
              if (!m) ref.current?.focus();
            }}
          />
          <div className="graph-view-buttons">
            <button
              type="button"
              aria-pressed={graphNormalized}
              title="Normalize: draw each curve scaled to −1..1 (the keys keep their values)"
              onClick={() => {
                timelineStore.getState().set({ graphNormalized: !graphNormalized });
                setView(null); // a view in one scale's units means nothing in the other's
              }}
            >
              Normalize
            </button>
            <button type="button" title="Frame all (Home)" onClick={() => setView(null)}>
              Frame all
            </button>
            <button type="button" title="Frame the selected keys (numpad .)" onClick={frameSelected}>
              Frame selected
            </button>
          </div>
        </div>
      )}
      <div className="graph-plot" ref={plotRef}>
        {curves.length === 0 ? (
          <p className="hint">Select bones that the clip animates to see their curves.</p>
        ) : (
          <svg ref={svgRef} width={width} height={height} onPointerDown={pressBackground}>
            <line className="graph-playhead" x1={s.x(time)} x2={s.x(time)} y1={0} y2={height} />
            {current.v0 < 0 && current.v1 > 0 && (
              <line className="graph-zero" x1={0} x2={width} y1={s.y(0)} y2={s.y(0)} />
            )}
            {curves.map((curve) => {
              const colour = COLOURS[curve.axis % COLOURS.length];
              return (
                <g key={curve.label} aria-label={curve.label} role="group">
                  <polyline
                    fill="none"
                    stroke={colour}
                    strokeWidth={1.5}
                    points={curve.samples.map((p) => `${s.x(p.time)},${s.y(p.value)}`).join(' ')}
                  />
                  {curve.keys.map((p, k) => {
                    const id: KeyId = { target: curve.target, path: curve.path, time: p.time };
                    const selected = isSelected(curve, k);
                    const moving = drag?.kind === 'key' && drag.curve === curve && drag.key === k ? drag : null;
                    return (
                      <circle
                        key={k}
                        role="button"
                        aria-label={`Key ${curve.label} at ${p.time.toFixed(2)} s`}
                        aria-pressed={selected}
                        className={selected ? 'graph-key selected' : 'graph-key'}
                        cx={s.x(p.time) + (moving ? moving.dx : 0)}
                        cy={s.y(p.value) + (moving ? moving.dy : 0)}
                        r={4}
                        fill={colour}
                        onPointerDown={(e) => pressKey(e, curve, k, id)}
                      />
                    );
                  })}
                </g>
              );
            })}
            {handles.map(({ curve, key, point }) => {
              const p = curve.keys[key];
              const live = dragged && dragged.curve === curve && dragged.key === key && dragged.side === point.side;
              const hx = live ? dragged.x : s.x(point.time);
              const hy = live ? dragged.y : s.y(point.value);
              return (
                <g key={`${curve.label}/${key}/${point.side}`} className="graph-handle">
                  <line x1={s.x(p.time)} y1={s.y(p.value)} x2={hx} y2={hy} />
                  <circle
                    role="button"
                    aria-label={`${point.side === 'in' ? 'In' : 'Out'} handle of ${curve.label} at ${p.time.toFixed(2)} s`}
                    cx={hx}
                    cy={hy}
                    r={3.5}
                    onPointerDown={(e) => pressHandle(e, curve, key, point.side)}
                  />
                </g>
              );
            })}
            {drag?.kind === 'box' && (
              <rect
                className="graph-box"
                x={Math.min(drag.x0, drag.x1)}
                y={Math.min(drag.y0, drag.y1)}
                width={Math.abs(drag.x1 - drag.x0)}
                height={Math.abs(drag.y1 - drag.y0)}
              />
            )}
          </svg>
        )}
      </div>
    </div>
  );
}
