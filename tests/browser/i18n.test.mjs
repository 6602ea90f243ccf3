// Ours: the page in Simplified Chinese and Spanish. Every string a visitor
// sees (text, tooltips, labels for assistive technology, the key, lessons, the Robustness
// panel, messages) is in the page's language, with no English left but names, units and
// numbers; the language comes from ?lang=, the switcher (kept over a reload, the scene too)
// or the browser; numbers read as prose in the locale's format and as data (CSV) in the
// file format's.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { startSession, settle } from './harness.mjs';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

// Words that may stay as they are in any language: names of things, of keys and of formats.
const NAMES = new Set(['APF', 'RRT', 'BARN', 'GNRON', 'LiDAR', 'Jackal', 'TangentBug', 'Bug', 'WebAssembly', 'Rust', 'wasm',
  'JSON', 'CSV', 'PNG', 'WebM', 'HTML', 'HTTP', 'ROS', 'Moving', 'Ctrl', 'Shift', 'Enter', 'Esc', 'Escape', 'Backspace', 'Delete',
  'Tab', 'Cmd', 'MediaRecorder', 'Wilson', 'make', 'serve', 'README', 'min', 'max', 'rad', 'log', 'English', 'Español']);
// English words no Spanish sentence has.
const STOPWORDS = /\b(the|and|with|of|to|is|are|for|from|this|that|its|when|what|where|which|shows|into|has|have|been|than)\b/i;

// Every text the visitor can see or hear: visible text nodes, and the title, aria-label and
// placeholder of visible elements (names, <code>, <kbd> and the language switcher aside).
async function shownTexts(page) {
  return page.evaluate(() => {
    const out = [];
    const visible = (el) => !!(el.offsetWidth || el.offsetHeight || el.getClientRects().length) && getComputedStyle(el).visibility !== 'hidden';
    const skip = (el) => el.closest('code, kbd, [translate="no"], script, style, #message, .near-message');
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!el || skip(el) || !visible(el) || !n.data.trim()) continue;
      out.push({ where: el.id || el.tagName, text: n.data.trim() });
    }
    for (const el of document.body.querySelectorAll('[title], [aria-label], [placeholder]')) {
      if (skip(el) || !visible(el)) continue;
      for (const a of ['title', 'aria-label', 'placeholder']) if (el.getAttribute(a)) out.push({ where: `${el.id || el.tagName}@${a}`, text: el.getAttribute(a) });
    }
    for (const label of window.playground.key()) out.push({ where: 'key', text: label });
    out.push({ where: 'title', text: document.title });
    return out;
  });
}

// What of `texts` reads as English: for Chinese any word of Latin letters that is not a name,
// for Spanish an English function word. Quoted titles (a paper's, a README section's) and
// identifiers (k_att, rho0, m/s, lessons/index.json) are names too.
function english(texts, code) {
  const left = [];
  for (const { where, text } of texts) {
    const bare = text.replace(/“[^”]*”|«[^»]*»|"[^"]*"/g, ' ');
    if (code === 'es') {
      const m = STOPWORDS.exec(bare);
      if (m) left.push(`${where}: "${text}" ("${m[1]}")`);
      continue;
    }
    for (const token of bare.match(/[A-Za-z0-9_./\-+^]+/g) ?? []) {
      if (!/^[A-Za-z]{3,}$/.test(token) || NAMES.has(token)) continue;
      left.push(`${where}: "${text}" ("${token}")`);
      break;
    }
  }
  return left;
}

// Bring most of the page on screen: the comparison, a lesson step, the split view, the
// Robustness panel with a small sweep, a selected obstacle and the shortcuts.
async function exercise(page) {
  await page.locator('#compare').check();
  await settle(page);
  await page.evaluate(() => window.playground.setPlanner('improved'));
  await page.locator('#sweep-fields').fill('2');
  await page.locator('#sweep-run').click();
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 60000 });
  await page.locator('#scene').focus();
  await page.keyboard.press(']');
  await settle(page);
}

for (const code of ['zh-Hans', 'es']) {
  test(`?lang=${code}: every string on screen is in that language, lessons and messages included`, async () => {
    const { page, errors } = await session.openPage({ url: `${session.base}?lang=${code}` });
    assert.equal(await page.evaluate(() => document.documentElement.lang), code, 'the page says its language');
    await exercise(page);
    let left = english(await shownTexts(page), code);
    assert.deepEqual(left, [], `no English left on the page in ${code}`);
    // A lesson step with its prediction, then revealed.
    await page.locator('#lesson-start').click();
    await page.waitForFunction(() => window.playground.lesson() !== null);
    await settle(page);
    left = english(await shownTexts(page), code);
    assert.deepEqual(left, [], `no English left in the first lesson step in ${code}`);
    await page.locator('.predict-option').first().click();
    await settle(page);
    left = english(await shownTexts(page), code);
    assert.deepEqual(left, [], `no English left after the prediction is revealed in ${code}`);
    // The split view, and the shortcuts dialog (its <kbd> keys kept inside the translation).
    await page.locator('#lesson-exit').click();
    // The reveal plays the run; paused here, or settling would wait out its 3000 steps.
    if (await page.evaluate(() => window.playground.playback().playing)) await page.locator('#play').click();
    await page.locator('#split-view').check();
    await settle(page);
    await page.locator('#shortcuts-open').click();
    left = english(await shownTexts(page), code);
    assert.deepEqual(left, [], `no English left in the split view and the shortcuts in ${code}`);
    assert.equal(await page.locator('#shortcuts kbd').count(), 25, 'every key of the shortcuts list is still a <kbd>');
    const missing = await page.evaluate(() => window.playground.language().missing);
    assert.deepEqual(missing, [], `every string the page asked for has a ${code} translation`);
    assert.deepEqual(errors, [], 'no page errors');
  });
}

test('numbers read as prose in the locale\'s format, as data in the file format\'s', async () => {
  const { page, errors } = await session.openPage({ url: `${session.base}?lang=es` });
  await page.evaluate(() => window.playground.setPlanner('improved'));
  const outcome = await page.locator('#outcome').textContent();
  assert.match(outcome, /\d,\d\dx/, `the outcome's ratio has a decimal comma in Spanish: ${outcome}`);
  assert.doesNotMatch(outcome, /\d\.\d/, `no decimal point in the Spanish outcome: ${outcome}`);
  const length = await page.locator('#metrics tbody tr:first-child td[data-col="length"]').textContent();
  assert.match(length, /^\d+,\d\d$/, `a metrics cell in Spanish: ${length}`);
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#save-csv').click()]);
  const csv = await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString('utf8'));
  const line = csv.split('\n')[2];
  assert.match(line, /^1,-?\d+(\.\d+)?,-?\d+(\.\d+)?,/, `the CSV keeps the decimal point and the comma separator: ${line}`);
  const state = await page.evaluate(() => window.playground.getState());
  assert.equal(typeof state.result.metrics.length, 'number', 'the hook\'s JSON keeps numbers');
  assert.deepEqual(errors, [], 'no page errors');
});

test('the switcher changes the language and keeps the scene; ?lang= and the browser choose it too', async () => {
  const context = await session.browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block', locale: 'en-US' });
  const { page } = await session.openPage({ context });
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'en', 'an English browser gets English');
  assert.equal(await page.locator('#play').textContent(), 'Play');
  const start = await page.evaluate(async () => {
    const s = window.playground.getState().scene;
    s.start = [s.start[0] + 0.25, s.start[1]];
    await window.playground.loadScenario(s);
    return s.start;
  });
  await page.locator('#lang').selectOption('zh-Hans');
  await page.waitForFunction(() => document.documentElement.lang === 'zh-Hans' && document.body.dataset.ready === 'true');
  await settle(page);
  assert.equal(await page.locator('#play').textContent(), '播放', 'the page reopened in Chinese');
  assert.deepEqual((await page.evaluate(() => window.playground.getState())).scene.start, start, 'the scene on screen is kept');
  // The choice is kept: the page without ?lang= opens in Chinese again.
  const again = await context.newPage();
  await again.goto(session.base);
  await again.waitForSelector('body[data-ready="true"]', { state: 'attached' });
  assert.equal(await again.evaluate(() => document.documentElement.lang), 'zh-Hans', 'the switcher\'s choice is remembered');
  // ?lang= wins over the remembered choice; an unknown one says so and keeps a known language.
  await again.goto(`${session.base}?lang=es`);
  await again.waitForSelector('body[data-ready="true"]', { state: 'attached' });
  assert.equal(await again.evaluate(() => document.documentElement.lang), 'es');
  await again.goto(`${session.base}?lang=xx`);
  await again.waitForSelector('body[data-ready="true"]', { state: 'attached' });
  assert.match(await again.locator('#message').textContent(), /xx/, 'an unknown lang= is named in a message');
  await context.close();
  // A browser set to Spanish (Mexico) opens in Spanish; one set to Chinese in Chinese.
  for (const [locale, want, play] of [['es-MX', 'es', 'Reproducir'], ['zh-CN', 'zh-Hans', '播放']]) {
    const ctx = await session.browser.newContext({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block', locale });
    const { page: p } = await session.openPage({ context: ctx });
    assert.equal(await p.evaluate(() => document.documentElement.lang), want, `a ${locale} browser gets ${want}`);
    assert.equal(await p.locator('#play').textContent(), play);
    await ctx.close();
  }
});

test('an embedded playground speaks the language its address names', async () => {
  const { page, errors } = await session.openPage({ url: `${session.base}?embed&controls=play,presets&lang=zh-Hans` });
  await settle(page);
  assert.match(await page.locator('#outcome').textContent(), /^结果/, 'the outcome line is in Chinese');
  assert.equal(await page.locator('#lang').isVisible(), false, 'no switcher in an embed');
  assert.deepEqual(english(await shownTexts(page), 'zh-Hans'), [], 'no English left in the embed');
  assert.deepEqual(errors, [], 'no page errors');
});

test('the locale files are the ones the page loads', () => {
  for (const code of ['zh-Hans', 'es']) {
    const file = JSON.parse(readFileSync(new URL(`../../www/locales/${code}.json`, import.meta.url), 'utf8'));
    assert.equal(file.locale, code);
    assert.ok(Object.keys(file.messages).length > 500, `${code} has the page's strings`);
  }
});
