// End-to-end tests of the web page in Debian's Chromium against a real
// `glint serve` (docs/TESTING.md, "The browser tests"). No browser is
// downloaded: executablePath is the system's.
//   GLINT_BIN       the server binary (default ../../build/server/glint)
//   GLINT_WEB_PORT  its port (default: a free one, picked once per run)
//   CHROMIUM        the browser (default /usr/bin/chromium)
import { defineConfig } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

// The config is evaluated again in every worker process; the port picked
// first is passed on through the environment, which workers inherit.
if (!process.env.GLINT_WEB_PORT) {
  process.env.GLINT_WEB_PORT = execFileSync(process.execPath, ['-e',
    "const s=require('net').createServer().listen(0,'127.0.0.1',()=>{process.stdout.write(String(s.address().port));s.close()})"],
  { encoding: 'utf8' }).trim();
}
const port = process.env.GLINT_WEB_PORT;
const binary = path.resolve(here, process.env.GLINT_BIN ?? '../../build/server/glint');
const webRoot = path.resolve(here, '../../web');
const serverLog = path.join(here, 'glint-serve.log');  // the access log: kept out of the reporter's output
// Models uploaded by the specs go to a folder of this run, not the user's store.
if (!process.env.GLINT_WEB_MODEL_DIR)
  process.env.GLINT_WEB_MODEL_DIR = fs.mkdtempSync(path.join(os.tmpdir(), 'glint-web-models-'));
const modelDir = process.env.GLINT_WEB_MODEL_DIR;
export const baseURL = `http://127.0.0.1:${port}`;

export default defineConfig({
  testDir: './specs',
  timeout: 60_000,
  expect: { timeout: 15_000 },
  fullyParallel: true,
  workers: Number(process.env.GLINT_WEB_WORKERS ?? 2),
  reporter: [['list']],
  outputDir: './test-results',
  use: {
    baseURL,
    viewport: { width: 1280, height: 800 },
    launchOptions: {
      executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
      args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
        '--disable-component-update', '--disable-sync'],
    },
    trace: 'off',
  },
  webServer: {
    command: `exec ${JSON.stringify(binary)} serve --host 127.0.0.1 --port ${port} --web-root ${JSON.stringify(webRoot)} --model-dir ${JSON.stringify(modelDir)} --workers 1 2> ${JSON.stringify(serverLog)}`,
    url: `${baseURL}/readyz`,
    timeout: 60_000,
    reuseExistingServer: false,
    stdout: 'ignore',
    stderr: 'pipe',  // only what the shell itself says (a missing binary)
  },
});
