// Issue 22 §4: the editor in German. The language comes from the browser the first time, is switched in About,
// and is kept on this device; labels, accessible names and a glTF error's hint (chosen by gltf-io's code) follow.
import { test, expect } from '@playwright/test';
import { EDITOR_PORT } from '../playwright.config';
import { openEditor } from './editorHelpers';

const EDITOR = `http://localhost:${EDITOR_PORT}/`;

test('switched to German in About: labels, accessible names and an error are German, and stay so after a reload', async ({
  browser,
}) => {
  test.setTimeout(240_000); // two loads of the editor on a shared machine
  // Wide enough for the German toolbar to show About without the More menu (toolbarOverflow.spec tests that).
  const context = await browser.newContext({ locale: 'en-US', viewport: { width: 1920, height: 1080 } });
  const page = await context.newPage();
  await openEditor(page, EDITOR);
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.getByRole('button', { name: 'New', exact: true })).toBeVisible();

  await page.getByRole('button', { name: 'About' }).click();
  await page.getByRole('combobox', { name: 'Language' }).selectOption({ label: 'Deutsch' });
  // The open dialog switches at once: its name, its headings and its button.
  const about = page.getByRole('dialog', { name: 'Über Bonework' });
  await expect(about).toBeVisible();
  await expect(about.getByRole('heading', { name: 'Beispielmodelle' })).toBeVisible();
  await expect(about.getByRole('combobox', { name: 'Sprache' })).toHaveValue('de');
  await about.getByRole('button', { name: 'Schließen' }).click();

  const toolbar = page.getByRole('toolbar', { name: 'Hauptwerkzeugleiste' });
  await expect(toolbar.getByRole('button', { name: 'Neu', exact: true })).toBeVisible();
  await expect(toolbar.getByRole('button', { name: 'Öffnen…' })).toBeVisible();
  await expect(
    toolbar.getByRole('group', { name: 'Verlauf' }).getByRole('button', { name: 'Rückgängig' }),
  ).toBeVisible();
  await expect(toolbar.getByRole('tab', { name: 'Objekt' })).toHaveAttribute('aria-selected', 'true');
  await expect(toolbar.getByRole('tab', { name: 'Gewichte malen' })).toBeVisible();
  await expect(toolbar.getByRole('combobox', { name: 'Beispiel öffnen' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'New', exact: true })).toHaveCount(0);
  await expect(page.locator('html')).toHaveAttribute('lang', 'de');
  // Numbers and units as German writes them: the Fox's 1,728 vertices are 1.728 Eckpunkte.
  const statusBar = page.locator('footer.statusbar');
  await expect(statusBar).toContainText('1.728 Eckpunkte');
  await expect(statusBar).toContainText('Objekt-Modus');
  await expect(page.getByRole('button', { name: 'Gliederung ausblenden' })).toBeVisible();

  // A file that is not a GLB: gltf-io's exact message (with its code, bad-magic) and the German hint for that code.
  await page.getByLabel('Importieren', { exact: true }).setInputFiles({
    name: 'kaputt.glb',
    mimeType: 'model/gltf-binary',
    buffer: Buffer.from('this is not a binary glTF file at all'),
  });
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('kaputt.glb');
  await expect(alert).toContainText('Die Datei ist kein glTF-Binärformat (GLB): Exportiere sie erneut als .glb');
  await expect(alert).not.toContainText('export it again');
  await alert.getByRole('button', { name: 'Ausblenden' }).click();
  await expect(alert).toHaveCount(0);

  // Kept on this device (the text is German from the first render on, before the session is restored).
  await page.reload();
  await expect(page.getByRole('button', { name: 'Neu', exact: true })).toBeVisible();

  // And back: English exactly as before.
  await page.getByRole('button', { name: 'Über' }).click();
  await page.getByRole('combobox', { name: 'Sprache' }).selectOption('en');
  await expect(page.getByRole('dialog', { name: 'About Bonework' })).toBeVisible();
  await page.getByRole('button', { name: 'Close' }).click();
  await expect(
    page.getByRole('toolbar', { name: 'Main toolbar' }).getByRole('button', { name: 'Export GLB' }),
  ).toBeVisible();
  await context.close();
});

test('a German browser gets the German editor on the first visit', async ({ browser }) => {
  const context = await browser.newContext({ locale: 'de-DE', viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  await openEditor(page, EDITOR);
  await expect(page.getByRole('toolbar', { name: 'Hauptwerkzeugleiste' })).toBeVisible();
  await expect(page.getByRole('tab', { name: 'Bearbeiten' })).toBeVisible();
  await context.close();
});
