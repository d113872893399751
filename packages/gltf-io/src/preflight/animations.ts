// Animations: channels point at samplers and nodes that exist, keyframe times are finite and never go back,
// and each sampler has exactly the outputs its interpolation and target need.
import { firstNonFinite, readAccessor, type AccessorLayout } from './accessors';
import type { BufferData } from './buffers';
import { arrayAt, describe, fail, indexAt, list, objectAt, oneOf, reqIndex, type Json } from './json';
import { morphTargetCount } from './references';

const PATHS = ['translation', 'rotation', 'scale', 'weights'] as const;
const INTERPOLATIONS = ['LINEAR', 'STEP', 'CUBICSPLINE'] as const;
const OUTPUT_TYPE: Readonly<Record<string, string>> = {
  translation: 'VEC3',
  rotation: 'VEC4',
  scale: 'VEC3',
  weights: 'SCALAR',
};
const NORMALIZED_INTS = [5120, 5121, 5122, 5123];

/** Returns the accessors whose every value it found finite (key times and outputs), for checkFiniteFloats to skip. */
export function checkAnimations(
  root: Json,
  accessors: readonly AccessorLayout[],
  buffers: BufferData,
): ReadonlySet<number> {
  const nodes = list(root, 'nodes');
  const meshes = list(root, 'meshes');
  const checkedInputs = new Set<number>();
  const checkedOutputs = new Set<number>();
  const quantized = ((root.extensionsUsed as string[] | undefined) ?? []).includes('KHR_mesh_quantization');
  list(root, 'animations').forEach((animation, a) => {
    const path = `animations[${a}]`;
    const samplers = arrayAt(animation.samplers, `${path}.samplers`).map((value, s) => {
      const at = `${path}.samplers[${s}]`;
      const sampler = objectAt(value, at);
      const input = reqIndex(sampler, 'input', accessors.length, at, 'accessors');
      const output = reqIndex(sampler, 'output', accessors.length, at, 'accessors');
      const interpolation = oneOf(sampler, 'interpolation', INTERPOLATIONS, at, 'bad-animation') ?? 'LINEAR';
      if (!checkedInputs.has(input)) {
        checkTimes(accessors[input], buffers, `${at}.input`, input);
        checkedInputs.add(input);
      }
      if (interpolation === 'CUBICSPLINE' && accessors[input].count < 2)
        fail('bad-animation', `${at}.input`, 'CUBICSPLINE needs at least 2 keyframes');
      return { input, output, interpolation };
    });

    arrayAt(animation.channels, `${path}.channels`).forEach((value, c) => {
      const at = `${path}.channels[${c}]`;
      const channel = objectAt(value, at);
      const s = reqIndex(channel, 'sampler', samplers.length, at, `${path}.samplers`);
      const target = objectAt(channel.target, `${at}.target`);
      const targetPath = oneOf(target, 'path', PATHS, `${at}.target`, 'bad-animation');
      if (targetPath === undefined) fail('bad-animation', `${at}.target.path`, 'is required');
      const node =
        target.node === undefined ? undefined : indexAt(target.node, nodes.length, `${at}.target.node`, 'nodes');
      const { input, output, interpolation } = samplers[s];
      const outputLayout = accessors[output];
      const outAt = `${path}.samplers[${s}].output`;
      if (outputLayout.type !== OUTPUT_TYPE[targetPath]) {
        fail(
          'bad-animation',
          outAt,
          `is ${outputLayout.type} but ${at} animates ${targetPath}, which needs ${OUTPUT_TYPE[targetPath]}`,
        );
      }
      // Rotations and weights may be stored as normalized integers; everything else is float (spec 3.11).
      const floatOnly = (targetPath === 'translation' || targetPath === 'scale') && !quantized;
      const componentOk =
        outputLayout.componentType === 5126 ||
        (!floatOnly && NORMALIZED_INTS.includes(outputLayout.componentType) && (outputLayout.normalized || quantized));
      if (!componentOk)
        fail(
          'bad-animation',
          outAt,
          `${targetPath} outputs must be float${floatOnly ? '' : ' or normalized integers'}, are componentType ${outputLayout.componentType}${outputLayout.normalized ? ' normalized' : ''}`,
        );
      let perKey = interpolation === 'CUBICSPLINE' ? 3 : 1;
      let what = interpolation === 'CUBICSPLINE' ? ' × 3 (CUBICSPLINE)' : '';
      if (targetPath === 'weights') {
        const mesh = node === undefined ? undefined : nodes[node].mesh;
        if (mesh === undefined) return; // no mesh to count targets on: nothing to compare with
        const targets = morphTargetCount(meshes[mesh as number]);
        perKey *= targets;
        what += ` × ${targets} morph targets`;
      }
      if (!checkedOutputs.has(output)) {
        checkFinite(outputLayout, buffers, outAt);
        checkedOutputs.add(output);
      }
      const keys = accessors[input].count;
      if (outputLayout.count !== keys * perKey) {
        fail(
          'count-mismatch',
          outAt,
          `has ${outputLayout.count} elements but ${keys} keyframes${what} need ${keys * perKey}`,
        );
      }
    });
  });
  return new Set([...checkedInputs, ...checkedOutputs]);
}

/** A NaN or infinite keyframe value would poison every pose sampled near it. */
function checkFinite(layout: AccessorLayout, buffers: BufferData, path: string): void {
  const values = readAccessor(layout, buffers);
  if (!values) return;
  const i = firstNonFinite(values);
  if (i >= 0) fail('bad-animation', path, `keyframe ${Math.floor(i / layout.components)} has the value ${values[i]}`);
}

function checkTimes(layout: AccessorLayout, buffers: BufferData, path: string, index: number): void {
  if (layout.type !== 'SCALAR' || layout.componentType !== 5126) {
    fail(
      'bad-animation',
      path,
      `accessors[${index}] is ${layout.type} of componentType ${layout.componentType}, not float scalars`,
    );
  }
  const times = readAccessor(layout, buffers);
  if (!times) return;
  for (let i = 0; i < times.length; i++) {
    if (!Number.isFinite(times[i])) fail('bad-animation', path, `keyframe ${i} has time ${describe(times[i])}`);
    if (i > 0 && times[i] < times[i - 1])
      fail('bad-animation', path, `keyframe ${i} at ${times[i]} s comes before keyframe ${i - 1} at ${times[i - 1]} s`);
  }
}
