// The vehicle on the page: moving obstacles replayed in playback and draggable while
// paused, the footprint, sensor range and LiDAR drawn and keyed, plans equal to the CLI's.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState, artifacts, drag, apf } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const state = (page) => settledState(page);
const hoverChart = async (page, i) => {
  await page.locator('#charts').scrollIntoViewIfNeeded();
  const box = await page.locator('#charts').boundingBox();
  await page.mouse.move(await page.evaluate((k) => window.playground.chartX(k), i), box.y + box.height / 2);
  await page.waitForFunction((k) => window.playground.playback().index === k, i);
};

test('a moving scene plans as the CLI does and replays its obstacles in playback', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's7_crossing.json');
  await page.locator('#preset-improved').click();
  const s = await state(page);
  const cli = JSON.parse(apf(['plan', 'scenarios/s7_crossing.json', '--planner', 'improved', '--format', 'json']));
  assert.equal(s.result.outcome, cli.outcome);
  assert.equal(s.result.path.length, cli.path.length, 'same number of steps as the CLI');
  s.result.path.forEach((p, i) => assert.ok(Math.hypot(p[0] - cli.path[i][0], p[1] - cli.path[i][1]) < 1e-9, `point ${i}`));
  assert.deepEqual(s.result.times.length, cli.times.length);
  // At step 20 the first disc (0.6 m/s upward from (8, 4)) is drawn where it is at that moment.
  await hoverChart(page, 20);
  const drawn = await page.evaluate(() => window.playground.drawnObstacles());
  const t = cli.times[20];
  assert.ok(Math.abs(drawn.t - t) < 1e-12, `the picture is at t = ${t}`);
  assert.ok(Math.hypot(drawn.obstacles[0].center[0] - 8, drawn.obstacles[0].center[1] - (4 + 0.6 * t)) < 1e-9,
    `disc 1 at ${drawn.obstacles[0].center}, expected (8, ${4 + 0.6 * t})`);
  const key = await page.evaluate(() => window.playground.key());
  assert.ok(key.some((l) => /^obstacle velocity \(1 s of motion\); shown at t = /.test(l)), key.join(' | '));
  await page.screenshot({ path: `${artifacts}/vehicle-s7-step20.png` });
  // Paused there, drag the disc: it follows the pointer where it is drawn.
  await page.locator('#scene').scrollIntoViewIfNeeded();
  const from = drawn.obstacles[0].center;
  const to = [from[0] - 1.5, from[1]];
  await drag(page, from, to, 8);
  await settle(page);
  const after = await page.evaluate(() => window.playground.drawnObstacles());
  assert.ok(Math.hypot(after.obstacles[0].center[0] - to[0], after.obstacles[0].center[1] - to[1]) < 0.3,
    `the dragged disc is drawn at the pointer: ${after.obstacles[0].center} vs ${to}`);
  const moved = (await state(page)).scene.obstacles[0];
  assert.ok(Math.abs(moved.center[0] - 6.5) < 1e-6 && Math.abs(moved.center[1] - 4) < 0.3, `its t = 0 position moved with it: ${moved.center}`);
  assert.deepEqual(errors, []);
  await page.context().close();
});

// Robust is time-aware; on S8 (a disc coming head-on) it plans as the CLI does and
// its playback never brings the vehicle onto a disc drawn at that moment.
test('a moving scene with robust plays back without a collision', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's8_oncoming.json');
  await page.getByRole('button', { name: 'Robust (ours)' }).click();
  await settle(page);
  const s = await state(page);
  assert.ok(s.result, 'robust plans a moving scene');
  const cli = JSON.parse(apf(['plan', 'scenarios/s8_oncoming.json', '--planner', 'robust', '--format', 'json']));
  assert.equal(s.result.outcome, 'reached');
  assert.equal(s.result.metrics.strict_success, true, 'strict success: never touched a disc at any instant');
  assert.equal(s.result.path.length, cli.path.length, 'the same plan as the CLI');
  assert.equal(await page.locator('#outcome').getAttribute('data-outcome'), 'reached');
  // The arrival against the space-time yardstick, in words and as a number.
  assert.match(await page.locator('#outcome').textContent(), /arrived at [\d.]+ s, [\d.]+x the earliest possible/);
  assert.ok(Number(await page.locator('#outcome').getAttribute('data-time-ratio')) >= 0.97);
  const r = s.params.robot_radius ?? 0;
  const n = s.result.path.length;
  for (const i of [1, Math.floor(n / 4), Math.floor(n / 2), Math.floor((3 * n) / 4), n - 1]) {
    await hoverChart(page, i);
    const drawn = await page.evaluate(() => window.playground.drawnObstacles());
    assert.ok(Math.abs(drawn.t - s.result.times[i]) < 1e-9, `the picture is at the robot's moment (${s.result.times[i]} s)`);
    const q = s.result.path[i];
    for (const o of drawn.obstacles) {
      const gap = Math.hypot(q[0] - o.center[0], q[1] - o.center[1]) - o.radius - r;
      assert.ok(gap > 0, `at step ${i} the vehicle is ${gap.toFixed(3)} m from a disc drawn at ${o.center}`);
    }
  }
  await page.screenshot({ path: `${artifacts}/vehicle-s8-robust.png` });
  // A disc on a keyframed trajectory is drawn where its keyframes put it at the robot's moment.
  await page.evaluate(() => window.playground.loadScenario({ name: 'patrol', bounds: [0, 0, 20, 20], start: [2, 10], goal: [18, 10],
    params: { robot_radius: 0.3 },
    obstacles: [{ center: [10, 4], radius: 0.8, trajectory: { keyframes: [[0, 10, 4], [4, 10, 16], [8, 10, 4]], loop: true } }] }));
  await settle(page);
  const p = await state(page);
  assert.equal(p.result.metrics.strict_success, true, 'robust crosses the patrol');
  assert.ok(p.scene.obstacles[0].trajectory.loop, 'the trajectory survives the round trip');
  await hoverChart(page, 10);
  const d = await page.evaluate(() => window.playground.drawnObstacles());
  const t = d.t % 8;
  const y = t <= 4 ? 4 + 3 * t : 16 - 3 * (t - 4);
  assert.ok(Math.abs(d.obstacles[0].center[1] - y) < 1e-9, `the patrol is drawn at y = ${d.obstacles[0].center[1]}, expected ${y} at t = ${d.t}`);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('footprint, sensor range and LiDAR are drawn, keyed and planned as the CLI does', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.locator('#preset-improved').click();
  const set = async (name, v) => { await page.locator(`#p-${name}`).fill(String(v)); await page.locator(`#p-${name}`).dispatchEvent('change'); await settle(page); };
  await set('robot_radius', 0.4);
  await set('sensor_range', 4);
  await set('lidar_beams', 90);
  await set('lidar_noise', 0.02);
  const s = await state(page);
  const cli = JSON.parse(apf(['plan', 'scenarios/s3_u_trap.json', '--planner', 'improved', '--param', 'robot_radius=0.4',
    '--param', 'sensor_range=4', '--param', 'lidar_beams=90', '--param', 'lidar_noise=0.02', '--format', 'json']));
  assert.equal(s.result.path.length, cli.path.length, 'the seeded LiDAR run replays in the page');
  s.result.path.forEach((p, i) => assert.ok(Math.hypot(p[0] - cli.path[i][0], p[1] - cli.path[i][1]) < 1e-9, `point ${i}`));
  await hoverChart(page, 15);
  const key = await page.evaluate(() => window.playground.key());
  for (const want of [/^vehicle, to scale \(robot_radius 0\.4 m\)/, /^sensor range 4 m/, /^LiDAR hits \(\d+ of 90 beams\)/]) {
    assert.ok(key.some((l) => want.test(l)), `key ${want}: ${key.join(' | ')}`);
  }
  await page.screenshot({ path: `${artifacts}/vehicle-s3-lidar.png` });
  // Clearing the range (empty box) sees everything again; a LiDAR then is refused with a reason.
  await page.locator('#p-sensor_range').fill('');
  await page.locator('#p-sensor_range').dispatchEvent('change');
  assert.match(await page.locator('#message').textContent(), /a LiDAR needs a finite sensor_range/);
  await set('lidar_beams', 0);
  await page.locator('#p-sensor_range').fill('');
  await page.locator('#p-sensor_range').dispatchEvent('change');
  await settle(page);
  assert.equal((await state(page)).params.sensor_range ?? null, null, 'unlimited again');
  await page.context().close();
});

test('a velocity typed for the selected obstacle makes it move', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  await page.locator('#scene').focus();
  await page.keyboard.press(']');
  await page.locator('#sel-vx').fill('0.5');
  await page.locator('#sel-vx').dispatchEvent('change');
  await settle(page);
  const s = await state(page);
  assert.deepEqual(s.scene.obstacles[0].velocity, [0.5, 0]);
  assert.ok(s.result.times.length === s.result.path.length, 'a moving scene: the result carries times');
  await page.locator('#sel-vx').fill('0');
  await page.locator('#sel-vx').dispatchEvent('change');
  await settle(page);
  const back = await state(page);
  assert.equal(back.scene.obstacles[0].velocity, undefined, 'stopped again');
  assert.equal(back.result.times, undefined);
  await page.context().close();
});
