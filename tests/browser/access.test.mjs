// A page no learner can misread: messages where the user acts, touch
// targets, typed coordinates, a description for screen readers, shapes as well as colours,
// reduced motion.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState, artifacts, noBarn } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('a message appears right under the outcome, above the fold, with Cancel beside the outcome', async () => {
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { page } = await session.openPage({ width, height });
    await selectScenario(page, 's3_u_trap.json');
    // A bad edit from the page's own box: a step_min above step_max is refused with a message.
    const err = await page.evaluate(async () => { try { await window.playground.setParam('step_min', 99); return null; } catch (e) { return String(e); } });
    assert.ok(err, 'the hook refuses step_min 99');
    const msg = page.locator('#message');
    await msg.waitFor({ state: 'visible' });
    const box = await msg.boundingBox();
    const outcome = await page.locator('#outcome').boundingBox();
    assert.ok(box.y >= outcome.y && box.y - (outcome.y + outcome.height) < 80, `the message (y = ${box.y}) sits under the outcome (y = ${outcome.y})`);
    assert.ok(box.y + box.height <= height, `at ${width}x${height} the message is on screen without scrolling (bottom ${box.y + box.height})`);
    const o = await page.locator('#outcome').boundingBox();
    assert.ok(o.y + o.height <= height, `at ${width}x${height} the outcome line is on screen without scrolling (bottom ${o.y + o.height})`);
    // The cancel row sits between the outcome and the message.
    const order = await page.evaluate(() => {
      const ids = ['outcome', 'cancel', 'message'];
      const at = ids.map((id) => document.getElementById(id));
      return at[0].compareDocumentPosition(at[1]) & Node.DOCUMENT_POSITION_FOLLOWING && at[1].compareDocumentPosition(at[2]) & Node.DOCUMENT_POSITION_FOLLOWING;
    });
    assert.ok(order, 'outcome, Cancel, message in that order');
    await page.screenshot({ path: `${artifacts}/message-under-outcome-${width}.png` });
    await page.context().close();
  }
});

test('on a touch screen every control is at least 44 px tall and taps have 44 px of reach', async () => {
  const ctx = await session.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page } = await session.openPage({ context: ctx });
  const coarse = await page.evaluate(() => matchMedia('(pointer: coarse)').matches);
  assert.ok(coarse, 'a touch phone reports a coarse pointer');
  const small = await page.evaluate(() => [...document.querySelectorAll('button, select, input[type="number"]')]
    .filter((e) => e.offsetParent !== null)
    .map((e) => ({ id: e.id || e.textContent.trim().slice(0, 20), h: e.getBoundingClientRect().height }))
    .filter((e) => e.h < 43.5));
  assert.deepEqual(small, [], 'no visible control under 44 px');
  // A tap 18 px from the start, off any obstacle, still takes the start.
  await selectScenario(page, 's1_open.json');
  const s = (await settledState(page)).scene;
  await page.locator('#scene').scrollIntoViewIfNeeded();
  const at = await page.evaluate((c) => window.playground.worldToClient(c), s.start);
  await page.touchscreen.tap(at[0] + 18, at[1]);
  assert.match(await page.locator('#selection').textContent(), /^start/);
  await ctx.close();
});

test('start, goal and an obstacle can be placed by typing coordinates, no drag needed', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  await page.locator('#scene').focus();
  await page.keyboard.press('s');
  await page.locator('#sel-x').fill('3.5');
  await page.locator('#sel-x').press('Enter');
  await page.locator('#sel-y').fill('4.25');
  await page.locator('#sel-y').press('Enter');
  await settle(page);
  let st = await settledState(page);
  assert.deepEqual(st.scene.start, [3.5, 4.25], 'the start went where typed');
  await page.locator('#scene').focus();
  await page.keyboard.press('g');
  assert.equal(await page.locator('#sel-x').isDisabled(), false, 'the goal is selected and its box enabled');
  await page.locator('#sel-y').fill('12');
  await page.locator('#sel-y').press('Enter');
  await settle(page);
  st = await settledState(page);
  assert.equal(st.scene.goal[1], 12);
  if (st.scene.obstacles.length) {
    await page.locator('#scene').focus();
    await page.keyboard.press(']');
    await page.locator('#sel-x').fill('9');
    await page.locator('#sel-x').press('Enter');
    await settle(page);
    st = await settledState(page);
    assert.ok(st.scene.obstacles.some((o) => o.center[0] === 9), 'the selected obstacle moved to x = 9');
  }
  await page.context().close();
});

test('the map is described in words, start and goal differ in shape, compare paths in dash', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await settle(page);
  const desc = await page.locator('#scene-desc').textContent();
  assert.match(desc, /16 obstacles; start at .* goal at .*Outcome \(/, desc);
  assert.equal(await page.locator('#scene').getAttribute('aria-describedby'), 'scene-desc');
  for (const id of ['key', 'charts', 'sweep-chart']) assert.equal(await page.locator(`#${id}`).getAttribute('role'), 'img', `#${id} is an image to assistive technology`);
  const key = await page.evaluate(() => window.playground.key());
  assert.ok(key.some((l) => /^goal \(square\)/.test(l)) && key.some((l) => /^start \(disc/.test(l)), key.join(' | '));
  assert.equal(await page.locator('#selection').getAttribute('aria-live'), 'polite', 'selection changes are announced');
  await page.context().close();
});

test('reduced motion is honoured and disabled controls look disabled', async () => {
  const ctx = await session.browser.newContext({ viewport: { width: 1280, height: 800 }, reducedMotion: 'reduce' });
  const { page } = await session.openPage({ context: ctx });
  const undo = await page.evaluate(() => {
    const b = document.getElementById('undo');
    const cs = getComputedStyle(b);
    return { disabled: b.disabled, opacity: Number(cs.opacity), transition: cs.transitionDuration };
  });
  assert.equal(undo.disabled, true);
  assert.ok(undo.opacity < 0.6, `a disabled Undo is dimmed (opacity ${undo.opacity})`);
  assert.equal(undo.transition, '0s');
  await ctx.close();
});

test('the first screen opens in Traditional on a scene where traditional fails, with the lesson offer', async () => {
  const { page } = await session.openPage();
  const st = await settledState(page);
  assert.equal(await page.locator('body').getAttribute('data-scenario'), 's3_u_trap.json', 'the first scene is S3');
  assert.equal(st.improvements.field, false, 'the improved field is off on the first screen');
  assert.equal(st.improvements.subgoal, false, 'the sub-goal is off on the first screen');
  assert.equal(await page.locator('#preset-traditional').getAttribute('aria-pressed'), 'true', 'the Traditional preset looks pressed');
  assert.notEqual(st.result.outcome, 'reached', `traditional APF fails on S3 (got ${st.result.outcome})`);
  assert.ok(await page.locator('#lesson-offer').isVisible(), 'the lesson offer is on the first screen');
  const offer = await page.locator('#lesson-offer').boundingBox();
  assert.ok(offer.y + offer.height <= 800, 'the lesson offer is above the fold');
  await page.screenshot({ path: `${artifacts}/first-screen.png` });
  await page.context().close();
});

test('the active preset looks pressed and a preset says what it switched', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await page.locator('#preset-robust').click();
  await settle(page);
  const pressed = await page.evaluate(() => Object.fromEntries(['traditional', 'improved', 'robust', 'guided']
    .map((n) => [n, document.getElementById(`preset-${n}`).getAttribute('aria-pressed')])));
  assert.deepEqual(pressed, { traditional: 'false', improved: 'false', robust: 'true', guided: 'false' }, 'only Robust looks pressed');
  const note = await page.locator('#preset-note').textContent();
  assert.match(note, /^Robust \(ours\): /, `the note names the preset (got "${note}")`);
  assert.match(note, /Boundary following \(TangentBug leave rule\) on/, `the note lists what was switched on (got "${note}")`);
  assert.ok(await page.locator('#ours-box').evaluate((d) => d.open), "our toggles are shown while Robust is on");
  // A hand-made mix of toggles matches no preset: none looks pressed.
  await page.locator('#t-adaptive').click();
  await settle(page);
  const anyPressed = await page.evaluate(() => [...document.querySelectorAll('[id^="preset-"][aria-pressed="true"]')].map((b) => b.id));
  assert.deepEqual(anyPressed, [], 'no preset looks pressed for a hand-made mix');
  await page.context().close();
});

test('? opens a dialog with every shortcut, and Escape closes it', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await page.locator('#scene').focus();
  await page.keyboard.press('?');
  const dialog = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await dialog.waitFor({ state: 'visible' });
  const text = await dialog.textContent();
  for (const k of ['[', ']', 'Shift', 'Delete', 'Esc', 'Ctrl', 'Z', 'Y', 'Selected x, y']) assert.ok(text.includes(k), `the dialog mentions ${k}`);
  await page.screenshot({ path: `${artifacts}/shortcuts.png` });
  await page.keyboard.press('Escape');
  await dialog.waitFor({ state: 'hidden' });
  // Typing ? into a box types it, no dialog.
  await page.locator('#sweep-densities').focus();
  await page.keyboard.press('?');
  assert.equal(await dialog.isVisible(), false, 'no dialog while typing');
  await page.context().close();
});

test('no number or word in the metric tables breaks across lines, on a laptop and a phone', async () => {
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { page } = await session.openPage({ width, height });
    await page.locator('#lesson-offer-no').click();
    await selectScenario(page, 's5_complex.json');
    await page.getByLabel(/Compare traditional/).check();
    await settle(page);
    await page.waitForFunction(() => document.querySelectorAll('#metrics tbody tr').length >= 4);
    const broken = await page.evaluate(() => {
      const bad = [];
      for (const cell of document.querySelectorAll('#metrics td, #metrics th')) {
        // Each word of the cell on one line: a word split over lines has more than one rect.
        const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
        for (let n = walker.nextNode(); n; n = walker.nextNode()) {
          const re = /\S+/g;
          for (let m = re.exec(n.data); m; m = re.exec(n.data)) {
            const r = document.createRange();
            r.setStart(n, m.index);
            r.setEnd(n, m.index + m[0].length);
            if (r.getClientRects().length > 1) bad.push(m[0]);
          }
        }
      }
      return bad;
    });
    assert.deepEqual(broken, [], `at ${width} px no word or number is split`);
    await page.locator('#metrics').screenshot({ path: `${artifacts}/metrics-${width}.png` });
    await page.context().close();
  }
});

test('a lesson brings the control it asks for into view, highlighted, with the lesson still on screen', async () => {
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { page } = await session.openPage({ url: `${session.base}#lesson=u-trap&step=2`, width, height });
    await page.waitForFunction(() => window.playground.lesson()?.index === 1);
    const target = page.locator('.lesson-target');
    assert.equal(await target.count(), 1, 'one control is highlighted');
    assert.ok(await target.locator('#t-subgoal').count() === 1, 'the highlighted control is the sub-goal toggle the step asks for');
    if (width > 900) {
      // On a laptop the panel scrolls to the control by itself; the lesson box does not move.
      const t = await target.boundingBox();
      const lesson = await page.locator('#lesson').boundingBox();
      assert.ok(t.y >= 0 && t.y + t.height <= height, `the toggle is on screen (y = ${t.y})`);
      assert.ok(lesson.y >= 0 && lesson.y < height, 'the lesson box is on screen too');
    }
    // "Show me" scrolls the page to it on any screen, and focuses it.
    await page.locator('#lesson-show').click();
    await page.waitForFunction(() => document.activeElement?.id === 't-subgoal');
    // (Scrolling may be smooth: wait until the toggle has arrived.)
    await page.waitForFunction((h) => { const r = document.querySelector('.lesson-target').getBoundingClientRect(); return r.top >= 0 && r.bottom <= h; }, height, { timeout: 3000 }).catch(() => {});
    const t = await target.boundingBox();
    assert.ok(t.y >= 0 && t.y + t.height <= height, `after Show me the toggle is on screen (y = ${t.y}, ${width} px wide)`);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => window.playground.lesson()?.done === true);
    // The evidence is quoted in the lesson box, whatever is on screen.
    assert.match(await page.locator('#lesson-evidence').textContent(), /^On screen now: reached the goal, \d+ steps, [\d.]+ m, [\d.]+x the shortest/);
    await page.screenshot({ path: `${artifacts}/lesson-target-${width}.png` });
    await page.context().close();
  }
});

test('hundreds of trap markers are thinned so the map stays readable, and the key says so', { skip: noBarn }, async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await page.fill('#barn-world', '0');
  await page.selectOption('#scenario', 'barn');
  await page.waitForFunction(() => document.body.dataset.scenario === 'barn');
  await page.locator('#preset-improved').click();
  const st = await settledState(page);
  const traps = st.result.events.filter((e) => e.kind === 'trap').length;
  assert.ok(traps > 100, `the paper's planner re-traps many times in BARN world 0 (got ${traps})`);
  await page.waitForFunction(() => window.playground.key().some((l) => l.startsWith('x: trap detected')));
  const entry = (await page.evaluate(() => window.playground.key())).find((l) => l.startsWith('x: trap detected'));
  const m = /; (\d+) of (\d+) shown/.exec(entry);
  assert.ok(m, `the key says how many traps are shown: "${entry}"`);
  assert.equal(Number(m[2]), traps, 'out of every trap of the run');
  assert.ok(Number(m[1]) < traps / 2, `far fewer markers than traps (${m[1]} of ${traps})`);
  await page.screenshot({ path: `${artifacts}/barn-traps-thinned.png` });
  await page.context().close();
});

test('the preset note names each toggle exactly as its checkbox does', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await page.locator('#preset-improved').click();
  const note = await page.locator('#preset-note').textContent();
  for (const id of ['t-field', 't-subgoal', 't-adaptive']) {
    const label = (await page.locator(`#${id}`).locator('xpath=..').textContent()).trim();
    assert.ok(note.includes(`${label} on`), `the note "${note}" names "${label}" as its checkbox does`);
  }
  await page.context().close();
});

test('the caveat tooltip names the caveat, and a touch screen is told to touch, not hover', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  await page.getByLabel(/Compare traditional/).check();
  await settle(page);
  await page.waitForFunction(() => [...document.querySelectorAll('#metrics tbody td')].some((td) => td.textContent.includes('⚠')));
  const title = await page.evaluate(() => [...document.querySelectorAll('#metrics tbody td')].find((td) => td.textContent.includes('⚠')).title);
  assert.match(title, /^reached the goal, but .*it is \d+\.\dx the shortest possible path/, `the ⚠ cell says the caveat: "${title}"`);
  await page.context().close();
  const ctx = await session.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const phone = (await session.openPage({ context: ctx })).page;
  const caption = await phone.locator('#metrics caption').innerText();
  assert.doesNotMatch(caption, /hover/, `no "hover" on a touch screen: "${caption}"`);
  assert.match(caption, /Ratio: over the shortest/, 'the headers are explained in the caption instead');
  assert.match(await phone.locator('.charts-title').innerText(), /touch to move the robot/);
  await ctx.close();
});

test('under simulated deuteranopia start and goal still differ: a disc and a square', async () => {
  const { page } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  const st = await settledState(page);
  // 6 px right and down of each centre: inside the goal's square (half-side 8), outside the
  // start's disc (radius 8 plus its rim).
  const pixel = (p) => page.evaluate(([x, y]) => {
    const c = document.getElementById('scene');
    const r = c.getBoundingClientRect();
    const k = c.width / r.width;
    return [...c.getContext('2d').getImageData(Math.round((x - r.left) * k), Math.round((y - r.top) * k), 1, 1).data].slice(0, 3);
  }, p);
  const corner = async (w) => { const [x, y] = await page.evaluate((q) => window.playground.worldToClient(q), w); return pixel([x + 6, y + 6]); };
  const near = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < 40;
  // (The picture of the settled plan is painted on the next frame.)
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const g = await corner(st.scene.goal);
  const s = await corner(st.scene.start);
  assert.ok(near(g, [180, 35, 24]), `the goal's square reaches its corner (pixel ${g})`);
  assert.ok(!near(s, [6, 118, 71]), `the start's disc does not (pixel ${s})`);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setEmulatedVisionDeficiency', { type: 'deuteranopia' });
  await page.locator('#scene').screenshot({ path: `${artifacts}/deuteranopia-s1.png` });
  await cdp.send('Emulation.setEmulatedVisionDeficiency', { type: 'none' });
  await page.context().close();
});

test('a refused edit is told next to the control that caused it, as well as under the outcome', async () => {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  // step_min above step_max, typed into its own box.
  const box = page.locator('#p-step_min');
  await box.scrollIntoViewIfNeeded();
  await box.fill('0.9');
  await box.press('Enter');
  const near = page.locator('.param:has(#p-step_min) + .near-message');
  await near.waitFor({ state: 'visible' });
  assert.match(await near.textContent(), /^Parameter step_min: /, 'the message follows the step_min row');
  assert.equal(await page.locator('#message').textContent(), await near.textContent(), 'and is the alert under the outcome too');
  const b = await box.boundingBox();
  const n = await near.boundingBox();
  assert.ok(n.y >= b.y && n.y - (b.y + b.height) < 40, `right under the box (box ends at ${b.y + b.height}, message at ${n.y})`);
  await page.screenshot({ path: `${artifacts}/message-near-param.png` });
  // A valid value clears both.
  await box.fill('0.05');
  await box.press('Enter');
  await page.waitForFunction(() => !document.querySelector('.near-message') && document.getElementById('message').hidden);
  // A sweep input error sits next to the Run button.
  await page.getByLabel('Scenes (per density)').fill('0');
  await page.getByRole('button', { name: 'Run sweep' }).click();
  const sweepNear = page.locator('#sweep-run').locator('xpath=..').locator('xpath=following-sibling::p[1]');
  assert.match(await sweepNear.textContent(), /^Robustness: scenes must be a whole number/, 'the sweep error follows its buttons');
  await page.context().close();
});

// Ours: the whole page by keyboard.
test('Tab reaches every visible control with a visible focus ring, and a scene is edited and played without a mouse', async () => {
  const { page, errors } = await session.openPage();
  await settle(page);
  // Every visible, enabled control the page shows now.
  const controls = await page.evaluate(() => {
    const sel = 'button, input:not([type="hidden"]), select, textarea, summary, [tabindex="0"], a[href]';
    return [...document.querySelectorAll(sel)]
      .filter((e) => !e.disabled && e.checkVisibility({ checkVisibilityCSS: true, contentVisibilityAuto: true }) && e.getClientRects().length > 0)
      .map((e, i) => { e.dataset.walk = String(i); return i; });
  });
  const reached = new Set();
  const noRing = [];
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  for (let k = 0; k < 600; k++) {
    await page.keyboard.press('Tab');
    const f = await page.evaluate(() => {
      const e = document.activeElement;
      if (!e || e === document.body) return null;
      const s = getComputedStyle(e);
      const ring = (s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) > 0) || s.boxShadow !== 'none';
      return { walk: e.dataset.walk ?? null, ring, name: e.id || e.getAttribute('aria-label') || e.textContent.trim().slice(0, 30) || e.tagName };
    });
    if (!f) continue;
    if (f.walk !== null && reached.has(f.walk)) break; // round the page once
    if (f.walk !== null) reached.add(f.walk);
    if (!f.ring) noRing.push(f.name);
  }
  const missed = await page.evaluate((got) => [...document.querySelectorAll('[data-walk]')]
    .filter((e) => !got.includes(e.dataset.walk))
    .map((e) => e.id || e.getAttribute('aria-label') || e.textContent.trim().slice(0, 40) || e.tagName), [...reached]);
  assert.deepEqual(missed, [], `every visible control takes focus by Tab (${reached.size} of ${controls.length} reached)`);
  assert.deepEqual(noRing, [], 'a focused control shows a focus ring');

  // Edit, plan and play by keyboard alone: the map takes the keys once focused.
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  let guard = 0;
  while (!(await page.evaluate(() => document.activeElement && document.activeElement.id === 'scene')) && guard++ < 200) await page.keyboard.press('Tab');
  assert.ok(guard < 200, 'the map is reached by Tab');
  const before = await settledState(page);
  await page.keyboard.press('s');
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  let s = await settledState(page);
  assert.ok(Math.abs(s.scene.start[0] - before.scene.start[0] - 0.5) < 1e-9, `arrows moved the start 0.5 m: ${before.scene.start} -> ${s.scene.start}`);
  await page.keyboard.press(']');
  await page.keyboard.press('Delete');
  s = await settledState(page);
  assert.equal(s.scene.obstacles.length, before.scene.obstacles.length - 1, 'Delete removed the selected obstacle');
  await page.keyboard.press('Control+z');
  s = await settledState(page);
  assert.equal(s.scene.obstacles.length, before.scene.obstacles.length, 'Ctrl+Z brought it back');
  guard = 0;
  while (!(await page.evaluate(() => document.activeElement && document.activeElement.id === 'play')) && guard++ < 200) await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  assert.equal((await page.evaluate(() => window.playground.playback().playing)), true, 'Enter on Play plays');
  guard = 0;
  while (!(await page.evaluate(() => document.activeElement && document.activeElement.id === 'preset-robust')) && guard++ < 300) await page.keyboard.press('Tab');
  await page.keyboard.press('Space');
  s = await settledState(page);
  assert.equal(s.improvements.tangent, true, 'Space on "Robust (ours)" switches the preset');
  assert.deepEqual(errors, []);
});
