// Ours (issue 20, part 1): the split view: one map per planner of the same scene, one
// playback for all, edits applied to all, and a line of differences under them.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, drag, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('split view: every planner on its own map, one playback, one edit for all', async () => {
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { page, errors } = await session.openPage({ width, height });
    await selectScenario(page, 's3_u_trap.json');
    await page.locator('#split-view').check();
    await settle(page);
    await page.waitForFunction(() => { const s = window.playground.split(); return s && s.maps.every((m) => m.outcome); });
    let s = await page.evaluate(() => window.playground.split());
    assert.deepEqual(s.maps.map((m) => m.planner), ['traditional', 'improved', 'robust', 'guided']);
    const trad = s.maps.find((m) => m.planner === 'traditional');
    const imp = s.maps.find((m) => m.planner === 'improved');
    assert.notEqual(trad.outcome, 'reached', 'traditional is trapped in the U');
    assert.equal(imp.outcome, 'reached');
    assert.ok(imp.traps >= 1, 'improved meets the trap and escapes');
    assert.match(s.diff, /^traditional .*; improved reached, \d+\.\d\dx the shortest, \d+ steps, \d+ traps?; robust reached/, s.diff);
    assert.equal(await page.locator('#split-maps canvas').count(), 4);
    // One playback for all: each map shows the same step (or its own last).
    for (let k = 0; k < 12; k++) await page.locator('#step').click();
    s = await page.evaluate(() => window.playground.split());
    for (const m of s.maps) assert.equal(m.index, Math.min(12, m.steps), `${m.planner} shows step ${Math.min(12, m.steps)}`);
    // An edit reaches every map: move the goal out of the U's shadow; traditional then reaches it.
    const goal = (await page.evaluate(() => window.playground.getState())).scene.goal;
    await page.locator('#scene').scrollIntoViewIfNeeded();
    await drag(page, goal, [goal[0] + 6, goal[1] - 10]);
    await settle(page);
    await page.waitForFunction(() => window.playground.split().maps.every((m) => m.outcome));
    s = await page.evaluate(() => window.playground.split());
    const version = (await page.evaluate(() => window.playground.pipeline())).resultVersion;
    assert.ok(s.maps.every((m) => m.version === version), 'every map shows the edited scene');
    await page.locator('#split').screenshot({ path: `${artifacts}/split-view-${width}.png` });
    assert.deepEqual(errors, [], 'no page errors');
    await page.context().close();
  }
});

test('on a phone: a tapped prediction, the configuration space, the Moment slider and the handout button', async () => {
  const ctx = await session.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await session.openPage({ context: ctx, url: `${session.base}#lesson=u-trap` });
  await page.waitForFunction(() => window.playground.lesson()?.index === 0);
  await settle(page);
  assert.equal(await page.locator('#outcome').getAttribute('data-outcome'), 'hidden', 'the run waits for the prediction');
  const r = (await page.evaluate(() => window.playground.getState())).result;
  const trap = r.events.find((e) => e.kind === 'trap').point;
  await page.locator('#scene').scrollIntoViewIfNeeded();
  const at = await page.evaluate((c) => window.playground.worldToClient(c), trap);
  await page.touchscreen.tap(at[0], at[1]);
  await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'true');
  assert.match(await page.locator('#lesson-verdict').textContent(), /well predicted/);
  assert.equal(await page.locator('#lesson-print').isVisible(), true, 'the handout button is reachable');
  await page.locator('#lesson-exit').click();
  await page.locator('#l-cspace').check();
  await page.waitForFunction(() => window.playground.key().some((k) => /configuration space/.test(k)));
  const n = (await page.evaluate(() => window.playground.getState())).result.path.length;
  await page.locator('#scrub').fill(String(Math.floor(n / 2)));
  await page.waitForFunction((k) => window.playground.playback().index === k, Math.floor(n / 2));
  await page.screenshot({ path: `${artifacts}/phone-teaching.png` });
  assert.deepEqual(errors, [], 'no page errors');
  await ctx.close();
});
