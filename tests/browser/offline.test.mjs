// Ours: the offline copy. After one visit the page, its planners, a lesson,
// the scenarios and the Robustness panel work with the network off; a newer version waits
// until the page says it is ready, then replaces the old one whole.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, settle, selectScenario } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

async function visit(context) {
  const { page, errors } = await session.openPage({ context });
  // The first visit's worker fills its copy and takes the page over.
  await page.waitForFunction(() => window.playground.offline().controlled, null, { timeout: 60000 });
  return { page, errors };
}

test('after one visit the page works offline: plans, scenarios, a lesson and a sweep', async () => {
  const context = await session.browser.newContext({ serviceWorkers: 'allow' });
  const { page, errors } = await visit(context);
  const v = await page.evaluate(() => window.playground.offline());
  assert.match(v.version, /^[0-9a-f]{16}$/, `the copy has a version: ${JSON.stringify(v)}`);
  const manifest = await page.evaluate(async () => (await fetch('manifest.webmanifest')).json());
  assert.equal(manifest.display, 'standalone', 'the manifest makes it installable');
  await context.setOffline(true);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 30000 });
  assert.equal(await page.evaluate(() => navigator.onLine), false, 'the browser is offline');
  // Another scenario, a world of walls and a planner of ours.
  await selectScenario(page, 's5_complex.json');
  await page.evaluate(() => window.playground.setPlanner('guided'));
  let s = await page.evaluate(() => window.playground.getState());
  assert.equal(s.result.outcome, 'reached', `guided plans offline: ${s.result.outcome}`);
  await selectScenario(page, 'worlds/maze.json');
  s = await page.evaluate(() => window.playground.getState());
  assert.ok(s.scene.obstacles.some((o) => o.wall), 'the maze of walls opened offline');
  // A lesson's text comes from the copy.
  const lessons = await page.evaluate(() => window.playground.lessons());
  assert.ok(lessons.length >= 8, `every lesson is there: ${lessons.length}`);
  // The Robustness panel's workers start from the copy too.
  await page.getByLabel('Scenes', { exact: true }).selectOption('random');
  await page.getByLabel('Scenes (per density)').fill('4');
  await page.getByRole('button', { name: 'Run sweep' }).click();
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 60000 });
  assert.deepEqual(errors, [], 'no page errors offline');
  await context.close();
});

test('a newer version waits, the page says so, and Reload hands the page over whole', async () => {
  const context = await session.browser.newContext({ serviceWorkers: 'allow' });
  const { page, errors } = await visit(context);
  const v1 = (await page.evaluate(() => window.playground.offline())).version;
  assert.equal(await page.locator('#update-note').isVisible(), false, 'no note while the copy is current');
  // A new version of the page, as a deploy makes one: a worker of another version registers.
  await page.evaluate(() => navigator.serviceWorker.register('sw.js?v=next-version'));
  await page.locator('#update-note').waitFor({ state: 'visible', timeout: 60000 });
  assert.equal((await page.evaluate(() => window.playground.offline())).updateReady, true);
  // The old copy still serves the page until the user agrees.
  assert.deepEqual(await page.evaluate(async () => (await caches.keys()).sort()), [`apf-${v1}`, 'apf-next-version'].sort(), 'both copies while the new one waits');
  await Promise.all([page.waitForEvent('load'), page.locator('#update-reload').click()]);
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 30000 });
  const sw = await page.evaluate(() => navigator.serviceWorker.controller.scriptURL);
  assert.match(sw, /v=next-version/, `the new version serves the page: ${sw}`);
  assert.ok((await page.evaluate(() => caches.keys())).includes('apf-next-version'), 'from its own copy');
  // (The reloaded page then finds the server's files are another version than the one serving
  // it, so it registers that one in turn: the note comes back for it.)
  await page.locator('#update-note').waitFor({ state: 'visible', timeout: 60000 });
  assert.deepEqual(errors, [], 'no page errors');
  await context.close();
});
