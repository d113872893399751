// The bottom area, which the timeline (issue 8) will fill: for now clip picker, play/pause and a time slider.
import { useEditor } from '../store/store';

export function Timeline() {
  const clips = useEditor((s) => s.edit.rig.clips);
  const playback = useEditor((s) => s.playback);
  const setPlayback = useEditor((s) => s.setPlayback);
  const togglePlay = useEditor((s) => s.togglePlay);
  const clip = playback.clip !== null ? clips[playback.clip] : undefined;
  const duration = clip?.duration ?? 0;

  return (
    <section className="timeline panel" aria-label="Timeline">
      <label className="field">
        <span>Clip</span>
        <select
          aria-label="Clip"
          value={playback.clip ?? -1}
          onChange={(e) => {
            const value = Number(e.currentTarget.value);
            setPlayback({ clip: value < 0 ? null : value, time: 0, playing: value >= 0 && playback.playing });
          }}
        >
          <option value={-1}>(rest pose)</option>
          {clips.map((c, i) => (
            <option key={i} value={i}>
              {c.name || `clip ${i}`}
            </option>
          ))}
        </select>
      </label>
      <button type="button" className="play" onClick={togglePlay} disabled={clips.length === 0} aria-label={playback.playing ? 'Pause' : 'Play'}>
        {playback.playing ? '❚❚' : '▶'}
      </button>
      <input
        className="time-slider"
        type="range"
        aria-label="Time"
        min={0}
        max={duration || 1}
        step={1 / 120}
        value={Math.min(playback.time, duration || 1)}
        disabled={!clip}
        onChange={(e) => setPlayback({ time: Number(e.currentTarget.value), playing: false })}
      />
      <output className="time-readout" aria-label="Current time">
        {playback.time.toFixed(2)} s / {duration.toFixed(2)} s
      </output>
    </section>
  );
}
