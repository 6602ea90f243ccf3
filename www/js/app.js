// The playground's main thread: takes input, keeps the scene being edited, posts jobs to the
// planning worker (www/js/worker.js) and paints what comes back. Planning, field sampling and
// painting the heat map happen in Rust inside the worker, so no plan, however long, freezes
// the page. The main thread's own wasm World is only the scene's model: it validates every edit
// synchronously (a bad edit is refused at once, the last good scene kept) and never plans.
import init, { World, validateScenario, randomScenario, colorRamp, planners, toggleInfo } from '../pkg/apf.js';
import { PARAMS, EXPLAIN } from './params.js';
import { makeView, draw, drawKey, keyHeight, keyLabels, pointAt, pointCount } from './view.js';
import { setupRobustness } from './robustness.js';
import { stepBins, humanize, nextStep } from './util.js';
import { makeCharts } from './charts.js';
import { setupLessons } from './lessons.js';

const $ = (id) => document.getElementById(id);
const STORAGE_KEY = 'apf-playground-v1';
const HEAT_MAX = 512;      // heat-map pixels along the longer side (device pixels, at most)
const HEAT_DRAG = 256;     // while a drag is moving; refined REFINE_MS after the last move
const REFINE_MS = 60;
const ARROW_CELLS = 22;    // force arrows along the longer side
const CONTOUR_CELLS = 160; // contours are lines: they need far fewer cells than the picture
const CONTOUR_LEVELS = 12;
const SUPERSEDE_MS = 250;  // a job running this long is abandoned (worker restarted) once a newer one waits
const STALE_PAINT_MS = 80; // no result this long after an edit: paint the scene without the old path
const CANCEL_AFTER_MS = 150; // show the Cancel button once a plan has run this long
const UNDO_LIMIT = 200;    // edits kept for undo
const COALESCE_MS = 800;   // slider moves of one parameter within this long are one undo step

const state = {
  world: null,
  scene: null,
  params: null,
  improvements: { field: true, subgoal: true, adaptive: true },
  result: null,
  rrt: null,
  shortest: null,
  compare: {},
  layers: { heat: true, contours: false, arrows: false, influence: true, path: true, events: true, rrt: false, shortest: true, legend: true },
  sharedScale: null, // {min, max}: the heat-map scale kept across fields, or null (each field its own)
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
  // Versions: every change that can alter the plan bumps `version`; a result, field or RRT
  // tree is drawn only while its version is the one on screen.
  version: 0,
  resultVersion: -1,
  heatVersion: -1,
  rrtVersion: -1,
  inputAt: 0,
  staleShown: false,
  staleTimer: 0,
  refineTimer: 0,
  cancelled: -1,
  force: null,
  shortestResult: null,
  dropped: 0,
  bins: null,     // step-size bins of the result on screen (legend and path colours)
  profile: null,  // {stride, u, f} along the path, from the worker
  mark: null,     // a lesson's target spot {at, r}
  // Undo/redo: snapshots {scene (JSON text), improvements}; `current` is the state on screen.
  history: { undo: [], redo: [], current: null, key: null, at: 0 },
};
let charts = null;
let lessons = null;
// The job pipeline to the worker: at most one job in flight, the newest waiting (latest wins).
const pipe = { module: null, worker: null, starting: null, busy: null, pending: null, seq: 0, restarts: 0, timer: 0, waiters: [] };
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
let saveTimer = 0;
let frameQueued = false;
// What each repaint showed: the scene version on screen and the versions of the path, field
// and RRT tree drawn with it (null: not drawn). For the automation hook.
const renderLog = [];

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
  state.inputAt = performance.now();
  try {
    fn();
    clearError();
    return true;
  } catch (e) {
    showError(`${what}: ${humanize(errorText(e))}. ${nextStep(what)}`);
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

// The heat map's pixel size: the bounds' size on the canvas in device pixels, at most HEAT_MAX
// (HEAT_DRAG while a drag is moving) along the longer side.
function heatSize() {
  const v = state.view;
  const dragging = state.drag && performance.now() - state.drag.movedAt < REFINE_MS;
  const cap = dragging ? HEAT_DRAG : HEAT_MAX;
  const w = Math.max(1, v.rect.w * v.dpr);
  const h = Math.max(1, v.rect.h * v.dpr);
  const k = Math.min(1, cap / Math.max(w, h));
  return [Math.max(1, Math.round(w * k)), Math.max(1, Math.round(h * k))];
}

const resultOk = () => state.result && state.resultVersion === state.version;

// The target the robot is heading for at path index `idx`: the active sub-goal or the goal.
function targetAt(idx) {
  let target = state.scene.goal;
  let trap = null;
  if (!resultOk()) return { target, trap };
  state.result.events.forEach((e, i) => {
    if (e.step > idx) return;
    if (e.kind === 'trap' && e.escape) { target = e.subgoal; trap = i; }
    if (e.kind === 'release') { target = state.scene.goal; trap = null; }
  });
  return { target, trap };
}

// Everything the page shows for the current state, as one job for the worker.
function buildJob() {
  resizeCanvas();
  const kind = heatKind();
  const idx = state.robot.index;
  const playingTarget = idx > 0 ? targetAt(idx).target : null;
  const [tx, ty] = playingTarget ?? [undefined, undefined];
  const wants = { field: null, arrows: null, compare: [], shortest: false, rrtSeed: null, force: null };
  if (state.layers.heat || state.layers.contours) {
    const [nx, ny] = heatSize();
    const [cx, cy] = gridSize(CONTOUR_CELLS);
    const sc = state.sharedScale;
    wants.field = { nx, ny, kind, tx, ty, contours: state.layers.contours ? CONTOUR_LEVELS : 0, contourNx: cx, contourNy: cy,
      scaleMin: sc ? sc.min : undefined, scaleMax: sc ? sc.max : undefined,
      key: `${nx}x${ny}|${kind}|${tx}|${ty}|${state.layers.contours}|${sc ? `${sc.min},${sc.max}` : ''}` };
  }
  if (state.layers.arrows) {
    const [nx, ny] = gridSize(ARROW_CELLS);
    wants.arrows = { nx, ny, kind, tx, ty };
  }
  if (state.compareOn) wants.compare = GHOSTS.map(([name]) => name);
  wants.shortest = (state.layers.shortest || state.compareOn) && state.scene.obstacles.length <= LIVE_YARDSTICK;
  if ((state.layers.rrt || state.compareOn) && !state.drag) wants.rrtSeed = Number($('rrt-seed').value);
  // The readout's forces at the robot (the start before playback).
  const q = resultOk() && idx > 0 ? pointAt(state.result.path, Math.min(idx, pointCount(state.result.path) - 1)) : state.scene.start;
  const t = playingTarget ?? state.scene.goal;
  wants.force = { x: q[0], y: q[1], kind: fieldKind(), tx: t[0], ty: t[1], index: resultOk() ? idx : 0 };
  pipe.seq += 1;
  return { type: 'job', seq: pipe.seq, version: state.version, sceneText: state.world.scenarioJson(),
    toggles: { ...state.improvements }, wants, inputAt: state.inputAt || performance.now() };
}

function spawnWorker() {
  const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  pipe.worker = w;
  pipe.starting = new Promise((resolve, reject) => {
    w.onmessage = (ev) => {
      const m = ev.data;
      if (m.type === 'ready') { w.onmessage = onWorkerMessage; resolve(); }
      else if (m.type === 'fatal') reject(new Error(m.message));
    };
    w.onerror = (e) => reject(new Error(e.message || 'the planning worker did not start'));
  }).then(() => {
    pipe.starting = null;
    w.onerror = (e) => showError(`The planning worker failed: ${e.message || 'unknown error'}; reload the page.`);
    pump();
    // A restart with nothing to send (Cancel) settles here: tell whoever waits.
    updateBusy();
  });
  w.postMessage({ type: 'init', module: pipe.module });
  return pipe.starting;
}

// Stop the running job at once (terminate the worker) and start a fresh worker.
function restartWorker() {
  if (pipe.worker) pipe.worker.terminate();
  pipe.busy = null;
  pipe.restarts += 1;
  spawnWorker().catch((e) => showError(`The planning worker could not restart: ${errorText(e)}; reload the page (your scene is saved).`));
}

// Ask for everything the screen needs; the newest request replaces a waiting one.
function request() {
  pipe.pending = buildJob();
  pump();
  updateBusy();
}

function pump() {
  clearTimeout(pipe.timer);
  if (!pipe.pending || pipe.starting) return;
  if (pipe.busy) {
    const age = performance.now() - pipe.busy.sentAt;
    // A superseded job that is still running after SUPERSEDE_MS is abandoned rather than
    // waited for: its result would be dropped anyway.
    if (age >= SUPERSEDE_MS && pipe.busy.version !== pipe.pending.version) { restartWorker(); return; }
    pipe.timer = setTimeout(pump, Math.max(5, SUPERSEDE_MS - age + 1));
    return;
  }
  const job = pipe.pending;
  pipe.pending = null;
  pipe.busy = { seq: job.seq, version: job.version, sentAt: performance.now(), inputAt: job.inputAt };
  pipe.worker.postMessage(job);
}

function settledNow() {
  const answered = resultOk() || state.cancelled === state.version || state.errorVersion === state.version;
  return !pipe.busy && !pipe.pending && !pipe.starting && answered;
}

function updateBusy() {
  const busy = !settledNow();
  document.body.dataset.pending = String(busy);
  const slow = pipe.busy && performance.now() - pipe.busy.sentAt >= CANCEL_AFTER_MS;
  $('cancel').hidden = !(busy && (slow || state.staleShown));
  $('replan').hidden = state.cancelled !== state.version;
  if (slow) setTimeout(updateBusy, 100);
  else if (pipe.busy) setTimeout(updateBusy, CANCEL_AFTER_MS);
  if (!busy) {
    const w = pipe.waiters.splice(0);
    for (const f of w) f();
  }
}

function cancelPlanning() {
  pipe.pending = null;
  restartWorker();
  state.cancelled = state.version;
  state.staleShown = true;
  render();
  updateOutcome();
  updateBusy();
}

function onWorkerMessage(ev) {
  const m = ev.data;
  const current = m.version === state.version;
  if (m.type === 'field') {
    if (!current) { m.bitmap.close(); state.dropped += 1; return; }
    if (state.heat && state.heat.close) state.heat.close();
    state.heat = m.bitmap;
    state.heatVersion = m.version;
    state.heatInfo = { nx: m.nx, ny: m.ny, key: m.key, ms: m.ms };
    state.contours = m.contours;
    state.legend = { min: m.min, max: m.max };
    state.timingsField = m.ms;
    if (state.staleShown || resultOk()) render();
  } else if (m.type === 'result') {
    if (!current) { state.dropped += 1; return; }
    state.result = m.result;
    state.resultVersion = m.version;
    state.compare = m.compare;
    state.shortest = m.shortest;
    state.shortestResult = m.shortestResult;
    state.arrows = m.arrows;
    state.profile = m.profile;
    state.bins = stepBins(m.result.steps);
    state.force = m.force;
    state.forceIndex = m.forceIndex;
    state.forceVersion = m.version;
    clearTimeout(state.staleTimer);
    state.staleShown = false;
    state.robot.index = Math.min(state.robot.index, pointCount(m.result.path) - 1);
    const drawMs = render();
    const latency = performance.now() - (pipe.busy && pipe.busy.seq === m.seq ? pipe.busy.inputAt : performance.now());
    state.timings.push({ plan: m.ms.plan, field: state.timingsField ?? 0, draw: drawMs, latency, dragging: !!state.drag,
      load: m.ms.load, worker: m.ms.worker, paint: m.ms.paint, bitmap: m.ms.bitmap });
    if (state.timings.length > 500) state.timings.shift();
    $('plan-time').textContent = `plan ${m.ms.plan.toFixed(1)} ms`;
    $('field-time').textContent = `field ${(state.timingsField ?? 0).toFixed(1)} ms`;
    $('draw-time').textContent = `draw ${drawMs.toFixed(1)} ms · input to picture ${latency.toFixed(1)} ms`;
    updateOutcome();
    updateStory();
    updateMetrics();
    updateReadout();
    scheduleCharts();
    if (lessons) lessons.update();
  } else if (m.type === 'rrt') {
    if (!current) { state.dropped += 1; return; }
    if (m.rrt.error) { state.rrt = null; showError(`RRT: ${humanize(m.rrt.error)}. Try another RRT seed or a larger rrt_max_samples.`); }
    else state.rrt = { result: m.rrt.result, path: m.rrt.result.path, tree: m.rrt.tree };
    state.rrtVersion = m.version;
    render();
    updateMetrics();
  } else if (m.type === 'error') {
    if (current) { state.errorVersion = m.version; showError(`Planning failed: ${humanize(m.message)}. Undo the last edit (Ctrl+Z) or press Replan.`); }
  } else if (m.type === 'done') {
    if (pipe.busy && pipe.busy.seq === m.seq) pipe.busy = null;
    if (state.drag && state.drag.pending) applyDrag(); // the moves that waited for this answer
    pump();
  }
  updateBusy();
}

// After any change of the scene, the toggles or the parameters: the scene on screen is new,
// so nothing computed for the old one may be drawn; ask the worker for the new picture.
function changed({ keepPlayback = false, record = true, undoKey = null } = {}) {
  state.version += 1;
  state.scene = state.world.scenario();
  state.params = state.world.params();
  if (record) recordHistory(undoKey);
  // An edit during playback restarts playback on the new path (the tick waits for it).
  if (!keepPlayback) { state.robot.index = 0; state.robot.acc = 0; }
  clearTimeout(state.staleTimer);
  // Until the result arrives the old picture stays; if it takes longer than STALE_PAINT_MS
  // the scene is repainted without the old path (and "Planning..." is shown).
  state.staleTimer = setTimeout(() => { state.staleShown = true; render(); updateOutcome(); updateBusy(); }, STALE_PAINT_MS);
  request();
  updateSelection();
  syncParamInputs();
  persistSoon();
}

// ---- undo / redo ----------------------------------------------------------------------------

// The scene is kept as an object (exact numbers through serde-wasm-bindgen) and compared by
// its JSON text.
function snapshotForUndo() {
  const scene = state.world.scenario();
  return { scene, text: JSON.stringify(scene), improvements: { ...state.improvements } };
}
const sameSnapshot = (a, b) => a && b && a.text === b.text && JSON.stringify(a.improvements) === JSON.stringify(b.improvements);

// After an edit: the state before it goes on the undo stack (a drag is one step, recorded when
// it ends; repeated moves of one slider within COALESCE_MS are one step too).
function recordHistory(undoKey) {
  const h = state.history;
  if (state.drag) return;
  const now = snapshotForUndo();
  if (!h.current) { h.current = now; return; }
  if (sameSnapshot(now, h.current)) return;
  const t = performance.now();
  const coalesce = undoKey && undoKey === h.key && t - h.at < COALESCE_MS && h.undo.length;
  if (!coalesce) {
    h.undo.push(h.current);
    if (h.undo.length > UNDO_LIMIT) h.undo.shift();
  }
  h.current = now;
  h.redo = [];
  h.key = undoKey;
  h.at = t;
  updateUndoButtons();
}

function restore(snap) {
  state.world.loadScenario(snap.scene);
  setImprovements(snap.improvements);
  state.history.current = snap;
  state.history.key = null;
  if (state.selected && state.selected.kind === 'obstacle' && state.selected.index >= state.world.obstacleCount()) state.selected = null;
  clearError();
  changed({ record: false });
  updateUndoButtons();
}

function undo() {
  const h = state.history;
  if (!h.undo.length) return false;
  h.redo.push(h.current);
  restore(h.undo.pop());
  return true;
}

function redo() {
  const h = state.history;
  if (!h.redo.length) return false;
  h.undo.push(h.current);
  restore(h.redo.pop());
  return true;
}

function updateUndoButtons() {
  $('undo').disabled = !state.history.undo.length;
  $('redo').disabled = !state.history.redo.length;
}

// The same scene, another view of it (playback target, layer, canvas size): new field only.
function repaintField() {
  request();
}

// ---- painting -------------------------------------------------------------------------------

const NARROW = window.matchMedia('(max-width: 900px)');
function resizeCanvas() {
  const c = $('scene');
  const dpr = window.devicePixelRatio || 1;
  if (NARROW.matches && state.scene) {
    // On a phone the map fills the width: the canvas takes the scene's aspect ratio.
    const [x0, y0, x1, y1] = state.scene.bounds;
    const cw = c.getBoundingClientRect().width;
    const want = `${Math.round(Math.min(0.85 * window.innerHeight, 8 + (cw - 8) * (y1 - y0) / (x1 - x0)))}px`;
    if (c.style.height !== want) c.style.height = want;
  } else if (c.style.height) {
    c.style.height = '';
  }
  const rect = c.getBoundingClientRect();
  const w = Math.max(1, Math.round(rect.width * dpr));
  const h = Math.max(1, Math.round(rect.height * dpr));
  if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
  state.view = makeView(c, state.scene.bounds, dpr);
}

function render() {
  const t0 = performance.now();
  resizeCanvas();
  const ok = resultOk();
  const ghosts = [];
  if (ok && state.compareOn) {
    for (const [name, color] of GHOSTS) {
      if (state.compare[name]) ghosts.push({ path: state.compare[name].path, color, label: name });
    }
  }
  if (ok && state.shortest && (state.layers.shortest || state.compareOn)) {
    ghosts.push({ path: state.shortest.path, color: 'rgba(20,20,20,0.85)', dash: [2, 4], width: 2, label: 'shortest possible (yardstick)' });
  }
  const rrtOk = state.rrt && state.rrtVersion === state.version;
  const { trap } = targetAt(state.robot.index);
  const heatOk = state.heat && state.heatVersion === state.version;
  const showRobot = ok && (state.robot.index > 0 || state.robot.playing);
  const forceOk = state.force && state.forceVersion === state.version && state.forceIndex === state.robot.index;
  const vehicle = vehicleView(ok, showRobot);
  const frame = {
    scene: vehicle.scene,
    vehicle,
    params: state.params,
    // Never a path, a tree or a field computed for a scene that is no longer on screen.
    result: ok ? state.result : null,
    improvements: state.improvements,
    heat: heatOk ? state.heat : null,
    contours: heatOk ? state.contours : null,
    arrows: ok ? state.arrows : null,
    rrt: (state.layers.rrt || state.compareOn) && rrtOk ? state.rrt : null,
    ghosts,
    layers: { ...state.layers, rrt: state.layers.rrt || state.compareOn },
    selected: state.selected,
    robot: showRobot ? state.robot : null,
    activeTrap: state.robot.index > 0 ? trap : null,
    bins: ok ? state.bins : null,
    mark: state.mark,
    // The force parts at the robot, drawn to scale as arrows during playback.
    robotForces: showRobot && forceOk ? { ...state.force, kind: fieldKind() } : null,
  };
  draw($('scene').getContext('2d'), state.view, frame);
  state.lastFrame = frame;
  state.lastHeatOk = !!heatOk;
  scheduleKey();
  document.body.dataset.drawnVersion = String(state.version);
  document.body.dataset.pathShown = String(ok);
  // A picture without the path never sits under an outcome line of another scene.
  if (!ok && $('outcome').dataset.outcome !== 'pending' && $('outcome').dataset.outcome !== 'cancelled') updateOutcome();
  renderLog.push({ version: state.version, path: ok ? state.resultVersion : null, heat: heatOk ? state.heatVersion : null,
    rrt: rrtOk ? state.rrtVersion : null });
  if (renderLog.length > 2000) renderLog.shift();
  return performance.now() - t0;
}

function queueFrame() {
  if (frameQueued) return;
  frameQueued = true;
  requestAnimationFrame(() => { frameQueued = false; applyDrag(); });
}

// Ours (the vehicle): where the obstacles are at the robot's moment (moving scenes), the
// vehicle's disc, its sensor range and LiDAR hits, all from the model World (same formulas as
// the planner in the worker).
function vehicleView(ok, showRobot) {
  const p = state.params;
  const idx = ok && showRobot ? Math.min(state.robot.index, pointCount(state.result.path) - 1) : 0;
  const at = idx > 0 ? pointAt(state.result.path, idx) : state.scene.start;
  const times = ok && state.result.times && state.result.times.length ? state.result.times : null;
  const t = times ? times[Math.min(idx, times.length - 1)] : 0;
  const moving = state.scene.obstacles.some((o) => o.velocity && (o.velocity[0] || o.velocity[1]));
  let scene = state.scene;
  if (moving && t > 0) {
    const flat = state.world.obstaclesAt(t);
    scene = { ...state.scene, obstacles: state.scene.obstacles.map((o, i) => ({ ...o, center: [flat[3 * i], flat[3 * i + 1]] })) };
  }
  const range = Number.isFinite(p.sensor_range) ? p.sensor_range : null;
  let rays = null;
  if (p.lidar_beams > 0 && range !== null) {
    try { rays = state.world.lidarScan(at[0], at[1], t, idx); } catch { rays = null; }
  }
  return { scene, moving, t, at, radius: p.robot_radius ?? 0, range, rays, heading: p.min_turn_radius > 0 ? state.scene.start_heading ?? null : null };
}

// The key under the map: every symbol on the canvas, the step-size bins of this run, the
// heat-map scale with ticks (when the heat map is shown) and the compare ghosts.
let RAMP = null;
function keyInfo(frame, heatOk) {
  return { frame, heat: heatOk && state.layers.heat ? { ...state.legend, ramp: RAMP ??= colorRamp(256), shared: !!state.sharedScale } : null };
}
// Work that follows the picture but is off the critical path from an edit to the repainted
// map (the key, the charts): one run on the next frame, at most every 150 ms while a drag moves.
function deferred(fn) {
  let waiting = false;
  return () => {
    if (waiting) return;
    waiting = true;
    const run = () => { waiting = false; fn(); };
    if (state.drag) setTimeout(run, 150); else requestAnimationFrame(run);
  };
}
let keySig = '';
const scheduleKey = deferred(() => drawKeyCanvas(state.lastFrame, state.lastHeatOk));
function drawKeyCanvas(frame, heatOk) {
  const c = $('key');
  c.hidden = !state.layers.legend;
  if (!state.layers.legend) return;
  const info = keyInfo(frame, heatOk);
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, c.getBoundingClientRect().width || $('scene').getBoundingClientRect().width);
  // Nothing new to say: keep the key as drawn.
  const sig = `${w}|${dpr}|${keyLabels(info).join('|')}|${info.heat ? `${info.heat.min},${info.heat.max}` : ''}`;
  if (sig === keySig) return;
  keySig = sig;
  const h = keyHeight(w, info);
  if (c.style.height !== `${h}px`) c.style.height = `${h}px`;
  if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) { c.width = Math.round(w * dpr); c.height = Math.round(h * dpr); }
  const ctx = c.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  c.dataset.items = String(drawKey(ctx, 0, 0, w, info));
}

// ---- text panels ----------------------------------------------------------------------------

const fmt = (v, d = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(d));
const pt = (p) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`;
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
  const el = $('outcome');
  if (!resultOk()) {
    const cancelled = state.cancelled === state.version;
    el.textContent = cancelled
      ? 'Planning cancelled: no path is shown for this scene. Press Replan, or edit the scene, to plan again.'
      : 'Planning… (the path for the scene on screen is being computed; Cancel stops it)';
    el.className = 'outcome pending';
    el.dataset.outcome = cancelled ? 'cancelled' : 'pending';
    el.dataset.strict = '';
    el.dataset.ratio = '';
    return;
  }
  const r = state.result;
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
  // Hundreds of traps in a cloud would be hundreds of lines: the first 40 and a count.
  const LIMIT = 40;
  const events = state.result.events;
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
        : `Back where the edge following began (step ${e.step}): the edge is a closed loop, so the goal cannot be reached.`);
    }
  }
  if (events.length > LIMIT) add(`… and ${events.length - LIMIT} more events (traps and releases) not listed.`);
  const end = pointAt(state.result.path, pointCount(state.result.path) - 1);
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
  const short = { reached: 'reached', max_iterations: 'budget', stalled: 'stalled', collision: 'collision', unreachable: 'unreachable' };
  const outcome = `${short[r.outcome] ?? r.outcome}${flags.length ? ' ⚠' : ''}`;
  tr.title = [OUTCOME_WORDS[r.outcome] ?? r.outcome, ...flags].join('; ');
  const cells = [[label], [outcome, OUTCOME_WORDS[r.outcome]], [ok ? fmt(m.length) : '—', 'length (m)'], [ok ? fmt(m.length_ratio) : '—', 'length ratio to the shortest path'],
    [ok ? fmt(m.smoothness) : '—', 'smoothness: total turning (rad)'], [ok ? fmt(m.min_clearance) : '—', 'minimum safety (m)'], [String(m.steps), 'steps'],
    [fmt(m.time_ms, m.time_ms < 10 ? 2 : 0), 'planning time (ms)']];
  for (const [v, title] of cells) {
    const td = document.createElement('td');
    td.textContent = v;
    if (title) td.title = title;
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
  if (state.shortestResult && (state.compareOn || state.layers.shortest)) {
    body.append(metricRow('shortest', state.shortestResult));
  }
  if (state.rrt && state.rrtVersion === state.version && (state.compareOn || state.layers.rrt)) {
    body.append(metricRow('RRT', state.rrt.result));
  }
}

function updateReadout() {
  const r = state.result;
  const n = pointCount(r.path);
  const idx = Math.min(state.robot.index, n - 1);
  const q = pointAt(r.path, idx);
  const { target } = targetAt(idx);
  const kind = fieldKind();
  // The forces come from the worker for one robot position; until the answer for this one
  // arrives only the position is shown (never the forces at another point).
  const f = state.force && state.forceIndex === idx && state.forceVersion === state.version ? state.force : null;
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
  $('readout').textContent = lines.join('\n');
  if (charts) charts.cursor(idx);
}

// The charts under the canvas: potential and |F| (from the worker), step size and distance to
// the goal, at most CHART_POINTS points each.
const CHART_POINTS = 2000;
const scheduleCharts = deferred(() => updateCharts());
function updateCharts() {
  if (!charts) return;
  if (!resultOk()) { charts.update(null); return; }
  const r = state.result;
  const n = pointCount(r.path);
  const stride = Math.max(1, Math.ceil(n / CHART_POINTS));
  const m = Math.ceil(n / stride);
  const dist = new Float64Array(m);
  const step = new Float64Array(Math.max(1, Math.ceil((n - 1) / stride)));
  const [gx, gy] = state.scene.goal;
  for (let k = 0; k < m; k++) { const i = k * stride; dist[k] = Math.hypot(r.path[2 * i] - gx, r.path[2 * i + 1] - gy); }
  for (let k = 0; k < step.length && k * stride < r.steps.length; k++) step[k] = r.steps[k * stride];
  const p = state.profile;
  const u = p ? p.u : new Float64Array(0);
  const f = p ? p.f : new Float64Array(0);
  const events = r.events.filter((e) => e.kind === 'trap' || e.kind === 'release' || e.kind === 'follow_start' || e.kind === 'follow_end').slice(0, 200);
  charts.update({ n, events, cursor: state.robot.index, u, f, step, dist,
    stride: { u: p ? p.stride : 1, f: p ? p.stride : 1, step: stride, dist: stride } });
}

// Move the robot to path index `i` (chart hover, lessons): repaint, readout, field target.
function seekRobot(i) {
  if (!resultOk()) return;
  const idx = Math.max(0, Math.min(pointCount(state.result.path) - 1, i));
  if (idx === state.robot.index) return;
  state.robot.index = idx;
  state.robot.playing = false;
  $('play').textContent = 'Play';
  render(); updateReadout(); repaintField();
  if (charts) charts.cursor(idx);
}

function updateSelection() {
  const sel = state.selected;
  const input = $('sel-radius');
  if (sel && sel.kind === 'obstacle' && sel.index < state.scene.obstacles.length) {
    const o = state.scene.obstacles[sel.index];
    $('selection').textContent = `obstacle ${sel.index + 1} at ${pt(o.center)}`;
    input.disabled = false;
    if (document.activeElement !== input) input.value = o.radius.toFixed(2);
    const vel = o.velocity ?? [0, 0];
    for (const [id, k] of [['sel-vx', 0], ['sel-vy', 1]]) {
      $(id).disabled = false;
      if (document.activeElement !== $(id)) $(id).value = String(+vel[k].toPrecision(6));
    }
  } else {
    for (const id of ['sel-vx', 'sel-vy']) { $(id).disabled = true; $(id).value = ''; }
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
      let v = Number(value);
      if (p.unlimitedAt !== undefined && (String(value).trim() === '' || v >= p.unlimitedAt)) v = Infinity;
      if (tryEdit(`Parameter ${p.name}`, () => state.world.setParam(p.name, v))) changed({ undoKey: `param:${p.name}` });
      else syncParamInputs();
    };
    if (p.unlimitedAt !== undefined) num.placeholder = 'unlimited';
    range.addEventListener('input', () => apply(range.value));
    num.addEventListener('change', () => apply(num.value));
  }
}

function syncParamInputs() {
  for (const p of PARAMS) {
    const v = state.params[p.name];
    const num = $(`p-${p.name}`);
    const range = $(`p-${p.name}-range`);
    const finite = Number.isFinite(v);
    if (document.activeElement !== num) num.value = finite ? String(+v.toPrecision(6)) : '';
    if (document.activeElement !== range) range.value = String(finite ? v : (p.unlimitedAt ?? p.max));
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
  clearError();
  changed();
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
    showError(`Cannot list the scenarios: ${errorText(e)}. Run \`make serve\` (it copies them next to the page), or use Import JSON.`);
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

// The picture for Save PNG: the map as on screen, the key under it (always, even when the key
// is hidden on the page) and the outcome and metrics as text.
function exportCanvas() {
  const scene = $('scene');
  const dpr = window.devicePixelRatio || 1;
  const w = scene.width / dpr; const h = scene.height / dpr;
  const info = keyInfo(state.lastFrame, !!(state.heat && state.heatVersion === state.version));
  const kh = keyHeight(w, info);
  const lines = [$('outcome').textContent];
  for (const tr of $('metrics').querySelectorAll('tbody tr')) {
    const c = [...tr.children].map((td) => td.textContent);
    lines.push(`${c[0]}: ${c[1]}, length ${c[2]} m, ratio ${c[3]}, smoothness ${c[4]} rad, min. safety ${c[5]} m, ${c[6]} steps, ${c[7]} ms`);
  }
  const th = 16 * lines.length + 10;
  const out = document.createElement('canvas');
  out.width = Math.round(w * dpr); out.height = Math.round((h + kh + th) * dpr);
  const ctx = out.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = '#ffffff'; ctx.fillRect(0, 0, w, h + kh + th);
  ctx.drawImage(scene, 0, 0, w, h);
  const items = drawKey(ctx, 0, h, w, info);
  ctx.fillStyle = '#1d232b'; ctx.font = '12px system-ui, sans-serif'; ctx.textBaseline = 'top';
  lines.forEach((l, i) => ctx.fillText(l, 6, h + kh + 4 + 16 * i, w - 12));
  state.lastExport = { width: out.width, height: out.height, dpr, sceneHeight: h, keyTop: h, keyHeight: kh, keyItems: items, lines };
  return out;
}

// ---- pointer and keyboard editing -----------------------------------------------------------

function eventWorld(ev) {
  const rect = $('scene').getBoundingClientRect();
  return state.view.toWorld(ev.clientX - rect.left, ev.clientY - rect.top);
}

function hitTest([x, y], pointerType = 'mouse') {
  // 9 CSS px around a target for a mouse, 14 for a finger (at least a 28 px wide target).
  const tol = (pointerType === 'mouse' || pointerType === 'pen' ? 9 : 14) / state.view.scale;
  const near = (p, r) => Math.hypot(p[0] - x, p[1] - y) <= r + tol;
  if (near(state.scene.start, 0)) return { kind: 'start' };
  if (near(state.scene.goal, 0)) return { kind: 'goal' };
  // Obstacles where they are drawn (a moving scene shows them at the robot's moment).
  const drawn = state.lastFrame ? state.lastFrame.scene.obstacles : state.scene.obstacles;
  for (let i = drawn.length - 1; i >= 0; i--) {
    const o = drawn[i];
    if (near(o.center, o.radius)) return { kind: 'obstacle', index: i };
  }
  return null;
}

function moveSelected(kind, index, p) {
  if (kind === 'start') return tryEdit('Start', () => state.world.setStart(p[0], p[1]));
  if (kind === 'goal') return tryEdit('Goal', () => state.world.setGoal(p[0], p[1]));
  return tryEdit(`Obstacle ${index + 1}`, () => state.world.moveObstacle(index, p[0], p[1]));
}

function applyDrag() {
  const d = state.drag;
  if (!d || !d.pending) return;
  const p = d.pending;
  d.pending = null;
  state.inputAt = d.pendingAt;
  d.movedAt = performance.now();
  // Paused in a moving scene: stay at the robot's moment, so the dragged obstacle stays put.
  const keep = !!(state.lastFrame && state.lastFrame.vehicle.moving && !state.robot.playing && state.robot.index > 0);
  if (moveSelected(d.kind, d.index, [p[0] - d.offset[0], p[1] - d.offset[1]])) changed({ keepPlayback: keep });
  // Refine the coarse drag-time field once the pointer rests.
  clearTimeout(state.refineTimer);
  state.refineTimer = setTimeout(() => { if (state.drag) repaintField(); }, REFINE_MS + 2);
}

function addObstacleAt(p) {
  let index = -1;
  if (tryEdit('Add obstacle', () => { index = state.world.addObstacle(p[0], p[1], 0.5); })) {
    state.selected = { kind: 'obstacle', index };
    changed();
  }
}

function deleteObstacle(index) {
  if (tryEdit('Delete obstacle', () => state.world.removeObstacle(index))) {
    state.selected = null;
    changed();
  }
}

function setupPointer() {
  const c = $('scene');
  // Touch: a finger on empty map scrolls the page (touch-action: pan-x pan-y); on a start, goal
  // or obstacle it drags it (the touchstart is claimed so the page does not scroll). Two
  // fingers resize the selected obstacle (pinch).
  const touches = new Map();
  let pinch = null;
  c.addEventListener('touchstart', (ev) => {
    const t = ev.touches[0];
    const claim = ev.touches.length > 1 ? !!(state.selected && state.selected.kind === 'obstacle') : !!hitTest(eventWorld(t), 'touch');
    if (claim && ev.cancelable) ev.preventDefault();
  }, { passive: false });
  c.addEventListener('pointerdown', (ev) => {
    if (ev.pointerType === 'touch') {
      touches.set(ev.pointerId, [ev.clientX, ev.clientY]);
      const sel = state.selected;
      if (touches.size === 2 && sel && sel.kind === 'obstacle') {
        const [a, b] = [...touches.values()];
        state.drag = null;
        pinch = { d0: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])), r0: state.scene.obstacles[sel.index].radius, index: sel.index };
        c.setPointerCapture(ev.pointerId);
        return;
      }
    }
    if (ev.button !== 0) return;
    c.focus({ preventScroll: true });
    const p = eventWorld(ev);
    const hit = hitTest(p, ev.pointerType);
    if (state.tool === 'add' && !hit) { addObstacleAt(p); return; }
    if (state.tool === 'delete') { if (hit && hit.kind === 'obstacle') deleteObstacle(hit.index); return; }
    state.selected = hit;
    if (hit) {
      const drawnAt = hit.kind === 'obstacle' && state.lastFrame ? state.lastFrame.scene.obstacles[hit.index].center : null;
      const at = hit.kind === 'obstacle' ? (drawnAt ?? state.scene.obstacles[hit.index].center) : state.scene[hit.kind];
      // A moving obstacle is dragged where it is drawn; the scene keeps its position at t = 0.
      const base = hit.kind === 'obstacle' ? state.scene.obstacles[hit.index].center : at;
      state.drag = { ...hit, offset: [p[0] - at[0] + (at[0] - base[0]), p[1] - at[1] + (at[1] - base[1])], pending: null, movedAt: 0 };
      c.setPointerCapture(ev.pointerId);
      ev.preventDefault();
    }
    updateSelection();
    render();
  });
  c.addEventListener('pointermove', (ev) => {
    if (touches.has(ev.pointerId)) touches.set(ev.pointerId, [ev.clientX, ev.clientY]);
    if (pinch && touches.size >= 2) {
      const [a, b] = [...touches.values()];
      const r = Math.max(0.05, pinch.r0 * Math.hypot(a[0] - b[0], a[1] - b[1]) / pinch.d0);
      if (tryEdit(`Obstacle ${pinch.index + 1} radius`, () => state.world.resizeObstacle(pinch.index, Math.round(r * 100) / 100))) {
        pinch.moved = true;
        changed({ undoKey: `pinch:${pinch.index}` });
      }
      return;
    }
    if (!state.drag) {
      c.style.cursor = hitTest(eventWorld(ev)) ? 'grab' : 'crosshair';
      return;
    }
    // The first move since the last applied one stamps the input time; while the worker is
    // busy the moves coalesce (latest wins) and are applied when it answers.
    if (!state.drag.pending) state.drag.pendingAt = performance.now();
    state.drag.pending = eventWorld(ev);
    if (!pipe.busy && !pipe.starting) applyDrag(); else queueFrame();
  });
  const end = (ev) => {
    touches.delete(ev.pointerId);
    if (pinch) { if (touches.size < 2) pinch = null; return; }
    if (!state.drag) return;
    if (state.drag.pending) applyDrag();
    state.drag = null;
    clearTimeout(state.refineTimer);
    if (c.hasPointerCapture(ev.pointerId)) c.releasePointerCapture(ev.pointerId);
    state.inputAt = performance.now();
    const keep = !!(state.lastFrame && state.lastFrame.vehicle.moving && !state.robot.playing && state.robot.index > 0);
    changed({ keepPlayback: keep }); // full-resolution field and the RRT that waits for the drag to end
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
    if (tryEdit(`Obstacle ${hit.index + 1} radius`, () => state.world.resizeObstacle(hit.index, r))) changed();
  }, { passive: false });
  c.addEventListener('keydown', (ev) => {
    const n = state.scene.obstacles.length;
    const sel = state.selected;
    if (ev.key === 'Escape') {
      state.selected = null;
      updateSelection(); render(); ev.preventDefault();
      return;
    }
    if ((ev.key === 's' || ev.key === 'g') && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
      state.selected = { kind: ev.key === 's' ? 'start' : 'goal' };
      updateSelection(); render(); ev.preventDefault();
      return;
    }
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
      if (moveSelected(sel.kind, sel.index, [at[0] + moves[ev.key][0], at[1] + moves[ev.key][1]])) changed();
      ev.preventDefault();
    } else if (sel.kind === 'obstacle' && (ev.key === '+' || ev.key === '=' || ev.key === '-')) {
      const o = state.scene.obstacles[sel.index];
      const r = Math.max(0, o.radius + (ev.key === '-' ? -0.1 : 0.1));
      if (tryEdit(`Obstacle ${sel.index + 1} radius`, () => state.world.resizeObstacle(sel.index, r))) changed();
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
  // An edit during playback: wait for the new path, then play it from its start.
  if (!resultOk()) { requestAnimationFrame(tick); return; }
  const lastIndex = pointCount(state.result.path) - 1;
  state.robot.index = Math.min(lastIndex, state.robot.index + advance);
  if (advance > 0) { render(); updateReadout(); repaintField(); }
  if (state.robot.index >= lastIndex) { state.robot.playing = false; $('play').textContent = 'Play'; return; }
  requestAnimationFrame(tick);
}

function setupPlayback() {
  $('play').addEventListener('click', () => {
    state.robot.playing = !state.robot.playing;
    $('play').textContent = state.robot.playing ? 'Pause' : 'Play';
    if (state.robot.playing && !resultOk()) { state.robot.playing = false; $('play').textContent = 'Play'; return; }
    if (state.robot.playing) {
      if (state.robot.index >= pointCount(state.result.path) - 1) state.robot.index = 0;
      state.robot.last = performance.now();
      requestAnimationFrame(tick);
    }
  });
  $('step').addEventListener('click', () => {
    state.robot.playing = false;
    $('play').textContent = 'Play';
    if (!resultOk()) return;
    state.robot.index = Math.min(pointCount(state.result.path) - 1, state.robot.index + 1);
    render(); updateReadout(); repaintField();
  });
  $('reset').addEventListener('click', () => {
    state.robot = { index: 0, playing: false, last: 0 };
    $('play').textContent = 'Play';
    render(); if (resultOk()) updateReadout(); repaintField();
  });
  $('speed').addEventListener('input', () => { $('speed-value').textContent = $('speed').value; });
}

// ---- controls -------------------------------------------------------------------------------

function setupControls() {
  for (const t of TOGGLES) {
    const box = $(`t-${t.name}`);
    box.addEventListener('change', () => {
      setImprovements({ ...state.improvements, [t.name]: box.checked });
      changed();
    });
  }
  for (const name of ['traditional', 'improved', 'robust', 'guided']) {
    $(`preset-${name}`).addEventListener('click', () => { setImprovements(PRESETS[name]); changed(); });
  }

  for (const [id, key] of [['l-heat', 'heat'], ['l-contours', 'contours'], ['l-arrows', 'arrows'], ['l-influence', 'influence'],
    ['l-path', 'path'], ['l-events', 'events'], ['l-rrt', 'rrt'], ['l-shortest', 'shortest'], ['l-legend', 'legend']]) {
    $(id).checked = state.layers[key];
    $(id).addEventListener('change', () => { state.layers[key] = $(id).checked; changed(); });
  }
  // One colour scale for every field: the scale on screen now is kept until unticked.
  $('heat-shared').checked = !!state.sharedScale;
  $('heat-shared').addEventListener('change', () => {
    state.sharedScale = $('heat-shared').checked && state.legend ? { min: state.legend.min, max: state.legend.max } : null;
    repaintField();
    persistSoon();
  });
  $('undo').addEventListener('click', () => undo());
  $('redo').addEventListener('click', () => redo());
  document.addEventListener('keydown', (ev) => {
    const t = ev.target;
    const typing = t && (t.tagName === 'TEXTAREA' || (t.tagName === 'INPUT' && !['checkbox', 'range', 'radio', 'button', 'file'].includes(t.type)));
    if (typing || !(ev.ctrlKey || ev.metaKey)) return;
    const k = ev.key.toLowerCase();
    if (k === 'z' && !ev.shiftKey) { if (undo()) ev.preventDefault(); } else if ((k === 'z' && ev.shiftKey) || k === 'y') { if (redo()) ev.preventDefault(); }
  });
  $('heat-field').value = state.heatField;
  $('heat-field').addEventListener('change', () => { state.heatField = $('heat-field').value; changed(); });
  $('compare').checked = state.compareOn;
  $('compare').addEventListener('change', () => { state.compareOn = $('compare').checked; changed(); });
  $('rrt-seed').addEventListener('change', () => changed());

  $('scenario').addEventListener('change', () => {
    loadNamed($('scenario').value).catch((e) => showError(`Scenario: ${humanize(errorText(e))}. Pick another scenario or reload the page.`));
  });
  $('seed').addEventListener('change', () => {
    if ($('scenario').value === 'random') loadNamed('random').catch((e) => showError(`Random field: ${humanize(errorText(e))}. Try another seed.`));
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
    if (tryEdit(`Obstacle ${sel.index + 1} radius`, () => state.world.resizeObstacle(sel.index, Number($('sel-radius').value)))) changed();
    else updateSelection();
  });

  for (const id of ['sel-vx', 'sel-vy']) {
    $(id).addEventListener('change', () => {
      const sel = state.selected;
      if (!sel || sel.kind !== 'obstacle') return;
      const vx = Number($('sel-vx').value || 0); const vy = Number($('sel-vy').value || 0);
      if (tryEdit(`Obstacle ${sel.index + 1} velocity`, () => state.world.setVelocity(sel.index, vx, vy))) changed();
      else updateSelection();
    });
  }
  $('reset-params').addEventListener('click', () => {
    if (tryEdit('Reset parameters', () => state.world.setParams(World.defaultParams()))) changed();
  });

  $('export').addEventListener('click', () => {
    download('scene.json', new Blob([state.world.scenarioJson()], { type: 'application/json' }));
  });
  // The visible Import button is a focusable label: Enter or Space opens the file dialog.
  $('import-button').addEventListener('keydown', (ev) => {
    if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); $('import').click(); }
  });
  $('import').addEventListener('change', async () => {
    const file = $('import').files[0];
    if (!file) return;
    const text = await file.text();
    $('import').value = '';
    try {
      JSON.parse(text);
    } catch (e) {
      showError(`Import of ${file.name} failed: the file is not JSON (${errorText(e)}); the scene is unchanged. Pick a scenario file (Export JSON shows the format).`);
      return;
    }
    try {
      loadScene(text);
    } catch (e) {
      showError(`Import of ${file.name} failed: ${humanize(errorText(e))}; the scene is unchanged. Fix that in the file (README, "The scenario format") and import it again.`);
    }
  });
  $('share').addEventListener('click', async () => {
    const url = shareUrl();
    // The link is copied, not kept in the address bar: a reload shows the latest edits (from
    // local storage), never the scene as it was when the link was made.
    const box = $('share-url');
    box.hidden = false;
    box.value = url;
    box.select();
    try { await navigator.clipboard.writeText(url); } catch { /* clipboard may be unavailable */ }
  });
  $('save-png').addEventListener('click', () => {
    exportCanvas().toBlob((blob) => blob && download('apf-scene.png', blob), 'image/png');
  });
  $('save-csv').addEventListener('click', () => {
    if (!resultOk()) { showError('Save path CSV: the path for this scene is still being planned; try again in a moment.'); return; }
    const r = state.result;
    const rows = ['step,x,y,step_size'];
    for (let i = 0; i < pointCount(r.path); i++) rows.push(`${i},${r.path[2 * i]},${r.path[2 * i + 1]},${i < r.steps.length ? r.steps[i] : ''}`);
    download('apf-path.csv', new Blob([rows.join('\n') + '\n'], { type: 'text/csv' }));
  });
  window.addEventListener('resize', () => { render(); repaintField(); });
  $('cancel').addEventListener('click', cancelPlanning);
  $('replan').addEventListener('click', () => { state.inputAt = performance.now(); changed({ keepPlayback: true }); });
}

// ---- automation hook ------------------------------------------------------------------------

// The packed result (flat Float64Array path) in the CLI's JSON shape: path as [x, y] pairs.
function unpack(r) {
  if (!r) return null;
  const path = [];
  for (let i = 0; i < pointCount(r.path); i++) path.push(pointAt(r.path, i));
  const out = { ...r, path, steps: Array.from(r.steps) };
  // As in the CLI's JSON: `times` only for a scene whose obstacles move.
  if (r.times && r.times.length) out.times = Array.from(r.times); else delete out.times;
  return out;
}

// Resolves once the worker has answered every request and the picture shows the current scene.
function settled() {
  if (settledNow()) return Promise.resolve();
  return new Promise((resolve) => pipe.waiters.push(resolve));
}

function installHook() {
  // Installed once the first scene is planned and painted. Calls that change the scene return
  // a Promise that resolves when its new plan is on screen.
  window.playground = {
    // The current scene (scenario format), toggles, parameters and plan (CLI JSON shape);
    // `result` is null while the plan for the scene on screen is pending (see `settled`).
    getState: () => ({
      scene: state.world.scenario(),
      improvements: { ...state.improvements },
      params: state.world.params(),
      result: resultOk() ? unpack(state.result) : null,
      pending: !settledNow(),
    }),
    // Load a scenario object; throws (and shows the message) when it is invalid; the Promise
    // resolves to true once the new plan is on screen.
    loadScenario: (obj) => {
      try {
        loadScene(obj);
        state.scenarioKey = 'custom';
      } catch (e) {
        showError(`Scenario: ${humanize(errorText(e))}. The scene is unchanged.`);
        throw e;
      }
      return settled().then(() => true);
    },
    // Client (CSS pixel) coordinates of a world point, for tests that drag like a user.
    worldToClient: ([x, y]) => {
      const rect = $('scene').getBoundingClientRect();
      const [px, py] = state.view.toPx([x, y]);
      return [rect.left + px, rect.top + py];
    },
    setImprovements: (imp) => { setImprovements({ ...state.improvements, ...imp }); changed(); return settled(); },
    // Switch every toggle to a registry preset: 'traditional', 'improved', 'robust', 'guided'.
    setPlanner: (name) => {
      if (!PRESETS[name]) throw new Error(`unknown planner preset "${name}"; use ${Object.keys(PRESETS).join(', ')}`);
      setImprovements(PRESETS[name]);
      changed();
      return settled();
    },
    // Set one parameter by name (validated like the number box); resolves once replanned.
    setParam: (name, value) => {
      if (!tryEdit(`Parameter ${name}`, () => state.world.setParam(name, Number(value)))) {
        throw new Error($('message').textContent);
      }
      changed();
      return settled();
    },
    // The exact shortest length of the scene on screen (null: unreachable or too large).
    yardstick: () => settled().then(() => (resultOk() ? state.result.metrics.shortest_length ?? null : null)),
    // Resolves when no job is pending and the current scene's plan is drawn.
    settled,
    // The last repaints: {version, path, heat, rrt}, each the version of what was drawn.
    renders: () => renderLog.slice(),
    // Stop a long plan now (as the Cancel button does).
    cancel: () => cancelPlanning(),
    // Per result: {plan, field, draw, latency (input to repainted picture), dragging} in ms.
    timings: () => state.timings.slice(),
    // The worker pipeline: restarts (superseded or cancelled jobs) and dropped stale messages.
    pipeline: () => ({ restarts: pipe.restarts, dropped: state.dropped, version: state.version,
      resultVersion: state.resultVersion, heatVersion: state.heatVersion, heat: state.heatInfo ?? null }),
    // Undo / redo one edit (as Ctrl+Z / Ctrl+Shift+Z do); resolve once replanned, to false
    // when there was nothing to undo / redo.
    undo: () => (undo() ? settled().then(() => true) : Promise.resolve(false)),
    redo: () => (redo() ? settled().then(() => true) : Promise.resolve(false)),
    history: () => ({ undo: state.history.undo.length, redo: state.history.redo.length }),
    // Playback: the robot's path index and whether it is playing.
    playback: () => ({ index: state.robot.index, playing: state.robot.playing }),
    // The lesson on screen ({name, index, done}) or null, and the lessons with their steps.
    lesson: () => (lessons ? lessons.active() : null),
    lessons: () => (lessons ? lessons.list() : []),
    // Ours (the vehicle): the obstacles as drawn now ({center, radius, velocity?}; a moving
    // scene shows them at the robot's moment) and that moment's time in seconds.
    drawnObstacles: () => (state.lastFrame ? { t: state.lastFrame.vehicle.t, obstacles: state.lastFrame.scene.obstacles } : null),
    // The key's entries in words, as drawn under the map (and into Save PNG).
    key: () => (state.lastFrame ? keyLabels(keyInfo(state.lastFrame, !!(state.heat && state.heatVersion === state.version))) : []),
    // Client x of path index i on the charts (for tests that hover like a user).
    chartX: (i) => (charts ? charts.clientX(i) : null),
    // The layout of the last Save PNG picture: {width, height, dpr, sceneHeight, keyTop,
    // keyHeight, keyItems, lines} (CSS px but width/height, which are device px).
    lastExport: () => state.lastExport ?? null,
    // The heat map as painted (RGBA of the worker's bitmap) at the given cells [[i, j], ...],
    // with its size and colour scale, for checking it against the native sampler.
    heatPixels: (cells) => {
      if (!(state.heat && state.heatVersion === state.version)) return null;
      const { width, height } = state.heat;
      const c = new OffscreenCanvas(width, height);
      const g = c.getContext('2d');
      g.drawImage(state.heat, 0, 0);
      const d = g.getImageData(0, 0, width, height).data;
      return { nx: width, ny: height, min: state.legend.min, max: state.legend.max,
        kind: heatKind(), pixels: cells.map(([i, j]) => Array.from(d.subarray(4 * (j * width + i), 4 * (j * width + i) + 4))) };
    },
  };
}

// ---- start ----------------------------------------------------------------------------------

async function main() {
  try {
    // Compile once; the main thread's model and every worker instantiate the same module.
    const url = new URL('../pkg/apf_bg.wasm', import.meta.url);
    try {
      pipe.module = await WebAssembly.compileStreaming(fetch(url));
    } catch {
      pipe.module = await WebAssembly.compile(await (await fetch(url)).arrayBuffer());
    }
    await init({ module_or_path: pipe.module });
    await spawnWorker();
  } catch (e) {
    showError(`The WebAssembly module failed to load: ${errorText(e)}. Build it with \`make serve\` and reload.`);
    $('outcome').textContent = 'Outcome: unavailable (wasm did not load)';
    return;
  }
  TOGGLES = toggleInfo();
  for (const p of planners()) if (p.toggles) PRESETS[p.name] = fullToggles(p.preset);
  state.improvements = fullToggles(state.improvements);
  buildOurToggles();
  buildParams();
  await buildScenarioSelect();

  let saved = null;
  try { saved = JSON.parse(localStorage.getItem(STORAGE_KEY) || 'null'); } catch { saved = null; }
  let shared = null;
  let linkProblem = null;
  if (location.hash.startsWith('#state=')) {
    try {
      shared = JSON.parse(b64urlDecode(location.hash.slice(7)));
      if (!shared || typeof shared !== 'object' || !shared.scene) throw new Error('it holds no scene');
    } catch (e) {
      shared = null;
      linkProblem = `The share link could not be read (${humanize(errorText(e))}: it may be cut short or edited); showing your last scene instead. Ask for the link again, or use Import JSON.`;
    }
  }
  if (saved) applySettings(saved);
  if (shared) applySettings({ improvements: shared.improvements });
  setImprovements(state.improvements);
  setupControls();
  setupPointer();
  setupPlayback();
  setupRobustness({ module: () => pipe.module, showError });

  const attempts = [];
  if (shared && shared.scene) {
    attempts.push(['share link', () => {
      try {
        loadScene(shared.scene);
      } catch (e) {
        linkProblem = `The share link's scene is not valid (${humanize(errorText(e))}); showing your last scene instead.`;
        throw e;
      }
      state.scenarioKey = 'custom';
    }]);
  }
  if (saved && saved.scene) attempts.push(['saved scene', () => loadScene(saved.scene)]);
  attempts.push(['default scenario', () => loadNamed(state.scenarioKey in state.scenarioNames ? state.scenarioKey : 's3_u_trap.json')]);
  attempts.push(['first scenario', () => loadNamed(Object.keys(state.scenarioNames)[0] ?? 'random')]);
  for (const [what, fn] of attempts) {
    try {
      await fn();
      break;
    } catch (e) {
      showError(`The ${what} could not be loaded: ${humanize(errorText(e))}; the next one is tried. Pick a scenario to start afresh.`);
    }
  }
  if (state.scenarioKey in state.scenarioNames || state.scenarioKey === 'random') $('scenario').value = state.scenarioKey;
  // The link has done its job: the scene now lives in local storage, so a reload shows the
  // latest edits, not the shared scene again. A broken link says why (after loading, which
  // clears messages) and the address bar is cleaned too.
  if (location.hash.startsWith('#state=')) history.replaceState(null, '', location.pathname + location.search);
  persistSoon();
  if (linkProblem) showError(linkProblem);
  await settled();
  charts = makeCharts($('charts'), { onHover: seekRobot });
  updateCharts();
  lessons = setupLessons({
    loadNamed: (key) => loadNamed(key),
    setPreset: (name) => { setImprovements(PRESETS[name]); changed(); },
    setToggles: (t) => { setImprovements({ ...state.improvements, ...t }); changed(); },
    setParams: (ps) => { for (const [k, v] of Object.entries(ps)) state.world.setParam(k, v); changed(); },
    moveTo: (target, index, [x, y]) => {
      if (target === 'start') state.world.setStart(x, y);
      else if (target === 'goal') state.world.setGoal(x, y);
      else state.world.moveObstacle(index, x, y);
      changed();
    },
    state: () => ({ scene: state.scene, improvements: state.improvements, params: state.params, result: resultOk() ? state.result : null }),
    settled,
    presets: () => PRESETS,
    setMark: (mark) => { state.mark = mark; render(); },
    showError,
  });
  await lessons.start();
  await settled();
  installHook();
  document.body.dataset.ready = 'true';
}

main();
