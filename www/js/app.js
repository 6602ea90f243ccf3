// The playground's main thread: wires the modules of the page together. Each module owns one
// concern (its header says what it owns); the folders say what kind:
//
//   state/    model.js the scene model (the validating wasm World) and the view settings,
//             results.js what the worker computed by scene version, history.js undo / redo,
//             persist.js local storage and share links, sync.js the edit log the workers
//             replay, playback.js the robot along the path, events.js the bus ('plan-shown',
//             'robot-moved'), params.js and scenarios.js what the module declares
//   canvas/   render.js painting the map (layers.js one function per layer, view.js the view,
//             key.js the key, draw.js the shape tools, palette.js the planners' colours,
//             shapes.js, segments.js, record.js the video)
//   ui/       input.js pointer, touch, keys; controls.js toggles, parameters, buttons;
//             panels.js outcome, story, metrics, readout; charts.js; robustness.js the
//             sweep panel; hook.js window.playground; frame.js the embed mode and its
//             postMessage API; offline.js the offline copy
//   lessons/  lessons.js the lesson box (lesson-engine.js what it says, lesson-check.js its
//             checks, lesson-predict.js the answers, lesson-host.js the page it drives,
//             handout.js the printed handout)
//   workers/  pipeline.js the worker client (two workers, latest wins, cancel by restart),
//             worker.js the planning worker and its protocol
//   (here)    app.js, dom.js, i18n.js, util.js, flat.js (reading a flat plan result)
//
// Planning, field sampling and painting the heat map happen in Rust inside the worker
// (workers/worker.js), so no plan, however long, freezes the page; this thread only takes input and
// paints. `changed()` below is the one path every edit takes.
import init, { World, validateScenario, randomScenario, planners, toggleInfo, paramInfo, sweepScene } from '../pkg/apf.js';
import { $, showError, clearError, errorText, fmt } from './dom.js';
import { model, ui, registry, GHOSTS, liveYardstick, restYardstick, REST_YARDSTICK, fieldKind, heatKind, gridSize, fullToggles, sceneMoves, kindOf, plannerName, select } from './state/model.js';
import { results, resultOk, heatOk, targetAt, accept, recordTiming, seenWanted } from './state/results.js';
import * as pipeline from './workers/pipeline.js';
import { track } from './state/sync.js';
import { recordHistory, undo as undoStep, redo as redoStep } from './state/history.js';
import { persistSoon, loadSaved, readShareLink, clearShareLink, applySettings } from './state/persist.js';
import { setupRecording } from './canvas/record.js';
import { paint, resizeCanvas, deferred, setupRender, canvasState } from './canvas/render.js';
import { updateOutcome, updateStory, updateMetrics, updateReadout, updateCharts, updateSelection, setCharts } from './ui/panels.js';
import { setupInput, attachInput, applyDrag, dragState, dragMoving, setZoom } from './ui/input.js';
import { draft } from './canvas/draw.js';
import { robot, resetRobot, seek, setupPlayback, syncScrub } from './state/playback.js';
import { setImprovements, buildOurToggles, buildParams, syncParamInputs, setupControls } from './ui/controls.js';
import { installHook } from './ui/hook.js';
import { setupOffline } from './ui/offline.js';
import { embed, applyEmbedLayout, setupFrameApi } from './ui/frame.js';
import { setupRobustness } from './ui/robustness.js';
import { humanize } from './util.js';
import { tl, en, tlName, setupI18n } from './i18n.js';
import { makeCharts } from './ui/charts.js';
import { setupLessons } from './lessons/lessons.js';
import { emit } from './state/events.js';
import { lessonHost } from './lessons/lesson-host.js';
import { pointAt, pointCount } from './canvas/view.js';
import { sceneReplaced } from './canvas/layers.js';
import { PARAMS, useParamInfo } from './state/params.js';
import { markCustom, buildScenarioSelect } from './state/scenarios.js';

const HEAT_MAX = 512;      // heat-map pixels along the longer side (device pixels, at most)
const HEAT_DRAG = 256;     // while a drag is moving; refined once the pointer rests
const ARROW_CELLS = 22;    // force arrows along the longer side
const SPLIT_HEAT = 256;    // ours: each split map's heat map along the longer side
const CONTOUR_CELLS = 160; // contours are lines: they need far fewer cells than the picture
const CONTOUR_LEVELS = 12;
const STALE_PAINT_MS = 80; // no result this long after an edit: paint the scene without the old path
const CANCEL_AFTER_MS = 150; // show the Cancel button once a plan has run this long

let lessons = null;
let staleTimer = 0;

// ---- the job for the worker ------------------------------------------------------------------

// The heat map's pixel size: the bounds' size on the canvas in device pixels, at most HEAT_MAX
// (HEAT_DRAG while a drag is moving) along the longer side.
function heatSize() {
  const v = canvasState.view;
  const cap = dragMoving() ? HEAT_DRAG : HEAT_MAX;
  const w = Math.max(1, v.rect.w * v.dpr);
  const h = Math.max(1, v.rect.h * v.dpr);
  const k = Math.min(1, cap / Math.max(w, h));
  return [Math.max(1, Math.round(w * k)), Math.max(1, Math.round(h * k))];
}

// Everything the page shows for the current state, as one job for the worker.
function buildJob() {
  resizeCanvas();
  const kind = heatKind();
  const idx = robot.index;
  const playingTarget = idx > 0 ? targetAt(idx).target : null;
  const [tx, ty] = playingTarget ?? [undefined, undefined];
  // While a drag moves (and the robot is at the start) a long path comes decimated: the full
  // one follows when the pointer rests (worker.js).
  const wants = { field: null, arrows: null, compare: [], shortest: false, rrtSeed: null, force: null, full: !dragMoving() || idx > 0 };
  if (ui.layers.heat || ui.layers.contours) {
    const [nx, ny] = heatSize();
    const [cx, cy] = gridSize(CONTOUR_CELLS);
    const sc = ui.sharedScale;
    // Ours: in a moving scene the field follows the discs to the robot's moment.
    const times = resultOk() && sceneMoves() ? results.result.times : null;
    const ft = times && times.length && idx > 0 ? times[Math.min(idx, times.length - 1)] : 0;
    wants.field = { nx, ny, kind, tx, ty, t: ft, contours: ui.layers.contours ? CONTOUR_LEVELS : 0, contourNx: cx, contourNy: cy,
      scaleMin: sc ? sc.min : undefined, scaleMax: sc ? sc.max : undefined,
      key: `${nx}x${ny}|${kind}|${tx}|${ty}|${ft}|${ui.layers.contours}|${sc ? `${sc.min},${sc.max}` : ''}` };
  }
  if (ui.layers.arrows) {
    const [nx, ny] = gridSize(ARROW_CELLS);
    wants.arrows = { nx, ny, kind, tx, ty };
  }
  // Ours: the split view's heat maps, the field each of its planners plans on.
  if (ui.split && ui.layers.heat) {
    const kinds = [...new Set(GHOSTS.map(([name]) => kindOf(registry.presets[name])))];
    const [nx, ny] = gridSize(dragMoving() ? 96 : SPLIT_HEAT);
    const times = resultOk() && sceneMoves() ? results.result.times : null;
    const ft = times && times.length && idx > 0 ? times[Math.min(idx, times.length - 1)] : 0;
    wants.splitFields = { kinds, nx, ny, t: ft, key: `${nx}x${ny}|${kinds.join(',')}|${ft}` };
  }
  if (ui.compareOn || ui.split) wants.compare = GHOSTS.map(([name]) => name);
  wants.compareFull = ui.split; // the split view plays every planner's path step by step
  // Ours: beyond the live size, the yardstick once the pointer rests.
  wants.restYardstick = !dragState() && restYardstick(model.scene) ? REST_YARDSTICK : 0;
  wants.shortest = (ui.layers.shortest || ui.compareOn) && (liveYardstick(model.scene) || wants.restYardstick > 0);
  if ((ui.layers.rrt || ui.compareOn) && !dragState()) wants.rrtSeed = Number($('rrt-seed').value);
  // Ours: the grid the robot's laser built (layer *What the robot saw*), once per plan and not
  // while a drag moves; the worker replays it (seconds for a long run).
  wants.seen = ui.layers.seen && seenWanted() && !dragState() && results.seenVersion !== model.version;
  // The readout's forces at the robot (the start before playback).
  const q = resultOk() && idx > 0 ? pointAt(results.result.path, Math.min(idx, pointCount(results.result.path) - 1)) : model.scene.start;
  const t = playingTarget ?? model.scene.goal;
  wants.force = { x: q[0], y: q[1], kind: fieldKind(), tx: t[0], ty: t[1], index: resultOk() ? idx : 0 };
  return { type: 'job', seq: pipeline.nextSeq(), version: model.version,
    toggles: { ...model.improvements }, wants, inputAt: model.inputAt || performance.now() };
}

// Ask for everything the screen needs; the newest request replaces a waiting one.
function request() {
  const job = buildJob();
  picture = { seq: job.seq, result: null, field: false, wantField: !!job.wants.field, inputAt: job.inputAt, recorded: -1 };
  pipeline.submit(job, { moving: dragMoving() });
  // A plan that waits for the pointer to rest (too slow for a drag) leaves nothing to wait
  // for: the scene is drawn as it now is at once, and the pending line says the plan waits.
  if (pipeline.planDeferred() && !resultOk()) {
    clearTimeout(staleTimer);
    results.staleShown = true;
    render();
  }
  if (!resultOk() && results.staleShown) updateOutcome();
  updateBusy();
}

// The same scene, another view of it (playback target, layer, canvas size): new field only.
const repaintField = () => request();

function settledNow() {
  const answered = resultOk() || results.cancelled === model.version || results.errorVersion === model.version;
  return pipeline.idle() && answered;
}

function settled() {
  if (settledNow()) return Promise.resolve();
  return pipeline.wait();
}

function updateBusy() {
  const busy = !settledNow();
  document.body.dataset.pending = String(busy);
  const job = pipeline.busyJob();
  const slow = job && performance.now() - job.sentAt >= CANCEL_AFTER_MS;
  $('cancel').hidden = !(busy && (slow || results.staleShown));
  $('replan').hidden = results.cancelled !== model.version;
  if (slow) setTimeout(updateBusy, 100);
  else if (job) setTimeout(updateBusy, CANCEL_AFTER_MS);
  if (!busy) pipeline.release();
}

function cancelPlanning() {
  pipeline.cancelAll();
  results.cancelled = model.version;
  results.staleShown = true;
  render();
  updateOutcome();
  updateBusy();
}

// ---- what comes back ---------------------------------------------------------------------------

// The picture of the newest job: it is complete (and its input-to-picture time recorded) once
// its plan and, when one was asked for, its field are both on screen.
let picture = { seq: -1, result: null, field: false, wantField: false, inputAt: 0, recorded: -1 };
// A plan that arrived before its field: held (with its outcome line) until the field comes,
// at most FIELD_WAIT_MS, so the map never flashes without a heat map.
let heldResult = null;
let heldTimer = 0;
const FIELD_WAIT_MS = 60;

function onWorkerMessage(m) {
  if (m.type === 'done') {
    // The moves that waited for both workers' answers.
    if (dragState() && dragState().pending && pipeline.accepting()) applyDrag();
    updateBusy();
    return;
  }
  const kind = accept(m);
  if (kind === 'field') {
    if (m.seq === picture.seq) picture.field = true;
    if (heldResult && heldResult.version === m.version) showResult(releaseHeld());
    else if (results.staleShown || resultOk()) pictureDrawn(render());
  } else if (kind === 'arrows' || kind === 'splitFields') {
    if (resultOk()) render();
  } else if (kind === 'result') {
    clearTimeout(staleTimer);
    if (m.seq === picture.seq) { picture.result = m; picture.back = performance.now(); picture.sent = pipeline.sentAt(m.seq); }
    // The field of the same edit is still being painted by the other worker: wait for it.
    if (picture.wantField && m.seq === picture.seq && !picture.field && !heatOk()) {
      releaseHeld();
      heldResult = m;
      heldTimer = setTimeout(() => { if (heldResult) showResult(releaseHeld()); }, FIELD_WAIT_MS);
    } else {
      showResult(m);
    }
  } else if (kind === 'seen') {
    if (resultOk()) render();
  } else if (kind === 'rrt') {
    if (m.rrt.error) showError(tl('RRT: {why}. Try another RRT seed or a larger rrt_max_samples.', { why: humanize(m.rrt.error) }));
    render();
    updateMetrics();
  } else if (kind === 'error' && m.lane === 'field') {
    showError(tl('Heat map: {why}. Switch the heat map off or undo the last edit (Ctrl+Z).', { why: humanize(m.message) }));
    if (m.seq === picture.seq) picture.field = true;
    if (heldResult) showResult(releaseHeld());
  } else if (kind === 'error') {
    // Said on the outcome line (panels.js) and in the message line.
    showError(tl('Planning failed: {why}. Pick another planner, undo the last edit (Ctrl+Z) or press Replan.', { why: humanize(m.message) }));
    clearTimeout(staleTimer);
    releaseHeld();
    $('readout').textContent = tl('No path for the scene on screen (see the outcome above).');
    render();
    updateOutcome();
  }
  updateBusy();
}

function releaseHeld() {
  clearTimeout(heldTimer);
  const m = heldResult;
  heldResult = null;
  return m;
}

// A plan for the scene on screen: draw it and say what it did.
function showResult(m) {
  if (!m || m.version !== model.version || !resultOk()) return;
  robot.index = Math.max(0, Math.min(robot.index, pointCount(results.result.path) - 1));
  pictureDrawn(render());
  $('plan-time').textContent = tl('plan {ms} ms', { ms: fmt(m.ms.plan, 1) });
  $('field-time').textContent = tl('field {ms} ms', { ms: fmt(results.timingsField ?? 0, 1) });
  updateOutcome();
  updateStory();
  updateMetrics();
  updateReadout();
  scheduleCharts();
  emit('plan-shown', { version: m.version });
}

// After a repaint: if it completed the newest job's picture, record input to picture.
function pictureDrawn(drawMs) {
  const p = picture;
  if (p.recorded === p.seq || !p.result || (p.wantField && !p.field) || !resultOk() || p.result.version !== model.version) return;
  p.recorded = p.seq;
  const m = p.result;
  const latency = performance.now() - p.inputAt;
  const split = results.fieldSplit || { paint: 0, bitmap: 0 };
  recordTiming({ plan: m.ms.plan, field: p.wantField ? results.timingsField ?? 0 : 0, draw: drawMs, latency, dragging: !!dragState(),
    load: m.ms.load, worker: m.ms.worker, paint: p.wantField ? split.paint : 0, bitmap: p.wantField ? split.bitmap : 0,
    // Ours: input to the plan's job posted, and to its result back on this thread.
    sent: p.sent === null || p.sent === undefined ? null : p.sent - p.inputAt, back: p.back ? p.back - p.inputAt : null });
  $('draw-time').textContent = tl('draw {ms} ms · input to picture {latency} ms', { ms: fmt(drawMs, 1), latency: fmt(latency, 1) });
}

// ---- the one path of every edit ------------------------------------------------------------------

// After any change of the scene, the toggles or the parameters: the scene on screen is new,
// so nothing computed for the old one may be drawn; ask the worker for the new picture.
function changed({ keepPlayback = false, record = true, undoKey = null } = {}) {
  model.version += 1;
  model.scene = model.world.scenario();
  model.params = model.world.params();
  if (record) recordHistory(undoKey, !!dragState());
  // An edit during playback restarts playback on the new path (the tick waits for it).
  if (!keepPlayback) { robot.index = 0; robot.acc = 0; }
  clearTimeout(staleTimer);
  // Until the result arrives the old picture stays; if it takes longer than STALE_PAINT_MS
  // the scene is repainted without the old path (and "Planning..." is shown).
  staleTimer = setTimeout(() => { results.staleShown = true; render(); updateOutcome(); updateBusy(); }, STALE_PAINT_MS);
  request();
  updateSelection();
  syncParamInputs();
  persistSoon();
}

function render() {
  const ms = paint();
  syncScrub();
  // A picture without the path never sits under an outcome line of another scene.
  const shown = $('outcome').dataset.outcome;
  if (!resultOk() && shown !== 'pending' && shown !== 'cancelled' && shown !== 'refused') updateOutcome();
  return ms;
}

const scheduleCharts = deferred(() => updateCharts());

// Put an undo/redo snapshot on screen.
function applySnapshot(snap) {
  model.world.loadScenario(snap.scene);
  draft.current = null;
  sceneReplaced();
  setImprovements(snap.improvements);
  if (model.selected && model.selected.kind === 'obstacle' && model.selected.index >= model.world.obstacleCount()) select(null);
  clearError();
  changed({ record: false });
}
const undo = () => undoStep(applySnapshot);
const redo = () => redoStep(applySnapshot);

// Move the robot (chart hover, lessons) and show that moment.
function onRobotMoved() {
  render();
  // A lesson step may ask for playback ("press Play and watch"): it listens.
  emit('robot-moved', { index: robot.index });
  if (resultOk()) updateReadout();
  repaintField();
}

// ---- loading scenes -------------------------------------------------------------------------------

// The vehicle settings (ours) a user has set: those that differ from the defaults.
function userVehicle() {
  if (!model.params) return {};
  const d = World.defaultParams();
  return Object.fromEntries(PARAMS.filter((p) => p.group === 'The vehicle (ours)').map((p) => p.name).filter((k) => k in model.params && model.params[k] !== d[k]).map((k) => [k, model.params[k]]));
}

// `keepVehicle` (a scene the user picks from the Scene panel): the vehicle settings the user
// set stay, except those the new scene sets itself; the Scene panel says which.
function loadScene(scene, { keepSelection = false, keepVehicle = false } = {}) {
  // Validate first so a broken scene leaves the current one in place.
  const problems = validateScenario(typeof scene === 'string' ? scene : JSON.parse(JSON.stringify(scene)));
  if (problems.length) throw new Error(problems.join('; '));
  const bounds = model.scene ? JSON.stringify(model.scene.bounds) : null;
  const vehicle = keepVehicle ? userVehicle() : {};
  if (model.world) model.world.loadScenario(scene);
  else model.world = track(new World(scene));
  draft.current = null; // a half-drawn shape belongs to the scene it was begun on
  sceneReplaced();
  const own = (typeof scene === 'string' ? JSON.parse(scene) : scene).params ?? {};
  const kept = []; const theirs = [];
  for (const [k, v] of Object.entries(vehicle)) {
    if (k in own) { theirs.push(`${k} ${own[k]}`); continue; }
    try { model.world.setParam(k, v); kept.push(`${k} ${v}`); } catch { /* a value this scene refuses: the scene's stays */ }
  }
  const note = $('scene-note');
  if (note) {
    note.textContent = kept.length || theirs.length
      ? `${kept.length ? tl('Kept your vehicle settings: {list}.', { list: kept.join(', ') }) : ''}${theirs.length ? ` ${tl('This scene sets its own: {list}.', { list: theirs.map((t) => t.split(' ')[0]).join(', ') })}` : ''}`.trim()
      : '';
    note.hidden = !note.textContent;
  }
  // Another map opens fitted to the window; the same map keeps its zoom.
  if (JSON.stringify(model.world.scenario().bounds) !== bounds && ui.zoom) setZoom(null);
  if (!keepSelection) select(null);
  resetRobot();
  clearError();
  changed();
}

async function loadNamed(key, { keepVehicle = false } = {}) {
  const opts = { keepVehicle };
  if (key === 'random') {
    const seed = Number($('seed').value);
    loadScene(randomScenario(seed), opts);
  } else if (key === 'barn') {
    // Ours: a world of the BARN benchmark (public data, staged next to the page by `make serve`
    // from ../shared/benchmarks or BENCHMARKS=DIR; not part of the project).
    const n = Number($('barn-world').value);
    if (!(Number.isInteger(n) && n >= 0 && n <= 299)) throw new Error(tl('BARN worlds are numbered 0 to 299, got {n}', { n: $('barn-world').value }));
    const res = await fetch(`scenarios/barn/world_${n}.json`);
    if (!res.ok) throw new Error(tl("cannot load scenarios/barn/world_{n}.json: HTTP {status}. The BARN worlds are the BARN challenge's data, not part of this project: `make serve BENCHMARKS=DIR` stages them from DIR/barn/scenarios (../shared/benchmarks by default), or import them from a checkout of Daffan/the-barn-challenge with scripts/import-barn.py", { n, status: res.status }));
    loadScene(await res.text(), opts);
  } else {
    const res = await fetch(`scenarios/${key}`);
    if (!res.ok) throw new Error(tl('cannot load scenarios/{file}: HTTP {status}', { file: key, status: res.status }));
    loadScene(await res.text(), opts);
  }
  model.scenarioKey = key;
  $('scenario').value = key;
  document.body.dataset.scenario = key;
}

// Ours: a Robustness row's scene in the map with its planner: the sweep's own
// scene (seed + index, its density), so the run on screen is the trial behind the row.
function openSweepScene({ seed, index, density, planner }) {
  try {
    loadScene(sweepScene(seed, index, density ?? undefined));
    markCustom();
  } catch (e) {
    showError(tl('Robustness: the scene could not be opened ({why}).', { why: humanize(errorText(e)) }));
    return;
  }
  if (registry.presets[planner]) setImprovements(registry.presets[planner]);
  else if (planner === 'rrt') { $('rrt-seed').value = index; ui.layers.rrt = true; $('l-rrt').checked = true; }
  else if (planner === 'shortest') { ui.layers.shortest = true; $('l-shortest').checked = true; }
  document.body.dataset.opened = JSON.stringify({ seed, index, density, planner });
  changed();
  // A lesson on screen says that the map now shows a scene of its sweep, not its own.
  if (lessons && lessons.active()) lessons.detour(tl("{scene}, with {planner}", { scene: tlName(model.scene.name), planner: plannerName(planner) }));
  // The map comes into view only if it is not (no jump when it already is).
  $('scene').scrollIntoView({ block: 'nearest' });
}

// ---- start ---------------------------------------------------------------------------------------

const appApi = {
  markCustom,
  changed, render, repaintField, updateSelection, undo, redo, loadScene, loadNamed, settled, settledNow,
  cancel: cancelPlanning, lessons: () => lessons,
  // Ours: what the frame API asks for (frame.js).
  setParams: (ps) => { model.world.setParams({ ...model.world.params(), ...ps }); changed(); },
  play: () => { resetRobot(); $('play').click(); },
  step: () => { $('step').click(); },
};

async function main() {
  // Ours: the page's language first, so everything built after it is built in it.
  const language = await setupI18n({ embedded: !!embed });
  if (!(await loadWasm())) return;
  await buildPage();
  const saved = embed ? null : loadSaved();
  const { shared, problem } = readShareLink();
  applyStartSettings(saved, shared);
  setupPanels();
  const linkProblem = (await openFirstScene(saved, shared)) ?? problem ?? null;
  // The controls come alive with the first scene (index.html keeps them inert until then): a
  // click or a slider moved while the page loads would otherwise meet no scene, or be
  // overwritten by the start settings, and be lost without a word.
  for (const el of document.querySelectorAll('[data-loading]')) { el.removeAttribute('inert'); el.removeAttribute('data-loading'); }
  if (model.scenarioKey in model.scenarioNames || ['random', 'barn', 'custom'].includes(model.scenarioKey)) $('scenario').value = model.scenarioKey;
  // The link has done its job: the scene now lives in local storage, so a reload shows the
  // latest edits, not the shared scene again. A broken link says why (after loading, which
  // clears messages) and the address bar is cleaned too.
  clearShareLink();
  persistSoon();
  if (linkProblem) showError(linkProblem);
  await settled();
  // A share link made during playback reopens the run at that moment (ours), and
  // a zoomed map at its zoom.
  if (shared) applySharedZoom(shared.view);
  if (shared && Number.isInteger(shared.at) && shared.at > 0) seek(shared.at);
  setCharts(makeCharts($('charts'), { onHover: (i) => seek(i) }));
  updateCharts();
  lessons = setupLessons(lessonHost({ loadNamed, changed, render, settled, scheduleCharts }));
  await lessons.start({ offer: !embed && !(shared && shared.scene) });
  // Links are the classroom's tool: one pasted into this open tab takes effect here too.
  window.addEventListener('hashchange', () => {
    followLink().catch((e) => showError(tl('The link could not be opened: {why}.', { why: humanize(errorText(e)) })));
  });
  await settled();
  installHook(appApi);
  setupFrameApi(appApi); // ours: a host page's requests (postMessage)
  if (language.problem) showError(language.problem);
  if (embed && embed.problems.length) showError(tl("This embedded playground's address: {problems}.", { problems: embed.problems.join('; ') }));
  setupOffline(); // ours: the offline copy, in the background
  document.body.dataset.ready = 'true';
}

// Compile the wasm module once; the main thread's model and every worker instantiate the
// same module. False (with the reason on the page) when it does not load.
async function loadWasm() {
  try {
    const url = new URL('../pkg/apf_bg.wasm', import.meta.url);
    let module;
    try {
      module = await WebAssembly.compileStreaming(fetch(url));
    } catch {
      module = await WebAssembly.compile(await (await fetch(url)).arrayBuffer());
    }
    await init({ module_or_path: module });
    await pipeline.startPipeline(module, onWorkerMessage, updateBusy);
    return true;
  } catch (e) {
    showError(tl('The WebAssembly module failed to load: {why}. Build it with `make serve` and reload.', { why: errorText(e) }));
    $('outcome').textContent = tl('Outcome: unavailable (wasm did not load)');
    return false;
  }
}

// The toggles, parameters and scenario menu from what the module declares.
async function buildPage() {
  registry.toggles = toggleInfo();
  useParamInfo(paramInfo());
  for (const p of planners()) if (p.toggles) registry.presets[p.name] = fullToggles(p.preset);
  model.improvements = fullToggles(model.improvements);
  buildOurToggles();
  buildParams(appApi);
  await buildScenarioSelect();
  // Ours: embedded, the page shows its own scene (never the visitor's saved one)
  // and opens what its address names.
  applyEmbedLayout();
  if (embed && embed.lesson && !location.hash.startsWith('#lesson=')) {
    history.replaceState(null, '', `${location.pathname}${location.search}#lesson=${encodeURIComponent(embed.lesson)}${embed.step ? `&step=${embed.step}` : ''}`);
  }
}

// The toggles to start with: the saved ones, then a share link's, then an embed's planner.
function applyStartSettings(saved, shared) {
  if (saved) applySettings(saved);
  if (shared) applySettings({ improvements: shared.improvements });
  setImprovements(model.improvements);
  if (embed && embed.planner) {
    if (registry.presets[embed.planner]) setImprovements(registry.presets[embed.planner]);
    else embed.problems.push(tl('unknown planner "{planner}" in planner= (use {list})', { planner: embed.planner, list: Object.keys(registry.presets).join(', ') }));
  }
}

// The canvas, the controls, the input, playback, recording and the robustness panel.
function setupPanels() {
  setupRender({ isDragging: () => !!dragState(), dragged: () => dragState(), attach: attachInput });
  setupControls(appApi);
  setupInput(appApi);
  setupPlayback(onRobotMoved);
  setupRecording({ showError });
  setupRobustness({ module: pipeline.wasmModule, showError, openScene: openSweepScene });
}

// The first scene that loads of: a share link's, an embed's, the saved one, the default
// scenario, the first scenario (each failure said, the next tried). Returns what was wrong
// with the share link's scene, if that was it.
async function openFirstScene(saved, shared) {
  let linkProblem = null;
  const attempts = [];
  if (shared && shared.scene) {
    attempts.push([en('share link'), () => {
      try {
        loadScene(shared.scene);
      } catch (e) {
        linkProblem = tl("The share link's scene is not valid ({why}); showing your last scene instead.", { why: humanize(errorText(e)) });
        throw e;
      }
      markCustom();
    }]);
  }
  if (embed && embed.scenario) attempts.push([en('embedded scenario'), () => loadNamed(embed.scenario)]);
  if (saved && saved.scene) attempts.push([en('saved scene'), () => loadScene(saved.scene)]);
  attempts.push([en('default scenario'), () => loadNamed(model.scenarioKey in model.scenarioNames ? model.scenarioKey : 's3_u_trap.json')]);
  attempts.push([en('first scenario'), () => loadNamed(Object.keys(model.scenarioNames)[0] ?? 'random')]);
  for (const [what, fn] of attempts) {
    try {
      await fn();
      break;
    } catch (e) {
      showError(tl('The {what} could not be loaded: {why}; the next one is tried. Pick a scenario to start afresh.', { what: tl(what), why: humanize(errorText(e)) }));
    }
  }
  return linkProblem;
}

// A `#lesson=` or `#state=` address that changed in an open tab (a pasted link): the lesson
// step, or the shared scene with its toggles (any lesson left, no lesson offer over it) at
// the moment the link was made.
async function followLink() {
  if (location.hash.startsWith('#lesson=')) { await lessons.openHash(); return; }
  if (!location.hash.startsWith('#state=')) return;
  const { shared, problem } = readShareLink();
  clearShareLink();
  if (problem) { showError(problem); return; }
  lessons.exit();
  $('lesson-offer').hidden = true;
  applySettings({ improvements: shared.improvements });
  setImprovements(model.improvements);
  try {
    loadScene(shared.scene);
  } catch (e) {
    showError(tl("The share link's scene is not valid ({why}); the scene on screen is unchanged.", { why: humanize(errorText(e)) }));
    return;
  }
  markCustom();
  $('scenario').value = 'custom';
  applySharedZoom(shared.view);
  persistSoon();
  await settled();
  if (Number.isInteger(shared.at) && shared.at > 0) seek(shared.at);
}

// A share link's zoom `{k, c}`, when it is one (else the map stays fitted).
function applySharedZoom(v) {
  const ok = v && Number.isFinite(v.k) && v.k > 1 && Array.isArray(v.c) && v.c.length === 2 && v.c.every(Number.isFinite);
  setZoom(ok ? { k: Math.min(40, v.k), c: [v.c[0], v.c[1]] } : null);
}

main();
