// Ours: an axe-core audit (the npm `axe-core` package, injected into the
// page) of the screens a class meets: the first screen, a lesson step, the split view, the
// Robustness panel with its table, a selected shape with its Size and Turn boxes, and the phone
// layout. No serious or critical violation may appear.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { startSession, settle } from './harness.mjs';

const axeSource = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

async function audit(page, screen) {
  if (!(await page.evaluate(() => !!window.axe))) await page.addScriptTag({ content: axeSource });
  const bad = await page.evaluate(async () => (await window.axe.run(document, { resultTypes: ['violations'] })).violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => `${n.target.join(' ')}: ${n.failureSummary.replace(/\s+/g, ' ')}`).join(' | ')}`));
  assert.deepEqual(bad, [], `${screen}: no serious or critical accessibility violation`);
}

test('the first screen, a lesson step, the split view, a sweep and a selected shape pass axe', async () => {
  const { page, errors } = await session.openPage();
  await settle(page);
  await audit(page, 'the first screen (with the lesson offer)');
  await page.locator('#lesson-offer-yes').click();
  await page.waitForFunction(() => window.playground.lesson() !== null);
  await audit(page, 'a lesson step');
  await page.locator('#lesson-exit').click();
  await page.locator('#view-split').click();
  await settle(page);
  await audit(page, 'the split view');
  await page.locator('#view-overlay').click();
  await page.getByLabel('Scenes', { exact: true }).selectOption('random');
  await page.getByLabel('Scenes (per density)').fill('4');
  await page.getByRole('button', { name: 'Run sweep' }).click();
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 60000 });
  await audit(page, 'the Robustness panel with its table');
  await page.evaluate(() => window.playground.loadScenario({ name: 'a box', bounds: [0, 0, 10, 10], start: [1, 1], goal: [9, 9], obstacles: [{ box: { center: [5, 5], size: [2, 1], yaw: 0.3 } }] }));
  await settle(page);
  const c = await page.evaluate(() => window.playground.worldToClient([5, 5]));
  await page.mouse.click(c[0], c[1]);
  await page.waitForFunction(() => /a box/.test(document.getElementById('selection').textContent));
  await audit(page, 'a selected shape with its Size and Turn boxes');
  assert.deepEqual(errors, []);
});

test('the phone layout passes axe', async () => {
  const { page, errors } = await session.openPage({ width: 390, height: 844 });
  await settle(page);
  await audit(page, 'the phone layout');
  assert.deepEqual(errors, []);
});

test('the embed passes axe, with a lesson step and with its controls', async () => {
  for (const q of ['embed&scenario=s3_u_trap.json&controls=play,presets,toggles', 'embed&lesson=gnron&step=1&controls=play']) {
    const { page, errors, context } = await session.openPage({ url: `${session.base}index.html?${q}`, width: 640, height: 480 });
    await settle(page);
    await audit(page, `the embed (?${q})`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});
