// The page never freezes: planning in the worker, superseded results dropped, Cancel, the
// full-resolution heat map against the native sampler, and the Robustness panel against
// `apf robustness` (headless Chromium, real pointer events).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync, readFileSync } from 'node:fs';
import os, { tmpdir } from 'node:os';
import { startSession, selectScenario, settle, settledState, artifacts, apf } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });


async function setParam(page, name, value) {
  await page.locator(`#p-${name}`).fill(String(value));
  await page.locator(`#p-${name}`).dispatchEvent('change');
}

async function observeLongTasks(page) {
  await page.evaluate(() => {
    window.__longTasks = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longTasks.push(e.duration); })
      .observe({ type: 'longtask', buffered: false });
  });
}

// Press at `from`, make `moves` mouse moves (each followed by `frames` animation frames) and
// release; resolves to the milliseconds the moves took. Chromium acknowledges a move once the
// page has handled it, at its next frame, so `frames = 0` drives the moves as fast as the page
// takes them (a mouse sending a move every frame). `hover: true` moves without pressing.
async function dragMoves(page, from, moves, frames = 1, { hover = false, amp = 1 } = {}) {
  const a = await page.evaluate((p) => window.playground.worldToClient(p), from);
  await page.mouse.move(a[0], a[1]);
  if (!hover) await page.mouse.down();
  const t0 = Date.now();
  for (let i = 1; i <= moves; i++) {
    await page.mouse.move(a[0] + 60 * amp * Math.sin(i / 7), a[1] + 40 * amp * Math.sin(i / 11));
    for (let f = 0; f < frames; f++) await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  const ms = Date.now() - t0;
  if (!hover) await page.mouse.up();
  return ms;
}

test('the hook appears only once the first plan is on screen', async () => {
  const { page, errors } = await session.openPage();
  const s = await page.evaluate(() => ({ st: window.playground.getState(), ready: document.body.dataset.ready }));
  assert.equal(s.ready, 'true');
  assert.ok(s.st.result && s.st.result.path.length > 1, 'getState() has a plan as soon as the hook exists');
  assert.equal(s.st.pending, false);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('a 60-move drag with max_iterations = 10^6 plans nothing on the main thread, follows every move and never shows a stale path', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.getByRole('button', { name: 'Traditional' }).click();
  await setParam(page, 'max_iterations', 1000000);
  await settle(page); // about a second of planning in the worker
  const st = await settledState(page);
  assert.equal(st.params.max_iterations, 1000000);
  assert.equal(st.result.outcome, 'max_iterations', 'traditional APF stays in the U-trap');
  await observeLongTasks(page);
  // Count every plan made on the main thread: the page's own module instance of the wasm
  // bindings (the same URL, so the same module) with its planning methods wrapped.
  await page.evaluate(async () => {
    const { World } = await import('/pkg/apf.js');
    window.__mainPlans = 0;
    for (const m of ['plan', 'planPacked', 'planFlat', 'planWith', 'planWithPacked', 'planWithFlat', 'planRrt', 'pathArray', 'stepsArray']) {
      const f = World.prototype[m];
      World.prototype[m] = function (...args) { window.__mainPlans += 1; return f.apply(this, args); };
    }
  });
  const before = await page.evaluate(() => window.playground.pipeline());
  const from = st.scene.obstacles[0].center;
  const t0 = Date.now();
  await dragMoves(page, from, 60);
  const dragMs = Date.now() - t0;
  // Where the last of the 60 moves put the pointer, in world coordinates.
  const lastMove = await page.evaluate(([p, dx, dy]) => {
    const a = window.playground.worldToClient(p);
    const b = window.playground.worldToClient([p[0] + 1, p[1] + 1]);
    return [p[0] + dx / (b[0] - a[0]), p[1] + dy / (b[1] - a[1])];
  }, [from, 60 * Math.sin(60 / 7), 40 * Math.sin(60 / 11)]);
  // Right after the drag the new plan is still running: the page says so and shows no path.
  const mid = await page.evaluate(() => ({ shown: document.body.dataset.pathShown, outcome: document.getElementById('outcome').dataset.outcome,
    result: window.playground.getState().result }));
  const longTasks = await page.evaluate(() => window.__longTasks);
  const mainPlans = await page.evaluate(() => window.__mainPlans);
  const moved = (await page.evaluate(() => window.playground.getState())).scene.obstacles[0].center;
  const after = await page.evaluate(() => window.playground.pipeline());
  await settle(page);
  const renders = await page.evaluate(() => window.playground.renders());
  for (const r of renders) {
    for (const k of ['path', 'heat', 'rrt']) {
      assert.ok(r[k] === null || r[k] === r.version, `a ${k} of version ${r[k]} was drawn with scene version ${r.version}`);
    }
  }
  console.log(`10^6 budget drag: ${dragMs} ms for 60 moves, long tasks ${JSON.stringify(longTasks)}, worker restarts ${after.restarts - before.restarts}, plans deferred ${after.deferred - before.deferred}, dropped ${after.dropped - before.dropped}`);
  // What keeps the page fluid, asserted as behaviour (the milliseconds and the long tasks are
  // figures of `make bench-frames`, printed above, never asserted: a busy machine must not
  // fail the suite). A single plan of this budget takes over a second: none runs on the main
  // thread, and the drag is never held up waiting for one: the disc is where the last move
  // put the pointer while its plan is still pending.
  assert.equal(mainPlans, 0, 'no plan is made on the main thread (every plan runs in the worker)');
  for (let k = 0; k < 2; k++) {
    assert.ok(Math.abs(moved[k] - lastMove[k]) < 0.1,
      `the disc follows every move of the drag, its plan pending: at ${moved}, the last move pointed at ${lastMove}`);
  }
  // A plan of this budget is not started while the drag moves (it would be superseded by the
  // next move); the one running when the drag began is stopped.
  assert.ok(after.deferred > before.deferred, `slow plans were not started during the drag (${after.deferred - before.deferred} deferred)`);
  assert.ok(after.restarts >= before.restarts);
  assert.equal(mid.shown, 'false', 'no path drawn while the plan for the moved obstacle is pending');
  assert.equal(mid.outcome, 'pending');
  assert.equal(mid.result, null, 'getState() has no result for a scene that is still being planned');
  const final = await settledState(page);
  assert.ok(final.result, 'the last scene of the drag gets its plan');
  // While the pointer still moves, the outcome line says the plan waits (nothing runs). The
  // pointer counts as resting 60 ms after its last move, and on a busy machine the driver's
  // moves can be further apart than that: the moves are sent from inside the page, one right
  // after another as a fast mouse sends them, and the line is read while the drag moves.
  const b = await page.evaluate((p) => window.playground.worldToClient(p), final.scene.obstacles[0].center);
  await page.mouse.move(b[0], b[1]);
  await page.mouse.down();
  const waiting = await page.evaluate(([x, y]) => {
    const c = document.getElementById('scene');
    for (let i = 1; i <= 8; i++) {
      c.dispatchEvent(new PointerEvent('pointermove', { clientX: x + 3 * i, clientY: y, pointerId: 1, pointerType: 'mouse', buttons: 1, bubbles: true, cancelable: true }));
    }
    return document.getElementById('outcome').textContent;
  }, b);
  await page.mouse.up();
  await settle(page);
  assert.match(waiting, /^Planning waits while you drag: the last plan took \d+\.\d s/, `the pending line during the drag: ${waiting}`);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('Cancel stops a long plan at once and Replan starts it again', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.getByRole('button', { name: 'Traditional' }).click();
  await settle(page);
  assert.equal(await page.getByRole('button', { name: 'Cancel planning' }).isVisible(), false, 'no Cancel while nothing runs');
  assert.equal(await page.getByRole('button', { name: 'Replan' }).isVisible(), false, 'no Replan while nothing was cancelled');
  await setParam(page, 'max_iterations', 1000000);
  await page.getByRole('button', { name: 'Cancel planning' }).waitFor({ state: 'visible', timeout: 5000 });
  const restarts = (await page.evaluate(() => window.playground.pipeline())).restarts;
  await page.getByRole('button', { name: 'Cancel planning' }).click();
  await settle(page);
  assert.equal(await page.locator('#outcome').getAttribute('data-outcome'), 'cancelled');
  assert.match(await page.locator('#outcome').textContent(), /Planning cancelled/);
  assert.equal(await page.evaluate(() => document.body.dataset.pathShown), 'false');
  // Cancel restarts the plan worker (at least once: on a busy machine a superseded job may
  // have restarted it too).
  assert.ok((await page.evaluate(() => window.playground.pipeline())).restarts >= restarts + 1, 'Cancel stopped the worker');
  // The page answers right away: a smaller budget plans normally.
  await setParam(page, 'max_iterations', 3000);
  const s = await settledState(page);
  assert.equal(s.result.outcome, 'max_iterations');
  assert.equal(s.result.metrics.steps, 3000);
  assert.equal(await page.getByRole('button', { name: 'Cancel planning' }).isVisible(), false, 'Cancel hides again');
  assert.equal(await page.getByRole('button', { name: 'Replan' }).isVisible(), false, 'Replan hides once replanned');
  // Replan after another cancel.
  await setParam(page, 'max_iterations', 1000000);
  await page.getByRole('button', { name: 'Cancel planning' }).waitFor({ state: 'visible', timeout: 5000 });
  await page.getByRole('button', { name: 'Cancel planning' }).click();
  await page.getByRole('button', { name: 'Replan' }).click();
  assert.equal((await settledState(page)).result.metrics.steps, 1000000);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('the heat map is painted at full resolution and matches the native field sampler', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  for (const kind of ['improved', 'traditional']) {
    await page.getByLabel('Heat map field').selectOption(kind);
    await settle(page);
    const size = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const r = c.getBoundingClientRect();
      return { w: r.width * devicePixelRatio, h: r.height * devicePixelRatio };
    });
    const cells = [];
    for (let k = 0; k < 40; k++) cells.push([Math.floor((k * 97) % 400), Math.floor((k * 61) % 400)]);
    const heat = await page.evaluate((c) => window.playground.heatPixels(c), cells);
    assert.ok(heat, 'a heat map for the scene on screen');
    assert.ok(Math.max(heat.nx, heat.ny) === 512 || Math.max(heat.nx, heat.ny) >= Math.min(size.w, size.h) - 30,
      `full resolution: ${heat.nx}x${heat.ny} for a ${size.w}x${size.h} canvas`);
    const native = JSON.parse(apf(['field', 'scenarios/s5_complex.json', '--nx', String(heat.nx), '--ny', String(heat.ny), '--field', kind]));
    // The colour the native potential gets on the page's own scale (log ramp, heatmap.rs).
    const colour = (u) => {
      const t = Math.min(1, Math.max(0, Math.log1p(Math.max(0, u - heat.min)) / Math.log1p(heat.max - heat.min)));
      const x = t * 5; const i = Math.min(4, Math.floor(x)); const f = x - i;
      const S = [[68, 1, 84], [65, 68, 135], [42, 120, 142], [34, 168, 132], [122, 209, 81], [253, 231, 37]];
      return S[i].map((v, c) => Math.round(v + (S[i + 1][c] - v) * f));
    };
    cells.forEach(([i, j], k) => {
      if (i >= heat.nx || j >= heat.ny) return;
      const u = native.potential[j * heat.nx + i];
      if (u === null) return;
      const want = colour(u);
      const got = heat.pixels[k];
      for (let c = 0; c < 3; c++) {
        assert.ok(Math.abs(got[c] - want[c]) <= 2, `${kind} pixel (${i}, ${j}): painted ${got.slice(0, 3)}, native potential ${u} gives ${want}`);
      }
      assert.equal(got[3], 255);
    });
  }
  // While a drag moves the field is coarser (256 px); once the pointer rests, still held,
  // the full-resolution picture is back within 100 ms.
  const o = (await settledState(page)).scene.obstacles[2].center;
  const a = await page.evaluate((p) => window.playground.worldToClient(p), o);
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) {
    await page.mouse.move(a[0] + 3 * i, a[1] + 2 * i);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  }
  const coarse = await page.evaluate(() => window.playground.pipeline().heat);
  // Refined once the pointer rests (about 100 ms on an idle machine; the wait is generous so a
  // busy machine does not fail the suite), the button still held.
  await page.waitForFunction(() => ((h) => !!h && Math.max(h.nx, h.ny) > 256)(window.playground.pipeline().heat),
    null, { timeout: 20000 }).catch(() => {});
  const fine = await page.evaluate(() => window.playground.pipeline().heat);
  await page.mouse.up();
  assert.ok(Math.max(coarse.nx, coarse.ny) <= 256, `coarse while moving: ${coarse.nx}x${coarse.ny}`);
  assert.ok(Math.max(fine.nx, fine.ny) > 256, `refined once the pointer rests, still held: ${fine.nx}x${fine.ny}`);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('the Robustness panel gives the numbers of apf robustness for the same seeds', async () => {
  const { page, errors } = await session.openPage();
  const cli = JSON.parse(apf(['robustness', '--fields', '6', '--seed', '4', '--noise-trials', '1', '--clutter-fields', '3',
    '--densities', '0.02,0.04', '--format', 'json']));
  const table = (name) => cli.find((t) => t.name === name).rows;
  const run = async (kind, densities) => {
    await page.getByLabel('Scenes', { exact: true }).selectOption(kind);
    await page.getByLabel('Scenes (per density)').fill(kind === 'random' ? '6' : '3');
    await page.getByLabel('First seed').fill('4');
    if (densities) await page.getByLabel(/Densities/).fill(densities);
    await page.getByRole('button', { name: 'Run sweep' }).click();
    await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
    return page.evaluate(() => [...document.querySelectorAll('#sweep-table tbody tr[data-planner]')].map((tr) => ({
      planner: tr.dataset.planner, density: tr.dataset.density,
      cells: Object.fromEntries([...tr.children].map((td) => [td.dataset.col, td.firstChild ? td.firstChild.textContent : ''])),
      ci: tr.querySelector('[data-col="ci"]')?.textContent })));
  };
  const random = await run('random');
  const names = { traditional: 'Traditional APF', improved: 'Improved APF', rrt: 'RRT' };
  for (const [planner, label] of Object.entries(names)) {
    const row = random.find((r) => r.planner === planner);
    const want = table('robustness_random').find((r) => r.planner === label);
    assert.equal(Number(row.cells.paper), want.reached, `random fields, ${planner}: reached ${row.cells.paper} vs CLI ${want.reached}`);
  }
  // Down from the sweep to one run (ours): a row's button opens its first failure
  // with its planner, the same scene the trial planned, and it fails there as it did.
  const trad = page.locator('#sweep-table tbody tr[data-planner="traditional"] button.see-it');
  const label = await trad.textContent();
  await trad.click();
  await page.waitForFunction(() => document.body.dataset.opened && window.playground.getState().result);
  await settle(page);
  const opened = await page.evaluate(() => window.playground.getState());
  assert.match(opened.scene.name, /^Robustness sweep: random field \d+ \(seed \d+\)$/, opened.scene.name);
  assert.equal(opened.improvements.subgoal, false, 'with the row\'s planner (traditional)');
  const scenePath = `${tmpdir()}/apf-sweep-scene-${process.pid}.json`;
  writeFileSync(scenePath, JSON.stringify(opened.scene));
  const cliRun = JSON.parse(apf(['plan', scenePath, '--planner', 'traditional', '--format', 'json'], { ok: [0, 1] }));
  assert.equal(opened.result.metrics.strict_success, cliRun.metrics.strict_success, 'the page plans the opened scene as the CLI does');
  if (/^fail/.test(label)) assert.equal(opened.result.metrics.strict_success, false, `the row's failure fails on screen too (${label})`);
  const dens = await run('density', '0.02,0.04');
  await page.locator('#sweep-chart').screenshot({ path: `${artifacts}/sweep-chart.png` });
  const rows = table('robustness_density');
  assert.equal(dens.length, rows.length, 'one row per density and planner');
  dens.forEach((r, k) => {
    const want = rows[k];
    assert.equal(Number(r.density), want.density);
    assert.equal(r.cells.planner, want.planner);
    assert.equal(r.cells.solvable, `${want.reachable}/${want.fields}`, `${r.planner} at ${r.density}: reachable`);
    assert.match(r.cells.strict, new RegExp(`^${want.successes} \\(`), `${r.planner} at ${r.density}: strict successes`);
    assert.equal(r.ci, `${want.ci95}%`);
    const med = want.ratio_median === null ? '—' : want.ratio_median.toFixed(2);
    assert.equal(r.cells.ratio, med, `${r.planner} at ${r.density}: ratio median`);
  });
  // Export, cancel and bad input.
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export CSV' }).click()]);
  const path = `${tmpdir()}/apf-robustness-${process.pid}.csv`;
  await download.saveAs(path);
  const csv = readFileSync(path, 'utf8');
  assert.match(csv, /^# apf robustness equivalent: density scenes, 3 per density from seed 4/);
  assert.equal(csv.trim().split('\n').length, 2 + rows.length, 'comment, header and one line per row');
  await page.getByLabel('Scenes (per density)').fill('500');
  await page.getByRole('button', { name: 'Run sweep' }).click();
  await page.waitForFunction(() => /of \d+ scenes/.test(document.getElementById('sweep-status').textContent));
  await page.getByRole('button', { name: 'Cancel' , exact: true }).click();
  assert.equal(await page.evaluate(() => document.body.dataset.sweep), 'cancelled');
  await page.getByLabel('Scenes (per density)').fill('0');
  await page.getByRole('button', { name: 'Run sweep' }).click();
  assert.match(await page.locator('#message').textContent(), /scenes must be a whole number from 1 to 10000/);
  assert.deepEqual(errors, []);
  await page.context().close();
});

// Ours: the sweep on a pool of workers gives one worker's rows exactly; the
// times of both are figures for docs/playground.md (`APF_POOL_SCENES=300` for the 300 scenes).
test('the Robustness sweep on a pool of workers gives one worker\'s rows, to the digit', async () => {
  const scenes = Number(process.env.APF_POOL_SCENES ?? 24);
  const sweep = async (workers) => {
    const { page, errors } = await session.openPage({ url: `${session.base}?sweepWorkers=${workers}` });
    await page.getByLabel('Scenes', { exact: true }).selectOption('density');
    await page.getByLabel('Scenes (per density)').fill(String(scenes / 3));
    await page.getByLabel('First seed').fill('7');
    const t0 = Date.now();
    await page.getByRole('button', { name: 'Run sweep' }).click();
    await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 600000 });
    const ms = Date.now() - t0;
    const status = await page.locator('#sweep-status').textContent();
    const rows = await page.evaluate(() => document.getElementById('sweep-table').querySelector('tbody').innerText);
    assert.deepEqual(errors, []);
    await page.context().close();
    return { ms, status, rows };
  };
  const one = await sweep(1);
  const two = await sweep(2);
  assert.match(one.status, /\(1 worker\)/, one.status);
  assert.match(two.status, /\(2 workers\)/, two.status);
  assert.equal(two.rows, one.rows, 'two workers give the table of one, cell for cell');
  const report = { scenes, one_worker_ms: one.ms, two_workers_ms: two.ms, speedup: +(one.ms / two.ms).toFixed(2) };
  writeFileSync(`${artifacts}/sweep-pool.json`, JSON.stringify(report, null, 2));
  console.log(`sweep pool: ${JSON.stringify(report)}`);
});

// One run of the frame-budget benchmark on a fresh page: medians over the drags' frames.
async function frameBudgetRun() {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  const st = await settledState(page);
  await observeLongTasks(page);
  const n0 = (await page.evaluate(() => window.playground.timings())).length;
  await dragMoves(page, st.scene.obstacles[4].center, 60);
  await settle(page);
  const all = (await page.evaluate(() => window.playground.timings())).slice(n0);
  const t = all.filter((x) => x.dragging);
  const pick = (list, k) => (list.length ? +median(list.map((x) => x[k])).toFixed(2) : null);
  const report = { s5_drag: { frames: t.length, latency_ms: pick(t, 'latency'), plan_ms: pick(t, 'plan'), field_ms: pick(t, 'field'),
    draw_ms: pick(t, 'draw'), worker_ms: pick(t, 'worker') }, clouds: {} };
  assert.ok(t.length >= 20, `expected replans during the drag, got ${t.length}`);
  report.drag_long_tasks = await page.evaluate(() => window.__longTasks.splice(0));
  for (const n of [100, 300, 1000]) {
    await page.evaluate((n) => {
      let x = 12345;
      const rnd = () => { x = (x * 1103515245 + 12345) % 2147483648; return x / 2147483648; };
      const obstacles = [];
      while (obstacles.length < n) {
        const c = [rnd() * 30, rnd() * 30];
        if (Math.hypot(c[0] - 1, c[1] - 1) > 1.5 && Math.hypot(c[0] - 28, c[1] - 28) > 1.5) obstacles.push({ center: c, radius: 0.1 });
      }
      return window.playground.loadScenario({ name: `cloud ${n}`, bounds: [0, 0, 30, 30], start: [1, 1], goal: [28, 28], obstacles });
    }, n);
    const c0 = (await settledState(page)).scene.obstacles[0].center;
    const s0 = (await page.evaluate(() => window.playground.timings())).length;
    // Long tasks are counted while dragging (loading a 1000-disc scene is a one-off).
    await page.waitForTimeout(100);
    await page.evaluate(() => { window.__longTasks.length = 0; });
    await dragMoves(page, c0, 30);
    await settle(page);
    report.drag_long_tasks.push(...await page.evaluate(() => window.__longTasks.splice(0)));
    const tt = (await page.evaluate(() => window.playground.timings())).slice(s0).filter((x) => x.dragging);
    report.clouds[n] = { frames: tt.length, latency_ms: pick(tt, 'latency'), plan_ms: pick(tt, 'plan'), field_ms: pick(tt, 'field'), draw_ms: pick(tt, 'draw') };
  }
  // Ours: a 1000-shape cloud (turned boxes, walls and triangles) with one box
  // dragged, and a 512 x 512 grid map (rooms of 32 cells with doorways and blocks in them,
  // opened from Import as a user does) with its start dragged.
  await page.evaluate(() => {
    let x = 777;
    const rnd = () => { x = (x * 1103515245 + 12345) % 2147483648; return x / 2147483648; };
    const obstacles = [];
    while (obstacles.length < 1000) {
      const c = [2 + rnd() * 56, 2 + rnd() * 56];
      if (Math.hypot(c[0] - 1, c[1] - 1) < 2.5 || Math.hypot(c[0] - 58, c[1] - 58) < 2.5) continue;
      const k = obstacles.length % 3;
      const a = rnd() * Math.PI;
      const [u, v] = [0.3 * Math.cos(a), 0.3 * Math.sin(a)];
      obstacles.push(k === 0 ? { box: { center: c, size: [0.4, 0.25], yaw: a } }
        : k === 1 ? { wall: { from: [c[0] - u, c[1] - v], to: [c[0] + u, c[1] + v], thickness: 0.1 } }
          : { polygon: [[c[0], c[1]], [c[0] + 0.4, c[1] + 0.05], [c[0] + 0.1, c[1] + 0.35]] });
    }
    return window.playground.loadScenario({ name: 'shape cloud 1000', bounds: [0, 0, 60, 60], start: [1, 1], goal: [58, 58], obstacles });
  });
  report.shapes = {};
  const timed = async (name, from, amp = 1) => {
    await page.evaluate(() => window.scrollTo(0, 0));
    const s0 = (await page.evaluate(() => window.playground.timings())).length;
    await page.waitForTimeout(100);
    await page.evaluate(() => { window.__longTasks.length = 0; });
    await dragMoves(page, from, 30, 1, { amp });
    await settle(page);
    report.drag_long_tasks.push(...await page.evaluate(() => window.__longTasks.splice(0)));
    const tt = (await page.evaluate(() => window.playground.timings())).slice(s0).filter((x) => x.dragging);
    report.shapes[name] = { frames: tt.length, latency_ms: pick(tt, 'latency'), plan_ms: pick(tt, 'plan'), field_ms: pick(tt, 'field'), draw_ms: pick(tt, 'draw') };
  };
  await timed('cloud_1000', (await settledState(page)).scene.obstacles[0].box.center);
  const rows = [];
  for (let y = 0; y < 512; y++) {
    let row = '';
    for (let x = 0; x < 512; x++) {
      const wall = (x % 32 === 0 || y % 32 === 0) && !((x % 32 >= 14 && x % 32 < 18) || (y % 32 >= 14 && y % 32 < 18));
      const block = x % 32 >= 8 && x % 32 < 11 && y % 32 >= 20 && y % 32 < 24 && ((x >> 5) + (y >> 5)) % 2 === 0;
      row += wall || block ? '@' : '.';
    }
    rows.push(row);
  }
  const map = `type octile\nheight 512\nwidth 512\nmap\n${rows.join('\n')}\n`;
  await page.locator('#import').setInputFiles({ name: 'rooms512.map', mimeType: 'text/plain', buffer: Buffer.from(map) });
  await page.waitForFunction(() => window.playground.getState().scene.name === 'rooms512');
  const m = await settledState(page);
  // The start and the goal in the middle of a corner room each, so the drag stays in the room.
  await page.evaluate((s) => window.playground.loadScenario({ ...s, start: [16.5, 16.5], goal: [495.5, 495.5] }), m.scene);
  await settle(page);
  // (A small drag, so the start stays in its room: about +-10 m.)
  await timed('map_512', [16.5, 16.5], 0.2);
  report.shapes.map_512.obstacles = m.scene.obstacles.length;
  // A 30-move mouse drag of an obstacle in S3 while traditional APF plans 10^6 steps: how
  // long the page takes to take the 30 moves, driven two ways: each move followed by a frame
  // (`deliver_ms`, the protocol of the 6.6 s), and move after move as the page takes
  // them (`deliver_direct_ms`: Chromium acknowledges a move at the page's next frame, as a
  // mouse that moves every frame). Each beside its floor, the same loop hovering over the
  // idle page, and the same drag at the default budget.
  await selectScenario(page, 's3_u_trap.json');
  await page.getByRole('button', { name: 'Traditional' }).click();
  await settle(page);
  const s3 = await settledState(page);
  const at = s3.scene.obstacles[0].center;
  const beside = [at[0] + 4, at[1] + 4];
  const drag = async (frames) => { const ms = await dragMoves(page, at, 30, frames); await settle(page); await page.evaluate(() => window.playground.undo()); await settle(page); return ms; };
  const r = { moves: 30, hover_ms: await dragMoves(page, beside, 30, 1, { hover: true }), hover_direct_ms: await dragMoves(page, beside, 30, 0, { hover: true }) };
  r.default_budget_ms = await drag(1);
  r.default_budget_direct_ms = await drag(0);
  await setParam(page, 'max_iterations', 1000000);
  await settle(page);
  // (The 10^6-point path stays on the page: no getState() copy of it before the drags.)
  const p0 = await page.evaluate(() => window.playground.pipeline());
  await page.evaluate(() => { window.__longTasks.length = 0; });
  r.deliver_ms = await drag(1);
  r.deliver_direct_ms = await drag(0);
  r.long_tasks = await page.evaluate(() => window.__longTasks.splice(0));
  const p1 = await page.evaluate(() => window.playground.pipeline());
  r.plans_deferred = p1.deferred - p0.deferred;
  r.worker_restarts = p1.restarts - p0.restarts;
  report.s3_budget_drag = r;
  await settle(page);
  assert.deepEqual(errors, []);
  await page.context().close();
  return report;
}

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[s.length >> 1]; };

// The median over runs of every number in the runs' reports (same shape); lists are joined.
function medianReport(runs) {
  const merge = (vals) => {
    if (vals.some((v) => v === null || v === undefined)) return null; // a drag without frames
    if (Array.isArray(vals[0])) return vals.flat();
    if (typeof vals[0] === 'number') return +median(vals).toFixed(2);
    const out = {};
    for (const k of Object.keys(vals[0])) out[k] = merge(vals.map((v) => v[k]));
    return out;
  };
  return merge(runs);
}

// Every plan of the paper's scenarios in the page's own wasm build (Chromium, main thread)
// against native (`examples/bench_native.rs`, whose JSON APF_NATIVE names): planFlat() read back
// by www/js/flat.js, the protocol of examples/node/bench.mjs (a warm-up of at least 200 runs
// and 250 ms a cell, the median of the rounds) but for the samples, batches of calls, since
// the page's clock is coarse, and a round of warm-up then five measured rounds (the figures
// of a browser page move more).
async function wasmVsNative(nativeFile) {
  const native = JSON.parse(readFileSync(nativeFile, 'utf8'));
  const { page, errors } = await session.openPage();
  const out = await page.evaluate(async (native) => {
    const { default: init, World, flatLayout } = await import('/pkg/apf.js');
    await init();
    const { makeReader } = await import('/js/flat.js');
    const read = makeReader(flatLayout());
    // The page's clock ticks in 100 µs (no cross-origin isolation), so a sample is the mean of
    // a batch of calls lasting at least 5 ms, and the figure the median of 101 batches.
    const medianUs = (f, warmMs) => {
      const until = performance.now() + warmMs;
      for (let i = 0; i < 200 || performance.now() < until; i++) f();
      let k = 1;
      for (;;) { const c = performance.now(); for (let j = 0; j < k; j++) f(); if (performance.now() - c >= 5) break; k *= 2; }
      const t = [];
      for (let b = 0; b < 101; b++) { const c = performance.now(); for (let j = 0; j < k; j++) f(); t.push((performance.now() - c) * 1e3 / k); }
      t.sort((a, b) => a - b);
      return t[t.length >> 1];
    };
    const cells = [];
    for (const name of Object.keys(native)) {
      const text = await (await fetch(`/scenarios/${name}.json`)).text();
      for (const [label, on] of [['traditional', false], ['improved', true]]) {
        const world = new World(text);
        world.setImprovements(on, on, on);
        cells.push({ name, label, f: () => read(world.planFlat()), us: [] });
      }
    }
    // A round over every cell to warm up (250 ms each, not kept; it also lets the browser
    // finish tearing down the pages before), then five measured rounds.
    for (const c of cells) medianUs(c.f, 250);
    for (let r = 0; r < 5; r++) for (const c of cells) c.us.push(medianUs(c.f, 0));
    const res = {};
    for (const c of cells) {
      const inPage = [...c.us].sort((a, b) => a - b)[2];
      const n = native[c.name][c.label];
      (res[c.name] ??= {})[c.label] = { native_us: +n.toFixed(2), page_us: +inPage.toFixed(2), ratio: +(inPage / n).toFixed(2) };
    }
    return res;
  }, native);
  assert.deepEqual(errors, []);
  await page.context().close();
  const ratios = Object.values(out).flatMap((r) => Object.values(r).map((c) => c.ratio));
  return { protocol: 'planFlat() + read in the page (main thread) vs native plan(); after a warm-up round, median of 5 rounds of the median of 101 batches of at least 5 ms', max_ratio: Math.max(...ratios), plans: out };
}

// Figures, not a timed assertion. `make test` runs it once; `make bench-frames` runs it five
// times (APF_FRAME_RUNS=5), the frame-budget protocol (docs/frame-budget.md), and writes the medians over the runs,
// with every plan in the page's wasm against native when APF_NATIVE names bench_native's JSON.
test('frame budget: S5 drag and obstacle clouds (figures for docs/frame-budget.md)', async () => {
  const n = Math.max(1, Number(process.env.APF_FRAME_RUNS ?? 1));
  const runs = [];
  for (let k = 0; k < n; k++) runs.push(await frameBudgetRun());
  const report = { runs: n, machine: `${os.cpus().length} cores, ${os.cpus()[0]?.model ?? 'unknown CPU'}, headless Chromium --disable-gpu`,
    median: medianReport(runs), each: runs };
  if (process.env.APF_NATIVE) report.wasm_vs_native = await wasmVsNative(process.env.APF_NATIVE);
  writeFileSync(`${artifacts}/frame-budget.json`, JSON.stringify(report, null, 2));
  console.log(`frame budget (median of ${n}): ${JSON.stringify(report.median)}`);
});
