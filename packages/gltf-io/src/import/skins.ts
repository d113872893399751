import type { Node, Skin as GltfSkin } from '@gltf-transform/core';
import type { Skin } from '@bonework/skeleton';
import { readFloats } from './accessors';
import { identityMatrices } from './shared';

/** A glTF skin: joints in file order, inverse bind matrices (identity when the accessor is missing). */
export function importSkin(
  skin: GltfSkin,
  index: number,
  boneName: (node: Node) => string,
  warn: (message: string) => void,
): Skin {
  const joints = skin.listJoints().map(boneName);
  const accessor = skin.getInverseBindMatrices();
  let inverseBindMatrices: Float32Array;
  if (accessor && accessor.getCount() === joints.length) {
    inverseBindMatrices = readFloats(accessor);
  } else {
    if (accessor)
      warn(`skins[${index}]: ${accessor.getCount()} inverse bind matrices for ${joints.length} joints; identity used`);
    inverseBindMatrices = identityMatrices(joints.length);
  }
  const root = skin.getSkeleton();
  return { name: skin.getName(), joints, inverseBindMatrices, skeletonRoot: root ? boneName(root) : null };
}
