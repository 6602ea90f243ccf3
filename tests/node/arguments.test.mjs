// Any argument of the wrong type at the wasm API's edge gets a JavaScript error and leaves the
// module whole: never a WebAssembly trap ("memory access out of bounds", "unreachable"), never
// a world that refuses its next call. wasm-bindgen's own `&str` glue writes outside the
// module's memory when given a number, so every string parameter is checked in Rust
// (`convert::js_string`); this test calls every export and every method with wrong values.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));
const require = createRequire(import.meta.url);
const apf = require(`${root}/pkg-node/apf.js`);
const scene = readFileSync(`${root}/scenarios/s3_u_trap.json`, 'utf8');

const WRONG = [0, -1, NaN, Infinity, 1e308, 2 ** 32, 'x', '', null, undefined, {}, [], true, Symbol('s'), () => 1];
const label = (v) => (typeof v === 'symbol' || typeof v === 'function' ? typeof v : JSON.stringify(v) ?? String(v));
const trapped = (e) => e instanceof WebAssembly.RuntimeError || /unreachable|out of bounds|recursive use|already borrowed|null pointer/i.test(String(e?.message));

// The path of S3 with the improved preset, as the untouched module plans it.
const reference = () => {
  const w = new apf.World(scene);
  w.plan();
  return Array.from(w.pathArray());
};

// Call `f` with each wrong value in each position (the others valid-looking numbers), then
// with every position wrong; collect every call that trapped.
function probe(name, f, arity, into) {
  for (const v of WRONG) {
    const lists = [Array(Math.max(arity, 1)).fill(v)];
    for (let i = 0; i < arity; i += 1) lists.push(Array.from({ length: arity }, (_, j) => (j === i ? v : 1)));
    for (const args of lists) {
      try {
        f(...args);
      } catch (e) {
        if (trapped(e)) into.push(`${name}(${args.map(label).join(', ')}): ${e.message}`);
      }
    }
  }
}

test('no wrong argument traps the module: every World method, static and export', () => {
  const before = reference();
  const traps = [];
  const methods = Object.getOwnPropertyNames(apf.World.prototype)
    .filter((m) => m !== 'constructor' && m !== 'free' && !m.startsWith('__') && typeof apf.World.prototype[m] === 'function');
  assert.ok(methods.length > 40, `expected the World class's methods, found ${methods.length}`);
  for (const m of methods) {
    const world = new apf.World(scene);
    probe(`World.${m}`, (...a) => world[m](...a), apf.World.prototype[m].length, traps);
    // The world answers afterwards (not left borrowed or corrupt).
    try {
      world.loadScenario(scene);
      world.planFlat();
    } catch (e) {
      traps.push(`World.${m} left the world unusable: ${e.message}`);
    }
  }
  probe('new World', (...a) => new apf.World(...a), 1, traps);
  for (const [name, f] of Object.entries(apf)) {
    if (typeof f !== 'function' || name.startsWith('__') || name === 'initSync' || /^[A-Z]/.test(name)) continue;
    probe(name, f, f.length, traps);
  }
  probe('new Sweep', (...a) => new apf.Sweep(...a), 4, traps);
  const sweep = () => new apf.Sweep('random', 1, 0);
  for (const m of ['step', 'runTrials', 'pushTrials', 'summary', 'done', 'total']) {
    const s = sweep();
    probe(`Sweep.${m}`, (...a) => s[m](...a), apf.Sweep.prototype[m].length, traps);
  }
  assert.deepEqual(traps, [], 'every wrong argument gets a JavaScript error, not a trap');
  assert.deepEqual(reference(), before, 'S3 plans exactly as before the wrong calls');
});

test('a string parameter given something else names the call, the argument and what came', () => {
  const world = new apf.World(scene);
  const cases = [
    [() => world.setParam(0, 1), 'setParam: name must be a string, got the number 0'],
    [() => world.getParam({}), 'getParam: name must be a string, got a value of type object'],
    [() => world.setToggle(undefined, true), 'setToggle: name must be a string, got nothing'],
    [() => world.planWith(null), 'planWith: name must be a string, got null'],
    [() => world.planWithFlat(3), 'planWithFlat: name must be a string, got the number 3'],
    [() => world.sampleField(10, 10, 7), 'sampleField: field must be a string, got the number 7'],
    [() => world.forceAt(1, 1, true), 'forceAt: field must be a string, got a value of type boolean'],
    [() => world.paintField({}, 8, 8, 5), 'paintField: field must be a string, got the number 5'],
    [() => world.vehicleParams(1), 'vehicleParams: name must be a string, got the number 1'],
    [() => new apf.Sweep(2, 1, 0), 'Sweep: kind must be a string, got the number 2'],
    [() => apf.mapScenario(5, new Uint8Array(), '', new Uint8Array(), false), 'mapScenario: name must be a string, got the number 5'],
  ];
  for (const [call, message] of cases) assert.throws(call, (e) => e instanceof Error && e.message === message, `expected "${message}"`);
  // The right strings still work.
  world.setParam('rho0', 3);
  assert.equal(world.getParam('rho0'), 3, 'setParam/getParam round-trip');
});
