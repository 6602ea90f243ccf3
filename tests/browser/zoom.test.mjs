// Zoom and pan on the map (headless Chromium, real wheel, keys, mouse and touch): the wheel
// zooms about the pointer, + / - / 0 and the buttons zoom and fit, a drag on empty map pans,
// two fingers zoom, edits work at any zoom, share links keep the zoom, another map opens fitted.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState, drag, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const zoom = (page) => page.evaluate(() => window.playground.zoom());
const toClient = (page, p) => page.evaluate((q) => window.playground.worldToClient(q), p);
const close = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (within ${tol})`);

async function openS5(opts) {
  const { page, errors, context } = await session.openPage(opts);
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  await page.locator('#scene').scrollIntoViewIfNeeded();
  return { page, errors, context };
}

test('the wheel zooms about the pointer; + - 0 and the buttons zoom and fit', async () => {
  const { page, errors } = await openS5();
  assert.equal(await zoom(page), null, 'a map opens fitted');
  assert.equal(await page.locator('#zoom-reset').isDisabled(), true, 'Fit is off while the map is fitted');
  const st = await settledState(page);
  // An empty spot a third of the way from start to goal, off every disc.
  const [x0, y0, x1, y1] = st.scene.bounds;
  const spot = [x0 + 0.15 * (x1 - x0), y0 + 0.85 * (y1 - y0)];
  const at = await toClient(page, spot);
  await page.mouse.move(at[0], at[1]);
  await page.mouse.wheel(0, -300);
  await page.waitForFunction(() => window.playground.zoom() !== null);
  const z = await zoom(page);
  assert.ok(z.k > 1.5, `zoomed in: ${JSON.stringify(z)}`);
  const after = await toClient(page, spot);
  close(after[0], at[0], 1, 'the point under the pointer stays (x)');
  close(after[1], at[1], 1, 'the point under the pointer stays (y)');
  assert.equal(await page.locator('#zoom-reset').isDisabled(), false);
  assert.match(await page.locator('#zoom-level').textContent(), /^\d+\.\dx$/);
  await page.locator('#scene').screenshot({ path: `${artifacts}/zoomed-s5.png` });
  // Fit, then the keyboard on the focused map.
  await page.locator('#zoom-reset').click();
  assert.equal(await zoom(page), null);
  await page.locator('#scene').focus();
  await page.keyboard.press('Escape');
  await page.keyboard.press('+');
  close((await zoom(page)).k, 1.5, 1e-9, '+ zooms by 1.5');
  await page.keyboard.press('+');
  close((await zoom(page)).k, 2.25, 1e-9, 'twice');
  await page.keyboard.press('-');
  close((await zoom(page)).k, 1.5, 1e-9, '- zooms out');
  await page.keyboard.press('0');
  assert.equal(await zoom(page), null, '0 fits the map again');
  await page.locator('#zoom-in').click();
  close((await zoom(page)).k, 1.5, 1e-9, 'the + button');
  await page.locator('#zoom-out').click();
  assert.equal(await zoom(page), null, 'the - button back to fitted');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('a drag on empty map pans; obstacles drag and the path follows at any zoom; the zoom survives edits', async () => {
  const { page, errors } = await openS5();
  await page.evaluate(() => { const b = window.playground.getState().scene.bounds; window.playground.setZoom({ k: 2, c: [(b[0] + b[2]) / 2, (b[1] + b[3]) / 2] }); });
  const st = await settledState(page);
  const z0 = await zoom(page);
  // Pan: a drag on empty map (away from every disc and from the path, where a press would
  // drag or inspect) moves the map with the pointer.
  const path = st.result.path;
  const clear = (p) => st.scene.obstacles.every((o) => Math.hypot(o.center[0] - p[0], o.center[1] - p[1]) > o.radius + 0.5)
    && path.every((q) => Math.hypot(q[0] - p[0], q[1] - p[1]) > 0.8)
    && Math.hypot(st.scene.start[0] - p[0], st.scene.start[1] - p[1]) > 0.8;
  const candidates = [];
  for (let dx = -4; dx <= 4; dx += 0.25) for (let dy = -4; dy <= 4; dy += 0.25) candidates.push([z0.c[0] + dx, z0.c[1] + dy]);
  const empty = candidates.find(clear);
  assert.ok(empty, 'an empty spot near the centre of the zoomed map');
  const a = await toClient(page, empty);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(a[0] + 16 * i, a[1] + 8 * i);
  await page.mouse.up();
  const b = await toClient(page, empty);
  close(b[0], a[0] + 80, 1.5, 'the map moved right with the pointer');
  close(b[1], a[1] + 40, 1.5, 'and down');
  assert.deepEqual((await settledState(page)).scene, st.scene, 'a pan edits nothing');
  // An obstacle dragged while zoomed lands under the pointer.
  const zNow = await zoom(page);
  const o = st.scene.obstacles.map((q, i) => ({ i, q, d: Math.hypot(q.center[0] - zNow.c[0], q.center[1] - zNow.c[1]) })).sort((u, v) => u.d - v.d)[0];
  await drag(page, o.q.center, [o.q.center[0] + 0.5, o.q.center[1] - 0.3]);
  await settle(page);
  const moved = (await settledState(page)).scene.obstacles[o.i].center;
  close(moved[0], o.q.center[0] + 0.5, 0.05, 'dragged obstacle x');
  close(moved[1], o.q.center[1] - 0.3, 0.05, 'dragged obstacle y');
  assert.deepEqual(await zoom(page), zNow, 'an edit keeps the zoom');
  // Another scenario opens fitted.
  await selectScenario(page, 's3_u_trap.json');
  assert.equal(await zoom(page), null, 'another map opens fitted to the window');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('a share link keeps the zoom', async () => {
  const { page } = await openS5();
  await page.evaluate(() => window.playground.setZoom({ k: 2.5, c: [5, 6] }));
  await page.getByRole('button', { name: 'Share link' }).click();
  const url = await page.locator('#share-url').inputValue();
  const other = await session.openPage({ url });
  await settle(other.page);
  assert.deepEqual(await zoom(other.page), { k: 2.5, c: [5, 6] }, 'the shared zoom');
  await other.page.context().close();
  await page.context().close();
});

test('on a touch screen two fingers on the map zoom it', async () => {
  const ctx = await session.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openS5({ context: ctx });
  // Two fingers on empty map (over an obstacle they would select it and resize it instead).
  const b = (await settledState(page)).scene.bounds;
  const [cx, cy] = await toClient(page, [b[0] + 0.15 * (b[2] - b[0]), b[1] + 0.85 * (b[3] - b[1])]);
  const cdp = await ctx.newCDPSession(page);
  const touch = (type, d) => cdp.send('Input.dispatchTouchEvent', {
    type, touchPoints: type === 'touchEnd' ? [] : [{ x: cx - d, y: cy, id: 1 }, { x: cx + d, y: cy, id: 2 }],
  });
  await touch('touchStart', 20);
  for (let d = 25; d <= 80; d += 5) await touch('touchMove', d);
  await touch('touchEnd', 0);
  const z = await zoom(page);
  assert.ok(z && z.k > 2.5, `two fingers spread four-fold zoom in: ${JSON.stringify(z)}`);
  assert.deepEqual(errors, []);
  await ctx.close();
});
