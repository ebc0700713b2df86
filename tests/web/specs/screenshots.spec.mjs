// The README's pictures of the page. Every run takes them (into
// test-results/); with GLINT_SCREENSHOTS=1 they replace docs/screenshots/*.png.
// Look at each one before committing it.
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { test, expect, httpStatusError, openPage, settled, applySceneJson, field, numberInput, shinySphere } from './helpers.mjs';

const docs = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../docs/screenshots');
const target = (testInfo, name) => (process.env.GLINT_SCREENSHOTS === '1' ? path.join(docs, name) : testInfo.outputPath(name));

async function preset(page, name) {
  await page.locator(`#presets button[data-preset="${name}"]`).click();
  await expect(page.locator(`#presets button[data-preset="${name}"]`)).toHaveAttribute('aria-pressed', 'true');
  await settled(page);
}

test('screenshot: the page at 1280×800 with the lights shown', async ({ page }, testInfo) => {
  // The first screen, unscrolled: the image, the lights and the material.
  await openPage(page);
  await preset(page, 'light-types');
  await page.getByLabel('Show lights').check();
  await page.screenshot({ path: target(testInfo, 'page-1280.png') });
});

test('screenshot: the material study, each sphere labelled with its shininess', async ({ page }, testInfo) => {
  await openPage(page);
  await preset(page, 'material-study');
  await page.locator('.viewer').screenshot({ path: target(testInfo, 'material-study.png') });
});

test('screenshot: a saved state compared with the current image', async ({ page }, testInfo) => {
  await page.setViewportSize({ width: 1280, height: 1150 });  // the whole column, unscrolled
  await openPage(page);
  await applySceneJson(page, { ...shinySphere(8), width: 200, height: 200 });
  await page.getByLabel('Name', { exact: true }).fill('shininess 8');
  await page.getByRole('button', { name: 'Save state' }).click();
  await numberInput(page, '/objects/0/material/shininess').fill('64');
  await settled(page);
  await page.getByRole('button', { name: 'Compare with shininess 8' }).click();
  await expect(page.locator('[data-metric="psnr"] td')).not.toHaveText('');
  await page.locator('.compare-view select').selectOption('abs:8');
  await page.locator('.viewer').screenshot({ path: target(testInfo, 'compare.png') });
});

test('screenshot: a validation error beside its control', async ({ page, expectPageErrors }, testInfo) => {
  expectPageErrors(httpStatusError(422));
  await page.setViewportSize({ width: 1280, height: 1900 });  // the whole light section, unscrolled
  await openPage(page);
  await applySceneJson(page, { lights: [{ position: [0, 1, 2, 1], spotDirection: [0, -0.5, -1], spotCutoff: 120 }],
    objects: [{ shape: 'teapot', material: { color: [0.8, 0.5, 0.2], specular: 1, shininess: 50 } }] });
  const light = page.locator('details.light').first();
  await light.scrollIntoViewIfNeeded();
  await expect(field(page, '/lights/0/spotCutoff').locator('.field-error')).toBeVisible();
  await light.screenshot({ path: target(testInfo, 'error.png') });
});

test('screenshot: phone width, the image pinned while a light\'s colour is edited', async ({ page }, testInfo) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openPage(page);
  await preset(page, 'light-types');
  await field(page, '/lights/2/diffuse').evaluate((el) => el.scrollIntoView({ block: 'end' }));
  await page.screenshot({ path: target(testInfo, 'phone.png') });
});
