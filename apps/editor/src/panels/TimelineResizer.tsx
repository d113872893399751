// The timeline's top edge, dragged (or moved with the arrow keys) to make the timeline taller or shorter; the
// height is kept per device with the other panel settings.
import { useRef } from 'react';
import { useEditor } from '../store/store';
import { MIN_TIMELINE_HEIGHT, clampTimelineHeight } from './panelLayout';

const KEY_STEP = 16;

export function TimelineResizer({ height }: { height: number }) {
  const setLayout = useEditor((s) => s.setPanelLayout);
  const drag = useRef<{ y: number; height: number } | null>(null);
  const resize = (to: number) => setLayout({ timelineHeight: clampTimelineHeight(to) });

  return (
    <div
      className="timeline-resizer"
      role="separator"
      aria-orientation="horizontal"
      aria-label="Resize timeline"
      aria-valuenow={height}
      aria-valuemin={MIN_TIMELINE_HEIGHT}
      aria-valuemax={clampTimelineHeight(Infinity)}
      tabIndex={0}
      onPointerDown={(e) => {
        if (e.button !== 0) return;
        e.currentTarget.setPointerCapture(e.pointerId);
        drag.current = { y: e.clientY, height };
      }}
      onPointerMove={(e) => {
        const d = drag.current;
        if (d) resize(d.height + d.y - e.clientY); // up: taller
      }}
      onPointerUp={() => (drag.current = null)}
      onPointerCancel={() => (drag.current = null)}
      onKeyDown={(e) => {
        if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
        e.preventDefault();
        resize(height + (e.key === 'ArrowUp' ? KEY_STEP : -KEY_STEP));
      }}
    />
  );
}
