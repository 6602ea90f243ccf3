// Ours: told or seen. The Jackal's laser from the page's "Told or seen"
// control, the occupancy grid the robot built as a layer, the laser's field of view at the
// robot, and a refused laser parameter that keeps the last good one.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { startSession, settle, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const GAP = JSON.parse(readFileSync(new URL('../../scenarios/worlds/barn_gap.json', import.meta.url), 'utf8'));
const state = (page) => page.evaluate(async () => { await window.playground.settled(); return window.playground.getState(); });

test('Seen plans through the Jackal\'s laser and shows the grid it built; Told gives the map back', async () => {
  const { page, errors } = await session.openPage();
  await page.evaluate((s) => window.playground.loadScenario(s), GAP);
  await page.evaluate(() => window.playground.setPlanner('robust'));
  await settle(page);
  let s = await state(page);
  assert.equal(await page.locator('#vehicle').inputValue(), 'told', 'the scene is told the map');
  assert.equal(s.result.outcome, 'reached', 'told, robust takes the 0.6 m gap');
  assert.equal(await page.evaluate(() => window.playground.seen()), null, 'no grid is drawn when told');

  await page.locator('#vehicle').selectOption('jackal');
  await settle(page);
  s = await state(page);
  assert.equal(s.params.lidar_beams, 720, 'the Jackal\'s 720 beams');
  assert.equal(s.params.lidar_fov, 270, 'over 270 degrees');
  assert.ok(s.params.lidar_grid > 0, 'robust builds a grid');
  assert.equal(s.params.sensor_range, 30, 'a 30 m laser');
  assert.ok(s.result.metrics.strict_success, `seen through the laser robust still takes the gap: ${s.result.outcome}`);
  const seen = await page.evaluate(() => window.playground.seen());
  assert.ok(seen, 'the layer draws the robot\'s grid');
  assert.ok(seen.occupied >= 10 && seen.free >= 200 && seen.discs >= 10,
    `occupied cells along the cylinders, free ones where the beams passed: ${JSON.stringify(seen)}`);
  const key = await page.evaluate(() => window.playground.key());
  assert.ok(key.some((k) => /what the robot saw/.test(k)), `the key names the grid: ${key.join(' | ')}`);
  await page.locator('#scene').screenshot({ path: `${artifacts}/seen-barn-gap.png` });

  // At the robot the laser sees only ahead: fewer hits than beams, from where it faces.
  await page.locator('#play').click();
  await page.waitForFunction(() => window.playground.playback().index > 20, null, { timeout: 20000 });
  await page.locator('#play').click();
  const hits = (await page.evaluate(() => window.playground.key())).find((k) => /LiDAR hits/.test(k));
  assert.ok(hits, 'the key counts the laser\'s hits at the robot');
  const [, n, of] = hits.match(/\((\d+) of (\d+) beams\)/).map(Number);
  assert.ok(of === 720 && n > 0 && n < 720, `some beams hit, not all: ${hits}`);

  // Told again: the same robot, the map given.
  await page.locator('#vehicle').selectOption('told');
  await settle(page);
  s = await state(page);
  assert.equal(s.params.lidar_beams, 0, 'no laser');
  assert.equal(s.params.lidar_grid, 0, 'no grid');
  assert.equal(s.params.sensor_range, null, 'sees everything');
  assert.equal(s.params.robot_radius, 0.27, 'still the Jackal\'s disc');
  assert.equal(await page.evaluate(() => window.playground.seen()), null, 'no grid once told');
  // One undo is one switch back.
  await page.evaluate(() => window.playground.undo());
  s = await state(page);
  assert.equal(s.params.lidar_beams, 720, 'undo brings the laser back');
  assert.equal(await page.locator('#vehicle').inputValue(), 'jackal', 'and the control says Seen');
  assert.deepEqual(errors, [], 'no page errors');
  await page.close();
});

test('a refused laser parameter says why and keeps the last good value', async () => {
  const { page, errors } = await session.openPage();
  await page.evaluate((s) => window.playground.loadScenario(s), GAP);
  await page.locator('#vehicle').selectOption('jackal');
  await settle(page);
  const refused = await page.evaluate(async () => {
    try { await window.playground.setParam('lidar_fov', 400); return null; } catch (e) { return String(e.message || e); }
  });
  assert.match(refused ?? '', /lidar_fov/, `the message names the parameter: ${refused}`);
  const s = await state(page);
  assert.equal(s.params.lidar_fov, 270, 'the last good field of view stays');
  assert.equal(await page.locator('#p-lidar_fov').inputValue(), '270', 'and its box shows it');
  assert.deepEqual(errors.filter((e) => !/lidar_fov/.test(e)), [], 'no page errors');
  await page.close();
});

test('among moving obstacles the LiDAR\'s tracks are drawn with their velocities; the grid is refused with its reason', async () => {
  const { page, errors } = await session.openPage();
  const s7 = JSON.parse(readFileSync(new URL('../../scenarios/s7_crossing.json', import.meta.url), 'utf8'));
  await page.evaluate((s) => window.playground.loadScenario(s), s7);
  await page.evaluate(() => window.playground.setPlanner('robust'));
  await page.evaluate(() => window.playground.setParam('sensor_range', 4));
  await page.evaluate(() => window.playground.setParam('lidar_beams', 360));
  await settle(page);
  const s = await state(page);
  assert.ok(s.result && s.result.path.length > 20, 'robust plans through the LiDAR among the moving discs');
  const mid = Math.floor(s.result.path.length / 2);
  await page.locator('#play').click();
  await page.waitForFunction((k) => window.playground.playback().index >= k, mid, { timeout: 20000 });
  await page.locator('#play').click();
  const tracks = await page.evaluate(() => window.playground.tracks());
  assert.ok(tracks && tracks.length >= 1, `the tracker's tracks are drawn: ${JSON.stringify(tracks)}`);
  assert.ok(tracks.some((t) => t.known && Math.hypot(...t.velocity) > 0.2),
    `a crossing disc's velocity is known (0.6 m/s): ${JSON.stringify(tracks)}`);
  const key = await page.evaluate(() => window.playground.key());
  assert.ok(key.some((k) => /tracked by the LiDAR/.test(k)), `the key names the tracks: ${key.join(' | ')}`);
  // The grid maps still worlds only: Seen on a moving scene says so instead of planning.
  await page.locator('#vehicle').selectOption('jackal');
  await settle(page);
  const text = await page.locator('body').innerText();
  assert.match(text, /lidar_grid/, 'the page says why robust does not plan with the grid here');
  assert.deepEqual(errors.filter((e) => !/lidar_grid/.test(e)), [], 'no page errors');
  await page.close();
});

// Ours: lesson 9's last step. Through the LiDAR the second of two walkers
// in a column is hidden behind the first: when the robot first tracks anything, every track
// sits on the first walker; the second is tracked only later.
test('a walker hidden behind another is not tracked until the robot sees past the first', async () => {
  const { page, errors } = await session.openPage();
  const scene = JSON.parse(readFileSync(new URL('../../scenarios/worlds/hidden_walker.json', import.meta.url), 'utf8'));
  await page.evaluate((s) => window.playground.loadScenario(s), scene);
  await page.evaluate(() => window.playground.setPlanner('robust'));
  for (const [k, v] of [['lidar_grid', 0], ['sensor_range', 4], ['lidar_beams', 360], ['lidar_noise', 0.01]]) {
    await page.evaluate(([n, x]) => window.playground.setParam(n, x), [k, v]);
  }
  const s = await state(page);
  assert.equal(s.result.metrics.strict_success, true, 'robust gets through (the lesson step expects it)');
  const at = async (i) => page.evaluate((k) => {
    const el = document.getElementById('scrub');
    el.value = String(k);
    el.dispatchEvent(new Event('input'));
    return { tracks: window.playground.tracks() ?? [], drawn: window.playground.drawnObstacles() };
  }, i);
  let first = null;
  let both = null;
  for (let i = 1; i < s.result.path.length; i++) {
    const { tracks, drawn } = await at(i);
    if (!tracks.length) continue;
    const near = (t, o) => Math.hypot(t.center[0] - o.center[0], t.center[1] - o.center[1]) < 0.6;
    const [w1, w2] = drawn.obstacles;
    if (!first) first = { i, onFirst: tracks.every((t) => near(t, w1)), onSecond: tracks.some((t) => near(t, w2)) };
    if (tracks.some((t) => near(t, w2))) { both = i; break; }
  }
  assert.ok(first, 'the robot tracks the walkers at some moment');
  assert.deepEqual({ onFirst: first.onFirst, onSecond: first.onSecond }, { onFirst: true, onSecond: false },
    `when the robot first tracks anything (step ${first.i}), every track sits on the first walker`);
  assert.ok(both && both > first.i + 5, `the second walker is tracked only later (step ${both}, first tracks at step ${first.i})`);
  assert.deepEqual(errors, []);
  await page.close();
});
