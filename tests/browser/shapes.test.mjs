// Ours: boxes, walls and polygons on the page: drawn where they are, picked and
// dragged like discs, planned around by every planner with the same yardstick as the CLI.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, settle, drag, artifacts, pixelAt } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const ROOM = {
  name: 'room with a doorway',
  bounds: [0, 0, 20, 20],
  start: [2, 2],
  goal: [18, 18],
  obstacles: [
    { wall: { from: [0, 10], to: [8, 10], thickness: 0.2 } },
    { wall: { from: [10, 10], to: [20, 10], thickness: 0.2 } },
    { box: { center: [5, 5], size: [2, 1], yaw: 0.5 } },
    { polygon: [[12, 13], [15, 13], [15, 16], [14, 14]] },
    { center: [15, 5], radius: 1 },
  ],
};


const dark = (px) => px[0] < 90 && px[1] < 90 && px[2] < 100;

test('walls, a box and a polygon are drawn where they are and planned around', async () => {
  const { page, errors } = await session.openPage();
  await page.evaluate((s) => window.playground.loadScenario(s), ROOM);
  await settle(page);
  await page.evaluate(() => { window.scrollTo(0, 0); });
  // Heat map off, so the obstacles' fill is what is read.
  await page.locator('#l-heat').uncheck();
  await settle(page);
  for (const w of [[4, 10], [15, 10], [5, 5], [14.5, 13.5], [15, 5]]) {
    assert.ok(dark(await pixelAt(page, w)), `an obstacle is drawn at ${w}`);
  }
  for (const w of [[9, 10], [5, 7.5], [13, 15]]) {
    assert.ok(!dark(await pixelAt(page, w)), `nothing is drawn at ${w} (the doorway, the free room, the polygon's notch)`);
  }
  const yard = await page.evaluate(() => window.playground.yardstick());
  assert.ok(yard > 22.7 && yard < 23.5, `the shortest way goes through the doorway: ${yard} m`);
  const s = await page.evaluate(() => window.playground.getState());
  assert.ok(s.scene.obstacles[2].box, 'the box stays a box in the scene');
  await page.locator('#scene').screenshot({ path: `${artifacts}/shapes-room.png` });
  assert.deepEqual(errors, [], 'no page errors');
});

test('a box is selected and dragged by its body; the wheel over it zooms instead of resizing', async () => {
  const { page, errors } = await session.openPage();
  await page.evaluate((s) => window.playground.loadScenario(s), ROOM);
  await settle(page);
  await page.evaluate(() => { window.scrollTo(0, 0); });
  // Grab the box near a corner of its body (not its anchor) and move it 2 m right.
  await drag(page, [5.5, 5.2], [7.5, 5.2]);
  await settle(page);
  const s = await page.evaluate(() => window.playground.getState());
  const c = s.scene.obstacles[2].box.center;
  assert.ok(Math.abs(c[0] - 7) < 0.15 && Math.abs(c[1] - 5) < 0.15, `the box moved with the pointer to about (7, 5): ${c}`);
  assert.equal(s.scene.obstacles[2].box.yaw, 0.5, 'its turn is kept');
  const text = await page.locator('#selection').textContent();
  assert.match(text, /a box/, `the selection names the kind: ${text}`);
  assert.equal(await page.locator('#sel-radius').isDisabled(), true, 'the radius box is off for a shape');
  // The wheel over the wall: the map zooms; no error.
  const w = await page.evaluate(() => window.playground.worldToClient([4, 10]));
  await page.mouse.move(w[0], w[1]);
  await page.mouse.wheel(0, -200);
  await settle(page);
  const zoom = await page.evaluate(() => window.playground.zoom());
  assert.ok(zoom && zoom.k > 1, `the wheel over a wall zooms the map: ${JSON.stringify(zoom)}`);
  const again = await page.evaluate(() => window.playground.getState());
  assert.deepEqual(again.scene.obstacles[0], ROOM.obstacles[0], 'the wall is unchanged');
  assert.deepEqual(errors, [], 'no page errors');
});

test('a Moving AI map and a ROS map open from Import or a drop on the map, as exact polygons', async () => {
  const { page, errors } = await session.openPage();
  await settle(page);
  // A 6 x 4 map with a wall; Import takes .map files.
  const map = 'type octile\nheight 4\nwidth 6\nmap\n..@...\n..@...\n..@...\n......\n';
  await page.locator('#import').setInputFiles({ name: 'wall.map', mimeType: 'text/plain', buffer: Buffer.from(map) });
  await page.waitForFunction(() => window.playground.getState().scene.name === 'wall');
  await settle(page);
  let s = await page.evaluate(() => window.playground.getState());
  assert.deepEqual(s.scene.bounds, [0, 0, 6, 4], 'the grid is the bounds');
  assert.equal(s.scene.obstacles.length, 1, 'three cells are one polygon');
  assert.equal(s.scene.obstacles[0].polygon.length, 4, `a rectangle: ${JSON.stringify(s.scene.obstacles[0])}`);
  assert.deepEqual([s.scene.start, s.scene.goal], [[0.5, 0.5], [5.5, 3.5]], 'start and goal on the first and the last free cell');
  // A ROS map (YAML + PGM) dropped on the map together.
  const yaml = 'image: room.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n';
  const pgm = [...Buffer.from('P5\n4 2\n255\n'), 254, 0, 0, 254, 254, 254, 254, 254];
  const drop = async (files) => page.evaluate(async (files) => {
    const dt = new DataTransfer();
    for (const f of files) dt.items.add(new File([new Uint8Array(f.bytes)], f.name));
    const target = document.getElementById('scene');
    target.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, files);
  await drop([{ name: 'room.yaml', bytes: [...Buffer.from(yaml)] }, { name: 'room.pgm', bytes: pgm }]);
  await page.waitForFunction(() => window.playground.getState().scene.name === 'room');
  await settle(page);
  s = await page.evaluate(() => window.playground.getState());
  assert.deepEqual(s.scene.bounds, [1, 2, 3, 3], 'origin and resolution place the map');
  // The image's top row (y 2.5..3) has two black pixels: the cells x 1.5..2.5.
  assert.deepEqual(s.scene.obstacles.map((o) => o.polygon), [[[1.5, 2.5], [2.5, 2.5], [2.5, 3], [1.5, 3]]]);
  // A YAML without its image: a message, the scene unchanged.
  await drop([{ name: 'alone.yaml', bytes: [...Buffer.from(yaml)] }]);
  await page.waitForFunction(() => /room\.pgm/.test(document.body.textContent) && /together/.test(document.body.textContent));
  assert.equal((await page.evaluate(() => window.playground.getState())).scene.name, 'room', 'the scene is unchanged');
  assert.deepEqual(errors, [], 'no page errors');
});
