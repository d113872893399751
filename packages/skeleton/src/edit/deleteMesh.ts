// Delete a mesh: its instances go, the instances after it point at the shifted indices, and a skin no
// instance uses any more goes with it. The nodes that carried it stay (they are scene nodes like any bone).
import type { RigDocument } from '../document';
import { EditError } from './editError';

export function deleteMesh(doc: RigDocument, mesh: number): RigDocument {
  if (!doc.meshes[mesh]) throw new EditError('unknown-mesh', `there is no mesh ${mesh}`);
  const kept = doc.instances.filter((inst) => inst.mesh !== mesh);
  const usedSkins = new Set(kept.map((inst) => inst.skin));
  // A skin goes only when the deleted mesh was its last user; a skin no instance used before stays.
  const dropped = new Set(
    doc.instances
      .filter((inst) => inst.mesh === mesh && inst.skin >= 0 && !usedSkins.has(inst.skin))
      .map((i) => i.skin),
  );
  const skinIndex = new Int32Array(doc.skins.length);
  let next = 0;
  doc.skins.forEach((_, s) => (skinIndex[s] = dropped.has(s) ? -1 : next++));
  return {
    ...doc,
    meshes: doc.meshes.filter((_, m) => m !== mesh),
    skins: dropped.size ? doc.skins.filter((_, s) => !dropped.has(s)) : doc.skins,
    instances: kept.map((inst) =>
      inst.mesh > mesh || (inst.skin >= 0 && skinIndex[inst.skin] !== inst.skin)
        ? {
            ...inst,
            mesh: inst.mesh > mesh ? inst.mesh - 1 : inst.mesh,
            skin: inst.skin < 0 ? -1 : skinIndex[inst.skin],
          }
        : inst,
    ),
  };
}
