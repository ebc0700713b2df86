// The controls: built from the server's schema, and moving them changes the
// image the way the lighting equation says it should.
import { test, expect, openPage, settled, applySceneJson, field, numberInput, slider, dragSlider, imageStats, shinySphere, spotOnSquare } from './helpers.mjs';

test('the page loads, renders and shows timings and the triangle count', async ({ page }) => {
  await openPage(page);
  await expect(page.locator('#image')).toHaveJSProperty('complete', true);
  expect(await page.locator('#image').evaluate((img) => img.naturalWidth)).toBeGreaterThan(0);
  await expect(page.locator('#triangles')).toHaveText(/^[\d,]+ triangles$/);
  await expect(page.locator('#stats .timing[data-name="render"]')).toHaveText(/render [\d.]+ ms/);
  await expect(page.locator('#stats .timing[data-name="total"]')).toBeVisible();
  const stats = await imageStats(page);
  expect(stats.nonBlack).toBeGreaterThan(1000);
});

test('every slider shows its GL name and legal range from the server schema', async ({ page, request }) => {
  await openPage(page);
  await applySceneJson(page, spotOnSquare(0));
  const openapi = await (await request.get('/openapi.json')).json();
  const light = openapi.components.schemas.Scene.$defs.light0.properties;
  const cutoff = field(page, '/lights/0/spotCutoff');
  await expect(cutoff.locator('code.gl')).toHaveText(light.spotCutoff['x-glName']);
  const range = light.spotCutoff.anyOf.find((b) => b.type);
  await expect(cutoff.locator('.range')).toHaveText(`[${range.minimum}, ${range.maximum}] or 180`);
  expect(await slider(page, '/lights/0/spotCutoff').getAttribute('max')).toBe(String(range.maximum));
  const shininess = openapi.components.schemas.Scene.$defs.material.properties.shininess;
  const shine = field(page, '/objects/0/material/shininess');
  await expect(shine.locator('code.gl')).toHaveText('GL_SHININESS');
  await expect(shine.locator('.range')).toHaveText(`[${shininess.minimum}, ${shininess.maximum}]`);
  // Every number field on the page sits beside a slider, every slider beside a number field.
  const pairs = await page.locator('.pair').evaluateAll((all) => all.map((p) => p.querySelectorAll('input[type=range], input[type=number]').length));
  expect(pairs.length).toBeGreaterThan(20);
  expect(pairs.every((n) => n === 2)).toBe(true);
});

test('raising shininess shrinks the highlight', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(5));
  const broad = await imageStats(page);
  await dragSlider(slider(page, '/objects/0/material/shininess'), 80);
  await settled(page);
  await expect(numberInput(page, '/objects/0/material/shininess')).toHaveValue('80');
  const tight = await imageStats(page);
  expect(broad.bright).toBeGreaterThan(50);
  expect(tight.bright).toBeGreaterThan(0);
  expect(tight.bright).toBeLessThan(broad.bright / 3);
});

test('moving a spotlight moves the lit spot the same way', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, spotOnSquare(-1));
  const left = await imageStats(page);
  await dragSlider(slider(page, '/lights/0/position', 0), 1);
  await settled(page);
  const right = await imageStats(page);
  expect(left.centroid.x).toBeLessThan(128 - 20);
  expect(right.centroid.x).toBeGreaterThan(128 + 20);
  expect(Math.abs(right.centroid.y - left.centroid.y)).toBeLessThan(3);
  // Up in the scene is up in the image (top row first).
  await numberInput(page, '/lights/0/position', 1).fill('1');
  await settled(page);
  expect((await imageStats(page)).centroid.y).toBeLessThan(right.centroid.y - 20);
});

test('switching the shade model changes the image: flat shows facets', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { ...shinySphere(20), shadeModel: 'smooth', objects: [{ ...shinySphere(20).objects[0], slices: 16, stacks: 8 }] });
  const smooth = await imageStats(page);
  await field(page, '/shadeModel').locator('select').selectOption('flat');
  await settled(page);
  const flat = await imageStats(page);
  expect(flat.colours).toBeLessThan(smooth.colours / 4);
  // The object's own shade model overrides the scene's (folded with its shape, under its material).
  await page.locator('details.object[data-pointer="/objects/0"] details.geometry > summary').click();
  await field(page, '/objects/0/shadeModel').locator('select').selectOption('phong');
  await settled(page);
  expect((await imageStats(page)).colours).toBeGreaterThan(flat.colours * 4);
  expect(await page.evaluate(() => window.glint.scene.objects[0].shadeModel)).toBe('phong');
});

test('lights and objects are added and removed; a new light shows up', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { lights: [{ position: [0, 0, 1, 0], diffuse: [0.3, 0.3, 0.3] }], objects: [{ shape: 'cube', material: { color: 0.8 } }] });
  const before = await imageStats(page);
  await page.getByRole('button', { name: 'Add light' }).click();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.lights.length)).toBe(2);
  await expect(page.locator('details.light')).toHaveCount(2);
  expect((await imageStats(page)).meanLuma).toBeGreaterThan(before.meanLuma + 5);
  await page.getByRole('button', { name: 'Remove GL_LIGHT1' }).click();
  await expect(page.locator('details.light')).toHaveCount(1);
  // Up to GL_MAX_LIGHTS (the schema's maxItems), no more.
  for (let i = 1; i < 8; i++) await page.getByRole('button', { name: 'Add light' }).click();
  await expect(page.getByRole('button', { name: 'Add light' })).toBeDisabled();
  await page.locator('#controls details.section').filter({ hasText: 'Objects (' }).first().locator('select').first().selectOption('torus');
  await page.getByRole('button', { name: 'Add object' }).click();
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.objects.map((o) => o.shape))).toEqual(['cube', 'torus']);
  await expect(field(page, '/objects/1/rings')).toBeVisible();
  await page.getByRole('button', { name: 'Remove object 0' }).click();
  expect(await page.evaluate(() => window.glint.scene.objects.map((o) => o.shape))).toEqual(['torus']);
});

test('TW simple controls write the contract\'s shorthands', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, { objects: [{ shape: 'sphere', material: { diffuse: [0.2, 0.4, 0.6], specular: [0.5, 0.5, 0.5] } }] });
  await page.locator('details.material').first().getByLabel(/TW's simple controls/).check();
  await settled(page);
  const material = await page.evaluate(() => window.glint.scene.objects[0].material);
  expect(material).toEqual({ color: [0.2, 0.4, 0.6], specular: 0.5 });
  await numberInput(page, '/objects/0/material/specular').fill('0.9');
  await settled(page);
  expect(await page.evaluate(() => window.glint.scene.objects[0].material.specular)).toBe(0.9);
  await page.locator('details.light').first().getByLabel(/one colour for ambient, diffuse and specular/).check();
  expect(await page.evaluate(() => Object.keys(window.glint.scene.lights[0]))).toContain('color');
});

test('a late answer to an older request never replaces a newer image; stale requests are aborted', async ({ page }) => {
  await openPage(page);
  const outcome = await page.evaluate(async () => {
    const { RenderClient } = await import('/js/render-client.js');
    const shown = [], aborted = [], answers = [];
    // A fetch whose answers the test releases in any order; it honours abort like fetch.
    const fetchImpl = (url, { body, signal }) => new Promise((resolve, reject) => {
      signal.addEventListener('abort', () => { aborted.push(body); reject(new DOMException('aborted', 'AbortError')); });
      answers.push({ body, answer: () => resolve(new Response(new Blob([body]), { headers: { 'Content-Type': 'image/png' } })) });
    });
    const client = new RenderClient({ fetchImpl, onImage: (r) => shown.push(r.body), onProblem: () => shown.push('problem') });
    const first = client.send('first');
    const second = client.send('second');   // aborts the first
    const third = client.send('third');     // aborts the second
    answers[2].answer();
    await third;
    answers[0].answer(); answers[1].answer();  // too late: already aborted
    await Promise.allSettled([first, second]);
    return { shown, aborted };
  });
  expect(outcome.aborted).toEqual(['first', 'second']);
  expect(outcome.shown).toEqual(['third']);
});

test('an older answer that ignores the abort and arrives after the newer one is discarded', async ({ page }) => {
  await openPage(page);
  const [older, newer] = [shinySphere(2), shinySphere(100)];
  const outcome = await page.evaluate(async ({ older, newer }) => {
    const app = window.glint;
    const realFetch = window.fetch.bind(window);
    let releaseOlder;
    const olderHeld = new Promise((resolve) => { releaseOlder = resolve; });
    let calls = 0;
    // The real server, reached by a fetch that drops the abort signal (as a request already
    // answered, or a proxy, would): the first answer is held back until the second is shown.
    app.client.fetch = async (url, { signal, ...init }) => {
      const call = ++calls;
      const response = await realFetch(url, init);
      if (call === 1) await olderHeld;
      return response;
    };
    app.loadScene(older);
    const olderSent = app.client.flush();
    app.loadScene(newer);
    const newerSent = app.client.flush();
    await newerSent;
    const shownFirst = { seq: app.current.seq, body: app.current.body };
    releaseOlder();
    await olderSent;
    return { calls, shownFirst, seq: app.client.seq, shownSeq: app.current.seq, shownBody: app.current.body,
      imageSeq: document.querySelector('#image').dataset.seq };
  }, { older, newer });
  expect(outcome.calls).toBe(2);
  expect(outcome.shownFirst).toEqual({ seq: outcome.seq, body: JSON.stringify(newer) });
  // After the older answer came in, the newer scene's image is still the one on screen.
  expect(outcome.shownBody).toBe(JSON.stringify(newer));
  expect(outcome.shownSeq).toBe(outcome.seq);
  expect(outcome.imageSeq).toBe(String(outcome.seq));
  await settled(page);
  expect((await imageStats(page)).seq).toBe(outcome.seq);
});

// RenderClient.schedule() (web/js/render-client.js) clears the previous timer on
// every change and sets a new one: kDebounceMs of quiet, or 0 ms once maxWait
// (≥ kMinMaxWaitMs) has passed since the first unsent change. flush() sends.
const debounce = (page) => page.evaluate(() => import('/js/render-client.js')
  .then(({ kDebounceMs, kMinMaxWaitMs }) => ({ kDebounceMs, kMinMaxWaitMs })));

test('a burst of input events with no pause between them sends exactly one request', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(1));
  const before = await page.evaluate(() => window.glint.client.seq);
  // 40 events in one task: no timer runs between them, so each event's schedule()
  // cancels the timer the previous one set (even one of 0 ms, should the burst outlast
  // maxWait); the last timer alone fires: one flush, one request.
  await slider(page, '/objects/0/material/shininess').evaluate((input) => {
    for (let v = 2; v <= 41; v++) {
      input.value = String(v);
      input.dispatchEvent(new Event('input', { bubbles: true }));
    }
  });
  await settled(page);
  const state = await page.evaluate(() => ({ requests: window.glint.client.seq, shown: window.glint.current.body,
    scene: JSON.stringify(window.glint.scene) }));
  expect(state.requests - before).toBe(1);
  expect(state.shown).toBe(state.scene);
  expect(JSON.parse(state.shown).objects[0].material.shininess).toBe(41);
});

test('a fast drag sends few requests and the image shown is the last scene\'s', async ({ page }) => {
  await openPage(page);
  await applySceneJson(page, shinySphere(1));
  const { kDebounceMs, kMinMaxWaitMs } = await debounce(page);
  const before = await page.evaluate(() => window.glint.client.seq);
  const events = await dragSlider(slider(page, '/objects/0/material/shininess'), 128, 40);
  await settled(page);
  const state = await page.evaluate(() => ({ shown: window.glint.current.body, scene: JSON.stringify(window.glint.scene),
    requests: window.glint.client.seq }));
  expect(state.shown).toBe(state.scene);
  // The most requests schedule() can send for these events: while they come less than
  // kDebounceMs apart the quiet timer never fires, and a maxWait request needs at least
  // kMinMaxWaitMs since the first change after the previous request, so at most
  // span / kMinMaxWaitMs of those; plus one per pause of kDebounceMs or more (a slow timer
  // on a busy machine; 1 ms of slack for timer rounding) and the one after the last event.
  // 40 events exactly 16 ms apart (624 ms) would allow 7 + 1 = 8; the page's own work per event
  // stretches the gaps (here 830–1080 ms in all, 4–12 pauses: bounds 15–26, 7–9 sent).
  const span = events.at(-1).done - events[0].at;
  const pauses = events.slice(1).filter((e, i) => e.at - events[i].at >= kDebounceMs - 1).length;
  const bound = Math.floor(span / kMinMaxWaitMs) + pauses + 1;
  const requests = state.requests - before;
  expect(requests).toBeGreaterThanOrEqual(1);
  expect(requests, `${events.length} events over ${span.toFixed(0)} ms, ${pauses} pauses`).toBeLessThanOrEqual(bound);
});

test('dragging the image orbits the camera; the wheel zooms', async ({ page }) => {
  await openPage(page);
  const box = await page.locator('#stage').boundingBox();
  const eye0 = await page.evaluate(() => window.glint.camera().eye);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2, { steps: 6 });
  await page.mouse.up();
  await settled(page);
  const eye1 = await page.evaluate(() => window.glint.scene.camera.eye);
  expect(eye1[0]).toBeLessThan(-0.5);  // dragging right swings the eye to the left
  const distance = (e) => Math.hypot(...e);
  expect(distance(eye1)).toBeCloseTo(distance(eye0), 3);
  await expect(numberInput(page, '/camera/eye', 0)).toHaveValue(String(eye1[0]));
  await page.mouse.wheel(0, -200);
  await settled(page);
  expect(distance(await page.evaluate(() => window.glint.scene.camera.eye))).toBeLessThan(distance(eye1) * 0.9);
});
