// The playground in headless Chromium: what a user sees and does, via real pointer events.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { startSession, selectScenario, settle, shownOutcome, shownOutcomeText, settledState, artifacts, drag } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const state = (page) => settledState(page);


test('the page loads without console errors and paints a non-blank canvas', async () => {
  const { page, errors } = await session.openPage();
  const stats = await page.evaluate(() => {
    const c = document.getElementById('scene');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4 * 97) colours.add(`${d[i]},${d[i + 1]},${d[i + 2]}`);
    return { colours: colours.size, w: c.width, h: c.height };
  });
  assert.ok(stats.w > 100 && stats.h > 100, `canvas size ${stats.w}x${stats.h}`);
  assert.ok(stats.colours > 20, `expected a painted field, saw ${stats.colours} distinct colours`);
  assert.match(await page.locator('#outcome').textContent(), /Outcome/);
  assert.deepEqual(errors, [], 'no console errors');
  await page.context().close();
});

test('S2, S3 and S6 fail with Traditional and succeed with Improved, as the page says', async () => {
  const { page, errors } = await session.openPage();
  for (const file of ['s2_gnron.json', 's3_u_trap.json', 's6_symmetric.json']) {
    await selectScenario(page, file);
    await page.getByRole('button', { name: 'Traditional' }).click();
    assert.notEqual(await shownOutcome(page), 'reached', `${file} traditional`);
    assert.match(await shownOutcomeText(page), /did not reach the goal/, `${file} traditional text`);
    await page.getByRole('button', { name: 'Improved' }).click();
    assert.equal(await shownOutcome(page), 'reached', `${file} improved`);
    assert.match(await shownOutcomeText(page), /reached the goal/, `${file} improved text`);
  }
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('dragging an obstacle and the goal with the mouse edits the scene and replans', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's6_symmetric.json');
  const before = await state(page);
  const o = before.scene.obstacles[0].center;
  await drag(page, o, [o[0] + 3, o[1] + 1]);
  const mid = await state(page);
  const moved = mid.scene.obstacles[0].center;
  assert.ok(Math.abs(moved[0] - (o[0] + 3)) < 0.1 && Math.abs(moved[1] - (o[1] + 1)) < 0.1,
    `obstacle 0 should be near (${o[0] + 3}, ${o[1] + 1}), is at (${moved})`);
  assert.notDeepEqual(mid.result.path, before.result.path, 'the path follows the edit');

  const g = mid.scene.goal;
  await drag(page, g, [g[0] - 2, g[1] - 1]);
  const after = await state(page);
  assert.ok(Math.abs(after.scene.goal[0] - (g[0] - 2)) < 0.1, `goal x ${after.scene.goal[0]}`);
  assert.notDeepEqual(after.result.path, mid.result.path);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('dragging an obstacle onto the goal shows a message and keeps the last good scene', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's2_gnron.json');
  const before = await state(page);
  const o = before.scene.obstacles[0].center;
  await drag(page, o, before.scene.goal, 6);
  const after = await state(page);
  const d = Math.hypot(after.scene.obstacles[0].center[0] - after.scene.goal[0], after.scene.obstacles[0].center[1] - after.scene.goal[1]);
  assert.ok(d > after.scene.obstacles[0].radius, 'the obstacle never covers the goal');
  assert.match(await page.locator('#message').textContent(), /the goal \(\d+\.\d, \d+\.\d\) is inside obstacle 1 .*Put it where/);
  await page.context().close();
});

test('each toggle changes the result where it matters', async () => {
  const { page } = await session.openPage();
  const run = async (file, toggles) => {
    await selectScenario(page, file);
    await page.getByRole('button', { name: 'Traditional' }).click();
    for (const name of toggles) await page.getByLabel(name).check();
    return state(page);
  };
  // Repulsive field alone fixes GNRON (S2).
  assert.notEqual((await run('s2_gnron.json', [])).result.outcome, 'reached');
  assert.equal((await run('s2_gnron.json', [/repulsive/])).result.outcome, 'reached');
  // Sub-goal alone fixes the symmetric trap (S6).
  assert.equal((await run('s6_symmetric.json', [/sub-goal/])).result.outcome, 'reached');
  // Adaptive step changes the step sizes (S1: 0.5 m in the open instead of 0.1 m).
  const fixed = await run('s1_open.json', []);
  const adaptive = await run('s1_open.json', [/adaptive step/i]);
  assert.ok(adaptive.result.metrics.steps < fixed.result.metrics.steps / 2,
    `adaptive ${adaptive.result.metrics.steps} steps vs fixed ${fixed.result.metrics.steps}`);
  for (const [name, on] of Object.entries(adaptive.improvements)) {
    assert.equal(on, name === 'adaptive', `only the adaptive step is on, got ${name} = ${on}`);
  }
  await page.context().close();
});

test('the share link reproduces the scene in a new page', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's5_complex.json');
  const o = (await state(page)).scene.obstacles[3].center;
  await drag(page, o, [o[0] + 1.5, o[1] - 1]);
  await page.getByLabel(/sub-goal/i).uncheck();
  await page.getByRole('button', { name: 'Share link' }).click();
  const url = await page.locator('#share-url').inputValue();
  assert.match(url, /#state=/);
  const want = await state(page);
  const other = await session.openPage({ url });
  const got = await state(other.page);
  assert.deepEqual(got.scene, want.scene, 'same scene');
  assert.deepEqual(got.improvements, want.improvements, 'same toggles');
  assert.deepEqual(got.result.path, want.result.path, 'same plan');
  await page.context().close();
  await other.page.context().close();
});

test('importing a broken file shows an error and keeps the scene', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's4_narrow.json');
  const before = await state(page);
  for (const [name, text, pattern] of [
    ['notjson.json', '{"bounds": [0, 0', /not JSON/],
    ['bad.json', '{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[{"center":[5,5],"radius":-1}]}', /radius must be >= 0/],
    ['wrong.json', '{"hello": "world"}', /unknown field `hello`|missing field/],
  ]) {
    await page.setInputFiles('#import', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction(() => !document.getElementById('message').hidden);
    assert.match(await page.locator('#message').textContent(), pattern, name);
    assert.deepEqual((await state(page)).scene, before.scene, `${name}: scene kept`);
  }
  // A valid file replaces the scene.
  const good = { bounds: [0, 0, 12, 12], start: [1, 1], goal: [11, 11], obstacles: [{ center: [6, 6.5], radius: 1 }] };
  await page.setInputFiles('#import', { name: 'good.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(good)) });
  await page.waitForFunction(() => window.playground.getState().scene.bounds[2] === 12);
  await page.context().close();
});

test('hostile imports show specific errors and keep the scene', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's6_symmetric.json');
  const before = await state(page);
  const one = '{"center":[5,5],"radius":0.1}';
  const million = `{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[${Array(1_000_000).fill(one).join(',')}]}`;
  for (const [name, text, pattern] of [
    ['empty.json', '', /not JSON/],
    ['types.json', '{"bounds":"x","start":[1,1],"goal":[9,9]}', /invalid type/],
    ['huge.json', '{"bounds":[0,0,1e300,10],"start":[1,1],"goal":[9,9]}', /beyond the supported magnitude/],
    ['nan.json', '{"bounds":[0,0,10,10],"start":[NaN,1],"goal":[9,9]}', /not JSON/],
    ['zero.json', '{"bounds":[0,0,0,0],"start":[0,0],"goal":[0,0]}', /bounds must be/],
    ['million.json', million, /exceeds the limit of 200000/],
  ]) {
    await page.evaluate(() => { const m = document.getElementById('message'); m.hidden = true; m.textContent = ''; });
    await page.setInputFiles('#import', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction(() => !document.getElementById('message').hidden, null, { timeout: 20000 });
    assert.match(await page.locator('#message').textContent(), pattern, name);
    assert.deepEqual((await state(page)).scene, before.scene, `${name}: scene kept`);
  }
  // Absurd parameter values typed into the page are refused too.
  for (const [id, v, pattern] of [['p-max_iterations', '5000000', /max_iterations/], ['p-n', '99', /parameter n = 99/], ['p-k_rep', '-4', /k_rep = -4/]]) {
    await page.locator(`#${id}`).fill(v);
    await page.locator(`#${id}`).dispatchEvent('change');
    assert.match(await page.locator('#message').textContent(), pattern, id);
  }
  assert.deepEqual((await state(page)).params, before.params, 'parameters kept');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('every window.playground call given wrong values throws its own message or ignores them, and the page plans on', async () => {
  // The hook is a public contract (docs/automation-hook.md): scripts call it, so a wrong
  // argument must get a message that names it (never a TypeError from inside the page) and
  // must leave the page planning.
  const { page, errors } = await session.openPage();
  const found = await page.evaluate(async () => {
    const hook = window.playground;
    const wrong = [0, -1, NaN, Infinity, 1e308, 'x', '', null, undefined, {}, [], true, [NaN, NaN], { obstacles: 5 }, '__proto__'];
    const skip = new Set(['settled', 'cancel', 'undo', 'redo']);
    const internal = /is not a function|Cannot read|is not iterable|undefined is not|null is not|out of bounds|unreachable/;
    const bad = [];
    const methods = Object.keys(hook).filter((m) => typeof hook[m] === 'function' && !skip.has(m));
    for (const m of methods) {
      for (const w of wrong) {
        for (const args of [[w], [w, w], ['rho0', w]]) {
          let outcome = 'ok';
          try {
            const out = hook[m](...args);
            if (out && typeof out.then === 'function') {
              await Promise.race([out, new Promise((_, no) => setTimeout(() => no(new Error('no answer within 60 s')), 60000))]);
            }
          } catch (e) { outcome = String(e?.message); }
          if (internal.test(outcome) || /no answer/.test(outcome)) bad.push(`${m}(${args.map((a) => JSON.stringify(a) ?? String(a)).join(', ')}): ${outcome}`);
        }
      }
    }
    await hook.settled();
    return { methods: methods.length, bad, outcome: hook.getState().result?.outcome ?? null };
  });
  assert.ok(found.methods > 30, `expected the hook's methods, found ${found.methods}`);
  assert.deepEqual(found.bad, [], 'each wrong argument gets a message that names it, or is ignored');
  assert.ok(found.outcome, 'the page still plans the scene on screen');
  assert.deepEqual(errors, [], 'no console or page errors');
  await page.context().close();
});

test('a bad parameter shows a message and keeps the last good value', async () => {
  const { page } = await session.openPage();
  const field = page.locator('#p-step_min');
  await field.fill('0.9');
  await field.dispatchEvent('change');
  assert.match(await page.locator('#message').textContent(), /step_min \(0\.9\) must not exceed step_max/);
  assert.equal((await state(page)).params.step_min, 0.1);
  await page.locator('#p-k_rep').fill('120');
  await page.locator('#p-k_rep').dispatchEvent('change');
  assert.equal((await state(page)).params.k_rep, 120);
  await page.getByRole('button', { name: /Reset to the paper/ }).click();
  assert.equal((await state(page)).params.k_rep, 80);
  await page.context().close();
});

test('the scene survives a reload', async () => {
  const { page, context } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  const o = (await state(page)).scene.obstacles[0].center;
  await drag(page, o, [o[0] + 1, o[1] + 1]);
  const want = (await state(page)).scene;
  await page.waitForTimeout(400); // the save is debounced
  const again = await session.openPage({ context });
  assert.deepEqual((await state(again.page)).scene, want);
  await context.close();
});

test('keyboard: select an obstacle, move and resize it, delete it', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  const before = await state(page);
  await page.locator('#scene').focus();
  await page.keyboard.press(']');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('+');
  let s = await state(page);
  assert.ok(Math.abs(s.scene.obstacles[0].center[0] - before.scene.obstacles[0].center[0] - 0.1) < 1e-9);
  assert.ok(Math.abs(s.scene.obstacles[0].radius - before.scene.obstacles[0].radius - 0.1) < 1e-9);
  await page.keyboard.press('Delete');
  s = await state(page);
  assert.equal(s.scene.obstacles.length, before.scene.obstacles.length - 1);
  await page.context().close();
});

test('add and delete obstacles with the tools and a double-click', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  const n = (await state(page)).scene.obstacles.length;
  const at = await page.evaluate(() => window.playground.worldToClient([10, 4]));
  await page.mouse.dblclick(at[0], at[1]);
  assert.equal((await state(page)).scene.obstacles.length, n + 1);
  await page.getByRole('button', { name: 'Delete obstacle' }).click();
  await page.mouse.click(at[0], at[1]);
  assert.equal((await state(page)).scene.obstacles.length, n);
  await page.getByRole('button', { name: 'Add obstacle' }).click();
  await page.mouse.click(at[0], at[1]);
  assert.equal((await state(page)).scene.obstacles.length, n + 1);
  await page.context().close();
});

test('playback moves the robot and shows the force readout', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.locator('#preset-improved').click();
  for (let i = 0; i < 25; i++) await page.getByRole('button', { name: 'Step' }).click();
  assert.match(await page.locator('#readout').textContent(), /step 25 of/, 'the position follows the click at once');
  await settle(page);
  const text = await page.locator('#readout').textContent();
  assert.match(text, /step 25 of/);
  assert.match(text, /F_rep1 \(Eq\. 7\)/);
  assert.match(text, /F_rep2 \(Eq\. 8\)/);
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForFunction(() => /step [3-9]\d of|step \d{3} of/.test(document.getElementById('readout').textContent));
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.context().close();
});

test('compare mode lists traditional, improved, ours, the yardstick and RRT metrics', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.getByLabel(/Compare traditional/).check();
  await page.waitForFunction(() => document.querySelectorAll('#metrics tbody tr').length === 7);
  const rows = await page.locator('#metrics tbody tr td:first-child').allTextContents();
  assert.deepEqual(rows.slice(1), ['traditional', 'improved', 'robust', 'guided', 'shortest', 'RRT']);
  await page.context().close();
});

test('random field from a seed, and the page at phone width', async () => {
  const { page } = await session.openPage({ width: 390, height: 844 });
  await page.getByLabel('Seed (random field)').fill('7');
  await page.getByLabel('Scenario', { exact: true }).selectOption('random');
  await page.waitForFunction(() => /seed 7/.test(window.playground.getState().scene.name));
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 1, `no horizontal scrolling at 390 px (overflow ${overflow} px)`);
  await page.context().close();
});

test('screenshots of every scenario', async () => {
  const { page, errors } = await session.openPage();
  const files = await page.evaluate(() => [...document.getElementById('scenario').options].map((o) => o.value).filter((v) => v !== 'random'));
  for (const f of files) {
    await selectScenario(page, f);
    await page.screenshot({ path: `${artifacts}/${f.replace('.json', '')}.png` });
  }
  assert.deepEqual(errors, []);
  await page.context().close();
});
