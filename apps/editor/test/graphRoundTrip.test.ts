// Issue 18 §1's round trip on a real Khronos model: CesiumMan imported, edited as the graph editor edits (a
// rotation key's Euler Z turned by 20° through the curve's own write-back, a location key's out handle dragged,
// which makes its track CUBICSPLINE), exported, imported again. Every key (time, value, tangents) untouched
// by the edits comes back within 1e-6 of the original file, every edited one within 1e-5 of the edit; three.js
// reads the edited rotation back as the Euler angles that were set.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Euler, Quaternion } from 'three';
import { findTrack, keyedTrack, trackComponents, type Clip, type Track } from '@bonework/skeleton';
import { exportGltf, importGltf } from '@bonework/gltf-io';
import { dragHandleCommand } from '../src/commands/handleCommands';
import { editKeyCommand } from '../src/commands/keyToolCommands';
import { editStateOf } from '../src/model/editState';
import { channelCurves, keyValueWith } from '../src/timeline/graphCurves';

const ASSETS = fileURLToPath(new URL('../../../../shared/assets/gltf/', import.meta.url));

/** Per value element of a track, the key it belongs to (CUBICSPLINE keeps in-tangent, value, out-tangent). */
function keyOfElement(track: Track): (i: number) => number {
  const stride = trackComponents(track) * (track.interpolation === 'CUBICSPLINE' ? 3 : 1);
  return (i) => Math.floor(i / stride);
}

function worst(a: ArrayLike<number>, b: ArrayLike<number>, pick: (i: number) => boolean): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) if (pick(i)) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

describe('graph editor round trip (CesiumMan): import → edit → export → import', () => {
  it('keeps every untouched key to 1e-6 and every edited one to 1e-5', async () => {
    const bytes = new Uint8Array(readFileSync(ASSETS + 'CesiumMan/glTF-Binary/CesiumMan.glb'));
    const { document, source } = await importGltf(bytes);
    const clip: Clip = document.clips[0];
    const rotated = clip.tracks.findIndex((t) => t.path === 'rotation' && t.times.length > 10);
    const moved = clip.tracks.findIndex((t) => t.path === 'translation' && t.times.length > 10);
    expect(rotated).toBeGreaterThanOrEqual(0);
    expect(moved).toBeGreaterThanOrEqual(0);
    const rTrack = clip.tracks[rotated];
    const mTrack = clip.tracks[moved];

    // The rotation key edited as its Euler Z curve shows it, +20°.
    const rKey = 5;
    const curves = channelCurves(clip, new Set([rTrack.target]), 24).filter((c) => c.path === 'rotation');
    const shown = curves.map((c) => c.keys[rKey].value);
    const target = shown[2] + 20;
    const rValue = keyValueWith('rotation', keyedTrack(rTrack).keys[rKey].value, shown, 2, target);
    // The location key's out handle: a slope of its own per axis (units per second).
    const mKey = 4;
    const slope = [0.3, -0.2, 0.1];

    let s = editStateOf(document);
    s = editKeyCommand(0, { track: rotated, key: rKey }, rValue, 0).apply(s);
    s = dragHandleCommand(0, { track: moved, key: mKey }, 'out', slope, true).apply(s);
    const edited = s.rig.clips[0];
    expect(edited.tracks[moved].interpolation).toBe('CUBICSPLINE');

    const out = await exportGltf(s.rig, source, { format: 'glb' });
    if (out.format !== 'glb') throw new Error('asked for a GLB');
    const back = (await importGltf(out.glb)).document.clips[0];
    expect(back.tracks.length).toBe(clip.tracks.length);

    for (const [i, original] of clip.tracks.entries()) {
      const j = findTrack(back, original.target, original.path);
      expect(j, `${original.target} ${original.path}`).toBeGreaterThanOrEqual(0);
      const read = back.tracks[j];
      const now = edited.tracks[i];
      expect(read.interpolation).toBe(now.interpolation);
      expect(worst(read.times, original.times, () => true)).toBeLessThanOrEqual(1e-6);
      const keyOf = keyOfElement(now);
      // The handle drag changes the dragged key and the segment it leaves (the next key's in-tangent).
      const editedKeys = i === rotated ? [rKey] : i === moved ? [mKey, mKey + 1] : [];
      const isEdited = (e: number) => editedKeys.includes(keyOf(e));
      expect(read.values.length).toBe(now.values.length);
      expect(worst(read.values, now.values, isEdited)).toBeLessThanOrEqual(1e-5);
      // Untouched keys, against the original file (not only our edited copy).
      const before = keyedTrack(original).keys;
      const after = keyedTrack(read).keys;
      after.forEach((k, n) => {
        if (editedKeys.includes(n)) return;
        expect(
          worst(k.value, before[n].value, () => true),
          `${original.target} ${original.path} key ${n}`,
        ).toBeLessThanOrEqual(1e-6);
      });
    }

    // three.js's own Euler (Blender's XYZ is three's 'ZYX' order) reads the rotation that was set.
    const q = keyedTrack(back.tracks[findTrack(back, rTrack.target, 'rotation')]).keys[rKey].value;
    const euler = new Euler().setFromQuaternion(new Quaternion(q[0], q[1], q[2], q[3]), 'ZYX');
    const deg = (r: number) => (r * 180) / Math.PI;
    const unwrap = (a: number, near: number) => a - 360 * Math.round((a - near) / 360);
    expect(unwrap(deg(euler.z), target)).toBeCloseTo(target, 3);
    expect(unwrap(deg(euler.x), shown[0])).toBeCloseTo(shown[0], 3);
    expect(unwrap(deg(euler.y), shown[1])).toBeCloseTo(shown[1], 3);
    // The dragged handle is written as glTF says: a CUBICSPLINE out-tangent is the slope per second.
    const written = back.tracks[findTrack(back, mTrack.target, 'translation')];
    const out3 = Array.from(written.values.subarray(mKey * 9 + 6, mKey * 9 + 9));
    out3.forEach((m, axis) => expect(m).toBeCloseTo(slope[axis], 5));
  });
});
