// The 3D view: a canvas, and the viewport session (tools/viewportSession.ts) that draws on it and owns its input.
import { useEffect, useRef, useState } from 'react';
import { Renderer } from '@bonework/renderer';
import { paintSettings } from '../paint/paintSettings';
import { editorStore } from '../store/store';
import { attachDomInput, canvasSurface, domBrushCursor } from '../tools/domInput';
import { ViewportSession } from '../tools/viewportSession';
import { MarkersOverlay } from '../fit/MarkersOverlay';
import { TouchTransformBar } from './TouchTransformBar';
import { viewportBridge } from './viewportBridge';

export function Viewport() {
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const [failure, setFailure] = useState<string | null>(null);

  useEffect(() => {
    const canvas = canvasRef.current!;
    let renderer: Renderer;
    try {
      renderer = new Renderer(canvas, { preserveDrawingBuffer: true });
    } catch (error) {
      // eslint-disable-next-line react-hooks/set-state-in-effect -- WebGL2 can fail only once the canvas exists
      setFailure((error as Error).message);
      return;
    }
    const cursor = domBrushCursor();
    const session = new ViewportSession({
      renderer,
      picker: renderer,
      surface: canvasSurface(canvas),
      clock: {
        requestFrame: (callback) => requestAnimationFrame(callback),
        cancelFrame: (id) => cancelAnimationFrame(id),
      },
      cursor,
      store: editorStore,
      paint: paintSettings,
    });
    const detachInput = attachDomInput(session, canvas);
    const observer = new ResizeObserver(() => {
      renderer.resize();
      session.schedule();
    });
    observer.observe(canvas);
    viewportBridge.attach(session, canvas);
    session.start();
    return () => {
      viewportBridge.attach(null);
      session.dispose();
      detachInput();
      observer.disconnect();
      cursor.remove();
      renderer.dispose();
    };
  }, []);

  return (
    <section className="viewport" aria-label="3D view">
      <canvas ref={canvasRef} role="application" aria-label="Viewport" tabIndex={0} className="viewport-canvas" />
      <TouchTransformBar />
      <MarkersOverlay />
      {failure && (
        <p className="viewport-failure" role="status">
          The viewport cannot draw: {failure}
        </p>
      )}
    </section>
  );
}
