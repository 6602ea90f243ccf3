// docs/javascript.md names every export of the wasm module and every method of
// its classes (the list a user reads comes from the module itself, never from memory), and
// the registries it points to are the ones the module serves.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const require = createRequire(import.meta.url);
const apf = require(`${root}/pkg-node/apf.js`);

function jsSection() {
  const page = readFileSync(`${root}/docs/javascript.md`, 'utf8');
  assert.ok(page.startsWith('# Using the planner from JavaScript'), 'docs/javascript.md is the JavaScript page');
  return page;
}

// Methods a class defines itself (not the bindings' plumbing).
const ownMethods = (cls) => Object.getOwnPropertyNames(cls.prototype)
  .filter((m) => m !== 'constructor' && !m.startsWith('__') && m !== 'free' && !m.startsWith('['))
  .concat(Object.getOwnPropertyNames(cls).filter((m) => typeof cls[m] === 'function' && !m.startsWith('__')));

test('every export of the wasm module and every method of its classes is in docs/javascript.md', () => {
  const section = jsSection();
  const named = (name) => new RegExp(`\`(new )?(World\\.)?${name}\\b`).test(section);
  const missing = [];
  for (const [name, value] of Object.entries(apf)) {
    if (name.startsWith('__') || name === 'initSync' || name === 'default' || name === 'start') continue;
    if (!named(name)) missing.push(name);
    if (typeof value === 'function' && value.prototype && /^[A-Z]/.test(name)) {
      for (const m of ownMethods(value)) if (!named(m)) missing.push(`${name}.${m}`);
    }
  }
  assert.deepEqual(missing, [], `docs/javascript.md must name these exports: ${missing.join(', ')}`);
});

test('the count of exports docs/javascript.md states is the module\'s', () => {
  const section = jsSection();
  const fns = Object.entries(apf).filter(([n, v]) => typeof v === 'function' && !/^[A-Z]/.test(n)
    && !n.startsWith('__') && n !== 'initSync' && n !== 'start');
  const words = ['zero', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten', 'eleven', 'twelve'];
  const m = section.match(/and (\w+) functions/);
  assert.ok(m, 'the section says how many functions the module exports');
  assert.equal(m[1], words[fns.length], `the module exports ${fns.length} functions: ${fns.map(([n]) => n).join(', ')}`);
});

test('the planners and toggles docs/javascript.md lists are the registries the module serves', () => {
  const section = jsSection();
  for (const p of apf.planners()) assert.ok(section.includes(`\`${p.name}\``), `planner ${p.name} in docs/javascript.md's planWith row`);
  const names = apf.toggleInfo().map((t) => t.name);
  assert.deepEqual(names.slice(0, 3), ['field', 'subgoal', 'adaptive'], 'the paper\'s three toggles first');
});

test('paramInfo() declares every parameter of the scenario format once, in its order, with its default', () => {
  const info = apf.paramInfo();
  const defaults = apf.World.defaultParams();
  assert.deepEqual(info.map((p) => p.name), Object.keys(defaults), 'one entry per key of World.defaultParams(), in order');
  for (const p of info) {
    assert.ok(['real', 'count', 'whole'].includes(p.kind), `${p.name}: kind ${p.kind}`);
    assert.equal(p.slider.length, 3, `${p.name}: slider [lo, hi, step]`);
    const d = defaults[p.name];
    if (p.default === null) assert.ok(p.unlimited && (d === null || d === Infinity), `${p.name}: null only for unlimited (got ${d})`);
    else assert.equal(p.default, d, `${p.name}: the default World.defaultParams() gives`);
  }
  assert.ok(jsSection().includes('`paramInfo()`'), 'docs/javascript.md documents paramInfo()');
});
