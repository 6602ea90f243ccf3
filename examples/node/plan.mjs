// Plan a path from Node.js with the WebAssembly build (`make wasm-node` builds ../../pkg-node).
//
//   node examples/node/plan.mjs [scenario.json]
//
// Prints the outcome, the metrics and any trap events of traditional and improved APF, then
// moves an obstacle and plans again, the way the playground does while you drag.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { World, validateScenario } = require('../../pkg-node/apf.js');

const file = process.argv[2] ?? new URL('../../scenarios/s3_u_trap.json', import.meta.url);
const text = readFileSync(file, 'utf8');

const problems = validateScenario(text);
if (problems.length > 0) {
  console.error(`invalid scenario:\n  ${problems.join('\n  ')}`);
  process.exit(2);
}

const world = new World(text); // also accepts the parsed object
for (const [label, on] of [['traditional', false], ['improved', true]]) {
  world.setImprovements(on, on, on);
  const r = world.plan();
  const m = r.metrics;
  console.log(`${label}: ${r.outcome} in ${m.steps} steps, length ${m.length.toFixed(2)} m, ` +
    `smoothness ${m.smoothness.toFixed(2)} rad, clearance ${m.min_clearance?.toFixed(2)} m`);
  for (const e of r.events) {
    if (e.kind === 'trap') console.log(`  trap at step ${e.step}, sub-goal ${e.side} at (${e.subgoal.map((v) => v.toFixed(2))})`);
  }
}

// Edits validate first: a bad one throws and leaves the scene as it was.
try {
  world.resizeObstacle(0, -1);
} catch (err) {
  console.log(`rejected edit: ${err.message}`);
}
world.moveObstacle(0, 2, 12);
const path = world.pathArray(); // Float64Array [x0, y0, x1, y1, ...]
console.log(`after moving obstacle 0: ${path.length / 2} path points`);
