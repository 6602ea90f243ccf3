// Ours: the Wall, Box and Polygon tools, and a selected shape's handles:
// drawn by mouse, touch and keyboard, turned, resized, deleted, undone, shared and exported.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, settle, drag } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const EMPTY = { name: 'empty room', bounds: [0, 0, 20, 20], start: [2, 2], goal: [18, 18], obstacles: [] };
const state = (page) => page.evaluate(async () => { await window.playground.settled(); return window.playground.getState(); });
const client = (page, w) => page.evaluate((p) => window.playground.worldToClient(p), w);
const near = (a, b, tol) => Math.abs(a - b) <= tol;

async function open() {
  const { page, errors } = await session.openPage();
  await page.evaluate((s) => window.playground.loadScenario(s), EMPTY);
  await settle(page);
  await page.evaluate(() => window.scrollTo(0, 0));
  return { page, errors };
}

test('Wall and Box draw by dragging, Polygon by clicking corners; each is planned around', async () => {
  const { page, errors } = await open();
  await page.locator('#tool-wall').click();
  assert.equal(await page.locator('#tool-wall').getAttribute('aria-pressed'), 'true', 'the Wall button is pressed');
  assert.equal(await page.evaluate(() => window.playground.tool()), 'wall');
  await drag(page, [0, 10], [15, 10]);
  let s = await state(page);
  assert.equal(s.scene.obstacles.length, 1, 'one wall drawn');
  const w = s.scene.obstacles[0].wall;
  assert.ok(w, `a wall: ${JSON.stringify(s.scene.obstacles[0])}`);
  assert.ok(near(w.from[0], 0, 0.1) && near(w.from[1], 10, 0.1) && near(w.to[0], 15, 0.1) && near(w.to[1], 10, 0.1), `from the press to the release: ${JSON.stringify(w)}`);
  assert.equal(w.thickness, 0.2, 'the drawn thickness');
  assert.match(await page.locator('#selection').textContent(), /a wall/, 'the new wall is selected');
  // The yardstick goes round the wall's free end (the straight line is blocked).
  const yard = await page.evaluate(() => window.playground.yardstick());
  assert.ok(yard > Math.hypot(16, 16) + 0.5, `the shortest way goes around the wall: ${yard} m`);

  await page.locator('#tool-box').click();
  await drag(page, [4, 13], [8, 15]);
  s = await state(page);
  const b = s.scene.obstacles[1].box;
  assert.ok(b, `a box: ${JSON.stringify(s.scene.obstacles[1])}`);
  assert.ok(near(b.center[0], 6, 0.15) && near(b.center[1], 14, 0.15) && near(b.size[0], 4, 0.2) && near(b.size[1], 2, 0.2), `centre (6, 14), 4 x 2: ${JSON.stringify(b)}`);

  await page.locator('#tool-polygon').click();
  for (const p of [[12, 13], [16, 13], [16, 17]]) {
    const c = await client(page, p);
    await page.mouse.click(c[0], c[1]);
  }
  assert.match(await page.locator('#selection').textContent(), /polygon: 3 corners/, 'the selection line counts the corners');
  // A double-click on the fourth corner adds it and closes the polygon.
  const c4 = await client(page, [13, 16]);
  await page.mouse.dblclick(c4[0], c4[1]);
  s = await state(page);
  assert.equal(s.scene.obstacles.length, 3, 'the polygon is added');
  const poly = s.scene.obstacles[2].polygon;
  assert.equal(poly.length, 4, `four corners, the double-click's second click not repeated: ${JSON.stringify(poly)}`);
  assert.ok(near(poly[3][0], 13, 0.1) && near(poly[3][1], 16, 0.1), `the last corner is where the double-click was: ${poly[3]}`);
  assert.equal(s.result.outcome === 'reached' || s.result.outcome === 'stalled' || s.result.outcome === 'max_iterations', true, `a plan for the scene: ${s.result.outcome}`);
  // Undo takes the polygon back, redo brings it again.
  await page.evaluate(() => window.playground.undo());
  assert.equal((await state(page)).scene.obstacles.length, 2, 'undo removes the polygon');
  await page.evaluate(() => window.playground.redo());
  assert.deepEqual((await state(page)).scene.obstacles[2].polygon, poly, 'redo brings it back exactly');
  assert.deepEqual(errors, [], 'no page errors');
});

test('a crossing polygon is refused with its corners kept; Backspace, Escape and Enter work on the draft', async () => {
  const { page, errors } = await open();
  await page.evaluate(() => window.playground.setTool('polygon'));
  // A bow tie: its edges cross.
  for (const p of [[5, 5], [9, 9], [9, 5], [5, 9]]) {
    const c = await client(page, p);
    await page.mouse.click(c[0], c[1]);
  }
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /cross/.test(document.body.textContent));
  let s = await state(page);
  assert.equal(s.scene.obstacles.length, 0, 'nothing added');
  assert.match(await page.locator('#selection').textContent(), /polygon: 4 corners/, 'the corners stay to fix');
  // Take the last corner back: a triangle closes.
  await page.keyboard.press('Backspace');
  assert.match(await page.locator('#selection').textContent(), /polygon: 3 corners/);
  await page.keyboard.press('Enter');
  s = await state(page);
  assert.equal(s.scene.obstacles.length, 1, 'the triangle is added');
  assert.equal(s.scene.obstacles[0].polygon.length, 3);
  // Escape drops a half-drawn polygon.
  const c = await client(page, [14, 4]);
  await page.mouse.click(c[0], c[1]);
  await page.keyboard.press('Escape');
  assert.doesNotMatch(await page.locator('#selection').textContent(), /polygon: /, 'the draft is gone');
  assert.equal((await state(page)).scene.obstacles.length, 1, 'and nothing was added');
  // A wall over the start is refused and says why; the scene is unchanged.
  await page.evaluate(() => window.playground.setTool('wall'));
  await drag(page, [1, 2], [3, 2]);
  await page.waitForFunction(() => /Draw wall/.test(document.body.textContent));
  assert.equal((await state(page)).scene.obstacles.length, 1, 'the wall over the start is not added');
  assert.deepEqual(errors, [], 'no page errors');
});

test('handles turn and resize a box, move a wall end; r, + and the size boxes edit by keyboard', async () => {
  const { page, errors } = await open();
  await page.evaluate(() => window.playground.setTool('box'));
  await drag(page, [8, 8], [12, 10]);
  let s = await state(page);
  assert.deepEqual(s.scene.obstacles[0].box.center.map((v) => Math.round(v)), [10, 9]);
  // The turn handle: dragged a quarter turn about the centre.
  let h = await page.evaluate(() => window.playground.handles());
  const turn = h.find((x) => x.kind === 'turn');
  assert.ok(turn, `a turn handle: ${JSON.stringify(h)}`);
  const c = [10, 9];
  const r = Math.hypot(turn.at[0] - c[0], turn.at[1] - c[1]);
  await page.evaluate(() => window.playground.setTool('move'));
  await drag(page, turn.at, [c[0] - r, c[1]]);
  s = await state(page);
  const yaw = s.scene.obstacles[0].box.yaw;
  assert.ok(near(yaw, Math.PI / 2, 0.05), `a quarter turn: yaw ${yaw}`);
  assert.deepEqual(s.scene.obstacles[0].box.size.map((v) => Math.round(v * 10) / 10), [4, 2], 'the size is kept');
  // The size handle: dragged to make it 6 x 3 (local x is now along y).
  h = await page.evaluate(() => window.playground.handles());
  const size = h.find((x) => x.kind === 'size');
  await drag(page, size.at, [c[0] - 1.5, c[1] + 3]);
  s = await state(page);
  const sz = s.scene.obstacles[0].box.size;
  assert.ok(near(sz[0], 6, 0.15) && near(sz[1], 3, 0.15), `resized to 6 x 3: ${sz}`);
  assert.ok(near(s.scene.obstacles[0].box.center[0], 10, 1e-9), 'the centre stays');
  // Keyboard: r turns by 15 degrees, + scales by 1.1.
  await page.locator('#scene').focus();
  await page.keyboard.press('r');
  s = await state(page);
  assert.ok(near(s.scene.obstacles[0].box.yaw, yaw + Math.PI / 12, 1e-4), `r turns 15 degrees: ${s.scene.obstacles[0].box.yaw}`);
  await page.keyboard.press('+');
  s = await state(page);
  assert.ok(near(s.scene.obstacles[0].box.size[0], sz[0] * 1.1, 1e-4), `+ scales by 1.1: ${s.scene.obstacles[0].box.size}`);
  // The size and turn boxes.
  await page.locator('#sel-w').fill('2');
  await page.locator('#sel-w').press('Enter');
  await page.locator('#sel-turn').fill('30');
  await page.locator('#sel-turn').press('Enter');
  s = await state(page);
  assert.equal(s.scene.obstacles[0].box.size[0], 2, 'the width box sets the width');
  assert.ok(near(s.scene.obstacles[0].box.yaw, Math.PI / 6, 1e-6), `the turn box sets the yaw: ${s.scene.obstacles[0].box.yaw}`);
  // A wall's end handle moves that end only.
  await page.evaluate(() => window.playground.setTool('wall'));
  await drag(page, [2, 15], [8, 15]);
  await page.evaluate(() => window.playground.setTool('move'));
  await drag(page, [8, 15], [8, 18]);
  s = await state(page);
  const wall = s.scene.obstacles[1].wall;
  assert.ok(near(wall.from[0], 2, 0.1) && near(wall.from[1], 15, 0.1), `the far end stays: ${wall.from}`);
  assert.ok(near(wall.to[0], 8, 0.1) && near(wall.to[1], 18, 0.1), `the dragged end moved: ${wall.to}`);
  // Delete removes the selected shape; undo restores it.
  await page.locator('#scene').focus();
  await page.keyboard.press('Delete');
  assert.equal((await state(page)).scene.obstacles.length, 1, 'Delete removes the wall');
  await page.evaluate(() => window.playground.undo());
  assert.deepEqual((await state(page)).scene.obstacles[1].wall, wall, 'undo brings the wall back exactly');
  assert.deepEqual(errors, [], 'no page errors');
});

test('Enter places a shape without a pointer; shapes survive a share link and Export', async () => {
  const { page, errors } = await open();
  await page.locator('#tool-polygon').click();
  await page.locator('#scene').focus();
  await page.keyboard.press('Enter');
  await page.locator('#tool-box').click();
  await page.locator('#scene').focus();
  await page.keyboard.press('Enter');
  // Move the box away with the arrow keys (Shift: 1 m steps), then turn it.
  for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('r');
  const s = await state(page);
  assert.equal(s.scene.obstacles.length, 2, `a hexagon and a box placed: ${JSON.stringify(s.scene.obstacles)}`);
  assert.equal(s.scene.obstacles[0].polygon.length, 6, 'the default polygon is a hexagon');
  const box = s.scene.obstacles[1].box;
  assert.ok(near(box.center[0], 13, 0.01) && near(box.yaw, Math.PI / 12, 1e-4), `moved 3 m right and turned: ${JSON.stringify(box)}`);
  // The share link carries the shapes exactly.
  await page.locator('#share').click();
  await page.waitForFunction(() => document.getElementById('share-url').value.length > 0);
  const link = await page.locator('#share-url').inputValue();
  const { page: other } = await session.openPage({ url: link });
  const t = await state(other);
  assert.deepEqual(t.scene.obstacles, s.scene.obstacles, 'the shared scene has the same shapes');
  // Export: the scenario file has them in the file format.
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export').click()]);
  const text = await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString('utf8'));
  const file = JSON.parse(text);
  assert.deepEqual(file.obstacles, s.scene.obstacles, 'Export writes the shapes as drawn');
  assert.deepEqual(errors, [], 'no page errors');
});

test('a finger draws a wall and pinches a selected box bigger', async () => {
  const context = await session.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await session.openPage({ context });
  await page.evaluate((s) => window.playground.loadScenario(s), EMPTY);
  await settle(page);
  await page.evaluate(() => window.scrollTo(0, 0));
  const cdp = await context.newCDPSession(page);
  const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map(([x, y], id) => ({ x, y, id })) });
  await page.evaluate(() => window.playground.setTool('wall'));
  const a = await client(page, [3, 12]);
  const b = await client(page, [15, 12]);
  await touch('touchStart', [a]);
  for (let k = 1; k <= 10; k++) { await touch('touchMove', [[a[0] + ((b[0] - a[0]) * k) / 10, a[1]]]); await page.waitForTimeout(16); }
  await touch('touchEnd', []);
  let s = await state(page);
  assert.equal(await page.evaluate(() => window.scrollY), 0, 'drawing does not scroll the page');
  assert.ok(s.scene.obstacles[0] && s.scene.obstacles[0].wall, `a finger drew a wall: ${JSON.stringify(s.scene.obstacles)}`);
  assert.ok(near(s.scene.obstacles[0].wall.to[0], 15, 0.3), `to where the finger lifted: ${s.scene.obstacles[0].wall.to}`);
  // A tap with the Box tool places a 1 m box; a pinch scales it.
  await page.evaluate(() => window.playground.setTool('box'));
  const c = await client(page, [10, 6]);
  await page.touchscreen.tap(c[0], c[1]);
  s = await state(page);
  assert.deepEqual(s.scene.obstacles[1].box.size, [1, 1], 'a tap places a 1 m box');
  await page.evaluate(() => window.playground.setTool('move'));
  await touch('touchStart', [[c[0] - 10, c[1]]]);
  await touch('touchStart', [[c[0] - 10, c[1]], [c[0] + 10, c[1]]]);
  for (let k = 1; k <= 10; k++) { await touch('touchMove', [[c[0] - 10 - k * 2, c[1]], [c[0] + 10 + k * 2, c[1]]]); await page.waitForTimeout(16); }
  await touch('touchEnd', []);
  s = await state(page);
  const size = s.scene.obstacles[1].box.size[0];
  assert.ok(size > 2.5 && size < 3.5, `the pinch from 20 to 60 px made the box three times as wide: ${size}`);
  assert.deepEqual(errors, [], 'no page errors');
});

// A house of 500 walls (10 x 10 rooms of 5 m, a 1 m doorway in every wall, a short wall in
// 60 of the rooms): beyond the live yardstick (400 obstacles), within what the page computes
// once the pointer rests (1000 obstacles, 4000 corners).
function house() {
  const obstacles = [];
  const t = 0.15;
  for (let k = 0; k <= 10; k++) {
    for (let j = 0; j < 10; j++) {
      const [a, b] = [5 * j, 5 * j + 5];
      obstacles.push({ wall: { from: [5 * k, a], to: [5 * k, a + 2], thickness: t } }, { wall: { from: [5 * k, a + 3], to: [5 * k, b], thickness: t } });
      obstacles.push({ wall: { from: [a, 5 * k], to: [a + 2, 5 * k], thickness: t } }, { wall: { from: [a + 3, 5 * k], to: [b, 5 * k], thickness: t } });
    }
  }
  for (let r = 0; obstacles.length < 500; r++) {
    const [cx, cy] = [5 * (r % 10) + 2.5, 5 * Math.floor(r / 10) + 2.5];
    if (r === 0 || r === 99) continue;
    obstacles.push({ wall: { from: [cx - 0.6, cy + 1], to: [cx + 0.6, cy + 1], thickness: t } });
  }
  return { name: 'house of 500 walls', bounds: [-1, -1, 51, 51], start: [2.5, 2.5], goal: [47.5, 47.5], obstacles };
}

test('a 500-wall house gets its length ratio in the page once the pointer rests', async () => {
  const { page, errors } = await session.openPage();
  const h = house();
  assert.equal(h.obstacles.length, 500);
  await page.evaluate((s) => window.playground.loadScenario(s), h);
  await page.evaluate(() => window.playground.setPlanner('guided'));
  const s = await state(page);
  const m = s.result.metrics;
  assert.ok(Number.isFinite(m.shortest_length) && m.shortest_length >= Math.hypot(45, 45), `a yardstick through the doorways: ${m.shortest_length}`);
  assert.ok(Number.isFinite(m.length_ratio) && m.length_ratio >= 1 - 1e-9, `and a ratio: ${m.length_ratio}`);
  const shown = await page.locator('#outcome').getAttribute('data-ratio');
  assert.equal(Number(shown), m.length_ratio, 'the outcome line carries the ratio');
  assert.deepEqual(errors, [], 'no page errors');
});
