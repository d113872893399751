// Typed refusals of the document edits: callers branch on `code`; the message names the part and is fit to show.

export type EditErrorCode =
  | 'root-joint' // a root bone that deforms a mesh cannot be deleted: its vertices would follow nothing
  | 'carries-mesh' // a bone that carries a mesh cannot be deleted: the mesh would lose its place
  | 'no-mesh' // a bind needs a mesh with primitives
  | 'no-bones' // a bind needs bones to bind to
  | 'not-bound' // a weight transfer's source has no skin to take weights from
  | 'same-mesh' // a weight transfer from a mesh onto itself
  | 'unknown-mesh' // no mesh (or instance) at that index
  | 'unknown-clip' // no clip at that index
  | 'unknown-bone' // no bone of that name
  | 'unknown-ik-chain' // no IK chain ends at that bone
  | 'chain-too-long' // an IK chain longer than the bones above its tip
  | 'zero-length-bone' // an IK chain through a bone with no length
  | 'bad-ik-chain' // an IK chain's length, kind, pole or pin is not valid
  | 'bad-spring-chain' // a spring chain that is not a line of bones down the skeleton, or bad settings
  | 'unknown-spring-chain' // no spring chain of that name
  | 'bad-influence-limit' // an influence limit other than 4 or 8
  | 'bad-weight-fix'; // a weight fix for a bone or threshold that is not valid

/** An edit the document refuses; the document it was given is unchanged. */
export class EditError extends Error {
  override readonly name = 'EditError';
  constructor(
    readonly code: EditErrorCode,
    message: string,
  ) {
    super(message);
  }
}
