// The text panels beside the map, each a view of the model and the results: the outcome
// line, "What happened", the explanation of the toggles, the metrics table, the readout at
// the robot, the charts along the path and the selection box. Owns only the charts object.
import { anchorOf, kindOf } from './shapes.js';
import { sizeOf, angleOf } from './draw.js';
import { $, fmt, pt } from './dom.js';
import { EXPLAIN } from './params.js';
import { model, ui, registry, GHOSTS, LIVE_YARDSTICK, liveYardstick, restYardstick, REST_YARDSTICK, REST_CORNERS, fieldKind } from './model.js';
import { results, resultOk, rrtOk, targetAt, forceAtIndex, planFailed } from './results.js';
import { humanize } from './util.js';
import { planDeferred } from './pipeline.js';
import { robot } from './playback.js';
import { pointAt, pointCount } from './view.js';

let charts = null;
export const setCharts = (c) => { charts = c; };
export const chartsObject = () => charts;

const OUTCOME_WORDS = {
  reached: 'reached the goal',
  collision: 'did not reach the goal: collision with an obstacle',
  stalled: 'did not reach the goal: stalled (the resultant force vanished)',
  max_iterations: 'did not reach the goal: stopped after the iteration budget (max_iterations)',
  unreachable: 'did not reach the goal: no collision-free path exists (the start or the goal is enclosed)',
};

const RRT_CLOSE = 0.1; // m: an RRT path closer than this to an obstacle gets a caveat

// What a plain "success" would hide: leaving the map, cutting a disc between two points, or
// a path more than twice the shortest possible one.
function caveats(r) {
  const m = r.metrics;
  const out = [];
  if (!m.inside_bounds) out.push(`it left the map (${m.points_outside} points outside)`);
  if (!m.segments_clear) out.push('a step cuts through an obstacle between two path points');
  if (Number.isFinite(m.length_ratio) && m.length_ratio > 2) out.push(`it is ${m.length_ratio.toFixed(1)}x the shortest possible path`);
  // RRT checks its edges for collision only: it keeps no clearance, and says so.
  if (r.planner === 'rrt' && Number.isFinite(m.min_clearance) && m.min_clearance < RRT_CLOSE) {
    out.push(`RRT keeps no clearance: its path passes ${m.min_clearance.toFixed(2)} m from an obstacle (it only checks that its edges miss the discs)`);
  }
  return out;
}

export function updateOutcome() {
  const el = $('outcome');
  if (ui.hidePlan) {
    // A lesson asks for a prediction first (ours, issue 20): the outcome waits for it.
    el.textContent = 'Outcome: hidden until you make your prediction in the lesson box.';
    el.className = 'outcome';
    el.dataset.outcome = 'hidden';
    el.dataset.strict = '';
    el.dataset.ratio = '';
    // The map's description keeps the secret too: the scene, not the run.
    describeScene('The run is hidden until you make your prediction in the lesson box.');
    return;
  }
  if (!resultOk() && planFailed()) {
    // A refused or failed plan says so, and why, for the toggles on screen (never "Planning…").
    const same = (a, b) => Object.keys(a).every((k) => !!a[k] === !!b[k]);
    const preset = Object.entries(registry.presets).find(([, t]) => same(t, model.improvements));
    el.textContent = `Outcome (${preset ? preset[0] : 'these toggles'}): not planned: ${humanize(results.errorMessage)}. Pick another planner or undo the last edit (Ctrl+Z).`;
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
      ? 'Planning cancelled: no path is shown for this scene. Press Replan, or edit the scene, to plan again.'
      : deferred
        ? `Planning waits while you drag: the last plan took ${fmt(deferred.lastMs / 1000, 1)} s, longer than a move; it starts when the pointer rests.`
        : 'Planning… (the path for the scene on screen is being computed; Cancel stops it)';
    el.className = 'outcome pending';
    el.dataset.outcome = cancelled ? 'cancelled' : 'pending';
    el.dataset.strict = '';
    el.dataset.ratio = '';
    return;
  }
  const r = results.result;
  const reached = r.outcome === 'reached';
  const warn = reached ? caveats(r) : [];
  const verdict = reached ? (warn.length ? 'success with caveats' : 'success') : 'failed';
  const ratio = r.metrics.length_ratio;
  // The ratio is said once: in the caveat when it is one (over 2x), else here.
  const yard = reached && Number.isFinite(ratio) && ratio <= 2 ? `; ${ratio.toFixed(2)}x the shortest possible length` : '';
  // Ours, moving scenes: the arrival against the space-time yardstick.
  const m = r.metrics;
  const time = reached && [m.time_ratio, m.arrival_time, m.earliest_arrival].every(Number.isFinite)
    ? `; arrived at ${m.arrival_time.toFixed(1)} s, ${m.time_ratio.toFixed(2)}x the earliest possible (${m.earliest_arrival.toFixed(1)} s)` : '';
  el.textContent = `Outcome (${r.planner}): ${verdict}, ${OUTCOME_WORDS[r.outcome] ?? r.outcome} after ${r.metrics.steps} steps${yard}${time}${warn.length ? ` (but ${warn.join('; ')})` : ''}`;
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
  desc.textContent = `${s.name || 'Custom scene'}: a map ${s.bounds[2] - s.bounds[0]} by ${s.bounds[3] - s.bounds[1]} m with ${s.obstacles.length} obstacle${s.obstacles.length === 1 ? '' : 's'}${moving ? ` (${moving} moving)` : ''}; start at ${pt(s.start)}, goal at ${pt(s.goal)}. ${outcome}`;
}

export function updateStory() {
  const list = $('story');
  list.replaceChildren();
  const add = (text) => { const li = document.createElement('li'); li.textContent = text; list.append(li); };
  const REASONS = {
    subgoal_reached: 'the sub-goal was reached',
    left_trap_region: 'the robot left the trap region',
    escape_timeout: 'the escape budget ran out',
    retrapped: 'a new trap was found on the way',
  };
  // Hundreds of traps in a cloud would be hundreds of lines: the first 40 and a count.
  const LIMIT = 40;
  const events = results.result.events;
  for (const e of events.slice(0, LIMIT)) {
    if (e.kind === 'trap') {
      const side = e.side === 'clockwise' ? 'clockwise' : 'counter-clockwise';
      add(e.escape
        ? `Trap detected at ${pt(e.point)} after step ${e.step}; sub-goal placed ${side} at ${pt(e.subgoal)}${e.blocked[0] && e.side !== 'clockwise' ? ' (clockwise was blocked)' : ''}.`
        : `Trap detected at ${pt(e.point)} after step ${e.step}; the sub-goal strategy is off, so the robot stays stuck.`);
    } else if (e.kind === 'release') {
      add(`Goal restored at step ${e.step} at ${pt(e.point)}: ${REASONS[e.reason] ?? e.reason}.`);
    } else if (e.kind === 'follow_start') {
      add(`Local minimum at ${pt(e.point)} after step ${e.step}: following the obstacle's edge (obstacle on the ${e.side}), ${e.goal_distance.toFixed(2)} m from the goal.`);
    } else if (e.kind === 'follow_end') {
      add(e.reason === 'left'
        ? `Left the edge at ${pt(e.point)} (step ${e.step}): the way to the goal is now shorter than anywhere along the edge.`
        : e.reason === 'replanned'
          ? `Stopped following the edge at ${pt(e.point)} (step ${e.step}): it had run longer than the straight way to the goal.`
          : `Back where the edge following began (step ${e.step}): the edge is a closed loop, so the goal cannot be reached.`);
    } else if (e.kind === 'replan') {
      add(`Stuck again near an earlier minimum at ${pt(e.point)} (step ${e.step}): planned a ${e.length.toFixed(1)} m way over the ${e.remembered} obstacles seen so far (unseen space assumed free), and follows it.`);
    }
  }
  if (events.length > LIMIT) add(`… and ${events.length - LIMIT} more events (traps and releases) not listed.`);
  const end = pointAt(results.result.path, pointCount(results.result.path) - 1);
  add(`Finished at ${pt(end)}: ${OUTCOME_WORDS[results.result.outcome]}.`);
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
    .map((t) => `${t.label} ${after[t.name] ? 'on' : 'off'}`)
    .join(', ');
}

export function updateExplain() {
  const active = activePreset();
  for (const name of Object.keys(registry.presets)) {
    const b = $(`preset-${name}`);
    if (b) b.setAttribute('aria-pressed', String(name === active));
  }
  // The ingredients of ours are in view while one of our presets is on.
  const ours = registry.toggles.some((t) => t.ours && model.improvements[t.name]);
  if (ours && $('ours-box')) $('ours-box').open = true;
  const box = $('explain');
  box.replaceChildren();
  for (const key of ['field', 'subgoal', 'adaptive']) {
    const p = document.createElement('p');
    p.textContent = EXPLAIN[key][model.improvements[key] ? 'on' : 'off'];
    box.append(p);
  }
}

function metricRow(label, r) {
  const tr = document.createElement('tr');
  const m = r.metrics;
  const ok = r.outcome === 'reached';
  const flags = ok ? caveats(r) : [];
  const short = { reached: 'reached', max_iterations: 'budget', stalled: 'stalled', collision: 'collision', unreachable: 'unreachable' };
  const outcome = `${short[r.outcome] ?? r.outcome}${flags.length ? ' ⚠' : ''}`;
  tr.title = [OUTCOME_WORDS[r.outcome] ?? r.outcome, ...flags].join('; ');
  // The outcome cell's tooltip is the caveat when there is one (not just "reached the goal").
  const cells = [[label], [outcome, flags.length ? `${OUTCOME_WORDS[r.outcome] ?? r.outcome}, but ${flags.join('; ')}` : OUTCOME_WORDS[r.outcome]], [ok ? fmt(m.length) : '—', 'length (m)'], [ok ? fmt(m.length_ratio) : '—', 'length ratio to the shortest path'],
    [ok ? fmt(m.smoothness) : '—', 'smoothness: total turning (rad)'], [ok ? fmt(m.min_clearance) : '—', 'minimum safety (m)'], [String(m.steps), 'steps'],
    [fmt(m.time_ms, m.time_ms < 10 ? 2 : 0), 'planning time (ms)']];
  const cols = ['planner', 'outcome', 'length', 'ratio', 'turn', 'safe', 'steps', 'ms'];
  cells.forEach(([v, title], k) => {
    const td = document.createElement('td');
    td.textContent = v;
    td.dataset.col = cols[k];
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
const BEST = [['length', -1], ['ratio', -1], ['turn', -1], ['safe', 1]];
function markBest(body) {
  const rows = [...body.querySelectorAll('tr[data-reached="true"]')].filter((tr) => tr.dataset.planner !== 'shortest');
  if (rows.length < 2) return;
  for (const [col, sign] of BEST) {
    const cells = rows.map((tr) => tr.querySelector(`td[data-col="${col}"]`)).filter((td) => td && Number.isFinite(Number(td.textContent)));
    if (cells.length < 2) continue;
    const top = Math.max(...cells.map((td) => sign * Number(td.textContent)));
    for (const td of cells) {
      if (sign * Number(td.textContent) === top) { td.classList.add('best'); td.title = `${td.title}; best in this column`; }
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
  body.replaceChildren(metricRow(`current (${results.result.planner})`, results.result));
  if (ui.compareOn) {
    // A row for every planner: its metrics, or why it did not run.
    for (const [name] of GHOSTS) {
      if (results.compare[name]) body.append(metricRow(name, results.compare[name]));
      else if (results.skipped?.[name]) body.append(reasonRow(name, `not run: ${humanize(results.skipped[name])}`));
    }
  }
  if (results.shortestResult && (ui.compareOn || ui.layers.shortest)) {
    body.append(metricRow('shortest', results.shortestResult));
  } else if (ui.compareOn && results.skipped?.shortest) {
    body.append(reasonRow('shortest', `not computed: ${humanize(results.skipped.shortest)}`));
  } else if (ui.compareOn && model.scene && !liveYardstick(model.scene)) {
    body.append(reasonRow('shortest', restYardstick(model.scene)
      ? `computed once the pointer rests (above ${LIVE_YARDSTICK} obstacles or ${8 * LIVE_YARDSTICK} corners it is not computed while a drag moves)`
      : `not computed in the page above ${REST_YARDSTICK} obstacles or ${REST_CORNERS} corners (apf plan --planner shortest computes it)`));
  }
  if (rrtOk() && (ui.compareOn || ui.layers.rrt)) {
    body.append(metricRow('RRT', results.rrt.result));
  } else if (ui.compareOn && results.rrtError) {
    body.append(reasonRow('RRT', `not run: ${humanize(results.rrtError)}`));
  }
  markBest(body);
}

// Ours (issue 20, part 4): what the planner was doing at path index `idx`, in words, from
// the last event at or before it (trap, sub-goal, boundary following, release, replan).
export function decisionAt(events, idx) {
  let last = null;
  for (const e of events || []) if (e.step <= idx && (!last || e.step >= last.step)) last = e;
  if (!last) return 'follow the field toward the goal (no trap so far)';
  const words = (s) => String(s).replace(/_/g, ' ');
  switch (last.kind) {
    case 'trap':
      return last.escape === false
        ? `trap detected at step ${last.step}; the sub-goal is off, so the robot stays stuck`
        : `trap detected at step ${last.step}: head for the sub-goal ${pt(last.subgoal)} (${words(last.side)})`;
    case 'release':
      return `released at step ${last.step} (${words(last.reason)}): back to the field toward the goal`;
    case 'follow_start':
      return `follow the obstacle's boundary (${last.side} hand) since step ${last.step}`;
    case 'follow_end':
      return `left the boundary at step ${last.step} (${words(last.reason)}): back to the field`;
    case 'replan':
      return `replanned at step ${last.step} over ${last.remembered} remembered obstacles`;
    default:
      return `${words(last.kind)} at step ${last.step}`;
  }
}

// Ours (issue 30): the planner's decisions in this run, in the readout's words: one line per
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
  return `In the planner's words (the readout's decision line): ${lines.map((l) => `“${l}”`).join('; ')}${more > 0 ? `; and ${more} more` : ''}.`;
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
    $('readout').textContent = `robot ${pt(q)} at step ${idx} of ${n - 1}, target ${pt(target)}\n(forces being computed…)`;
    return;
  }
  const mag = (v) => Math.hypot(v[0], v[1]);
  const vec = (v) => `(${fmt(v[0])}, ${fmt(v[1])}) |${fmt(mag(v))}|`;
  // Short lines (the key names each part in words), so two columns fit beside each other.
  const lines = [
    `robot ${pt(q)} at step ${idx} of ${n - 1}`,
    `target ${pt(target)}`,
    `F_att  (Eq. 2) attractive    ${vec(f.attractive)}`,
    `F_rep  (${{ improved: 'Eq. 6', bounded: 'Eq. 6*' }[kind] ?? 'Eq. 4'}) repulsive     ${vec(f.repulsive)}`,
  ];
  if (kind !== 'traditional') {
    lines.push(`F_rep1 (Eq. 7) from obstacles ${vec(f.rep1)}`);
    lines.push(`F_rep2 (Eq. 8) to the target  ${vec(f.rep2)}`);
  }
  lines.push(`F      resultant             ${vec(f.total)}`);
  if (kind === 'bounded') lines.push('* with the bounded factor (ours)');
  if (idx < r.steps.length) lines.push(`next step ${fmt(r.steps[idx], 3)} m`);
  lines.push(`decision: ${decisionAt(r.events, idx)}`);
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
  for (const [id, k] of [['sel-x', 0], ['sel-y', 1]]) {
    $(id).disabled = !at;
    if (!at) $(id).value = '';
    else if (!keep($(id))) $(id).value = String(+at[k].toPrecision(6));
  }
  if (sel && sel.kind === 'obstacle' && sel.index < model.scene.obstacles.length) {
    const o = model.scene.obstacles[sel.index];
    const kind = kindOf(o);
    $('selection').textContent = kind === 'disc' ? `obstacle ${sel.index + 1} at ${pt(o.center)}`
      : `obstacle ${sel.index + 1}, a ${kind}, at ${pt(anchorOf(o))} (drag its handles to turn or resize it; r turns it)`;
    // Ours (issue 34): a shape's size and turn boxes (a polygon has no turn of its own).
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
    // Ours (issue 34): the radius box edits discs; a shape's size is in its file.
    input.disabled = kind !== 'disc';
    if (kind !== 'disc') input.value = '';
    else if (!keep(input)) input.value = o.radius.toFixed(2);
    const vel = o.velocity ?? [0, 0];
    for (const [id, k] of [['sel-vx', 0], ['sel-vy', 1]]) {
      $(id).disabled = false;
      if (!keep($(id))) $(id).value = String(+vel[k].toPrecision(6));
    }
  } else {
    for (const id of ['sel-vx', 'sel-vy']) { $(id).disabled = true; $(id).value = ''; }
    for (const id of ['sel-w', 'sel-h', 'sel-turn']) { $(id).disabled = true; $(id).value = ''; }
    $('sel-size').hidden = true;
    $('sel-turn-box').hidden = true;
    $('sel-radius-box').hidden = false;
    if (sel && sel.kind === 'obstacle') model.selected = null;
    $('selection').textContent = sel && sel.kind !== 'obstacle' ? `${sel.kind} selected` : 'nothing selected';
    input.disabled = true;
    input.value = '';
  }
}
