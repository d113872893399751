import { basename, extname } from 'node:path';
import {
  edits,
  fitSkeleton,
  fitSurfaces,
  RigRuntime,
  type FitFacing,
  type FitKind,
  type FitMarkers,
  type RigDocument,
} from '@bonework/skeleton';
import { exportGltf } from '../../export/exportGltf';
import { importGltfFile, readRegularFile, writeExport } from '../../node';
import { parseArgs, UsageError, type Command } from '../args';

const TEMPLATES: readonly FitKind[] = ['humanoid', 'quadruped'];
const FACINGS: readonly FitFacing[] = ['auto', '+Z', '-Z', '+X', '-X'];
const MARKERS: readonly (keyof FitMarkers)[] = [
  'chin',
  'groin',
  'wristL',
  'wristR',
  'elbowL',
  'elbowR',
  'kneeL',
  'kneeR',
];

export const autorig: Command = {
  name: 'autorig',
  summary: 'fit the humanoid or quadruped skeleton to a mesh and bind it with automatic weights',
  usage: `rig autorig IN OUT [--template humanoid|quadruped] [--fingers N] [--no-toes] [--spine N]
                  [--facing auto|+Z|-Z|+X|-X] [--rolls] [--markers FILE] [--replace]

Fits the template's skeleton inside the character of IN (all its meshes, in their rest pose; the figure
stands on +Y and faces +Z, its mirror plane is found from the mesh) and binds every mesh to it with the
automatic weights (bone heat), writing OUT (.glb, or .gltf with its .bin beside it). The bones carry the
template's names (Hips, Spine, Chest, Neck, Head, Shoulder.L, UpperArm.L, LowerArm.L, Hand.L, UpperLeg.L,
LowerLeg.L, Foot.L, Toe.L and the .R twins; see the skeleton README for the quadruped's); a bone's joint is
its node's world-space origin. Vertex order and count are kept.
  --template T     humanoid (default) or quadruped
  --fingers N      fingers per hand, 0 (a mitten hand bone, default) to 5: Thumb1–3.L, Index1–3.L, Middle,
                   Ring, Little (2: thumb and index, 3: + middle …; 1: an index alone), found from the
                   hand's shape; a finger the hand does not show is placed by proportion (low confidence)
  --no-toes        no Toe bones
  --spine N        bones between hips and neck: 2 (Spine, Chest; default), 3 (+ UpperChest), 4 (+ Spine1)
  --facing F       which way the character faces: auto (default: from its feet, else the side nearer +Z)
  --rolls          bone rolls as Blender's Recalculate Roll: +Y along each bone, elbows and knees hinging
                   about +X, mirrored (default: identity rest rotations, as the templates have)
  --markers FILE   JSON {"chin": [x, y, z], "groin": …, "wristL", "wristR", "elbowL", "elbowR", "kneeL",
                   "kneeR"}: the marked joints go exactly there (either side; the other is mirrored)
  --replace        refit a model that already has a skin: its skins are replaced, its old joints dropped
Without --replace a skinned IN is refused. A mesh that cannot be fitted (no mesh, a flat plane, a blob with
no limbs) exits 1 naming why. The fitted joints and their confidence are reported on stdout.`,
  async run(argv, output) {
    const { positional, options } = parseArgs(
      argv,
      ['template', 'fingers', 'spine', 'facing', 'markers'],
      ['replace', 'no-toes', 'rolls'],
    );
    if (positional.length !== 2) throw new UsageError('autorig needs IN and OUT');
    const [input, out] = positional;
    const ext = extname(out).toLowerCase();
    const format = ext === '.gltf' ? 'gltf' : ext === '.glb' ? 'glb' : null;
    if (!format) throw new UsageError(`OUT must end in .glb or .gltf: ${out}`);
    const template = (options.get('template') ?? 'humanoid') as FitKind;
    if (!TEMPLATES.includes(template))
      throw new UsageError(`--template must be humanoid or quadruped, not "${String(template)}"`);
    const fingers = Number(options.get('fingers') ?? '0');
    if (!Number.isInteger(fingers) || fingers < 0 || fingers > 5)
      throw new UsageError(`--fingers must be a whole number from 0 to 5, not "${String(options.get('fingers'))}"`);
    const spine = Number(options.get('spine') ?? '2');
    if (![2, 3, 4].includes(spine))
      throw new UsageError(`--spine must be 2, 3 or 4, not "${String(options.get('spine'))}"`);
    const facing = (options.get('facing') ?? 'auto') as FitFacing;
    if (!FACINGS.includes(facing))
      throw new UsageError(`--facing must be one of ${FACINGS.join(', ')}, not "${String(facing)}"`);
    const toes = !options.has('no-toes');
    const markers = options.has('markers') ? await readMarkers(String(options.get('markers'))) : undefined;

    const { document, source, warnings, resources } = await importGltfFile(input);
    let doc = document;
    if (doc.skins.length > 0 || doc.instances.some((i) => i.skin >= 0)) {
      if (!options.has('replace'))
        throw new Error(
          `${input} already has a skin (${doc.skins.map((s) => `"${s.name}"`).join(', ')}); pass --replace to refit it`,
        );
      doc = unskinned(doc);
    }
    if (!doc.instances.some((i) => doc.meshes[i.mesh]?.primitives.some((p) => p.vertexCount > 0)))
      throw new Error(`${input} has no mesh to fit a skeleton to`);

    const t0 = performance.now();
    const fit = fitSkeleton(fitSurfaces(doc), template, { markers, fingers, spine, toes, facing });
    const fitMs = performance.now() - t0;
    doc = edits.applyFit(doc, fit, { rolls: options.has('rolls') });
    const t1 = performance.now();
    doc = edits.bind(doc, { method: 'automatic' });
    const bindMs = performance.now() - t1;
    const result = await exportGltf(doc, source, {
      format,
      maxInfluences: 4,
      basename: basename(out, extname(out)),
      lastUseOfSource: true,
    });
    for (const warning of [...warnings, ...result.warnings]) output.err(`warning: ${warning}`);
    const low = fit.joints.filter((j) => j.confidence < 0.5).map((j) => j.name);
    output.out(
      `fitted ${fit.joints.length} ${template} joints in ${fitMs.toFixed(0)} ms (height ${fit.height.toPrecision(4)}), ` +
        `bound in ${bindMs.toFixed(0)} ms` +
        (low.length ? `; low confidence (place markers): ${low.join(', ')}` : ''),
    );
    for (const j of fit.joints)
      output.out(`  ${j.name.padEnd(16)} ${j.at.map((x) => x.toPrecision(5)).join(' ')}  ${j.confidence.toFixed(2)}`);
    const written = await writeExport(result, out, { keep: resources });
    output.out(`wrote ${written.join(', ')}`);
    return 0;
  },
};

async function readMarkers(file: string): Promise<FitMarkers> {
  let data: unknown;
  try {
    data = JSON.parse(new TextDecoder().decode(await readRegularFile(file)));
  } catch (error) {
    throw new Error(`--markers ${file}: ${(error as Error).message}`, { cause: error });
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data))
    throw new Error(`--markers ${file}: expected an object of marker name to [x, y, z]`);
  const markers: Record<string, [number, number, number]> = {};
  for (const [name, value] of Object.entries(data)) {
    if (!MARKERS.includes(name as keyof FitMarkers))
      throw new Error(`--markers ${file}: unknown marker "${name}" (known: ${MARKERS.join(', ')})`);
    if (!Array.isArray(value) || value.length !== 3 || !value.every((x) => typeof x === 'number' && Number.isFinite(x)))
      throw new Error(`--markers ${file}: "${name}" must be [x, y, z]`);
    markers[name] = value as [number, number, number];
  }
  return markers;
}

/**
 * The document without its skins: every skinned primitive keeps its rest-pose shape (positions and normals
 * skinned at rest, brought into its node's space), vertex order and count; the old joints that carry no
 * mesh are removed.
 */
function unskinned(doc: RigDocument): RigDocument {
  const runtime = new RigRuntime(doc).evaluate(null, 0);
  const meshes = doc.meshes.map((mesh, m) => {
    const i = doc.instances.findIndex((inst) => inst.mesh === m && inst.skin >= 0);
    if (i < 0) return mesh;
    const node = runtime.pose.worldViews[runtime.layout.indexOf(doc.instances[i].node)];
    const inverse = invertAffine(node);
    return {
      ...mesh,
      primitives: mesh.primitives.map((p, k) => {
        const positions = new Float32Array(p.positions.length);
        const normals = p.normals ? new Float32Array(p.normals.length) : null;
        runtime.skinPrimitive(i, k, positions, normals);
        transform(positions, inverse, 1);
        if (normals) transform(normals, inverse, 0);
        return { ...p, positions, normals, skin: null };
      }),
    };
  });
  const joints = new Set(doc.skins.flatMap((s) => s.joints));
  let next: RigDocument = {
    ...doc,
    meshes,
    skins: [],
    instances: doc.instances.map((inst) => ({ ...inst, skin: -1 })),
  };
  // Children before parents, so that each removed joint has no joint left below it.
  const carriers = new Set(next.instances.map((inst) => inst.node));
  for (const bone of [...doc.skeleton.bones].reverse()) {
    if (!joints.has(bone.name) || carriers.has(bone.name)) continue;
    const index = next.skeleton.bones.findIndex((b) => b.name === bone.name);
    const hasChild = next.skeleton.bones.some((b) => b.parent === index);
    if (!hasChild) next = edits.removeBone(next, bone.name);
  }
  return next;
}

function invertAffine(m: ArrayLike<number>): Float64Array {
  const [a, b, c, , d, e, f, , g, h, k] = Array.from(m);
  const det = a * (e * k - f * h) - d * (b * k - c * h) + g * (b * f - c * e);
  const r = new Float64Array(16);
  r[0] = (e * k - f * h) / det;
  r[1] = (c * h - b * k) / det;
  r[2] = (b * f - c * e) / det;
  r[4] = (f * g - d * k) / det;
  r[5] = (a * k - c * g) / det;
  r[6] = (c * d - a * f) / det;
  r[8] = (d * h - e * g) / det;
  r[9] = (b * g - a * h) / det;
  r[10] = (a * e - b * d) / det;
  for (let i = 0; i < 3; i++) r[12 + i] = -(r[i] * m[12] + r[4 + i] * m[13] + r[8 + i] * m[14]);
  r[15] = 1;
  return r;
}

/** Points (w = 1) or directions (w = 0, renormalized) through an affine matrix, in place. */
function transform(xyz: Float32Array, m: Float64Array, w: number): void {
  for (let v = 0; v < xyz.length; v += 3) {
    const x = xyz[v],
      y = xyz[v + 1],
      z = xyz[v + 2];
    const o = [0, 1, 2].map((c) => m[c] * x + m[4 + c] * y + m[8 + c] * z + w * m[12 + c]);
    const s = w ? 1 : 1 / (Math.hypot(o[0], o[1], o[2]) || 1);
    xyz[v] = o[0] * s;
    xyz[v + 1] = o[1] * s;
    xyz[v + 2] = o[2] * s;
  }
}
