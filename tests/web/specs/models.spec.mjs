// Issue 14 on the page: a model file picked with "Upload model…" or dropped
// on the page goes to POST /v1/models and comes back as an object of the
// scene ({"shape": "model", "model": id}) drawn in the image; the model
// field offers the stored models.
import { test, expect, httpStatusError, openPage, settled, applySceneJson, imagePixel } from './helpers.mjs';

const sceneOf = (page) => page.evaluate(() => JSON.parse(window.glint.body()));
// One triangle facing the viewer (+z), its centroid off the origin: "fit"
// centres it, so the image's centre is inside it.
const triangle = (dx) => `v ${-1 + dx} -1 0\nv ${1 + dx} -1 0\nv ${dx} 1 0\nf 1 2 3\n`;
const black = { width: 64, height: 64, background: [0, 0, 0], lights: [{ position: [0, 0, 1, 0] }], objects: [] };

test('a picked model file is uploaded, added as an object and drawn', async ({ page, request }) => {
  await openPage(page);
  await applySceneJson(page, black);
  expect(await imagePixel(page, 0.5, 0.5)).toEqual([0, 0, 0, 255]);
  await page.getByLabel('model file to upload').setInputFiles(
    { name: 'triangle.obj', mimeType: 'text/plain', buffer: Buffer.from(triangle(3)) });
  await expect.poll(async () => (await sceneOf(page)).objects?.length ?? 0).toBe(1);
  await settled(page);
  const object = (await sceneOf(page)).objects[0];
  expect(object.shape).toBe('model');
  expect(object.model).toMatch(/^sha256:[0-9a-f]{64}$/);
  const centre = await imagePixel(page, 0.5, 0.5);
  expect(centre[0] + centre[1] + centre[2]).toBeGreaterThan(60);  // lit, not the black background
  const listed = await (await request.get('/v1/models')).json();
  const stored = listed.models.find((m) => m.id === object.model);
  expect(stored).toMatchObject({ format: 'obj', triangles: 1, vertices: 3 });
  await expect(page.getByRole('button', { name: 'Upload model…' })).toBeEnabled();
});

test('a model file dropped on the page is added the same way', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, black);
  const dataTransfer = await page.evaluateHandle((text) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([text], 'dropped.obj', { type: 'text/plain' }));
    return transfer;
  }, triangle(-2));
  await page.dispatchEvent('body', 'drop', { dataTransfer });
  await expect.poll(async () => (await sceneOf(page)).objects?.length ?? 0).toBe(1);
  await settled(page);
  expect((await sceneOf(page)).objects[0].shape).toBe('model');
  const centre = await imagePixel(page, 0.5, 0.5);
  expect(centre[0] + centre[1] + centre[2]).toBeGreaterThan(60);
});

test('a file that is not a model says so beside the objects, and nothing is added', async ({ page, expectPageErrors }) => {
  expectPageErrors(httpStatusError(422));
  await openPage(page);
  await applySceneJson(page, black);
  await page.getByLabel('model file to upload').setInputFiles(
    { name: 'notes.obj', mimeType: 'text/plain', buffer: Buffer.from('this is not a model\n') });
  await expect(page.getByText(/\/objects: Model not uploaded: .+/)).toBeVisible();
  await expect(page.getByRole('button', { name: 'Upload model…' })).toBeEnabled();
  expect((await sceneOf(page)).objects).toEqual([]);
});
