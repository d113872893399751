// Frame-time benchmark page for e2e/bench/render.bench.ts: the same model animated by our renderer or by
// three.js (the peer: WebGLRenderer, MeshLambertMaterial, AnimationMixer), on the same canvas size.
// `window.bench.setup(engine, model)` then `window.bench.run(frames)` → mean ms per frame.
import { importGltf } from '@bonework/gltf-io';
import { RigRuntime, type Clip, type RigDocument } from '@bonework/skeleton';
import { DEFAULT_VIEW, Renderer, type ViewState } from '@bonework/renderer';
import { OnionSkin } from '../../../apps/editor/src/viewport/onionSkin';
import type { OnionSkinOptions } from '../../../apps/editor/src/store/uiSlice';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { cylinder } from './synthetic';

type Engine = 'ours' | 'three';
/**
 * A model URL under /assets, "synthetic" for the 100k-vertex, 200-bone rig (swayed by hand), or "synthetic-50k"
 * (50k vertices, the same sway as a clip, so the onion skin can sample it at other times).
 */
type Model = string;

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const SYNTHETIC_BONES = 200;
let frame: ((t: number) => void) | null = null;
let gl: WebGLRenderingContext | WebGL2RenderingContext | null = null;

/** The synthetic rig's animation, the same for both engines: every bone sways about Z. */
function swayAngle(bone: number, t: number): number {
  return 0.004 * Math.sin(2 * t + bone * 0.1);
}

function syntheticDocument(): RigDocument {
  return cylinder({ bones: SYNTHETIC_BONES, segments: 100, rings: 999 });
}

/** 50k vertices, and the sway as a clip (a key every 0.1 s for 2 s). */
function synthetic50k(): RigDocument {
  const doc = cylinder({ bones: SYNTHETIC_BONES, segments: 100, rings: 499 });
  const times = Float32Array.from({ length: 21 }, (_, k) => k / 10);
  const tracks: Clip['tracks'] = Array.from({ length: SYNTHETIC_BONES - 1 }, (_, i) => {
    const values = new Float32Array(4 * times.length);
    times.forEach((t, k) => {
      const half = swayAngle(i + 1, t) / 2;
      values.set([0, 0, Math.sin(half), Math.cos(half)], 4 * k);
    });
    return { target: `B${i + 1}`, path: 'rotation', interpolation: 'LINEAR', times, values };
  });
  return { ...doc, clips: [{ name: 'Sway', duration: 2, tracks }] };
}

/** The onion skin the editor draws (viewport/onionSkin.ts) with `ghosts` on each side, or none. */
let onion: { skin: OnionSkin; options: OnionSkinOptions } | null = null;

async function setupOurs(model: Model, viewOverrides: Partial<ViewState>): Promise<void> {
  const doc =
    model === 'synthetic'
      ? syntheticDocument()
      : model === 'synthetic-50k'
        ? synthetic50k()
        : (await importGltf(new Uint8Array(await (await fetch(model)).arrayBuffer()))).document;
  const renderer = new Renderer(canvas, { antialias: false });
  const runtime = new RigRuntime(doc);
  renderer.setDocument(doc);
  await renderer.whenReady();
  runtime.evaluate(doc.clips.length ? 0 : null, 0);
  renderer.camera.frameAll(doc, runtime);
  const view: ViewState = {
    ...DEFAULT_VIEW,
    grid: false,
    bones: { ...DEFAULT_VIEW.bones, visible: false },
    ...viewOverrides,
  };
  const duration = doc.clips[0]?.duration ?? 1;
  const chain = Array.from({ length: SYNTHETIC_BONES }, (_, b) => runtime.layout.indexOf(`B${b}`));
  gl = renderer.gl;
  frame = (t) => {
    if (model === 'synthetic') {
      runtime.pose.resetToRest();
      const r = runtime.pose.rotations;
      for (let b = 1; b < SYNTHETIC_BONES; b++) {
        const half = swayAngle(b, t) / 2;
        const i = 4 * chain[b];
        r[i] = 0;
        r[i + 1] = 0;
        r[i + 2] = Math.sin(half);
        r[i + 3] = Math.cos(half);
      }
      runtime.pose.computeWorld();
    } else {
      runtime.evaluate(0, t % duration);
    }
    // While a clip plays the ghosts follow the playhead: sampled again every frame, as in the editor.
    const ghosts = onion
      ? onion.skin.update({ rig: doc, clip: 0, layers: [], time: t % duration, fps: 30, options: onion.options })
      : [];
    renderer.render(
      runtime,
      ghosts.length ? { ...view, onionSkin: { ghosts, bonesOnly: onion!.options.bonesOnly } } : view,
    );
  };
}

/** The synthetic document as a three.js SkinnedMesh, with its bones. */
function threeSynthetic(doc: RigDocument): { root: THREE.Object3D; bones: THREE.Bone[] } {
  const primitive = doc.meshes[0].primitives[0];
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(primitive.positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(primitive.normals!, 3));
  geometry.setAttribute('skinIndex', new THREE.BufferAttribute(primitive.skin!.joints, 4));
  geometry.setAttribute('skinWeight', new THREE.BufferAttribute(primitive.skin!.weights, 4));
  geometry.setIndex(new THREE.BufferAttribute(primitive.indices!, 1));
  const nodes = doc.skeleton.bones.map((b) => {
    const bone = new THREE.Bone();
    bone.name = b.name;
    bone.position.fromArray(b.rest.translation);
    bone.quaternion.fromArray(b.rest.rotation);
    bone.scale.fromArray(b.rest.scale);
    return bone;
  });
  doc.skeleton.bones.forEach((b, i) => b.parent >= 0 && nodes[b.parent].add(nodes[i]));
  const skin = doc.skins[0];
  const joints = skin.joints.map((name) => nodes[doc.skeleton.bones.findIndex((b) => b.name === name)]);
  const inverses = skin.joints.map((_, j) => new THREE.Matrix4().fromArray(skin.inverseBindMatrices, 16 * j));
  const mesh = new THREE.SkinnedMesh(geometry, new THREE.MeshLambertMaterial({ color: 0xcccccc }));
  const root = nodes[doc.skeleton.bones.findIndex((b) => b.parent < 0)];
  root.add(mesh);
  mesh.bind(new THREE.Skeleton(joints, inverses), new THREE.Matrix4());
  mesh.frustumCulled = false;
  return { root, bones: joints };
}

async function setupThree(model: Model): Promise<void> {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
  renderer.setPixelRatio(devicePixelRatio);
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.5));
  const light = new THREE.DirectionalLight(0xffffff, 2);
  light.position.set(1, 2, 3);
  scene.add(light);
  const camera = new THREE.PerspectiveCamera(45, canvas.clientWidth / canvas.clientHeight, 0.01, 1000);
  let mixer: THREE.AnimationMixer | null = null;
  let duration = 1;
  let sway: THREE.Bone[] = [];
  if (model === 'synthetic') {
    const { root, bones } = threeSynthetic(syntheticDocument());
    scene.add(root);
    sway = bones;
  } else {
    const gltf = await new GLTFLoader().parseAsync(await (await fetch(model)).arrayBuffer(), '');
    // A comparable material: Lambert with the file's base colour, texture and sidedness (GLTFLoader culls back
    // faces unless the material is double-sided, as glTF says and as ours does).
    gltf.scene.traverse((o) => {
      const mesh = o as THREE.Mesh;
      if (!mesh.isMesh) return;
      const old = mesh.material as THREE.MeshStandardMaterial;
      mesh.material = new THREE.MeshLambertMaterial({ color: old.color, map: old.map, side: old.side });
      mesh.frustumCulled = false;
    });
    scene.add(gltf.scene);
    mixer = new THREE.AnimationMixer(gltf.scene);
    const clip = gltf.animations[0];
    duration = clip.duration;
    mixer.clipAction(clip).play();
    mixer.setTime(0);
  }
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(scene, true);
  const centre = box.getCenter(new THREE.Vector3());
  const radius = box.getSize(new THREE.Vector3()).length() / 2;
  camera.position
    .copy(centre)
    .add(new THREE.Vector3(0.48, 0.3, 0.82).multiplyScalar(radius / Math.sin((camera.fov * Math.PI) / 360)));
  camera.near = radius * 0.01;
  camera.far = radius * 100;
  camera.lookAt(centre);
  camera.updateProjectionMatrix();
  gl = renderer.getContext();
  frame = (t) => {
    if (mixer) mixer.setTime(t % duration);
    for (let b = 1; b < sway.length; b++)
      sway[b].quaternion.setFromAxisAngle(new THREE.Vector3(0, 0, 1), swayAngle(b, t));
    renderer.render(scene, camera);
  };
}

const pixel = new Uint8Array(4);
/** Waits for the GPU (SwiftShader) to finish the frame: reading a pixel blocks until it is drawn. */
function finish(): void {
  gl!.readPixels(0, 0, 1, 1, gl!.RGBA, gl!.UNSIGNED_BYTE, pixel);
}

const bench = {
  /** `view` overrides our view (diagnostics, e.g. silhouette mode to separate shading cost). */
  async setup(engine: Engine, model: Model, view: Partial<ViewState> = {}): Promise<void> {
    await (engine === 'ours' ? setupOurs(model, view) : setupThree(model));
  },
  /** Onion skin on (`ghosts` on each side, every 2 frames; meshes or bones only) or off (0) for the next frames. */
  onionSkin(ghosts: number, bonesOnly: boolean): void {
    onion =
      ghosts > 0
        ? {
            skin: new OnionSkin(),
            options: {
              enabled: true,
              before: ghosts,
              after: ghosts,
              step: 2,
              bonesOnly,
              beforeColor: '#ff6a3d',
              afterColor: '#3da9ff',
            },
          }
        : null;
  },
  /** Mean milliseconds per animated frame (animation + draw + GPU finish), after a warm-up. */
  run(frames: number, start = 0): number {
    for (let i = 0; i < 5; i++) {
      frame!(start + i / 30);
      finish();
    }
    const begin = performance.now();
    for (let i = 0; i < frames; i++) {
      frame!(start + i / 30);
      finish();
    }
    return (performance.now() - begin) / frames;
  },
};

declare global {
  interface Window {
    bench: typeof bench;
  }
}
window.bench = bench;
document.title = 'renderer bench ready';
