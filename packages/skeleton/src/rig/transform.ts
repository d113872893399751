/** A 3-vector as plain data: [x, y, z]. */
export type Vec3 = [number, number, number];
/** A unit quaternion as plain data, glTF order: [x, y, z, w]. */
export type Quat = [number, number, number, number];

/** A local transform as glTF writes it: translation, rotation (unit quaternion), scale. */
export interface Transform {
  readonly translation: Vec3;
  readonly rotation: Quat;
  readonly scale: Vec3;
}

export const IDENTITY_TRANSFORM: Transform = Object.freeze({
  translation: [0, 0, 0] as Vec3,
  rotation: [0, 0, 0, 1] as Quat,
  scale: [1, 1, 1] as Vec3,
});
