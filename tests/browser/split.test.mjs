// Ours: the split view: one map per planner of the same scene, one
// playback for all, edits applied to all, and a line of differences under them.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, drag, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('split view: in the map\'s place, every planner on its own map with its field, one playback by step or by time, edits on any map', async () => {
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { page, errors } = await session.openPage({ width, height });
    await page.locator('#lesson-offer-no').click();
    await selectScenario(page, 's3_u_trap.json');
    await page.locator('#scene').scrollIntoViewIfNeeded();
    // The switch on the map itself.
    await page.locator('#view-split').click();
    assert.equal(await page.locator('#split-view').isChecked(), true, 'the Compare panel\'s box follows the switch');
    await settle(page);
    await page.waitForFunction(() => { const s = window.playground.split(); return s && s.maps.every((m) => m.outcome && m.heat); });
    let s = await page.evaluate(() => window.playground.split());
    assert.deepEqual(s.maps.map((m) => m.planner), ['traditional', 'improved', 'robust', 'guided']);
    assert.deepEqual(s.maps.map((m) => m.kind), ['traditional', 'improved', 'bounded', 'bounded'], 'each map shows the field its planner plans on');
    // In the map's place, in view: the four maps fill the map's box.
    const box = await page.evaluate(() => {
      const r = (el) => { const b = el.getBoundingClientRect(); return { x: b.x, y: b.y, w: b.width, h: b.height }; };
      return { wrap: r(document.querySelector('.canvas-wrap')), split: r(document.getElementById('split')),
        maps: [...document.querySelectorAll('#split-maps canvas')].map(r) };
    });
    // The buttons over the map cover none of the split maps.
    const buttons = await page.evaluate(() => [...document.querySelectorAll('.map-zoom button, .map-mode button, .map-mode select')].filter((b) => b.getClientRects().length).map((b) => { const r = b.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; }));
    const overlap = (p, q) => p.x < q.x + q.w && q.x < p.x + p.w && p.y < q.y + q.h && q.y < p.y + p.h;
    for (const m of box.maps) for (const b of buttons) assert.ok(!overlap(m, b), `${width} px: a button over the map (${JSON.stringify(b)}) covers no split map (${JSON.stringify(m)})`);
    assert.ok(Math.abs(box.split.x - box.wrap.x) < 1 && Math.abs(box.split.y - box.wrap.y) < 1 && Math.abs(box.split.w - box.wrap.w) < 1 && Math.abs(box.split.h - box.wrap.h) < 1,
      `the split view takes the map's place: ${JSON.stringify(box.split)} vs ${JSON.stringify(box.wrap)}`);
    for (const m of box.maps) {
      assert.ok(m.y >= -1 && m.y + m.h <= height + 1, `${width} px: every split map in view (${m.y.toFixed(0)}-${(m.y + m.h).toFixed(0)})`);
      assert.ok(m.w * m.h >= 0.2 * box.wrap.w * box.wrap.h, `each map a quarter of the map's box (${m.w.toFixed(0)} x ${m.h.toFixed(0)})`);
    }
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
    // By time: each map at the last point of its run at or before the current run's moment.
    await page.locator('#split-sync').selectOption('time');
    for (let k = 0; k < 8; k++) await page.locator('#step').click();
    s = await page.evaluate(() => window.playground.split());
    assert.equal(s.sync, 'time');
    const now = await page.evaluate(() => { const st = window.playground.getState(); const i = window.playground.playback().index; const p = st.result.path; let d = 0; for (let k = 1; k <= i; k++) d += Math.hypot(p[k][0] - p[k - 1][0], p[k][1] - p[k - 1][1]); return d / (st.params.robot_speed || 1); });
    for (const m of s.maps) assert.ok(m.time <= now + 1e-9 && (m.index === m.steps || m.time > now - 0.5), `${m.planner} at ${m.time.toFixed(3)} s, the moment is ${now.toFixed(3)} s`);
    await page.locator('#split-sync').selectOption('step');
    // An edit on any map reaches every map: drag the goal on the traditional map out of the
    // U's shadow; traditional then reaches it.
    await page.locator('#split').scrollIntoViewIfNeeded();
    const goal = (await page.evaluate(() => window.playground.getState())).scene.goal;
    const to = [goal[0] + 6, goal[1] - 10];
    const a = await page.evaluate((g) => window.playground.worldToClient(g, 'traditional'), goal);
    const b = await page.evaluate((g) => window.playground.worldToClient(g, 'traditional'), to);
    await page.mouse.move(a[0], a[1]);
    await page.mouse.down();
    for (let k = 1; k <= 12; k++) await page.mouse.move(a[0] + (b[0] - a[0]) * k / 12, a[1] + (b[1] - a[1]) * k / 12);
    await page.mouse.up();
    await settle(page);
    const moved = (await page.evaluate(() => window.playground.getState())).scene.goal;
    assert.ok(Math.hypot(moved[0] - to[0], moved[1] - to[1]) < 0.3, `${width} px: the goal went where it was dropped on the split map: ${moved} vs ${to}`);
    await page.waitForFunction(() => window.playground.split().maps.every((m) => m.outcome));
    s = await page.evaluate(() => window.playground.split());
    const version = (await page.evaluate(() => window.playground.pipeline())).resultVersion;
    assert.ok(s.maps.every((m) => m.version === version), 'every map shows the edited scene');
    await page.locator('.canvas-wrap').screenshot({ path: `${artifacts}/split-view-${width}.png` });
    // Back to one map.
    await page.locator('#view-overlay').click();
    assert.equal(await page.evaluate(() => window.playground.split()), null);
    // The map comes back with the next frame (the page paints on requestAnimationFrame).
    await page.locator('#scene').waitFor({ state: 'visible', timeout: 10000 });
    assert.equal(await page.locator('#scene').isVisible(), true);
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
