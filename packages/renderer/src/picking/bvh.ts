// The triangle BVH is packages/skeleton's (one copy, shared with the automatic weights' visibility test).
export { TriangleBvh, createHit, type Facing, type TriangleHit } from '@bonework/skeleton';
