// Key times the Khronos validator reports as errors but that are plainly repairable: keyframes before 0 s and
// keyframes at the time of the one before. Three.js plays such files; the rig model needs strictly increasing
// times (a step key written as two keys at one time would break sampling), and an export must validate. The
// preflight has already refused times that are not finite or go back.
import type { Document } from '@gltf-transform/core';

/** The repaired key times per input accessor, and a warning for each change. */
export interface KeyTimeRepairs<K> {
  readonly times: ReadonlyMap<K, Float32Array<ArrayBuffer>>;
  readonly warnings: readonly string[];
}

/**
 * Plans the repairs: an animation whose first key is before 0 s is shifted as a whole (every sampler by the
 * same amount, so that its channels stay in step) to start at 0; then a key at the time of the one before
 * moves to the next float32 after it, which keeps a step (two keys at one time) a step for any renderer.
 * `animations[a][s]` is the input accessor of sampler s of animation a; an accessor shared by several
 * samplers is repaired once, with the shift of the first animation that uses it.
 */
export function planKeyTimeRepairs<K>(
  animations: readonly (readonly K[])[],
  timesOf: (input: K) => ArrayLike<number>,
): KeyTimeRepairs<K> {
  const times = new Map<K, Float32Array<ArrayBuffer>>();
  const warnings: string[] = [];
  const done = new Set<K>();
  animations.forEach((inputs, a) => {
    let first = Infinity;
    for (const input of inputs) if (!done.has(input)) first = Math.min(first, timesOf(input)[0] ?? Infinity);
    const shift = first < 0 ? -first : 0;
    if (shift > 0)
      warnings.push(
        `animations[${a}]: keyframes start at ${first} s, before 0 s; the clip was shifted ${shift} s later to start at 0`,
      );
    inputs.forEach((input, s) => {
      if (done.has(input)) return;
      done.add(input);
      const original = timesOf(input);
      const repaired = new Float32Array(original.length);
      let moved = 0;
      let firstMoved = -1;
      for (let k = 0; k < original.length; k++) {
        repaired[k] = original[k] + shift;
        if (k > 0 && !(repaired[k] > repaired[k - 1])) {
          repaired[k] = nextFloat32(repaired[k - 1]);
          moved++;
          if (firstMoved < 0) firstMoved = k;
        }
      }
      if (moved > 0)
        warnings.push(
          `animations[${a}].samplers[${s}].input: ${moved === 1 ? `keyframe ${firstMoved} was` : `${moved} keyframes (the first: keyframe ${firstMoved}) were`} at the time of the keyframe before; moved to the next representable time after it (${repaired[firstMoved]} s) so that times increase`,
        );
      if (shift > 0 || moved > 0) times.set(input, repaired);
    });
  });
  return { times, warnings };
}

/** Repairs the key times of a glTF-Transform Document in place (it is the importer's own copy); returns the warnings. */
export function repairDocumentKeyTimes(document: Document): readonly string[] {
  const animations = document
    .getRoot()
    .listAnimations()
    .map((animation) => animation.listSamplers().map((sampler) => sampler.getInput()!));
  const plan = planKeyTimeRepairs(animations, (input) => input.getArray() ?? []);
  for (const [input, times] of plan.times) input.setArray(times);
  return plan.warnings;
}

const scratch = new Float32Array(1);
const bits = new Uint32Array(scratch.buffer);

/** The smallest float32 above `x` (x finite and ≥ 0: times after the shift never are negative). */
export function nextFloat32(x: number): number {
  scratch[0] = x;
  if (scratch[0] === 0) return 2 ** -149;
  bits[0] += 1;
  return scratch[0];
}
