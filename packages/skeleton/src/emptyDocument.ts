// The empty document: no bones, meshes or clips, one empty scene ("New" in the editor, and where tests and
// templates start).
import type { RigDocument } from './document';

export function emptyRigDocument(name = 'Untitled'): RigDocument {
  return {
    name,
    skeleton: { bones: [] },
    skins: [],
    meshes: [],
    instances: [],
    materials: [],
    images: [],
    clips: [],
    scenes: [{ name: 'Scene', roots: [] }],
    scene: 0,
  };
}
