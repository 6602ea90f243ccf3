// Ours: a flat plan result (`planFlat()`, `planWithFlat()`) read back by
// www/js/flat.js is exactly the object of `planPacked()` / `planWithPacked()`: the same keys
// in the same order, the same numbers, the same path, steps and times, for every planner on
// the paper's scenarios, the moving ones and BARN worlds (every event kind included).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { makeReader } from '../../www/js/flat.js';

const root = fileURLToPath(new URL('../..', import.meta.url));
const require = createRequire(import.meta.url);
const { World, flatLayout } = require(`${root}/pkg-node/apf.js`);
const read = makeReader(flatLayout());

// The object with the timing zeroed (two runs never take the same time) and typed arrays as
// plain arrays, as JSON text: equal texts are equal objects, key order included.
function canonical(r) {
  return JSON.stringify({ ...r, metrics: { ...r.metrics, time_ms: 0 }, path: Array.from(r.path), steps: Array.from(r.steps), times: Array.from(r.times) });
}

test('a flat result reads back as the packed result, for every planner and event kind', () => {
  const files = readdirSync(`${root}/scenarios`).filter((f) => f.endsWith('.json')).map((f) => `${root}/scenarios/${f}`);
  // BARN worlds: public data outside the project (../shared/benchmarks or APF_BENCHMARKS).
  const barn = `${process.env.APF_BENCHMARKS ?? `${root}/../shared/benchmarks`}/barn/scenarios`;
  if (existsSync(`${barn}/index.json`)) for (let k = 0; k < 300; k += 23) files.push(`${barn}/world_${k}.json`);
  else console.log(`# SKIPPED the BARN worlds: none at ${barn} (set APF_BENCHMARKS)`);
  const kinds = new Set();
  let compared = 0;
  for (const file of files) {
    const world = new World(readFileSync(file, 'utf8'));
    for (const toggles of ['traditional', 'improved', 'robust', 'guided', { field: true, subgoal: false, adaptive: true }]) {
      world.setToggles(toggles);
      let packed;
      try { packed = world.planPacked(); } catch { continue; } // a planner that refuses the scene
      const flat = read(world.planFlat());
      assert.equal(canonical(flat), canonical(packed), `${file} with ${JSON.stringify(toggles)}`);
      for (const e of packed.events) kinds.add(e.kind);
      compared += 1;
    }
    for (const name of ['rrt', 'shortest', 'spacetime']) {
      let packed;
      try { packed = world.planWithPacked(name, 3); } catch { continue; }
      assert.equal(canonical(read(world.planWithFlat(name, 3))), canonical(packed), `${file} with ${name}`);
      compared += 1;
    }
    world.free();
  }
  assert.ok(compared > 100, `compared ${compared} plans`);
  assert.deepEqual([...kinds].sort(), ['follow_end', 'follow_start', 'release', 'replan', 'trap'], 'every event kind was read back');
});

test('a flat result of another layout version is refused with a clear message', () => {
  const f = new Float64Array(40);
  f[0] = 99;
  assert.throws(() => read(f), /a flat result of layout 99; this page reads layout 1/);
});

test('a module whose layout lists other metrics or toggles is refused with a clear message', () => {
  const layout = flatLayout();
  const more = { ...layout, metrics: [...layout.metrics, ['new_metric', 'number']] };
  assert.throws(() => makeReader(more), /the wasm module lists the metrics .*new_metric.*; www\/js\/flat\.js reads/);
  const swapped = { ...layout, toggles: [...layout.toggles].reverse() };
  assert.throws(() => makeReader(swapped), /the wasm module lists the toggles/);
});
