// Number boxes and undo agree with the plan (headless Chromium, real keyboard): Ctrl+Z in a
// parameter box is the page's undo and the box shows what the plan keeps; in the x, y boxes
// undo and redo keep their counts; a refused value never stays in its box; a million fits
// in its box; a value typed and not yet applied survives closing or reloading the tab.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const undoCounts = (page) => page.evaluate(() => window.playground.history());
const mod = process.platform === 'darwin' ? 'Meta' : 'Control';

async function typeInto(page, selector, text) {
  await page.locator(selector).click();
  await page.keyboard.press(`${mod}+A`);
  await page.keyboard.type(text);
}

test('Ctrl+Z inside a parameter box undoes the edit and the box shows the value the plan keeps', async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  const k0 = (await settledState(page)).params.k_rep;
  await typeInto(page, '#p-k_rep', '80');
  await page.keyboard.press('Enter');
  await settle(page);
  await typeInto(page, '#p-k_rep', '150');
  await page.keyboard.press('Enter');
  await settle(page);
  assert.equal((await settledState(page)).params.k_rep, 150);
  // Still in the box: Ctrl+Z undoes the last edit of the page, not the box's text.
  await page.keyboard.press(`${mod}+Z`);
  await settle(page);
  let st = await settledState(page);
  assert.equal(st.params.k_rep, 80, 'the plan is back at 80');
  assert.equal(await page.locator('#p-k_rep').inputValue(), '80', 'and the box says so');
  assert.equal(await page.locator('#p-k_rep-range').inputValue(), '80', 'so does the slider');
  // Redo from the box, then leaving it changes nothing more.
  await page.keyboard.press(`${mod}+Shift+Z`);
  await settle(page);
  st = await settledState(page);
  assert.equal(st.params.k_rep, 150);
  assert.equal(await page.locator('#p-k_rep').inputValue(), '150');
  const counts = await undoCounts(page);
  await page.keyboard.press('Tab');
  await settle(page);
  assert.deepEqual(await undoCounts(page), counts, 'leaving the box records no edit');
  // Both undone: the scenario's own value.
  await page.locator('#p-k_rep').click();
  await page.keyboard.press(`${mod}+Z`);
  await page.keyboard.press(`${mod}+Z`);
  await settle(page);
  assert.equal((await settledState(page)).params.k_rep, k0);
  assert.equal(Number(await page.locator('#p-k_rep').inputValue()), k0);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('undo and redo inside the x, y boxes keep their counts and lose no redo', async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  const o = (await settledState(page)).scene.obstacles[0].center;
  const at = await page.evaluate((c) => window.playground.worldToClient(c), o);
  await page.mouse.click(at[0], at[1]);
  const base = await undoCounts(page);
  await typeInto(page, '#sel-x', String(o[0] + 1));
  await page.keyboard.press('Tab');
  await settle(page);
  await typeInto(page, '#sel-y', String(o[1] + 1));
  await page.keyboard.press('Enter');
  await settle(page);
  assert.deepEqual(await undoCounts(page), { undo: base.undo + 2, redo: 0 }, 'two edits');
  // Ctrl+Z twice in the y box: both undone, two redos waiting, the boxes at the start.
  await page.keyboard.press(`${mod}+Z`);
  await page.keyboard.press(`${mod}+Z`);
  await settle(page);
  assert.deepEqual(await undoCounts(page), { undo: base.undo, redo: 2 });
  assert.deepEqual((await settledState(page)).scene.obstacles[0].center, o);
  assert.equal(Number(await page.locator('#sel-x').inputValue()), +o[0].toPrecision(6));
  assert.equal(Number(await page.locator('#sel-y').inputValue()), +o[1].toPrecision(6));
  // Leaving the box and coming back records nothing, and redo is still there.
  await page.keyboard.press('Shift+Tab');
  await page.keyboard.press('Tab');
  await settle(page);
  assert.deepEqual(await undoCounts(page), { undo: base.undo, redo: 2 }, 'no edit recorded by moving between the boxes');
  await page.keyboard.press(`${mod}+Y`);
  await settle(page);
  assert.deepEqual((await settledState(page)).scene.obstacles[0].center, [o[0] + 1, o[1]]);
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('a refused value never stays in its box, and 1 000 000 fits in its box', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  const kept = (await settledState(page)).params.rho0;
  await typeInto(page, '#p-rho0', '-3');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => !document.getElementById('message').hidden);
  assert.match(await page.locator('#message').textContent(), /rho0/, 'the message says what was refused');
  assert.equal(Number(await page.locator('#p-rho0').inputValue()), kept, 'the box shows the value the plan keeps, not the refused one');
  assert.equal(Number(await page.locator('#p-rho0-range').inputValue()), kept);
  assert.equal((await settledState(page)).params.rho0, kept);
  // The selection's radius box too.
  const o = (await settledState(page)).scene.obstacles[0];
  const at = await page.evaluate((c) => window.playground.worldToClient(c), o.center);
  await page.mouse.click(at[0], at[1]);
  await typeInto(page, '#sel-radius', '-1');
  await page.keyboard.press('Enter');
  assert.equal(Number(await page.locator('#sel-radius').inputValue()), Number(o.radius.toFixed(2)), 'the radius box shows the kept radius');
  // A million iterations is shown whole: the box is wide enough for its seven digits.
  await typeInto(page, '#p-max_iterations', '1000000');
  await page.keyboard.press('Enter');
  await settle(page);
  const fit = await page.evaluate(() => {
    const el = document.getElementById('p-max_iterations');
    const cs = getComputedStyle(el);
    const probe = document.createElement('span');
    probe.style.font = cs.font;
    probe.style.position = 'absolute';
    probe.textContent = el.value;
    document.body.append(probe);
    const text = probe.getBoundingClientRect().width;
    probe.remove();
    // The room for text: the box less its padding, borders and the spin buttons (about 15 px).
    const room = el.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - 15;
    return { value: el.value, text, room };
  });
  assert.equal(fit.value, '1000000');
  assert.ok(fit.text <= fit.room, `"1000000" needs ${fit.text.toFixed(1)} px; the box has ${fit.room.toFixed(1)} px`);
  await page.context().close();
});

test('a value typed and not yet applied survives an immediate reload', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's2_gnron.json');
  await typeInto(page, '#p-k_att', '7.5');
  // No Enter, no Tab: the tab is reloaded at once.
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached' });
  const s = await page.evaluate(() => window.playground.getState());
  assert.equal(s.params.k_att, 7.5, 'the typed value was applied and saved before the page went');
  await page.context().close();
});
