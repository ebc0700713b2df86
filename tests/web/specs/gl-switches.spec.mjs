// Issue 16: GL's switches on the page. A two-sided teapot's note points to the
// object's frontFace control, and "cw" lights its outside with the front
// material; the lighting toggle draws each object in its diffuse colour; the
// material picker offers the classic OpenGL materials by name.
import { test, expect, openPage, settled, applySceneJson, field, imagePixel } from './helpers.mjs';

const sceneOf = (page) => page.evaluate(() => JSON.parse(window.glint.body()));

test('a two-sided teapot\'s note points to frontFace, and "cw" lights its outside with the front material', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { width: 128, height: 128, lightModel: { twoSide: true }, lights: [{ position: [0, 0, 1, 0] }],
    objects: [{ shape: 'teapot', material: { color: [0.1, 0.2, 0.9] }, backMaterial: { color: [0.9, 0.1, 0.1] } }] });
  const note = page.locator('#gl-notes li[data-pointer="/objects/0"]');
  await expect(note).toContainText('set this object\'s frontFace to "cw"');
  const before = await imagePixel(page, 0.5, 0.55);
  expect(before[0]).toBeGreaterThan(3 * before[2]);  // the outside is back faces: red
  const control = field(page, '/objects/0/frontFace').locator('select');
  await expect(control).toHaveValue('ccw');
  await control.selectOption('cw');
  await settled(page);
  expect((await sceneOf(page)).objects[0].frontFace).toBe('cw');
  await expect(page.locator('.gl-hint', { hasText: 'wound clockwise' })).toHaveCount(0);
  const after = await imagePixel(page, 0.5, 0.55);
  expect(after[2]).toBeGreaterThan(3 * after[0]);  // the front material: blue
});

test('the lighting toggle draws each object in its front diffuse, exactly', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { width: 96, height: 96, background: [0, 0, 0],
    objects: [{ shape: 'sphere', material: { ambient: 0.5, diffuse: [0.2, 0.6, 0.4], specular: 1, shininess: 20, emission: [0.3, 0, 0] } }] });
  const lit = await imagePixel(page, 0.5, 0.5);
  expect(lit.slice(0, 3)).not.toEqual([51, 153, 102]);
  const box = page.getByLabel('lighting', { exact: true });
  await expect(box).toBeChecked();
  await box.uncheck();
  await settled(page);
  expect((await sceneOf(page)).lighting).toBe(false);
  await expect(field(page, '/lighting').locator('.gl-hint')).toContainText('its front material\'s diffuse');
  for (const [fx, fy] of [[0.5, 0.5], [0.42, 0.6], [0.58, 0.42]])
    expect(await imagePixel(page, fx, fy)).toEqual([51, 153, 102, 255]);
  await box.check();
  await settled(page);
  expect(await imagePixel(page, 0.5, 0.5)).toEqual(lit);
  await expect(field(page, '/lighting').locator('.gl-hint')).toHaveCount(0);
});

test('the material picker offers the classic OpenGL materials by name', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { width: 96, height: 96, objects: [{ shape: 'sphere', material: { color: 0.8 } }] });
  const uses = page.locator('details.object[data-pointer="/objects/0"] details.material').first().getByLabel('uses', { exact: true });
  const classic = uses.locator('optgroup[label="Classic OpenGL materials"] option');
  await expect(classic).toHaveCount(29);
  await expect(classic.first()).toHaveText('emerald');
  const grey = await imagePixel(page, 0.5, 0.5);
  await uses.selectOption('brass');
  await settled(page);
  expect((await sceneOf(page)).objects[0].material).toBe('brass');
  await expect(page.locator('p.classic')).toContainText('diffuse 0.780392, 0.568627, 0.113725');
  await expect(page.locator('#gl-notes')).toBeHidden();
  const brass = await imagePixel(page, 0.5, 0.5);
  expect(brass).not.toEqual(grey);
  expect(brass[0]).toBeGreaterThan(brass[2]);  // brass is warm
  // Back to inline: a copy of brass's values to edit, the same image.
  await uses.selectOption('');
  await settled(page);
  const material = (await sceneOf(page)).objects[0].material;
  expect(material.diffuse).toEqual([0.780392, 0.568627, 0.113725, 1]);
  expect(await imagePixel(page, 0.5, 0.5)).toEqual(brass);
});
