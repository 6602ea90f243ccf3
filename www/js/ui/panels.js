// The text panels beside the map, each a view of the model and the results: the outcome
// line, "What happened", the explanation of the toggles, the metrics table, the readout at
// the robot, the charts along the path and the selection box. Owns only the charts object.
import { anchorOf, kindOf } from '../canvas/shapes.js';
import { sizeOf, angleOf } from '../canvas/draw.js';
import { $, fmt, pt } from '../dom.js';
import { EXPLAIN } from '../state/params.js';
import { model, ui, registry, plannerName, GHOSTS, LIVE_YARDSTICK, liveYardstick, restYardstick, REST_YARDSTICK, REST_CORNERS, fieldKind, select } from '../state/model.js';
import { results, resultOk, rrtOk, targetAt, forceAtIndex, planFailed } from '../state/results.js';
import { humanize } from '../util.js';
import { tl, en, tlName } from '../i18n.js';
import { planDeferred } from '../workers/pipeline.js';
import { robot } from '../state/playback.js';
import { pointAt, pointCount } from '../canvas/view.js';

let charts = null;
export const setCharts = (c) => { charts = c; };
export const chartsObject = () => charts;

const OUTCOME_EN = {
  reached: en('reached the goal'),
  collision: en('did not reach the goal: collision with an obstacle'),
  stalled: en('did not reach the goal: stalled (the resultant force vanished)'),
  max_iterations: en('did not reach the goal: stopped after the iteration budget (max_iterations)'),
  unreachable: en('did not reach the goal: no collision-free path exists (the start or the goal is enclosed)'),
};
// An outcome in words, in the page's language (an unknown one by its name).
const outcomeWords = (o) => (OUTCOME_EN[o] ? tl(OUTCOME_EN[o]) : o);

const RRT_CLOSE = 0.1; // m: an RRT path closer than this to an obstacle gets a caveat

// What a plain "success" would hide: leaving the map, cutting a disc between two points, or
// a path more than twice the shortest possible one.
function caveats(r) {
  const m = r.metrics;
  const out = [];
  if (!m.inside_bounds) out.push(tl('it left the map ({n} points outside)', { n: m.points_outside }));
  if (!m.segments_clear) out.push(tl('a step cuts through an obstacle between two path points'));
  if (Number.isFinite(m.length_ratio) && m.length_ratio > 2) out.push(tl('it is {ratio}x the shortest possible path', { ratio: fmt(m.length_ratio, 1) }));
  // RRT checks its edges for collision only: it keeps no clearance, and says so.
  if (r.planner === 'rrt' && Number.isFinite(m.min_clearance) && m.min_clearance < RRT_CLOSE) {
    out.push(tl('RRT keeps no clearance: its path passes {d} m from an obstacle (it only checks that its edges miss the discs)', { d: fmt(m.min_clearance, 2) }));
  }
  return out;
}

export function updateOutcome() {
  const el = $('outcome');
  if (ui.hidePlan) {
    // A lesson asks for a prediction first (ours): the outcome waits for it.
    el.textContent = tl('Outcome: hidden until you make your prediction in the lesson box.');
    el.className = 'outcome';
    el.dataset.outcome = 'hidden';
    el.dataset.strict = '';
    el.dataset.ratio = '';
    // The map's description keeps the secret too: the scene, not the run.
    describeScene(tl('The run is hidden until you make your prediction in the lesson box.'));
    return;
  }
  if (!resultOk() && planFailed()) {
    // A refused or failed plan says so, and why, for the toggles on screen (never "Planning…").
    const same = (a, b) => Object.keys(a).every((k) => !!a[k] === !!b[k]);
    const preset = Object.entries(registry.presets).find(([, t]) => same(t, model.improvements));
    el.textContent = tl('Outcome ({planner}): not planned: {why}. Pick another planner or undo the last edit (Ctrl+Z).', { planner: preset ? plannerName(preset[0]) : tl('these toggles'), why: humanize(results.errorMessage) });
    el.className = 'outcome bad';
    el.dataset.outcome = 'refused';
    el.dataset.strict = '';
    el.dataset.ratio = '';
    describeScene(el.textContent);
    return;
  }
  if (!resultOk()) {
    const cancelled = results.cancelled === model.version;
    const deferred = planDeferred();
    el.textContent = cancelled
      ? tl('Planning cancelled: no path is shown for this scene. Press Replan, or edit the scene, to plan again.')
      : deferred
        ? tl('Planning waits while you drag: the last plan took {s} s, longer than a move; it starts when the pointer rests.', { s: fmt(deferred.lastMs / 1000, 1) })
        : tl('Planning… (the path for the scene on screen is being computed; Cancel stops it)');
    el.className = 'outcome pending';
    el.dataset.outcome = cancelled ? 'cancelled' : 'pending';
    el.dataset.strict = '';
    el.dataset.ratio = '';
    return;
  }
  const r = results.result;
  const reached = r.outcome === 'reached';
  const warn = reached ? caveats(r) : [];
  const verdict = reached ? (warn.length ? tl('success with caveats') : tl('success')) : tl('failed');
  const ratio = r.metrics.length_ratio;
  // The ratio is said once: in the caveat when it is one (over 2x), else here.
  const yard = reached && Number.isFinite(ratio) && ratio <= 2 ? tl('; {ratio}x the shortest possible length', { ratio: fmt(ratio, 2) }) : '';
  // Ours, moving scenes: the arrival against the space-time yardstick.
  const m = r.metrics;
  const time = reached && [m.time_ratio, m.arrival_time, m.earliest_arrival].every(Number.isFinite)
    ? tl('; arrived at {t} s, {ratio}x the earliest possible ({earliest} s)', { t: fmt(m.arrival_time, 1), ratio: fmt(m.time_ratio, 2), earliest: fmt(m.earliest_arrival, 1) }) : '';
  const but = warn.length ? tl(' (but {caveats})', { caveats: warn.join('; ') }) : '';
  el.textContent = tl('Outcome ({planner}): {verdict}, {outcome} after {steps} steps', { planner: plannerName(r.planner), verdict, outcome: outcomeWords(r.outcome), steps: r.metrics.steps }) + yard + time + but;
  el.className = `outcome ${reached ? (warn.length ? 'warn' : 'good') : 'bad'}`;
  el.dataset.outcome = r.outcome;
  el.dataset.strict = String(r.metrics.strict_success);
  el.dataset.ratio = ratio === null ? '' : String(ratio);
  el.dataset.timeRatio = m.time_ratio == null ? '' : String(m.time_ratio);
  describeScene(el.textContent);
}

// The scene, the path and the outcome in words, for a screen reader (the map's description).
function describeScene(outcome) {
  const s = model.scene;
  const desc = $('scene-desc');
  if (!desc) return;
  const moving = s.obstacles.filter((o) => o.velocity || o.trajectory).length;
  const size = { w: fmt(s.bounds[2] - s.bounds[0], 1), h: fmt(s.bounds[3] - s.bounds[1], 1), n: s.obstacles.length, moving, start: pt(s.start), goal: pt(s.goal) };
  const map = s.obstacles.length === 1 ? tl('a map {w} by {h} m with 1 obstacle', size) : tl('a map {w} by {h} m with {n} obstacles', size);
  desc.textContent = tl('{name}: {map}{moving}; {where} {outcome}', { name: s.name ? tlName(s.name) : tl('Custom scene'), map, moving: moving ? tl(' ({moving} moving)', size) : '',
    where: tl('start at {start}, goal at {goal}.', size), outcome });
}

export function updateStory() {
  const list = $('story');
  list.replaceChildren();
  const add = (text) => { const li = document.createElement('li'); li.textContent = text; list.append(li); };
  const REASONS = {
    subgoal_reached: tl('the sub-goal was reached'),
    left_trap_region: tl('the robot left the trap region'),
    escape_timeout: tl('the escape budget ran out'),
    retrapped: tl('a new trap was found on the way'),
  };
  // Hundreds of traps in a cloud would be hundreds of lines: the first 40 and a count.
  const LIMIT = 40;
  const events = results.result.events;
  for (const e of events.slice(0, LIMIT)) {
    if (e.kind === 'trap') {
      const v = { point: pt(e.point), step: e.step, subgoal: pt(e.subgoal ?? [NaN, NaN]) };
      add(!e.escape ? tl('Trap detected at {point} after step {step}; the sub-goal strategy is off, so the robot stays stuck.', v)
        : e.side === 'clockwise' ? tl('Trap detected at {point} after step {step}; sub-goal placed clockwise at {subgoal}.', v)
          : e.blocked[0] ? tl('Trap detected at {point} after step {step}; sub-goal placed counter-clockwise at {subgoal} (clockwise was blocked).', v)
            : tl('Trap detected at {point} after step {step}; sub-goal placed counter-clockwise at {subgoal}.', v));
    } else if (e.kind === 'release') {
      add(tl('Goal restored at step {step} at {point}: {reason}.', { step: e.step, point: pt(e.point), reason: REASONS[e.reason] ?? e.reason }));
    } else if (e.kind === 'follow_start') {
      const v = { point: pt(e.point), step: e.step, d: fmt(e.goal_distance, 2) };
      add(e.side === 'left' ? tl("Local minimum at {point} after step {step}: following the obstacle's edge (obstacle on the left), {d} m from the goal.", v)
        : tl("Local minimum at {point} after step {step}: following the obstacle's edge (obstacle on the right), {d} m from the goal.", v));
    } else if (e.kind === 'follow_end') {
      const v = { point: pt(e.point), step: e.step };
      add(e.reason === 'left'
        ? tl('Left the edge at {point} (step {step}): the way to the goal is now shorter than anywhere along the edge.', v)
        : e.reason === 'replanned'
          ? tl('Stopped following the edge at {point} (step {step}): it had run longer than the straight way to the goal.', v)
          : tl('Back where the edge following began (step {step}): the edge is a closed loop, so the goal cannot be reached.', v));
    } else if (e.kind === 'replan') {
      add(tl('Stuck again near an earlier minimum at {point} (step {step}): planned a {length} m way over the {n} obstacles seen so far (unseen space assumed free), and follows it.', { point: pt(e.point), step: e.step, length: fmt(e.length, 1), n: e.remembered }));
    }
  }
  if (events.length > LIMIT) add(tl('… and {n} more events (traps and releases) not listed.', { n: events.length - LIMIT }));
  const end = pointAt(results.result.path, pointCount(results.result.path) - 1);
  add(tl('Finished at {point}: {outcome}.', { point: pt(end), outcome: outcomeWords(results.result.outcome) }));
}

// The preset whose toggles are on now (its button looks pressed), or none.
export function activePreset() {
  const same = (a, b) => registry.toggles.every((t) => !!a[t.name] === !!b[t.name]);
  const hit = Object.entries(registry.presets).find(([, t]) => same(t, model.improvements));
  return hit ? hit[0] : null;
}

// What switching from toggles `before` to `after` changed, in words ("sub-goal escape off,
// boundary following on"), or '' when nothing changed.
export function toggleChanges(before, after) {
  return registry.toggles
    .filter((t) => !!before[t.name] !== !!after[t.name])
    .map((t) => (after[t.name] ? tl('{toggle} on', { toggle: tl(t.label) }) : tl('{toggle} off', { toggle: tl(t.label) })))
    .join(', ');
}

export function updateExplain() {
  const active = activePreset();
  for (const name of Object.keys(registry.presets)) {
    const b = $(`preset-${name}`);
    if (b) b.setAttribute('aria-pressed', String(name === active));
  }
  // The toggles of ours are in view while one of our presets is on.
  const ours = registry.toggles.some((t) => t.ours && model.improvements[t.name]);
  if (ours && $('ours-box')) $('ours-box').open = true;
  const box = $('explain');
  box.replaceChildren();
  for (const key of ['field', 'subgoal', 'adaptive']) {
    const p = document.createElement('p');
    p.textContent = tl(EXPLAIN[key][model.improvements[key] ? 'on' : 'off']);
    box.append(p);
  }
}

function metricRow(label, r) {
  const tr = document.createElement('tr');
  const m = r.metrics;
  const ok = r.outcome === 'reached';
  const flags = ok ? caveats(r) : [];
  const short = { reached: en('reached'), max_iterations: en('budget'), stalled: en('stalled'), collision: en('collision'), unreachable: en('unreachable') };
  const outcome = `${short[r.outcome] ? tl(short[r.outcome]) : r.outcome}${flags.length ? ' ⚠' : ''}`;
  tr.title = [outcomeWords(r.outcome), ...flags].join('; ');
  // The outcome cell's tooltip is the caveat when there is one (not just "reached the goal").
  // Each number cell keeps its value in data-value (its text is in the page's language).
  const cells = [[label], [outcome, flags.length ? tl('{outcome}, but {caveats}', { outcome: outcomeWords(r.outcome), caveats: flags.join('; ') }) : outcomeWords(r.outcome)],
    [ok ? fmt(m.length) : '—', tl('length (m)'), ok ? m.length : null], [ok ? fmt(m.length_ratio) : '—', tl('length ratio to the shortest path'), ok ? m.length_ratio : null],
    [ok ? fmt(m.smoothness) : '—', tl('smoothness: total turning (rad)'), ok ? m.smoothness : null], [ok ? fmt(m.min_clearance) : '—', tl('minimum safety (m)'), ok ? m.min_clearance : null], [String(m.steps), tl('steps'), m.steps],
    [fmt(m.time_ms, m.time_ms < 10 ? 2 : 0), tl('planning time (ms)'), m.time_ms]];
  const cols = ['planner', 'outcome', 'length', 'ratio', 'turn', 'safe', 'steps', 'ms'];
  cells.forEach(([v, title, value], k) => {
    const td = document.createElement('td');
    td.textContent = v;
    td.dataset.col = cols[k];
    if (Number.isFinite(value)) td.dataset.value = String(Number(v.replace(',', '.')));
    if (title) td.title = title;
    tr.append(td);
  });
  tr.dataset.reached = String(ok);
  tr.dataset.planner = r.planner;
  return tr;
}

// The best value of each column among the rows that reached the goal (the yardstick aside,
// which is shortest by construction): shortest length and ratio, least turning, most safety.
// Ties are all best; a column with fewer than two candidates marks none.
/** @type {[string, number][]} */
const BEST = [['length', -1], ['ratio', -1], ['turn', -1], ['safe', 1]];
function markBest(body) {
  const rows = [...body.querySelectorAll('tr[data-reached="true"]')].filter((tr) => tr.dataset.planner !== 'shortest');
  if (rows.length < 2) return;
  for (const [col, sign] of BEST) {
    const cells = rows.map((tr) => tr.querySelector(`td[data-col="${col}"]`)).filter((td) => td && td.dataset.value !== undefined && Number.isFinite(Number(td.dataset.value)));
    if (cells.length < 2) continue;
    const top = Math.max(...cells.map((td) => sign * Number(td.dataset.value)));
    for (const td of cells) {
      if (sign * Number(td.dataset.value) === top) { td.classList.add('best'); td.title = `${td.title}; ${tl('best in this column')}`; }
    }
  }
}

// A compare row for a planner that did not run, with the reason across the other columns.
function reasonRow(label, why) {
  const tr = document.createElement('tr');
  tr.className = 'reason';
  const name = document.createElement('td');
  name.textContent = label;
  const td = document.createElement('td');
  td.colSpan = 7;
  td.textContent = why;
  tr.append(name, td);
  return tr;
}

export function updateMetrics() {
  const body = $('metrics').querySelector('tbody');
  body.replaceChildren(metricRow(tl('current ({planner})', { planner: plannerName(results.result.planner) }), results.result));
  if (ui.compareOn) {
    // A row for every planner: its metrics, or why it did not run.
    for (const [name] of GHOSTS) {
      if (results.compare[name]) body.append(metricRow(plannerName(name), results.compare[name]));
      else if (results.skipped?.[name]) body.append(reasonRow(plannerName(name), tl('not run: {why}', { why: humanize(results.skipped[name]) })));
    }
  }
  if (results.shortestResult && (ui.compareOn || ui.layers.shortest)) {
    body.append(metricRow(plannerName('shortest'), results.shortestResult));
  } else if (ui.compareOn && results.skipped?.shortest) {
    body.append(reasonRow(plannerName('shortest'), tl('not computed: {why}', { why: humanize(results.skipped.shortest) })));
  } else if (ui.compareOn && model.scene && !liveYardstick(model.scene)) {
    body.append(reasonRow(plannerName('shortest'), restYardstick(model.scene)
      ? tl('computed once the pointer rests (above {n} obstacles or {corners} corners it is not computed while a drag moves)', { n: LIVE_YARDSTICK, corners: 8 * LIVE_YARDSTICK })
      : tl('not computed in the page above {n} obstacles or {corners} corners (apf plan --planner shortest computes it)', { n: REST_YARDSTICK, corners: REST_CORNERS })));
  }
  if (rrtOk() && (ui.compareOn || ui.layers.rrt)) {
    body.append(metricRow('RRT', results.rrt.result));
  } else if (ui.compareOn && results.rrtError) {
    body.append(reasonRow('RRT', tl('not run: {why}', { why: humanize(results.rrtError) })));
  }
  markBest(body);
}

// The sides and reasons events carry (src/sim/result.rs), as decisionAt says them.
export const EVENT_WORDS = [en('clockwise'), en('counterclockwise'), en('subgoal reached'), en('left trap region'), en('escape timeout'), en('retrapped'), en('left'), en('loop'), en('replanned')];

// Ours: what the planner was doing at path index `idx`, in words, from
// the last event at or before it (trap, sub-goal, boundary following, release, replan).
export function decisionAt(events, idx) {
  let last = null;
  for (const e of events || []) if (e.step <= idx && (!last || e.step >= last.step)) last = e;
  if (!last) return tl('follow the field toward the goal (no trap so far)');
  // The event's own names ("left_trap_region") in words of the page's language (the words:
  // EVENT_WORDS).
  const words = (s) => tl(String(s).replace(/_/g, ' '));
  const v = { step: last.step };
  switch (last.kind) {
    case 'trap':
      return last.escape === false
        ? tl('trap detected at step {step}; the sub-goal is off, so the robot stays stuck', v)
        : tl('trap detected at step {step}: head for the sub-goal {subgoal} ({side})', { ...v, subgoal: pt(last.subgoal), side: words(last.side) });
    case 'release':
      return tl('released at step {step} ({reason}): back to the field toward the goal', { ...v, reason: words(last.reason) });
    case 'follow_start':
      return last.side === 'left' ? tl("follow the obstacle's boundary (left hand) since step {step}", v) : tl("follow the obstacle's boundary (right hand) since step {step}", v);
    case 'follow_end':
      return tl('left the boundary at step {step} ({reason}): back to the field', { ...v, reason: words(last.reason) });
    case 'replan':
      return tl('replanned at step {step} over {n} remembered obstacles', { ...v, n: last.remembered });
    default:
      return tl('{event} at step {step}', { ...v, event: words(last.kind) });
  }
}

// Ours: the planner's decisions in this run, in the readout's words: one line per
// decision event (trap, release, boundary following, replan), the first `limit` of them.
const DECISIONS = new Set(['trap', 'release', 'follow_start', 'follow_end', 'replan']);
export function decisionsOf(events, limit = 3) {
  const out = [];
  const seen = new Set();
  for (const e of events || []) {
    if (!DECISIONS.has(e.kind) || seen.has(e.step)) continue;
    seen.add(e.step);
    out.push(decisionAt(events, e.step));
    if (out.length >= limit) break;
  }
  if (!out.length) out.push(decisionAt(events, 0));
  return out;
}

// The decisions quoted as one sentence: “...”; “...” (and how many more).
export function quoteDecisions(r, limit = 3) {
  if (!r) return '';
  const lines = decisionsOf(r.events, limit);
  const more = (r.events || []).filter((e) => DECISIONS.has(e.kind)).length - lines.length;
  const quoted = lines.map((l) => tl('“{line}”', { line: l })).join('; ');
  return more > 0 ? tl("In the planner's words (the readout's decision line): {quoted}; and {n} more.", { quoted, n: more })
    : tl("In the planner's words (the readout's decision line): {quoted}.", { quoted });
}

export function updateReadout() {
  const r = results.result;
  const n = pointCount(r.path);
  const idx = Math.min(robot.index, n - 1);
  const q = pointAt(r.path, idx);
  const { target } = targetAt(idx);
  const kind = fieldKind();
  // The forces at this robot position (the worker's, or one wasm call here during playback);
  // never the forces at another point.
  const f = forceAtIndex(idx);
  if (!f) {
    $('readout').textContent = `${tl('robot {point} at step {step} of {last}', { point: pt(q), step: idx, last: n - 1 })}, ${tl('target {point}', { point: pt(target) })}\n${tl('(forces being computed…)')}`;
    return;
  }
  const mag = (v) => Math.hypot(v[0], v[1]);
  const vec = (v) => `(${fmt(v[0])}, ${fmt(v[1])}) |${fmt(mag(v))}|`;
  // Short lines (the key names each part in words), so two columns fit beside each other.
  // The labels are padded to one width in any language (a wide character counts twice).
  const cells = (s) => [...s].reduce((w, ch) => w + (ch.codePointAt(0) > 0x2e80 ? 2 : 1), 0);
  const labels = [
    ['F_att  (Eq. 2)', tl('attractive'), f.attractive],
    [`F_rep  (${{ improved: 'Eq. 6', bounded: 'Eq. 6*' }[kind] ?? 'Eq. 4'})`, tl('repulsive'), f.repulsive],
    ...(kind !== 'traditional' ? [['F_rep1 (Eq. 7)', tl('from obstacles'), f.rep1], ['F_rep2 (Eq. 8)', tl('to the target'), f.rep2]] : []),
    ['F      ', tl('resultant'), f.total],
  ];
  const width = Math.max(...labels.map(([a, b]) => cells(`${a} ${b}`)));
  const lines = [
    tl('robot {point} at step {step} of {last}', { point: pt(q), step: idx, last: n - 1 }),
    tl('target {point}', { point: pt(target) }),
    ...labels.map(([a, b, v]) => `${a} ${b}${' '.repeat(width - cells(`${a} ${b}`) + 1)}${vec(v)}`),
  ];
  if (kind === 'bounded') lines.push(tl('* with the bounded factor (ours)'));
  if (idx < r.steps.length) lines.push(tl('next step {d} m', { d: fmt(r.steps[idx], 3) }));
  lines.push(tl('decision: {what}', { what: decisionAt(r.events, idx) }));
  $('readout').textContent = lines.join('\n');
  if (charts) charts.cursor(idx);
}

// The charts under the canvas: potential and |F| (from the worker), step size and distance to
// the goal, at most CHART_POINTS points each.
const CHART_POINTS = 2000;
export function updateCharts() {
  if (!charts) return;
  if (!resultOk()) { charts.update(null); return; }
  const r = results.result;
  const n = pointCount(r.path);
  const stride = Math.max(1, Math.ceil(n / CHART_POINTS));
  const m = Math.ceil(n / stride);
  const dist = new Float64Array(m);
  const step = new Float64Array(Math.max(1, Math.ceil((n - 1) / stride)));
  const [gx, gy] = model.scene.goal;
  for (let k = 0; k < m; k++) { const i = k * stride; dist[k] = Math.hypot(r.path[2 * i] - gx, r.path[2 * i + 1] - gy); }
  for (let k = 0; k < step.length && k * stride < r.steps.length; k++) step[k] = r.steps[k * stride];
  const p = results.profile;
  const u = p ? p.u : new Float64Array(0);
  const f = p ? p.f : new Float64Array(0);
  const events = r.events.filter((e) => e.kind === 'trap' || e.kind === 'release' || e.kind === 'follow_start' || e.kind === 'follow_end' || e.kind === 'replan').slice(0, 200);
  charts.update({ n, events, cursor: robot.index, u, f, step, dist,
    stride: { u: p ? p.stride : 1, f: p ? p.stride : 1, step: stride, dist: stride } });
}

// The selection's boxes; the one being typed into is left alone unless `force`.
export function updateSelection({ force = false } = {}) {
  const sel = model.selected;
  const keep = (el) => !force && document.activeElement === el;
  const input = $('sel-radius');
  // Where the selection is, typed or read (start, goal or an obstacle).
  const at = !sel ? null : sel.kind === 'start' ? model.scene.start : sel.kind === 'goal' ? model.scene.goal
    : sel.index < model.scene.obstacles.length ? anchorOf(model.scene.obstacles[sel.index]) : null;
  for (const [id, k] of /** @type {[string, number][]} */ ([['sel-x', 0], ['sel-y', 1]])) {
    $(id).disabled = !at;
    if (!at) $(id).value = '';
    else if (!keep($(id))) $(id).value = String(+at[k].toPrecision(6));
  }
  if (sel && sel.kind === 'obstacle' && sel.index < model.scene.obstacles.length) {
    const o = model.scene.obstacles[sel.index];
    const kind = kindOf(o);
    const SHAPES = { box: en('a box'), wall: en('a wall'), polygon: en('a polygon') };
    $('selection').textContent = kind === 'disc' ? tl('obstacle {n} at {point}', { n: sel.index + 1, point: pt(o.center) })
      : tl('obstacle {n}, {shape}, at {point} (drag its handles to turn or resize it; r turns it)', { n: sel.index + 1, shape: SHAPES[kind] ? tl(SHAPES[kind]) : kind, point: pt(anchorOf(o)) });
    // Ours: a shape's size and turn boxes (a polygon has no turn of its own).
    const size = kind === 'disc' ? null : sizeOf(o);
    const turn = kind === 'disc' ? null : angleOf(o);
    // A shape shows its size and turn boxes in the radius box's place (the toolbar keeps its
    // height: a disc shows the radius box).
    $('sel-size').hidden = kind === 'disc';
    $('sel-turn-box').hidden = turn === null;
    $('sel-radius-box').hidden = kind !== 'disc';
    for (const [id, v] of [['sel-w', size && size[0]], ['sel-h', size && size[1]], ['sel-turn', turn === null ? null : (turn * 180) / Math.PI]]) {
      $(id).disabled = v === null;
      if (v === null) $(id).value = '';
      else if (!keep($(id))) $(id).value = String(+v.toFixed(id === 'sel-turn' ? 2 : 4));
    }
    // Ours: the radius box edits discs; a shape's size is in its file.
    input.disabled = kind !== 'disc';
    if (kind !== 'disc') input.value = '';
    else if (!keep(input)) input.value = o.radius.toFixed(2);
    const vel = o.velocity ?? [0, 0];
    for (const [id, k] of /** @type {[string, number][]} */ ([['sel-vx', 0], ['sel-vy', 1]])) {
      $(id).disabled = false;
      if (!keep($(id))) $(id).value = String(+vel[k].toPrecision(6));
    }
  } else {
    for (const id of ['sel-vx', 'sel-vy']) { $(id).disabled = true; $(id).value = ''; }
    for (const id of ['sel-w', 'sel-h', 'sel-turn']) { $(id).disabled = true; $(id).value = ''; }
    $('sel-size').hidden = true;
    $('sel-turn-box').hidden = true;
    $('sel-radius-box').hidden = false;
    // An obstacle no longer there is no longer selected.
    if (sel && sel.kind === 'obstacle') select(null);
    $('selection').textContent = sel && sel.kind === 'start' ? tl('start selected') : sel && sel.kind === 'goal' ? tl('goal selected') : tl('nothing selected');
    input.disabled = true;
    input.value = '';
  }
}
