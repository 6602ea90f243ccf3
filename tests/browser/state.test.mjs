// The page's state is always true: a refused plan says so and why,
// instead of "Planning…", and a tap on an obstacle selects that obstacle, not a neighbour.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });

// A scene past the exact shortest path's limit (3000 obstacles): guided, which steers by that
// path, is refused there with the reason; the other planners run.
function crowded() {
  const obstacles = [];
  for (let i = 0; i < 55; i++) for (let j = 0; j < 55; j++) obstacles.push({ center: [5 + 0.18 * i, 5 + 0.18 * j], radius: 0.02 });
  return { name: 'past the shortest path limit', bounds: [0, 0, 20, 20], start: [1, 1], goal: [19, 2], obstacles };
}
after(async () => { await session?.close(); });

test('a refused plan says so and why, with nothing pending and no Cancel', async () => {
  const { page } = await session.openPage();
  await page.evaluate((scene) => window.playground.loadScenario(scene), crowded());
  await settle(page);
  await page.evaluate(() => window.playground.setPlanner('guided'));
  await settle(page);
  const outcome = page.locator('#outcome');
  assert.equal(await outcome.getAttribute('data-outcome'), 'refused');
  const text = await outcome.textContent();
  assert.match(text, /^Outcome \(guided\): not planned: /, text);
  assert.match(text, /at most 3000 obstacles/, `the reason is given: ${text}`);
  assert.doesNotMatch(text, /Planning…/, text);
  assert.equal(await page.locator('#cancel').isHidden(), true, 'no Cancel: nothing runs');
  assert.equal(await page.evaluate(() => document.body.dataset.pending), 'false');
  await page.screenshot({ path: `${artifacts}/refused-guided.png` });
  // A planner that can run replaces the refusal with its own outcome.
  await page.evaluate(() => window.playground.setPlanner('traditional'));
  await settle(page);
  assert.notEqual(await outcome.getAttribute('data-outcome'), 'refused');
  assert.match(await outcome.textContent(), /Outcome \(traditional\)/);
});

test('a tap on an obstacle centre selects that obstacle, never a neighbour', async () => {
  for (const touch of [false, true]) {
    const ctx = await session.browser.newContext({ viewport: touch ? { width: 390, height: 844 } : { width: 1280, height: 800 }, hasTouch: touch, isMobile: touch });
    const { page } = await session.openPage({ context: ctx });
    await selectScenario(page, 's3_u_trap.json');
    const obstacles = (await page.evaluate(() => window.playground.getState())).scene.obstacles;
    await page.locator('#scene').scrollIntoViewIfNeeded();
    for (let i = 0; i < obstacles.length; i++) {
      const at = await page.evaluate((c) => window.playground.worldToClient(c), obstacles[i].center);
      if (touch) await page.touchscreen.tap(at[0], at[1]); else await page.mouse.click(at[0], at[1]);
      const sel = await page.locator('#selection').textContent();
      assert.match(sel, new RegExp(`^obstacle ${i + 1} at`), `${touch ? 'tap' : 'click'} on obstacle ${i + 1}'s centre selected: ${sel}`);
    }
    await ctx.close();
  }
});

test('the Scenario menu names what is loaded, and an edit survives an immediate reload', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's2_gnron.json');
  // An import: the menu says "Custom scene", not the scenario loaded before.
  const scene = { name: 'imported here', bounds: [0, 0, 10, 10], start: [1, 1], goal: [9, 9], obstacles: [{ center: [5, 5], radius: 1 }] };
  await page.setInputFiles('#import', { name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
  await page.waitForFunction(() => window.playground.getState().scene.name === 'imported here');
  assert.equal(await page.locator('#scenario').inputValue(), 'custom');
  assert.match(await page.locator('#scenario option:checked').textContent(), /Custom scene/);
  // An edit, then a reload at once (well inside the 200 ms save delay): the edit is kept.
  await page.evaluate(() => window.playground.setParam('k_rep', 123));
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached' });
  const s = await page.evaluate(() => window.playground.getState());
  assert.equal(s.params.k_rep, 123, 'the last edit survived the reload');
  assert.equal(s.scene.name, 'imported here');
  assert.equal(await page.locator('#scenario').inputValue(), 'custom');
});

test('compare shows a row for every planner, with the reason when one cannot run', async () => {
  const { page } = await session.openPage();
  await page.evaluate((scene) => window.playground.loadScenario(scene), crowded());
  await settle(page);
  await page.getByLabel(/Compare traditional/).check();
  await settle(page);
  await page.waitForFunction(() => document.querySelectorAll('#metrics tbody tr').length >= 5);
  const rows = await page.evaluate(() => [...document.querySelectorAll('#metrics tbody tr')].map((tr) => [...tr.cells].map((c) => c.textContent)));
  const byName = Object.fromEntries(rows.map((r) => [r[0], r.slice(1).join(' ')]));
  for (const name of ['traditional', 'improved', 'robust', 'guided']) assert.ok(name in byName, `a row for ${name}: ${JSON.stringify(rows)}`);
  assert.match(byName.guided, /^not run: .*at most 3000 obstacles/, `guided says why it did not run: ${byName.guided}`);
  for (const name of ['traditional', 'robust']) assert.match(byName[name], /reached|budget|stalled|collision/, `${name} has its metrics: ${byName[name]}`);
  await page.locator('#metrics').screenshot({ path: `${artifacts}/compare-reasons.png` });
  await page.context().close();
});

test('while the page loads its controls are inert and dimmed, and come alive with the first scene', async () => {
  // Hold the first scene's file back, so the page sits between building its controls and
  // opening a scene: a click or a slider moved then used to meet no scene (a TypeError from
  // the parameter boxes) or be overwritten by the start settings, lost without a word.
  const context = await session.browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  let release;
  const held = new Promise((r) => { release = r; });
  await page.route(/scenarios\/s\d[^/]*\.json$/, async (route) => { await held; await route.continue(); });
  await page.goto(session.base, { waitUntil: 'domcontentloaded' });
  await page.waitForSelector('#p-k_att-range', { state: 'attached', timeout: 20000 });
  const inert = await page.evaluate(() => ['aside.panel', '.toolbar', '.canvas-wrap', '.playback'].map((s) => [s, document.querySelector(s).inert]));
  for (const [sel, on] of inert) assert.equal(on, true, `${sel} is inert while no scene is open`);
  const centre = (id) => page.evaluate((id) => { const r = document.getElementById(id).getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2, r.width]; }, id);
  for (const id of ['preset-guided', 'tool-add']) { const [x, y] = await centre(id); await page.mouse.click(x, y); }
  const [x, y, w] = await centre('p-k_att-range');
  await page.mouse.move(x, y); await page.mouse.down(); await page.mouse.move(x + w / 3, y, { steps: 4 }); await page.mouse.up();
  release();
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 30000 });
  assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll('[inert], [data-loading]')].map((e) => e.className)), [], 'nothing is inert once the scene is on screen');
  assert.deepEqual(errors, [], 'no page errors from the clicks made while loading');
  const state = await page.evaluate(() => window.playground.getState());
  assert.equal(state.params.k_att, 5, 'the slider moved while loading changed nothing (Table 1 k_att = 5)');
  assert.equal(Object.values(state.improvements).some(Boolean), false, 'the preset clicked while loading changed nothing');
  // Now the same click is taken.
  const [gx, gy] = await centre('preset-guided');
  await page.mouse.click(gx, gy);
  await settle(page);
  assert.equal((await page.evaluate(() => window.playground.getState())).improvements.waypoints, true, 'a click on Guided after loading switches to guided');
  await context.close();
});
