// The page as a class uses it ("show why" and the wording),
// by real input in headless Chromium at 1280 x 800 and on a 390 x 844 touch screen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState, artifacts, noBarn } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

async function sweep(page, kind, fields, densities) {
  await page.getByLabel('Scenes', { exact: true }).selectOption(kind);
  await page.getByLabel('Scenes (per density)').fill(String(fields));
  if (densities) await page.getByLabel(/Densities/).fill(densities);
  await page.getByRole('button', { name: 'Run sweep' }).click();
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
}

test('the sweep table fits its panel: every See it button in reach, by keyboard too, on desktop and phone', async () => {
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { page, errors, context } = await session.openPage({ width, height });
    await page.locator('#lesson-offer-no').click();
    for (const [kind, densities] of [['random', null], ['density', '0.02,0.04']]) {
      await sweep(page, kind, 3, densities);
      const panel = await page.evaluate(() => { const r = document.querySelector('.panel').getBoundingClientRect(); return { left: r.left, right: r.right }; });
      const buttons = page.locator('#sweep-table button.see-it');
      const n = await buttons.count();
      assert.ok(n >= 4, `one See it button per row (${n})`);
      for (let k = 0; k < n; k++) {
        await buttons.nth(k).focus();
        const box = await buttons.nth(k).evaluate((b) => { const r = b.getBoundingClientRect(); return { left: r.left, right: r.right }; });
        assert.ok(box.left >= panel.left - 0.5 && box.right <= Math.min(panel.right, width) + 0.5,
          `${width} px, ${kind}: See it ${k + 1} at ${box.left.toFixed(0)}-${box.right.toFixed(0)} px lies inside the panel ${panel.left.toFixed(0)}-${panel.right.toFixed(0)} px`);
        const shifted = await page.evaluate(() => document.querySelector('.panel').scrollLeft);
        assert.equal(shifted, 0, `${width} px: focusing See it ${k + 1} does not shift the panel`);
      }
      const fit = await page.evaluate(() => { const b = document.querySelector('.table-fit'); return { scroll: b.scrollWidth, client: b.clientWidth }; });
      assert.ok(fit.scroll <= fit.client + 1, `${width} px, ${kind}: the table fits without scrolling (${fit.scroll} px in ${fit.client} px)`);
      const wide = await page.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(wide <= width, `${width} px, ${kind} sweep: the page stays ${width} px wide (scrollWidth ${wide})`);
      // The best value of a column is marked, with its meaning.
      const best = await page.locator('#sweep-table td.best').count();
      assert.ok(best >= 1, `${kind}: the best strict rate of each group is marked (${best} cells)`);
      assert.match(await page.locator('#sweep-table td.best').first().getAttribute('title'), /best in this column/);
    }
    await page.locator('#sweep-table').screenshot({ path: `${artifacts}/sweep-table-${width}.png` });
    assert.deepEqual(errors, [], 'no page errors');
    await context.close();
  }
});

test('the BARN number already shown loads again on Enter; a scene from the menu keeps the vehicle settings', { skip: noBarn }, async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await page.locator('#barn-world').fill('12');
  await page.locator('#barn-world').press('Enter');
  await page.waitForFunction(() => window.playground.getState().scene.name === 'BARN world 12');
  const n = (await settledState(page)).scene.obstacles.length;
  // Edit the world, then type the same number again and press Enter: a fresh copy.
  await page.locator('#scene').focus();
  await page.keyboard.press(']');
  await page.keyboard.press('Delete');
  await page.waitForFunction((k) => window.playground.getState().scene.obstacles.length === k - 1, n);
  await page.locator('#barn-world').fill('12');
  await page.locator('#barn-world').press('Enter');
  await page.waitForFunction((k) => window.playground.getState().scene.obstacles.length === k, n);
  assert.equal((await settledState(page)).scene.name, 'BARN world 12', 'Enter on the number shown reloads its world');
  // From another scene, the same number on Enter loads the world too.
  await selectScenario(page, 's1_open.json');
  await page.locator('#barn-world').press('Enter');
  await page.waitForFunction(() => window.playground.getState().scene.name === 'BARN world 12');
  // Vehicle settings survive a load from the Scene panel; the panel says which were kept.
  await selectScenario(page, 's5_complex.json');
  await page.evaluate(() => { window.playground.setParam('sensor_range', 6); window.playground.setParam('lidar_beams', 90); window.playground.setParam('robot_radius', 0.2); });
  await settle(page);
  await selectScenario(page, 's3_u_trap.json');
  let p = (await settledState(page)).params;
  assert.equal(p.lidar_beams, 90, 'LiDAR beams kept across a scenario load');
  assert.equal(p.sensor_range, 6, 'sensor range kept');
  assert.equal(p.robot_radius, 0.2, 'vehicle radius kept');
  assert.match(await page.locator('#scene-note').textContent(), /Kept your vehicle settings: .*lidar_beams 90/);
  // A world that sets its own vehicle radius keeps it, and says so.
  await page.locator('#barn-world').fill('3');
  await page.locator('#barn-world').press('Enter');
  await page.waitForFunction(() => window.playground.getState().scene.name === 'BARN world 3');
  p = (await settledState(page)).params;
  assert.equal(p.robot_radius, 0.27, 'the BARN world\'s own 0.27 m Jackal');
  assert.equal(p.lidar_beams, 90, 'the LiDAR the user set');
  assert.match(await page.locator('#scene-note').textContent(), /This scene sets its own: robot_radius/);
  assert.deepEqual(errors, [], 'no page errors');
  await page.context().close();
});

test('many influence rings are drawn as one region: no ring lines fog the inside of it', { skip: noBarn }, async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await page.locator('#barn-world').fill('0');
  await page.locator('#barn-world').press('Enter');
  await page.waitForFunction(() => window.playground.getState().scene.name === 'BARN world 0');
  for (const id of ['l-heat', 'l-path', 'l-events', 'l-shortest']) await page.locator(`#${id}`).uncheck();
  await settle(page);
  await page.waitForFunction(() => window.playground.key().some((k) => /within rho0 of some obstacle/.test(k)));
  await page.locator('#scene').screenshot({ path: `${artifacts}/barn-influence-union.png` });
  const inside = await page.evaluate(() => {
    const st = window.playground.getState();
    const rho0 = st.params.rho0;
    const obs = st.scene.obstacles;
    const c = document.getElementById('scene');
    const ctx = c.getContext('2d');
    const rect = c.getBoundingClientRect();
    const dpr = c.width / rect.width;
    const [x0, y0, x1, y1] = st.scene.bounds;
    const ppm = window.playground.worldToClient([x0 + 1, y0])[0] - window.playground.worldToClient([x0, y0])[0];
    const px = 3 / ppm;
    const shades = [];
    for (let k = 0; k < 20000 && shades.length < 400; k++) {
      const q = [x0 + Math.random() * (x1 - x0), y0 + Math.random() * (y1 - y0)];
      // At least 3 px inside the union of the influence discs, 3 px clear of every obstacle.
      let deepest = Infinity; let clear = Infinity;
      for (const o of obs) {
        const d = Math.hypot(q[0] - o.center[0], q[1] - o.center[1]);
        deepest = Math.min(deepest, d - o.radius - rho0);
        clear = Math.min(clear, d - o.radius);
      }
      if (deepest > -px || clear < px) continue;
      if ([st.scene.start, st.scene.goal].some((m) => Math.hypot(q[0] - m[0], q[1] - m[1]) < 1.5)) continue;
      const [cx, cy] = window.playground.worldToClient(q);
      shades.push(ctx.getImageData(Math.round((cx - rect.left) * dpr), Math.round((cy - rect.top) * dpr), 1, 1).data[0]);
    }
    return { n: shades.length, dark: shades.filter((v) => v < 225).length, min: Math.min(...shades), max: Math.max(...shades) };
  });
  assert.ok(inside.n >= 100, `sampled points inside the influence region: ${JSON.stringify(inside)}`);
  assert.ok(inside.dark <= inside.n * 0.01, `no ring line crosses the inside of the influence region (${inside.dark} of ${inside.n} sampled pixels are line-dark; ${JSON.stringify(inside)})`);
  assert.ok(inside.max < 250, `the region is shaded, not blank (${JSON.stringify(inside)})`);
  assert.deepEqual(errors, [], 'no page errors');
  await page.context().close();
});

test('a lesson\'s sweep runs in place; a scene opened from it is named, and the lesson waits for the way back', async () => {
  const { page, errors } = await session.openPage({ url: `${session.base}#lesson=u-trap&step=2` });
  await page.waitForFunction(() => window.playground.lesson()?.index === 1);
  await settle(page);
  const before = await page.evaluate(() => ({ y: window.scrollY, lesson: document.getElementById('lesson').getBoundingClientRect().top }));
  await page.locator('#lesson-sweep').click();
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
  const after = await page.evaluate(() => ({ y: window.scrollY, lesson: document.getElementById('lesson').getBoundingClientRect().top }));
  // The window may move just enough to show the chart's foot when the lesson box leaves the
  // panel too little room (wide fonts), never a jump, and the lesson box's head stays on screen.
  assert.ok(after.y - before.y >= 0 && after.y - before.y <= 120, `the window does not jump (scrollY ${before.y} -> ${after.y})`);
  assert.ok(after.lesson >= 0 && before.lesson - after.lesson === after.y - before.y, `the lesson box stays on screen and moves only with the window (${before.lesson} -> ${after.lesson})`);
  const chart = await page.locator('#sweep-chart').boundingBox();
  assert.ok(chart.y >= 0 && chart.y + chart.height <= 800, `the sweep's chart is in view (${chart.y.toFixed(0)}-${(chart.y + chart.height).toFixed(0)} px)`);
  // A See it button opens one of the sweep's scenes: the lesson names it and waits.
  await page.locator('#sweep-table button.see-it').first().scrollIntoViewIfNeeded();
  const atClick = await page.evaluate(() => window.scrollY);
  await page.locator('#sweep-table button.see-it').first().click();
  await page.waitForFunction(() => window.playground.lesson()?.detour);
  await settle(page);
  const name = (await settledState(page)).scene.name;
  assert.match(name, /^Robustness sweep: random field \d+/);
  assert.equal(await page.locator('#lesson-detour').isVisible(), true, 'the lesson says what the map shows');
  assert.ok((await page.locator('#lesson-detour-text').textContent()).includes(name), 'naming the scene on the map');
  assert.match(await page.locator('#lesson-status').textContent(), /^Paused: the map shows Robustness sweep/);
  assert.equal(await page.locator('#lesson-next').isDisabled(), true, 'Next waits for the lesson\'s own scene');
  assert.match(await page.locator('#scenario option:checked').textContent(), /^Custom scene: Robustness sweep: random field/, 'the Scenario menu names the scene');
  const map = await page.locator('#scene').boundingBox();
  assert.ok(map.y >= -1 && map.y + map.height <= 801, `the opened scene's map is in view (${map.y.toFixed(0)}-${(map.y + map.height).toFixed(0)} px)`);
  assert.ok(Math.abs((await page.evaluate(() => window.scrollY)) - atClick) <= map.height, 'the page moved at most to bring the map in');
  await page.locator('#lesson-detour-back').click();
  await page.waitForFunction(() => window.playground.lesson() && !window.playground.lesson().detour);
  await settle(page);
  assert.match((await settledState(page)).scene.name, /U-shaped trap/, 'back on the lesson\'s own scene');
  assert.equal(await page.locator('#lesson-detour').isVisible(), false);
  assert.deepEqual(errors, [], 'no page errors');
  await page.context().close();
});

test('on a phone the lesson is one screen: map, question, outcome and Next in view together; Show me keeps Next', async () => {
  const ctx = await session.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await session.openPage({ context: ctx, url: `${session.base}#lesson=u-trap` });
  await page.waitForFunction(() => window.playground.lesson()?.index === 0);
  const lessons = await page.evaluate(() => window.playground.lessons());
  const inView = (r) => r && r.height > 0 && r.top >= -1 && r.bottom <= 845;
  const rects = () => page.evaluate(() => Object.fromEntries(['lesson', 'lesson-question', 'lesson-next', 'scene', 'outcome'].map((id) => {
    const r = document.getElementById(id).getBoundingClientRect();
    return [id, { top: r.top, bottom: r.bottom, height: r.height }];
  })));
  let checked = 0;
  for (const l of lessons) {
    for (let k = 0; k < l.steps.length; k++) {
      if (!l.steps[k].predict) continue;
      await page.evaluate(([name, i]) => { location.hash = `#lesson=${name}&step=${i + 1}`; }, [l.name, k]);
      await page.waitForFunction(([name, i]) => { const a = window.playground.lesson(); return a && a.name === name && a.index === i; }, [l.name, k]);
      await settle(page);
      const r = await rects();
      const where = `${l.name} step ${k + 1}`;
      for (const id of ['lesson-question', 'lesson-next', 'scene', 'outcome']) {
        assert.ok(inView(r[id]), `${where}: #${id} in view (${r[id].top.toFixed(0)}-${r[id].bottom.toFixed(0)} px of 844)`);
      }
      assert.ok(r.scene.bottom <= r.lesson.top + 1 && r.outcome.bottom <= r.lesson.top + 1,
        `${where}: the map and the outcome are above the lesson sheet (map ends ${r.scene.bottom.toFixed(0)}, outcome ${r.outcome.bottom.toFixed(0)}, sheet starts ${r.lesson.top.toFixed(0)})`);
      checked += 1;
    }
  }
  assert.ok(checked >= 6, `every prediction step checked (${checked})`);
  // Show me brings the control a step asks for into view, above the sheet, with Next still on screen.
  await page.evaluate(() => { location.hash = '#lesson=u-trap&step=3'; });
  await page.waitForFunction(() => window.playground.lesson()?.index === 2);
  await settle(page);
  assert.equal(await page.locator('#lesson-show').isVisible(), true, 'U-trap step 3 asks for a control');
  {
    await page.locator('#lesson-show').tap();
    await page.waitForTimeout(300);
    const target = await page.evaluate(() => { const el = document.querySelector('.lesson-target'); const r = el.getBoundingClientRect(); return { top: r.top, bottom: r.bottom, height: r.height }; });
    const r = await rects();
    assert.ok(inView(target) && target.bottom <= r.lesson.top + 1, `Show me: the control is in view above the sheet (${target.top.toFixed(0)}-${target.bottom.toFixed(0)}, sheet at ${r.lesson.top.toFixed(0)})`);
    assert.ok(inView(r['lesson-next']), 'and Next is still on screen');
  }
  // Fold leaves only the sheet's last line and buttons.
  const open = (await rects()).lesson.height;
  await page.locator('#lesson-fold').tap();
  const folded = (await rects()).lesson.height;
  assert.ok(folded < open * 0.7, `Fold makes the sheet smaller (${open.toFixed(0)} -> ${folded.toFixed(0)} px)`);
  assert.ok(inView((await rects())['lesson-next']), 'Next stays in the folded sheet');
  await page.screenshot({ path: `${artifacts}/phone-lesson-sheet.png` });
  assert.deepEqual(errors, [], 'no page errors');
  await ctx.close();
});

test('show why: the lesson and its handout quote the planner\'s decisions; the metrics table marks the best', async () => {
  const { page, errors } = await session.openPage({ url: `${session.base}#lesson=u-trap` });
  await page.waitForFunction(() => window.playground.lesson()?.index === 0);
  await settle(page);
  assert.equal(await page.locator('#lesson-why').isVisible(), false, 'nothing is quoted before the prediction');
  await page.locator('#lesson-predict-place').click();
  await page.waitForFunction(() => !document.getElementById('lesson-why').hidden);
  const why = await page.locator('#lesson-why').textContent();
  const st = await settledState(page);
  const first = st.result.events.find((e) => ['trap', 'release', 'follow_start', 'follow_end', 'replan'].includes(e.kind));
  assert.match(why, /^In the planner's words \(the readout's decision line\): “/, why);
  if (first) assert.ok(why.includes(`at step ${first.step}`), `the first decision (step ${first.step}) is quoted: ${why}`);
  // The handout's answer captions quote them too.
  await page.evaluate(() => { window.print = () => { window.__handout = document.getElementById('handout').textContent; }; });
  await page.locator('#lesson-print').click();
  await page.waitForFunction(() => typeof window.__handout === 'string', null, { timeout: 60000 });
  assert.match(await page.evaluate(() => window.__handout), /In the planner's words/, 'the handout explains with the planner\'s decisions');
  // The best of each column is bold in the metrics table (Compare on).
  await page.locator('#lesson-exit').click();
  await page.locator('#compare').check();
  await settle(page);
  await page.waitForFunction(() => document.querySelectorAll('#metrics td.best').length > 0);
  const best = await page.evaluate(() => [...document.querySelectorAll('#metrics td.best')].map((td) => [td.dataset.col, td.closest('tr').dataset.planner, Number(td.textContent)]));
  const rows = await page.evaluate(() => [...document.querySelectorAll('#metrics tbody tr[data-reached="true"]')].filter((tr) => tr.dataset.planner !== 'shortest')
    .map((tr) => Object.fromEntries([...tr.children].map((td) => [td.dataset.col, Number(td.textContent)]))));
  for (const [col, , v] of best) {
    const vals = rows.map((r) => r[col]).filter(Number.isFinite);
    const want = col === 'safe' ? Math.max(...vals) : Math.min(...vals);
    assert.equal(v, want, `the bold ${col} is the best of the column (${vals})`);
  }
  assert.ok(best.some(([col]) => col === 'length'), 'the shortest length is marked');
  assert.deepEqual(errors, [], 'no page errors');
  await page.context().close();
});

test('the words are right: a typo is not read as 0, the preset note follows the boxes, RRT says it keeps no clearance, the lessons name what is on screen', async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  const before = (await settledState(page)).params.k_rep;
  await page.locator('#p-k_rep').click();
  await page.locator('#p-k_rep').press('Control+A');
  await page.keyboard.type('abc');
  await page.keyboard.press('Tab');
  await page.waitForFunction(() => !document.getElementById('message').hidden);
  const msg = await page.locator('#message').textContent();
  assert.match(msg, /Parameter k_rep: .*(not a number|empty)/, `a typo is named as such: ${msg}`);
  assert.doesNotMatch(msg, /k_rep = 0/, 'never "k_rep = 0"');
  assert.equal((await settledState(page)).params.k_rep, before, 'the kept value stays');
  // The preset note follows a ticked or unticked ingredient.
  await page.locator('#preset-improved').click();
  assert.match(await page.locator('#preset-note').textContent(), /^Improved: /);
  await page.locator('#t-adaptive').uncheck();
  assert.match(await page.locator('#preset-note').textContent(), /^Adaptive step size \(Eq\. 11\) off: a mix of your own/, await page.locator('#preset-note').textContent());
  await page.locator('#t-adaptive').check();
  assert.match(await page.locator('#preset-note').textContent(), /on: that is the Improved preset/);
  // RRT's row says it keeps no clearance when it passes close.
  await page.locator('#compare').check();
  await settle(page);
  await page.waitForFunction(() => document.querySelector('#metrics tr[data-planner="rrt"]'));
  const rrt = await page.evaluate(() => { const tr = document.querySelector('#metrics tr[data-planner="rrt"]'); return { out: tr.children[1].textContent, title: tr.children[1].title, safe: Number(tr.querySelector('[data-col="safe"]').textContent) }; });
  if (rrt.safe < 0.1) assert.match(rrt.title, /RRT keeps no clearance: its path passes \d\.\d\d m from an obstacle/, JSON.stringify(rrt));
  // The shortest-path layer and the key say dots, as drawn.
  assert.match(await page.locator('label:has(#l-shortest)').textContent(), /black dots/);
  // Lessons name the toggles as the page labels them, and lesson 6 shows short steps.
  const labels = await page.evaluate(() => [...document.querySelectorAll('label.check')].map((l) => l.textContent.trim()));
  const lessons = await page.evaluate(() => window.playground.lessons());
  for (const l of lessons) {
    for (const [k, s] of l.steps.entries()) {
      for (const m of (s.task ?? '').matchAll(/switch on "([^"]+)"/gi)) {
        assert.ok(labels.some((t) => t.includes(m[1])), `${l.name} step ${k + 1} names "${m[1]}", a toggle on the page`);
      }
    }
  }
  await page.evaluate(() => { location.hash = '#lesson=adaptive&step=3'; });
  await page.waitForFunction(() => window.playground.lesson()?.name === 'adaptive' && window.playground.lesson().index === 2);
  const st = await settledState(page);
  const shortest = Math.min(...st.result.steps);
  assert.ok(shortest < 0.35 && Math.max(...st.result.steps) > 0.45, `lesson 6's last step shows short and long steps (${shortest.toFixed(3)} to ${Math.max(...st.result.steps).toFixed(3)} m)`);
  assert.deepEqual(errors, [], 'no page errors');
  await page.context().close();
});
