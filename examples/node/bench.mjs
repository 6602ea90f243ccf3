// wasm (Node) vs native plan() time per scenario: `make bench-wasm`.
//
//   node examples/node/bench.mjs target/bench_native.json
//
// Times World.plan() (planning plus conversion of the result to nested JS arrays) and
// World.planPacked() (the same result with path and steps as Float64Arrays), World.planFlat()
// read back by www/js/flat.js (the same object from one Float64Array, what the page's worker
// uses) with the same protocol as examples/bench_native.rs: 200 warm-up runs (the JavaScript
// side is compiled by then, as in a page that plans on every edit), median of 101, microseconds.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';

const require = createRequire(import.meta.url);
const { World, flatLayout } = require('../../pkg-node/apf.js');
const { makeReader } = await import('../../www/js/flat.js');
const read = makeReader(flatLayout());
const native = JSON.parse(readFileSync(process.argv[2] ?? 'target/bench_native.json', 'utf8'));

function medianUs(f) {
  for (let i = 0; i < 200; i++) f();
  const t = [];
  for (let i = 0; i < 101; i++) {
    const c = performance.now();
    f();
    t.push((performance.now() - c) * 1e3);
  }
  t.sort((a, b) => a - b);
  return t[t.length >> 1];
}

console.log('| scenario | planner | native (us) | plan() in Node (us) | ratio | planPacked() (us) | ratio | planFlat() + read (us) | ratio | planning only (us) | ratio |');
console.log('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const [name, row] of Object.entries(native)) {
  const world = new World(readFileSync(new URL(`../../scenarios/${name}.json`, import.meta.url), 'utf8'));
  for (const [label, on] of [['traditional', false], ['improved', true]]) {
    world.setImprovements(on, on, on);
    const us = medianUs(() => world.plan());
    const packed = medianUs(() => world.planPacked());
    // The page's worker: one Float64Array, read back into the same object (www/js/flat.js).
    const flat = medianUs(() => read(world.planFlat()));
    // Planning without building a result object: a toggle write drops the cached plan and
    // pathArray() replans, returning only the path as one Float64Array.
    const only = medianUs(() => { world.setToggle('field', on); world.pathArray(); });
    const n = row[label];
    const cells = [n, us, us / n, packed, packed / n, flat, flat / n, only, only / n].map((v, i) => v.toFixed([2, 4, 6, 8].includes(i) ? 2 : 1));
    console.log(`| ${name} | ${label} | ${cells.join(' | ')} |`);
  }
}
