// Small pure helpers of the page (no DOM): legend scales, step-size bins, chart ticks, the
// per-point targets of a run, and error messages for humans. Tested in tests/node/util.test.mjs.
import { gap } from './canvas/shapes.js';
import { tl } from './i18n.js';

// About `count` round linear ticks covering [lo, hi] (steps of 1, 2 or 5 times a power of 10,
// the one giving the tick count nearest to `count`). A range too narrow for its magnitude to
// tell round ticks apart (1e17 to 1e17 + 32: a step below 1e-11 of the values) gets its two
// ends; so does one too wide to subtract (-1e308 to 1e308). Ticks are counted, never summed
// step by step: adding a step too small for `v` to `v` leaves it where it was, for ever.
export function niceTicks(lo, hi, count = 4) {
  if (!(Number.isFinite(lo) && Number.isFinite(hi))) return [];
  if (hi < lo) [lo, hi] = [hi, lo];
  if (hi === lo) return [lo];
  const span = hi - lo;
  if (!Number.isFinite(span) || span < Math.max(Math.abs(lo), Math.abs(hi)) * 1e-11) return [lo, hi];
  const raw = span / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const ticksFor = (step) => {
    const first = Math.ceil(lo / step - 1e-9);
    const last = Math.floor(hi / step + 1e-9);
    if (!(last - first <= 1000)) return [];
    const out = [];
    for (let i = first; i <= last; i++) {
      const v = i * step;
      out.push(Math.abs(v) < step * 1e-9 ? 0 : Number(v.toPrecision(12)));
    }
    return out;
  };
  let best = null;
  for (const k of [1, 2, 5, 10]) {
    const t = ticksFor(k * mag);
    if (t.length >= 2 && (!best || Math.abs(t.length - count) < Math.abs(best.length - count))) best = t;
  }
  best ??= ticksFor(mag);
  return best.length ? best : [lo, hi];
}

// The heat map's colour position of potential `u` on the scale [min, max] (the Rust raster's
// log ramp: t = ln(1 + (u - min)) / ln(1 + (max - min)), clamped to [0, 1]).
export function heatPosition(u, min, max) {
  const top = Math.log1p(Math.max(0, max - min));
  if (!(top > 0)) return 0;
  return Math.min(1, Math.max(0, Math.log1p(Math.max(0, u - min)) / top));
}

// Ticks of the heat-map scale: its ends and min + 10^k in between, each {u, t} with t its
// position on the ramp; ticks closer than 0.08 of the ramp to a kept one are dropped.
export function heatTicks(min, max) {
  if (!(Number.isFinite(min) && Number.isFinite(max)) || max <= min) return [];
  const us = [min];
  for (let k = Math.floor(Math.log10(Math.max(1e-12, max - min))); k >= -3; k--) {
    const u = min + 10 ** k;
    if (u < max) us.push(u);
  }
  us.push(max);
  const ticks = us.map((u) => ({ u, t: heatPosition(u, min, max) })).sort((a, b) => a.t - b.t);
  const kept = [];
  for (const tk of ticks) {
    const last = kept[kept.length - 1];
    if (!last || tk.t - last.t >= 0.08) kept.push(tk);
    else if (tk.u === max) kept[kept.length - 1] = tk; // keep the top end
  }
  return kept;
}

// Step-size bins that follow the run's own steps (a sample of at most 4096 of them): a step
// size that alone holds a k-th of the steps (a run at step_max, say) gets a bin of its own, the
// other sizes share the remaining bins by quantiles, so the colours spread even when most
// steps have one size. Returns {edges, bin(v)}: bin b holds edges[b] <= v < edges[b + 1] (the
// last bin includes its top); one bin when all steps are equal.
export function stepBins(steps, k = 5) {
  const n = steps ? steps.length : 0;
  if (!n) return { edges: [], bin: () => 0 };
  const stride = Math.max(1, Math.floor(n / 4096));
  const sample = [];
  for (let i = 0; i < n; i += stride) if (Number.isFinite(steps[i])) sample.push(steps[i]);
  sample.sort((a, b) => a - b);
  const lo = sample[0]; const hi = sample[sample.length - 1];
  if (!(hi > lo)) return { edges: [lo, hi], bin: () => 0 };
  // Distinct values with their counts; runs of light values between heavy ones.
  const values = []; const counts = [];
  for (const v of sample) {
    if (values.length && values[values.length - 1] === v) counts[counts.length - 1] += 1;
    else { values.push(v); counts.push(1); }
  }
  const heavy = counts.map((c) => c >= sample.length / k);
  const nHeavy = heavy.filter(Boolean).length;
  const lightTotal = sample.length - counts.reduce((a, c, j) => a + (heavy[j] ? c : 0), 0);
  const lightBins = Math.max(1, k - nHeavy);
  const lower = [];
  let j = 0;
  while (j < values.length) {
    if (heavy[j]) { lower.push(values[j]); j += 1; continue; }
    const run = [];
    while (j < values.length && !heavy[j]) { run.push(j); j += 1; }
    const total = run.reduce((a, r) => a + counts[r], 0);
    const b = Math.max(1, Math.round((total / Math.max(1, lightTotal)) * lightBins));
    let acc = 0; let next = 0;
    for (const r of run) {
      if (acc >= (next * total) / b) { lower.push(values[r]); next += 1; }
      acc += counts[r];
    }
  }
  const edges = [...lower, hi];
  const m = lower.length;
  const bin = (v) => {
    let b = 0;
    while (b < m - 1 && v >= edges[b + 1]) b += 1;
    return b;
  };
  return { edges, bin };
}

// The target of every path point: the goal, or the sub-goal of an escape from its trap event
// to its release (the page's playback uses the same rule). Flat [x0, y0, x1, y1, ...].
export function targetsFor(events, n, goal) {
  const out = new Float64Array(2 * n);
  const marks = events.filter((e) => e.kind === 'trap' || e.kind === 'release').sort((a, b) => a.step - b.step);
  let target = goal;
  let m = 0;
  for (let i = 0; i < n; i++) {
    while (m < marks.length && marks[m].step <= i) {
      const e = marks[m];
      target = e.kind === 'trap' && e.escape ? e.subgoal : goal;
      m += 1;
    }
    out[2 * i] = target[0];
    out[2 * i + 1] = target[1];
  }
  return out;
}

// A number as a person reads it on a map: one decimal for metres, three significant digits
// otherwise.
export function roundForHumans(x) {
  if (!Number.isFinite(x)) return String(x);
  if (Math.abs(x) >= 0.1 && Math.abs(x) < 1e5) return x.toFixed(1);
  return String(Number(x.toPrecision(3)));
}

// An error of the planner in a person's words: long decimals rounded, `obstacles[3]` named
// "obstacle 4" (the page counts obstacles from 1), "lies inside" shortened.
export function humanize(text) {
  const num = '-?\\d+(?:\\.\\d+)?(?:e[-+]?\\d+)?';
  return String(text)
    // A point "(x, y)" in metres: one decimal each, "(17.0, 4.3)".
    .replace(new RegExp(`\\((${num}), (${num})\\)`, 'g'), (_, a, b) => `(${roundForHumans(Number(a))}, ${roundForHumans(Number(b))})`)
    .replace(/-?\d+\.\d{3,}(?:e[-+]?\d+)?/g, (s) => roundForHumans(Number(s)))
    .replace(/obstacles\[(\d+)\]\.(\w+)/g, (_, i, f) => `obstacle ${Number(i) + 1}'s ${f}`)
    .replace(/obstacles\[(\d+)\]/g, (_, i) => `obstacle ${Number(i) + 1}`)
    .replace(/\b(start|goal) \(/g, 'the $1 (')
    .replace(/ lies inside /g, ' is inside ');
}

// What to do next after a refused edit of `what` ("Start", "Goal", "Obstacle 3", "Parameter
// k_rep", ...).
export function nextStep(what) {
  if (/^Start/.test(what)) return tl('Move the start to a free spot inside the map, clear of every obstacle; the last good position is kept.');
  if (/^Goal/.test(what)) return tl('Move the goal to a free spot inside the map, clear of every obstacle; the last good position is kept.');
  if (/^Obstacle/.test(what) || /^Add obstacle/.test(what)) return tl('Put it where it covers neither the start nor the goal, or make it smaller; the scene is unchanged.');
  if (/^Draw polygon/.test(what)) return tl('Its corners are kept: press Backspace to take back the last one, click elsewhere, or Escape to stop.');
  if (/^Draw/.test(what)) return tl('Draw it where it covers neither the start nor the goal; the scene is unchanged.');
  if (/^Parameter|^Reset parameters/.test(what)) return tl('Enter a value within these limits; the last good value is kept.');
  return tl('The scene is unchanged; undo (Ctrl+Z) goes back further.');
}

// Ours: how much the planners grow each obstacle, the configuration space: the
// vehicle's radius (`robot_radius`), and with our `inflate` toggle the safety margin as robust
// keeps it (`safety_margin`, at most 0.9 of the room the start and goal have from the grown
// discs, as src/planners/robust.rs effective_margin does).
export function cspaceGrowth(obstacles, start, goal, params, improvements) {
  const footprint = Math.max(0, params.robot_radius || 0);
  let margin = 0;
  if (improvements && improvements.inflate) {
    let room = Infinity;
    for (const o of obstacles) {
      for (const p of [start, goal]) room = Math.min(room, gap(o, p[0], p[1]) - footprint);
    }
    margin = Math.max(0, Math.min(params.safety_margin || 0, 0.9 * room));
  }
  return { footprint, margin };
}
