// VRM 1.0 avatars (VRMC_vrm): the humanoid bone map comes from the bone roles @bonework/skeleton finds (its
// role names are VRM's); the spec's rules are checked before writing: the required bones are there (else the
// list of what is missing), each bone lies below the nearest humanoid bone its parent role allows. Meta (name,
// authors, licence fields) is the user's; look-at and first person get defaults a VRM viewer accepts.
import { Extension, type Document, type Node, type ReaderContext, type WriterContext } from '@gltf-transform/core';
import { bodyPlan, humanoidRoles, restWorldMatrices, type RigDocument } from '@bonework/skeleton';
import { ExportError } from './exportError';

/** VRM 1.0's required humanoid bones (humanoid.md). */
export const VRM_REQUIRED_BONES = [
  'hips',
  'spine',
  'head',
  'leftUpperArm',
  'leftLowerArm',
  'leftHand',
  'rightUpperArm',
  'rightLowerArm',
  'rightHand',
  'leftUpperLeg',
  'leftLowerLeg',
  'leftFoot',
  'rightUpperLeg',
  'rightLowerLeg',
  'rightFoot',
] as const;

/** The humanoid bone each VRM bone hangs below (the spec's parent table; optional parents are skipped). */
const PARENT: Record<string, string | null> = {
  hips: null,
  spine: 'hips',
  chest: 'spine',
  upperChest: 'chest',
  neck: 'upperChest',
  head: 'neck',
};
for (const side of ['left', 'right']) {
  Object.assign(PARENT, {
    [`${side}UpperLeg`]: 'hips',
    [`${side}LowerLeg`]: `${side}UpperLeg`,
    [`${side}Foot`]: `${side}LowerLeg`,
    [`${side}Toes`]: `${side}Foot`,
    [`${side}Shoulder`]: 'upperChest',
    [`${side}UpperArm`]: `${side}Shoulder`,
    [`${side}LowerArm`]: `${side}UpperArm`,
    [`${side}Hand`]: `${side}LowerArm`,
  });
  for (const finger of ['Thumb', 'Index', 'Middle', 'Ring', 'Little']) {
    const segments = finger === 'Thumb' ? ['Metacarpal', 'Proximal', 'Distal'] : ['Proximal', 'Intermediate', 'Distal'];
    segments.forEach(
      (s, i) => (PARENT[`${side}${finger}${s}`] = i === 0 ? `${side}Hand` : `${side}${finger}${segments[i - 1]}`),
    );
  }
}

/** The VRM fields a user fills in (VRMC_vrm meta); the rest take the most careful defaults. */
export interface VrmMeta {
  readonly name?: string;
  readonly authors?: readonly string[];
  readonly version?: string;
  readonly copyrightInformation?: string;
  readonly contactInformation?: string;
  readonly avatarPermission?: 'onlyAuthor' | 'onlySeparatelyLicensedPerson' | 'everyone';
  readonly commercialUsage?: 'personalNonProfit' | 'personalProfit' | 'corporation';
  readonly creditNotation?: 'required' | 'unnecessary';
  readonly allowRedistribution?: boolean;
  readonly modification?: 'prohibited' | 'allowModification' | 'allowModificationRedistribution';
}

/** role → bone name, checked against the spec's rules. */
export function vrmHumanoid(doc: RigDocument, warn: (message: string) => void): Map<string, string> {
  const roles = humanoidRoles(doc.skeleton);
  const bones = doc.skeleton.bones;
  // The role finder reads a quadruped's fore legs as arms (so that clips retarget onto it): a fox would pass.
  if (bodyPlan(doc.skeleton) === 'quadruped')
    throw new ExportError(
      'vrm-not-humanoid',
      'VRM humanoid',
      'the rig stands on four legs (its fore legs reach the ground as its feet do), and VRM 1.0 avatars are humanoids; export with another preset',
    );
  const missing = VRM_REQUIRED_BONES.filter((role) => !roles.has(role));
  if (missing.length > 0)
    throw new ExportError(
      'vrm-missing-bones',
      'VRM humanoid',
      `no bone reads as ${missing.join(', ')} (VRM 1.0 requires ${VRM_REQUIRED_BONES.length} bones: hips, spine, head, both arms, hands and legs); name or add them, or export with another preset`,
    );
  const below = (bone: number, ancestor: number) => {
    for (let b = bones[bone].parent; b >= 0; b = bones[b].parent) if (b === ancestor) return true;
    return false;
  };
  const byBone = new Map<number, string>();
  for (const [role, { bone }] of roles) {
    const other = byBone.get(bone);
    if (other)
      throw new ExportError('vrm-bad-humanoid', `bone "${bones[bone].name}"`, `reads as both ${other} and ${role}`);
    byBone.set(bone, role);
    let parent = PARENT[role];
    while (parent && !roles.has(parent)) parent = PARENT[parent];
    if (parent && !below(bone, roles.get(parent)!.bone))
      throw new ExportError(
        'vrm-bad-humanoid',
        `bone "${bones[bone].name}"`,
        `is the ${role}, so it must be below the ${parent} "${bones[roles.get(parent)!.bone].name}", and is not`,
      );
  }
  // VRM avatars face +Z, their left on +X.
  const world = restWorldMatrices(doc.skeleton);
  const x = (role: string) => world[16 * roles.get(role)!.bone + 12];
  if (x('leftUpperLeg') < x('rightUpperLeg'))
    warn('VRM: the left leg is on -X, so the avatar faces -Z; VRM viewers expect +Z (turn the model before exporting)');
  return new Map([...roles].map(([role, { bone }]) => [role, bones[bone].name]));
}

export function vrmMetaJson(meta: VrmMeta, documentName: string): Record<string, unknown> {
  const authors = (meta.authors ?? []).map((a) => a.trim()).filter(Boolean);
  if (authors.length === 0)
    throw new ExportError(
      'bad-option',
      'VRM meta.authors',
      'is empty; a VRM names at least one author (fill in Author)',
    );
  const name = (meta.name ?? '').trim() || documentName || 'avatar';
  const optional = Object.fromEntries(
    (['version', 'copyrightInformation', 'contactInformation'] as const)
      .filter((key) => meta[key]?.trim())
      .map((key) => [key, meta[key]!.trim()]),
  );
  return {
    name,
    authors,
    ...optional,
    licenseUrl: 'https://vrm.dev/licenses/1.0/',
    avatarPermission: meta.avatarPermission ?? 'onlyAuthor',
    allowExcessivelyViolentUsage: false,
    allowExcessivelySexualUsage: false,
    commercialUsage: meta.commercialUsage ?? 'personalNonProfit',
    allowPoliticalOrReligiousUsage: false,
    allowAntisocialOrHateUsage: false,
    creditNotation: meta.creditNotation ?? 'required',
    allowRedistribution: meta.allowRedistribution ?? false,
    modification: meta.modification ?? 'prohibited',
  };
}

interface VrmData {
  readonly humanoid: ReadonlyMap<string, Node>;
  readonly meta: Record<string, unknown>;
  readonly meshNodes: readonly Node[];
}

/** Writes VRMC_vrm from nodes of the Document (their indices are known only while writing). */
export class VrmExtension extends Extension {
  static override EXTENSION_NAME = 'VRMC_vrm';
  override readonly extensionName = 'VRMC_vrm';
  data: VrmData | null = null;

  override read(_context: ReaderContext): this {
    return this; // never registered for reading: an input's VRMC_vrm is rebuilt from the roles on export
  }

  override write(context: WriterContext): this {
    if (!this.data) return this;
    const index = (node: Node) => context.nodeIndexMap.get(node)!;
    const humanBones = Object.fromEntries([...this.data.humanoid].map(([role, node]) => [role, { node: index(node) }]));
    const json = context.jsonDoc.json;
    json.extensions ??= {};
    json.extensions.VRMC_vrm = {
      specVersion: '1.0',
      meta: this.data.meta,
      humanoid: { humanBones },
      // No expressions of its own (no blend shapes are made), but the object: viewers look at with it present.
      expressions: { preset: {}, custom: {} },
      firstPerson: { meshAnnotations: this.data.meshNodes.map((node) => ({ node: index(node), type: 'auto' })) },
      lookAt: {
        type: 'bone',
        offsetFromHeadBone: [0, 0.06, 0],
        rangeMapHorizontalInner: { inputMaxValue: 90, outputScale: 10 },
        rangeMapHorizontalOuter: { inputMaxValue: 90, outputScale: 10 },
        rangeMapVerticalDown: { inputMaxValue: 90, outputScale: 10 },
        rangeMapVerticalUp: { inputMaxValue: 90, outputScale: 10 },
      },
    };
    return this;
  }
}

/** Adds VRMC_vrm to a written Document whose bones carry the names in `names` (unique, as presets write them). */
export function attachVrm(
  gltf: Document,
  humanoid: ReadonlyMap<string, string>,
  meta: Record<string, unknown>,
  meshBones: readonly string[],
): void {
  const nodes = new Map(
    gltf
      .getRoot()
      .listNodes()
      .map((node) => [node.getName(), node]),
  );
  const node = (name: string) => {
    const found = nodes.get(name);
    if (!found) throw new ExportError('vrm-bad-humanoid', `bone "${name}"`, 'was not written');
    return found;
  };
  const extension = gltf.createExtension(VrmExtension);
  extension.data = {
    humanoid: new Map([...humanoid].map(([role, name]) => [role, node(name)])),
    meta,
    meshNodes: [...new Set(meshBones)].map(node),
  };
}
