// The typed error of the fit: what about the mesh stops a skeleton from being fitted.
/** Why a mesh cannot be fitted. */
export class FitError extends Error {
  constructor(
    readonly code: 'no-mesh' | 'flat' | 'no-limbs',
    message: string,
  ) {
    super(message);
    this.name = 'FitError';
  }
}
