// Hostile and huge glTF files (issue 13, section 3), generated in memory: a file that expands to gigabytes, a
// hierarchy deeper than any stack, 100k nodes, 70k joints, extras nested 200k deep, key times at 1e30 s or out
// of order, and one valid 1M-vertex skinned mesh that must open. Pure (no fs): Node tests, the robustness bench
// and Playwright tests use the same bytes. Each `files()` call builds the files afresh (the big cases take a
// few hundred milliseconds and tens of megabytes): callers that need a case twice keep it.

export interface HostileCase {
  name: string; // kebab-case id
  what: string; // one line for test/bench output
  /** The files: the first is the one to open (.glb or .gltf), the rest are resources it names. */
  files(): { name: string; bytes: Uint8Array }[];
}

type Json = Record<string, unknown>;

const FLOAT = 5126;
const UNSIGNED_BYTE = 5121;
const UNSIGNED_INT = 5125;
const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;

/** Appends typed arrays to one binary buffer, each 4-byte aligned, and records their buffer views. */
class BinBuilder {
  private readonly parts: Uint8Array[] = [];
  private length = 0;
  readonly bufferViews: Json[] = [];

  /** Adds `data` as a new buffer view and returns its index. */
  view(data: ArrayBufferView, target?: number, byteStride?: number): number {
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const pad = (4 - (this.length % 4)) % 4;
    if (pad) this.push(new Uint8Array(pad));
    const byteOffset = this.length;
    this.push(bytes);
    this.bufferViews.push({
      buffer: 0,
      byteOffset,
      byteLength: bytes.length,
      ...(byteStride ? { byteStride } : {}),
      ...(target ? { target } : {}),
    });
    return this.bufferViews.length - 1;
  }

  bytes(): Uint8Array {
    const out = new Uint8Array(this.length + ((4 - (this.length % 4)) % 4));
    let at = 0;
    for (const part of this.parts) {
      out.set(part, at);
      at += part.length;
    }
    return out;
  }

  private push(bytes: Uint8Array): void {
    this.parts.push(bytes);
    this.length += bytes.length;
  }
}

/** A GLB container around JSON text and an optional BIN chunk. */
function glb(jsonText: string, bin: Uint8Array | null): Uint8Array {
  const encoded = new TextEncoder().encode(jsonText);
  const jsonLength = Math.ceil(encoded.length / 4) * 4;
  const binLength = bin ? Math.ceil(bin.length / 4) * 4 : 0;
  const total = 12 + 8 + jsonLength + (bin ? 8 + binLength : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); // "glTF"
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true); // "JSON"
  out.set(encoded, 20);
  out.fill(0x20, 20 + encoded.length, 20 + jsonLength);
  if (bin) {
    const at = 20 + jsonLength;
    view.setUint32(at, binLength, true);
    view.setUint32(at + 4, 0x004e4942, true); // "BIN\0"
    out.set(bin, at + 8);
  }
  return out;
}

/** A .glb from a glTF object and its binary data (buffers and bufferViews are filled in). */
function glbOf(gltf: Json, bin: BinBuilder | null, jsonText?: (text: string) => string): Uint8Array {
  const data = bin?.bytes() ?? null;
  const root: Json = { asset: { version: '2.0', generator: 'Bonework hostile cases' }, ...gltf };
  if (bin && data) {
    root.buffers = [{ byteLength: data.length }];
    root.bufferViews = bin.bufferViews;
  }
  const text = JSON.stringify(root);
  return glb(jsonText ? jsonText(text) : text, data);
}

/** `count` vertices on a square grid in the XY plane (side ≈ 1 m), and their bounds. */
function gridPositions(count: number): { positions: Float32Array; min: number[]; max: number[] } {
  const side = Math.ceil(Math.sqrt(count));
  const positions = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) {
    positions[i * 3] = (i % side) / side - 0.5;
    positions[i * 3 + 1] = Math.floor(i / side) / side;
  }
  return { positions, ...bounds(positions) };
}

function bounds(positions: Float32Array): { min: number[]; max: number[] } {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    const v = positions[i]!;
    const c = i % 3;
    if (v < min[c]!) min[c] = v;
    if (v > max[c]!) max[c] = v;
  }
  return { min, max };
}

const identityIbm = () => new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/** One 1M-vertex POSITION accessor, drawn by 2,000 primitives: 12 MB that a loader expands to 24 GB. */
function reusedPosition(): Uint8Array {
  const bin = new BinBuilder();
  const { positions, min, max } = gridPositions(1_000_000);
  const view = bin.view(positions, ARRAY_BUFFER);
  const primitives = Array.from({ length: 2000 }, () => ({ attributes: { POSITION: 0 }, mode: 0 }));
  return glbOf(
    {
      accessors: [{ bufferView: view, componentType: FLOAT, count: 1_000_000, type: 'VEC3', min, max }],
      meshes: [{ name: 'reused', primitives }],
      nodes: [{ name: 'mesh', mesh: 0 }],
      scenes: [{ nodes: [0] }],
      scene: 0,
    },
    bin,
  );
}

/** 3,000 accessors over the same 4 MB of vertices, each drawn by its own primitive. */
function overlappingAccessors(): Uint8Array {
  const bin = new BinBuilder();
  const count = 350_000;
  const { positions, min, max } = gridPositions(count);
  // Vertex views shared by several accessors must give their stride.
  const view = bin.view(positions, ARRAY_BUFFER, 12);
  const accessors = Array.from({ length: 3000 }, () => ({
    bufferView: view,
    componentType: FLOAT,
    count,
    type: 'VEC3',
    min,
    max,
  }));
  const primitives = accessors.map((_, i) => ({ attributes: { POSITION: i }, mode: 0 }));
  return glbOf(
    {
      accessors,
      meshes: [{ name: 'overlapping', primitives }],
      nodes: [{ name: 'mesh', mesh: 0 }],
      scenes: [{ nodes: [0] }],
      scene: 0,
    },
    bin,
  );
}

/** A chain of `depth` nodes, each the only child of the one before, 1 cm apart. */
function nodeChain(depth: number): Uint8Array {
  const nodes = Array.from({ length: depth }, (_, i) => ({
    name: `n${i}`,
    translation: [0, 0.01, 0],
    ...(i + 1 < depth ? { children: [i + 1] } : {}),
  }));
  return glbOf({ nodes, scenes: [{ nodes: [0] }], scene: 0 }, null);
}

/** `count` nodes: one root with all the others as its children. */
function flatNodes(count: number): Uint8Array {
  const nodes: Json[] = [{ name: 'root', children: Array.from({ length: count - 1 }, (_, i) => i + 1) }];
  for (let i = 1; i < count; i++) nodes.push({ name: `n${i}`, translation: [(i % 100) * 0.01, 0, 0] });
  return glbOf({ nodes, scenes: [{ nodes: [0] }], scene: 0 }, null);
}

/** A triangle skinned to a 70,000-joint skin (one root joint, the others its children). */
function hugeSkin(joints: number): Uint8Array {
  const bin = new BinBuilder();
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  const position = bin.view(positions, ARRAY_BUFFER);
  const joint = bin.view(new Uint8Array(12), ARRAY_BUFFER);
  const weight = bin.view(new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]), ARRAY_BUFFER);
  const ibms = new Float32Array(joints * 16);
  for (let j = 0; j < joints; j++) ibms.set(identityIbm(), j * 16);
  const ibm = bin.view(ibms);
  const nodes: Json[] = [
    { name: 'mesh', mesh: 0, skin: 0 },
    { name: 'j0', children: Array.from({ length: joints - 1 }, (_, i) => i + 2) },
  ];
  for (let j = 1; j < joints; j++) nodes.push({ name: `j${j}` });
  return glbOf(
    {
      accessors: [
        { bufferView: position, componentType: FLOAT, count: 3, type: 'VEC3', ...bounds(positions) },
        { bufferView: joint, componentType: UNSIGNED_BYTE, count: 3, type: 'VEC4' },
        { bufferView: weight, componentType: FLOAT, count: 3, type: 'VEC4' },
        { bufferView: ibm, componentType: FLOAT, count: joints, type: 'MAT4' },
      ],
      meshes: [{ primitives: [{ attributes: { POSITION: 0, JOINTS_0: 1, WEIGHTS_0: 2 } }] }],
      skins: [{ joints: Array.from({ length: joints }, (_, j) => j + 1), inverseBindMatrices: 3, skeleton: 1 }],
      nodes,
      scenes: [{ nodes: [0, 1] }],
      scene: 0,
    },
    bin,
  );
}

/** A valid small file whose first node's extras nest `depth` objects deep (text built directly: too deep to stringify). */
function deepExtras(depth: number): Uint8Array {
  const marker = '"__deep_extras__"';
  const deep = '{"a":'.repeat(depth) + '0' + '}'.repeat(depth);
  return glbOf(
    { nodes: [{ name: 'deep', extras: '__deep_extras__' }], scenes: [{ nodes: [0] }], scene: 0 },
    null,
    (text) => text.replace(marker, deep),
  );
}

/**
 * A two-bone skinned triangle fan with one rotation clip on the second bone at the given key times (in
 * seconds, as float32), so that the clip is what the case is about and the rest is ordinary.
 */
function animated(times: readonly number[]): Uint8Array {
  const bin = new BinBuilder();
  const positions = new Float32Array([-0.1, 0, 0, 0.1, 0, 0, 0, 1, 0, 0.1, 1, 0]);
  const position = bin.view(positions, ARRAY_BUFFER);
  const joint = bin.view(new Uint8Array([0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]), ARRAY_BUFFER);
  const weight = bin.view(new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]), ARRAY_BUFFER);
  const index = bin.view(new Uint16Array([0, 1, 2, 1, 3, 2]), ELEMENT_ARRAY_BUFFER);
  const ibms = new Float32Array(32);
  ibms.set(identityIbm(), 0);
  ibms.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -0.5, 0, 1], 16);
  const ibm = bin.view(ibms);
  const input = new Float32Array(times);
  const keyTimes = bin.view(input);
  const rotations = new Float32Array(times.length * 4);
  times.forEach((_, k) => {
    const half = ((k % 2 ? 1 : -1) * Math.PI) / 8;
    rotations.set([0, 0, Math.sin(half), Math.cos(half)], k * 4);
  });
  const output = bin.view(rotations);
  let inMin = Infinity;
  let inMax = -Infinity;
  for (const t of input) {
    inMin = Math.min(inMin, t);
    inMax = Math.max(inMax, t);
  }
  return glbOf(
    {
      accessors: [
        { bufferView: position, componentType: FLOAT, count: 4, type: 'VEC3', ...bounds(positions) },
        { bufferView: joint, componentType: UNSIGNED_BYTE, count: 4, type: 'VEC4' },
        { bufferView: weight, componentType: FLOAT, count: 4, type: 'VEC4' },
        { bufferView: index, componentType: 5123, count: 6, type: 'SCALAR' },
        { bufferView: ibm, componentType: FLOAT, count: 2, type: 'MAT4' },
        { bufferView: keyTimes, componentType: FLOAT, count: times.length, type: 'SCALAR', min: [inMin], max: [inMax] },
        { bufferView: output, componentType: FLOAT, count: times.length, type: 'VEC4' },
      ],
      meshes: [{ name: 'fan', primitives: [{ attributes: { POSITION: 0, JOINTS_0: 1, WEIGHTS_0: 2 }, indices: 3 }] }],
      skins: [{ joints: [1, 2], inverseBindMatrices: 4 }],
      nodes: [
        { name: 'fan', mesh: 0, skin: 0 },
        { name: 'root', children: [2] },
        { name: 'tip', translation: [0, 0.5, 0] },
      ],
      animations: [
        {
          name: 'wave',
          samplers: [{ input: 5, output: 6, interpolation: 'LINEAR' }],
          channels: [{ sampler: 0, target: { node: 2, path: 'rotation' } }],
        },
      ],
      scenes: [{ nodes: [0, 1] }],
      scene: 0,
    },
    bin,
  );
}

/** A valid 1000 × 1000 vertex grid (2M triangles) skinned to two bones, as a .gltf with its .bin. */
function bigSkinnedMesh(): { name: string; bytes: Uint8Array }[] {
  const side = 1000;
  const count = side * side;
  const bin = new BinBuilder();
  const positions = new Float32Array(count * 3);
  const joints = new Uint8Array(count * 4);
  const weights = new Float32Array(count * 4);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) {
      const i = y * side + x;
      const v = y / (side - 1);
      positions[i * 3] = x / (side - 1) - 0.5;
      positions[i * 3 + 1] = v;
      joints[i * 4 + 1] = v > 0 ? 1 : 0; // no joint but the first with a zero weight
      weights[i * 4] = 1 - v;
      weights[i * 4 + 1] = v;
    }
  }
  const indices = new Uint32Array((side - 1) * (side - 1) * 6);
  let k = 0;
  for (let y = 0; y + 1 < side; y++) {
    for (let x = 0; x + 1 < side; x++) {
      const a = y * side + x;
      indices.set([a, a + 1, a + side, a + 1, a + side + 1, a + side], k);
      k += 6;
    }
  }
  const ibms = new Float32Array(32);
  ibms.set(identityIbm(), 0);
  ibms.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -0.5, 0, 1], 16);
  const views = {
    position: bin.view(positions, ARRAY_BUFFER),
    joint: bin.view(joints, ARRAY_BUFFER),
    weight: bin.view(weights, ARRAY_BUFFER),
    index: bin.view(indices, ELEMENT_ARRAY_BUFFER),
    ibm: bin.view(ibms),
  };
  const data = bin.bytes();
  const gltf = {
    asset: { version: '2.0', generator: 'Bonework hostile cases' },
    buffers: [{ byteLength: data.length, uri: 'mesh-1m-vertices.bin' }],
    bufferViews: bin.bufferViews,
    accessors: [
      { bufferView: views.position, componentType: FLOAT, count, type: 'VEC3', ...bounds(positions) },
      { bufferView: views.joint, componentType: UNSIGNED_BYTE, count, type: 'VEC4' },
      { bufferView: views.weight, componentType: FLOAT, count, type: 'VEC4' },
      { bufferView: views.index, componentType: UNSIGNED_INT, count: indices.length, type: 'SCALAR' },
      { bufferView: views.ibm, componentType: FLOAT, count: 2, type: 'MAT4' },
    ],
    meshes: [{ name: 'grid', primitives: [{ attributes: { POSITION: 0, JOINTS_0: 1, WEIGHTS_0: 2 }, indices: 3 }] }],
    skins: [{ joints: [1, 2], inverseBindMatrices: 4 }],
    nodes: [
      { name: 'grid', mesh: 0, skin: 0 },
      { name: 'root', children: [2] },
      { name: 'top', translation: [0, 0.5, 0] },
    ],
    scenes: [{ nodes: [0, 1] }],
    scene: 0,
  };
  return [
    { name: 'mesh-1m-vertices.gltf', bytes: new TextEncoder().encode(JSON.stringify(gltf)) },
    { name: 'mesh-1m-vertices.bin', bytes: data },
  ];
}

const glbCase = (name: string, what: string, make: () => Uint8Array): HostileCase => ({
  name,
  what,
  files: () => [{ name: `${name}.glb`, bytes: make() }],
});

export const HOSTILE_CASES: readonly HostileCase[] = [
  glbCase(
    'reused-position-2000-primitives',
    'one 1M-vertex POSITION accessor reused by 2,000 primitives (12 MB expanding to 24 GB)',
    reusedPosition,
  ),
  glbCase('node-chain-50k', 'a node chain 50,000 deep', () => nodeChain(50_000)),
  glbCase('nodes-100k', '100,000 nodes (one root, 99,999 children)', () => flatNodes(100_000)),
  glbCase('skin-70k-joints', 'a skin with 70,000 joints', () => hugeSkin(70_000)),
  glbCase(
    'overlapping-accessors-3000',
    '3,000 accessors over the same 4 MB of vertices, each its own primitive',
    overlappingAccessors,
  ),
  glbCase('extras-deep-200k', "a node's extras nested 200,000 objects deep", () => deepExtras(200_000)),
  glbCase('key-at-1e30', 'a rotation clip with a keyframe at 1e30 s', () => animated([0, 1, 1e30])),
  glbCase('duplicate-key-times', 'a rotation clip with two keyframes at the same time', () =>
    animated([0, 0.5, 0.5, 1]),
  ),
  glbCase('negative-key-times', 'a rotation clip with keyframes at negative times', () => animated([-1, -0.5, 0, 1])),
  {
    name: 'mesh-1m-vertices',
    what: 'a valid 1M-vertex (1000 × 1000 grid) mesh skinned to two bones, .gltf + .bin',
    files: bigSkinnedMesh,
  },
];
