// Ours: the playground embedded in a page of another origin. The host page
// (http://host.example, served by the test) loads www/embed.js from the playground's server
// and drives <apf-playground> through the frame's postMessage API; a frame hears only the
// origins of its allow list; the embed shows the map, the outcome line and its chosen
// controls, sized to its frame, and never touches the visitor's saved scene; *Copy embed
// code* gives a snippet that shows the scene on screen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { startSession, settledState } from './harness.mjs';

let session;
// Two host pages' servers on other ports of the loopback: other origins than the playground's
// (a page on a public origin may not load from the loopback, so the hosts are local too).
const hosts = [];
async function hostServer() {
  const pages = new Map();
  const server = createServer((req, res) => {
    const body = pages.get(req.url.split('?')[0]);
    res.writeHead(body ? 200 : 404, { 'content-type': 'text/html' });
    res.end(body ?? 'not found');
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  hosts.push(server);
  return { origin: `http://127.0.0.1:${server.address().port}`, pages };
}
let HOST;
let OTHER;
before(async () => {
  session = await startSession();
  HOST = await hostServer();
  OTHER = await hostServer();
});
after(async () => {
  for (const h of hosts) h.close();
  await session?.close();
});

// A context for the host pages (`pages`: path -> HTML on each server).
async function hostContext(pages) {
  for (const [server, path, html] of pages) server.pages.set(path, html);
  return session.browser.newContext({ viewport: { width: 1000, height: 800 }, serviceWorkers: 'block' });
}

function frameOf(page) {
  const f = page.frames().find((fr) => fr.url().includes('embed'));
  assert.ok(f, `an embedded frame: ${page.frames().map((fr) => fr.url()).join(', ')}`);
  return f;
}

test('a host page on another origin drives the embedded playground through the API', async () => {
  const html = `<!doctype html><html><head><title>Course notes</title></head><body>
    <h1>Local minima</h1>
    <script src="${session.base}embed.js"></script>
    <apf-playground scenario="s3_u_trap.json" planner="traditional" controls="play,presets" height="460px"></apf-playground>
    </body></html>`;
  const context = await hostContext([[HOST, '/notes.html', html]]);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${HOST.origin}/notes.html`);
  await page.evaluate(() => document.querySelector('apf-playground').ready());
  const el = 'apf-playground';
  const call = (method, arg) => page.evaluate(([m, a, sel]) => document.querySelector(sel)[m](a)
    .then((r) => ({ ok: true, r }), (e) => ({ ok: false, message: e.message })), [method, arg, el]);

  let a = await call('result');
  assert.ok(a.ok, `apf:result answers: ${JSON.stringify(a)}`);
  assert.equal(a.r.type, 'apf:result');
  assert.ok(Number.isInteger(a.r.id), 'the answer carries the request id');
  assert.notEqual(a.r.result.outcome, 'reached', `the U-trap traps traditional APF: ${a.r.result.outcome}`);
  assert.ok(Array.isArray(a.r.result.path) && a.r.result.metrics, 'the result in the hook\'s getState().result shape');

  a = await call('set', { planner: 'improved' });
  assert.ok(a.ok, JSON.stringify(a));
  assert.equal(a.r.result.outcome, 'reached', 'the improved planner escapes the trap');
  a = await call('set', { params: { k_rep: 120 }, toggles: { subgoal: true } });
  assert.ok(a.ok, JSON.stringify(a));
  const frame = frameOf(page);
  assert.equal((await frame.evaluate(() => window.playground.getState().params.k_rep)), 120, 'params set through the API');

  const scene = { name: 'API scene', bounds: [0, 0, 10, 10], start: [1, 1], goal: [9, 9], obstacles: [{ center: [5, 5], radius: 1 }] };
  a = await call('load', scene);
  assert.ok(a.ok, JSON.stringify(a));
  assert.equal(a.r.result.outcome, 'reached');
  assert.equal((await frame.evaluate(() => window.playground.getState().scene.name)), 'API scene');

  a = await call('step');
  assert.ok(a.ok && a.r.playback.index === 1, `apf:step moves the robot one step: ${JSON.stringify(a.r && a.r.playback)}`);
  a = await call('play');
  assert.ok(a.ok && a.r.playback.playing, `apf:play starts playback: ${JSON.stringify(a.r && a.r.playback)}`);

  // Errors come back as apf:error with the same id, and the scene is kept.
  a = await call('set', { planner: 'nope' });
  assert.ok(!a.ok && /unknown planner preset "nope"/.test(a.message), `a bad planner: ${JSON.stringify(a)}`);
  a = await call('set', { toggles: { field: 'yes' } });
  assert.ok(!a.ok && /must be true or false/.test(a.message), JSON.stringify(a));
  a = await call('set', { params: { rho0: -1 } });
  assert.ok(!a.ok && /rho0/.test(a.message), JSON.stringify(a));
  a = await call('load', { bounds: [0, 0, 10], start: [1, 1], goal: [9, 9], obstacles: [] });
  assert.ok(!a.ok && /bounds: invalid length 3, expected an array of length 4/.test(a.message), `an invalid scenario: ${JSON.stringify(a)}`);
  assert.equal((await frame.evaluate(() => window.playground.getState().scene.name)), 'API scene', 'the scene is kept');
  // Raw messages: an unknown type answered with an error of the same id.
  const raw = await page.evaluate(() => new Promise((resolve) => {
    const f = document.querySelector('apf-playground iframe');
    addEventListener('message', (e) => { if (e.data && e.data.id === 'x1') resolve(e.data); });
    f.contentWindow.postMessage({ type: 'apf:fly', id: 'x1' }, new URL(f.src).origin);
  }));
  assert.equal(raw.type, 'apf:error');
  assert.match(raw.message, /unknown request type "apf:fly"/);

  // The embed: map, outcome line and the chosen controls only, inside its frame.
  const layout = await frame.evaluate(() => {
    const vis = (sel) => { const e = document.querySelector(sel); return !!e && e.getBoundingClientRect().height > 0 && getComputedStyle(e).display !== 'none'; };
    const c = document.getElementById('scene').getBoundingClientRect();
    return { header: vis('header'), panel: vis('aside.panel'), charts: vis('#charts'), toolbar: vis('.toolbar'), canvas: c.height > 100, bottom: c.bottom,
      outcome: vis('#outcome'), play: vis('#play'), presets: vis('#preset-improved'), height: innerHeight, scroll: document.documentElement.scrollHeight };
  });
  assert.deepEqual({ header: layout.header, panel: layout.panel, charts: layout.charts, toolbar: layout.toolbar },
    { header: false, panel: false, charts: false, toolbar: false }, `nothing else shows: ${JSON.stringify(layout)}`);
  assert.ok(layout.canvas && layout.outcome && layout.play && layout.presets, `the map, the outcome and the chosen controls: ${JSON.stringify(layout)}`);
  assert.ok(layout.bottom <= layout.height + 1 && layout.scroll <= layout.height + 1, `sized to its frame: ${JSON.stringify(layout)}`);
  // The frame's presets work by click too.
  await frame.locator('#preset-robust').click();
  assert.equal((await frame.evaluate(async () => { await window.playground.settled(); return window.playground.getState().improvements.tangent; })), true);
  assert.deepEqual(errors, [], 'no page errors in the host');
  await context.close();
});

test('a frame hears only the origins of its allow list', async () => {
  const probe = (query) => `<!doctype html><html><body><iframe id="f" src="${session.base}index.html?embed${query}" style="width:600px;height:400px"></iframe>
    <script>
      window.answers = []; window.readies = 0;
      addEventListener('message', (e) => { if (e.data && e.data.type === 'apf:ready') window.readies++; else window.answers.push(e.data); });
    </script></body></html>`;
  const context = await hostContext([[HOST, '/probe.html', probe('')], [OTHER, '/probe.html', probe(`&origin=${encodeURIComponent(OTHER.origin)}`)]]);
  for (const [origin, heard] of [[HOST, false], [OTHER, true]]) {
    const page = await context.newPage();
    await page.goto(`${origin.origin}/probe.html`);
    const frame = await (await page.$('#f')).contentFrame();
    await frame.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 30000 });
    await page.evaluate((target) => {
      document.getElementById('f').contentWindow.postMessage({ type: 'apf:result', id: 7 }, target);
    }, new URL(session.base).origin);
    // An allowed origin is answered (however busy the machine); a refused one is given time to
    // be answered and must not be.
    if (heard) await page.waitForFunction(() => window.answers.length > 0 && window.readies > 0, null, { timeout: 30000 });
    else await page.waitForTimeout(1500);
    const got = await page.evaluate(() => ({ answers: window.answers, readies: window.readies }));
    if (heard) {
      assert.equal(got.readies, 1, `the frame says apf:ready to an allowed origin: ${JSON.stringify(got)}`);
      assert.equal(got.answers.length, 1, `an allowed origin is answered: ${JSON.stringify(got)}`);
      assert.equal(got.answers[0].id, 7);
      assert.equal(got.answers[0].type, 'apf:result');
    } else {
      assert.deepEqual(got, { answers: [], readies: 0 }, 'a frame without an allow list neither answers nor announces itself to another origin');
    }
    await page.close();
  }
  await context.close();
});

test('Copy embed code gives a snippet that shows the scene on screen, and an embed keeps the saved scene', async () => {
  const { page, context } = await session.openPage();
  await page.evaluate(() => window.playground.loadScenario({ name: 'Notes scene', bounds: [0, 0, 12, 8], start: [1, 4], goal: [11, 4], obstacles: [{ center: [6, 4.2], radius: 1.2 }, { center: [8, 2], radius: 0.6 }] }));
  await page.evaluate(() => window.playground.setPlanner('guided'));
  const mine = await settledState(page);
  await page.waitForTimeout(400); // the scene is saved
  const key = await page.evaluate(() => Object.keys(localStorage).find((k) => localStorage.getItem(k).includes('Notes scene')));
  assert.ok(key, 'the scene on screen is saved');
  const savedBefore = await page.evaluate((k) => localStorage.getItem(k), key);
  await page.locator('#embed-copy').click();
  const code = await page.locator('#embed-code').inputValue();
  assert.match(code, /<script src="http:\/\/127\.0\.0\.1:\d+\/embed\.js"><\/script>/, code);
  assert.match(code, /<apf-playground [^>]*planner='guided'/, code);
  // The snippet in a page of another origin shows the same scene with the same planner.
  const host = await hostContext([[HOST, '/snippet.html', `<!doctype html><html><body>${code}</body></html>`]]);
  const hp = await host.newPage();
  await hp.goto(`${HOST.origin}/snippet.html`);
  const r = await hp.evaluate(() => document.querySelector('apf-playground').result());
  assert.equal(r.result.outcome, mine.result.outcome);
  assert.equal(r.result.path.length, mine.result.path.length, 'the same plan');
  assert.equal(await frameOf(hp).evaluate(() => window.playground.getState().scene.name), 'Notes scene');
  await host.close();
  // An embed on the playground's own origin (same storage) shows its own scene and leaves
  // the visitor's saved scene alone.
  const embedded = await context.newPage();
  await embedded.goto(`${session.base}index.html?embed&scenario=s5_complex.json&controls=play`);
  await embedded.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 30000 });
  assert.notEqual(await embedded.evaluate(() => window.playground.getState().scene.name), 'Notes scene', 'the embed opens its own scenario, not the saved scene');
  await embedded.evaluate(() => window.playground.setPlanner('robust'));
  await embedded.waitForTimeout(400);
  assert.equal(await embedded.evaluate((k) => localStorage.getItem(k), key), savedBefore, 'the saved scene is untouched by the embed');
  assert.equal(await embedded.locator('#lesson-offer').isVisible(), false, 'no lesson offer in an embed');
  await context.close();
});

test('an embed opens a lesson step and says what in its address it could not read', async () => {
  const { page, context } = await session.openPage({ url: `${session.base}index.html?embed&lesson=u-trap&step=2&controls=play,toggles,warp` });
  const lesson = await page.evaluate(() => window.playground.lesson());
  assert.equal(lesson && lesson.name, 'u-trap');
  assert.equal(lesson.index, 1, 'step 2 (index 1)');
  assert.equal(await page.locator('#lesson').isVisible(), true, 'the lesson box shows in the embed');
  assert.equal(await page.locator('#t-field').isVisible(), true, 'the toggles asked for');
  const msg = await page.locator('#message').textContent();
  assert.match(msg, /unknown control "warp"/, msg);
  await context.close();
});
