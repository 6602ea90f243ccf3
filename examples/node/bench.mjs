// wasm (Node) vs native plan() time per scenario: `make bench-wasm`.
//
//   node examples/node/bench.mjs target/bench_native.json
//
// Times World.plan() (planning plus conversion of the result to nested JS arrays) and
// World.planPacked() (the same result with path and steps as Float64Arrays), World.planFlat()
// read back by www/js/flat.js (the same object from one Float64Array, what the page's worker
// uses) with the same protocol as examples/bench_native.rs: a warm-up of at least 200 runs and
// 250 ms, then the median of 1001 runs, in microseconds. The warm-up is timed because V8 first
// runs wasm in baseline code and swaps in optimised code for hot functions after some tens of
// milliseconds of running (a 5 µs plan measured after 200 runs, 1 ms, in a fresh process took
// 10 µs, after 70 ms 5.7 µs); a page that plans on every edit runs the optimised code.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';

const require = createRequire(import.meta.url);
const { World, flatLayout } = require('../../pkg-node/apf.js');
const { makeReader } = await import('../../www/js/flat.js');
const read = makeReader(flatLayout());
const native = JSON.parse(readFileSync(process.argv[2] ?? 'target/bench_native.json', 'utf8'));

// Three rounds over every cell (a round measures each cell once; the first warms each up for
// at least 250 ms), and a cell's figure is the median of its three: a few seconds of a busy
// machine then move one round, not the figure.
const ROUNDS = 3;

function medianUs(f, warmMs) {
  const until = performance.now() + warmMs;
  for (let i = 0; i < 200 || performance.now() < until; i++) f();
  const t = [];
  for (let i = 0; i < 1001; i++) {
    const c = performance.now();
    f();
    t.push((performance.now() - c) * 1e3);
  }
  t.sort((a, b) => a - b);
  return t[t.length >> 1];
}

const cells = [];
for (const [name, row] of Object.entries(native)) {
  for (const [label, on] of [['traditional', false], ['improved', true]]) {
    const world = new World(readFileSync(new URL(`../../scenarios/${name}.json`, import.meta.url), 'utf8'));
    world.setImprovements(on, on, on);
    cells.push({ name, label, native: row[label], runs: [
      () => world.plan(),
      () => world.planPacked(),
      // The page's worker: one Float64Array, read back into the same object (www/js/flat.js).
      () => read(world.planFlat()),
      // Planning without building a result object: a toggle write drops the cached plan and
      // pathArray() replans, returning only the path as one Float64Array.
      () => { world.setToggle('field', on); world.pathArray(); },
    ], us: [[], [], [], []] });
  }
}
for (let r = 0; r < ROUNDS; r++) {
  for (const c of cells) c.runs.forEach((f, k) => c.us[k].push(medianUs(f, r === 0 ? 250 : 0)));
}
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];

console.log('| scenario | planner | native (us) | plan() in Node (us) | ratio | planPacked() (us) | ratio | planFlat() + read (us) | ratio | planning only (us) | ratio |');
console.log('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const c of cells) {
  const n = c.native;
  const [us, packed, flat, only] = c.us.map(median);
  const out = [n, us, us / n, packed, packed / n, flat, flat / n, only, only / n].map((v, i) => v.toFixed([2, 4, 6, 8].includes(i) ? 2 : 1));
  console.log(`| ${c.name} | ${c.label} | ${out.join(' | ')} |`);
}
