// The viewport's spring preview: while playing, the marked chain swings away from the clip's pose (gravity
// pulls a level tail down, as the closed form says it must) and the document is untouched; paused, the pose
// is the clip's alone and the swing starts over.
import { describe, expect, it } from 'vitest';
import { edits, RigRuntime, templateSkeleton } from '@bonework/skeleton';
import { emptyDocument } from '../src/model/editState';
import { SpringPreview } from '../src/viewport/springPreview';

function rig() {
  let doc = { ...emptyDocument('Humanoid'), skeleton: templateSkeleton('humanoid') };
  doc = edits.addBone(doc, { name: 'Tail1', parent: 'Hips', head: [0, 0.9, -0.1] });
  doc = edits.addBone(doc, { name: 'Tail2', parent: 'Tail1', head: [0, 0.9, -0.4] });
  doc = edits.addBone(doc, { name: 'Tail3', parent: 'Tail2', head: [0, 0.9, -0.7] });
  return edits.addSpringChain(doc, { name: 'Tail', bones: ['Tail1', 'Tail2', 'Tail3'], stiffness: 0, gravityPower: 3 });
}

describe('spring preview', () => {
  it('swings the marked chain while playing, and only then', () => {
    const doc = rig();
    const runtime = new RigRuntime(doc);
    const preview = new SpringPreview();
    const tip = runtime.layout.indexOf('Tail3');
    const frame = (playing: boolean) => {
      runtime.evaluate(null, 0);
      runtime.pose.computeWorld();
      preview.update(runtime, doc.springChains, playing, 1 / 60);
      return runtime.pose.worldMatrix(tip)[13];
    };
    const level = frame(false);
    expect(level).toBeCloseTo(0.9, 5);
    let y = level;
    for (let i = 0; i < 60; i++) y = frame(true);
    expect(y).toBeLessThan(level - 0.1); // the level tail has fallen
    expect(frame(false)).toBeCloseTo(level, 6); // paused: the clip's pose alone
    expect(frame(true)).toBeCloseTo(level, 6); // and playing again starts from it
    expect(doc.springChains![0].bones).toEqual(['Tail1', 'Tail2', 'Tail3']);
  });
});
