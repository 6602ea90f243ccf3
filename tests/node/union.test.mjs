// The outline of a union of discs (www/js/canvas/view.js `unionArcs`, the influence region the map
// draws above 60 obstacles) against brute force: every arc lies on the union's boundary, and
// every boundary point of the union lies on an arc.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { unionArcs } from '../../www/js/canvas/view.js';

function rng(seed) {
  let s = seed >>> 0;
  return () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; };
}
const inside = (p, d, eps) => Math.hypot(p[0] - d[0], p[1] - d[1]) < d[2] - eps;
const onArc = (a, angle) => {
  const TAU = 2 * Math.PI;
  let t = (angle - a[3]) % TAU; if (t < 0) t += TAU;
  return t <= a[4] - a[3] + 1e-9;
};

test('unionArcs: arcs lie on the boundary of the union, and the boundary is covered by arcs', () => {
  for (let seed = 1; seed <= 30; seed++) {
    const r = rng(seed);
    const n = 2 + Math.floor(r() * 60);
    const discs = [];
    for (let k = 0; k < n; k++) discs.push([r() * 20, r() * 20, 0.3 + r() * 3]);
    if (seed % 5 === 0) discs.push([...discs[0]]); // an exact duplicate
    const arcs = unionArcs(discs);
    // Each arc's points are on their circle and inside no other disc.
    for (const a of arcs) {
      for (let q = 0; q <= 8; q++) {
        const t = a[3] + (a[4] - a[3]) * q / 8;
        const p = [a[0] + a[2] * Math.cos(t), a[1] + a[2] * Math.sin(t)];
        for (const d of discs) assert.ok(!inside(p, d, 1e-6), `seed ${seed}: an arc point ${p} lies inside the disc ${d}`);
      }
    }
    // Each boundary point of the union (on some circle, inside none) is on an arc of that circle.
    for (const [k, d] of discs.entries()) {
      for (let q = 0; q < 90; q++) {
        const t = (q / 90) * 2 * Math.PI;
        const p = [d[0] + d[2] * Math.cos(t), d[1] + d[2] * Math.sin(t)];
        if (discs.some((o, m) => m !== k && inside(p, o, -1e-6))) continue; // covered (or touched): not sure, skip
        const same = arcs.filter((a) => a[0] === d[0] && a[1] === d[1] && a[2] === d[2]);
        assert.ok(same.some((a) => onArc(a, t)), `seed ${seed}: the boundary point at ${(t * 180 / Math.PI).toFixed(0)}° of disc ${k} ${d} is on no arc`);
      }
    }
  }
});

test('unionArcs: a lone disc is one full circle; a disc inside another has no outline', () => {
  assert.deepEqual(unionArcs([[0, 0, 1]]), [[0, 0, 1, 0, 2 * Math.PI]]);
  const arcs = unionArcs([[0, 0, 3], [0.5, 0, 1]]);
  assert.equal(arcs.length, 1, 'only the outer circle');
  assert.equal(arcs[0][2], 3);
  assert.deepEqual(unionArcs([]), []);
});
