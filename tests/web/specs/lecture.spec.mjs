// Issue 16: the page as a student following the lecture meets it. Lights and
// material lead (output settings folded), the image stays in view, colours
// have a slider per channel and a grey mode, presets say what they show and
// what to try, the scene lives in the address, the lights overlay labels every
// light inside the frame and follows the image, the JSON panel says "Applied."
// only for an accepted scene, counts read right, and GL's surprises get a note.
import { test, expect, httpStatusError, openPage, settled, applySceneJson, openJsonPanel, field, numberInput, slider, dragSlider, imageStats, shinySphere, spotOnSquare } from './helpers.mjs';

async function preset(page, name) {
  await page.locator(`#presets button[data-preset="${name}"]`).click();
  await expect(page.locator(`#presets button[data-preset="${name}"]`)).toHaveAttribute('aria-pressed', 'true');
  await settled(page);
}

/** Is the element's box wholly inside the viewport? */
async function inViewport(page, locator) {
  const box = await locator.boundingBox();
  const size = page.viewportSize();
  return box !== null && box.y >= 0 && box.x >= 0 && box.y + box.height <= size.height + 0.5 && box.x + box.width <= size.width + 0.5;
}

test('at 1280×800 the first screen shows the lights and the material; output settings are folded', async ({ page }) => {
  await openPage(page);
  const firstLight = page.locator('details.light').first();
  const material = page.locator('details.material').first();
  for (const locator of [firstLight.locator('summary'), material.locator('summary'), numberInput(page, '/objects/0/material/shininess'), page.locator('#image')])
    expect(await inViewport(page, locator)).toBe(true);
  await expect(page.locator('details.output')).toHaveJSProperty('open', false);
  await expect(field(page, '/width')).toBeHidden();
  await expect(page.locator('details[data-pointer="/lightModel"]')).toHaveJSProperty('open', true);
  await expect(field(page, '/shadeModel')).toBeVisible();
  // The output settings are all in the one folded section.
  await page.locator('details.output > summary').click();
  for (const key of ['width', 'height', 'samples', 'format', 'pngCompression', 'renderer', 'detail'])
    await expect(page.locator(`details.output .field[data-pointer="/${key}"]`)).toBeVisible();
});

test('at 1280×800 the image stays in view while a control far down the column moves', async ({ page }) => {
  await openPage(page);
  await preset(page, 'light-types');
  const cutoff = slider(page, '/lights/2/spotCutoff');
  await cutoff.scrollIntoViewIfNeeded();
  const before = (await imageStats(page)).seq;
  await dragSlider(cutoff, 40);
  await settled(page);
  expect(await inViewport(page, page.locator('#image'))).toBe(true);
  expect(await inViewport(page, cutoff)).toBe(true);
  expect((await imageStats(page)).seq).toBeGreaterThan(before);
});

test('at 390 px the image stays pinned on screen while a slider far below it moves', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openPage(page);
  await preset(page, 'light-types');
  const target = slider(page, '/lights/2/spotCutoff');
  await target.evaluate((el) => el.scrollIntoView({ block: 'center' }));
  const scrolled = await page.evaluate(() => window.scrollY);
  expect(scrolled).toBeGreaterThan(1000);  // far down the page…
  const before = (await imageStats(page)).seq;
  await dragSlider(target, 40);
  await settled(page);
  expect(await inViewport(page, page.locator('#image'))).toBe(true);  // …and the image is still on screen,
  expect(await inViewport(page, target)).toBe(true);                 // not covering the slider
  const image = await page.locator('#image').boundingBox();
  const control = await target.boundingBox();
  expect(control.y).toBeGreaterThanOrEqual(image.y + image.height);
  expect((await imageStats(page)).seq).toBeGreaterThan(before);
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
});

test('every colour has a slider per channel with the contract\'s range, and the boxes still take typing', async ({ page, request }) => {
  await openPage(page);
  await applySceneJson(page, { ...shinySphere(30), lights: [{ position: [1, 1, 2, 0], diffuse: [0.5, 0.5, 0.5] }] });
  const color = (await (await request.get('/openapi.json')).json()).components.schemas.Scene.$defs.color;
  const items = color.oneOf.find((b) => b.type === 'array')?.items ?? {};
  const diffuse = field(page, '/objects/0/material/diffuse');
  await expect(diffuse.locator('input[type=range]')).toHaveCount(4);
  await expect(diffuse.locator('input[type=number]')).toHaveCount(4);
  // A material's channels travel the contract's range, or [0, 1] (what GL's clamp shows) where it
  // sets none (or only an overflow guard, bounds more than 4 apart).
  const bounded = items.minimum !== undefined && items.maximum !== undefined && items.maximum - items.minimum <= 4;
  expect(await diffuse.locator('input[type=range]').first().getAttribute('min')).toBe(String(bounded ? items.minimum : 0));
  expect(await diffuse.locator('input[type=range]').first().getAttribute('max')).toBe(String(bounded ? items.maximum : 1));
  // A light's colours may exceed 1: their sliders go further.
  expect(Number(await slider(page, '/lights/0/diffuse').getAttribute('max'))).toBeGreaterThan(1);
  // Every colour field on the page has its channel sliders.
  const counts = await page.locator('.field:has(input[type=color])').evaluateAll((rows) => rows.map((r) => r.querySelectorAll('input[type=range]').length));
  expect(counts.length).toBeGreaterThan(5);
  expect(counts.every((n) => n === 4 || n === 1)).toBe(true);

  const before = await imageStats(page);
  await dragSlider(diffuse.locator('input[type=range]').nth(1), 0.9);  // g
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.objects[0].material.diffuse)).toEqual([0.6, 0.9, 0.1]);
  expect((await imageStats(page)).meanLuma).toBeGreaterThan(before.meanLuma + 3);
  await expect(diffuse.locator('input[type=number]').nth(1)).toHaveValue('0.9');
  // Typing in a box moves its slider.
  await diffuse.locator('input[type=number]').nth(2).fill('0.35');
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.objects[0].material.diffuse)).toEqual([0.6, 0.9, 0.35]);
  await expect(diffuse.locator('input[type=range]').nth(2)).toHaveValue('0.35');
  await diffuse.locator('input[type=number]').nth(3).fill('0.5');
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.objects[0].material.diffuse)).toEqual([0.6, 0.9, 0.35, 0.5]);
});

test('grey mode: one slider for the global ambient (TW\'s twAmbient) and a grey specular', async ({ page }) => {
  await openPage(page);
  const sphere = shinySphere(30);
  sphere.objects[0].material.ambient = [0.5, 0.5, 0.5];  // so that the global ambient shows
  await applySceneJson(page, { ...sphere, lightModel: { ambient: 0.2 } });
  // A grey stored as one number opens in grey mode: one slider.
  const ambient = field(page, '/lightModel/ambient');
  await expect(ambient.locator('input[type=range]')).toHaveCount(1);
  const dark = await imageStats(page);
  await dragSlider(ambient.locator('input[type=range]'), 0.8);
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.lightModel.ambient)).toBe(0.8);
  expect((await imageStats(page)).meanLuma).toBeGreaterThan(dark.meanLuma + 3);
  // Back to four channels: the value stays; a channel edit writes the array.
  await ambient.getByRole('button', { name: /one grey slider/ }).click();
  await expect(ambient.locator('input[type=range]')).toHaveCount(4);
  expect(await page.evaluate(() => window.glint.scene.lightModel.ambient)).toBe(0.8);
  await ambient.locator('input[type=number]').first().fill('0.3');
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.lightModel.ambient)).toEqual([0.3, 0.8, 0.8]);
  // A specular [1, 1, 1] switched to grey: one slider, written as one number.
  const specular = field(page, '/objects/0/material/specular');
  await expect(specular.locator('input[type=range]')).toHaveCount(4);
  await specular.getByRole('button', { name: /one grey slider/ }).click();
  await expect(specular.locator('input[type=range]')).toHaveCount(1);
  await expect(specular.getByRole('button', { name: /one grey slider/ })).toHaveAttribute('aria-pressed', 'true');
  await dragSlider(specular.locator('input[type=range]'), 0.4);
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.objects[0].material.specular)).toBe(0.4);
  // A mixed colour switched to grey becomes the mean of its channels.
  await ambient.getByRole('button', { name: /one grey slider/ }).click();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.lightModel.ambient)).toBeCloseTo((0.3 + 0.8 + 0.8) / 3, 4);
});

test('a preset shows what it is and what to try, visibly; editing drops its highlight', async ({ page, request }) => {
  await openPage(page);
  const presets = await (await request.get('/v1/presets')).json();
  const sphere = presets.find((p) => p.name === 'sphere');
  const info = page.locator('#preset-info');
  await expect(info).toBeVisible();
  await expect(info).toContainText(sphere.description);
  await expect(info.locator('.try li').first()).toContainText(/Try moving the light/);
  await preset(page, 'light-types');
  await expect(info).toContainText(presets.find((p) => p.name === 'light-types').description);
  await expect(info.locator('.edited')).toHaveCount(0);
  // An edit: the button is no longer highlighted, the note says it was edited.
  await numberInput(page, '/lights/0/position', 0).fill('-1.5');
  await settled(page);
  await expect(page.locator('#presets button[aria-pressed="true"]')).toHaveCount(0);
  await expect(info.locator('.edited')).toBeVisible();
  // Undoing the edit makes it the preset again.
  await numberInput(page, '/lights/0/position', 0).fill('-2');
  await settled(page);
  await expect(page.locator('#presets button[data-preset="light-types"]')).toHaveAttribute('aria-pressed', 'true');
  // Every preset shows its description when chosen.
  for (const p of presets) {
    await page.locator(`#presets button[data-preset="${p.name}"]`).click();
    await expect(info).toContainText(p.description);
  }
  await settled(page);
});

test('the material study labels each sphere with its shininess, in order, inside the image', async ({ page }) => {
  await openPage(page);
  await preset(page, 'material-study');
  await expect(page.locator('#labels .caption')).toHaveText('shininess');
  const labels = page.locator('#labels .obj-label.value');
  await expect(labels).toHaveText(['0', '5', '20', '60', '128']);
  const stage = await page.locator('#image').boundingBox();
  const boxes = await labels.evaluateAll((all) => all.map((l) => { const r = l.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; }));
  for (const box of boxes) {
    expect(box.x).toBeGreaterThanOrEqual(stage.x - 0.5);
    expect(box.x + box.w).toBeLessThanOrEqual(stage.x + stage.width + 0.5);
    expect(box.y + box.h).toBeLessThanOrEqual(stage.y + stage.height + 0.5);
    expect(box.y).toBeGreaterThan(stage.y + stage.height / 2);  // under the spheres' centres
  }
  // Neighbours do not overlap.
  for (let i = 1; i < boxes.length; i++) expect(boxes[i].x).toBeGreaterThan(boxes[i - 1].x + boxes[i - 1].w);
  const centres = boxes.map((b) => b.x + b.w / 2);
  expect([...centres].sort((a, b) => a - b)).toEqual(centres);
  // Each label sits under its sphere: the spheres are evenly spaced, so are the labels, about the image's centre.
  const gaps = centres.slice(1).map((c, i) => c - centres[i]);
  for (const gap of gaps) expect(Math.abs(gap - gaps[0])).toBeLessThan(gaps[0] * 0.1);
  expect(Math.abs(centres[2] - (stage.x + stage.width / 2))).toBeLessThan(2);
  // Not a study (one material everywhere): no labels.
  await preset(page, 'attenuation');
  await expect(page.locator('#labels .obj-label')).toHaveCount(0);
});

test('the scene lives in the address: shareable, kept on reload, the back button steps back', async ({ page, context }) => {
  await openPage(page);
  await preset(page, 'light-types');
  await expect.poll(() => page.evaluate(() => location.hash)).toBe('#preset=light-types');
  await numberInput(page, '/lights/0/position', 0).fill('-1.25');
  await settled(page);
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#preset=light-types&scene=/);
  const edited = await page.evaluate(() => window.glint.scene);
  expect(edited.lights[0].position[0]).toBe(-1.25);
  // Reload: the same scene, still known as edited from its preset.
  await page.reload();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene)).toEqual(edited);
  await expect(page.locator('#preset-info .edited')).toBeVisible();
  // Shared: another tab opening the address gets the same scene and image.
  const url = page.url();
  const other = await context.newPage();
  await other.goto(url);
  await settled(other);
  expect(await other.evaluate(() => window.glint.scene)).toEqual(edited);
  await other.close();
  // Back: the preset as it was; forward: the edit again.
  await page.goBack();
  await settled(page);
  await expect.poll(() => page.evaluate(() => location.hash)).toBe('#preset=light-types');
  expect(await page.evaluate(() => window.glint.scene.lights[0].position[0])).toBe(-2);
  await expect(page.locator('#presets button[data-preset="light-types"]')).toHaveAttribute('aria-pressed', 'true');
  await page.goForward();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene)).toEqual(edited);
  // The server's own form, ?scene=, opens too; the address is compact (no %7B for braces).
  const scene = shinySphere(12);
  await page.goto(`/?scene=${encodeURIComponent(JSON.stringify(scene))}`);
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene)).toEqual(scene);
  await numberInput(page, '/objects/0/material/shininess').fill('13');
  await settled(page);
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#scene=\{/);
  expect(await page.evaluate(() => location.hash)).not.toMatch(/%7B|%5B|%2C|%3A/i);
});

test('a slider drag is one history entry, not one per event', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(1));
  await page.waitForTimeout(1100);  // past the burst window: the next change is a new entry
  const before = await page.evaluate(() => history.length);
  await dragSlider(slider(page, '/objects/0/material/shininess'), 100, 20);
  await settled(page);
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('100');
  expect(await page.evaluate(() => history.length)).toBe(before + 1);
});

test('the lights overlay labels every light inside the frame, on a dark box', async ({ page }) => {
  await openPage(page);
  await preset(page, 'light-types');
  await page.getByLabel('Show lights').check();
  const canvas = page.locator('#overlay');
  const drawn = JSON.parse(await canvas.getAttribute('data-drawn'));
  expect(drawn.map((d) => d.kind)).toEqual(['point', 'directional', 'spot']);
  const size = await canvas.evaluate((c) => ({ width: c.clientWidth, height: c.clientHeight }));
  for (const d of drawn) {
    expect(d.label, `L${d.index} has a label`).toBeTruthy();
    expect(d.label.x).toBeGreaterThanOrEqual(0);
    expect(d.label.y).toBeGreaterThanOrEqual(0);
    expect(d.label.x + d.label.width).toBeLessThanOrEqual(size.width);
    expect(d.label.y + d.label.height).toBeLessThanOrEqual(size.height);
  }
  // The box behind each label is dark and opaque enough to read over a white highlight.
  const boxes = await canvas.evaluate((c, labels) => {
    const g = c.getContext('2d');
    const ratio = c.width / c.clientWidth;
    return labels.map((l) => Array.from(g.getImageData(Math.round((l.x + 1) * ratio), Math.round((l.y + 1) * ratio), 1, 1).data));
  }, drawn.map((d) => d.label));
  for (const [r, g, b, a] of boxes) {
    expect(a).toBeGreaterThan(150);
    expect(r + g + b).toBeLessThan(60);
  }
});

test('lights outside the view are edge markers pointing toward them', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { width: 320, height: 240, camera: { eye: [0, 0, 5], center: [0, 0, 0], fovy: 40 },
    lights: [{ position: [0.5, 0.5, 1, 1] }, { position: [-40, 0, 0, 1], diffuse: 1 }, { position: [0, 30, 0, 1], diffuse: 1 },
      { position: [3, 0, 9, 1], diffuse: 1 }],
    objects: [{ shape: 'sphere', material: { color: 0.6 } }] });
  await page.getByLabel('Show lights').check();
  const drawn = JSON.parse(await page.locator('#overlay').getAttribute('data-drawn'));
  const size = await page.locator('#overlay').evaluate((c) => ({ width: c.clientWidth, height: c.clientHeight }));
  expect(drawn.map((d) => d.edge)).toEqual([false, true, true, true]);
  const [, left, above, behind] = drawn;
  expect(left.at[0]).toBeLessThan(size.width * 0.15);              // far left: the left edge
  expect(Math.abs(left.at[1] - size.height / 2)).toBeLessThan(size.height * 0.1);
  expect(above.at[1]).toBeLessThan(size.height * 0.15);            // far up: the top edge
  expect(behind.at[0]).toBeGreaterThan(size.width * 0.85);         // behind the eye, to the right: the right edge
  for (const d of drawn) {
    expect(d.label.x).toBeGreaterThanOrEqual(0);
    expect(d.label.x + d.label.width).toBeLessThanOrEqual(size.width);
    expect(d.label.y).toBeGreaterThanOrEqual(0);
    expect(d.label.y + d.label.height).toBeLessThanOrEqual(size.height);
  }
});

test('after a refused edit the overlay still draws the scene the image shows', async ({ page, expectPageErrors }) => {
  expectPageErrors(httpStatusError(422));
  await openPage(page);
  await applySceneJson(page, spotOnSquare(-1));
  await page.getByLabel('Show lights').check();
  const accepted = JSON.parse(await page.locator('#overlay').getAttribute('data-drawn'))[0].at;
  // One edit the server refuses (cutoff 120), with the light moved in the same scene.
  await page.evaluate(() => {
    const app = window.glint;
    app.scene.lights[0].spotCutoff = 120;
    app.scene.lights[0].position[0] = 1;
    app.changed();
  });
  await settled(page);
  await expect(page.locator('#problems')).toContainText('/lights/0/spotCutoff');
  await page.locator('#overlay').evaluate(() => window.glint.drawOverlay());
  expect(JSON.parse(await page.locator('#overlay').getAttribute('data-drawn'))[0].at).toEqual(accepted);
  // Fixed: the image and the overlay move together.
  await numberInput(page, '/lights/0/spotCutoff').fill('20');
  await settled(page);
  expect(JSON.parse(await page.locator('#overlay').getAttribute('data-drawn'))[0].at[0]).toBeGreaterThan(accepted[0] + 20);
});

test('the JSON panel says "Applied." only for a scene the server accepted', async ({ page, expectPageErrors }) => {
  expectPageErrors(httpStatusError(422));
  await openPage(page);
  await openJsonPanel(page);
  const status = page.locator('.json-status');
  const area = page.locator('textarea.scene-json');
  const bad = spotOnSquare(0);
  bad.lights[0].spotCutoff = 120;
  await area.fill(JSON.stringify(bad));
  await page.getByRole('button', { name: 'Apply' }).click();
  await settled(page);
  await expect(status).toContainText('Not applied');
  await expect(status).toContainText('1 error,');
  await expect(status).not.toContainText('Applied.');
  await expect(status).toHaveClass(/\berror\b/);
  await area.fill(JSON.stringify(spotOnSquare(0)));
  await page.getByRole('button', { name: 'Apply' }).click();
  await settled(page);
  await expect(status).toHaveText('Applied.');
});

test('counts read right: 1 step, 1 triangle', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { camera: { eye: [0.3, 0.3, 3], center: [0.3, 0.3, 0] },
    objects: [{ shape: 'mesh', positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], material: { color: 0.8 }, transform: [{ translate: [0, 0, 0] }] }] });
  await expect(page.locator('#triangles')).toHaveText('1 triangle');
  await page.locator('details.geometry > summary').first().click();
  await expect(page.locator('details[data-pointer="/objects/0/transform"] > summary')).toContainText('transform (1 step,');
  await page.getByRole('button', { name: 'Add step' }).click();
  await expect(page.locator('details[data-pointer="/objects/0/transform"] > summary')).toContainText('transform (2 steps,');
});

test('GL\'s surprises get a note: a two-sided teapot, shininess 0, cutoff 180, the position\'s w', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { lightModel: { twoSide: true }, lights: [{ position: [1, 1, 2, 1] }],
    objects: [{ shape: 'teapot', material: { color: [0.8, 0.5, 0.2], specular: 1, shininess: 0 } }] });
  const notes = page.locator('#gl-notes');
  await expect(notes).toBeVisible();
  await expect(notes.locator('li[data-pointer="/objects/0"]')).toContainText('its outside is lit with the back material');
  await expect(notes.locator('li[data-pointer="/objects/0"]')).toContainText('glFrontFace(GL_CW)');
  await expect(page.locator('details.object[data-pointer="/objects/0"] > .gl-hint')).toContainText('wound clockwise');
  await expect(field(page, '/objects/0/material/shininess').locator('.gl-hint')).toContainText('(n·h)^0 = 1');
  await expect(field(page, '/lights/0/position').locator('.gl-hint')).toContainText('a point light');
  // w = 0: the note says directional.
  await numberInput(page, '/lights/0/position', 3).fill('0');
  await settled(page);
  await expect(field(page, '/lights/0/position').locator('.gl-hint')).toContainText('w = 0: a directional light');
  // twoSide off and a real shininess: those notes go.
  await page.getByLabel('twoSide', { exact: true }).uncheck();
  await numberInput(page, '/objects/0/material/shininess').fill('30');
  await settled(page);
  await expect(notes).toBeHidden();
  await expect(page.locator('.gl-hint', { hasText: 'wound clockwise' })).toHaveCount(0);
  await expect(page.locator('.gl-hint', { hasText: '(n·h)^0' })).toHaveCount(0);
  // A spotlight's cutoff typed as 180: GL's "no spot".
  await applySceneJson(page, spotOnSquare(0));
  await numberInput(page, '/lights/0/spotCutoff').fill('180');
  await settled(page);
  await expect(field(page, '/lights/0/spotCutoff').locator('.gl-hint')).toContainText('no spot');
  await expect(notes).toContainText('spotCutoff 180');
});
