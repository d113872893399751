import { test, expect } from '@playwright/test';
import { EDITOR_PORT } from '../playwright.config';

test('the editor page opens and names itself', async ({ page }) => {
  await page.goto(`http://localhost:${EDITOR_PORT}/`);
  await expect(page.getByRole('heading', { name: 'Bonework' })).toBeVisible();
});
