// Shared steps: open the page, wait for the preview to settle, read the
// pixels of the image the page shows, drive controls by JSON Pointer.
// Specs import `test` and `expect` from here, not from @playwright/test: this
// `test` fails any test whose page logs an error the test did not declare.
import { test as base, expect } from '@playwright/test';

export { expect };

/**
 * `test` whose page is watched: an uncaught exception (pageerror) or a
 * console.error (Chromium also logs every HTTP error answer to a fetch as one,
 * "Failed to load resource: … status of 422") fails the test after it ran,
 * unless the test declared it first with expectPageErrors(/pattern/, …).
 */
export const test = base.extend({
  pageErrors: async ({}, use) => { await use({ seen: [], expected: [] }); },
  expectPageErrors: async ({ pageErrors }, use) => {
    await use((...patterns) => { pageErrors.expected.push(...patterns); });
  },
  page: async ({ page, pageErrors }, use) => {
    page.on('pageerror', (error) => pageErrors.seen.push(`uncaught ${error.name}: ${error.message}`));
    page.on('console', (message) => {
      if (message.type() === 'error') pageErrors.seen.push(`console.error: ${message.text()}`);
    });
    await use(page);
    expect(undeclared(pageErrors), 'errors the page logged that the test did not declare with expectPageErrors').toEqual([]);
  },
});

/** What the page logged that no declared pattern matches. */
export const undeclared = ({ seen, expected }) => seen.filter((text) => !expected.some((pattern) => pattern.test(text)));

/** Chromium's console.error for a fetch answered with HTTP `status`. */
export const httpStatusError = (status) => new RegExp(`^console\\.error: Failed to load resource: the server responded with a status of ${status}\\b`);

/** Opens the page and waits for its first image. */
export async function openPage(page) {
  await page.goto('/');
  await settled(page);
}

/** Waits until no render is pending or in flight and the shown result is the latest. */
export async function settled(page) {
  await page.waitForFunction(() => {
    const app = window.glint;
    return app && document.body.dataset.renderState === 'idle' && app.client.pendingBody === null &&
      app.client.inFlight.size === 0 && app.client.shownSeq === app.client.seq && app.shownBody === app.body();
  }, null, { timeout: 30_000 });
}

/** Replaces the scene through the JSON panel, as a user would, and waits for its image. */
export async function applySceneJson(page, scene) {
  await openJsonPanel(page);
  await page.locator('#json-panel textarea.scene-json').fill(JSON.stringify(scene, null, 2));
  await page.locator('#json-panel').getByRole('button', { name: 'Apply' }).click();
  await settled(page);
}

export async function openJsonPanel(page) {
  const panel = page.locator('details.panel', { has: page.locator('#json-panel') });
  if (!(await panel.evaluate((d) => d.open))) await panel.locator('summary').click();
}

/** The field row of a JSON Pointer. */
export const field = (page, pointer) => page.locator(`.field[data-pointer="${pointer}"]`);
export const numberInput = (page, pointer, index = 0) => field(page, pointer).locator('input[type=number]').nth(index);
export const slider = (page, pointer, index = 0) => field(page, pointer).locator('input[type=range]').nth(index);

/**
 * Moves a slider as a drag would: sets its value and fires input events on the
 * way, ~16 ms apart. Returns when each event was fired: [{at, done}], the
 * page's performance.now() before and after its dispatch.
 */
export async function dragSlider(locator, to, steps = 8) {
  return locator.evaluate(async (input, { to, steps }) => {
    const from = Number(input.value);
    const events = [];
    for (let i = 1; i <= steps; i++) {
      input.value = String(from + ((to - from) * i) / steps);
      const at = performance.now();
      input.dispatchEvent(new Event('input', { bubbles: true }));
      events.push({ at, done: performance.now() });
      await new Promise((r) => setTimeout(r, 16));
    }
    return events;
  }, { to, steps });
}

/**
 * Pixel statistics of the image on screen, decoded from its PNG bytes:
 * bright (all channels ≥ bright), lit (luma ≥ lit) with their centroid, mean luma,
 * distinct colours, and the image's size.
 */
export async function imageStats(page, { bright = 240, lit = 30 } = {}) {
  return page.evaluate(async ({ bright, lit }) => {
    const blob = window.glint.current.blob;
    const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const g = canvas.getContext('2d');
    g.drawImage(bitmap, 0, 0);
    const { data, width, height } = g.getImageData(0, 0, bitmap.width, bitmap.height);
    let brightCount = 0, litCount = 0, sx = 0, sy = 0, nonBlack = 0, luma = 0;
    const colours = new Set();
    for (let p = 0; p < width * height; p++) {
      const r = data[4 * p], gg = data[4 * p + 1], b = data[4 * p + 2];
      colours.add((r << 16) | (gg << 8) | b);
      if (r >= bright && gg >= bright && b >= bright) brightCount++;
      if (r + gg + b > 0) nonBlack++;
      luma += 0.299 * r + 0.587 * gg + 0.114 * b;
      if (0.299 * r + 0.587 * gg + 0.114 * b >= lit) { litCount++; sx += p % width; sy += Math.floor(p / width); }
    }
    return { width, height, bright: brightCount, meanLuma: luma / (width * height), lit: litCount, nonBlack, colours: colours.size,
      centroid: litCount ? { x: sx / litCount, y: sy / litCount } : null, seq: window.glint.current.seq };
  }, { bright, lit });
}

/** The PNG bytes of the image on screen, base64. */
export async function imageBase64(page) {
  return page.evaluate(async () => {
    const bytes = new Uint8Array(await window.glint.current.blob.arrayBuffer());
    let text = '';
    for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(text);
  });
}

/** A lit sphere whose highlight is the only near-white area (red diffuse, white specular). */
export const shinySphere = (shininess) => ({
  width: 256, height: 256, shadeModel: 'phong',
  lights: [{ position: [1, 1, 2, 0] }],
  objects: [{ shape: 'sphere', slices: 48, stacks: 24,
    material: { ambient: [0.1, 0, 0], diffuse: [0.6, 0.1, 0.1], specular: [1, 1, 1], shininess } }],
});

/** A square facing the camera, lit only by a spotlight straight down on it from x. */
export const spotOnSquare = (x) => ({
  width: 256, height: 256, lightModel: { ambient: 0 },
  camera: { eye: [0, 0, 5], center: [0, 0, 0] },
  lights: [{ position: [x, 0, 2, 1], spotDirection: [0, 0, -1], spotCutoff: 20, spotExponent: 2 }],
  objects: [{ shape: 'square', shadeModel: 'phong', material: { color: 0.9 },
    transform: [{ translate: [-2, -2, 0] }, { scale: [4, 4, 1] }] }],
});

/** The RGBA of the shown image at fractions (fx, fy) of its width and height (0,0 top left). */
export async function imagePixel(page, fx, fy) {
  return page.evaluate(async ({ fx, fy }) => {
    const bitmap = await createImageBitmap(window.glint.current.blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const g = canvas.getContext('2d');
    g.drawImage(bitmap, 0, 0);
    const x = Math.min(bitmap.width - 1, Math.floor(fx * bitmap.width)), y = Math.min(bitmap.height - 1, Math.floor(fy * bitmap.height));
    return [...g.getImageData(x, y, 1, 1).data];
  }, { fx, fy });
}
