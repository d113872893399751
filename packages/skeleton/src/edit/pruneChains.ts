// After a skeleton edit (a bone deleted, reparented) the IK and spring chains that no longer fit are dropped,
// so that every chain in a document still solves, simulates and exports.
import type { RigDocument } from '../document';
import { pruneIkChains } from './ikChains';
import { pruneSpringChains } from './springChains';

export const pruneChains = (doc: RigDocument): RigDocument => pruneSpringChains(pruneIkChains(doc));
