// The spring bones' preview in the viewport: while a clip plays in Pose or Object mode, the chains the document
// marks swing on the drawn pose (skeleton's SpringSimulator, VRM's rule, so it is what a VRM viewer plays).
// Paused, scrubbed or in Edit mode the pose is the clip's alone, and the swing starts over from it on play.
// The document never changes: the swing is drawn, not keyed.
import type { RigRuntime, SpringChainSpec } from '@bonework/skeleton';
import { SpringSimulator } from '@bonework/skeleton';

export class SpringPreview {
  private simulator: SpringSimulator | null = null;
  private runtime: RigRuntime | null = null;
  private chains: readonly SpringChainSpec[] | null = null;

  /** After the frame's pose is computed: swings the chains by `dt` seconds while `playing`, else forgets them. */
  update(runtime: RigRuntime, chains: readonly SpringChainSpec[] | undefined, playing: boolean, dt: number): void {
    if (!playing || !chains?.length) {
      this.simulator = null;
      return;
    }
    if (!this.simulator || this.runtime !== runtime || this.chains !== chains) {
      // A new rig or new marks: start at rest in this frame's pose.
      this.simulator = new SpringSimulator(runtime.layout, chains).reset(runtime.pose);
      this.runtime = runtime;
      this.chains = chains;
      return;
    }
    this.simulator.step(runtime.pose, dt);
  }
}
