// wasm (Node) vs native plan() time per scenario: `make bench-wasm`.
//
//   node examples/node/bench.mjs target/bench_native.json
//
// Times World.plan() (planning plus conversion of the result to nested JS arrays) and
// World.planPacked() (the same result with path and steps as Float64Arrays, what the page's
// worker uses) with the same protocol as examples/bench_native.rs: 5 warm-up runs, median of
// 41, microseconds.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';

const require = createRequire(import.meta.url);
const { World } = require('../../pkg-node/apf.js');
const native = JSON.parse(readFileSync(process.argv[2] ?? 'target/bench_native.json', 'utf8'));

function medianUs(f) {
  for (let i = 0; i < 5; i++) f();
  const t = [];
  for (let i = 0; i < 41; i++) {
    const c = performance.now();
    f();
    t.push((performance.now() - c) * 1e3);
  }
  t.sort((a, b) => a - b);
  return t[t.length >> 1];
}

console.log('| scenario | planner | native (us) | plan() in Node (us) | ratio | planPacked() (us) | ratio | planning only (us) | ratio |');
console.log('|---|---|---:|---:|---:|---:|---:|---:|---:|');
for (const [name, row] of Object.entries(native)) {
  const world = new World(readFileSync(new URL(`../../scenarios/${name}.json`, import.meta.url), 'utf8'));
  for (const [label, on] of [['traditional', false], ['improved', true]]) {
    world.setImprovements(on, on, on);
    const us = medianUs(() => world.plan());
    const packed = medianUs(() => world.planPacked());
    // Planning without building a result object: a toggle write drops the cached plan and
    // pathArray() replans, returning only the path as one Float64Array.
    const only = medianUs(() => { world.setToggle('field', on); world.pathArray(); });
    const n = row[label];
    const cells = [n, us, us / n, packed, packed / n, only, only / n].map((v, i) => v.toFixed([2, 4, 6].includes(i) ? 2 : 1));
    console.log(`| ${name} | ${label} | ${cells.join(' | ')} |`);
  }
}
