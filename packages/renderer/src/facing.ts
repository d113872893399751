// Which side of a triangle is its front, as glTF says: the counter-clockwise one, turned clockwise where the
// transform placing the vertices mirrors (a negative determinant). A skinned mesh's vertices are placed by
// B_j · IBM_j = N · T_j, not by its node N alone, so its first joint's skin matrix T_0 counts too (a mirrored
// joint or inverse bind matrix turns it inside out otherwise). The draw's front face and the picker share this.
import { mat4 } from 'gl-matrix';

/** Whether `model` (N), times the first skin matrix T_0 when the mesh is skinned, mirrors. */
export function placesMirrored(model: ArrayLike<number>, skinMatrices: ArrayLike<number> | null): boolean {
  let det = mat4.determinant(model as mat4);
  if (skinMatrices && skinMatrices.length >= 16) det *= mat4.determinant(skinMatrices as mat4);
  return det < 0;
}
