// Ours: the map strokes a path's distinct segments only (www/js/canvas/segments.js): the
// first of each, in order, either direction, ends compared at 1/unit px.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { uniqueSegments } from '../../www/js/canvas/segments.js';

const flat = (segs) => Float64Array.from(segs.flat());
const kept = (xy, m) => Array.from({ length: m }, (_, k) => Array.from(xy.subarray(4 * k, 4 * k + 4)));

test('repeated and reversed segments are dropped, the first of each kept in order', () => {
  const a = [0, 0, 10, 0]; const b = [10, 0, 10, 5]; const c = [10, 5, 0, 0];
  const xy = flat([a, b, [10, 0, 0, 0], a, c, b, [10, 5, 10, 0], a]);
  const m = uniqueSegments(xy, 8, 16);
  assert.equal(m, 3, 'three distinct segments');
  assert.deepEqual(kept(xy, m), [a, b, c]);
});

test('segments apart by more than 1/unit px are all kept; within it they are one', () => {
  const xy = flat([[0, 0, 10, 0], [0, 0, 10, 0.1], [0, 0.2, 10, 0], [0.001, 0, 10, 0.001]]);
  const m = uniqueSegments(xy, 4, 16);
  assert.equal(m, 3, 'the last lies within 1/16 px of the first');
  assert.deepEqual(kept(xy, m).map((s) => s[3]), [0, 0.1, 0]);
});

test('an oscillating run of thousands of segments keeps its few distinct ones; distinct paths keep all', () => {
  const lead = Array.from({ length: 50 }, (_, i) => [i, 0, i + 1, 0.5 * Math.sin(i)]);
  const stuck = Array.from({ length: 3000 }, (_, i) => (i % 2 ? [60, 1, 61, 2] : [61, 2, 60, 1]));
  const xy = flat([...lead, ...stuck]);
  assert.equal(uniqueSegments(xy, lead.length + stuck.length, 16), 51);
  const spiral = Array.from({ length: 6000 }, (_, i) => [Math.cos(i / 50) * i / 20, Math.sin(i / 50) * i / 20,
    Math.cos((i + 1) / 50) * (i + 1) / 20, Math.sin((i + 1) / 50) * (i + 1) / 20]);
  assert.equal(uniqueSegments(flat(spiral), 6000, 16), 6000, 'a path that never retraces loses nothing');
  assert.equal(uniqueSegments(flat([[1, 2, 3, 4]]), 1, 16), 1);
  assert.equal(uniqueSegments(new Float64Array(0), 0, 16), 0);
});
