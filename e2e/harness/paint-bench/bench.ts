// Weight-painting frame-rate page for e2e/bench/paint.bench.ts: a 50k-vertex skinned tube drawn with its
// heat-map, and a stroke of dabs through the editor's path (apps/editor/src/paint/paintViewport.ts):
// renderer.pick → paint `dab` → renderer.updateSkinWeights of the changed range → render.
// `window.paintBench.run(dabs)` → frames per second and the median pick + dab + upload time.
import { DEFAULT_VIEW, Renderer, type ViewState } from '@bonework/renderer';
import {
  RigRuntime,
  beginStroke,
  buildPaintSurface,
  dab,
  endStroke,
  paintableFromSkin,
  type Brush,
  type RigDocument,
} from '@bonework/skeleton';
import { cylinder } from '../renderer/synthetic';

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const BONES = 20;
const PAINTED = 'B10';
/** Brush radius in CSS pixels, turned into world units at the hit depth as the editor does. */
const RADIUS_PX = 30;

/** 100 segments × 500 rings + caps: 50,202 vertices, 20 bones along a tube of height 2. */
function document50k(): RigDocument {
  return cylinder({ bones: BONES, segments: 100, rings: 499 });
}

const pixel = new Uint8Array(4);

const bench = {
  run(dabs: number): { fps: number; dabMedianMs: number; hits: number; changed: number; vertices: number } {
    const doc = document50k();
    const renderer = new Renderer(canvas, { antialias: false });
    const runtime = new RigRuntime(doc);
    renderer.setDocument(doc);
    runtime.evaluate(null, 0);
    // A slight bend, so the painted surface is a posed one.
    const r = runtime.pose.rotations;
    const i = 4 * runtime.layout.indexOf(PAINTED);
    r[i + 2] = Math.sin(0.15);
    r[i + 3] = Math.cos(0.15);
    runtime.pose.computeWorld();
    renderer.camera.frameAll(doc, runtime);
    const view: ViewState = {
      ...DEFAULT_VIEW,
      grid: false,
      bones: { ...DEFAULT_VIEW.bones, visible: false },
      weights: { mode: 'bone', bone: PAINTED },
    };
    const gl = renderer.gl;
    const finish = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    renderer.render(runtime, view);
    finish();

    // The stroke's start, as paintViewport.begin: the posed surface and a draft document with `live`.
    const primitive = doc.meshes[0].primitives[0];
    const skin = primitive.skin!;
    const posed = new Float32Array(primitive.positions.length);
    runtime.skinPrimitive(0, 0, posed, null, 'linear');
    const surface = buildPaintSurface(posed, primitive.indices);
    const joint = doc.skins[0].joints.indexOf(PAINTED);
    const stroke = beginStroke(
      paintableFromSkin(skin),
      { joint, locks: null, autoNormalize: true, mirror: null, filter: null },
      skin,
    );
    const draft: RigDocument = {
      ...doc,
      meshes: [{ ...doc.meshes[0], primitives: [{ ...primitive, skin: stroke.live }] }],
    };

    const worldPerPixel = (distance: number) =>
      (2 * distance * Math.tan(renderer.camera.fov / 2)) / Math.max(1, canvas.clientHeight);
    const brush = (distance: number): Brush => ({
      tool: 'draw',
      blend: 'add',
      weight: 1,
      radius: RADIUS_PX * worldPerPixel(distance),
      strength: 0.3,
      falloff: 'smooth',
    });

    // Down the middle of the tube's picture with a sideways wiggle, like a hand stroke.
    const w = canvas.clientWidth,
      h = canvas.clientHeight;
    const dabTimes: number[] = [];
    let hits = 0;
    const start = performance.now();
    for (let k = 0; k < dabs; k++) {
      const s = k / Math.max(1, dabs - 1);
      const x = w / 2 + 4 * Math.sin(12 * s);
      const y = h * (0.2 + 0.6 * s);
      const t0 = performance.now();
      const hit = renderer.pick(x, y, runtime);
      if (hit) {
        const { first, end } = dab(stroke, surface, brush(hit.distance), hit.point);
        if (end > first) renderer.updateSkinWeights(0, 0, first, end - first, draft);
        hits++;
      }
      dabTimes.push(performance.now() - t0);
      renderer.render(runtime, view);
      finish();
    }
    const seconds = (performance.now() - start) / 1000;
    const result = endStroke(stroke);
    dabTimes.sort((a, b) => a - b);
    renderer.dispose();
    return {
      fps: dabs / seconds,
      dabMedianMs: dabTimes[dabTimes.length >> 1],
      hits,
      changed: result.end - result.first,
      vertices: primitive.vertexCount,
    };
  },
};

declare global {
  interface Window {
    paintBench: typeof bench;
  }
}
window.paintBench = bench;
document.title = 'paint bench ready';
