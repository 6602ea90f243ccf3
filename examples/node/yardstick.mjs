// The exact shortest path (the yardstick) in wasm under Node against native: `make bench-yardstick`.
//
//   node examples/node/yardstick.mjs target/yardstick-native.json
//
// For each scene of target/yardstick (written by `cargo run --release --example
// yardstick_scenes`), World.shortestPath() on a fresh World (the search runs once per World and
// is cached), timed alone; median of 5 runs, then the median over the seeds, milliseconds.
import { readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';

const require = createRequire(import.meta.url);
const { World } = require('../../pkg-node/apf.js');
const native = JSON.parse(readFileSync(process.argv[2] ?? 'target/yardstick-native.json', 'utf8'));

const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
const byDiscs = new Map();
for (const f of readdirSync('target/yardstick').filter((f) => /^\d+-\d+\.json$/.test(f))) {
  const [discs, seed] = f.replace('.json', '').split('-').map(Number);
  const text = readFileSync(`target/yardstick/${f}`, 'utf8');
  const times = [];
  for (let k = 0; k < 5; k++) {
    const w = new World(text);
    const t2 = performance.now();
    w.shortestPath();
    const t3 = performance.now();
    times.push(t3 - t2);
    w.free();
  }
  const nat = native.find((r) => r.discs === discs && r.seed === seed);
  if (!byDiscs.has(discs)) byDiscs.set(discs, { wasm: [], native: [] });
  byDiscs.get(discs).wasm.push(median(times));
  byDiscs.get(discs).native.push(nat.lazy_ms);
}
console.log('| discs | native (ms) | wasm in Node (ms) | ratio |');
console.log('|---:|---:|---:|---:|');
for (const [discs, { wasm, native: nat }] of [...byDiscs].sort((a, b) => a[0] - b[0])) {
  const w = median(wasm);
  const n = median(nat);
  console.log(`| ${discs} | ${n.toFixed(2)} | ${w.toFixed(2)} | ${(w / n).toFixed(2)} |`);
}
