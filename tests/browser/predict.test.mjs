// Prediction as a real exercise (headless Chromium, real clicks and keys): nothing on the page
// gives the answer before the reveal (the "Look for" line, the map's description), a point can
// be placed by keyboard, the learner's mark is drawn beside where the robot really went, and
// a tally of the session's predictions is kept.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, settle, settledState, artifacts } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('no lesson gives its prediction away before the reveal', async () => {
  const { page, errors } = await session.openPage();
  const lessons = await page.evaluate(() => window.playground.lessons());
  let asked = 0;
  for (const lesson of lessons) {
    for (let k = 0; k < lesson.steps.length; k++) {
      const s = lesson.steps[k];
      if (!s.predict) continue;
      asked += 1;
      await page.goto('about:blank');
      await page.goto(`${session.base}#lesson=${lesson.name}&step=${k + 1}`);
      await page.waitForSelector('body[data-ready="true"]', { state: 'attached' });
      await page.waitForFunction((i) => window.playground.lesson()?.index === i, k);
      await settle(page);
      const where = `${lesson.name} step ${k + 1}`;
      const look = await page.locator('#lesson-look').textContent();
      if (s.look) {
        assert.ok(!look.includes(s.look), `${where}: "Look for" must wait for the prediction, it says: ${look}`);
        assert.match(look, /shown once you have made your prediction/);
      }
      const desc = await page.locator('#scene-desc').textContent();
      assert.doesNotMatch(desc, /Outcome \(|reached the goal|steps/, `${where}: the map's description keeps the secret: ${desc}`);
      assert.match(desc, /hidden until you make your prediction/);
      if (s.predict.kind === 'choice') {
        if (s.predict.explain) {
          const box = await page.locator('#lesson').textContent();
          assert.ok(!box.includes(s.predict.explain), `${where}: the lesson box does not state the answer "${s.predict.explain}"`);
        }
        await page.locator('#lesson-options .predict-option').nth(s.predict.answer).click();
      } else {
        await page.locator('#lesson-predict-place').click();
      }
      await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'true');
      if (s.look) assert.equal(await page.locator('#lesson-look').textContent(), `Look for: ${s.look}`, `${where}: shown after the reveal`);
    }
  }
  assert.ok(asked >= 6, `six lessons ask for a prediction, found ${asked}`);
  const t = await page.evaluate(() => window.playground.tally());
  assert.equal(t.total, asked, 'the tally of this tab\'s session counts each step predicted once');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('the U-trap point is placed by keyboard, drawn beside the real trap, and the tally counts it', async () => {
  const { page, errors } = await session.openPage({ url: `${session.base}#lesson=u-trap` });
  await page.waitForFunction(() => window.playground.lesson()?.index === 0);
  await settle(page);
  assert.equal(await page.locator('#lesson-next').isDisabled(), true, 'Next waits for the prediction');
  assert.equal(await page.locator('#lesson-tally').textContent(), '', 'no tally before the first prediction');
  // Keyboard only: Tab into the x box, type, Tab to y, type, Enter.
  await page.locator('#lesson-predict-x').focus();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('10');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('9');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'true');
  await page.waitForFunction(() => document.getElementById('lesson-status').dataset.done === 'true', null, { timeout: 15000 });
  assert.equal(await page.locator('#lesson-next').isDisabled(), false, 'Next is enabled once the point is placed');
  const st = await settledState(page);
  const trap = st.result.events.find((e) => e.kind === 'trap').point;
  const mark = await page.evaluate(() => window.playground.predictionMark());
  assert.deepEqual(mark.mark, [10, 9], 'the learner\'s mark is drawn where it was typed');
  assert.deepEqual(mark.target, trap, 'beside where the robot really got stuck');
  assert.equal(mark.label, 'where it got stuck');
  const verdict = await page.locator('#lesson-verdict').textContent();
  assert.match(verdict, /^Your mark is [\d.]+ m from where the robot got stuck/);
  await page.locator('#scene').screenshot({ path: `${artifacts}/prediction-mark.png` });
  // The tally: one prediction so far, right or not as the verdict said.
  const right = /well predicted/.test(verdict);
  assert.deepEqual(await page.evaluate(() => window.playground.tally()), { right: right ? 1 : 0, total: 1 });
  assert.equal(await page.locator('#lesson-tally').textContent(), `Your predictions this session: ${right ? 1 : 0} of 1 right.`);
  // A second lesson's prediction adds to it; predicting the same step again does not.
  await page.evaluate(() => { location.hash = '#lesson=adaptive'; });
  await page.waitForFunction(() => window.playground.lesson()?.name === 'adaptive');
  await settle(page);
  await page.locator('#lesson-options .predict-option').nth(2).click();
  await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'true');
  assert.deepEqual(await page.evaluate(() => window.playground.tally()), { right: (right ? 1 : 0) + 1, total: 2 });
  await page.evaluate(() => { location.hash = '#lesson=adaptive&step=1'; });
  await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'false');
  await page.locator('#lesson-options .predict-option').nth(0).click();
  await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'true');
  assert.equal((await page.evaluate(() => window.playground.tally())).total, 2, 'a step is counted once');
  // A point off the map is refused with the map's extent.
  await page.evaluate(() => { location.hash = '#lesson=u-trap&step=1'; });
  await page.waitForFunction(() => document.getElementById('lesson-predict').dataset.predicted === 'false');
  await page.locator('#lesson-predict-x').fill('500');
  await page.locator('#lesson-predict-place').click();
  assert.match(await page.locator('#lesson-verdict').textContent(), /^Type a spot on the map: x from/);
  assert.equal(await page.locator('#lesson-predict').getAttribute('data-predicted'), 'false');
  assert.deepEqual(errors, []);
  await page.context().close();
});
