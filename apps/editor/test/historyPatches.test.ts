// The history keeps old weights edits as the vertices they changed: undo and redo through them give the same
// weights as the whole states did, and the memory they hold is bounded.
import { describe, expect, it } from 'vitest';
import type { SkinWeights } from '@bonework/skeleton';
import { renameBoneCommand } from '../src/commands/boneCommands';
import { setSkinWeightsIn } from '../src/commands/paintCommands';
import { editStateOf } from '../src/model/editState';
import { EMPTY_HISTORY, record, WHOLE_STEPS } from '../src/store/history';
import { createEditorStore } from '../src/store/store';
import { makeRig } from './fixtures';

const skinOf = (store: ReturnType<typeof createEditorStore>) => store.getState().edit.rig.meshes[0].primitives[0].skin!;
const copy = (s: SkinWeights): SkinWeights => ({
  influences: s.influences,
  joints: s.joints.slice(),
  weights: s.weights.slice(),
});

/** Moves weight on one vertex from its first influence to its second (a different vertex each step). */
function stroke(skin: SkinWeights, step: number): SkinWeights {
  const next = copy(skin);
  const v = step % (skin.weights.length / 4);
  const moved = 0.01 * (1 + (step % 7));
  next.weights[4 * v] -= moved;
  next.weights[4 * v + 1] += moved;
  return next;
}

describe('history of weights edits', () => {
  it('undo all the way back and redo all the way forward give every intermediate weight exactly', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    const seen = [copy(skinOf(store))];
    for (let i = 0; i < 12; i++) {
      const after = stroke(skinOf(store), i);
      store.getState().run({ label: `stroke ${i}`, apply: (s) => setSkinWeightsIn(s, 0, 0, after) });
      if (i === 5) store.getState().run(renameBoneCommand('Leg', 'Thigh')); // a whole-state step between them
      seen.push(copy(after));
    }
    const past = store.getState().history.past;
    expect(past).toHaveLength(13);
    // All but the newest steps keep only what they changed: one vertex each.
    const patches = past.filter((e) => e.patch);
    expect(patches).toHaveLength(13 - WHOLE_STEPS - 1); // the rename stays whole
    for (const e of patches) expect(e.patch!.vertices).toHaveLength(1);

    for (let i = 12; i >= 0; i--) {
      const skin = skinOf(store);
      expect(Array.from(skin.weights)).toEqual(Array.from(seen[i].weights));
      expect(Array.from(skin.joints)).toEqual(Array.from(seen[i].joints));
      if (i === 6) {
        expect(store.getState().edit.rig.skeleton.bones.some((b) => b.name === 'Thigh')).toBe(true);
        store.getState().undo(); // the rename
        expect(Array.from(skinOf(store).weights)).toEqual(Array.from(skin.weights));
      }
      store.getState().undo();
    }
    expect(store.getState().history.past).toHaveLength(0);
    expect(store.getState().edit.rig.skeleton.bones.some((b) => b.name === 'Leg')).toBe(true);
    for (let i = 1; i <= 12; i++) {
      store.getState().redo();
      if (i === 6) store.getState().redo(); // the rename
      expect(Array.from(skinOf(store).weights)).toEqual(Array.from(seen[i].weights));
    }
    expect(store.getState().history.future).toHaveLength(0);
  });

  it('the newest steps undo to the very arrays they replaced', () => {
    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    const first = skinOf(store);
    store.getState().run({ label: 'stroke', apply: (s) => setSkinWeightsIn(s, 0, 0, stroke(first, 0)) });
    store.getState().undo();
    expect(skinOf(store)).toBe(first);
  });

  it('drops the oldest steps beyond the byte limit and says so', () => {
    let state = editStateOf(makeRig());
    let history = EMPTY_HISTORY;
    for (let i = 0; i < 20; i++) {
      const after = setSkinWeightsIn(state, 0, 0, stroke(state.rig.meshes[0].primitives[0].skin!, i));
      // One changed vertex costs 4 + 2 × 4 × (2 + 4) = 52 bytes: a limit of 300 keeps five patches.
      history = record(history, { label: `stroke ${i}`, before: state, after }, 200, 300);
      state = after;
    }
    expect(history.past.filter((e) => e.patch)).toHaveLength(5);
    expect(history.past).toHaveLength(5 + WHOLE_STEPS);
    expect(history.dropped).toBe(1);

    const store = createEditorStore();
    store.getState().load(makeRig(), null, null);
    for (let i = 0; i < 201; i++)
      store.getState().run({ label: `stroke ${i}`, apply: (s) => setSkinWeightsIn(s, 0, 0, stroke(skinOf(store), i)) });
    expect(store.getState().history.past).toHaveLength(200);
    expect(store.getState().status).toMatch(/oldest undo step was dropped/);
  });
});
