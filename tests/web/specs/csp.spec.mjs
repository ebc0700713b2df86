// The page runs under the server's strict Content-Security-Policy (self only,
// images also from blob: and data:): no inline <script>, no inline handlers,
// no eval, no inline <style> or style="" in the HTML. The policy is set here
// on the page's answer too, so the spec holds with a server that sends none.
import fs from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { test, expect, settled, shinySphere, applySceneJson } from './helpers.mjs';

// The policy server/static_files.cpp sends with the page (kPagePolicy).
const kPolicy = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; connect-src 'self'; "
  + "object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";
const webRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../../web');

test('index.html has no inline script, handler or style', async () => {
  const html = await fs.readFile(path.join(webRoot, 'index.html'), 'utf8');
  expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/i);
  expect(html).not.toMatch(/\son[a-z]+\s*=/i);
  expect(html).not.toMatch(/<style\b/i);
  expect(html).not.toMatch(/\sstyle\s*=/i);
  for (const file of await fs.readdir(path.join(webRoot, 'js'))) {
    const js = await fs.readFile(path.join(webRoot, 'js', file), 'utf8');
    expect(js, file).not.toMatch(/\beval\s*\(|new Function\s*\(|setAttribute\(\s*['"]style['"]|\.innerHTML\s*=/);
  }
});

test('under default-src \'self\' the page renders, edits and draws its overlay with no violation', async ({ page }) => {
  await page.route('**/*', async (route) => {
    const response = await route.fetch();
    const type = response.headers()['content-type'] ?? '';
    if (!type.startsWith('text/html')) return route.fulfill({ response });
    return route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': kPolicy } });
  });
  await page.addInitScript(() => {
    window.cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  await page.goto('/#preset=material-study');
  await settled(page);
  await expect(page.locator('#labels .obj-label.value')).toHaveCount(5);
  await page.getByLabel('Show lights').check();
  await applySceneJson(page, shinySphere(20));
  await page.locator('.field[data-pointer="/objects/0/material/specular"]').getByRole('button', { name: /one grey slider/ }).click();
  await settled(page);
  expect(await page.evaluate(() => window.cspViolations)).toEqual([]);
  expect(await page.evaluate(() => document.querySelector('#image').naturalWidth)).toBeGreaterThan(0);
});
