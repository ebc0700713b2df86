// Presets, saved states and compare, the JSON panel, errors beside their
// controls, the copied curl command, the lights overlay, keyboard and layout.
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import fs from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { test, expect, httpStatusError, openPage, settled, applySceneJson, openJsonPanel, field, numberInput, imageStats, imageBase64, shinySphere, spotOnSquare } from './helpers.mjs';

const run = promisify(execFile);

test('every preset loads in one click and renders a non-empty image', async ({ page, request }) => {
  await openPage(page);
  const presets = await (await request.get('/v1/presets')).json();
  expect(presets.length).toBeGreaterThan(5);
  for (const preset of presets) {
    const scene = await (await request.get(preset.href)).json();
    const button = page.locator(`#presets button[data-preset="${preset.name}"]`);
    await button.click();
    await expect(button).toHaveAttribute('aria-pressed', 'true');
    await settled(page);
    const stats = await imageStats(page);
    expect(stats.width, preset.name).toBe(scene.width ?? 512);
    expect(stats.height, preset.name).toBe(scene.height ?? 512);
    expect(stats.nonBlack, preset.name).toBeGreaterThan(stats.width * stats.height * 0.01);
    await expect(page.locator('#problems')).toBeHidden();
    expect(await page.evaluate(() => window.glint.scene)).toEqual(scene);
  }
});

test('save a state, compare it beside the current image: metrics and a difference view', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(10));
  await page.getByLabel('Name', { exact: true }).fill('shininess 10');
  await page.getByRole('button', { name: 'Save state' }).click();
  await expect(page.locator('.saved-list li')).toHaveCount(1);
  expect(await page.evaluate(() => JSON.parse(localStorage.getItem('glint.savedStates.v1'))[0].name)).toBe('shininess 10');

  await page.getByRole('button', { name: 'Compare with shininess 10' }).click();
  await expect(page.locator('.compare-message')).toHaveText('Identical pixels.');
  await expect(page.locator('[data-metric="psnr"] td')).toHaveText('∞');

  await numberInput(page, '/objects/0/material/shininess').fill('60');
  await settled(page);
  await expect(page.locator('[data-metric="max-abs"] td')).not.toHaveText(/^0/);
  const metrics = JSON.parse(await page.locator('.metrics').getAttribute('data-values'));
  expect(metrics.maxAbs).toBeGreaterThan(8);
  expect(metrics.rmse).toBeGreaterThan(0);
  expect(metrics.psnr).toBeGreaterThan(10);
  expect(metrics.percentOver[1]).toBeGreaterThanOrEqual(metrics.percentOver[8]);
  expect(metrics.percentOver[8]).toBeGreaterThan(0);
  // Shown are the server's numbers (POST /v1/compare); the page's own, from the
  // same two PNGs, agree: one definition of image error, over R, G and B.
  const pageValues = JSON.parse(await page.locator('.metrics').getAttribute('data-page-values'));
  expect(metrics.maxAbs).toBe(pageValues.maxAbs);
  expect(metrics.meanAbs).toBeCloseTo(pageValues.meanAbs, 6);
  expect(metrics.rmse).toBeCloseTo(pageValues.rmse, 6);
  for (const t of [1, 2, 8]) expect(metrics.percentOver[t]).toBeCloseTo(pageValues.percentOver[t], 9);
  expect(metrics.worstPixel).toEqual(pageValues.worstPixel);
  const diffPixels = await page.locator('.diff-canvas').evaluate((c) => {
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 0) n++;
    return n;
  });
  expect(diffPixels).toBeGreaterThan(10);
  await page.locator('.compare-view select').selectOption('threshold:8');
  await expect(page.locator('.diff-canvas')).toBeVisible();

  // Saved states survive a reload (localStorage) and load back.
  await page.reload();
  await settled(page);
  await page.getByRole('button', { name: 'Load shininess 10' }).click();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.objects[0].material.shininess)).toBe(10);
});

test('an out-of-range value typed in the JSON panel is reported beside its control', async ({ page, expectPageErrors }) => {
  expectPageErrors(httpStatusError(422));
  await openPage(page);
  const scene = spotOnSquare(0);
  scene.lights[0].spotCutoff = 120;
  scene.objects[0].shinyness = 3;
  await applySceneJson(page, scene);
  const cutoffError = field(page, '/lights/0/spotCutoff').locator('.field-error');
  await expect(cutoffError).toBeVisible();
  await expect(cutoffError).toContainText('expected number in [0, 90] or exactly 180, got 120');
  await expect(field(page, '/lights/0/spotCutoff').locator('input[type=number]')).toHaveAttribute('aria-invalid', 'true');
  // An unknown key has no control: its object's section shows it.
  await expect(page.locator('details.object[data-pointer="/objects/0"] > .field-error')).toContainText('shinyness');
  await expect(page.locator('#problems')).toContainText('/lights/0/spotCutoff');
  // Fixing the value in its control clears the errors once the scene renders again.
  await page.evaluate(() => { delete window.glint.scene.objects[0].shinyness; });
  await field(page, '/lights/0/spotCutoff').locator('input[type=number]').fill('30');
  await settled(page);
  await expect(cutoffError).toBeHidden();
  await expect(page.locator('#problems')).toBeHidden();
});

test('malformed JSON is refused in the panel with its position', async ({ page }) => {
  await openPage(page);
  await openJsonPanel(page);
  await page.locator('textarea.scene-json').fill('{"width": 64,');
  await page.locator('textarea.scene-json').press('Control+Enter');
  await expect(page.locator('.json-status')).toContainText(/Not JSON: .*position \d+/);
});

test('an error under a material whose name holds "/" and "~" is shown beside that material\'s control', async ({ page, expectPageErrors }) => {
  expectPageErrors(httpStatusError(422));
  await openPage(page);
  // RFC 6901: the key "a/b~c" is the pointer token "a~1b~0c", as the server writes it.
  const sphere = shinySphere(20);
  await applySceneJson(page, { ...sphere, materials: { 'a/b~c': { color: [0.2, 0.6, 0.2], shininess: 500 } },
    objects: [{ ...sphere.objects[0], material: 'a/b~c' }] });
  const shininess = field(page, '/materials/a~1b~0c/shininess');
  await expect(shininess.locator('.field-error')).toBeVisible();
  await expect(shininess.locator('.field-error')).toHaveText('/materials/a~1b~0c/shininess: expected number in [0, 128], got 500');
  await expect(shininess.locator('input[type=number]')).toHaveAttribute('aria-invalid', 'true');
  // Not on the Named materials section, where an unescaped "/materials/a/b~c/…" would land.
  await expect(page.locator('details[data-pointer="/materials"] > .field-error')).toBeHidden();
  await expect(page.locator('#problems')).toContainText('/materials/a~1b~0c/shininess');
  // The control edits that material; fixing the value there clears the error.
  await numberInput(page, '/materials/a~1b~0c/shininess').fill('40');
  await settled(page);
  await expect(shininess.locator('.field-error')).toBeHidden();
  expect(await page.evaluate(() => window.glint.scene.materials['a/b~c'].shininess)).toBe(40);
  // A material added under such a name gets the escaped pointer too.
  const named = page.locator('details[data-pointer="/materials"]');
  if (!(await named.evaluate((d) => d.open))) await named.locator('summary').first().click();
  await page.getByLabel('name of the new material').fill('x/y~z');
  await page.getByRole('button', { name: 'Add material' }).click();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.materials['x/y~z'])).toEqual({ color: 0.8 });
  await expect(field(page, '/materials/x~1y~0z/color')).toHaveCount(1);
});

test('a body the server cannot parse (a lone surrogate) is reported in the JSON panel', async ({ page, expectPageErrors }) => {
  expectPageErrors(httpStatusError(400));
  await openPage(page);
  await openJsonPanel(page);
  // JSON.parse takes the escaped lone surrogate and JSON.stringify sends it as written;
  // the server's parser refuses it: malformed_json.
  await page.locator('textarea.scene-json').fill('{"objects": [{"shape": "sphere"}], "format": "\\ud800"}');
  await page.locator('textarea.scene-json').press('Control+Enter');
  await settled(page);
  await expect(page.locator('.json-status')).toContainText(/malformed JSON at byte \d+/);
  await expect(page.locator('.json-status')).toHaveClass(/\berror\b/);
  await expect(page.locator('#problems')).toContainText('Malformed JSON');
});

test('the copied curl command renders the same image bytes', async ({ page, baseURL }) => {
  await openPage(page);
  await applySceneJson(page, { ...spotOnSquare(0.5), objects: [...spotOnSquare(0.5).objects, { shape: 'teapot', size: 0.5, material: { color: [0.9, 0.5, 0.1], specular: 1, shininess: 40 } }] });
  await openJsonPanel(page);
  await page.getByRole('button', { name: 'Copy as curl' }).click();
  const command = await page.locator('textarea.curl').inputValue();
  const url = command.match(/'(http:\/\/[^']+)'/)[1];
  expect(new URL(url).hostname).toBe('127.0.0.1');
  expect(url).toBe(`${baseURL}/v1/render`);
  const dir = await fs.mkdtemp(path.join(os.tmpdir(), 'glint-curl-'));
  await run('bash', ['-c', command], { cwd: dir });
  const fromCurl = await fs.readFile(path.join(dir, 'scene.png'));
  await fs.rm(dir, { recursive: true });
  expect(fromCurl.toString('base64')).toBe(await imageBase64(page));
});

test('show lights: markers land where the server draws the light', async ({ page }) => {
  await openPage(page);
  // A small emissive sphere at the point light's position, seen from an oblique camera.
  const at = [1, 0.5, 0.5];
  await applySceneJson(page, {
    width: 320, height: 240, background: 0, lightModel: { ambient: 0 },
    camera: { eye: [2, 3, 6], center: [0, 0, 0], fovy: 50 },
    lights: [{ position: [...at, 1], diffuse: 0 }],
    objects: [{ shape: 'sphere', radius: 0.05, material: { ambient: 0, diffuse: 0, emission: 1 }, transform: [{ translate: at }] }],
  });
  const rendered = (await imageStats(page)).centroid;
  await page.getByLabel('Show lights').check();
  const drawn = JSON.parse(await page.locator('#overlay').getAttribute('data-drawn'));
  const shown = await page.locator('#image').evaluate((img) => img.clientWidth / img.naturalWidth);
  expect(drawn[0].kind).toBe('point');
  expect(Math.abs(drawn[0].at[0] / shown - rendered.x)).toBeLessThan(2);
  expect(Math.abs(drawn[0].at[1] / shown - rendered.y)).toBeLessThan(2);
  // A spot cone is drawn for a spotlight.
  await applySceneJson(page, spotOnSquare(0));
  expect(JSON.parse(await page.locator('#overlay').getAttribute('data-drawn'))[0].kind).toBe('spot');
});

test('keyboard: every control is labelled and the image orbits with the arrow keys', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { ...spotOnSquare(0), materials: { red: { color: [1, 0, 0] } } });
  const unlabelled = await page.locator('input, select, textarea, button').evaluateAll((all) => all
    .filter((el) => !el.closest('[hidden]') && el.type !== 'file')
    .filter((el) => !(el.labels?.length || el.getAttribute('aria-label') || el.getAttribute('aria-labelledby') || (el.tagName === 'BUTTON' && el.textContent.trim())))
    .map((el) => el.outerHTML.slice(0, 120)));
  expect(unlabelled).toEqual([]);
  await page.locator('#stage').focus();
  await page.keyboard.press('ArrowLeft');
  await settled(page);
  expect((await page.evaluate(() => window.glint.scene.camera.eye))[0]).toBeGreaterThan(0.2);
  await page.keyboard.press('+');
  await settled(page);
  expect(Math.hypot(...await page.evaluate(() => window.glint.scene.camera.eye))).toBeLessThan(4.9);
});

for (const [name, viewport] of [['1280×800', { width: 1280, height: 800 }], ['phone width', { width: 390, height: 844 }]]) {
  test(`usable at ${name}: nothing overflows sideways, image and controls visible`, async ({ page }) => {
    await page.setViewportSize(viewport);
    await openPage(page);
    await page.locator('#presets button[data-preset="light-types"]').click();
    await expect(page.locator('#presets button[data-preset="light-types"]')).toHaveAttribute('aria-pressed', 'true');
    await settled(page);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(viewport.width);
    const image = await page.locator('#image').boundingBox();
    expect(image.x).toBeGreaterThanOrEqual(0);
    expect(image.x + image.width).toBeLessThanOrEqual(viewport.width);
    await expect(page.locator('#controls details.section').first()).toBeVisible();
    const numbers = await page.locator('.pair input[type=number]').first().boundingBox();
    expect(numbers.x + numbers.width).toBeLessThanOrEqual(viewport.width);
  });
}
