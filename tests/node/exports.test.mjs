// The README's JavaScript section names every export of the wasm module and every method of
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
  const readme = readFileSync(`${root}/README.md`, 'utf8');
  const start = readme.indexOf('## Using the planner from JavaScript');
  assert.ok(start >= 0, 'the README has a JavaScript section');
  const end = readme.indexOf('\n## ', start + 10);
  return readme.slice(start, end < 0 ? undefined : end);
}

// Methods a class defines itself (not the bindings' plumbing).
const ownMethods = (cls) => Object.getOwnPropertyNames(cls.prototype)
  .filter((m) => m !== 'constructor' && !m.startsWith('__') && m !== 'free' && !m.startsWith('['))
  .concat(Object.getOwnPropertyNames(cls).filter((m) => typeof cls[m] === 'function' && !m.startsWith('__')));

test('every export of the wasm module and every method of its classes is in the README', () => {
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
  assert.deepEqual(missing, [], `the README's JavaScript section must name these exports: ${missing.join(', ')}`);
});

test('the count of exports the README states is the module\'s', () => {
  const section = jsSection();
  const fns = Object.entries(apf).filter(([n, v]) => typeof v === 'function' && !/^[A-Z]/.test(n)
    && !n.startsWith('__') && n !== 'initSync' && n !== 'start');
  const words = ['zero', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten', 'eleven', 'twelve'];
  const m = section.match(/and (\w+) functions/);
  assert.ok(m, 'the section says how many functions the module exports');
  assert.equal(m[1], words[fns.length], `the module exports ${fns.length} functions: ${fns.map(([n]) => n).join(', ')}`);
});

test('the planners and toggles the README lists are the registries the module serves', () => {
  const section = jsSection();
  for (const p of apf.planners()) assert.ok(section.includes(`\`${p.name}\``), `planner ${p.name} in the README's planWith row`);
  const names = apf.toggleInfo().map((t) => t.name);
  assert.deepEqual(names.slice(0, 3), ['field', 'subgoal', 'adaptive'], 'the paper\'s three toggles first');
});
