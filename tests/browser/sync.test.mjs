// Ours: the two workers hold the scene and receive the page's edits,
// not the scene; the plan they give after any run of edits is the plan of the whole scene
// uploaded afresh, to the bit.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState, drag } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

// The page's plan against a World made from the page's scene text on the main thread.
async function freshPlan(page) {
  return page.evaluate(async () => {
    const { World } = await import('./pkg/apf.js');
    const st = window.playground.getState();
    const w = new World(JSON.stringify(st.scene));
    w.setToggles(st.improvements);
    // Above the live yardstick's 400 obstacles the page's resting plan carries the yardstick
    // up to 1000: the fresh plan asks for the same.
    const { makeReader } = await import('./js/flat.js');
    const { flatLayout } = await import('./pkg/apf.js');
    const n = st.scene.obstacles.length;
    const r = n > 400 && n <= 1000 ? makeReader(flatLayout())(w.planFlat(1000)) : w.planPacked();
    w.free();
    const flat = st.result.path.flat();
    const strip = (m) => ({ ...m, time_ms: 0 });
    return {
      samePath: flat.length === r.path.length && flat.every((v, i) => Object.is(v, r.path[i])),
      sameSteps: st.result.steps.length === r.steps.length && st.result.steps.every((v, i) => Object.is(v, r.steps[i])),
      events: [JSON.stringify(st.result.events), JSON.stringify(r.events)],
      metrics: [JSON.stringify(strip(st.result.metrics)), JSON.stringify(strip(r.metrics))],
      outcome: [st.result.outcome, r.outcome],
      points: r.path.length >> 1,
      firstDiff: flat.findIndex((v, i) => !Object.is(v, r.path[i])),
      lens: [flat.length, r.path.length],
      scene: JSON.stringify(st.scene),
    };
  });
}

function assertSame(f, what) {
  assert.ok(f.points > 1, `${what}: a plan`);
  assert.equal(f.outcome[0], f.outcome[1], `${what}: the same outcome as a full upload`);
  assert.ok(f.samePath, `${what}: the path equals a full upload's to the bit (first difference at ${f.firstDiff} of ${f.lens}; ${f.outcome}; ${f.metrics.join(' vs ')})`);
  assert.ok(f.sameSteps, `${what}: the steps equal a full upload's`);
  assert.equal(f.events[0], f.events[1], `${what}: the same events`);
  assert.equal(f.metrics[0], f.metrics[1], `${what}: the same metrics (the yardstick included)`);
}

test('after drags, an added, resized and deleted obstacle and parameter edits, the workers plan as a full upload does', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  let st = await settledState(page);
  const s0 = await page.evaluate(() => window.playground.pipeline().sync);
  // A drag of an obstacle, then of the goal, with the real mouse.
  await drag(page, st.scene.obstacles[3].center, [st.scene.obstacles[3].center[0] + 1.2, st.scene.obstacles[3].center[1] - 0.7], 15);
  await settle(page);
  assertSame(await freshPlan(page), 'after an obstacle drag');
  st = await settledState(page);
  await drag(page, st.scene.goal, [st.scene.goal[0] - 0.8, st.scene.goal[1] + 0.5], 8);
  await settle(page);
  assertSame(await freshPlan(page), 'after a goal drag');
  // Add one by double-click on empty map, resize it with the wheel, delete another with the key.
  const empty = await page.evaluate(() => {
    const s = window.playground.getState().scene;
    const [x0, y0, x1, y1] = s.bounds;
    for (let k = 0; k < 400; k++) {
      const p = [x0 + (x1 - x0) * ((k * 37) % 100) / 100, y0 + (y1 - y0) * ((k * 61) % 100) / 100];
      const free = s.obstacles.every((o) => Math.hypot(p[0] - o.center[0], p[1] - o.center[1]) > o.radius + 1.5)
        && Math.hypot(p[0] - s.start[0], p[1] - s.start[1]) > 2 && Math.hypot(p[0] - s.goal[0], p[1] - s.goal[1]) > 2;
      if (free) return p;
    }
    return null;
  });
  assert.ok(empty, 'an empty spot on the map');
  const c = await page.evaluate((p) => window.playground.worldToClient(p), empty);
  const n0 = st.scene.obstacles.length;
  await page.mouse.dblclick(c[0], c[1]);
  await settle(page);
  assert.equal((await settledState(page)).scene.obstacles.length, n0 + 1, 'a double-click added an obstacle');
  await page.mouse.move(c[0], c[1]);
  await page.mouse.wheel(0, -100);
  await settle(page);
  assertSame(await freshPlan(page), 'after adding and resizing an obstacle');
  const first = (await settledState(page)).scene.obstacles[0].center;
  const f = await page.evaluate((p) => window.playground.worldToClient(p), first);
  await page.mouse.click(f[0], f[1]);
  await page.keyboard.press('Delete');
  await settle(page);
  assert.equal((await settledState(page)).scene.obstacles.length, n0, 'Delete removed the selected obstacle');
  await page.evaluate(() => window.playground.setParam('k_rep', 140));
  await page.evaluate(() => window.playground.setParam('rho0', 2.2));
  await settle(page);
  assertSame(await freshPlan(page), 'after deleting an obstacle and two parameter edits');
  // Undo goes as the whole scene (a load); the plan still matches.
  await page.evaluate(() => window.playground.undo());
  assertSame(await freshPlan(page), 'after an undo');
  const s1 = await page.evaluate(() => window.playground.pipeline().sync);
  assert.ok(s1.edits - s0.edits >= 10, `the workers were sent edits, not scenes (${s1.edits - s0.edits} edit messages)`);
  assert.ok(s1.loads - s0.loads <= 6, `the whole scene went only after the undo or a worker restart (${s1.loads - s0.loads} times)`);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('a 1000-disc drag sends a few numbers per move and plans as a full upload', async () => {
  const { page, errors } = await session.openPage();
  await page.evaluate(() => {
    let x = 99;
    const rnd = () => { x = (x * 1103515245 + 12345) % 2147483648; return x / 2147483648; };
    const obstacles = [];
    while (obstacles.length < 1000) {
      const c = [rnd() * 30, rnd() * 30];
      if (Math.hypot(c[0] - 1, c[1] - 1) > 1.5 && Math.hypot(c[0] - 28, c[1] - 28) > 1.5) obstacles.push({ center: c, radius: 0.1 });
    }
    return window.playground.loadScenario({ name: 'cloud 1000', bounds: [0, 0, 30, 30], start: [1, 1], goal: [28, 28], obstacles });
  });
  const st = await settledState(page);
  const p0 = await page.evaluate(() => window.playground.pipeline());
  const s0 = p0.sync;
  const o = st.scene.obstacles[10].center;
  await drag(page, o, [o[0] + 0.9, o[1] + 0.4], 20);
  await settle(page);
  const p1 = await page.evaluate(() => window.playground.pipeline());
  const s1 = p1.sync;
  assert.ok(s1.edits - s0.edits >= 5, `the drag went as edits (${s1.edits - s0.edits})`);
  // The scene text crosses only to a worker that starts afresh: one restarted because its
  // plan was superseded (on a busy machine plans take longer, so some are). Every other
  // message of the drag is edits.
  const restarts = (p1.restarts - p0.restarts) + (p1.fieldRestarts - p0.fieldRestarts);
  assert.ok(s1.loads - s0.loads <= restarts,
    `no scene text crossed during the drag except to restarted workers: ${s1.loads - s0.loads} loads, ${restarts} restarts`);
  assertSame(await freshPlan(page), 'after a drag among 1000 discs');
  assert.deepEqual(errors, []);
  await page.context().close();
});
