// The renderer test page: drives @bonework/renderer with real (gltf-io) or synthetic documents and exposes
// `window.harness` for e2e/tests/renderer.spec.ts.
import { importGltf } from '@bonework/gltf-io';
import { RigRuntime, type RigDocument } from '@bonework/skeleton';
import {
  DEFAULT_VIEW,
  Renderer,
  attachCameraControls,
  type GhostView,
  type MeshHit,
  type SyncCounts,
  type ViewState,
} from '@bonework/renderer';
import { quat } from 'gl-matrix';
import { cylinder, quad, rigidBox, type CylinderOptions } from './synthetic';
import { iou, rasterizeSilhouette } from './raster';

// A hot-updated copy of this module (see the end) must not take the canvas: it gets a detached one.
const canvas = window.harness
  ? document.createElement('canvas')
  : (document.getElementById('viewport') as HTMLCanvasElement);
const renderer = new Renderer(canvas, { preserveDrawingBuffer: true, antialias: false });
let doc: RigDocument | null = null;
let runtime: RigRuntime | null = null;
let view: ViewState = { ...DEFAULT_VIEW };
let cameraChanges = 0;
attachCameraControls(canvas, renderer, { onChange: () => cameraChanges++ });

export interface DocumentInfo {
  readonly bones: number;
  readonly joints: number;
  readonly vertices: number;
  readonly clips: { name: string; duration: number }[];
}

function use(next: RigDocument): DocumentInfo {
  doc = next;
  runtime = new RigRuntime(next);
  renderer.setDocument(next);
  runtime.evaluate(null, 0);
  renderer.camera.frameAll(next, runtime);
  return {
    bones: next.skeleton.bones.length,
    joints: next.skins.reduce((n, s) => n + s.joints.length, 0),
    vertices: next.meshes.reduce((n, m) => n + m.primitives.reduce((k, p) => k + p.vertexCount, 0), 0),
    clips: next.clips.map((c) => ({ name: c.name, duration: c.duration })),
  };
}

function need(): { doc: RigDocument; runtime: RigRuntime } {
  if (!doc || !runtime) throw new Error('no document loaded');
  return { doc, runtime };
}

function readMask(): Uint8Array {
  const gl = renderer.gl;
  const w = gl.drawingBufferWidth,
    h = gl.drawingBufferHeight;
  const pixels = new Uint8Array(4 * w * h);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  const mask = new Uint8Array(w * h);
  for (let i = 0; i < w * h; i++) mask[i] = pixels[4 * i] > 127 ? 1 : 0;
  return mask;
}

function cpuMask(method: 'linear' | 'dualQuaternion'): Uint8Array {
  const { doc, runtime } = need();
  const gl = renderer.gl;
  const w = gl.drawingBufferWidth,
    h = gl.drawingBufferHeight;
  const mask = new Uint8Array(w * h);
  doc.instances.forEach((instance, i) => {
    doc.meshes[instance.mesh].primitives.forEach((primitive, p) => {
      const positions = new Float32Array(3 * primitive.vertexCount);
      runtime.skinPrimitive(i, p, positions, null, method);
      rasterizeSilhouette(positions, primitive.indices, renderer.camera.viewProjection, w, h, mask);
    });
  });
  return mask;
}

const harness = {
  async loadModel(url: string): Promise<DocumentInfo> {
    const bytes = new Uint8Array(await (await fetch(url)).arrayBuffer());
    const { document } = await importGltf(bytes);
    const info = use(document);
    await renderer.whenReady();
    return info;
  },
  loadCylinder(options: CylinderOptions = {}): DocumentInfo {
    return use(cylinder(options));
  },
  /**
   * The cylinder with each vertex's first joint and weight moved to weight slot `slot` (the slot it had there
   * moved to the first): the same skin in other slots, so the picture must not change.
   */
  loadCylinderInSlot(options: CylinderOptions, slot: number): DocumentInfo {
    const base = cylinder(options);
    const meshes = base.meshes.map((mesh) => ({
      ...mesh,
      primitives: mesh.primitives.map((p) => {
        if (!p.skin) return p;
        const k = p.skin.influences;
        const joints = p.skin.joints.slice();
        const weights = p.skin.weights.slice();
        for (let v = 0; v < p.vertexCount; v++) {
          [joints[k * v], joints[k * v + slot]] = [joints[k * v + slot], joints[k * v]];
          [weights[k * v], weights[k * v + slot]] = [weights[k * v + slot], weights[k * v]];
        }
        return { ...p, skin: { ...p.skin, joints, weights } };
      }),
    }));
    return use({ ...base, meshes });
  },
  /**
   * A fresh renderer on a canvas of its own, counting the programs its context links and the times the page
   * asked the driver whether one linked (each ask waits for the compile): after construction, after a document
   * is shown, after the first frame, and after a frame with bones-only ghosts.
   */
  programLinks(): { links: number; waits: number }[] {
    const fresh = document.createElement('canvas');
    fresh.width = fresh.height = 64;
    const gl = fresh.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false })!;
    const counts = { links: 0, waits: 0 };
    const link = gl.linkProgram.bind(gl);
    const parameter = gl.getProgramParameter.bind(gl);
    gl.linkProgram = (program) => {
      counts.links++;
      link(program);
    };
    gl.getProgramParameter = (program, name) => {
      if (name === gl.LINK_STATUS) counts.waits++;
      return parameter(program, name) as unknown;
    };
    const steps: { links: number; waits: number }[] = [];
    const r = new Renderer(fresh, { preserveDrawingBuffer: true, antialias: false });
    steps.push({ ...counts });
    const d = cylinder({ bones: 3 });
    const rt = new RigRuntime(d);
    r.setDocument(d);
    steps.push({ ...counts });
    rt.evaluate(null, 0);
    r.render(rt, DEFAULT_VIEW);
    steps.push({ ...counts });
    const ghost: GhostView = {
      world: rt.pose.world,
      skinMatrices: [],
      morphWeights: new Map(),
      color: [1, 0, 0],
      opacity: 0.5,
      version: 1,
    };
    r.render(rt, { ...DEFAULT_VIEW, onionSkin: { ghosts: [ghost], bonesOnly: true } });
    steps.push({ ...counts });
    r.dispose();
    return steps;
  },
  /** The weight slots the renderer's skinning shader reads, per mesh and primitive. */
  shaderInfluences(): number[][] {
    return renderer.shaderInfluences();
  },
  loadBox(): DocumentInfo {
    return use(rigidBox());
  },
  loadQuad(options: { doubleSided: boolean; mirrored: boolean; skinned?: boolean }): DocumentInfo {
    return use(quad(options));
  },
  /** Rest pose (clip null) or a clip at a time; keeps the camera. */
  pose(clip: number | null, time: number): void {
    need().runtime.evaluate(clip, time);
  },
  /** Turns bone `name` by `degrees` about `axis` on top of its current local rotation, then recomputes world matrices. */
  rotateBone(name: string, axis: [number, number, number], degrees: number): void {
    const { runtime } = need();
    const i = runtime.layout.indexOf(name);
    if (i < 0) throw new Error(`no bone ${name}`);
    const r = runtime.pose.rotations.subarray(4 * i, 4 * i + 4);
    const turn = quat.setAxisAngle(quat.create(), axis, (degrees * Math.PI) / 180);
    quat.multiply(r, r, turn);
    runtime.pose.computeWorld();
  },
  setMorphWeights(weights: number[]): void {
    const { runtime } = need();
    for (const w of runtime.pose.morphWeights.values()) w.set(weights.slice(0, w.length));
  },
  frame(): void {
    const { doc, runtime } = need();
    renderer.camera.frameAll(doc, runtime);
  },
  camera(): {
    yaw: number;
    pitch: number;
    distance: number;
    target: number[];
    changes: number;
    bufferWidth: number;
    bufferHeight: number;
  } {
    const c = renderer.camera;
    return {
      yaw: c.yaw,
      pitch: c.pitch,
      distance: c.distance,
      target: Array.from(c.target),
      changes: cameraChanges,
      bufferWidth: canvas.width,
      bufferHeight: canvas.height,
    };
  },
  /** Sets the canvas CSS size and lets the renderer follow (resize). */
  resizeCanvas(width: number, height: number): void {
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
    renderer.resize();
  },
  setCamera(c: { yaw?: number; pitch?: number; distance?: number; target?: [number, number, number] }): void {
    const cam = renderer.camera;
    if (c.yaw !== undefined) cam.yaw = c.yaw;
    if (c.pitch !== undefined) cam.pitch = c.pitch;
    if (c.distance !== undefined) cam.distance = c.distance;
    if (c.target) (cam.target as Float32Array).set(c.target);
    cam.update();
  },
  render(partial: Partial<ViewState> = {}): void {
    view = { ...DEFAULT_VIEW, ...partial };
    renderer.render(need().runtime, view);
  },
  /** The GPU silhouette (LBS or DQS) against CPU skinning rasterized in JS. */
  silhouetteIoU(method: 'linear' | 'dualQuaternion' = 'linear'): { iou: number; a: number; b: number } {
    renderer.render(need().runtime, {
      ...DEFAULT_VIEW,
      silhouette: true,
      skinning: method === 'linear' ? 'linear' : 'dual-quaternion',
    });
    const gpu = readMask();
    return iou(gpu, cpuMask(method));
  },
  /** Silhouette pixels covered by exactly one of two skinning methods. */
  skinningDifference(): { differing: number; covered: number } {
    const { runtime } = need();
    renderer.render(runtime, { ...DEFAULT_VIEW, silhouette: true, skinning: 'linear' });
    const a = readMask();
    renderer.render(runtime, { ...DEFAULT_VIEW, silhouette: true, skinning: 'dual-quaternion' });
    const b = readMask();
    let differing = 0,
      covered = 0;
    for (let i = 0; i < a.length; i++) {
      if (a[i] !== b[i]) differing++;
      if (a[i] || b[i]) covered++;
    }
    return { differing, covered };
  },
  /** All RGBA pixels of the last frame (bottom-left origin), as a plain array of a hash-friendly size. */
  pixels(): number[] {
    const gl = renderer.gl;
    const out = new Uint8Array(4 * gl.drawingBufferWidth * gl.drawingBufferHeight);
    gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return Array.from(out);
  },
  /** Number of pixels that differ between two renders with views a and b. */
  changedPixels(before: number[]): number {
    const after = harness.pixels();
    let changed = 0;
    for (let i = 0; i < after.length; i += 4) {
      if (after[i] !== before[i] || after[i + 1] !== before[i + 1] || after[i + 2] !== before[i + 2]) changed++;
    }
    return changed;
  },
  /** RGBA at canvas CSS pixel (x, y) of the last frame. */
  pixelAt(x: number, y: number): number[] {
    const gl = renderer.gl;
    const dpr = gl.drawingBufferWidth / (canvas.clientWidth || gl.drawingBufferWidth);
    const out = new Uint8Array(4);
    gl.readPixels(
      Math.floor(x * dpr),
      gl.drawingBufferHeight - 1 - Math.floor(y * dpr),
      1,
      1,
      gl.RGBA,
      gl.UNSIGNED_BYTE,
      out,
    );
    return Array.from(out);
  },
  /** Canvas CSS position of posed vertex v of instance i, primitive p, and its eye distance. */
  projectVertex(instance: number, primitive: number, v: number): { x: number; y: number } {
    const { doc, runtime } = need();
    const prim = doc.meshes[doc.instances[instance].mesh].primitives[primitive];
    const positions = new Float32Array(3 * prim.vertexCount);
    runtime.skinPrimitive(instance, primitive, positions, null);
    return harness.project([positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]]);
  },
  project(p: [number, number, number]): { x: number; y: number } {
    const m = renderer.camera.viewProjection;
    const w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
    const x = (m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12]) / w;
    const y = (m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13]) / w;
    return { x: ((x + 1) / 2) * canvas.clientWidth, y: ((1 - y) / 2) * canvas.clientHeight };
  },
  skinWeightsOf(instance: number, primitive: number, bone: string): number[] {
    const { doc } = need();
    const inst = doc.instances[instance];
    const skin = doc.skins[inst.skin];
    const j = skin.joints.indexOf(bone);
    const w = doc.meshes[inst.mesh].primitives[primitive].skin!;
    const out: number[] = [];
    for (let v = 0; v < w.weights.length / w.influences; v++) {
      let sum = 0;
      for (let k = 0; k < w.influences; k++)
        if (w.joints[v * w.influences + k] === j) sum += w.weights[v * w.influences + k];
      out.push(sum);
    }
    return out;
  },
  pick(x: number, y: number): MeshHit | null {
    return renderer.pick(x, y, need().runtime);
  },
  /**
   * Paints every vertex of instance 0's first primitive fully onto joint `joint`, as the editor would:
   * new weight arrays in a new document (skin data is immutable), a new runtime, then the re-upload.
   */
  paintAll(joint: number): void {
    const { doc: old, runtime: oldRuntime } = need();
    const instance = old.instances[0];
    const primitive = old.meshes[instance.mesh].primitives[0];
    const skin = primitive.skin!;
    const joints = new Uint16Array(skin.joints.length);
    const weights = new Float32Array(skin.weights.length);
    for (let v = 0; v < primitive.vertexCount; v++) {
      joints[v * skin.influences] = joint;
      weights[v * skin.influences] = 1;
    }
    const mesh = {
      ...old.meshes[instance.mesh],
      primitives: [
        { ...primitive, skin: { ...skin, joints, weights } },
        ...old.meshes[instance.mesh].primitives.slice(1),
      ],
    };
    doc = { ...old, meshes: old.meshes.map((m, i) => (i === instance.mesh ? mesh : m)) };
    runtime = new RigRuntime(doc);
    // Keep the pose.
    runtime.pose.translations.set(oldRuntime.pose.translations);
    runtime.pose.rotations.set(oldRuntime.pose.rotations);
    runtime.pose.scales.set(oldRuntime.pose.scales);
    runtime.pose.computeWorld();
    renderer.updateSkinWeights(instance.mesh, 0, 0, primitive.vertexCount, doc);
  },
  /**
   * Shows an edited copy of the document through setDocument, as the editor does after a command, and
   * returns what the renderer uploaded for it: `rename` renames the first joint (nothing to upload),
   * `weights` gives the first primitive new weight arrays (its weights only), `geometry` new positions.
   */
  edit(kind: 'rename' | 'weights' | 'geometry'): { before: SyncCounts; after: SyncCounts } {
    const { doc: old, runtime: oldRuntime } = need();
    const before = renderer.uploadCounts();
    let next: RigDocument;
    if (kind === 'rename') {
      const from = old.skins[0].joints[0];
      const to = `${from}-renamed`;
      const rename = (name: string) => (name === from ? to : name);
      next = {
        ...old,
        skeleton: { bones: old.skeleton.bones.map((b) => (b.name === from ? { ...b, name: to } : b)) },
        skins: old.skins.map((skin) => ({ ...skin, joints: skin.joints.map(rename) })),
        instances: old.instances.map((i) => (i.node === from ? { ...i, node: to } : i)),
        clips: old.clips.map((c) => ({ ...c, tracks: c.tracks.map((t) => ({ ...t, target: rename(t.target) })) })),
      };
    } else {
      const instance = old.instances[0];
      const primitive = old.meshes[instance.mesh].primitives[0];
      const skin = primitive.skin!;
      // New weights: everything on the skin's first joint, so a stale GPU copy would draw another shape.
      const joints = new Uint16Array(skin.joints.length);
      const weights = new Float32Array(skin.weights.length);
      for (let v = 0; v < primitive.vertexCount; v++) weights[v * skin.influences] = 1;
      const changed =
        kind === 'weights'
          ? { ...primitive, skin: { ...skin, joints, weights } }
          : { ...primitive, positions: primitive.positions.slice() };
      const mesh = {
        ...old.meshes[instance.mesh],
        primitives: [changed, ...old.meshes[instance.mesh].primitives.slice(1)],
      };
      next = { ...old, meshes: old.meshes.map((m, i) => (i === instance.mesh ? mesh : m)) };
    }
    doc = next;
    runtime = new RigRuntime(next);
    runtime.pose.rotations.set(oldRuntime.pose.rotations);
    runtime.pose.translations.set(oldRuntime.pose.translations);
    runtime.pose.computeWorld();
    renderer.setDocument(next);
    return { before, after: renderer.uploadCounts() };
  },
  /** A stroke (paintAll's weights, uploaded as a draft) that is then cancelled: the document goes back. */
  paintAndCancel(joint: number): void {
    const { doc: old, runtime: oldRuntime } = need();
    harness.paintAll(joint);
    doc = old;
    runtime = oldRuntime;
    renderer.setDocument(old);
  },
  frameBones(names: string[]): boolean {
    return renderer.frameBones(names, need().runtime);
  },
  pickBone(x: number, y: number): string | null {
    return renderer.pickBone(x, y, need().runtime);
  },
  /** Loses and restores the WebGL context, then draws again. */
  async loseContext(): Promise<void> {
    const ext = renderer.gl.getExtension('WEBGL_lose_context');
    if (!ext) throw new Error('WEBGL_lose_context unavailable');
    const restored = new Promise<void>((resolve) =>
      canvas.addEventListener('webglcontextrestored', () => resolve(), { once: true }),
    );
    ext.loseContext();
    await new Promise((r) => setTimeout(r, 50));
    ext.restoreContext();
    await restored;
  },
  glError(): number {
    return renderer.gl.getError();
  },
};

declare global {
  interface Window {
    harness: typeof harness;
  }
}
// The first instance stays: when other packages change during a test run, Vite hot-updates this module
// (accepted below, ignored) instead of reloading the page under the test.
if (!window.harness) {
  window.harness = harness;
  Object.assign(window, { renderer, state: () => ({ doc, runtime }) }); // for debugging from the console
  document.title = 'renderer harness ready';
}
import.meta.hot?.accept(() => {});
