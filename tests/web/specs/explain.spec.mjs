// Explain a pixel (issue 15): a click on the image shows every term at that
// pixel beside it (swatches, GL names, the sum and the GL image's value),
// N, L, V and H drawn over the image at the point, and the term toggles
// drawing one term at a time.
import { test, expect, openPage, settled, applySceneJson, imageStats, shinySphere } from './helpers.mjs';

test('a click on the sphere explains the pixel: terms with swatches and GL names, vectors drawn', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(30));
  const image = page.locator('#image');
  await image.scrollIntoViewIfNeeded();  // applying the JSON scrolled to its panel
  const box = await image.boundingBox();
  const answered = page.waitForResponse((r) => r.url().endsWith('/v1/explain') && r.status() === 200);
  await page.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.45);
  const answer = await (await answered).json();
  expect(answer.hit).toBe(true);
  const panel = page.locator('#explain-panel');
  await expect(panel.locator('.explain-head')).toContainText('object 0 (sphere), front face');
  await expect(panel.locator('tr[data-term="emission"] code')).toHaveText('GL_EMISSION');
  await expect(panel.locator('table.explain')).toContainText('GL_LIGHT0 (directional)');
  expect(await panel.locator('.swatch').count()).toBeGreaterThanOrEqual(5);
  await expect(panel.locator('.explain-image')).toContainText(`GL image rgba8 ${answer.image.rgba8.join(', ')}`);
  // The pixel asked is the one clicked: 0.55 and 0.45 of the 256-pixel image.
  expect(answer.x).toBe(Math.floor(0.55 * 256));
  expect(answer.y).toBe(Math.floor(0.45 * 256));
  const drawn = JSON.parse(await page.locator('#explain-vectors').getAttribute('data-drawn'));
  expect(drawn.map((v) => v.name).sort()).toEqual(['H0', 'L0', 'N', 'V']);
  await expect(page.locator('#explain-vectors')).toBeVisible();
});

test('a click on the background says nothing is hit', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(30));
  await page.locator('#image').scrollIntoViewIfNeeded();
  const box = await page.locator('#image').boundingBox();
  await page.mouse.click(box.x + 3, box.y + 3);
  await expect(page.locator('#explain-panel .explain-head')).toContainText('nothing hit');
  await expect(page.locator('#explain-vectors')).toBeHidden();
});

test('the term toggles draw one term at a time', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(30));
  const full = await imageStats(page);
  const toggles = page.locator('#explain-panel fieldset.terms');
  for (const term of ['emission', 'globalAmbient', 'ambient', 'diffuse']) await toggles.locator(`input[data-term="${term}"]`).uncheck();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.terms)).toEqual(['specular']);
  const specular = await imageStats(page);
  expect(specular.nonBlack).toBeLessThan(full.nonBlack);  // only the highlight is left
  expect(specular.nonBlack).toBeGreaterThan(0);
  // The last one cannot be switched off, and all on again means no "terms".
  await toggles.locator('input[data-term="specular"]').click();
  await expect(toggles.locator('input[data-term="specular"]')).toBeChecked();
  for (const term of ['emission', 'globalAmbient', 'ambient', 'diffuse']) await toggles.locator(`input[data-term="${term}"]`).check();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.terms)).toBeUndefined();
});
