// Ours: a teacher takes a run to a slide: the playback recorded as WebM,
// and a share link that reopens the run at the same moment.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('Record video records the playback from its start as a WebM video', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's1_open.json');
  await settle(page);
  await page.fill('#speed', '300');
  await page.locator('#speed').dispatchEvent('input');
  const download = page.waitForEvent('download', { timeout: 30000 }).catch(() => null);
  await page.locator('#record').click();
  assert.equal(await page.locator('#record').getAttribute('aria-pressed'), 'true');
  assert.equal(await page.locator('#record').textContent(), 'Stop recording');
  await page.waitForFunction(() => window.playground.lastRecording() !== null, null, { timeout: 30000 });
  const rec = await page.evaluate(() => window.playground.lastRecording());
  assert.match(rec.type, /^video\/webm/, `a WebM video (${rec.type})`);
  assert.ok(rec.size > 1000, `the video holds frames (${rec.size} bytes)`);
  const pb = await page.evaluate(() => window.playground.playback());
  const n = (await page.evaluate(() => window.playground.getState())).result.path.length;
  assert.equal(pb.index, n - 1, 'the recording played the run to its end');
  assert.equal(await page.locator('#record').textContent(), 'Record');
  const d = await download;
  if (d) assert.equal(d.suggestedFilename(), 'apf-playback.webm');
  assert.deepEqual(errors, [], 'no page errors');
});

test('the video is captioned with the planner\'s decision at each moment (ours)', async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's3_u_trap.json');
  await page.evaluate(() => window.playground.setPlanner('improved'));
  await settle(page);
  // 40 steps a second: the trap's ten steps (19 to 29) last a quarter of a second, so at
  // least one frame shows them even on a busy machine drawing a few frames a second.
  await page.fill('#speed', '40');
  await page.locator('#speed').dispatchEvent('input');
  await page.locator('#record').click();
  await page.waitForFunction(() => window.playground.lastRecording() !== null, null, { timeout: 60000 });
  const rec = await page.evaluate(() => window.playground.lastRecording());
  const trap = (await page.evaluate(() => window.playground.getState())).result.events.find((e) => e.kind === 'trap');
  assert.ok(rec.captions.some((c) => c.startsWith('field+subgoal') || c.includes(' · step ')), `captions name the planner and the step: ${rec.captions.slice(0, 3)}`);
  assert.ok(rec.captions.some((c) => c.includes(`trap detected at step ${trap.step}: head for the sub-goal`)), `a caption quotes the trap's decision (step ${trap.step}): ${rec.captions.join(' / ')}`);
  assert.ok(rec.captions.some((c) => /follow the field toward the goal/.test(c)), 'and the moments before it');
  assert.deepEqual(errors, [], 'no page errors');
});

test('a share link made during playback reopens the run at that moment', async () => {
  const { page, errors } = await session.openPage();
  await selectScenario(page, 's3_u_trap.json');
  await page.evaluate(() => window.playground.setPlanner('improved'));
  await settle(page);
  // Step the robot to index 5, then share.
  for (let k = 0; k < 5; k++) await page.locator('#step').click();
  assert.equal((await page.evaluate(() => window.playground.playback())).index, 5);
  await page.locator('#share').click();
  const url = await page.locator('#share-url').inputValue();
  assert.match(url, /#state=/, url);
  const { page: other } = await session.openPage({ url });
  await settle(other);
  assert.equal((await other.evaluate(() => window.playground.playback())).index, 5, 'the shared link opens the run at step 5');
  assert.equal((await other.evaluate(() => window.playground.getState())).improvements.subgoal, true, 'with the shared toggles');
  // In a lesson the link names the lesson step and the moment.
  const first = (await page.evaluate(() => window.playground.lessons()))[0];
  const { page: lesson } = await session.openPage({ url: `${session.base}#lesson=${first.name}&step=2` });
  await settle(lesson);
  for (let k = 0; k < 3; k++) await lesson.locator('#step').click();
  await lesson.locator('#share').click();
  const lessonUrl = await lesson.locator('#share-url').inputValue();
  assert.match(lessonUrl, new RegExp(`#lesson=${first.name}&step=2&at=3$`), lessonUrl);
  const { page: again } = await session.openPage({ url: lessonUrl });
  await settle(again);
  await again.waitForFunction(() => window.playground.playback().index === 3, null, { timeout: 10000 });
  const active = await again.evaluate(() => window.playground.lesson());
  assert.equal(active.name, first.name);
  assert.equal(active.index, 1, 'the same lesson step');
  assert.deepEqual(errors, [], 'no page errors');
});
