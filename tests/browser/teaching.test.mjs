// The teaching page: lessons followed by their own instructions, the key (legend)
// on the page and in the exported PNG, forces and charts in playback, undo/redo, nothing lost
// through share links, layouts at 1280 x 800 and on a phone, human messages. Real input events.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import { startSession, selectScenario, settle, settledState, artifacts, drag } from './harness.mjs';

let session;
before(async () => { session = await startSession(); mkdirSync(`${artifacts}/lessons`, { recursive: true }); });
after(async () => { await session?.close(); });

const state = (page) => settledState(page);
const lessonNow = (page) => page.evaluate(() => window.playground.lesson());

// Do what a lesson step's `do` asks, with the page's own controls and real input.
async function follow(page, d) {
  if (d.kind === 'toggle') {
    if (d.toggle && !(await page.locator(`#t-${d.toggle}`).isVisible())) await page.locator('#ours-box summary').click();
    const box = page.locator(`#t-${d.toggle}`);
    if (d.on) await box.check(); else await box.uncheck();
  } else if (d.kind === 'preset') {
    await page.locator(`#preset-${d.preset}`).click();
  } else if (d.kind === 'param') {
    await page.locator(`#p-${d.param}`).fill(String(d.value));
    await page.locator(`#p-${d.param}`).press('Enter');
  } else if (d.kind === 'play') {
    await page.getByRole('button', { name: 'Play' }).click();
  } else if (d.kind === 'drag') {
    const s = await state(page);
    const from = d.target === 'obstacle' ? s.scene.obstacles[d.index].center : s.scene[d.target];
    await drag(page, from, d.to, 16);
  } else {
    throw new Error(`unknown lesson action ${JSON.stringify(d)}`);
  }
}

test('every lesson runs to its end by following its own instructions', async () => {
  const { page, errors } = await session.openPage();
  const lessons = await page.evaluate(() => window.playground.lessons());
  assert.ok(lessons.length >= 7, `seven lessons or more, got ${lessons.map((l) => l.name)}`);
  for (const lesson of lessons) {
    await page.goto('about:blank'); // a real navigation, not a same-document hash change
    await page.goto(`${session.base}#lesson=${lesson.name}`);
    await page.waitForSelector('body[data-ready="true"]', { state: 'attached' });
    for (let i = 0; i < lesson.steps.length; i++) {
      const step = lesson.steps[i];
      await page.waitForFunction((k) => window.playground.lesson()?.index === k, i);
      await settle(page);
      assert.equal(await page.locator('#lesson-progress').textContent(), `Step ${i + 1} of ${lesson.steps.length}`);
      if (step.predict) {
        // Predict, then reveal: the run is hidden until the learner predicts.
        assert.equal(await page.locator('#outcome').getAttribute('data-outcome'), 'hidden', `${lesson.name} step ${i + 1}: the outcome waits for the prediction`);
        assert.equal(await page.evaluate(() => document.body.dataset.pathShown), 'false', `${lesson.name} step ${i + 1}: no path before the prediction`);
        assert.equal((await lessonNow(page)).done, false, `${lesson.name} step ${i + 1}: not done before the prediction`);
        const p = step.predict;
        if (p.kind === 'choice') {
          await page.locator('#lesson-options .predict-option').nth(p.answer).click();
        } else {
          const r = (await state(page)).result;
          const at = p.answer === 'trap' ? r.events.find((e) => e.kind === 'trap').point : r.path[r.path.length - 1];
          await page.locator('#scene').scrollIntoViewIfNeeded();
          const xy = await page.evaluate((c) => window.playground.worldToClient(c), at);
          await page.mouse.click(xy[0] + 5, xy[1]);
        }
        await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'true');
        const verdict = await page.locator('#lesson-verdict').textContent();
        assert.match(verdict, /^(Right: |Your mark is .*well predicted)/, `${lesson.name} step ${i + 1}: ${verdict}`);
        await page.waitForFunction(() => document.body.dataset.pathShown === 'true');
        assert.notEqual(await page.locator('#outcome').getAttribute('data-outcome'), 'hidden', 'revealed');
      }
      if (step.do) {
        assert.equal((await lessonNow(page)).done, false, `${lesson.name} step ${i + 1}: not done before the action`);
        await follow(page, step.do);
      }
      await page.waitForFunction(() => document.getElementById('lesson-status').dataset.done === 'true', null, { timeout: 15000 })
        .catch(async () => { throw new Error(`${lesson.name} step ${i + 1} did not complete: ${await page.locator('#lesson-status').textContent()}`); });
      await page.screenshot({ path: `${artifacts}/lessons/${lesson.name}-step${i + 1}.png` });
      await page.locator('#lesson-next').click();
    }
    // Next on the last step opens the next lesson (or, after the last one, closes lesson mode).
    await page.waitForFunction((n) => window.playground.lesson()?.name !== n, lesson.name)
      .catch(() => { throw new Error(`${lesson.name}: Next on the last step should leave the lesson`); });
  }
  assert.deepEqual(errors, [], 'no console errors');
  await page.context().close();
});

test('the first visit offers the first lesson; Back and a bad lesson link behave', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-yes').click();
  await page.waitForFunction(() => window.playground.lesson()?.index === 0);
  const first = await lessonNow(page);
  assert.equal(first.name, 'gnron');
  assert.equal(await page.locator('#lesson-back').isDisabled(), true);
  // Step 1 asks for a prediction first: Next waits for it.
  assert.equal(await page.locator('#lesson-next').isDisabled(), true, 'Next waits for the prediction');
  await page.locator('#lesson-options .predict-option').nth(0).click(); // a wrong guess
  await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'true');
  assert.match(await page.locator('#lesson-verdict').textContent(), /^Not quite: you chose "reach the goal"; it stops short/);
  await page.waitForFunction(() => document.getElementById('lesson-status').dataset.done === 'true');
  await page.locator('#lesson-next').click();
  await page.waitForFunction(() => window.playground.lesson()?.index === 1);
  await page.locator('#t-field').check();
  await page.waitForFunction(() => document.getElementById('lesson-status').dataset.done === 'true');
  await page.locator('#lesson-back').click();
  await page.waitForFunction(() => window.playground.lesson()?.index === 0);
  assert.equal((await state(page)).improvements.field, false, 'Back restores the step\'s own set-up');
  // A later visit does not offer again.
  const again = await session.openPage({ context: page.context() });
  assert.equal(await again.page.locator('#lesson-offer').isHidden(), true);
  const bad = await session.openPage({ url: `${session.base}#lesson=nope`, context: page.context() });
  assert.match(await bad.page.locator('#message').textContent(), /no lesson called "nope"; the lessons are: gnron/);
  await page.context().close();
});

test('undo restores exactly the previous scene after a drag, an add and a delete; redo; Esc; s and g', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  const s0 = (await state(page)).scene;
  const o = s0.obstacles[0].center;
  await drag(page, o, [o[0] + 2, o[1] + 1]);
  const s1 = (await state(page)).scene;
  assert.notDeepEqual(s1, s0);
  await page.locator('#tool-add').click();
  const at = await page.evaluate(() => window.playground.worldToClient([4, 6]));
  await page.mouse.click(at[0], at[1]);
  const s2 = (await state(page)).scene;
  assert.equal(s2.obstacles.length, s1.obstacles.length + 1);
  await page.locator('#tool-delete').click();
  const del = await page.evaluate((p) => window.playground.worldToClient(p), s2.obstacles[0].center);
  await page.mouse.click(del[0], del[1]);
  const s3 = (await state(page)).scene;
  assert.equal(s3.obstacles.length, s2.obstacles.length - 1);
  await page.locator('#scene').focus();
  await page.keyboard.press('Control+z');
  assert.deepEqual((await state(page)).scene, s2, 'undo of the delete');
  await page.keyboard.press('Control+z');
  assert.deepEqual((await state(page)).scene, s1, 'undo of the add');
  await page.locator('#undo').click();
  assert.deepEqual((await state(page)).scene, s0, 'undo of the drag');
  await page.keyboard.press('Control+Shift+z');
  assert.deepEqual((await state(page)).scene, s1, 'redo of the drag');
  await page.keyboard.press('Control+y');
  assert.deepEqual((await state(page)).scene, s2, 'redo of the add');
  // A toggle and a parameter are edits too.
  await page.locator('#t-subgoal').check();
  await page.keyboard.press('Control+z');
  assert.equal((await state(page)).improvements.subgoal, false, 'undo of a toggle');
  // Keys reach the start and the goal; Esc deselects.
  await page.locator('#scene').focus();
  await page.keyboard.press('g');
  assert.match(await page.locator('#selection').textContent(), /goal selected/);
  const g0 = (await state(page)).scene.goal;
  await page.keyboard.press('ArrowLeft');
  assert.ok(Math.abs((await state(page)).scene.goal[0] - (g0[0] - 0.1)) < 1e-9, 'the arrow moved the goal');
  await page.keyboard.press('s');
  assert.match(await page.locator('#selection').textContent(), /start selected/);
  await page.keyboard.press('Escape');
  assert.match(await page.locator('#selection').textContent(), /nothing selected/);
  await page.context().close();
});

test('a share link does not trap edits: reload keeps them; a broken link says why and keeps the last scene', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's4_narrow.json');
  await page.getByRole('button', { name: 'Share link' }).click();
  const url = await page.locator('#share-url').inputValue();
  const fresh = await session.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const shared = await session.openPage({ url, context: fresh });
  assert.ok(!shared.page.url().includes('#state='), `the address bar drops the loaded link: ${shared.page.url()}`);
  const o = (await state(shared.page)).scene.obstacles[0].center;
  await drag(shared.page, o, [o[0] + 1, o[1] + 1.5]);
  const edited = (await state(shared.page)).scene;
  const reload = async () => {
    await shared.page.waitForTimeout(400); // the save is debounced
    await shared.page.reload();
    await shared.page.waitForSelector('body[data-ready="true"]', { state: 'attached' });
  };
  await reload();
  assert.deepEqual((await state(shared.page)).scene, edited, 'reload keeps the edit of the shared scene');
  await selectScenario(shared.page, 's5_complex.json');
  await reload();
  assert.equal((await state(shared.page)).scene.name, 'S5 complex comprehensive environment', 'reload shows the latest scene, not the shared one');
  // A broken link: message, and the last scene kept.
  const broken = await session.openPage({ url: `${session.base}#state=eyJzY2VuZSI6`, context: fresh });
  assert.match(await broken.page.locator('#message').textContent(), /The share link could not be read .*showing your last scene instead/);
  assert.equal((await state(broken.page)).scene.name, 'S5 complex comprehensive environment');
  await fresh.close();
  await page.context().close();
});

test('the key explains every symbol, its step bins follow the run, and the PNG carries it', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  await page.getByRole('button', { name: 'Improved' }).click();
  await settle(page);
  const key = await page.evaluate(() => window.playground.key());
  const r = (await state(page)).result;
  const bins = key.filter((l) => l.startsWith('path, step'));
  assert.ok(bins.length >= 3, `several step-size colours for S5: ${bins}`);
  const lo = Math.min(...r.steps); const hi = Math.max(...r.steps);
  assert.match(bins[0], new RegExp(`^path, step ${lo.toFixed(3)}`), `the first bin starts at the shortest step ${lo}: ${bins[0]}`);
  assert.ok(bins[bins.length - 1].includes(hi.toFixed(3)), `the last bin ends at the longest step ${hi}: ${bins.at(-1)}`);
  for (const want of [/^start/, /^goal/, /^obstacle/, /^influence radius/, /trap detected/, /sub-goal/, /shortest possible/, /potential U, log colour scale/]) {
    assert.ok(key.some((l) => want.test(l)), `the key has ${want}: ${key.join(' | ')}`);
  }
  // Heat map off: no colour scale in the key.
  await page.locator('#l-heat').uncheck();
  await settle(page);
  assert.ok(!(await page.evaluate(() => window.playground.key())).some((l) => /potential U/.test(l)), 'no scale without the heat map');
  await page.locator('#l-heat').check();
  // Compare ghosts get a key entry each.
  await page.getByLabel(/Compare traditional/).check();
  await settle(page);
  const withGhosts = await page.evaluate(() => window.playground.key());
  for (const g of ['traditional', 'improved', 'robust', 'guided']) assert.ok(withGhosts.includes(`compare: ${g}`), `ghost key ${g}`);
  // Save PNG, with the on-page key switched off: the picture still has it.
  await page.locator('#l-legend').uncheck();
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#save-png').click()]);
  const file = await download.path();
  const png = readFileSync(file);
  const layout = await page.evaluate(() => window.playground.lastExport());
  assert.equal(png.readUInt32BE(16), layout.width, 'PNG width');
  assert.equal(png.readUInt32BE(20), layout.height, 'PNG height');
  assert.ok(layout.keyItems >= 8 && layout.keyHeight > 40, `the PNG has a key: ${JSON.stringify(layout)}`);
  // Decode the PNG in the page and find the start swatch's green in the key strip.
  const green = await page.evaluate(async ({ b64, layout }) => {
    const bmp = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d');
    g.drawImage(bmp, 0, 0);
    const y0 = Math.round(layout.keyTop * layout.dpr);
    const d = g.getImageData(0, y0, bmp.width, Math.round(layout.keyHeight * layout.dpr)).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 6) < 20 && Math.abs(d[i + 1] - 118) < 20 && Math.abs(d[i + 2] - 71) < 20) n += 1;
    return n;
  }, { b64: png.toString('base64'), layout });
  assert.ok(green > 20, `the start swatch is in the PNG's key (${green} green pixels)`);
  assert.match(layout.lines[0], /Outcome/);
  await page.context().close();
});

test('a shared colour scale holds across fields', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.locator('#preset-improved').click();
  await settle(page);
  const own = await page.evaluate(() => window.playground.heatPixels([[0, 0]]));
  await page.locator('#heat-shared').check();
  await page.getByRole('button', { name: 'Traditional' }).click();
  await settle(page);
  await page.waitForFunction((m) => window.playground.heatPixels([[0, 0]])?.max === m, own.max);
  const trad = await page.evaluate(() => window.playground.heatPixels([[0, 0]]));
  assert.equal(trad.kind, 'traditional');
  assert.deepEqual([trad.min, trad.max], [own.min, own.max], 'the improved field\'s scale is kept for the traditional one');
  await page.locator('#heat-shared').uncheck();
  await page.waitForFunction((m) => window.playground.heatPixels([[0, 0]])?.max !== m, own.max);
  await page.context().close();
});

test('playback draws the forces at the robot, the charts follow it, hovering a chart moves it, an edit restarts it', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.locator('#preset-improved').click();
  const key0 = await page.evaluate(() => window.playground.key());
  assert.ok(!key0.some((l) => l.startsWith('F_att')), 'no force arrows before playback');
  const hoverChart = async (i) => {
    await page.locator('#charts').scrollIntoViewIfNeeded();
    const box = await page.locator('#charts').boundingBox();
    await page.mouse.move(await page.evaluate((k) => window.playground.chartX(k), i), box.y + box.height / 2);
  };
  await hoverChart(30);
  await page.waitForFunction(() => window.playground.playback().index === 30);
  await settle(page);
  await page.waitForFunction(() => window.playground.key().some((l) => l.startsWith('F_rep1')));
  const key = await page.evaluate(() => window.playground.key());
  for (const want of ['F_att, attractive (Eq. 2), to scale', 'F_rep1, away from obstacles (Eq. 7), to scale', 'F_rep2, toward the target (Eq. 8), to scale', 'F, resultant, to scale']) {
    assert.ok(key.includes(want), `key entry "${want}": ${key.join(' | ')}`);
  }
  assert.match(await page.locator('#readout').textContent(), /at step 30 of/);
  await page.screenshot({ path: `${artifacts}/playback-forces-s3.png` });
  // Traditional field: one repulsive arrow (Eq. 4).
  await page.getByRole('button', { name: 'Traditional' }).click();
  await settle(page);
  await hoverChart(10);
  await page.waitForFunction(() => window.playground.key().some((l) => l.startsWith('F_rep, repulsive (Eq. 4)')));
  // Play, then edit: playback restarts on the new path.
  await page.getByRole('button', { name: 'Improved' }).click();
  await settle(page);
  await page.locator('#speed').fill('15');
  await page.locator('#scene').scrollIntoViewIfNeeded();
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForFunction(() => window.playground.playback().index > 20);
  const before = await page.evaluate(() => window.playground.playback().index);
  const o = (await state(page)).scene.obstacles[0].center;
  await drag(page, o, [o[0] - 0.3, o[1]], 3);
  await settle(page);
  const pb = await page.evaluate(() => window.playground.playback());
  assert.ok(pb.playing, 'still playing after the edit');
  assert.ok(pb.index < before, `playback restarted on the new path (index ${pb.index}, was ${before})`);
  await page.waitForFunction(() => window.playground.playback().index > 0);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.context().close();
});

test('at 1280 x 800 nothing in the panels is clipped or scrolled sideways and the readout is above the fold', async () => {
  const { page } = await session.openPage({ width: 1280, height: 800 });
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  await page.getByLabel(/Compare traditional/).check();
  await settle(page);
  await page.locator('#ours-box summary').click();
  const check = () => page.evaluate(() => {
    const bad = [];
    for (const root of document.querySelectorAll('.panel, .lesson')) {
      for (const el of [root, ...root.querySelectorAll('*')]) {
        if (el.getClientRects().length === 0) continue;
        if (el.scrollWidth > el.clientWidth + 1 && getComputedStyle(el).display !== 'inline') bad.push(`${el.tagName.toLowerCase()}#${el.id}.${el.className}: ${el.scrollWidth} > ${el.clientWidth}`);
      }
    }
    return bad;
  });
  assert.deepEqual(await check(), [], 'no element wider than its box');
  const readout = await page.locator('#readout').boundingBox();
  assert.ok(readout.y + readout.height <= 800, `the readout ends at ${readout.y + readout.height} px, within the 800 px window`);
  // In a lesson too.
  await page.locator('#lesson-start').click();
  await page.waitForFunction(() => window.playground.lesson() !== null);
  assert.deepEqual(await check(), [], 'no element wider than its box in lesson mode');
  await page.screenshot({ path: `${artifacts}/layout-1280x800.png` });
  await page.context().close();
});

test('on a phone the map fills the width, a swipe on empty map scrolls the page, a pinch resizes the selected obstacle', async () => {
  const context = await session.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  const { page } = await session.openPage({ context });
  await selectScenario(page, 's1_open.json');
  const map = await page.evaluate(() => {
    const a = window.playground.worldToClient([0, 0]);
    const s = window.playground.getState().scene.bounds;
    const b = window.playground.worldToClient([s[2], s[3]]);
    return { w: Math.abs(b[0] - a[0]), vw: window.innerWidth };
  });
  assert.ok(map.w >= 0.9 * map.vw, `the map is ${map.w.toFixed(0)} px of ${map.vw} px`);
  const cdp = await context.newCDPSession(page);
  const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map(([x, y], id) => ({ x, y, id })) });
  const swipe = async ([x, y], dx, dy) => {
    await touch('touchStart', [[x, y]]);
    for (let k = 1; k <= 10; k++) { await touch('touchMove', [[x + (dx * k) / 10, y + (dy * k) / 10]]); await page.waitForTimeout(16); }
    await touch('touchEnd', []);
    await settle(page);
  };
  // Swipe up on an empty part of the map: the page scrolls, the scene stays.
  const s = await state(page);
  const empty = await page.evaluate(() => window.playground.worldToClient([3, 15]));
  await swipe(empty, 0, -200);
  assert.ok(await page.evaluate(() => window.scrollY) > 50, 'a swipe on empty map scrolls the page');
  assert.deepEqual((await state(page)).scene, s.scene, 'and edits nothing');
  await page.waitForTimeout(800); // the fling of the swipe ends
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.waitForFunction(() => window.scrollY === 0);
  // A finger on an obstacle drags it instead (no scrolling).
  const o = s.scene.obstacles[0];
  let c = await page.evaluate((p) => window.playground.worldToClient(p), o.center);
  await swipe(c, 30, 0);
  assert.equal(await page.evaluate(() => window.scrollY), 0, 'dragging an obstacle does not scroll');
  const moved = (await state(page)).scene.obstacles[0].center;
  assert.ok(moved[0] > o.center[0] + 0.5, `the finger dragged obstacle 1 from ${o.center} to ${moved}`);
  // Select it with a tap, then pinch it bigger with two fingers.
  c = await page.evaluate((p) => window.playground.worldToClient(p), moved);
  await page.touchscreen.tap(c[0], c[1]);
  await page.waitForFunction(() => /obstacle 1 at/.test(document.getElementById('selection').textContent));
  await touch('touchStart', [[c[0] - 10, c[1]]]);
  await touch('touchStart', [[c[0] - 10, c[1]], [c[0] + 10, c[1]]]);
  for (let k = 1; k <= 5; k++) await touch('touchMove', [[c[0] - 10 - 6 * k, c[1]], [c[0] + 10 + 6 * k, c[1]]]);
  await touch('touchEnd', []);
  await settle(page);
  const r1 = (await state(page)).scene.obstacles[0].radius;
  assert.ok(r1 > o.radius * 1.5, `pinching out grew the obstacle from ${o.radius} to ${r1}`);
  // Touch targets: every checkbox and button is at least 24 px.
  const small = await page.evaluate(() => [...document.querySelectorAll('button, input[type=checkbox], select, .button')]
    .filter((el) => el.getClientRects().length && !el.closest('[hidden]'))
    .map((el) => [el.id || el.textContent.trim().slice(0, 20), el.getBoundingClientRect()])
    .filter(([, r]) => r.width < 24 || r.height < 24).map(([n, r]) => `${n} ${r.width.toFixed(0)}x${r.height.toFixed(0)}`));
  assert.deepEqual(small, [], 'touch targets of at least 24 px');
  await page.screenshot({ path: `${artifacts}/layout-phone.png`, fullPage: false });
  await context.close();
});

test('a lesson claim runs the sweep that tests it, and a bar of the chart opens its scene', async () => {
  const { page, errors } = await session.openPage({ url: `${session.base}#lesson=u-trap&step=2` });
  await page.waitForFunction(() => window.playground.lesson()?.index === 1);
  assert.equal(await page.locator('#lesson-claim').isVisible(), true, 'the step names a claim to test');
  assert.equal(await page.locator('#lesson-sweep').textContent(), 'Test it over 100 scenes');
  await page.locator('#lesson-sweep').click();
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
  assert.equal(await page.locator('#sweep-fields').inputValue(), '100');
  const rows = await page.locator('#sweep-table tbody tr').count();
  assert.ok(rows >= 4, `one row per planner (${rows})`);
  // A click on the chart's first bar opens that planner's first failure (or first scene).
  const box = await page.locator('#sweep-chart').boundingBox();
  const bar = await page.evaluate(() => { const c = document.getElementById('sweep-chart'); const r = c.getBoundingClientRect(); const b = c.bars[0]; return { x: r.left + ((b.x0 + b.x1) / 2) * (r.width / c.width), planner: b.row.planner }; });
  await page.mouse.click(bar.x, box.y + box.height / 2);
  await page.waitForFunction(() => !!document.body.dataset.opened);
  const opened = JSON.parse(await page.evaluate(() => document.body.dataset.opened));
  assert.equal(opened.planner, bar.planner, 'the bar\'s planner');
  assert.match((await state(page)).scene.name, /^Robustness sweep: random field \d+/);
  assert.deepEqual(errors, [], 'no page errors');
});

test('a lesson prints as a handout: every step a captioned snapshot of its run', async () => {
  const { page, errors } = await session.openPage({ url: `${session.base}#lesson=u-trap` });
  await page.waitForFunction(() => window.playground.lesson()?.index === 0);
  const lesson = (await page.evaluate(() => window.playground.lessons())).find((l) => l.name === 'u-trap');
  // The print dialog itself is the browser's: record that it was asked for, and what it showed.
  await page.evaluate(() => {
    window.print = () => {
      window.__printed = {
        steps: document.querySelectorAll('#handout .handout-step').length,
        questions: document.querySelectorAll('#handout .handout-question').length,
        choices: [...document.querySelectorAll('#handout .handout-choices')].map((ol) => ol.children.length),
        images: [...document.querySelectorAll('#handout img')].map((i) => i.src.slice(0, 22)),
        captions: [...document.querySelectorAll('#handout figcaption')].map((c) => c.textContent),
        hidden: document.getElementById('handout').hidden,
      };
    };
  });
  await page.locator('#lesson-print').click();
  await page.waitForFunction(() => document.body.dataset.printing === 'done', null, { timeout: 60000 });
  const printed = await page.evaluate(() => window.__printed);
  const asks = lesson.steps.filter((s) => s.predict).length;
  assert.ok(asks >= 1, 'the U-trap lesson asks for a prediction');
  assert.equal(printed.questions, asks, 'one question page per prediction');
  assert.equal(printed.steps, lesson.steps.length + asks, 'one snapshot per step, and the scene before each prediction');
  assert.ok(printed.images.every((s) => s === 'data:image/png;base64,'), 'each a picture of the map');
  // Walk the figures: a prediction's question (scene, question, room to answer, nothing of the
  // run) comes before the picture of the run that answers it.
  let f = 0;
  lesson.steps.forEach((s, k) => {
    if (s.predict) {
      const q = printed.captions[f++];
      assert.ok(q.includes(s.text) && q.includes(`Predict: ${s.predict.question}`), `step ${k + 1}'s question: ${q}`);
      assert.match(q, /Why\? _+/, 'room to answer');
      if (s.look) assert.ok(!q.includes(s.look), `the question gives nothing away: ${q}`);
      assert.doesNotMatch(q, /On screen now/, 'no outcome under the question');
      const a = printed.captions[f++];
      assert.match(a, new RegExp(`^Step ${k + 1}, the answer: the run\\.`), a);
    } else {
      assert.ok(printed.captions[f++].includes(s.text), `step ${k + 1}'s caption holds its text`);
    }
  });
  assert.match(printed.captions[0], /Predict: where will the robot get stuck/);
  assert.match(printed.captions[0], /x = _+ m, y = _+ m/, 'a point prediction has room for the spot');
  assert.match(printed.captions[asks > 0 ? 2 : 1], /On screen now: reached the goal/, 'the step shown after its action');
  assert.equal(printed.hidden, false, 'the handout is what is printed');
  // On paper only the handout shows.
  await page.evaluate(() => { document.body.dataset.printing = 'ready'; document.getElementById('handout').hidden = false; });
  await page.emulateMedia({ media: 'print' });
  assert.equal(await page.locator('#scene').isVisible(), false, 'the page itself is not printed');
  assert.equal(await page.locator('#handout').isVisible(), true);
  await page.screenshot({ path: `${artifacts}/handout-print.png`, fullPage: true });
  await page.emulateMedia({ media: 'screen' });
  assert.equal((await page.evaluate(() => window.playground.lesson())).index, 0, 'back on the step the learner was on');
  assert.deepEqual(errors, [], 'no page errors');
});
