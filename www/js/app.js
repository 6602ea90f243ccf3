// The playground: wires the page's controls and pointer input to the wasm World and paints
// what it returns. All physics (planning, fields, forces) happens in Rust.
import init, { World, validateScenario, randomScenario, colorRamp, planners, toggleInfo } from '../pkg/apf.js';
import { PARAMS, EXPLAIN } from './params.js';
import { makeView, draw } from './view.js';

const $ = (id) => document.getElementById(id);
const STORAGE_KEY = 'apf-playground-v1';
const HEAT_CELLS = 160;   // heat-map cells along the longer side
const DRAG_CELLS = 80;    // while dragging in a crowded scene (full resolution on release)
const CROWDED = 60;       // obstacles above which dragging uses DRAG_CELLS
const ARROW_CELLS = 22;   // force arrows along the longer side
const CONTOUR_LEVELS = 12;
const RRT_DELAY_MS = 150; // RRT waits until edits pause (it can take longer than a frame)

const state = {
  world: null,
  scene: null,
  params: null,
  improvements: { field: true, subgoal: true, adaptive: true },
  result: null,
  rrt: null,
  shortest: null,
  compare: {},
  layers: { heat: true, contours: false, arrows: false, influence: true, path: true, events: true, rrt: false, shortest: true },
  heatField: 'auto',
  compareOn: false,
  tool: 'move',
  selected: null,
  drag: null,
  robot: { index: 0, playing: false, last: 0 },
  scenarioKey: 's3_u_trap.json',
  scenarioNames: {},
  heat: null,
  contours: null,
  arrows: null,
  view: null,
  timings: [],
  legend: { min: 0, max: 1 },
};
// The registry of planners and toggles, read from the wasm module at start-up.
let PRESETS = {};
let TOGGLES = [];
// Ghost colours of the compare view (the legend in the Compare panel uses the same words).
const GHOSTS = [
  ['traditional', 'rgba(230,120,0,0.9)'],
  ['improved', 'rgba(0,110,255,0.9)'],
  ['robust', 'rgba(20,150,70,0.9)'],
  ['guided', 'rgba(0,160,175,0.9)'],
];
const LIVE_YARDSTICK = 50;
let rrtTimer = 0;
let saveTimer = 0;
let frameQueued = false;

// ---- messages -------------------------------------------------------------------------------

function showError(text) {
  const m = $('message');
  m.textContent = text;
  m.hidden = false;
}
function clearError() {
  $('message').hidden = true;
  $('message').textContent = '';
}
function errorText(e) {
  return e instanceof Error ? e.message : String(e);
}

// Run an edit on the world; on error show it and keep the last good scene (the world itself
// rejects invalid edits without changing anything).
function tryEdit(what, fn) {
  try {
    fn();
    clearError();
    return true;
  } catch (e) {
    showError(`${what}: ${errorText(e)}`);
    return false;
  }
}

// ---- computing ------------------------------------------------------------------------------

function fieldKind() {
  if (state.improvements.bounded) return 'bounded';
  return state.improvements.field ? 'improved' : 'traditional';
}

function heatKind() {
  return state.heatField === 'auto' ? fieldKind() : state.heatField;
}

function gridSize(cells) {
  const [x0, y0, x1, y1] = state.scene.bounds;
  const w = x1 - x0; const h = y1 - y0;
  return w >= h ? [cells, Math.max(1, Math.round(cells * h / w))] : [Math.max(1, Math.round(cells * w / h)), cells];
}

// The target the robot is heading for at path index `idx`: the active sub-goal or the goal.
function targetAt(idx) {
  let target = state.scene.goal;
  let trap = null;
  if (!state.result) return { target, trap };
  state.result.events.forEach((e, i) => {
    if (e.step > idx) return;
    if (e.kind === 'trap' && e.escape) { target = e.subgoal; trap = i; }
    if (e.kind === 'release') { target = state.scene.goal; trap = null; }
  });
  return { target, trap };
}

function computeField() {
  const t0 = performance.now();
  const kind = heatKind();
  const playingTarget = state.robot.index > 0 ? targetAt(state.robot.index).target : null;
  const [tx, ty] = playingTarget ?? [undefined, undefined];
  if (state.layers.heat || state.layers.contours) {
    const coarse = state.drag && state.scene.obstacles.length > CROWDED;
    const [nx, ny] = gridSize(coarse ? DRAG_CELLS : HEAT_CELLS);
    const img = state.world.fieldImage(nx, ny, kind, state.layers.contours ? CONTOUR_LEVELS : 0, tx, ty);
    const off = state.heat && state.heat.width === nx && state.heat.height === ny ? state.heat : document.createElement('canvas');
    off.width = nx; off.height = ny;
    off.getContext('2d').putImageData(new ImageData(img.rgba, nx, ny), 0, 0);
    state.heat = off;
    state.contours = state.layers.contours ? img.contours : null;
    state.legend = { min: img.min, max: img.max };
    img.free();
  }
  if (state.layers.arrows) {
    const [nx, ny] = gridSize(ARROW_CELLS);
    const f = state.world.sampleField(nx, ny, kind, tx, ty);
    state.arrows = { nx, ny, force: f.force };
    f.free();
  } else {
    state.arrows = null;
  }
  return performance.now() - t0;
}

function planAll() {
  const t0 = performance.now();
  state.result = state.world.plan();
  state.compare = {};
  if (state.compareOn) {
    // planWith runs a registry planner with its own preset and leaves the world's toggles alone.
    for (const [name] of GHOSTS) state.compare[name] = state.world.planWith(name);
  }
  state.shortest = null;
  // The exact search is O(n^2): live up to 50 obstacles (the wasm plan() includes the ratio up
  // to the same size), beyond that not drawn while editing.
  if ((state.layers.shortest || state.compareOn) && state.scene.obstacles.length <= LIVE_YARDSTICK) {
    try {
      state.shortest = state.world.shortestPath();
    } catch (e) {
      state.shortest = null; // a scene too large for the exact search: no yardstick drawn
    }
  }
  return performance.now() - t0;
}

function computeRrt() {
  if (!(state.layers.rrt || state.compareOn)) { state.rrt = null; return; }
  const seed = Number($('rrt-seed').value);
  try {
    const out = state.world.planRrt(seed);
    state.rrt = { result: out.result, path: out.result.path, tree: out.tree };
  } catch (e) {
    state.rrt = null;
    showError(`RRT: ${errorText(e)}`);
  }
}

function scheduleRrt(immediate = false) {
  clearTimeout(rrtTimer);
  if (!(state.layers.rrt || state.compareOn)) { state.rrt = null; return; }
  if (immediate) { computeRrt(); return; }
  rrtTimer = setTimeout(() => { computeRrt(); render(); updateMetrics(); }, RRT_DELAY_MS);
}

// Replan and repaint after any change of the scene, the toggles or the parameters.
function refresh({ rrtNow = false } = {}) {
  state.scene = state.world.scenario();
  state.params = state.world.params();
  const planMs = planAll();
  state.robot.index = Math.min(state.robot.index, state.result.path.length - 1);
  const fieldMs = computeField();
  scheduleRrt(rrtNow || !state.drag);
  const drawMs = render();
  state.timings.push({ plan: planMs, field: fieldMs, draw: drawMs });
  if (state.timings.length > 500) state.timings.shift();
  $('plan-time').textContent = `plan ${planMs.toFixed(1)} ms`;
  $('field-time').textContent = `field ${fieldMs.toFixed(1)} ms`;
  $('draw-time').textContent = `draw ${drawMs.toFixed(1)} ms`;
  updateOutcome();
  updateStory();
  updateMetrics();
  updateReadout();
  updateSelection();
  syncParamInputs();
  persistSoon();
}

// ---- painting -------------------------------------------------------------------------------

function resizeCanvas() {
  const c = $('scene');
  const dpr = window.devicePixelRatio || 1;
  const rect = c.getBoundingClientRect();
  const w = Math.max(1, Math.round(rect.width * dpr));
  const h = Math.max(1, Math.round(rect.height * dpr));
  if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
  state.view = makeView(c, state.scene.bounds, dpr);
}

function render() {
  const t0 = performance.now();
  resizeCanvas();
  const ghosts = [];
  if (state.compareOn) {
    for (const [name, color] of GHOSTS) {
      if (state.compare[name]) ghosts.push({ path: state.compare[name].path, color });
    }
  }
  if (state.shortest && (state.layers.shortest || state.compareOn)) {
    const p = state.shortest.path;
    const pts = [];
    for (let i = 0; i + 1 < p.length; i += 2) pts.push([p[i], p[i + 1]]);
    ghosts.push({ path: pts, color: 'rgba(20,20,20,0.85)', dash: [2, 4], width: 2 });
  }
  const { trap } = targetAt(state.robot.index);
  draw($('scene').getContext('2d'), state.view, {
    scene: state.scene,
    params: state.params,
    result: state.result,
    improvements: state.improvements,
    heat: state.heat,
    contours: state.contours,
    arrows: state.arrows,
    rrt: state.layers.rrt || state.compareOn ? state.rrt : null,
    ghosts,
    layers: { ...state.layers, rrt: state.layers.rrt || state.compareOn },
    selected: state.selected,
    robot: state.robot.index > 0 || state.robot.playing ? state.robot : null,
    activeTrap: state.robot.index > 0 ? trap : null,
  });
  $('legend-max').textContent = `U ${state.legend.max.toPrecision(3)}`;
  $('legend-min').textContent = `U ${state.legend.min.toPrecision(3)}`;
  return performance.now() - t0;
}

function queueFrame() {
  if (frameQueued) return;
  frameQueued = true;
  requestAnimationFrame(() => { frameQueued = false; applyDrag(); });
}

function drawLegend() {
  const c = $('legend');
  const ctx = c.getContext('2d');
  const ramp = colorRamp(c.height);
  const img = ctx.createImageData(c.width, c.height);
  for (let y = 0; y < c.height; y++) {
    const k = (c.height - 1 - y) * 4;
    for (let x = 0; x < c.width; x++) img.data.set(ramp.subarray(k, k + 4), (y * c.width + x) * 4);
  }
  ctx.putImageData(img, 0, 0);
}

// ---- text panels ----------------------------------------------------------------------------

const fmt = (v, d = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(d));
const pt = (p) => `(${p[0].toFixed(2)}, ${p[1].toFixed(2)})`;
const OUTCOME_WORDS = {
  reached: 'reached the goal',
  collision: 'did not reach the goal: collision with an obstacle',
  stalled: 'did not reach the goal: stalled (the resultant force vanished)',
  max_iterations: 'did not reach the goal: stopped after the iteration budget (max_iterations)',
  unreachable: 'did not reach the goal: no collision-free path exists (the start or the goal is enclosed)',
};

// What a plain "success" would hide: leaving the map, cutting a disc between two points, or
// a path more than twice the shortest possible one.
function caveats(r) {
  const m = r.metrics;
  const out = [];
  if (!m.inside_bounds) out.push(`it left the map (${m.points_outside} points outside)`);
  if (!m.segments_clear) out.push('a step cuts through an obstacle between two path points');
  if (m.length_ratio !== null && m.length_ratio > 2) out.push(`it is ${m.length_ratio.toFixed(1)}x the shortest possible path`);
  return out;
}

function updateOutcome() {
  const r = state.result;
  const el = $('outcome');
  const reached = r.outcome === 'reached';
  const warn = reached ? caveats(r) : [];
  const verdict = reached ? (warn.length ? 'success with caveats' : 'success') : 'failed';
  const ratio = r.metrics.length_ratio;
  const yard = reached && ratio !== null ? `; ${ratio.toFixed(2)}x the shortest possible length` : '';
  el.textContent = `Outcome (${r.planner}): ${verdict}, ${OUTCOME_WORDS[r.outcome] ?? r.outcome} after ${r.metrics.steps} steps${yard}${warn.length ? ` (but ${warn.join('; ')})` : ''}`;
  el.className = `outcome ${reached ? (warn.length ? 'warn' : 'good') : 'bad'}`;
  el.dataset.outcome = r.outcome;
  el.dataset.strict = String(r.metrics.strict_success);
  el.dataset.ratio = ratio === null ? '' : String(ratio);
}

function updateStory() {
  const list = $('story');
  list.replaceChildren();
  const add = (text) => { const li = document.createElement('li'); li.textContent = text; list.append(li); };
  const REASONS = {
    subgoal_reached: 'the sub-goal was reached',
    left_trap_region: 'the robot left the trap region',
    escape_timeout: 'the escape budget ran out',
    retrapped: 'a new trap was found on the way',
  };
  for (const e of state.result.events) {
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
        : `Back where the edge following began (step ${e.step}): the edge is a closed loop, so the goal cannot be reached.`);
    }
  }
  const end = state.result.path[state.result.path.length - 1];
  add(`Finished at ${pt(end)}: ${OUTCOME_WORDS[state.result.outcome]}.`);
}

function updateExplain() {
  const box = $('explain');
  box.replaceChildren();
  for (const key of ['field', 'subgoal', 'adaptive']) {
    const p = document.createElement('p');
    p.textContent = EXPLAIN[key][state.improvements[key] ? 'on' : 'off'];
    box.append(p);
  }
}

function metricRow(label, r) {
  const tr = document.createElement('tr');
  const m = r.metrics;
  const ok = r.outcome === 'reached';
  const flags = ok ? caveats(r) : [];
  const outcome = flags.length ? `${r.outcome} ⚠` : r.outcome;
  tr.title = flags.join('; ');
  for (const v of [label, outcome, ok ? fmt(m.length) : '—', ok ? fmt(m.length_ratio) : '—', ok ? fmt(m.smoothness) : '—',
    ok ? fmt(m.min_clearance) : '—', String(m.steps), fmt(m.time_ms, 3)]) {
    const td = document.createElement('td');
    td.textContent = v;
    tr.append(td);
  }
  return tr;
}

function updateMetrics() {
  const body = $('metrics').querySelector('tbody');
  body.replaceChildren(metricRow(`current (${state.result.planner})`, state.result));
  if (state.compareOn) {
    for (const [name] of GHOSTS) if (state.compare[name]) body.append(metricRow(name, state.compare[name]));
  }
  if (state.shortest && (state.compareOn || state.layers.shortest)) {
    body.append(metricRow('shortest', state.world.planWith('shortest')));
  }
  if (state.rrt && (state.compareOn || state.layers.rrt)) body.append(metricRow('RRT', state.rrt.result));
}

function updateReadout() {
  const r = state.result;
  const idx = Math.min(state.robot.index, r.path.length - 1);
  const q = r.path[idx];
  const { target } = targetAt(idx);
  const kind = fieldKind();
  const f = state.world.forceAt(q[0], q[1], kind, target[0], target[1]);
  const mag = (v) => Math.hypot(v[0], v[1]);
  const vec = (v) => `(${fmt(v[0])}, ${fmt(v[1])}) |${fmt(mag(v))}|`;
  const lines = [
    `robot ${pt(q)} at step ${idx} of ${r.path.length - 1}, target ${pt(target)}`,
    `attractive F_att (Eq. 2)   ${vec(f.attractive)}`,
    `repulsive  F_rep (${{ improved: 'Eq. 6', bounded: 'Eq. 6, bounded factor (ours)' }[kind] ?? 'Eq. 4'})   ${vec(f.repulsive)}`,
  ];
  if (kind !== 'traditional') {
    lines.push(`  away from obstacles F_rep1 (Eq. 7) ${vec(f.rep1)}`);
    lines.push(`  toward the target  F_rep2 (Eq. 8) ${vec(f.rep2)}`);
  }
  lines.push(`resultant F                ${vec(f.total)}`);
  if (idx < r.steps.length) lines.push(`next step ${fmt(r.steps[idx], 3)} m`);
  $('readout').textContent = lines.join('\n');
}

function updateSelection() {
  const sel = state.selected;
  const input = $('sel-radius');
  if (sel && sel.kind === 'obstacle' && sel.index < state.scene.obstacles.length) {
    const o = state.scene.obstacles[sel.index];
    $('selection').textContent = `obstacle ${sel.index} at ${pt(o.center)}`;
    input.disabled = false;
    if (document.activeElement !== input) input.value = o.radius.toFixed(2);
  } else {
    if (sel && sel.kind === 'obstacle') state.selected = null;
    $('selection').textContent = sel && sel.kind !== 'obstacle' ? `${sel.kind} selected` : 'nothing selected';
    input.disabled = true;
    input.value = '';
  }
}

// ---- parameters -----------------------------------------------------------------------------

function buildParams() {
  const box = $('params');
  let group = '';
  for (const p of PARAMS) {
    if (p.group !== group) {
      group = p.group;
      const h = document.createElement('h3');
      h.textContent = group;
      h.style.fontSize = '0.85rem';
      h.style.margin = '0.5rem 0 0.1rem';
      box.append(h);
    }
    const row = document.createElement('div');
    row.className = 'param';
    const id = `p-${p.name}`;
    row.innerHTML = `<label for="${id}">${p.label} (${p.name})</label>
      <input type="range" id="${id}-range" aria-label="${p.label} slider" min="${p.min}" max="${p.max}" step="${p.step}">
      <input type="number" id="${id}" step="${p.step}">
      <span class="unit">${p.unit}</span>`;
    box.append(row);
    const range = row.querySelector('input[type=range]');
    const num = row.querySelector('input[type=number]');
    const apply = (value) => {
      if (tryEdit(`Parameter ${p.name}`, () => state.world.setParam(p.name, Number(value)))) refresh();
      else syncParamInputs();
    };
    range.addEventListener('input', () => apply(range.value));
    num.addEventListener('change', () => apply(num.value));
  }
}

function syncParamInputs() {
  for (const p of PARAMS) {
    const v = state.params[p.name];
    const num = $(`p-${p.name}`);
    const range = $(`p-${p.name}-range`);
    if (document.activeElement !== num) num.value = String(+v.toPrecision(6));
    if (document.activeElement !== range) range.value = String(v);
  }
}

// ---- toggles --------------------------------------------------------------------------------

// Every toggle (the paper's three and ours) as booleans; unknown keys are dropped.
function fullToggles(imp) {
  const out = {};
  for (const t of TOGGLES) out[t.name] = !!(imp && imp[t.name]);
  return out;
}

function setImprovements(imp) {
  state.improvements = fullToggles(imp);
  if (state.world) state.world.setToggles(state.improvements);
  for (const t of TOGGLES) {
    const box = $(`t-${t.name}`);
    if (box) box.checked = state.improvements[t.name];
  }
  updateExplain();
}

function buildOurToggles() {
  const box = $('ours-toggles');
  for (const t of TOGGLES.filter((x) => x.ours)) {
    const label = document.createElement('label');
    label.className = 'check';
    label.title = t.description;
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.id = `t-${t.name}`;
    label.append(input, ` ${t.label}`);
    const hint = document.createElement('p');
    hint.className = 'hint';
    hint.textContent = t.description;
    box.append(label, hint);
  }
}

// ---- loading scenes -------------------------------------------------------------------------

function loadScene(scene, { keepSelection = false } = {}) {
  // Validate first so a broken scene leaves the current one in place.
  const problems = validateScenario(typeof scene === 'string' ? scene : JSON.parse(JSON.stringify(scene)));
  if (problems.length) throw new Error(problems.join('; '));
  if (state.world) state.world.loadScenario(scene);
  else state.world = new World(scene);
  if (!keepSelection) state.selected = null;
  state.robot = { index: 0, playing: false, last: 0 };
  $('play').textContent = 'Play';
  state.world.setToggles(state.improvements);
  clearError();
  refresh({ rrtNow: true });
}

async function loadNamed(key) {
  if (key === 'random') {
    const seed = Number($('seed').value);
    loadScene(randomScenario(seed));
  } else {
    const res = await fetch(`scenarios/${key}`);
    if (!res.ok) throw new Error(`cannot load scenarios/${key}: HTTP ${res.status}`);
    loadScene(await res.text());
  }
  state.scenarioKey = key;
  $('scenario').value = key;
  document.body.dataset.scenario = key;
}

async function buildScenarioSelect() {
  const sel = $('scenario');
  let files = [];
  try {
    files = await (await fetch('scenarios/index.json')).json();
  } catch (e) {
    showError(`Cannot list the scenarios: ${errorText(e)}`);
  }
  for (const f of files) {
    let name = f;
    try { name = (await (await fetch(`scenarios/${f}`)).json()).name || f; } catch { /* keep file name */ }
    state.scenarioNames[f] = name;
    sel.append(new Option(name, f));
  }
  sel.append(new Option('Random field (seeded)', 'random'));
}

// ---- persistence and sharing ----------------------------------------------------------------

function snapshot() {
  return {
    scene: state.world.scenario(),
    improvements: state.improvements,
    layers: state.layers,
    heatField: state.heatField,
    compare: state.compareOn,
    scenarioKey: state.scenarioKey,
    seed: Number($('seed').value),
    rrtSeed: Number($('rrt-seed').value),
  };
}

function persistSoon() {
  clearTimeout(saveTimer);
  saveTimer = setTimeout(() => {
    try { localStorage.setItem(STORAGE_KEY, JSON.stringify(snapshot())); } catch { /* storage full or blocked */ }
  }, 200);
}

function b64urlEncode(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  bytes.forEach((b) => { bin += String.fromCharCode(b); });
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}
function b64urlDecode(text) {
  const bin = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

function shareUrl() {
  const s = snapshot();
  const payload = b64urlEncode(JSON.stringify({ scene: s.scene, improvements: s.improvements }));
  return `${location.origin}${location.pathname}#state=${payload}`;
}

function applySettings(saved) {
  if (saved.improvements) {
    state.improvements = fullToggles(saved.improvements);
  }
  if (saved.layers) Object.assign(state.layers, saved.layers);
  if (saved.heatField) state.heatField = saved.heatField;
  if (typeof saved.compare === 'boolean') state.compareOn = saved.compare;
  if (Number.isFinite(saved.seed)) $('seed').value = saved.seed;
  if (Number.isFinite(saved.rrtSeed)) $('rrt-seed').value = saved.rrtSeed;
  if (saved.scenarioKey) state.scenarioKey = saved.scenarioKey;
}

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// ---- pointer and keyboard editing -----------------------------------------------------------

function eventWorld(ev) {
  const rect = $('scene').getBoundingClientRect();
  return state.view.toWorld(ev.clientX - rect.left, ev.clientY - rect.top);
}

function hitTest([x, y]) {
  const tol = 9 / state.view.scale; // 9 CSS px in metres
  const near = (p, r) => Math.hypot(p[0] - x, p[1] - y) <= r + tol;
  if (near(state.scene.start, 0)) return { kind: 'start' };
  if (near(state.scene.goal, 0)) return { kind: 'goal' };
  for (let i = state.scene.obstacles.length - 1; i >= 0; i--) {
    const o = state.scene.obstacles[i];
    if (near(o.center, o.radius)) return { kind: 'obstacle', index: i };
  }
  return null;
}

function moveSelected(kind, index, p) {
  if (kind === 'start') return tryEdit('Start', () => state.world.setStart(p[0], p[1]));
  if (kind === 'goal') return tryEdit('Goal', () => state.world.setGoal(p[0], p[1]));
  return tryEdit(`Obstacle ${index}`, () => state.world.moveObstacle(index, p[0], p[1]));
}

function applyDrag() {
  const d = state.drag;
  if (!d || !d.pending) return;
  const p = d.pending;
  d.pending = null;
  moveSelected(d.kind, d.index, [p[0] - d.offset[0], p[1] - d.offset[1]]);
  refresh();
}

function addObstacleAt(p) {
  let index = -1;
  if (tryEdit('Add obstacle', () => { index = state.world.addObstacle(p[0], p[1], 0.5); })) {
    state.selected = { kind: 'obstacle', index };
    refresh();
  }
}

function deleteObstacle(index) {
  if (tryEdit('Delete obstacle', () => state.world.removeObstacle(index))) {
    state.selected = null;
    refresh();
  }
}

function setupPointer() {
  const c = $('scene');
  c.addEventListener('pointerdown', (ev) => {
    if (ev.button !== 0) return;
    c.focus();
    const p = eventWorld(ev);
    const hit = hitTest(p);
    if (state.tool === 'add' && !hit) { addObstacleAt(p); return; }
    if (state.tool === 'delete') { if (hit && hit.kind === 'obstacle') deleteObstacle(hit.index); return; }
    state.selected = hit;
    if (hit) {
      const at = hit.kind === 'obstacle' ? state.scene.obstacles[hit.index].center : state.scene[hit.kind];
      state.drag = { ...hit, offset: [p[0] - at[0], p[1] - at[1]], pending: null };
      c.setPointerCapture(ev.pointerId);
      ev.preventDefault();
    }
    updateSelection();
    render();
  });
  c.addEventListener('pointermove', (ev) => {
    if (!state.drag) {
      c.style.cursor = hitTest(eventWorld(ev)) ? 'grab' : 'crosshair';
      return;
    }
    state.drag.pending = eventWorld(ev);
    queueFrame();
  });
  const end = (ev) => {
    if (!state.drag) return;
    if (state.drag.pending) applyDrag();
    state.drag = null;
    if (c.hasPointerCapture(ev.pointerId)) c.releasePointerCapture(ev.pointerId);
    refresh({ rrtNow: true }); // full-resolution field and the deferred RRT
  };
  c.addEventListener('pointerup', end);
  c.addEventListener('pointercancel', end);
  c.addEventListener('dblclick', (ev) => {
    const p = eventWorld(ev);
    if (!hitTest(p)) addObstacleAt(p);
  });
  c.addEventListener('wheel', (ev) => {
    const hit = hitTest(eventWorld(ev));
    if (!hit || hit.kind !== 'obstacle') return;
    ev.preventDefault();
    const o = state.scene.obstacles[hit.index];
    const r = Math.max(0, o.radius + (ev.deltaY < 0 ? 0.1 : -0.1));
    state.selected = hit;
    if (tryEdit(`Obstacle ${hit.index} radius`, () => state.world.resizeObstacle(hit.index, r))) refresh();
  }, { passive: false });
  c.addEventListener('keydown', (ev) => {
    const n = state.scene.obstacles.length;
    const sel = state.selected;
    if (ev.key === ']' || ev.key === '[') {
      if (!n) return;
      const cur = sel && sel.kind === 'obstacle' ? sel.index : -1;
      const next = ev.key === ']' ? (cur + 1) % n : (cur - 1 + n) % n;
      state.selected = { kind: 'obstacle', index: next };
      updateSelection(); render(); ev.preventDefault();
      return;
    }
    if (!sel) return;
    const d = ev.shiftKey ? 1 : 0.1;
    const moves = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
    if (moves[ev.key]) {
      const at = sel.kind === 'obstacle' ? state.scene.obstacles[sel.index].center : state.scene[sel.kind];
      if (moveSelected(sel.kind, sel.index, [at[0] + moves[ev.key][0], at[1] + moves[ev.key][1]])) refresh();
      ev.preventDefault();
    } else if (sel.kind === 'obstacle' && (ev.key === '+' || ev.key === '=' || ev.key === '-')) {
      const o = state.scene.obstacles[sel.index];
      const r = Math.max(0, o.radius + (ev.key === '-' ? -0.1 : 0.1));
      if (tryEdit(`Obstacle ${sel.index} radius`, () => state.world.resizeObstacle(sel.index, r))) refresh();
      ev.preventDefault();
    } else if (sel.kind === 'obstacle' && (ev.key === 'Delete' || ev.key === 'Backspace')) {
      deleteObstacle(sel.index);
      ev.preventDefault();
    }
  });
}

// ---- playback -------------------------------------------------------------------------------

function tick(now) {
  if (!state.robot.playing) return;
  const dt = Math.min(0.1, (now - state.robot.last) / 1000);
  state.robot.last = now;
  state.robot.acc = (state.robot.acc ?? 0) + dt * Number($('speed').value);
  const advance = Math.floor(state.robot.acc);
  state.robot.acc -= advance;
  const lastIndex = state.result.path.length - 1;
  state.robot.index = Math.min(lastIndex, state.robot.index + advance);
  if (advance > 0) { computeField(); render(); updateReadout(); }
  if (state.robot.index >= lastIndex) { state.robot.playing = false; $('play').textContent = 'Play'; return; }
  requestAnimationFrame(tick);
}

function setupPlayback() {
  $('play').addEventListener('click', () => {
    state.robot.playing = !state.robot.playing;
    $('play').textContent = state.robot.playing ? 'Pause' : 'Play';
    if (state.robot.playing) {
      if (state.robot.index >= state.result.path.length - 1) state.robot.index = 0;
      state.robot.last = performance.now();
      requestAnimationFrame(tick);
    }
  });
  $('step').addEventListener('click', () => {
    state.robot.playing = false;
    $('play').textContent = 'Play';
    state.robot.index = Math.min(state.result.path.length - 1, state.robot.index + 1);
    computeField(); render(); updateReadout();
  });
  $('reset').addEventListener('click', () => {
    state.robot = { index: 0, playing: false, last: 0 };
    $('play').textContent = 'Play';
    computeField(); render(); updateReadout();
  });
  $('speed').addEventListener('input', () => { $('speed-value').textContent = $('speed').value; });
}

// ---- controls -------------------------------------------------------------------------------

function setupControls() {
  for (const t of TOGGLES) {
    const box = $(`t-${t.name}`);
    box.addEventListener('change', () => {
      setImprovements({ ...state.improvements, [t.name]: box.checked });
      refresh();
    });
  }
  for (const name of ['traditional', 'improved', 'robust', 'guided']) {
    $(`preset-${name}`).addEventListener('click', () => { setImprovements(PRESETS[name]); refresh(); });
  }

  for (const [id, key] of [['l-heat', 'heat'], ['l-contours', 'contours'], ['l-arrows', 'arrows'], ['l-influence', 'influence'],
    ['l-path', 'path'], ['l-events', 'events'], ['l-rrt', 'rrt'], ['l-shortest', 'shortest']]) {
    $(id).checked = state.layers[key];
    $(id).addEventListener('change', () => { state.layers[key] = $(id).checked; refresh({ rrtNow: true }); });
  }
  $('heat-field').value = state.heatField;
  $('heat-field').addEventListener('change', () => { state.heatField = $('heat-field').value; refresh(); });
  $('compare').checked = state.compareOn;
  $('compare').addEventListener('change', () => { state.compareOn = $('compare').checked; refresh({ rrtNow: true }); });
  $('rrt-seed').addEventListener('change', () => refresh({ rrtNow: true }));

  $('scenario').addEventListener('change', () => {
    loadNamed($('scenario').value).catch((e) => showError(`Scenario: ${errorText(e)}`));
  });
  $('seed').addEventListener('change', () => {
    if ($('scenario').value === 'random') loadNamed('random').catch((e) => showError(`Random field: ${errorText(e)}`));
  });

  for (const [id, tool] of [['tool-move', 'move'], ['tool-add', 'add'], ['tool-delete', 'delete']]) {
    $(id).addEventListener('click', () => {
      state.tool = tool;
      for (const other of ['tool-move', 'tool-add', 'tool-delete']) $(other).setAttribute('aria-pressed', String(other === id));
    });
  }
  $('sel-radius').addEventListener('change', () => {
    const sel = state.selected;
    if (!sel || sel.kind !== 'obstacle') return;
    if (tryEdit(`Obstacle ${sel.index} radius`, () => state.world.resizeObstacle(sel.index, Number($('sel-radius').value)))) refresh();
    else updateSelection();
  });

  $('reset-params').addEventListener('click', () => {
    if (tryEdit('Reset parameters', () => state.world.setParams(World.defaultParams()))) refresh();
  });

  $('export').addEventListener('click', () => {
    download('scene.json', new Blob([state.world.scenarioJson()], { type: 'application/json' }));
  });
  $('import').addEventListener('change', async () => {
    const file = $('import').files[0];
    if (!file) return;
    const text = await file.text();
    $('import').value = '';
    try {
      JSON.parse(text);
    } catch (e) {
      showError(`Import of ${file.name} failed: the file is not JSON (${errorText(e)}); the scene is unchanged.`);
      return;
    }
    try {
      loadScene(text);
    } catch (e) {
      showError(`Import of ${file.name} failed: ${errorText(e)}; the scene is unchanged.`);
    }
  });
  $('share').addEventListener('click', async () => {
    const url = shareUrl();
    history.replaceState(null, '', url);
    const box = $('share-url');
    box.hidden = false;
    box.value = url;
    box.select();
    try { await navigator.clipboard.writeText(url); } catch { /* clipboard may be unavailable */ }
  });
  $('save-png').addEventListener('click', () => {
    $('scene').toBlob((blob) => blob && download('apf-scene.png', blob), 'image/png');
  });
  $('save-csv').addEventListener('click', () => {
    const r = state.result;
    const rows = ['step,x,y,step_size'];
    r.path.forEach((p, i) => rows.push(`${i},${p[0]},${p[1]},${i < r.steps.length ? r.steps[i] : ''}`));
    download('apf-path.csv', new Blob([rows.join('\n') + '\n'], { type: 'text/csv' }));
  });
  window.addEventListener('resize', () => { render(); });
}

// ---- automation hook ------------------------------------------------------------------------

function installHook() {
  window.playground = {
    // The current scene (scenario format), toggles, parameters and plan (CLI JSON shape).
    getState: () => ({
      scene: state.world.scenario(),
      improvements: { ...state.improvements },
      params: state.world.params(),
      result: state.result,
    }),
    // Load a scenario object; throws (and shows the message) when it is invalid.
    loadScenario: (obj) => {
      try {
        loadScene(obj);
        state.scenarioKey = 'custom';
        return true;
      } catch (e) {
        showError(`Scenario: ${errorText(e)}`);
        throw e;
      }
    },
    // Client (CSS pixel) coordinates of a world point, for tests that drag like a user.
    worldToClient: ([x, y]) => {
      const rect = $('scene').getBoundingClientRect();
      const [px, py] = state.view.toPx([x, y]);
      return [rect.left + px, rect.top + py];
    },
    setImprovements: (imp) => { setImprovements({ ...state.improvements, ...imp }); refresh(); },
    // Switch every toggle to a registry preset: 'traditional', 'improved', 'robust', 'guided'.
    setPlanner: (name) => {
      if (!PRESETS[name]) throw new Error(`unknown planner preset "${name}"; use ${Object.keys(PRESETS).join(', ')}`);
      setImprovements(PRESETS[name]);
      refresh();
    },
    // The exact shortest length of the scene on screen (null: unreachable or too large).
    yardstick: () => state.world.yardstick() ?? null,
    timings: () => state.timings.slice(),
  };
}

// ---- start ----------------------------------------------------------------------------------

async function main() {
  try {
    await init();
  } catch (e) {
    showError(`The WebAssembly module failed to load: ${errorText(e)}`);
    $('outcome').textContent = 'Outcome: unavailable (wasm did not load)';
    return;
  }
  TOGGLES = toggleInfo();
  for (const p of planners()) if (p.toggles) PRESETS[p.name] = fullToggles(p.preset);
  state.improvements = fullToggles(state.improvements);
  buildOurToggles();
  buildParams();
  drawLegend();
  await buildScenarioSelect();

  let saved = null;
  try { saved = JSON.parse(localStorage.getItem(STORAGE_KEY) || 'null'); } catch { saved = null; }
  let shared = null;
  if (location.hash.startsWith('#state=')) {
    try { shared = JSON.parse(b64urlDecode(location.hash.slice(7))); } catch (e) {
      showError(`The share link could not be read (${errorText(e)}); showing the last scene instead.`);
    }
  }
  if (saved) applySettings(saved);
  if (shared) applySettings({ improvements: shared.improvements });
  setImprovements(state.improvements);
  setupControls();
  setupPointer();
  setupPlayback();
  installHook();

  const attempts = [];
  if (shared && shared.scene) attempts.push(['share link', () => { loadScene(shared.scene); state.scenarioKey = 'custom'; }]);
  if (saved && saved.scene) attempts.push(['saved scene', () => loadScene(saved.scene)]);
  attempts.push(['default scenario', () => loadNamed(state.scenarioKey in state.scenarioNames ? state.scenarioKey : 's3_u_trap.json')]);
  attempts.push(['first scenario', () => loadNamed(Object.keys(state.scenarioNames)[0] ?? 'random')]);
  for (const [what, fn] of attempts) {
    try {
      await fn();
      break;
    } catch (e) {
      showError(`The ${what} could not be loaded: ${errorText(e)}`);
    }
  }
  if (state.scenarioKey in state.scenarioNames || state.scenarioKey === 'random') $('scenario').value = state.scenarioKey;
  document.body.dataset.ready = 'true';
}

main();
