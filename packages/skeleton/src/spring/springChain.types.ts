// Spring bones as document data: chains the user marks (hair, a tail, a skirt's strand) that swing after the
// pose instead of being keyed. glTF has no springs; a VRM 1.0 export writes them as VRMC_springBone, and the
// settings are VRM's, so what the viewport previews is what a VRM viewer plays.

/** VRMC_springBone's joint settings, the same for every bone of a chain. */
export interface SpringSettings {
  /** How strongly each bone returns to its pose direction, per second (VRM: stiffness, ≥ 0). */
  readonly stiffness: number;
  /** Gravity's pull, in metres per second (VRM: gravityPower, ≥ 0). */
  readonly gravityPower: number;
  /** Which way gravity pulls, a unit vector in world space (VRM: gravityDir). */
  readonly gravityDir: readonly [number, number, number];
  /** Share of the velocity lost per update, 0..1 (VRM: dragForce). */
  readonly dragForce: number;
  /** The radius of each joint's sphere against colliders, in metres (VRM: hitRadius, ≥ 0). */
  readonly hitRadius: number;
}

/** VRM 1.0's defaults (VRMC_springBone.joint schema), except a little gravity, which hair and tails have. */
export const SPRING_DEFAULTS: SpringSettings = {
  stiffness: 1,
  gravityPower: 0.2,
  gravityDir: [0, -1, 0],
  dragForce: 0.5,
  hitRadius: 0.02,
};

/**
 * A marked chain: bones from its root down to its tip, each the parent of the next. As in VRM, each bone swings
 * toward the next one; the tip is the last joint, which only gives the one above it its direction.
 */
export interface SpringChainSpec extends SpringSettings {
  /** Unique among the document's chains ("Hair", "Tail"). */
  readonly name: string;
  readonly bones: readonly string[];
}
