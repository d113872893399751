// The 3D view: packages/renderer on a canvas. Frames are drawn on demand (something changed) or every
// animation frame while a clip plays; the document is uploaded to the GPU only when it changes.
import { useEffect, useRef, useState } from 'react';
import { mat4, vec3 } from 'gl-matrix';
import { attachCameraControls, Renderer, type ViewState } from '@bonework/renderer';
import { RigRuntime, type RigDocument, type Transform } from '@bonework/skeleton';
import { setBonePoseIn } from '../commands/poseCommands';
import { shownState } from '../store/documentSlice';
import { editorStore, type EditorStore } from '../store/store';
import { attachRigViewport, editClick, startEditDrag } from '../rigging/rigViewport';
import { advancePlayback, onlyClipsChanged } from '../timeline/playback';
import { attachPaintViewport } from '../paint/paintViewport';
import { paintSettings } from '../paint/paintSettings';
import { startModalDrag } from './modalDrag';
import { dragTransform, type PoseDragKind } from './poseDrag';
import { viewportBridge } from './viewportBridge';

/** What the renderer is told to show, from the editor's UI state. */
function viewStateOf(s: EditorStore): ViewState {
  return {
    skinning: s.view.skinning,
    weights: s.mode === 'weight-paint' && s.active ? { mode: 'bone', bone: s.active } : { mode: 'off' },
    bones: {
      visible: s.view.bonesVisible,
      xray: s.view.xray,
      style: s.view.boneStyle,
      selected: s.selection,
      active: s.active,
    },
    wireframe: s.view.wireframe,
    flatShading: s.view.flatShading,
    grid: s.view.grid,
  };
}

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

function localOf(runtime: RigRuntime, i: number): Transform {
  const { translations: T, rotations: R, scales: S } = runtime.pose;
  return {
    translation: [T[3 * i], T[3 * i + 1], T[3 * i + 2]],
    rotation: [R[4 * i], R[4 * i + 1], R[4 * i + 2], R[4 * i + 3]],
    scale: [S[3 * i], S[3 * i + 1], S[3 * i + 2]],
  };
}

const CLICK_SLOP = 4;

export function Viewport() {
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const [failure, setFailure] = useState<string | null>(null);

  useEffect(() => {
    const canvas = canvasRef.current!;
    let renderer: Renderer;
    try {
      renderer = new Renderer(canvas, { preserveDrawingBuffer: true });
    } catch (error) {
      setFailure((error as Error).message);
      return;
    }
    let rig: RigDocument | null = null;
    let runtime: RigRuntime | null = null;
    let raf = 0;
    let lastNow: number | null = null;
    let frameSerial = -1;
    let framed = false;
    const mouse = { x: 0, y: 0 };

    const schedule = () => {
      if (!raf) raf = requestAnimationFrame(frame);
    };

    const frameCamera = (kind: 'selected' | 'all') => {
      if (!rig || !runtime) return;
      const s = editorStore.getState();
      if (kind === 'selected' && s.selection.length > 0) {
        const min = [Infinity, Infinity, Infinity];
        const max = [-Infinity, -Infinity, -Infinity];
        const world = runtime.pose.world;
        const bones = rig.skeleton.bones;
        for (const name of s.selection) {
          const i = runtime.layout.indexOf(name);
          // The bone from its head to its children's heads.
          const points = [i, ...bones.flatMap((b, c) => (b.parent === i ? [c] : []))];
          for (const p of points) {
            for (let k = 0; k < 3; k++) {
              min[k] = Math.min(min[k], world[16 * p + 12 + k]);
              max[k] = Math.max(max[k], world[16 * p + 12 + k]);
            }
          }
        }
        const pad = 0.15 * Math.max(1e-3, Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]));
        renderer.camera.frameBounds(
          min.map((v) => v - pad),
          max.map((v) => v + pad),
        );
      } else {
        renderer.camera.frameAll(rig, runtime);
      }
    };

    function frame(now: number) {
      raf = 0;
      const s = editorStore.getState();
      const shown = shownState(s);
      if (shown.rig !== rig) {
        const keyEdit = onlyClipsChanged(rig, shown.rig); // the GPU copy of the meshes stays
        rig = shown.rig;
        try {
          runtime = new RigRuntime(rig);
        } catch (error) {
          runtime = null;
          s.showError(`This document cannot be drawn: ${(error as Error).message}`);
        }
        if (!keyEdit) {
          renderer.setDocument(rig);
          void renderer.whenReady().then(schedule);
        }
      }
      if (!runtime) return;

      const { playback } = s;
      const clip = playback.clip !== null ? rig.clips[playback.clip] : undefined;
      let time = playback.time;
      if (playback.playing && clip) {
        const dt = lastNow === null ? 0 : Math.min(0.1, (now - lastNow) / 1000);
        lastNow = now;
        const next = advancePlayback(clip, time, dt); // the timeline's play range and loop
        time = next.time;
        s.setPlayback(next);
      } else {
        lastNow = null;
      }
      // Edit mode shows and edits the rest pose: no clip, no hand-set pose; Weight Paint may paint on it too.
      const editing = s.mode === 'edit' || (s.mode === 'weight-paint' && paintSettings.getState().restPose);
      try {
        runtime.evaluate(clip && !editing ? playback.clip : null, time);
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

      if (!framed || s.frameRequest.serial !== frameSerial) {
        frameCamera(framed ? s.frameRequest.kind : 'all');
        framed = true;
        frameSerial = s.frameRequest.serial;
      }
      renderer.render(runtime, viewStateOf(s));
      if (rig.meshes.length > 0 && !performance.getEntriesByName('bonework:first-frame').length) {
        performance.mark('bonework:first-frame');
      }
      canvas.dataset.frames = String(Number(canvas.dataset.frames ?? 0) + 1);
      if (playback.playing && clip) schedule();
    }

    const detachCamera = attachCameraControls(canvas, renderer, { onChange: schedule });
    const observer = new ResizeObserver(() => {
      renderer.resize();
      schedule();
    });
    observer.observe(canvas);
    const unsubscribe = editorStore.subscribe((s, prev) => {
      if (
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
      ) {
        schedule();
      }
    });

    // Click (without dragging the camera) selects the bone or mesh under the cursor.
    let down: { x: number; y: number } | null = null;
    const pointerDown = (e: PointerEvent) => {
      if (e.button === 0) down = { x: e.offsetX, y: e.offsetY };
      canvas.focus();
    };
    const pointerUp = (e: PointerEvent) => {
      if (!down || e.button !== 0 || !runtime || !rig) return;
      const moved = Math.hypot(e.offsetX - down.x, e.offsetY - down.y);
      down = null;
      if (moved > CLICK_SLOP) return;
      if (editClick(e.offsetX, e.offsetY, e.shiftKey)) return;
      const s = editorStore.getState();
      const bone = renderer.pickBone(e.offsetX, e.offsetY, runtime);
      const hit = bone ? null : renderer.pick(e.offsetX, e.offsetY, runtime);
      const name = bone ?? (hit ? rig.instances[hit.instance].node : null);
      if (name && e.shiftKey) s.toggleSelect(name);
      else s.select(name ? [name] : []);
    };
    const pointerMove = (e: PointerEvent) => {
      mouse.x = e.clientX;
      mouse.y = e.clientY;
    };
    canvas.addEventListener('pointerdown', pointerDown);
    canvas.addEventListener('pointerup', pointerUp);
    window.addEventListener('pointermove', pointerMove);

    // Modal G/R/S in Pose mode: the mouse drives the transform, click or Enter confirms, Esc or right-click cancels.
    const startPoseDrag = (kind: PoseDragKind) => {
      const s = editorStore.getState();
      if (s.mode === 'edit' && kind !== 'scale') return startEditDrag(kind);
      if (s.mode === 'edit')
        return s.setStatus('Scale works in Pose mode: choose the Pose tab (in Edit mode G and R move and turn joints)');
      if (s.mode !== 'pose') return s.setStatus('Grab, rotate and scale work in Pose mode: choose the Pose tab');
      if (!s.active) return s.setStatus('Select a bone first (click it in the outliner or the viewport)');
      if (!runtime || !rig || s.draft) return;
      const i = runtime.layout.indexOf(s.active);
      if (i < 0) return;
      const bone = s.active;
      const start = localOf(runtime, i);
      const parent = runtime.layout.parents[i];
      const parentWorld = parent >= 0 ? runtime.pose.world.slice(16 * parent, 16 * parent + 16) : mat4.create();
      const head = vec3.fromValues(
        runtime.pose.world[16 * i + 12],
        runtime.pose.world[16 * i + 13],
        runtime.pose.world[16 * i + 14],
      );
      const cam = renderer.camera;
      const depth = Math.max(1e-4, vec3.distance(head, cam.eye));
      const basis = {
        view: cam.view,
        worldPerPixel: (2 * depth * Math.tan(cam.fov / 2)) / Math.max(1, canvas.clientHeight),
      };
      const origin = { ...mouse };
      const label = { grab: 'Grab', rotate: 'Rotate', scale: 'Scale' }[kind];
      const base = s.edit;
      const title = `${label} "${bone}"`;
      s.setDraft(title, setBonePoseIn(base, bone, start));
      s.setStatus(
        `${label} "${bone}": move the mouse; click in the view or Enter to confirm, Esc or a click elsewhere cancels`,
      );

      startModalDrag(label, canvas, origin, (dx, dy) => {
        const transform = dragTransform(kind, start, parentWorld, basis, dx, dy);
        editorStore.getState().setDraft(title, setBonePoseIn(base, bone, transform));
      });
    };
    viewportBridge.attach({ startPoseDrag });
    const detachPaint = attachPaintViewport({ renderer, canvas, runtime: () => runtime, schedule });
    const unsubscribePaint = paintSettings.subscribe((p, prev) => {
      if (p.restPose !== prev.restPose) schedule();
    });
    attachRigViewport({ renderer, canvas, runtime: () => runtime });

    schedule();
    return () => {
      viewportBridge.attach(null);
      detachPaint();
      unsubscribePaint();
      attachRigViewport(null);
      cancelAnimationFrame(raf);
      unsubscribe();
      observer.disconnect();
      detachCamera();
      canvas.removeEventListener('pointerdown', pointerDown);
      canvas.removeEventListener('pointerup', pointerUp);
      window.removeEventListener('pointermove', pointerMove);
      renderer.dispose();
    };
  }, []);

  return (
    <section className="viewport" aria-label="3D view">
      <canvas ref={canvasRef} role="application" aria-label="Viewport" tabIndex={0} className="viewport-canvas" />
      {failure && (
        <p className="viewport-failure" role="status">
          The viewport cannot draw: {failure}
        </p>
      )}
    </section>
  );
}
