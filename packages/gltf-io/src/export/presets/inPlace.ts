// In-place clips: the hips keep their height and lose their travel over the ground (x and z held at the
// first key), so an engine's character controller moves the character, not the clip.
import { humanoidRoles, type RigDocument } from '@bonework/skeleton';

export function clipsInPlace(doc: RigDocument, warn: (message: string) => void): RigDocument {
  const hips = humanoidRoles(doc.skeleton).get('hips');
  if (!hips) {
    warn('in-place clips: no bone reads as the hips; clips left as they are');
    return doc;
  }
  const name = doc.skeleton.bones[hips.bone].name;
  const clips = doc.clips.map((clip) => {
    if (!clip.tracks.some((t) => t.target === name && t.path === 'translation')) return clip;
    const tracks = clip.tracks.map((track) => {
      if (track.target !== name || track.path !== 'translation') return track;
      const cubic = track.interpolation === 'CUBICSPLINE';
      const values = track.values.slice();
      const [x, z] = cubic ? [values[3], values[5]] : [values[0], values[2]];
      for (let i = 0; i < values.length; i += 3) {
        // Cubic tangents (the in and out triples) of x and z become 0, values hold the first key.
        const tangent = cubic && (i / 3) % 3 !== 1;
        values[i] = tangent ? 0 : x;
        values[i + 2] = tangent ? 0 : z;
      }
      return { ...track, values };
    });
    return { ...clip, tracks };
  });
  return { ...doc, clips };
}
