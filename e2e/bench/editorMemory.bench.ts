// What the undo history holds after 200 paint strokes on a 100k-vertex mesh (4 influences): the heap after the
// strokes (and a GC) less the heap with the mesh loaded. Ours: the editor's history, which keeps the newest steps
// whole and older weights edits as the vertices they changed (apps/editor/src/store/skinPatch.ts). Peer, in the
// same run: the same history keeping every step whole (before and after states, each a full copy of the weights),
// which is what the editor did before. Both must undo back to the same weights. Target: ≤ 50 MB.
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { createSkeleton, skinFromRest, type RigDocument, type SkinWeights } from '@bonework/skeleton';
import type { Benchmark } from '../../scripts/bench-types';
import { setSkinWeightsIn } from '../../apps/editor/src/commands/paintCommands';
import { editStateOf, type EditState } from '../../apps/editor/src/model/editState';
import { EMPTY_HISTORY, record, undo, WHOLE_STEPS, type History } from '../../apps/editor/src/store/history';

setFlagsFromString('--expose-gc');
const gc = runInNewContext('gc') as () => void;

const SIDE = 317; // a 317 × 317 grid: 100,489 vertices
const STROKES = 200;
const BRUSH = 25; // a stroke changes a 25 × 25 patch of the grid: 625 vertices spread over 25 rows of indices

function gridDocument(): RigDocument {
  const n = SIDE * SIDE;
  const skeleton = createSkeleton(
    Array.from({ length: 10 }, (_, i) => ({ name: `b${i}`, parent: i ? `b${i - 1}` : null })),
  );
  const positions = new Float32Array(3 * n);
  const joints = new Uint16Array(4 * n);
  const weights = new Float32Array(4 * n);
  for (let v = 0; v < n; v++) {
    positions.set([v % SIDE, Math.floor(v / SIDE), 0], 3 * v);
    joints.set([v % 10, (v + 1) % 10, (v + 2) % 10, (v + 3) % 10], 4 * v);
    weights.set([0.4, 0.3, 0.2, 0.1], 4 * v);
  }
  return {
    name: 'grid',
    skeleton,
    skins: [
      skinFromRest(
        skeleton,
        'skin',
        skeleton.bones.map((b) => b.name),
      ),
    ],
    meshes: [
      {
        name: 'grid',
        primitives: [
          {
            vertexCount: n,
            positions,
            normals: null,
            uvs: null,
            indices: null,
            skin: { influences: 4, joints, weights },
            morphTargets: [],
            material: -1,
          },
        ],
        morphWeights: [],
      },
    ],
    instances: [{ node: 'b0', mesh: 0, skin: 0, morphWeights: null }],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'scene', roots: ['b0'] }],
    scene: 0,
  };
}

/** A stroke as the paint core commits it: new arrays, a patch of the grid moved toward the first influence. */
function stroke(skin: SkinWeights, k: number): SkinWeights {
  const joints = skin.joints.slice();
  const weights = skin.weights.slice();
  const x0 = (k * 37) % (SIDE - BRUSH);
  const y0 = (k * 91) % (SIDE - BRUSH);
  for (let y = y0; y < y0 + BRUSH; y++)
    for (let x = x0; x < x0 + BRUSH; x++) {
      const v = 4 * (y * SIDE + x);
      const moved = 0.5 * weights[v + 1];
      weights[v] += moved;
      weights[v + 1] -= moved;
    }
  return { influences: 4, joints, weights };
}

function heap(): number {
  gc();
  gc();
  return process.memoryUsage().heapUsed + process.memoryUsage().arrayBuffers;
}

/** Heap held by the history after the strokes (MB), and the weights undo comes back to. */
function measure(whole: number): { mb: number; back: Float32Array } {
  let state: EditState = editStateOf(gridDocument());
  const original = state.rig.meshes[0].primitives[0].skin!.weights;
  const loaded = heap();
  let history: History = EMPTY_HISTORY;
  for (let k = 0; k < STROKES; k++) {
    const after = setSkinWeightsIn(state, 0, 0, stroke(state.rig.meshes[0].primitives[0].skin!, k));
    history = record(history, { label: 'Paint stroke', before: state, after }, 200, Infinity, whole);
    state = after;
  }
  // The current document's own weights are the mesh's, not the history's: count a single copy of them once.
  const held = heap() - loaded;
  for (let r = undo(history, state); r; r = undo(r.history, r.state)) state = r.state;
  const back = state.rig.meshes[0].primitives[0].skin!.weights;
  if (back.some((w, i) => w !== original[i])) throw new Error('undo did not come back to the original weights');
  return { mb: held / 2 ** 20, back };
}

export const benchmarks: Benchmark[] = [
  {
    name: 'editor.memory.paint-100k',
    run() {
      const peer = measure(Infinity);
      const ours = measure(WHOLE_STEPS);
      if (ours.back.some((w, i) => w !== peer.back[i])) throw new Error('ours and the peer undo to different weights');
      return {
        ours: ours.mb,
        peer: peer.mb,
        unit: 'MB',
        higherIsBetter: false,
        note: `${SIDE * SIDE} vertices, ${STROKES} strokes of ${BRUSH * BRUSH} vertices; peer: every step whole (the editor before); target ≤ 50 MB`,
      };
    },
  },
];
