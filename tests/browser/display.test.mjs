// Ours: a long path is drawn through decimated display indices computed in
// the worker: points of the full path, within half a pixel of it, exact at every event.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

// S5 with traditional APF in steps of 2 mm over a 40 000-step budget: a path of about 20 000
// points (traditional oscillating gives a long one).
async function longPath(page) {
  await page.evaluate(async () => {
    await window.playground.setParam('max_iterations', 40000);
    await window.playground.setParam('step_fixed', 0.002);
    await window.playground.setParam('step_min', 0.002);
    await window.playground.setParam('step_max', 0.002);
  });
  await settle(page);
}

test('a long path is drawn through display indices that keep every event', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  await page.evaluate(() => window.playground.setPlanner('traditional'));
  await settle(page);
  assert.equal(await page.evaluate(() => window.playground.displayPath()), null, 'a short path is drawn whole');
  await longPath(page);
  const s = await page.evaluate(() => window.playground.getState());
  const n = s.result.path.length;
  assert.ok(n > 6000, `a long path (${n} points)`);
  const d = await page.evaluate(() => window.playground.displayPath());
  assert.ok(Array.isArray(d), 'a long path has display indices');
  assert.equal(d[0], 0);
  assert.equal(d[d.length - 1], n - 1);
  for (let q = 1; q < d.length; q++) assert.ok(d[q] > d[q - 1], 'display indices ascend');
  for (const e of s.result.events) assert.ok(d.includes(e.step), `event ${e.kind} at step ${e.step} is a drawn vertex`);
  const b = s.scene.bounds;
  const tol = Math.max(b[2] - b[0], b[3] - b[1]) / 2000;
  for (let q = 1; q < d.length; q++) {
    const [a, c] = [s.result.path[d[q - 1]], s.result.path[d[q]]];
    for (let i = d[q - 1] + 1; i < d[q]; i++) {
      const p = s.result.path[i];
      const ab = [c[0] - a[0], c[1] - a[1]];
      const len2 = ab[0] * ab[0] + ab[1] * ab[1];
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / len2)) : 0;
      const dist = Math.hypot(p[0] - a[0] - ab[0] * t, p[1] - a[1] - ab[1] * t);
      assert.ok(dist <= tol + 1e-9, `point ${i} is ${dist} m off the drawn polyline (tolerance ${tol})`);
    }
  }
  await page.locator('#scene').screenshot({ path: `${artifacts}/display-long-path.png` });
  console.log(`display: ${d.length} of ${n} points drawn`);
  assert.deepEqual(errors, [], 'no page errors');
});

test('while a drag moves, a long path crosses as its decimation and the full path follows on release', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  await page.evaluate(() => window.playground.setPlanner('traditional'));
  await longPath(page);
  const s0 = await page.evaluate(() => window.playground.getState());
  assert.ok(s0.result.path.length > 6000, 'a long path to start with');
  // A slow drag of an obstacle far from the path's start: sample the results that arrive.
  const o = s0.scene.obstacles[6].center;
  const a = await page.evaluate((p) => window.playground.worldToClient(p), o);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  const seen = [];
  for (let i = 1; i <= 25; i++) {
    await page.mouse.move(a[0] + 2 * i, a[1] + i);
    await page.waitForTimeout(30);
    const r = await page.evaluate(() => {
      const st = window.playground.getState();
      return st.result ? { points: st.result.path.length, decimated: st.result.decimated ?? null, steps: st.result.metrics.steps, events: st.result.events.map((e) => e.step) } : null;
    });
    if (r) seen.push(r);
  }
  await page.mouse.up();
  const slim = seen.filter((r) => r.decimated);
  assert.ok(slim.length >= 1, `results during the drag came decimated (${seen.length} results seen, ${slim.length} decimated)`);
  for (const r of slim) {
    assert.ok(r.points <= 6000 && r.points === r.decimated.length, `a decimated result has the drawn points only (${r.points})`);
    assert.equal(r.decimated[0], 0);
    assert.equal(r.decimated[r.decimated.length - 1], r.steps, 'the last drawn point is the full path\'s last');
    for (const k of r.events) assert.ok(r.decimated.includes(k), `event step ${k} is one of the drawn points`);
  }
  await settle(page);
  const s1 = await page.evaluate(() => window.playground.getState());
  assert.equal(s1.result.decimated, undefined, 'after release the full path is there');
  assert.equal(s1.result.path.length, s1.result.metrics.steps + 1, 'every point of the full path');
  assert.deepEqual(errors, [], 'no page errors');
});

// A run stuck in a trap retraces a few segments thousands of times; the map strokes each
// distinct segment once (the same pixels: a stroke covers the union of its segments).
test('a run stuck in a trap strokes its distinct segments only', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.evaluate(() => window.playground.setPlanner('traditional'));
  await settle(page);
  const r = await page.evaluate(() => {
    const st = window.playground.getState();
    const rect = document.getElementById('scene').getBoundingClientRect();
    const q = 16 * (window.devicePixelRatio || 1);
    const key = (p) => { const [x, y] = window.playground.worldToClient(p); return `${Math.round((x - rect.left) * q)},${Math.round((y - rect.top) * q)}`; };
    const keys = st.result.path.map(key);
    const distinct = new Set();
    for (let i = 1; i < keys.length; i++) distinct.add([keys[i - 1], keys[i]].sort().join(' '));
    return { segments: st.result.path.length - 1, distinct: distinct.size, drawn: window.playground.renders().at(-1).segments };
  });
  assert.ok(r.segments >= 2000 && r.distinct < r.segments / 10, `traditional APF oscillates in S3's trap: ${r.distinct} distinct of ${r.segments} segments`);
  assert.equal(r.drawn, r.distinct, `strokes each distinct segment once (${r.drawn} stroked, ${r.distinct} distinct)`);
  // A path that never retraces itself is stroked whole.
  await page.evaluate(() => window.playground.setPlanner('improved'));
  await settle(page);
  const imp = await page.evaluate(() => ({ n: window.playground.getState().result.path.length, drawn: window.playground.renders().at(-1).segments }));
  assert.equal(imp.drawn, imp.n - 1, `improved APF's path: ${imp.drawn} of ${imp.n - 1} segments stroked`);
  // The dashed Compare ghost of the traditional run skips its repeats too.
  await page.getByLabel(/Compare traditional/).check();
  await settle(page);
  const ghosts = await page.evaluate(() => window.playground.renders().at(-1).ghostSegments);
  assert.ok(ghosts > r.distinct && ghosts < r.segments / 3,
    `the ghosts stroke ${ghosts} segments (the traditional ghost alone has ${r.segments}, ${r.distinct} of them distinct)`);
  assert.deepEqual(errors, []);
  await page.context().close();
});
