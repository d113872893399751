import { basename, extname } from 'node:path';
import { edits, SPRING_DEFAULTS, type RigDocument, type SpringSettings } from '@bonework/skeleton';
import { exportGltf } from '../../export/exportGltf';
import { BONE_NAMINGS, type BoneNaming } from '../../export/presets/boneNames';
import { PRESETS, presetById } from '../../export/presets/presets';
import type { VrmMeta } from '../../export/presets/vrm';
import type { PresetOptions } from '../../export/presets/applyPreset';
import { importGltfFile, writeExport } from '../../node';
import { parseArgs, UsageError, type Command } from '../args';

const VRM_CHOICES = {
  'vrm-permission': ['onlyAuthor', 'onlySeparatelyLicensedPerson', 'everyone'],
  'vrm-commercial': ['personalNonProfit', 'personalProfit', 'corporation'],
  'vrm-credit': ['required', 'unnecessary'],
  'vrm-modification': ['prohibited', 'allowModification', 'allowModificationRedistribution'],
  'vrm-redistribution': ['yes', 'no'],
} as const;

/** --spring-* options → the VRMC_springBone setting each sets, with its range. */
const SPRING_SETTINGS = {
  'spring-stiffness': ['stiffness', Infinity],
  'spring-gravity': ['gravityPower', Infinity],
  'spring-drag': ['dragForce', 1],
  'spring-radius': ['hitRadius', Infinity],
} as const;

const VALUED = [
  'max-influences',
  'preset',
  'naming',
  'max-deformation',
  'vrm-name',
  'vrm-author',
  ...Object.keys(VRM_CHOICES),
  'spring',
  ...Object.keys(SPRING_SETTINGS),
];

export const convert: Command = {
  name: 'convert',
  summary: 'import into the Bonework model and export again (.glb or .gltf by OUT), for an engine with --preset',
  usage: `rig convert IN OUT [--max-influences 4|8] [--preset NAME] [--naming NAME] [--in-place] [--max-deformation F]
                [--vrm-name TEXT] [--vrm-author "A, B"] [--vrm-permission …] [--vrm-commercial …] [--vrm-credit …]
                [--vrm-redistribution yes|no] [--vrm-modification …]
                [--spring ROOT[..TIP],…] [--spring-stiffness F] [--spring-gravity F] [--spring-drag F] [--spring-radius F]

Imports IN into the Bonework rig model and exports it to OUT: a .glb, or a .gltf with its .bin (and images)
beside it, named after OUT (out.bin, out_img0.png). Each mesh keeps its joint influences per vertex (4, or 8
as JOINTS_1/WEIGHTS_1); --max-influences 4 keeps the 4 largest, renormalized. What could not be kept is
printed as a warning.
Only files inside IN's folder are read (a URI out of it is refused) and none of them is overwritten.

--preset (default gltf):
${PRESETS.map((p) => `  ${p.id.padEnd(7)} ${p.label}\n${p.does.map((d) => `            - ${d}`).join('\n')}`).join('\n')}
--naming: bone names for the preset's engine (${BONE_NAMINGS.map((n) => n.id).join(', ')}; each preset offers some).
--in-place: the hips' travel over the ground taken out of every clip.
--max-deformation F: refuse (exit 1) when limiting influences moves a vertex by more than F of the model's size.
--vrm-*: the VRM meta (--vrm-author is required for --preset vrm; names comma-separated).
--spring: chains to mark as spring bones (hair, a tail), each named after its ROOT bone and running down to TIP,
  or without ..TIP through only children to the end; --preset vrm writes them as VRMC_springBone, every preset
  keeps them in extras. --spring-*: their stiffness, gravity power, drag force (0..1) and hit radius
  (defaults: stiffness ${SPRING_DEFAULTS.stiffness}, gravity ${SPRING_DEFAULTS.gravityPower}, drag ${SPRING_DEFAULTS.dragForce}, radius ${SPRING_DEFAULTS.hitRadius}).`,
  async run(argv, output) {
    const { positional, options } = parseArgs(argv, VALUED, ['in-place']);
    if (positional.length !== 2) throw new UsageError('convert needs IN and OUT');
    const [input, out] = positional;
    const format =
      extname(out).toLowerCase() === '.gltf' ? 'gltf' : extname(out).toLowerCase() === '.glb' ? 'glb' : null;
    if (!format) throw new UsageError(`OUT must end in .glb or .gltf: ${out}`);
    const max = options.get('max-influences');
    if (max !== undefined && max !== '4' && max !== '8') throw new UsageError('--max-influences must be 4 or 8');
    const presetOptions = readPresetOptions(options);
    const springs = readSpringOptions(options);
    const imported = await importGltfFile(input);
    const { source, warnings, resources } = imported;
    const document = markSprings(imported.document, springs);
    if (springs.chains.length > 0 && presetOptions.preset !== 'vrm')
      output.err(
        'warning: spring chains are written as VRMC_springBone by --preset vrm; this file keeps them in extras',
      );
    const result = await exportGltf(document, source, {
      format,
      maxInfluences: max === undefined ? undefined : max === '8' ? 8 : 4,
      basename: basename(out, extname(out)),
      lastUseOfSource: true,
      ...presetOptions,
    });
    for (const warning of [...warnings, ...result.warnings]) output.err(`warning: ${warning}`);
    const written = await writeExport(result, out, { keep: resources });
    output.out(`wrote ${written.join(', ')}`);
    return 0;
  },
};

/** The preset options, checked as usage (a wrong name is exit 2, before the input is read). */
function readPresetOptions(options: ReadonlyMap<string, string | true>) {
  const text = (name: string) => {
    const value = options.get(name);
    return typeof value === 'string' ? value : undefined;
  };
  const presetId = text('preset') ?? 'gltf';
  const preset = presetById(presetId);
  if (!preset) throw new UsageError(`--preset must be one of ${PRESETS.map((p) => p.id).join(', ')}`);
  const naming = text('naming') as BoneNaming | undefined;
  if (naming !== undefined && !preset.namings.includes(naming))
    throw new UsageError(`--naming for --preset ${preset.id} must be one of ${preset.namings.join(', ')}`);
  const deformation = text('max-deformation');
  const maxDeformation = deformation === undefined ? undefined : Number(deformation);
  if (maxDeformation !== undefined && !(maxDeformation >= 0))
    throw new UsageError('--max-deformation must be a number ≥ 0 (a share of the model size, e.g. 0.001)');
  for (const [name, choices] of Object.entries(VRM_CHOICES)) {
    const value = text(name);
    if (value !== undefined && !(choices as readonly string[]).includes(value))
      throw new UsageError(`--${name} must be one of ${choices.join(', ')}`);
  }
  const redistribution = text('vrm-redistribution');
  const vrm: VrmMeta = {
    name: text('vrm-name'),
    authors: text('vrm-author')?.split(','),
    avatarPermission: text('vrm-permission') as VrmMeta['avatarPermission'],
    commercialUsage: text('vrm-commercial') as VrmMeta['commercialUsage'],
    creditNotation: text('vrm-credit') as VrmMeta['creditNotation'],
    allowRedistribution: redistribution === undefined ? undefined : redistribution === 'yes',
    modification: text('vrm-modification') as VrmMeta['modification'],
  };
  const presetOptions: PresetOptions = { naming, inPlace: options.get('in-place') === true, maxDeformation, vrm };
  return { preset: preset.id, presetOptions };
}

interface SpringOptions {
  readonly chains: readonly { root: string; tip: string | null }[];
  readonly settings: Partial<SpringSettings>;
}

/** --spring and --spring-*, checked as usage; the bones are checked against the file once it is read. */
function readSpringOptions(options: ReadonlyMap<string, string | true>): SpringOptions {
  const value = options.get('spring');
  const chains = (typeof value === 'string' ? value.split(',') : [])
    .map((part) => part.trim())
    .filter(Boolean)
    .map((part) => {
      const [root, tip, ...more] = part.split('..');
      if (!root || tip === '' || more.length > 0) throw new UsageError(`--spring: "${part}" is not ROOT or ROOT..TIP`);
      return { root, tip: tip ?? null };
    });
  const settings: Record<string, number> = {};
  for (const [name, [key, max]] of Object.entries(SPRING_SETTINGS)) {
    const text = options.get(name);
    if (typeof text !== 'string') continue;
    const number = Number(text);
    if (!(text.trim() !== '' && number >= 0 && number <= max))
      throw new UsageError(`--${name} must be a number ≥ 0${max === 1 ? ' and ≤ 1' : ''}`);
    settings[key] = number;
  }
  return { chains, settings };
}

/** The document with the --spring chains marked (an EditError, exit 1, names a chain that cannot be one). */
function markSprings(document: RigDocument, { chains, settings }: SpringOptions): RigDocument {
  let doc = document;
  for (const { root, tip } of chains) {
    const bones = tip ? edits.springChainBones(doc.skeleton, root, tip) : edits.springChainDown(doc.skeleton, root);
    doc = edits.addSpringChain(doc, { name: root, bones, ...settings });
  }
  return doc;
}
