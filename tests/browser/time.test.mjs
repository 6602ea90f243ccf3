// Ours: time for moving worlds: the Moment slider shows the discs, the field
// and the vehicle at any moment; RRT's tree can be played growing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('the Moment slider moves a moving scene to any time', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's8_oncoming.json');
  await page.evaluate(() => window.playground.setPlanner('robust'));
  await settle(page);
  const s = await page.evaluate(() => window.playground.getState());
  const n = s.result.path.length;
  assert.ok(s.result.times && s.result.times.length === n, 'a moving scene carries times');
  assert.equal(await page.locator('#scrub').getAttribute('max'), String(n - 1));
  const k = Math.floor(n / 2);
  await page.locator('#scrub').fill(String(k));
  await page.waitForFunction((k) => window.playground.playback().index === k, k);
  const label = await page.locator('#scrub-value').textContent();
  assert.match(label, new RegExp(`^t ${s.result.times[k].toFixed(2)} s \\(${k}/${n - 1}\\)$`), label);
  assert.equal(await page.locator('#scrub').getAttribute('aria-valuetext'), `t = ${s.result.times[k].toFixed(2)} s, step ${k} of ${n - 1}`);
  const drawn = await page.evaluate(() => window.playground.drawnObstacles());
  assert.ok(Math.abs(drawn.t - s.result.times[k]) < 1e-9, `the discs are drawn at the moment (t = ${drawn.t})`);
  const moved = drawn.obstacles.some((o, i) => Math.hypot(o.center[0] - s.scene.obstacles[i].center[0], o.center[1] - s.scene.obstacles[i].center[1]) > 0.1);
  assert.ok(moved, 'a moving disc is elsewhere at that moment');
  // Playing moves the slider along.
  await page.locator('#play').click();
  await page.waitForFunction((k) => window.playground.playback().index > k + 3, k);
  await page.locator('#play').click();
  const idx = (await page.evaluate(() => window.playground.playback())).index;
  assert.equal(await page.locator('#scrub').inputValue(), String(idx), 'the slider follows playback');
  assert.deepEqual(errors, [], 'no page errors');
});

test('RRT\'s tree can be played growing', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  await page.locator('#l-rrt').check();
  await settle(page);
  await page.waitForFunction(() => window.playground.rrtGrowth() !== null);
  const all = await page.evaluate(() => window.playground.rrtGrowth());
  assert.ok(all.total > 10 && all.shown === all.total, `the whole tree first (${JSON.stringify(all)})`);
  await page.locator('#rrt-grow').fill('250');
  await page.waitForFunction(() => { const g = window.playground.rrtGrowth(); return g && g.shown < g.total; });
  const part = await page.evaluate(() => window.playground.rrtGrowth());
  assert.equal(part.shown, Math.floor(all.total * 0.25), `a quarter of the tree (${JSON.stringify(part)})`);
  assert.equal(await page.locator('#rrt-grow-value').textContent(), '25 %');
  await page.locator('#scene').screenshot({ path: `${artifacts}/rrt-growing.png` });
  await page.locator('#rrt-play').click();
  await page.waitForFunction(() => { const g = window.playground.rrtGrowth(); return g && g.shown === g.total; }, null, { timeout: 10000 });
  assert.equal(await page.locator('#rrt-grow-value').textContent(), 'all');
  assert.deepEqual(errors, [], 'no page errors');
});
