// Issue 14 §1: `rig validate`'s own check reports an error wherever the Khronos validator reports a skin error.
// Each case breaks one skin rule of RiggedSimple in the way one of the validator's skin issue codes names
// (node_modules/gltf-validator/ISSUES.md: SKIN_*, NODE_SKIN_*, INVALID_IBM_ACCESSOR_COUNT, ACCESSOR_INVALID_IBM,
// ACCESSOR_JOINTS_*, ACCESSOR_WEIGHTS_*, DUPLICATE_ELEMENTS of skin.joints); `rig validate` runs both checks.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { runRig } from '../src/cli/rig';
import { skinErrors, validateWithKhronos } from '../src/index';
import { open, packGlb, writeComponent, type Opened } from './fixtures/broken/glb';
import { loadSample, sampleNames } from './fixtures/broken/samples';

const work = mkdtempSync(join(tmpdir(), 'bonework-skin-parity-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

// Nodes: 0 Z_UP → 1 Armature → [3 Bone → 4 Bone.001, 2 Cylinder (mesh 0, skin 0)]; skin joints [3, 4],
// skeleton 3, inverse bind matrices accessors[9] in bufferViews[7]; JOINTS_0 accessors[1], WEIGHTS_0 [4].
const SAMPLE = 'RiggedSimple/glTF-Binary/RiggedSimple.glb';
const IBM = 9;

interface SkinCase {
  readonly name: string;
  /** The validator's code for it: the case must really break that rule. */
  readonly khronos: string;
  /** Where our error must point. */
  readonly ours: RegExp;
  edit(file: Opened): void;
}

/** Sets component `c` of matrix `m` of the inverse bind matrices. */
function setIbm(file: Opened, m: number, c: number, value: number): void {
  const view = file.json.bufferViews[file.json.accessors[IBM].bufferView];
  const offset = (view.byteOffset ?? 0) + (file.json.accessors[IBM].byteOffset ?? 0) + (16 * m + c) * 4;
  new DataView(file.bin!.buffer, file.bin!.byteOffset).setFloat32(offset, value, true);
}

/** A vertex with two non-zero weights, read from the file. */
function vertexWithTwoJoints(file: Opened): number {
  const weights = file.json.accessors[file.json.meshes[0].primitives[0].attributes.WEIGHTS_0];
  const view = file.json.bufferViews[weights.bufferView];
  const data = new DataView(file.bin!.buffer, file.bin!.byteOffset);
  for (let v = 0; v < weights.count; v++) {
    const at = (view.byteOffset ?? 0) + (weights.byteOffset ?? 0) + v * (view.byteStride ?? 16);
    if (data.getFloat32(at, true) > 0 && data.getFloat32(at + 4, true) > 0) return v;
  }
  throw new Error('no vertex with two joints');
}

const CASES: readonly SkinCase[] = [
  {
    name: 'skeleton is a leaf joint',
    khronos: 'SKIN_SKELETON_INVALID',
    ours: /^skins\[0\]\.skeleton: /,
    edit: (f) => (f.json.skins[0].skeleton = 4),
  },
  {
    name: 'skeleton is the mesh node beside the joints',
    khronos: 'SKIN_SKELETON_INVALID',
    ours: /^skins\[0\]\.skeleton: /,
    edit: (f) => (f.json.skins[0].skeleton = 2),
  },
  {
    name: 'skeleton is a node of another tree',
    khronos: 'SKIN_SKELETON_INVALID',
    ours: /^skins\[0\]\.skeleton: /,
    edit: (f) => {
      f.json.nodes.push({ name: 'Elsewhere' });
      f.json.scenes[0].nodes.push(5);
      f.json.skins[0].skeleton = 5;
    },
  },
  {
    name: 'a joint that is not a descendant of the skeleton',
    khronos: 'SKIN_SKELETON_INVALID',
    ours: /^skins\[0\]\.skeleton: .*joints\[1\]/,
    edit: (f) => {
      f.json.nodes.push({ name: 'Beside' });
      f.json.nodes[1].children.push(5);
      f.json.skins[0].joints = [3, 5];
    },
  },
  {
    name: 'joints with no common root',
    khronos: 'SKIN_NO_COMMON_ROOT',
    ours: /^skins\[0\]\.joints: have no common root/,
    edit: (f) => {
      f.json.nodes.push({ name: 'Apart' });
      f.json.scenes[0].nodes.push(5);
      f.json.skins[0].joints = [3, 5];
      delete f.json.skins[0].skeleton;
    },
  },
  {
    name: 'joints not in the scene of the mesh',
    khronos: 'NODE_SKIN_NO_SCENE',
    ours: /^nodes\[2\]\.skin: .*no scene/,
    edit: (f) => {
      f.json.nodes[1].children = [2]; // Bone (and Bone.001) become a tree of their own, in no scene
    },
  },
  {
    name: 'the same joint twice',
    khronos: 'DUPLICATE_ELEMENTS',
    ours: /^skins\[0\]\.joints\[1\]: repeats nodes\[3\]/,
    edit: (f) => (f.json.skins[0].joints = [3, 3]),
  },
  {
    name: 'fewer inverse bind matrices than joints',
    khronos: 'INVALID_IBM_ACCESSOR_COUNT',
    ours: /^skins\[0\]\.inverseBindMatrices: /,
    edit: (f) => {
      f.json.accessors[IBM].count = 1;
    },
  },
  {
    name: 'an all-zero inverse bind matrix',
    khronos: 'ACCESSOR_INVALID_IBM',
    ours: /^skins\[0\]\.inverseBindMatrices: matrix 1 is all zero/,
    edit: (f) => {
      for (let c = 0; c < 16; c++) setIbm(f, 1, c, 0);
      delete f.json.accessors[IBM].min;
      delete f.json.accessors[IBM].max;
    },
  },
  {
    name: 'an inverse bind matrix that is not affine',
    khronos: 'ACCESSOR_INVALID_IBM',
    ours: /^skins\[0\]\.inverseBindMatrices: matrix 0 has the bottom row \(0, 0, 0, 2\)/,
    edit: (f) => {
      setIbm(f, 0, 15, 2);
      delete f.json.accessors[IBM].min;
      delete f.json.accessors[IBM].max;
    },
  },
  {
    name: 'inverse bind matrices that are not float MAT4',
    khronos: 'SKIN_IBM_INVALID_FORMAT',
    ours: /^skins\[0\]\.inverseBindMatrices: .*not float MAT4/,
    edit: (f) => {
      Object.assign(f.json.accessors[IBM], { type: 'VEC4', count: 8 });
      delete f.json.accessors[IBM].min;
      delete f.json.accessors[IBM].max;
    },
  },
  {
    name: 'inverse bind matrices with a byteStride',
    khronos: 'SKIN_IBM_ACCESSOR_WITH_BYTESTRIDE',
    ours: /^skins\[0\]\.inverseBindMatrices: .*byteStride/,
    edit: (f) => (f.json.bufferViews[f.json.accessors[IBM].bufferView].byteStride = 64),
  },
  {
    name: 'a skin on a mesh without joints',
    khronos: 'NODE_SKIN_WITH_NON_SKINNED_MESH',
    ours: /^nodes\[2\]\.skin: .*no JOINTS_0/,
    edit: (f) => {
      delete f.json.meshes[0].primitives[0].attributes.JOINTS_0;
      delete f.json.meshes[0].primitives[0].attributes.WEIGHTS_0;
    },
  },
  {
    name: 'a joint index past the joints',
    khronos: 'ACCESSOR_JOINTS_INDEX_OOB',
    ours: /JOINTS_0: vertex 0 names joint 7/,
    edit: (f) => {
      writeComponent(f, f.json.meshes[0].primitives[0].attributes.JOINTS_0, 0, 0, 7);
      delete f.json.accessors[f.json.meshes[0].primitives[0].attributes.JOINTS_0].max;
      delete f.json.accessors[f.json.meshes[0].primitives[0].attributes.JOINTS_0].min;
    },
  },
  {
    name: 'a vertex naming one joint twice',
    khronos: 'ACCESSOR_JOINTS_INDEX_DUPLICATE',
    ours: /JOINTS_0: vertex \d+ names joint 1 twice/,
    edit: (f) => {
      const joints = f.json.meshes[0].primitives[0].attributes.JOINTS_0;
      const v = vertexWithTwoJoints(f);
      writeComponent(f, joints, v, 0, 1);
      writeComponent(f, joints, v, 1, 1);
    },
  },
  {
    name: 'weights that do not sum to 1',
    khronos: 'ACCESSOR_WEIGHTS_NON_NORMALIZED',
    ours: /WEIGHTS_0: vertex 0's weights sum to 0\.5/,
    edit: (f) => {
      const weights = f.json.meshes[0].primitives[0].attributes.WEIGHTS_0;
      writeComponent(f, weights, 0, 0, 0.5);
      writeComponent(f, weights, 0, 1, 0);
      delete f.json.accessors[weights].min;
      delete f.json.accessors[weights].max;
    },
  },
  {
    name: 'a negative weight',
    khronos: 'ACCESSOR_WEIGHTS_NEGATIVE',
    ours: /WEIGHTS_0: vertex 0 has a negative weight/,
    edit: (f) => {
      const weights = f.json.meshes[0].primitives[0].attributes.WEIGHTS_0;
      writeComponent(f, weights, 0, 1, -0.25);
      delete f.json.accessors[weights].min;
      delete f.json.accessors[weights].max;
    },
  },
  {
    name: 'a skin with no joints',
    khronos: 'EMPTY_ENTITY|ARRAY_LENGTH|VALUE_NOT_IN_RANGE|INVALID_IBM_ACCESSOR_COUNT',
    ours: /^skins\[0\]\.joints: is empty/,
    edit: (f) => (f.json.skins[0].joints = []),
  },
  {
    name: 'a skeleton that does not exist',
    khronos: 'UNRESOLVED_REFERENCE',
    ours: /^skins\[0\]\.skeleton: names nodes\[40\]/,
    edit: (f) => (f.json.skins[0].skeleton = 40),
  },
];

/** `rig validate` on the edited sample: our errors and the validator's, from its output. */
async function rigValidate(name: string, edit: (file: Opened) => void) {
  const file = open(SAMPLE);
  edit(file);
  const path = join(work, `${name.replace(/\W+/g, '-')}.glb`);
  writeFileSync(path, packGlb(file.json, file.bin));
  const lines: string[] = [];
  const code = await runRig(['validate', path], { out: (t) => lines.push(t), err: (t) => lines.push(t) });
  const summary = (pattern: RegExp) => Number(lines.find((l) => pattern.test(l))?.match(pattern)?.[1]);
  return {
    code,
    lines,
    ours: lines.filter((l) => l.startsWith('bonework error: ')).map((l) => l.slice('bonework error: '.length)),
    ourCount: summary(/^bonework: (\d+) error/),
    khronosErrors: summary(/^khronos: (\d+) error/),
  };
}

describe('rig validate reports every skin error the Khronos validator reports', () => {
  it('the unbroken sample: neither reports an error', async () => {
    const result = await rigValidate('unbroken', () => {});
    expect(result.khronosErrors, result.lines.join('\n')).toBe(0);
    expect(result.ours).toEqual([]);
    expect(result.code).toBe(0);
  });

  for (const c of CASES) {
    it(`${c.name} (${c.khronos})`, async () => {
      const result = await rigValidate(c.name, c.edit);
      const text = result.lines.join('\n');
      // The case breaks the rule it names, as the validator sees it...
      expect(result.khronosErrors, text).toBeGreaterThan(0);
      expect(text).toMatch(new RegExp(`^khronos: (${c.khronos}) at `, 'm'));
      // ...and our own check reports it, naming the part.
      expect(result.ourCount, text).toBeGreaterThan(0);
      expect(
        result.ours.some((line) => c.ours.test(line)),
        text,
      ).toBe(true);
      expect(result.code).toBe(1);
    });
  }
});

describe('no false positives', () => {
  for (const name of sampleNames()) {
    it(`${name}: neither reports a skin error`, async () => {
      const sample = loadSample(name);
      const main = name.replace(/^.*\//, '');
      const report = await validateWithKhronos(
        sample.kind === 'glb' ? sample.bytes : { files: new Map([...sample.resources, [main, sample.bytes]]), main },
      );
      expect(report.errors, report.messages.join('\n')).toBe(0);
      const input =
        sample.kind === 'glb'
          ? sample.bytes
          : { json: JSON.parse(new TextDecoder().decode(sample.bytes)), resources: sample.resources };
      expect(skinErrors(input).map((e) => e.message)).toEqual([]);
    });
  }
});
