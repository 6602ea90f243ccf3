// Ours: a world of the BARN benchmark loads in the page and plans as the CLI does.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, settledState, artifacts, apf, barnDir, noBarn } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('a BARN world loads from the scenario menu and plans as the CLI does', { skip: noBarn }, async () => {
  const { page, errors } = await session.openPage();
  await page.fill('#barn-world', '42');
  await page.selectOption('#scenario', 'barn');
  await page.waitForFunction(() => window.playground.getState().scene.name === 'BARN world 42');
  await page.evaluate(() => window.playground.setPlanner('guided'));
  const s = await settledState(page);
  const cli = JSON.parse(apf(['plan', `${barnDir}/world_42.json`, '--planner', 'guided', '--format', 'json']));
  assert.equal(s.result.outcome, cli.outcome, 'the same outcome as apf plan');
  assert.equal(s.result.metrics.strict_success, true, 'guided reaches BARN world 42 strictly');
  assert.equal(s.result.path.length, cli.path.length, 'the same path as the CLI');
  const text = await page.locator('#outcome').textContent();
  assert.match(text, /success/, text);
  // The yardstick is live at BARN's size (the lazy search): the same exact length as
  // the CLI's, and the plan's ratio against it.
  assert.ok(s.scene.obstacles.length > 50, `BARN world 42 has ${s.scene.obstacles.length} cylinders`);
  const yard = await page.evaluate(() => window.playground.yardstick());
  const short = JSON.parse(apf(['plan', `${barnDir}/world_42.json`, '--planner', 'shortest', '--format', 'json']));
  assert.ok(yard !== null && Math.abs(yard - short.metrics.shortest_length) < 1e-9, `the live yardstick ${yard} is the CLI's shortest length ${short.metrics.shortest_length}`);
  assert.ok(s.result.metrics.length_ratio >= 1, `the plan carries its length ratio: ${s.result.metrics.length_ratio}`);
  await page.screenshot({ path: `${artifacts}/barn-world-42.png` });
  // Another number reloads the menu's world.
  await page.fill('#barn-world', '7');
  await page.locator('#barn-world').dispatchEvent('change');
  await page.waitForFunction(() => window.playground.getState().scene.name === 'BARN world 7');
  // A number out of range says so and keeps the world.
  await page.fill('#barn-world', '300');
  await page.locator('#barn-world').dispatchEvent('change');
  await page.waitForFunction(() => !document.getElementById('message').hidden);
  assert.match(await page.locator('#message').textContent(), /0 to 299/);
  assert.equal((await settledState(page)).scene.name, 'BARN world 7');
  assert.deepEqual(errors, [], 'no page errors');
});
