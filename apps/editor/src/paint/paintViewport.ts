// Weight Paint mode in the viewport: left-button strokes on the posed mesh, Alt+click inspects a vertex,
// Shift+click picks a bone, F / Shift+F drag the radius / strength, a cursor circle. The viewport hands over
// its renderer and runtime (attachPaintViewport); the middle and right buttons keep orbiting and panning.
//
// A stroke: the first hit fixes the primitive, the skinned positions of the current pose become the paint
// surface, and the draft shows the document with the stroke's `live` arrays; each move dabs at the picked
// point and re-uploads the changed range; pointer up commits `after` as one "Paint stroke" undo step.
import type { Renderer } from '@bonework/renderer';
import {
  beginStroke,
  buildPaintMirror,
  buildPaintSurface,
  dab,
  endStroke,
  frontFacingMask,
  paintableFromSkin,
  reposeSurface,
  type Brush,
  type PaintMirror,
  type PaintStroke,
  type PaintSurface,
  type Primitive,
  type RigRuntime,
} from '@bonework/skeleton';
import { jointOf, locksOf, paintStrokeCommand, setSkinWeightsIn, type PaintTarget } from '../commands/paintCommands';
import { editorStore } from '../store/store';
import { clampRadius, clampUnit, paintSettings } from './paintSettings';

export interface PaintViewportParts {
  readonly renderer: Renderer;
  readonly canvas: HTMLCanvasElement;
  /** The runtime last drawn, or null before the first frame. */
  runtime(): RigRuntime | null;
  /** Asks for a frame (weights uploaded in place change nothing the store sees). */
  schedule(): void;
}

interface ActiveStroke {
  readonly target: PaintTarget;
  readonly stroke: PaintStroke;
  readonly surface: PaintSurface;
  readonly pointerId: number;
}

/** The last surface built, kept for its adjacency (it does not depend on the pose). */
let surfaceCache: { positions: Float32Array; surface: PaintSurface } | null = null;

function surfaceFor(primitive: Primitive, posed: Float32Array): PaintSurface {
  if (surfaceCache?.positions === primitive.positions) return reposeSurface(surfaceCache.surface, posed);
  const surface = buildPaintSurface(posed, primitive.indices);
  surfaceCache = { positions: primitive.positions, surface };
  return surface;
}

/** The last X-mirror tables built (rest positions and joint names only). */
let mirrorCache: { positions: Float32Array; joints: readonly string[]; mirror: PaintMirror } | null = null;

function mirrorFor(positions: Float32Array, joints: readonly string[]): PaintMirror {
  if (mirrorCache?.positions !== positions || mirrorCache.joints !== joints)
    mirrorCache = { positions, joints, mirror: buildPaintMirror(positions, joints) };
  return mirrorCache.mirror;
}

const inWeightPaint = () => editorStore.getState().mode === 'weight-paint';

export function attachPaintViewport(parts: PaintViewportParts): () => void {
  const { renderer, canvas } = parts;
  const host = canvas.parentElement ?? canvas;
  let active: ActiveStroke | null = null;
  /** The pointer of a press in progress (its stroke begins at the first hit on a skinned mesh). */
  let pressed: number | null = null;
  let ctrl = false;

  const cursor = document.createElement('div');
  cursor.className = 'paint-cursor';
  cursor.setAttribute('aria-hidden', 'true');
  Object.assign(cursor.style, {
    position: 'fixed',
    pointerEvents: 'none',
    border: '1px solid rgba(255,255,255,0.85)',
    boxShadow: '0 0 0 1px rgba(0,0,0,0.5)',
    borderRadius: '50%',
    display: 'none',
    zIndex: '5',
  });
  document.body.appendChild(cursor);
  const mouse = { x: 0, y: 0, over: false };
  const placeCursor = () => {
    const show = inWeightPaint() && mouse.over && paintSettings.getState().tool !== 'sample';
    cursor.style.display = show ? 'block' : 'none';
    if (!show) return;
    const r = paintSettings.getState().radiusPx;
    Object.assign(cursor.style, {
      left: `${mouse.x - r}px`,
      top: `${mouse.y - r}px`,
      width: `${2 * r}px`,
      height: `${2 * r}px`,
    });
  };

  const local = (e: { clientX: number; clientY: number }) => {
    const rect = canvas.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top };
  };

  /** World units per CSS pixel at `distance` from the eye. */
  const worldPerPixel = (distance: number) =>
    (2 * distance * Math.tan(renderer.camera.fov / 2)) / Math.max(1, canvas.clientHeight);

  const brushAt = (distance: number): Brush => {
    const p = paintSettings.getState();
    const blend = ctrl && p.blend !== 'mix' ? (p.blend === 'add' ? 'subtract' : 'add') : p.blend; // Ctrl inverts Add/Subtract
    return {
      tool: p.tool === 'smooth' ? 'smooth' : 'draw',
      blend,
      weight: p.weight,
      radius: p.radiusPx * worldPerPixel(distance),
      strength: p.strength,
      falloff: p.falloff,
    };
  };

  /** The target of a mesh hit, if its instance is skinned by a skin that holds the active bone. */
  const targetOf = (instance: number, primitive: number): PaintTarget | null => {
    const rig = editorStore.getState().edit.rig;
    const inst = rig.instances[instance];
    if (!inst || inst.skin < 0 || !rig.meshes[inst.mesh].primitives[primitive]?.skin) return null;
    return { instance, mesh: inst.mesh, primitive };
  };

  const begin = (target: PaintTarget, pointerId: number): ActiveStroke | null => {
    const s = editorStore.getState();
    const runtime = parts.runtime();
    const bone = s.active;
    if (!runtime || !bone) return null;
    const joint = jointOf(s.edit, target, bone);
    if (joint < 0) {
      s.setStatus(`"${bone}" does not deform this mesh: choose one of its bones`);
      return null;
    }
    const primitive = s.edit.rig.meshes[target.mesh].primitives[target.primitive];
    const skin = primitive.skin!;
    const p = paintSettings.getState();
    const posed = new Float32Array(primitive.positions.length);
    const normals = primitive.normals ? new Float32Array(primitive.normals.length) : null;
    runtime.skinPrimitive(
      target.instance,
      target.primitive,
      posed,
      normals,
      s.view.skinning === 'linear' ? 'linear' : 'dualQuaternion',
    );
    const surface = surfaceFor(primitive, posed);
    const skinJoints = s.edit.rig.skins[s.edit.rig.instances[target.instance].skin].joints;
    const stroke = beginStroke(
      paintableFromSkin(skin),
      {
        joint,
        locks: locksOf(s.edit, target, new Set(p.locked)),
        autoNormalize: p.autoNormalize,
        mirror: p.xMirror ? mirrorFor(primitive.positions, skinJoints) : null,
        filter: p.frontFacesOnly && normals ? frontFacingMask(posed, normals, renderer.camera.eye) : null,
      },
      skin,
    );
    s.setDraft('Paint stroke', setSkinWeightsIn(s.edit, target.mesh, target.primitive, stroke.live));
    return { target, stroke, surface, pointerId };
  };

  const dabAt = (x: number, y: number) => {
    const runtime = parts.runtime();
    if (!runtime || !active) return;
    const hit = renderer.pick(x, y, runtime);
    if (!hit) return;
    const inst = editorStore.getState().edit.rig.instances[hit.instance];
    if (hit.instance !== active.target.instance || hit.primitive !== active.target.primitive || !inst) return;
    const { first, end } = dab(active.stroke, active.surface, brushAt(hit.distance), hit.point);
    if (end <= first) return;
    const shown = editorStore.getState().draft?.state.rig;
    renderer.updateSkinWeights(active.target.mesh, active.target.primitive, first, end - first, shown);
    parts.schedule();
  };

  const sampleAt = (x: number, y: number) => {
    const runtime = parts.runtime();
    const s = editorStore.getState();
    const hit = runtime ? renderer.pick(x, y, runtime) : null;
    const target = hit ? targetOf(hit.instance, hit.primitive) : null;
    if (!hit || !target || !s.active) return;
    const joint = jointOf(s.edit, target, s.active);
    const skin = s.edit.rig.meshes[target.mesh].primitives[target.primitive].skin!;
    if (joint < 0) return;
    // The weight at the hit's nearest vertex (what the heat-map shows there).
    const o = hit.nearestVertex * skin.influences;
    let weight = 0;
    for (let k = 0; k < skin.influences; k++) if (skin.joints[o + k] === joint) weight += skin.weights[o + k];
    paintSettings.getState().set({ weight: clampUnit(weight) });
    s.setStatus(`Sampled weight ${weight.toFixed(3)} of "${s.active}"`);
  };

  const inspectAt = (x: number, y: number) => {
    const runtime = parts.runtime();
    const hit = runtime ? renderer.pick(x, y, runtime) : null;
    const target = hit ? targetOf(hit.instance, hit.primitive) : null;
    paintSettings.getState().set({ inspected: hit && target ? { target, vertex: hit.nearestVertex } : null });
    if (hit && target) editorStore.getState().setStatus(`Inspecting vertex ${hit.nearestVertex}`);
  };

  const down = (e: PointerEvent) => {
    if (!inWeightPaint() || e.button !== 0) return;
    // Left button belongs to the brush: keep it from the camera controls and the click-to-select.
    e.stopPropagation();
    e.preventDefault();
    canvas.focus();
    const { x, y } = local(e);
    const s = editorStore.getState();
    const runtime = parts.runtime();
    if (!runtime) return;
    if (e.shiftKey) {
      const bone = renderer.pickBone(x, y, runtime);
      if (bone) s.select([bone]);
      return;
    }
    if (e.altKey) return inspectAt(x, y);
    if (paintSettings.getState().tool === 'sample') return sampleAt(x, y);
    if (!s.edit.rig.skins.length) return s.setStatus(NOTHING_BOUND);
    if (!s.active) return s.setStatus('Choose a bone to paint (click it in the outliner, or Shift+click it)');
    if (s.draft) return;
    ctrl = e.ctrlKey || e.metaKey;
    pressed = e.pointerId;
    canvas.setPointerCapture(e.pointerId);
    strokeAt(x, y);
  };

  const BIND_WHERE = 'Automatic weights, under Bind in the Properties panel';
  const NOTHING_BOUND = `Nothing is bound yet, so there are no weights to paint: add bones in Edit mode, then bind (${BIND_WHERE})`;
  /** A stroke on a mesh that has no weights yet says so (once per stroke) instead of doing nothing. */
  let unboundWarned: number | null = null;
  const unboundHit = (instance: number) => {
    if (unboundWarned === pressed) return;
    unboundWarned = pressed;
    const rig = editorStore.getState().edit.rig;
    const name = rig.meshes[rig.instances[instance]?.mesh]?.name || 'This mesh';
    editorStore.getState().setStatus(`"${name}" has no weights to paint yet: bind it first (${BIND_WHERE})`);
  };

  /** Dabs at a canvas point; a press that started off the mesh begins its stroke at the first hit. */
  const strokeAt = (x: number, y: number) => {
    if (!active && pressed !== null) {
      const runtime = parts.runtime();
      const hit = runtime ? renderer.pick(x, y, runtime) : null;
      const target = hit ? targetOf(hit.instance, hit.primitive) : null;
      if (hit && !target) return unboundHit(hit.instance);
      if (!target) return;
      active = begin(target, pressed);
      if (!active) {
        pressed = null;
        return;
      }
    }
    dabAt(x, y);
  };

  const move = (e: PointerEvent) => {
    mouse.x = e.clientX;
    mouse.y = e.clientY;
    placeCursor();
    if (pressed === null || e.pointerId !== pressed) return;
    ctrl = e.ctrlKey || e.metaKey;
    const { x, y } = local(e);
    strokeAt(x, y);
  };

  const up = (e: PointerEvent) => {
    if (pressed === null || e.pointerId !== pressed) return;
    pressed = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    if (!active) return;
    const { target, stroke } = active;
    active = null;
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    const s = editorStore.getState();
    const result = endStroke(stroke);
    s.cancelDraft();
    if (result.end > result.first) s.run(paintStrokeCommand(target, result.after));
  };

  const enter = () => {
    mouse.over = true;
    placeCursor();
  };
  const leave = () => {
    mouse.over = false;
    placeCursor();
  };

  // F: radius, Shift+F: strength, by moving the mouse (click or Enter confirms, Esc or right-click cancels).
  let adjusting: { kind: 'radius' | 'strength'; startX: number; startValue: number } | null = null;
  const finishAdjust = (commit: boolean) => {
    if (!adjusting) return;
    if (!commit)
      paintSettings
        .getState()
        .set(adjusting.kind === 'radius' ? { radiusPx: adjusting.startValue } : { strength: adjusting.startValue });
    adjusting = null;
    placeCursor();
  };
  const adjustMove = (e: PointerEvent) => {
    if (!adjusting) return;
    const dx = e.clientX - adjusting.startX;
    const p = paintSettings.getState();
    if (adjusting.kind === 'radius') p.set({ radiusPx: clampRadius(adjusting.startValue + dx) });
    else p.set({ strength: Math.round(clampUnit(adjusting.startValue + dx / 200) * 100) / 100 });
  };
  const adjustClick = (e: PointerEvent) => {
    if (!adjusting) return;
    e.preventDefault();
    e.stopPropagation();
    finishAdjust(e.button === 0);
  };
  const key = (e: KeyboardEvent) => {
    if (!inWeightPaint()) return;
    const target = e.target as HTMLElement | null;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA')) return;
    if (active && e.key === 'Escape') {
      // Esc drops the stroke in progress: nothing is recorded.
      e.preventDefault();
      e.stopImmediatePropagation();
      active = null;
      pressed = null;
      editorStore.getState().cancelDraft();
      editorStore.getState().setStatus('Paint stroke cancelled');
      return;
    }
    if (adjusting) {
      if (e.key === 'Escape' || e.key === 'Enter') {
        e.preventDefault();
        e.stopImmediatePropagation();
        finishAdjust(e.key === 'Enter');
      }
      return;
    }
    if ((e.key === 'f' || e.key === 'F') && !e.ctrlKey && !e.metaKey && !e.altKey) {
      e.preventDefault();
      e.stopImmediatePropagation();
      const p = paintSettings.getState();
      adjusting = {
        kind: e.shiftKey ? 'strength' : 'radius',
        startX: mouse.x,
        startValue: e.shiftKey ? p.strength : p.radiusPx,
      };
      editorStore
        .getState()
        .setStatus(
          e.shiftKey
            ? 'Brush strength: move the mouse; click or Enter to confirm, Esc to cancel'
            : 'Brush radius: move the mouse; click or Enter to confirm, Esc to cancel',
        );
    }
  };

  // Painting on a playing clip would paint a moving target: pause on entering Weight Paint mode.
  const unsubscribe = editorStore.subscribe((s, prev) => {
    if (s.mode === 'weight-paint' && prev.mode !== 'weight-paint' && s.playback.playing)
      s.setPlayback({ playing: false });
    if (s.mode !== prev.mode) placeCursor();
  });
  const unsubscribeSettings = paintSettings.subscribe(placeCursor);

  // One signal removes every listener on detach.
  const listening = new AbortController();
  const { signal } = listening;
  host.addEventListener('pointerdown', down, { capture: true, signal });
  canvas.addEventListener('pointerenter', enter, { signal });
  canvas.addEventListener('pointerleave', leave, { signal });
  window.addEventListener('pointermove', move, { signal });
  window.addEventListener('pointerup', up, { signal });
  window.addEventListener('pointercancel', up, { signal });
  window.addEventListener('pointermove', adjustMove, { signal });
  window.addEventListener('pointerdown', adjustClick, { capture: true, signal });
  window.addEventListener('keydown', key, { capture: true, signal });
  return () => {
    unsubscribe();
    unsubscribeSettings();
    listening.abort();
    cursor.remove();
    if (active) editorStore.getState().cancelDraft();
  };
}
