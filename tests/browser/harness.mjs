// Shared set-up for the browser suite: serve www/ on a free loopback port with http-server and
// drive Debian's Chromium through playwright-core (no browser download).
import { spawn, spawnSync } from 'node:child_process';
import { mkdirSync, existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const root = fileURLToPath(new URL('../..', import.meta.url));
export const artifacts = `${root}/artifacts/browser`;
// The BARN worlds are public data outside the project (`../shared/benchmarks`, or
// APF_BENCHMARKS); `make stage` copies them next to the page when they are there. A test that
// needs them is skipped with this reason when they are not.
export const barnDir = `${process.env.APF_BENCHMARKS ?? `${root}/../shared/benchmarks`}/barn/scenarios`;
export const noBarn = existsSync(`${root}/www/scenarios/barn/index.json`) ? false
  : `the BARN worlds are not staged (none at ${barnDir}; set APF_BENCHMARKS and run make stage)`;

const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic', ...(process.env.EXTRA_FLAGS ? process.env.EXTRA_FLAGS.split(' ') : [])];

async function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
  });
}

async function waitForServer(url, ms = 15000) {
  const until = Date.now() + ms;
  while (Date.now() < until) {
    try { if ((await fetch(url)).ok) return; } catch { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`server at ${url} did not come up within ${ms} ms`);
}

// Start the server and the browser; returns helpers and a close() to call after the tests.
export async function startSession() {
  mkdirSync(artifacts, { recursive: true });
  const port = await freePort();
  const server = spawn(`${root}/node_modules/.bin/http-server`, ['www', '-p', String(port), '-a', '127.0.0.1', '-c-1', '-s'],
    { cwd: root, stdio: 'ignore' });
  const base = `http://127.0.0.1:${port}/`;
  await waitForServer(base);
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS, headless: true });

  // A fresh page with the playground loaded; `errors` collects console errors and page errors.
  async function openPage({ url = base, width = 1280, height = 800, context = null } = {}) {
    // The offline copy (www/sw.js) is blocked unless a test asks for it (offline.test.mjs):
    // every other page is served by the test's server, as it changes.
    const ctx = context ?? await browser.newContext({ viewport: { width, height }, serviceWorkers: 'block' });
    const page = await ctx.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(process.env.APF_STACKS ? `${e}\n${e.stack}` : String(e)));
    await page.goto(url);
    try {
      await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 20000 });
    } catch (e) {
      throw new Error(`the playground did not become ready: ${e.message}\npage errors: ${errors.join('\n')}`);
    }
    return { page, errors, context: ctx };
  }

  async function close() {
    await browser.close();
    server.kill();
  }
  return { base, browser, openPage, close };
}

// Wait until the planning worker has answered and the picture shows the current scene.
export async function settle(page) {
  await page.evaluate(() => window.playground.settled());
}

// The hook's state once settled: scene, toggles, params and the plan (CLI JSON shape).
export async function settledState(page) {
  return page.evaluate(async () => { await window.playground.settled(); return window.playground.getState(); });
}

// Pick a scenario from the "Scenario" select by file name and wait for the plan.
export async function selectScenario(page, file) {
  await page.evaluate(() => { delete document.body.dataset.scenario; });
  await page.getByLabel('Scenario', { exact: true }).selectOption(file);
  await page.waitForFunction((f) => document.body.dataset.scenario === f, file);
  await settle(page);
}

// The outcome word shown on the page ("reached", "max_iterations", ...), once settled.
export async function shownOutcome(page) {
  await settle(page);
  return page.locator('#outcome').getAttribute('data-outcome');
}

// The outcome sentence shown on the page, once settled.
export async function shownOutcomeText(page) {
  await settle(page);
  return page.locator('#outcome').textContent();
}

// Drag with the mouse from world point `from` to `to` in `steps` moves, a frame apart.
export async function drag(page, from, to, steps = 12) {
  const a = await page.evaluate((p) => window.playground.worldToClient(p), from);
  const b = await page.evaluate((p) => window.playground.worldToClient(p), to);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(a[0] + (b[0] - a[0]) * i / steps, a[1] + (b[1] - a[1]) * i / steps);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  await page.mouse.up();
}

// The native CLI, the very binary `cargo test --profile suite` builds earlier in `make test`:
// asking Cargo for it the way the tests build it (with the dev-dependencies' features) finds it
// fresh, where `cargo run` would rebuild the crate with other features (about a minute).
let apfExe;
function apfBinary() {
  if (apfExe) return apfExe;
  const build = spawnSync('cargo', ['test', '--profile', 'suite', '--no-run', '--test', 'cli', '--message-format=json'], { cwd: root, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (build.status !== 0) throw new Error(`building the apf binary failed (${build.status}): ${build.stderr}`);
  for (const line of build.stdout.split('\n')) {
    if (!line.startsWith('{')) continue;
    const m = JSON.parse(line);
    if (m.reason === 'compiler-artifact' && m.target.name === 'apf' && m.target.kind.includes('bin') && m.executable) apfExe = m.executable;
  }
  if (!apfExe) throw new Error('cargo built no apf executable (expected a compiler-artifact for the bin target apf)');
  return apfExe;
}

// `ok`: the exit codes that are answers (`apf plan` exits 1 for a plan that did not reach).
export function apf(args, { ok = [0] } = {}) {
  const out = spawnSync(apfBinary(), args, { cwd: root, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (!ok.includes(out.status)) throw new Error(`apf ${args.join(' ')} failed (${out.status}): ${out.stderr}`);
  return out.stdout;
}

// The map's canvas pixel (RGBA) at world point `w`.
export async function pixelAt(page, w) {
  return page.evaluate((w) => {
    const [cx, cy] = window.playground.worldToClient(w);
    const canvas = document.getElementById('scene');
    const r = canvas.getBoundingClientRect();
    const k = canvas.width / r.width;
    return Array.from(canvas.getContext('2d').getImageData(Math.round((cx - r.left) * k), Math.round((cy - r.top) * k), 1, 1).data);
  }, w);
}
