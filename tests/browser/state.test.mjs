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
