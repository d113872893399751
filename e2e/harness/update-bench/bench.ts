// editor.update benchmark page (e2e/bench/editorUpdate.bench.ts): what an edit costs after the command itself,
// on a 100k-vertex / 100-bone skinned cylinder with a 1,024² texture. Ours: the incremental update the editor
// does (a new RigRuntime, renderer.setDocument keeping by identity what did not change, or the painted range
// for a dab). Peer: the full rebuild (a new runtime, every mesh and image uploaded again). Both end with
// gl.finish(), so the GPU process's upload work is counted; the draw is not.
import { RigRuntime, type Primitive, type RigDocument, type Vec3 } from '@bonework/skeleton';
import { DEFAULT_VIEW, Renderer, type ViewState } from '@bonework/renderer';
import { cylinder } from '../renderer/synthetic';
import { emptyDocument } from '../../../apps/editor/src/model/editState';
import { SessionParts } from '../../../apps/editor/src/files/sessionParts';
import { RECORD_VERSION } from '../../../apps/editor/src/files/sessionRecord';
import { listKeys, writeRecords } from '../../../apps/editor/src/files/sessionStorage';

export type Edit = 'rename' | 'move-joint' | 'paint-dab' | 'autosave';

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const renderer = new Renderer(canvas, { antialias: false, preserveDrawingBuffer: true });
const EMPTY: RigDocument = emptyDocument('empty');
const VIEW: ViewState = { ...DEFAULT_VIEW, grid: false, bones: { ...DEFAULT_VIEW.bones, visible: false } };

async function texturePng(size: number): Promise<Uint8Array> {
  const surface = new OffscreenCanvas(size, size);
  const g = surface.getContext('2d')!;
  for (let y = 0; y < size; y += 64)
    for (let x = 0; x < size; x += 64) {
      g.fillStyle = `hsl(${(x + y) % 360} 60% 60%)`;
      g.fillRect(x, y, 64, 64);
    }
  return new Uint8Array(await (await surface.convertToBlob({ type: 'image/png' })).arrayBuffer());
}

async function baseDocument(): Promise<RigDocument> {
  const doc = cylinder({ bones: 100, segments: 100, rings: 999 });
  const primitive = doc.meshes[0].primitives[0];
  const uvs = new Float32Array(2 * primitive.vertexCount);
  for (let v = 0; v < primitive.vertexCount; v++) {
    uvs[2 * v] = Math.atan2(primitive.positions[3 * v], primitive.positions[3 * v + 2]) / (2 * Math.PI) + 0.5;
    uvs[2 * v + 1] = primitive.positions[3 * v + 1] / 2;
  }
  const textured: Primitive = { ...primitive, uvs, material: 0 };
  return {
    ...doc,
    meshes: [{ ...doc.meshes[0], primitives: [textured] }],
    materials: [{ name: 'checker', baseColorFactor: [1, 1, 1, 1], baseColorTexture: 0, doubleSided: false }],
    images: [{ name: 'checker', mimeType: 'image/png', data: await texturePng(1024) }],
  };
}

let serial = 0;

/** The document after one edit of `kind` (each call a new one, as every edit of a drag makes). */
function edited(doc: RigDocument, kind: Edit): { doc: RigDocument; range?: [number, number] } {
  serial++;
  if (kind === 'rename') {
    const from = doc.skeleton.bones[10].name;
    const to = `${from.replace(/~\d+$/, '')}~${serial}`;
    const rename = (name: string) => (name === from ? to : name);
    return {
      doc: {
        ...doc,
        skeleton: { bones: doc.skeleton.bones.map((b) => (b.name === from ? { ...b, name: to } : b)) },
        skins: doc.skins.map((skin) => ({ ...skin, joints: skin.joints.map(rename) })),
      },
    };
  }
  if (kind === 'move-joint') {
    const k = 50;
    const bones = doc.skeleton.bones.map((b, i) =>
      i === k ? { ...b, rest: { ...b.rest, translation: [1e-4 * (serial % 7), b.rest.translation[1], 0] as Vec3 } } : b,
    );
    return { doc: { ...doc, skeleton: { bones } } };
  }
  // A dab: new weight arrays (painting never edits them in place) with ~2,000 vertices changed.
  const primitive = doc.meshes[0].primitives[0];
  const skin = primitive.skin!;
  const weights = skin.weights.slice();
  const first = 40_000 + (serial % 10) * 100;
  const count = 2_000;
  for (let v = first; v < first + count; v++) {
    const w = 0.5 + 0.001 * (serial % 10);
    weights[v * skin.influences] = w;
    weights[v * skin.influences + 1] = 1 - w;
  }
  const painted: Primitive = { ...primitive, skin: { ...skin, weights } };
  return { doc: { ...doc, meshes: [{ ...doc.meshes[0], primitives: [painted] }] }, range: [first, count] };
}

let doc: RigDocument = EMPTY;
let runtime: RigRuntime | null = null;

/** The editor's update after an edit. */
function ours(next: { doc: RigDocument; range?: [number, number] }): void {
  runtime = new RigRuntime(next.doc);
  if (next.range) renderer.updateSkinWeights(0, 0, next.range[0], next.range[1], next.doc);
  else renderer.setDocument(next.doc);
  doc = next.doc;
  renderer.gl.finish();
}

/** A full rebuild: every mesh and image uploaded again, the image decoded again. */
async function peer(next: { doc: RigDocument }): Promise<void> {
  renderer.setDocument(EMPTY);
  runtime = new RigRuntime(next.doc);
  renderer.setDocument(next.doc);
  await renderer.whenReady();
  doc = next.doc;
  renderer.gl.finish();
}

function pixels(): Uint8Array {
  runtime!.evaluate(null, 0);
  renderer.render(runtime!, VIEW);
  const gl = renderer.gl;
  const out = new Uint8Array(4 * gl.drawingBufferWidth * gl.drawingBufferHeight);
  gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return out;
}

/** What this page knows is in storage (as the editor's autosave keeps it). */
let parts = new SessionParts();

/** The autosave write of `next`, as the editor's saveSession does it: only the parts not yet stored. */
async function save(next: RigDocument, known: SessionParts): Promise<void> {
  const split = known.split({ rig: next, pose: {} });
  const document = { version: RECORD_VERSION, edit: split.edit, dirty: true, savedAt: Date.now() };
  await writeRecords({ ...split.put, document }, split.remove);
  known.committed(split);
}

/** The autosave of a renamed document: ours writes what changed, the peer every mesh, image and clip again. */
async function autosaveRun(batches: number, perBatch: number) {
  const oursMs: number[] = [];
  const peerMs: number[] = [];
  await save(doc, parts);
  for (let b = 0; b < batches; b++) {
    for (let i = 0; i < perBatch; i++) {
      doc = edited(doc, 'rename').doc;
      const t0 = performance.now();
      await save(doc, parts);
      oursMs.push(performance.now() - t0);
    }
    for (let i = 0; i < Math.max(1, perBatch >> 2); i++) {
      doc = edited(doc, 'rename').doc;
      // A writer that knows nothing is stored: every part again (the old ones deleted in the same transaction).
      const full = new SessionParts(await listKeys('part:'));
      const t0 = performance.now();
      await save(doc, full);
      peerMs.push(performance.now() - t0);
      parts = full;
    }
  }
  // Both left storage holding the same document: one mesh, one image, no orphans.
  const stored = await listKeys('part:');
  return {
    oursMs,
    peerMs,
    differing: stored.length === doc.meshes.length + doc.images.length + doc.clips.length ? 0 : 1,
  };
}

const median = (values: number[]) => values.slice().sort((a, b) => a - b)[values.length >> 1];

const bench = {
  async setup(): Promise<void> {
    await peer({ doc: await baseDocument() });
    runtime!.evaluate(null, 0);
    renderer.camera.frameAll(doc, runtime);
  },
  /** Interleaved batches of ours and the peer's update for `kind`; medians in ms and a check that both draw alike. */
  async run(kind: Edit, batches: number, perBatch: number) {
    if (kind === 'autosave') {
      const r = await autosaveRun(batches, perBatch);
      return {
        ours: median(r.oursMs),
        peer: median(r.peerMs),
        samples: [r.oursMs.length, r.peerMs.length],
        differing: r.differing,
        lit: 1,
        vertices: doc.meshes[0].primitives[0].vertexCount,
        bones: doc.skeleton.bones.length,
      };
    }
    const oursMs: number[] = [];
    const peerMs: number[] = [];
    for (let b = 0; b < batches; b++) {
      for (let i = 0; i < perBatch; i++) {
        const next = edited(doc, kind);
        const t0 = performance.now();
        ours(next);
        oursMs.push(performance.now() - t0);
      }
      for (let i = 0; i < Math.max(1, perBatch >> 2); i++) {
        const next = edited(doc, kind);
        const t0 = performance.now();
        await peer(next);
        peerMs.push(performance.now() - t0);
      }
    }
    // The same document drawn after our update and after a full rebuild: the same picture.
    const next = edited(doc, kind);
    ours(next);
    const incremental = pixels();
    await peer({ doc: next.doc });
    const rebuilt = pixels();
    let differing = 0;
    for (let i = 0; i < rebuilt.length; i += 4)
      if (Math.abs(rebuilt[i] - incremental[i]) + Math.abs(rebuilt[i + 1] - incremental[i + 1]) > 2) differing++;
    const lit = rebuilt.filter((_, i) => i % 4 === 0 && rebuilt[i] > 40).length;
    return {
      ours: median(oursMs),
      peer: median(peerMs),
      samples: [oursMs.length, peerMs.length],
      differing,
      lit,
      vertices: doc.meshes[0].primitives[0].vertexCount,
      bones: doc.skeleton.bones.length,
    };
  },
};

declare global {
  interface Window {
    updateBench: typeof bench;
  }
}
window.updateBench = bench;
document.title = 'update bench ready';
