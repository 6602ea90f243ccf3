// Links as the classroom's tool (headless Chromium, real clicks): a `#lesson=` or `#state=`
// link pasted into a tab that already has the page open takes effect there; a shared scene
// opens without the lesson offer over it; Share link says it copied; the Lessons menu names
// the lesson that runs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSession, selectScenario, settle, settledState, drag } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

// A share link of S5 with one disc moved and the sub-goal off, made in a page of its own.
async function makeShareLink() {
  const { page } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  await selectScenario(page, 's5_complex.json');
  const o = (await settledState(page)).scene.obstacles[3].center;
  await drag(page, o, [o[0] + 1.5, o[1] - 1]);
  await page.getByLabel(/sub-goal/i).uncheck();
  await settle(page);
  await page.getByRole('button', { name: 'Share link' }).click();
  const url = await page.locator('#share-url').inputValue();
  const want = await settledState(page);
  await page.context().close();
  return { url, want };
}

// Paste `url` into the address bar of the open tab (same document: only the hash changes).
async function paste(page, url) {
  await page.evaluate((u) => { location.href = u; }, url);
}

test('a share link pasted into an open tab opens its scene there, without the lesson offer', async () => {
  const { url, want } = await makeShareLink();
  // A fresh visitor (the lesson offer would show) with the page open on S3.
  const { page, errors } = await session.openPage();
  assert.ok(await page.locator('#lesson-offer').isVisible(), 'a first visit offers the lesson');
  await paste(page, url);
  await page.waitForFunction(() => !location.hash.startsWith('#state='), null, { timeout: 20000 });
  const got = await settledState(page);
  assert.deepEqual(got.scene, want.scene, 'the shared scene replaces the one on screen');
  assert.deepEqual(got.improvements, want.improvements, 'with its toggles');
  assert.deepEqual(got.result.path, want.result.path, 'and its plan');
  assert.equal(await page.locator('#lesson-offer').isVisible(), false, 'no lesson offer over a shared scene');
  assert.equal(await page.locator('#scenario').inputValue(), 'custom', 'the Scenario menu names a custom scene');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('a shared scene opened in a new tab shows no lesson offer over it', async () => {
  const { url, want } = await makeShareLink();
  const { page, errors } = await session.openPage({ url });
  const got = await settledState(page);
  assert.deepEqual(got.scene, want.scene);
  assert.equal(await page.locator('#lesson-offer').isVisible(), false,
    'a first visit through a share link opens the shared scene, not the lesson offer (its button would replace the scene)');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('a lesson link pasted into an open tab opens that step, and the Lessons menu names it', async () => {
  const { page, errors } = await session.openPage();
  await page.locator('#lesson-offer-no').click();
  const lessons = await page.evaluate(() => window.playground.lessons());
  assert.ok(lessons.length >= 2, 'at least two lessons');
  const second = lessons[1];
  await paste(page, `${session.base}#lesson=${encodeURIComponent(second.name)}&step=2`);
  await page.waitForFunction((n) => document.body.dataset.lesson === n, second.name, { timeout: 20000 });
  await settle(page);
  const active = await page.evaluate(() => window.playground.lesson());
  assert.equal(active.name, second.name, 'the pasted lesson runs');
  assert.equal(active.index, 1, 'at step 2');
  assert.equal(await page.locator('#lesson-select').inputValue(), second.name, 'the Lessons menu names the lesson that runs');
  // A share link pasted while a lesson runs leaves the lesson for the shared scene.
  const { url, want } = await makeShareLink();
  await paste(page, url);
  await page.waitForFunction(() => !document.body.dataset.lesson, null, { timeout: 20000 });
  const got = await settledState(page);
  assert.deepEqual(got.scene, want.scene, 'the shared scene is shown');
  assert.equal(await page.locator('#lesson').isVisible(), false, 'the lesson box is closed');
  assert.deepEqual(errors, []);
  await page.context().close();
});

test('Share link says that it copied, or where to copy from', async () => {
  const context = await session.browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const { page, errors } = await session.openPage({ context });
  await page.locator('#lesson-offer-no').click();
  assert.equal(await page.locator('#share-status').isVisible(), false, 'nothing said before a click');
  await page.getByRole('button', { name: 'Share link' }).click();
  await page.waitForFunction(() => document.getElementById('share-status').dataset.copied !== undefined);
  const status = await page.locator('#share-status').textContent();
  const copied = await page.locator('#share-status').getAttribute('data-copied');
  assert.equal(copied, 'true', `with the clipboard allowed the link is copied: ${status}`);
  assert.match(status, /^Link copied to the clipboard/);
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), await page.locator('#share-url').inputValue(),
    'the clipboard holds the link shown in the box');
  assert.deepEqual(errors, []);
  await context.close();
  // Without the permission the page says where the link is.
  const plain = await session.openPage();
  await plain.page.locator('#lesson-offer-no').click();
  await plain.page.evaluate(() => { Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new Error('denied')) } }); });
  await plain.page.getByRole('button', { name: 'Share link' }).click();
  await plain.page.waitForFunction(() => document.getElementById('share-status').dataset.copied === 'false');
  assert.match(await plain.page.locator('#share-status').textContent(), /copy it with Ctrl\+C/);
  await plain.page.context().close();
});
