// The forces a lesson asks the learner to watch during Play are drawn while it plays
// (headless Chromium, the Play button): at every sampled frame the key lists the force
// arrows and the readout gives the forces at the robot's own step, never "being computed".
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('while playing, the force arrows and the readout follow the robot', async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's3_u_trap.json');
  await page.locator('#preset-improved').click();
  await settle(page);
  const n = (await settledState(page)).result.path.length / 2;
  await page.locator('#speed').fill('15');
  await page.locator('#scene').scrollIntoViewIfNeeded();
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForFunction(() => window.playground.playback().index > 3);
  const samples = [];
  for (let k = 0; k < 8; k++) {
    await page.waitForTimeout(60);
    samples.push(await page.evaluate(() => ({
      playing: window.playground.playback().playing,
      index: window.playground.playback().index,
      arrows: window.playground.key().some((l) => l.startsWith('F_att')),
      readout: document.getElementById('readout').textContent,
    })));
  }
  const playing = samples.filter((s) => s.playing && s.index < n - 1);
  assert.ok(playing.length >= 4, `sampled while playing: ${JSON.stringify(samples.map((s) => s.index))}`);
  for (const s of playing) {
    assert.ok(s.arrows, `the force arrows are drawn at step ${s.index} while playing`);
    assert.doesNotMatch(s.readout, /being computed/, `the readout has the forces at step ${s.index}: ${s.readout}`);
    assert.match(s.readout, /F_att +\(Eq\. 2\)/);
  }
  const indices = playing.map((s) => s.index);
  assert.ok(new Set(indices).size > 1, `the robot moved between samples: ${indices}`);
  assert.deepEqual(errors, []);
  await page.context().close();
});
