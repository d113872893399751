// Crossfade in the preview: from the clip playing to another over a duration, drawn live by the core's Player
// (it keeps the old clip playing and blends its pose into the new one's). The fade is view state: the playhead
// switches to the new clip (at the time the fade starts it from), the document never changes.
import { Player, type RigRuntime } from '@bonework/skeleton';

export interface Crossfade {
  /** Document clips by index: fading out, at `fromTime` when the fade began, and fading in from `toTime`. */
  readonly from: number;
  readonly fromTime: number;
  readonly to: number;
  readonly toTime: number;
  /** Seconds; > 0. */
  readonly duration: number;
}

/** The preview's player: made when a fade starts, advanced each frame, dropped when the fade ends. */
export class CrossfadePreview {
  private fade: Crossfade | null = null;
  private runtime: RigRuntime | null = null;
  private player: Player | null = null;

  /** Share of the new clip in the pose (1 when no fade runs). */
  get weight(): number {
    return this.player?.fadeWeight ?? 1;
  }

  /**
   * Poses `runtime` for `fade` after `dt` more seconds, the new clip at the playhead `time`, world matrices
   * included. False (the runtime left alone) when there is no fade, it has ended, or it cannot run: a document
   * that changed under it (another runtime) or a clip it names that is gone.
   */
  pose(runtime: RigRuntime, fade: Crossfade | null, dt: number, time: number, loop: boolean): boolean {
    if (!fade) return this.stop();
    if (fade !== this.fade) {
      if (!(fade.duration > 0) || !runtime.doc.clips[fade.from] || !runtime.doc.clips[fade.to]) return this.stop();
      const player = new Player(runtime.pose, runtime.clipBinding(fade.from));
      player.mode = loop ? 'loop' : 'clamp';
      player.setTime(fade.fromTime).play();
      player.crossfade(runtime.clipBinding(fade.to), fade.duration, fade.toTime);
      this.fade = fade;
      this.runtime = runtime;
      this.player = player;
    } else if (runtime !== this.runtime || !this.player) {
      return this.stop();
    } else {
      this.player.update(dt);
    }
    if (this.player.fadeWeight >= 1) return this.stop();
    // The new clip follows the timeline's playhead (its play range and loop), the old one the player's clock.
    this.player.setTime(time);
    runtime.pose.computeWorld();
    return true;
  }

  private stop(): false {
    this.fade = null;
    this.runtime = null;
    this.player = null;
    return false;
  }
}
