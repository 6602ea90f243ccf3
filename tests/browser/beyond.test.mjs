// The planners beyond the paper (ours) in the page: presets, our toggles, the yardstick and the
// honest outcome, with real clicks in headless Chromium.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const state = (page) => settledState(page);

test('Robust and Guided reach S3 with a ratio near 1 and a green outcome', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  for (const name of ['Robust (ours)', 'Guided (ours)']) {
    await page.getByRole('button', { name }).click();
    const s = await state(page);
    assert.equal(s.result.outcome, 'reached', `${name} reaches S3`);
    assert.ok(s.result.metrics.length_ratio < 1.1, `${name}: ratio ${s.result.metrics.length_ratio}`);
    assert.ok(s.result.metrics.min_clearance >= 0.25 - 1e-9, `${name} keeps the 0.25 m margin`);
    const outcome = page.locator('#outcome');
    assert.equal(await outcome.getAttribute('class'), 'outcome good', name);
    assert.equal(await outcome.getAttribute('data-strict'), 'true', name);
    assert.match(await outcome.textContent(), /x the shortest possible length/);
  }
  const yard = await page.evaluate(() => window.playground.yardstick());
  assert.ok(yard > 19 && yard < 20, `S3's exact shortest length is about 19.34 m, got ${yard}`);
  await page.screenshot({ path: `${artifacts}/beyond-s3-guided.png` });
  assert.deepEqual(errors, [], 'no console errors');
  await page.context().close();
});

test('a success that is more than twice the shortest is shown as a success with caveats', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's4_narrow.json');
  await page.getByRole('button', { name: 'Improved', exact: true }).click();
  await settle(page);
  const outcome = page.locator('#outcome');
  assert.equal(await outcome.getAttribute('data-outcome'), 'reached');
  assert.equal(await outcome.getAttribute('class'), 'outcome warn', 'not plain green');
  assert.match(await outcome.textContent(), /success with caveats.*x the shortest possible path/);
  const text = await outcome.textContent();
  assert.equal(text.match(/x the shortest/g).length, 1, `the ratio is said once: ${text}`);
  await page.context().close();
});

test('each of our toggles is a checkbox that changes the plan', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  await page.evaluate(() => window.playground.setPlanner('robust'));
  const robust = await state(page);
  assert.equal(robust.improvements.tangent, true);
  assert.ok(await page.locator('#ours-box').evaluate((d) => d.open), 'our toggles are shown while Robust is on');
  await page.getByLabel('Sliding repulsion').uncheck();
  const without = await state(page);
  assert.equal(without.improvements.sliding, false);
  assert.notDeepEqual(without.result.path, robust.result.path, 'switching sliding off changes the path');
  assert.ok(without.result.metrics.length_ratio > robust.result.metrics.length_ratio,
    `without sliding the path is longer: ${without.result.metrics.length_ratio} vs ${robust.result.metrics.length_ratio}`);
  const err = await page.evaluate(() => { try { window.playground.setPlanner('astar'); return ''; } catch (e) { return e.message; } });
  assert.match(err, /unknown planner preset "astar"/);
  await page.context().close();
});

test('compare lists every planner with its length ratio and draws the yardstick', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's6_symmetric.json');
  await page.getByLabel(/Compare traditional/).check();
  await settle(page);
  const rows = await page.locator('#metrics tbody tr').allTextContents();
  for (const name of ['traditional', 'improved', 'robust', 'guided', 'RRT', 'shortest']) {
    assert.ok(rows.some((r) => r.startsWith(name)), `a metrics row for ${name}: ${rows.join(' | ')}`);
  }
  const head = await page.locator('#metrics thead').textContent();
  assert.match(head, /Ratio/);
  const ratios = await page.locator('#metrics tbody tr td:nth-child(4)').allTextContents();
  const names = await page.locator('#metrics tbody tr td:first-child').allTextContents();
  for (const name of ['robust', 'guided', 'shortest', 'RRT']) {
    const r = Number(ratios[names.indexOf(name)]);
    assert.ok(r >= 0.99 && r < 2, `${name} shows its length ratio, got "${ratios[names.indexOf(name)]}"`);
  }
  const shortestRow = rows.find((r) => r.startsWith('shortest'));
  assert.match(shortestRow, /1\.00/, `the yardstick's own ratio is 1.00: ${shortestRow}`);
  await page.screenshot({ path: `${artifacts}/beyond-compare-s6.png` });
  await page.context().close();
});
