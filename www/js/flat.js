// Reading a flat plan result (ours): wasm `planFlat()` / `planWithFlat()` return a
// plan as one Float64Array in the layout of `flatLayout()` (documented in src/wasm/flat.rs);
// `makeReader(flatLayout())` gives a function that turns one back into exactly the object of
// `planPacked()` (the same keys in the same order, the same numbers; path, steps and times as
// Float64Array views of the one array). Owns nothing. Used by the planning worker and by
// `make bench-wasm`; tests/node/flat.test.mjs checks it against `planPacked()`.
//
// The metrics and toggles are built as object literals (a fixed shape, a tenth of the time of
// adding keys one by one, which cost 0.6 µs a plan); `makeReader` checks that the module's
// layout lists the same names in the same order, so a module with a new metric is refused
// with a clear message until this file reads it too.
const METRICS = [['success', 'bool'], ['length', 'number'], ['smoothness', 'number'], ['min_clearance', 'null'],
  ['steps', 'number'], ['time_ms', 'number'], ['inside_bounds', 'bool'], ['points_outside', 'number'],
  ['segments_clear', 'bool'], ['goal_gap', 'number'], ['strict_success', 'bool'], ['shortest_length', 'null'],
  ['length_ratio', 'null'], ['max_curvature', 'number'], ['arrival_time', 'optional'], ['earliest_arrival', 'optional'],
  ['time_ratio', 'optional'], ['margin_kept', 'optional']];
const TOGGLES = ['field', 'subgoal', 'adaptive', 'bounded', 'sliding', 'walls', 'damping', 'inflate', 'sensing', 'tangent', 'follow', 'waypoints'];
const IMPROVEMENT_KEYS = ['field', 'subgoal', 'adaptive', 'bounded', 'walls', 'sliding', 'damping', 'inflate', 'sensing', 'tangent', 'follow', 'waypoints'];

const nul = (v) => (Number.isNaN(v) ? null : v); // NaN stands for null
const bit = (bits, i) => ((bits >>> i) & 1) === 1;

// The metrics at offset `o` (the order of METRICS; an absent optional metric is NaN).
function metricsAt(f, o) {
  const m = {
    success: f[o] !== 0, length: f[o + 1], smoothness: f[o + 2], min_clearance: nul(f[o + 3]), steps: f[o + 4],
    time_ms: f[o + 5], inside_bounds: f[o + 6] !== 0, points_outside: f[o + 7], segments_clear: f[o + 8] !== 0,
    goal_gap: f[o + 9], strict_success: f[o + 10] !== 0, shortest_length: nul(f[o + 11]), length_ratio: nul(f[o + 12]),
    max_curvature: f[o + 13],
  };
  if (!Number.isNaN(f[o + 14])) m.arrival_time = f[o + 14];
  if (!Number.isNaN(f[o + 15])) m.earliest_arrival = f[o + 15];
  if (!Number.isNaN(f[o + 16])) m.time_ratio = f[o + 16];
  if (!Number.isNaN(f[o + 17])) m.margin_kept = f[o + 17];
  return m;
}

// The toggles in the key order of a result's `improvements` (IMPROVEMENT_KEYS; bits in TOGGLES order).
const improvementsOf = (b) => ({
  field: bit(b, 0), subgoal: bit(b, 1), adaptive: bit(b, 2), bounded: bit(b, 3), walls: bit(b, 5), sliding: bit(b, 4),
  damping: bit(b, 6), inflate: bit(b, 7), sensing: bit(b, 8), tangent: bit(b, 9), follow: bit(b, 10), waypoints: bit(b, 11),
});

const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

export function makeReader(layout) {
  const H = layout.head;
  const E = layout.event;
  const M = layout.metrics.length;
  for (const [what, mine, theirs] of [['metrics', METRICS, layout.metrics], ['toggles', TOGGLES, layout.toggles],
    ['improvement keys', IMPROVEMENT_KEYS, layout.improvementKeys]]) {
    if (!same(mine, theirs)) {
      throw new Error(`the wasm module lists the ${what} ${JSON.stringify(theirs)}; www/js/flat.js reads ${JSON.stringify(mine)} (update flat.js with the module)`);
    }
  }
  const point = (f, i) => [f[i], f[i + 1]];
  const event = (f, o) => {
    const kind = layout.events[f[o]];
    const step = f[o + 1];
    const at = point(f, o + 2);
    switch (kind) {
      case 'trap':
        return { kind, step, point: at, subgoal: point(f, o + 4), side: layout.sides[f[o + 6]], blocked: [f[o + 7] !== 0, f[o + 8] !== 0], escape: f[o + 9] !== 0 };
      case 'release':
        return { kind, step, point: at, reason: layout.releaseReasons[f[o + 4]] };
      case 'follow_start':
        return { kind, step, point: at, side: layout.hands[f[o + 4]], goal_distance: f[o + 5] };
      case 'follow_end':
        return { kind, step, point: at, reason: layout.followEndReasons[f[o + 4]] };
      case 'replan':
        return { kind, step, point: at, remembered: f[o + 4], length: f[o + 5] };
      default:
        throw new Error(`a flat result has an event of unknown kind ${f[o]}`);
    }
  };
  return function read(f) {
    if (f[0] !== layout.version) throw new Error(`a flat result of layout ${f[0]}; this page reads layout ${layout.version} (rebuild with make build)`);
    const bits = f[2];
    const improvements = improvementsOf(bits);
    const planner = f[1] >= 0 ? layout.planners[f[1]] : TOGGLES.filter((t, i) => bit(bits, i)).join('+');
    const n = f[4]; const ns = f[5]; const nt = f[6]; const ne = f[7];
    const metrics = metricsAt(f, H);
    const events = new Array(ne);
    let o = H + M;
    for (let k = 0; k < ne; k++, o += E) events[k] = event(f, o);
    const path = f.subarray(o, o + 2 * n); o += 2 * n;
    const steps = f.subarray(o, o + ns); o += ns;
    const times = f.subarray(o, o + nt);
    return { planner, improvements, outcome: layout.outcomes[f[3]], events, metrics, path, steps, times };
  };
}
