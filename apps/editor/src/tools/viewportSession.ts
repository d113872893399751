// One viewport session: it owns the renderer, the runtime, the input tracker and the tree of tools (one state per
// mode, a child state per modal action). Frames are drawn on demand (something changed) or every frame while a
// clip plays; the document is uploaded to the GPU only when it changes. The DOM is not here (see domInput.ts):
// events arrive as plain objects, so every tool runs in unit tests without a browser.
import { vec3 } from 'gl-matrix';
import type { ViewSide, ViewState } from '@bonework/renderer';
import { RigRuntime, type RigDocument, type RuntimeLayer, type Transform, type Vec3 } from '@bonework/skeleton';
import { ikHandlesOf } from '../ik/ikPose';
import { VertexMarks } from '../paint/vertexMarks';
import { shownState } from '../store/documentSlice';
import type { EditorStore } from '../store/store';
import type { Mode } from '../store/uiSlice';
import { advancePlayback, onlyClipsChanged } from '../timeline/playback';
import { activeLayers, layersOf } from '../timeline/layers';
import { CrossfadePreview } from '../timeline/crossfade';
import { timelineStore } from '../timeline/timelineStore';
import { MotionPaths } from '../viewport/motionPaths';
import { SpringPreview } from '../viewport/springPreview';
import { OnionSkin } from '../viewport/onionSkin';
import type { PoseDragKind } from '../viewport/poseDrag';
import type { SessionDeps } from './deps';
import { InputTracker } from './input';
import { ModalTransform } from './modalTransform';
import { ModeState } from './modeState';
import { ViewportRoot } from './viewportRoot';
import { TouchGestures, type GestureTarget } from './touchGestures';
import { gizmoSpecOf } from './gizmoDrag';
import { gizmoOptions } from '../viewport/gizmoOptions';
import type { Handled, StateNode, ToolKeyEvent, ToolPointerEvent, ToolWheelEvent } from './stateNode';

/** What the renderer is told to show, from the editor's UI state. */
export function viewStateOf(s: EditorStore): ViewState {
  return {
    skinning: s.view.skinning,
    weights: s.mode === 'weight-paint' && s.active ? { mode: 'bone', bone: s.active } : { mode: 'off' },
    bones: {
      visible: s.view.bonesVisible,
      xray: s.view.xray,
      style: s.view.boneStyle,
      size: s.view.boneSize,
      selected: s.selection,
      active: s.active,
    },
    wireframe: s.view.wireframe,
    flatShading: s.view.flatShading,
    grid: s.view.grid,
  };
}

const NO_LAYERS: readonly RuntimeLayer[] = [];

/** Writes hand-set local transforms over the sampled pose (bones by name). */
function applyPose(runtime: RigRuntime, pose: Readonly<Record<string, Transform>>): void {
  const { translations, rotations, scales } = runtime.pose;
  for (const [name, t] of Object.entries(pose)) {
    const i = runtime.layout.indexOf(name);
    if (i < 0) continue;
    translations.set(t.translation, 3 * i);
    rotations.set(t.rotation, 4 * i);
    scales.set(t.scale, 3 * i);
  }
}

/** Store changes that change the picture. */
function redraws(s: EditorStore, prev: EditorStore): boolean {
  return (
    s.edit !== prev.edit ||
    s.view !== prev.view ||
    s.selection !== prev.selection ||
    s.active !== prev.active ||
    s.mode !== prev.mode ||
    s.draft !== prev.draft ||
    s.frameRequest !== prev.frameRequest ||
    s.playback.clip !== prev.playback.clip ||
    s.playback.playing !== prev.playback.playing ||
    (!s.playback.playing && s.playback.time !== prev.playback.time)
  );
}

export class ViewportSession {
  readonly input: InputTracker;
  private readonly gestures: TouchGestures;
  readonly root: ViewportRoot;
  /** The document last drawn, and its runtime (null before the first frame or when it cannot be drawn). */
  rig: RigDocument | null = null;
  runtime: RigRuntime | null = null;
  private frameId = 0;
  private lastNow: number | null = null;
  private frameSerial = -1;
  private framed = false;
  private readonly unsubscribe: (() => void)[] = [];
  /** A numpad view switched to orthographic: the next orbit switches back (Blender's Auto Perspective). */
  autoPerspective = false;
  /** Ghosts at other frames and paths of the selected bones: derived like the picture, never in the document. */
  readonly onionSkin = new OnionSkin();
  readonly motionPaths = new MotionPaths();
  /** The crossfade previewed in the viewport (timelineStore.crossfade), with its own player. */
  readonly crossfade = new CrossfadePreview();
  readonly springPreview = new SpringPreview();
  private readonly vertexMarks = new VertexMarks();

  constructor(readonly deps: SessionDeps) {
    this.input = new InputTracker(deps.surface);
    this.root = new ViewportRoot(this, null);
    this.gestures = new TouchGestures(this.gestureTarget());
  }

  /** Two-finger pan, pinch, taps and the long press act on the tools, the camera and the history. */
  private gestureTarget(): GestureTarget {
    const send = (name: 'onPointerDown' | 'onPointerUp', e: ToolPointerEvent) => {
      this.input.track(e, name === 'onPointerDown');
      this.dispatch(name, e);
      this.input.changed();
    };
    const camera = () => this.deps.renderer.camera;
    return {
      abandon: () => this.mode?.transition(null),
      busy: () => this.modal,
      pointerDown: (e) => send('onPointerDown', e),
      pointerUp: (e) => send('onPointerUp', e),
      pan: (dx, dy) => {
        camera().pan(dx, dy, this.deps.surface.height);
        this.schedule();
      },
      zoom: (factor) => {
        camera().zoom(1 / factor);
        this.schedule();
      },
      undo: () => this.deps.store.getState().undo(),
      redo: () => this.deps.store.getState().redo(),
    };
  }

  /** Enters the tool of the current mode and draws the first frame. */
  start(): void {
    const { store, paint } = this.deps;
    this.root.transition(store.getState().mode);
    this.unsubscribe.push(
      store.subscribe((s, prev) => {
        if (s.mode !== prev.mode && this.root.current?.id !== s.mode) this.switchMode(s.mode);
        this.deepest().onStoreChange?.(s, prev);
        if (redraws(s, prev)) this.schedule();
      }),
      gizmoOptions.subscribe(this.schedule),
      timelineStore.subscribe((t, prev) => {
        if (t.fps !== prev.fps) this.schedule();
      }),
      paint.subscribe((p, prev) => {
        if (p.restPose !== prev.restPose || p.selection !== prev.selection) this.schedule();
      }),
    );
    this.schedule();
  }

  /** Leaves every tool (a modal one is cancelled) and stops drawing. */
  dispose(): void {
    this.root.transition(null);
    for (const u of this.unsubscribe.splice(0)) u();
    if (this.frameId) this.deps.clock.cancelFrame(this.frameId);
    this.frameId = 0;
  }

  /** A mode switch exits the mode's tools: a modal one is cancelled, exactly as Esc would. */
  private switchMode(mode: Mode): void {
    this.root.transition(mode);
  }

  /** The mode's state (a ModeState), or null before start. */
  get mode(): ModeState | null {
    const m = this.root.current;
    return m instanceof ModeState ? m : null;
  }

  /** The deepest active state: the tool that gets events first. */
  deepest(): StateNode {
    let node: StateNode = this.root;
    while (node.current) node = node.current;
    return node;
  }

  /** Whether G / R / S (or E's move) is running: it takes X / Y / Z, typed values, Enter and Esc. */
  get transforming(): boolean {
    return this.deepest() instanceof ModalTransform;
  }

  /** Whether a modal tool owns the viewport now. */
  get modal(): boolean {
    for (let node: StateNode | null = this.root; node; node = node.current) if (node.modal) return true;
    return false;
  }

  /** Sends an event to the deepest active state with a handler for it. */
  private dispatch<K extends 'onPointerDown' | 'onPointerMove' | 'onPointerUp' | 'onWheel' | 'onKeyDown'>(
    name: K,
    event: Parameters<NonNullable<StateNode[K]>>[0],
  ): boolean {
    for (let node: StateNode | null = this.deepest(); node; node = node.parent) {
      const handler = node[name] as ((e: typeof event) => Handled) | undefined;
      if (handler) return handler.call(node, event) === true;
    }
    return false;
  }

  // ——— input, from domInput.ts or a test ———

  /** A button went down; `onCanvas` says whether it was pressed on the canvas itself (not on a panel over it). */
  pointerDown(e: ToolPointerEvent, onCanvas: boolean): boolean {
    if ((onCanvas || this.modal) && this.gestures.down(e)) return true;
    this.input.track(e, true);
    if (!this.modal) {
      if (!onCanvas) return false;
      this.deps.surface.focus();
      this.catchUp();
    }
    const handled = this.dispatch('onPointerDown', e);
    this.input.changed();
    return handled;
  }

  pointerMove(e: ToolPointerEvent): boolean {
    if (this.gestures.move(e)) return true;
    this.input.track(e);
    const handled = this.dispatch('onPointerMove', e);
    this.input.changed();
    return handled;
  }

  pointerUp(e: ToolPointerEvent): boolean {
    if (this.gestures.up(e)) return true;
    this.input.track(e, false);
    const handled = this.dispatch('onPointerUp', e);
    this.input.changed();
    return handled;
  }

  hover(over: boolean): void {
    this.input.over = over;
    this.input.changed();
  }

  wheel(e: ToolWheelEvent): boolean {
    return this.dispatch('onWheel', e);
  }

  keyDown(e: ToolKeyEvent): boolean {
    this.input.trackModifiers(e);
    return this.dispatch('onKeyDown', e);
  }

  // ——— actions the keyboard shortcuts and panels ask for ———

  /** G / R / S (and E: extrude, then G): the current mode decides what they do. */
  startTransform(kind: PoseDragKind, extrude = false): void {
    if (this.modal) return;
    this.mode?.startTransform(kind, extrude);
  }

  // ——— the view ———

  /** Numpad 1 / 3 / 7 (Ctrl: back, left, bottom): looks from that side, orthographic (Blender's Auto Perspective). */
  viewFrom(side: ViewSide): void {
    this.deps.renderer.camera.viewFrom(side);
    const s = this.deps.store.getState();
    if (!s.view.orthographic) {
      this.autoPerspective = true;
      s.setView({ orthographic: true });
    }
    this.schedule();
  }

  /** Numpad 5: perspective ↔ orthographic. */
  toggleProjection(): void {
    this.autoPerspective = false;
    const s = this.deps.store.getState();
    s.setView({ orthographic: !s.view.orthographic });
  }

  /** The centre of the selected bones' heads in the pose drawn (the orbit's pivot), or null. */
  selectionCentre(): [number, number, number] | null {
    const { runtime } = this;
    if (!runtime) return null;
    const c: [number, number, number] = [0, 0, 0];
    let n = 0;
    for (const name of this.deps.store.getState().selection) {
      const i = runtime.layout.indexOf(name);
      if (i < 0) continue;
      for (let k = 0; k < 3; k++) c[k] += runtime.pose.world[16 * i + 12 + k];
      n++;
    }
    return n ? [c[0] / n, c[1] / n, c[2] / n] : null;
  }

  /** World units per CSS pixel at `distance` from the eye (the same at any distance in orthographic). */
  worldPerPixel(distance: number): number {
    return this.deps.renderer.camera.worldPerPixel(distance, this.deps.surface.height);
  }

  /** World units per CSS pixel at a world point's depth. */
  worldPerPixelAt(p: ArrayLike<number>): number {
    return this.worldPerPixel(Math.max(1e-4, vec3.distance(p as Vec3, this.deps.renderer.camera.eye)));
  }

  /** A world point in CSS pixels of the canvas. */
  toScreen(p: ArrayLike<number>): [number, number] {
    const clip = vec3.transformMat4(vec3.create(), p as Vec3, this.deps.renderer.camera.viewProjection);
    return [((clip[0] + 1) / 2) * this.deps.surface.width, ((1 - clip[1]) / 2) * this.deps.surface.height];
  }

  /**
   * Draws the frame asked for now if the document changed since the last one: a click right after a file opens
   * picks in the new document, seen by the camera framing it, not in the one still on screen.
   */
  private catchUp(): void {
    if (!this.frameId || shownState(this.deps.store.getState()).rig === this.rig) return;
    this.deps.clock.cancelFrame(this.frameId);
    this.frame(this.lastNow ?? 0);
  }

  /** Asks for a frame. */
  schedule = (): void => {
    if (!this.frameId) this.frameId = this.deps.clock.requestFrame(this.frame);
  };

  private frameCamera(kind: 'selected' | 'all'): void {
    const { rig, runtime } = this;
    if (!rig || !runtime) return;
    const { renderer, store } = this.deps;
    const selection = store.getState().selection;
    // The renderer's one frame-selected rule (the bones as drawn, head to tail); a selection of no drawn bone frames all.
    if (kind === 'selected' && selection.length > 0 && renderer.frameBones(selection, runtime, 0.15)) return;
    renderer.camera.frameAll(rig, runtime);
  }

  /** Draws one frame (brings the runtime up to the shown document first). */
  frame = (now: number): void => {
    this.frameId = 0;
    const { renderer, store, paint, surface } = this.deps;
    const s = store.getState();
    const shown = shownState(s);
    if (shown.rig !== this.rig) {
      const keyEdit = onlyClipsChanged(this.rig, shown.rig); // the GPU copy of the meshes stays
      this.rig = shown.rig;
      try {
        this.runtime = new RigRuntime(this.rig);
      } catch (error) {
        this.runtime = null;
        s.showError(`This document cannot be drawn: ${(error as Error).message}`);
      }
      if (!keyEdit) {
        renderer.setDocument(this.rig);
        void renderer.whenReady().then(this.schedule);
      }
    }
    const { rig, runtime } = this;
    if (!runtime || !rig) return;

    const { playback } = s;
    const clip = playback.clip !== null ? rig.clips[playback.clip] : undefined;
    let time = playback.time;
    let dt = 0;
    if (playback.playing && clip) {
      dt = this.lastNow === null ? 0 : Math.min(0.1, (now - this.lastNow) / 1000);
      this.lastNow = now;
      const next = advancePlayback(clip, time, dt); // the timeline's play range and loop
      time = next.time;
      s.setPlayback(next);
    } else {
      this.lastNow = null;
    }
    // Edit mode shows and edits the rest pose: no clip, no hand-set pose; Weight Paint may paint on it too.
    const editing = s.mode === 'edit' || (s.mode === 'weight-paint' && paint.getState().restPose);
    const playing = clip && !editing ? playback.clip : null;
    const timeline = timelineStore.getState();
    const layers = playing !== null ? activeLayers(rig, layersOf(shown)) : NO_LAYERS;
    // A crossfade previewed into the clip playing poses the runtime itself until it ends (the layers wait).
    const fade = timeline.crossfade && timeline.crossfade.to === playing ? timeline.crossfade : null;
    const fading = this.crossfade.pose(runtime, fade, dt, time, timeline.loop);
    if (!fading && timeline.crossfade) timelineStore.getState().set({ crossfade: null });
    try {
      if (!fading) runtime.evaluateLayered(playing, layers, time);
    } catch (error) {
      // A clip that cannot play (key times out of order in an old autosave): the rest pose, said once.
      runtime.evaluate(null, time);
      if (s.playback.playing) {
        s.setPlayback({ playing: false });
        s.showError(`The clip "${clip?.name}" cannot play: ${(error as Error).message}`);
      }
    }
    if (!editing) applyPose(runtime, shown.pose);
    runtime.pose.computeWorld();
    this.springPreview.update(runtime, rig.springChains, playback.playing && playing !== null, dt);

    if (renderer.camera.orthographic !== s.view.orthographic) {
      renderer.camera.orthographic = s.view.orthographic;
      renderer.camera.update();
    }
    if (!this.framed || s.frameRequest.serial !== this.frameSerial) {
      this.frameCamera(this.framed ? s.frameRequest.kind : 'all');
      this.framed = true;
      this.frameSerial = s.frameRequest.serial;
    }
    const ikHandles = s.mode === 'pose' ? ikHandlesOf(rig, runtime) : undefined; // IK handles: Pose mode only
    // A weight report line's vertices: Weight Paint mode only.
    const selection = s.mode === 'weight-paint' ? paint.getState().selection : null;
    const method = s.view.skinning === 'linear' ? 'linear' : 'dualQuaternion';
    const posedBy = [playing, time, layers, editing ? null : shown.pose];
    const vertexMarks = selection ? this.vertexMarks.update(rig, runtime, selection, method, posedBy) : undefined;
    const onion = s.view.onionSkin;
    const ghosts = this.onionSkin.update({ rig, clip: playing, layers, time, fps: timeline.fps, options: onion });
    const paths = s.view.motionPaths
      ? this.motionPaths.update({ rig, clip: playing, layers, selection: s.selection, fps: timeline.fps }, time)
      : [];
    renderer.render(runtime, {
      ...viewStateOf(s),
      gizmo: gizmoSpecOf(this),
      ...(ikHandles ? { ikHandles } : {}),
      ...(vertexMarks ? { vertexMarks } : {}),
      onionSkin: ghosts.length ? { ghosts, bonesOnly: onion.bonesOnly } : null,
      motionPaths: paths,
    });
    surface.drawn(rig.meshes.length > 0);
    if (playback.playing && clip) this.schedule();
  };
}
