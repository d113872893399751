// G / R / S without a keyboard: on a touch screen (or once a finger or pen was used) the viewport shows Move,
// Rotate and Scale for the active bone, and while one of them runs its axis constraints, Confirm and Cancel —
// the keys they stand for, sent to the same tool (X twice is the bone's own axis, as on the keyboard).
import { useEditor } from '../store/store';
import { useTouchUi } from './touchUi';
import { viewportBridge } from './viewportBridge';

const press = (key: string) => viewportBridge.session?.keyDown({ key, shift: false, ctrl: false, alt: false });

export function TouchTransformBar() {
  const touch = useTouchUi();
  const mode = useEditor((s) => s.mode);
  const active = useEditor((s) => s.active);
  const draft = useEditor((s) => s.draft);
  if (!touch || (mode !== 'pose' && mode !== 'edit')) return null;
  const transforming = draft !== null && viewportBridge.session?.transforming === true;
  return (
    <div className="touch-transform" role="toolbar" aria-label="Transform (touch)">
      {transforming ? (
        <>
          {(['X', 'Y', 'Z'] as const).map((axis) => (
            <button
              key={axis}
              type="button"
              aria-label={`Constrain to ${axis}`}
              onClick={() => press(axis.toLowerCase())}
            >
              {axis}
            </button>
          ))}
          <button type="button" aria-label="Confirm" onClick={() => press('Enter')}>
            ✓
          </button>
          <button type="button" aria-label="Cancel" onClick={() => press('Escape')}>
            ✕
          </button>
        </>
      ) : (
        <>
          <button type="button" disabled={!active} onClick={() => viewportBridge.startPoseDrag('grab')}>
            Move
          </button>
          <button type="button" disabled={!active} onClick={() => viewportBridge.startPoseDrag('rotate')}>
            Rotate
          </button>
          {mode === 'pose' && (
            <button type="button" disabled={!active} onClick={() => viewportBridge.startPoseDrag('scale')}>
              Scale
            </button>
          )}
        </>
      )}
    </div>
  );
}
