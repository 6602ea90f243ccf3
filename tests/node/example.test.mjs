// The Node example of docs/javascript.md runs against the nodejs wasm build and says what it should.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));

test('examples/node/plan.mjs plans S3 and reports the sub-goal escape', () => {
  const out = execFileSync('node', ['examples/node/plan.mjs', 'scenarios/s3_u_trap.json'], {
    cwd: root,
    encoding: 'utf8',
  });
  assert.match(out, /^traditional: max_iterations/m, 'traditional APF is trapped in the U');
  assert.match(out, /^improved: reached/m, 'improved APF escapes');
  assert.match(out, /trap at step \d+, sub-goal (clockwise|counterclockwise)/);
  assert.match(out, /rejected edit: obstacles\[0\]\.radius must be >= 0, got -1/);
  assert.match(out, /after moving obstacle 0: \d+ path points/);
});

test('the example rejects an invalid scenario with exit code 2', () => {
  let error;
  try {
    execFileSync('node', ['examples/node/plan.mjs', 'package.json'], { cwd: root, stdio: 'pipe' });
  } catch (e) {
    error = e;
  }
  assert.ok(error, 'must fail');
  assert.equal(error.status, 2);
  assert.match(error.stderr.toString(), /invalid scenario JSON: unknown field `name`|invalid scenario/);
});

test('the nodejs build agrees with the native golden paths', async () => {
  const { createRequire } = await import('node:module');
  const require = createRequire(import.meta.url);
  const { World } = require('../../pkg-node/apf.js');
  const { readFileSync, readdirSync } = await import('node:fs');
  for (const f of readdirSync(`${root}/tests/golden`)) {
    const golden = JSON.parse(readFileSync(`${root}/tests/golden/${f}`, 'utf8'));
    const world = new World(readFileSync(`${root}/scenarios/${f}`, 'utf8'));
    world.setImprovements(true, true, true);
    const r = world.plan();
    assert.equal(r.outcome, golden.improved.outcome, `${f}: outcome`);
    assert.equal(r.path.length, golden.improved.path.length, `${f}: points`);
    r.path.forEach((p, i) => {
      const g = golden.improved.path[i];
      assert.ok(Math.abs(p[0] - g[0]) <= 1e-9 && Math.abs(p[1] - g[1]) <= 1e-9,
        `${f}: point ${i} ${p} vs golden ${g}`);
    });
  }
});
