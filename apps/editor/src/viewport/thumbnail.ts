// A pose's thumbnail: the viewport's picture as last drawn (its canvas keeps its drawing buffer), the middle
// square of it scaled down to a few kilobytes of JPEG, so that it can live in the document, the autosave and
// the glTF's extras beside the pose. Null where the browser cannot give a picture (no 2D context).
export const THUMBNAIL_SIZE = 96;

export function captureThumbnail(source: HTMLCanvasElement, size = THUMBNAIL_SIZE): string | null {
  const { width, height } = source;
  if (width === 0 || height === 0) return null;
  const side = Math.min(width, height);
  const target = document.createElement('canvas');
  target.width = target.height = size;
  const context = target.getContext('2d');
  if (!context) return null;
  context.drawImage(source, (width - side) / 2, (height - side) / 2, side, side, 0, 0, size, size);
  try {
    return target.toDataURL('image/jpeg', 0.8);
  } catch {
    return null; // a tainted canvas (never ours, but a picture is not worth failing the save for)
  }
}
