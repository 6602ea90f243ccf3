// Ours: the planners' colours stay apart for everyone. Each colour is seen
// as a viewer with protanopia, deuteranopia or tritanopia sees it (Machado, Oliveira and
// Fernandes 2009, severity 1, in linear RGB), and every pair must stay at least 20 units apart
// in CIELAB (CIE76): well beyond "just noticeable" (about 2.3) for thin dashed lines. Each
// ghost also has its own dash pattern, so colour is never the only cue.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PLANNER_RGB } from '../../www/js/canvas/palette.js';
import { GHOSTS } from '../../www/js/state/model.js';

const VISION = {
  normal: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
  protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
  deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]],
  tritanopia: [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]],
};

function lab(rgb, m) {
  const lin = rgb.map((c) => { const v = c / 255; return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; });
  const v = m.map((row) => Math.min(1, Math.max(0, row[0] * lin[0] + row[1] * lin[1] + row[2] * lin[2])));
  const X = (0.4124 * v[0] + 0.3576 * v[1] + 0.1805 * v[2]) / 0.95047;
  const Y = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
  const Z = (0.0193 * v[0] + 0.1192 * v[1] + 0.9505 * v[2]) / 1.08883;
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116);
  return [116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))];
}

test('every pair of planner colours stays apart under each common colour-vision deficiency', () => {
  const names = Object.keys(PLANNER_RGB);
  const close = [];
  for (const [vision, m] of Object.entries(VISION)) {
    for (let i = 0; i < names.length; i++) {
      for (let j = i + 1; j < names.length; j++) {
        const [a, b] = [lab(PLANNER_RGB[names[i]], m), lab(PLANNER_RGB[names[j]], m)];
        const d = Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        if (d < 20) close.push(`${names[i]} and ${names[j]} under ${vision}: ${d.toFixed(1)}`);
      }
    }
  }
  assert.deepEqual(close, [], 'pairs closer than 20 CIELAB units');
});

test('the simulation is the published one: pure red and green collapse for deuteranopes', () => {
  const [r, g] = [lab([255, 0, 0], VISION.deuteranopia), lab([0, 255, 0], VISION.deuteranopia)];
  const dHue = Math.hypot(r[1] - g[1], r[2] - g[2]);
  const [rn, gn] = [lab([255, 0, 0], VISION.normal), lab([0, 255, 0], VISION.normal)];
  assert.ok(dHue < 0.3 * Math.hypot(rn[1] - gn[1], rn[2] - gn[2]), `red and green lose most of their hue difference: ${dHue}`);
});

test('every ghost has its own colour and its own dash pattern', () => {
  assert.equal(new Set(GHOSTS.map(([, c]) => c)).size, GHOSTS.length);
  assert.equal(new Set(GHOSTS.map(([, , d]) => d.join(','))).size, GHOSTS.length);
});

test('every map colour the page paints with is a CSS token of www/style.css, and no literal is left beside them', async () => {
  const { readFileSync, readdirSync } = await import('node:fs');
  const { tokenOf } = await import('../../www/js/canvas/colors.js');
  const dir = new URL('../../www/js/canvas/', import.meta.url);
  const css = readFileSync(new URL('../../www/style.css', import.meta.url), 'utf8');
  for (const f of readdirSync(dir).filter((n) => n.endsWith('.js') && n !== 'colors.js' && n !== 'palette.js')) {
    const src = readFileSync(new URL(f, dir), 'utf8');
    for (const [, name] of src.matchAll(/\bC\.([a-zA-Z]+)/g)) {
      const token = tokenOf(name);
      assert.ok(css.includes(`${token}:`), `${f} paints with C.${name}: www/style.css must define ${token}`);
    }
    const literals = src.match(/'#[0-9a-fA-F]{3,8}'|'rgba?\([^']*\)'/g) ?? [];
    assert.deepEqual(literals, [], `${f} paints with colours of its own; name them in www/style.css (--map-*) and use C`);
  }
});
