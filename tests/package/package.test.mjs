// Ours: the npm package as a user gets it. The tarball is packed from
// target/npm/apf-playground (scripts/npm-package.mjs), installed into an empty folder, and used
// from a Node script (ESM and CommonJS), type-checked by TypeScript against its declarations
// (a script that uses them right compiles; one that gets a shape wrong does not), compared key
// by key with what the module returns, and loaded by a page in Chromium through an import map.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = fileURLToPath(new URL('../..', import.meta.url));
const scene = JSON.parse(readFileSync(`${root}scenarios/s3_u_trap.json`, 'utf8'));
let dir;

function run(cmd, args, opts = {}) {
  const r = spawnSync(cmd, args, { encoding: 'utf8', ...opts });
  return { code: r.status, out: `${r.stdout}${r.stderr}` };
}

before(() => {
  let r = run('node', [`${root}scripts/npm-package.mjs`]);
  assert.equal(r.code, 0, `the package assembles: ${r.out}`);
  dir = mkdtempSync(`${tmpdir()}/apf-package-`);
  r = run('npm', ['pack', `${root}target/npm/apf-playground`, '--pack-destination', dir, '--json'], { cwd: dir });
  assert.equal(r.code, 0, `npm pack: ${r.out}`);
  const tarball = JSON.parse(r.out.slice(r.out.indexOf('['))) [0].filename;
  writeFileSync(`${dir}/package.json`, JSON.stringify({ name: 'app', private: true, type: 'module' }));
  r = run('npm', ['install', `${dir}/${tarball}`, '--no-audit', '--no-fund', '--offline'], { cwd: dir });
  assert.equal(r.code, 0, `npm install of the tarball into an empty folder: ${r.out}`);
});
after(() => { if (dir) rmSync(dir, { recursive: true, force: true }); });

test('a Node script plans with the installed package, as ESM and as CommonJS', () => {
  writeFileSync(`${dir}/plan.mjs`, `
    import { World, validateScenario, planners, version } from 'apf-playground';
    const w = new World(${JSON.stringify(scene)});
    const r = w.plan();
    console.log(JSON.stringify({ version: version(), outcome: r.outcome, points: r.path.length, pair: r.path[0].length,
      ratio: r.metrics.length_ratio, planners: planners().map((p) => p.name), bad: validateScenario({ bounds: [0, 0, 1] }) }));
  `);
  let r = run('node', ['plan.mjs'], { cwd: dir });
  assert.equal(r.code, 0, r.out);
  const esm = JSON.parse(r.out);
  assert.equal(esm.version, JSON.parse(readFileSync(`${root}target/npm/apf-playground/package.json`, 'utf8')).version);
  assert.equal(esm.outcome, 'reached', 'the improved planner (the scene\'s default toggles) escapes the U-trap');
  assert.equal(esm.pair, 2, 'the path as [x, y] pairs');
  assert.ok(esm.ratio > 1, `a length ratio against the shortest path: ${esm.ratio}`);
  assert.ok(esm.planners.includes('robust') && esm.planners.includes('rrt'));
  assert.ok(esm.bad.some((m) => /bounds/.test(m)), `validation messages name the field: ${esm.bad}`);
  writeFileSync(`${dir}/plan.cjs`, `
    const { World } = require('apf-playground');
    console.log(new World(${JSON.stringify(scene)}).plan().outcome);
  `);
  r = run('node', ['plan.cjs'], { cwd: dir });
  assert.equal(r.code, 0, r.out);
  assert.equal(r.out.trim(), 'reached');
});

// The fields an interface of api.d.ts declares: name -> optional?
function declared(name) {
  const api = readFileSync(`${dir}/node_modules/apf-playground/types/api.d.ts`, 'utf8');
  const body = new RegExp(`export interface ${name}(?: extends [^{]+)? \\{([\\s\\S]*?)\\n\\}`).exec(api)[1];
  return Object.fromEntries([...body.matchAll(/^\s+([a-z_0-9]+)(\??):/gm)].map((m) => [m[1], m[2] === '?']));
}

test('the declared types match what the module returns, key by key', () => {
  writeFileSync(`${dir}/keys.mjs`, `
    import { World } from 'apf-playground';
    const moving = { bounds: [0, 0, 20, 20], start: [2, 10], goal: [18, 10], obstacles: [{ center: [16, 10.2], radius: 1, velocity: [-0.8, 0] }] };
    const w = new World(moving);
    w.setToggles('robust');
    const r = w.plan();
    console.log(JSON.stringify({ result: Object.keys(r), metrics: Object.keys(r.metrics), params: Object.keys(w.params()), improvements: Object.keys(w.improvements()) }));
  `);
  const r = run('node', ['keys.mjs'], { cwd: dir });
  assert.equal(r.code, 0, r.out);
  const got = JSON.parse(r.out);
  for (const [iface, keys] of [['PlanResult', got.result], ['Metrics', got.metrics], ['Params', got.params], ['Improvements', got.improvements]]) {
    const d = declared(iface);
    assert.deepEqual(keys.filter((k) => !(k in d)), [], `${iface}: every key the module returns is declared`);
    assert.deepEqual(Object.keys(d).filter((k) => !d[k] && !keys.includes(k)), [], `${iface}: every required key is returned`);
  }
});

test('TypeScript compiles a script that uses the types and refuses one that gets a shape wrong', () => {
  const tsc = `${root}node_modules/.bin/tsc`;
  const flags = ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--skipLibCheck', 'false'];
  writeFileSync(`${dir}/good.mts`, `
    import { World, planners, type PlanResult, type Scenario, type Event } from 'apf-playground';
    import init, { World as WebWorld } from 'apf-playground/web';
    const s: Scenario = { bounds: [0, 0, 10, 10], start: [1, 1], goal: [9, 9], obstacles: [{ center: [5, 5], radius: 1 }, { wall: { from: [2, 8], to: [4, 8], thickness: 0.2 } }] };
    const w = new World(s);
    w.setParams({ ...w.params(), k_rep: 100 });
    const r: PlanResult = w.plan();
    const ratio: number | null = r.metrics.length_ratio;
    const first: [number, number] = r.path[0];
    const subgoals = r.events.filter((e: Event): e is Extract<Event, { kind: 'trap' }> => e.kind === 'trap').map((e) => e.subgoal);
    const names: string[] = planners().map((p) => p.label);
    const sp = w.shortestPath();
    const len: number | undefined = sp?.length;
    export async function web(): Promise<string> { await init(); return new WebWorld(s).plan().outcome; }
    export { ratio, first, subgoals, names, len };
  `);
  let r = run(tsc, [...flags, 'good.mts'], { cwd: dir });
  assert.equal(r.code, 0, `a script that uses the types right compiles:\n${r.out}`);
  writeFileSync(`${dir}/bad.mts`, `
    import { World, type Scenario } from 'apf-playground';
    const s: Scenario = { bounds: [0, 0, 10], start: [1, 1], goal: [9, 9] };
    const r = new World(s).plan();
    const n: number = r.metrics.length_ratio;
    const o: 'done' = r.outcome;
    r.path[0].toUpperCase();
  `);
  r = run(tsc, [...flags, 'bad.mts'], { cwd: dir });
  assert.notEqual(r.code, 0, 'a script with the wrong shapes does not compile');
  for (const needle of ['Source has 3 element(s) but target requires 4', "'number | null' is not assignable to type 'number'",
    "Type 'Outcome' is not assignable", "Property 'toUpperCase' does not exist on type 'Point'"]) {
    assert.ok(r.out.includes(needle), `TypeScript names the mistake (${needle}):\n${r.out}`);
  }
});

test('a page loads the installed package through an import map and plans in Chromium', async () => {
  writeFileSync(`${dir}/index.html`, `<!doctype html><html><head>
    <script type="importmap">{"imports": {"apf-playground": "/node_modules/apf-playground/web/apf.js"}}</script>
    </head><body><script type="module">
      import init, { World } from 'apf-playground';
      await init();
      const r = new World(${JSON.stringify(scene)}).plan();
      window.result = { outcome: r.outcome, points: r.path.length };
    </script></body></html>`);
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };
  const server = createServer((req, res) => {
    const path = decodeURIComponent(req.url.split('?')[0]);
    try {
      const body = readFileSync(`${dir}${path === '/' ? '/index.html' : path}`);
      res.writeHead(200, { 'content-type': types[/\.[a-z]+$/.exec(path)?.[0] ?? '.html'] ?? 'application/octet-stream' });
      res.end(body);
    } catch { res.writeHead(404); res.end(); }
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless', '--no-sandbox', '--disable-gpu'], headless: true });
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    await page.waitForFunction(() => window.result, null, { timeout: 20000 });
    const got = await page.evaluate(() => window.result);
    assert.equal(got.outcome, 'reached');
    assert.ok(got.points > 10);
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    server.close();
  }
});
