// Typed errors of weight painting: callers branch on `code`, never on message text.

export type PaintErrorCode =
  | 'bad-length' // positions, weights or a table disagree on the vertex count
  | 'bad-limit' // the influence limit is not 1..8
  | 'bad-vertex' // a vertex index is out of range
  | 'no-adjacency'; // the Smooth brush or tool needs the surface's adjacency

export class PaintError extends Error {
  override readonly name = 'PaintError';
  constructor(
    readonly code: PaintErrorCode,
    message: string,
  ) {
    super(message);
  }
}
