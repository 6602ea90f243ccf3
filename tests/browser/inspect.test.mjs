// Ours: inspect any moment: a click on the path moves the robot there and
// the readout tells the forces, the step and the decision (trap, sub-goal, release) at it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('a click on the path inspects that moment, decision included', async () => {
  for (const touch of [false, true]) {
    const ctx = await session.browser.newContext(touch ? { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true } : { viewport: { width: 1280, height: 800 } });
    const { page, errors } = await session.openPage({ context: ctx });
    await selectScenario(page, 's3_u_trap.json');
    await page.evaluate(() => window.playground.setPlanner('improved'));
    await settle(page);
    const s = await page.evaluate(() => window.playground.getState());
    const trap = s.result.events.find((e) => e.kind === 'trap');
    assert.ok(trap, 'improved APF meets S3\'s trap');
    await page.locator('#scene').scrollIntoViewIfNeeded();
    const tap = async (i) => {
      const at = await page.evaluate((c) => window.playground.worldToClient(c), s.result.path[i]);
      if (touch) await page.touchscreen.tap(at[0], at[1]); else await page.mouse.click(at[0], at[1]);
      await page.waitForFunction(() => !/being computed/.test(document.getElementById('readout').textContent));
      return page.locator('#readout').textContent();
    };
    // Points away from the obstacles, start and goal by more than a pointer's reach (9 CSS px
    // for a mouse, 22 for a finger), so the click lands on the path, not on a handle.
    const [a0, a1] = await page.evaluate(() => [window.playground.worldToClient([0, 0]), window.playground.worldToClient([1, 0])]);
    const reach = ((touch ? 22 : 9) + 6) / Math.hypot(a1[0] - a0[0], a1[1] - a0[1]);
    const clear = (q) => s.scene.obstacles.every((o) => Math.hypot(q[0] - o.center[0], q[1] - o.center[1]) - o.radius > reach)
      && [s.scene.start, s.scene.goal].every((h) => Math.hypot(q[0] - h[0], q[1] - h[1]) > reach);
    const firstClear = (from, to) => { for (let i = from; i < to; i++) if (clear(s.result.path[i])) return i; return -1; };
    // Before the trap: the field leads.
    const early = firstClear(1, trap.step);
    assert.ok(early > 0, 'a point before the trap away from the obstacles');
    let text = await tap(early);
    assert.equal((await page.evaluate(() => window.playground.playback())).index, early, 'the robot went to the clicked point');
    assert.match(text, /decision: follow the field toward the goal/, text);
    assert.match(text, /F +resultant/, 'the forces there');
    assert.match(text, /next step \d/, 'the step there');
    // After the trap, before its release, away from every obstacle: heading for the sub-goal.
    const release = s.result.events.find((e) => e.kind === 'release' && e.step > trap.step);
    const later = firstClear(trap.step + 1, release ? release.step : s.result.path.length);
    assert.ok(later > 0, 'a point of the escape away from the obstacles');
    text = await tap(later);
    assert.equal((await page.evaluate(() => window.playground.playback())).index, later);
    assert.match(text, new RegExp(`decision: trap detected at step ${trap.step}: head for the sub-goal`), text);
    await page.screenshot({ path: `${artifacts}/inspect-s3${touch ? '-phone' : ''}.png` });
    assert.equal(s.scene.obstacles.length, (await page.evaluate(() => window.playground.getState())).scene.obstacles.length, 'a click on the path edits nothing');
    assert.deepEqual(errors, [], 'no page errors');
    await ctx.close();
  }
});
