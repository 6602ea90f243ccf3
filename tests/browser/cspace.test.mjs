// Ours: the configuration-space layer shows each obstacle grown by the
// vehicle's radius and the safety margin our `inflate` keeps: what the planners avoid.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, artifacts, pixelAt } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });


test('the configuration-space layer grows every obstacle by the footprint and the margin', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  await page.evaluate(async () => {
    await window.playground.setParam('robot_radius', 0.4);
    await window.playground.setPlanner('robust');
  });
  await settle(page);
  const s = await page.evaluate(() => window.playground.getState());
  assert.equal(s.improvements.inflate, true, 'robust keeps a safety margin');
  const o = s.scene.obstacles[0];
  // A point just outside the obstacle, inside its footprint-grown disc.
  const w = [o.center[0] + o.radius + 0.2, o.center[1]];
  await page.evaluate(() => { window.scrollTo(0, 0); });
  const before = await pixelAt(page, w);
  await page.locator('#l-cspace').check();
  await settle(page);
  await page.waitForFunction(() => window.playground.key().some((k) => /configuration space/.test(k)));
  const after = await pixelAt(page, w);
  assert.ok(after[0] > after[2] + 30 && JSON.stringify(after) !== JSON.stringify(before),
    `the grown disc is shaded orange there (before ${before}, after ${after})`);
  const entry = (await page.evaluate(() => window.playground.key())).find((k) => /configuration space/.test(k));
  assert.match(entry, /vehicle's radius 0\.40 m/, entry);
  assert.match(entry, /safety margin 0\.\d\d m/, entry);
  await page.locator('#scene').screenshot({ path: `${artifacts}/cspace-s5.png` });
  // The paper's planners keep no margin: the key says only the footprint.
  await page.evaluate(() => window.playground.setPlanner('traditional'));
  await settle(page);
  const plain = (await page.evaluate(() => window.playground.key())).find((k) => /configuration space/.test(k));
  assert.doesNotMatch(plain, /safety margin/, plain);
  assert.deepEqual(errors, [], 'no page errors');
});
