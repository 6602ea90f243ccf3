// The distinct segments of a path as drawn (ours). A run caught in a local minimum
// retraces the same few segments thousands of times (S3's traditional run at the default
// budget: 3000 segments, 102 distinct); stroking them all cost the canvas 6 ms a frame in the
// browser's software rasteriser, and one stroke of the distinct ones paints exactly the same
// pixels (a stroke covers the union of its segments, however often one is repeated).
//
// `uniqueSegments(xy, n, unit)`: `xy` holds n segments as [ax, ay, bx, by, ...] in canvas
// pixels; the first occurrence of each segment is kept, in order, compacted to the front of
// `xy`, and their count returned. Two segments are the same when their ends, in either
// direction, round to the same multiple of 1 / `unit` pixels (the map uses 1/16 of a device
// pixel, far below what a 3 px line shows). Owns nothing but its reused hash table.
let table = new Int32Array(0);
let keys = new Int32Array(0);

export function uniqueSegments(xy, n, unit = 16) {
  if (n < 2) return n;
  let size = 1;
  while (size < 2 * n) size <<= 1;
  if (table.length < size) table = new Int32Array(size);
  else table.fill(0, 0, size);
  if (keys.length < 4 * n) keys = new Int32Array(4 * n);
  const mask = size - 1;
  let m = 0;
  for (let s = 0; s < n; s++) {
    let a = Math.round(xy[4 * s] * unit); let b = Math.round(xy[4 * s + 1] * unit);
    let c = Math.round(xy[4 * s + 2] * unit); let d = Math.round(xy[4 * s + 3] * unit);
    if (c < a || (c === a && d < b)) { const t = a; a = c; c = t; const u = b; b = d; d = u; }
    let h = (Math.imul(a, 0x9e3779b1) ^ Math.imul(b, 0x85ebca77) ^ Math.imul(c, 0xc2b2ae3d) ^ Math.imul(d, 0x27d4eb2f)) & mask;
    let seen = false;
    for (;;) {
      const e = table[h];
      if (e === 0) break;
      const k = 4 * (e - 1);
      if (keys[k] === a && keys[k + 1] === b && keys[k + 2] === c && keys[k + 3] === d) { seen = true; break; }
      h = (h + 1) & mask;
    }
    if (seen) continue;
    table[h] = m + 1;
    keys[4 * m] = a; keys[4 * m + 1] = b; keys[4 * m + 2] = c; keys[4 * m + 3] = d;
    if (m !== s) for (let i = 0; i < 4; i++) xy[4 * m + i] = xy[4 * s + i];
    m += 1;
  }
  return m;
}
