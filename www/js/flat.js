// Reading a flat plan result (ours, issue 19): wasm `planFlat()` / `planWithFlat()` return a
// plan as one Float64Array in the layout of `flatLayout()` (documented in src/wasm/flat.rs);
// `makeReader(flatLayout())` gives a function that turns one back into exactly the object of
// `planPacked()` (the same keys in the same order, the same numbers; path, steps and times as
// Float64Array views of the one array). Owns nothing. Used by the planning worker and by
// `make bench-wasm`; tests/node/flat.test.mjs checks it against `planPacked()`.
export function makeReader(layout) {
  const H = layout.head;
  const E = layout.event;
  const M = layout.metrics.length;
  const bitOf = new Map(layout.toggles.map((t, i) => [t, i]));
  const keys = layout.improvementKeys.map((k) => [k, bitOf.get(k)]);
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
    const improvements = {};
    for (const [k, b] of keys) improvements[k] = ((bits >>> b) & 1) === 1;
    const planner = f[1] >= 0 ? layout.planners[f[1]] : layout.toggles.filter((t, i) => ((bits >>> i) & 1) === 1).join('+');
    const n = f[4]; const ns = f[5]; const nt = f[6]; const ne = f[7];
    const metrics = {};
    for (let k = 0; k < M; k++) {
      const [name, how] = layout.metrics[k];
      const v = f[H + k];
      if (how === 'bool') metrics[name] = v !== 0;
      else if (how === 'null') metrics[name] = Number.isNaN(v) ? null : v;
      else if (how === 'optional') { if (!Number.isNaN(v)) metrics[name] = v; }
      else metrics[name] = v;
    }
    const events = new Array(ne);
    let o = H + M;
    for (let k = 0; k < ne; k++, o += E) events[k] = event(f, o);
    const path = f.subarray(o, o + 2 * n); o += 2 * n;
    const steps = f.subarray(o, o + ns); o += ns;
    const times = f.subarray(o, o + nt);
    return { planner, improvements, outcome: layout.outcomes[f[3]], events, metrics, path, steps, times };
  };
}
