// Helpers for the editor end-to-end tests: start the app, read the viewport, drive fields and the timeline, handle files.
import { expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import validator from 'gltf-validator';

/** Sample models, beside the repo as in CI: ../shared/assets/gltf. */
export const ASSETS = fileURLToPath(new URL('../../../shared/assets/gltf/', import.meta.url));

export function asset(path: string): { name: string; mimeType: string; buffer: Buffer } {
  const name = path.replace(/^.*\//, '');
  const mimeType = name.endsWith('.glb')
    ? 'model/gltf-binary'
    : name.endsWith('.gltf')
      ? 'model/gltf+json'
      : name.endsWith('.jpg')
        ? 'image/jpeg'
        : name.endsWith('.png')
          ? 'image/png'
          : 'application/octet-stream';
  return { name, mimeType, buffer: readFileSync(ASSETS + path) };
}

/** Opens the editor on a fresh session and waits until the document is loaded and a frame is drawn. */
export async function openEditor(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await page.waitForFunction(() => 'bonework' in window);
  await expect(page.getByRole('application', { name: 'Viewport' })).toHaveAttribute('data-frames', /^[1-9]/);
}

/**
 * Runs `change` and returns once the viewport has drawn a frame that shows it. Counting frames is not enough:
 * a frame asked for before the change (by a click just before) can be drawn between reading the count and the
 * change. The change asks for its frame with requestAnimationFrame as it happens, so a callback asked for after
 * it runs in that frame or a later one.
 */
export async function drawnAfter(page: Page, change: () => Promise<unknown>): Promise<void> {
  const viewport = page.getByRole('application', { name: 'Viewport' });
  const frames = async () => Number(await viewport.getAttribute('data-frames'));
  const before = await frames();
  await change();
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => done(null))));
  await expect.poll(frames).toBeGreaterThan(before);
}

/** The viewport's pixels (RGBA rows), scaled to `width`×`height` or by `scale` of its CSS size through a 2D canvas in the page. */
export async function viewportImage(
  page: Page,
  size: { width: number; height: number } | { scale: number },
): Promise<{ width: number; height: number; data: Buffer }> {
  const image = await page
    .getByRole('application', { name: 'Viewport' })
    .evaluate((canvas: HTMLCanvasElement, size) => {
      const w = 'scale' in size ? Math.round(canvas.clientWidth * size.scale) : size.width;
      const h = 'scale' in size ? Math.round(canvas.clientHeight * size.scale) : size.height;
      const c = document.createElement('canvas');
      c.width = w;
      c.height = h;
      const ctx = c.getContext('2d')!;
      ctx.drawImage(canvas, 0, 0, w, h);
      const data = ctx.getImageData(0, 0, w, h).data;
      // Base64 carries the bytes out of the page far faster than a JSON array of numbers.
      let binary = '';
      for (let i = 0; i < data.length; i += 0x8000) binary += String.fromCharCode(...data.subarray(i, i + 0x8000));
      return { width: w, height: h, base64: btoa(binary) };
    }, size);
  return { width: image.width, height: image.height, data: Buffer.from(image.base64, 'base64') };
}

/** Distinct colours and a checksum of the viewport's pixels (scaled to 256×160). */
export async function viewportPixels(
  page: Page,
): Promise<{ colours: number; checksum: number; nonBackground: number }> {
  const { data } = await viewportImage(page, { width: 256, height: 160 });
  const colours = new Set<number>();
  let checksum = 0;
  let nonBackground = 0;
  const bg = [data[0], data[1], data[2]];
  for (let i = 0; i < data.length; i += 4) {
    const rgb = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    colours.add(rgb);
    checksum = (checksum * 31 + rgb) >>> 0;
    if (Math.abs(data[i] - bg[0]) + Math.abs(data[i + 1] - bg[1]) + Math.abs(data[i + 2] - bg[2]) > 24) nonBackground++;
  }
  return { colours: colours.size, checksum, nonBackground };
}

/** The viewport's pixels once they stop changing (textures decode asynchronously after a document change). */
export async function stablePixels(page: Page): Promise<{ colours: number; checksum: number; nonBackground: number }> {
  let last = await viewportPixels(page);
  for (let i = 0; i < 40; i++) {
    await page.waitForTimeout(250);
    const now = await viewportPixels(page);
    if (now.checksum === last.checksum) return now;
    last = now;
  }
  throw new Error('the viewport never stopped changing');
}

/** Clicks an export button and returns the downloaded file. */
export async function exportAs(
  page: Page,
  button: 'Export GLB' | 'Export glTF',
): Promise<{ name: string; bytes: Buffer }> {
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: button }).click();
  const file = await download;
  const path = await file.path();
  return { name: file.suggestedFilename(), bytes: readFileSync(path) };
}

export async function validate(bytes: Uint8Array): Promise<{ errors: number; messages: string[] }> {
  const report = await validator.validateBytes(new Uint8Array(bytes));
  const messages = (report.issues.messages as { severity: number; code: string; message: string; pointer?: string }[])
    .filter((m) => m.severity === 0)
    .map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`);
  return { errors: report.issues.numErrors, messages };
}

/** "N nodes" from the status bar. */
export async function nodeCount(page: Page): Promise<number> {
  const text = await page.locator('.statusbar').innerText();
  return Number(/([\d,]+) nodes?\b/.exec(text)?.[1].replaceAll(',', '') ?? NaN);
}

/** A number field's value. */
export async function fieldValue(page: Page, label: string): Promise<number> {
  return Number(await page.getByLabel(label, { exact: true }).inputValue());
}

/** Types a value into a number field and commits it with Enter. */
export async function setField(page: Page, label: string, value: number): Promise<void> {
  const field = page.getByLabel(label, { exact: true });
  await field.fill(String(value));
  await field.press('Enter');
}

/** Keys one channel (Location, Rotation, …) of the selected bone at the current frame, from the timeline's menu. */
export async function insertKey(page: Page, channel: string): Promise<void> {
  await page.getByRole('button', { name: 'Insert keyframe' }).click();
  await page.getByRole('menuitem', { name: channel, exact: true }).click();
}

/** Drags the playhead to `time` seconds on the ruler (it snaps to frames), through a point further along first. */
export async function scrubTo(page: Page, time: number): Promise<void> {
  const ruler = page.getByRole('slider', { name: 'Playhead' });
  const box = (await ruler.boundingBox())!;
  const max = Number(await ruler.getAttribute('aria-valuemax'));
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + 4, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.8, y, { steps: 4 });
  await page.mouse.move(box.x + (time / max) * box.width, y, { steps: 4 });
  await page.mouse.up();
}
