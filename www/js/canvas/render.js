// Painting the map: owns the canvas view (world <-> pixel transform), the last frame drawn
// and the repaint log. `paint()` draws the scene on screen with only what was computed for it
// (never a path, field or tree of another version); the key under the map follows on the next
// frame; `exportCanvas()` is the picture of Save PNG.
import { C } from './colors.js';
import { $, fmt } from '../dom.js';
import { colorRamp } from '../../pkg/apf.js';
import { model, ui, GHOSTS, registry, fieldKind, sceneMoves, kindOf, plannerName } from '../state/model.js';
import { results, resultOk, heatOk, arrowsOk, rrtOk, forceAtIndex, targetAt, splitHeatOf, seenWanted } from '../state/results.js';
import { robot } from '../state/playback.js';
import { makeView, pointAt, pointCount } from './view.js';
import { draw } from './layers.js';
import { drawKey, keyHeight, keyLabels } from './key.js';
import { rings } from './shapes.js';
import { draft, draftPicture, handlesOf, pivotOf } from './draw.js';
import { rgba } from './palette.js';
import { tl, en } from '../i18n.js';

// The split maps' words for an outcome and a field (translated where they are shown).
const SPLIT_OUTCOMES = { reached: en('reached'), max_iterations: en('max iterations'), stalled: en('stalled'), collision: en('collision'), unreachable: en('unreachable') };
const FIELD_WORDS = { traditional: en('traditional'), improved: en('improved'), bounded: en('bounded') };

export const canvasState = { view: null, lastFrame: null, lastHeatOk: false, lastExport: null };
// What each repaint showed: the scene version on screen and the versions of the path, field
// and RRT tree drawn with it (null: not drawn). For the automation hook.
export const renderLog = [];
let dragging = () => false;

// `attach(canvas)`: makes a split map take the same pointer, wheel and key input as the map.
export function setupRender({ isDragging, dragged = () => null, attach = () => {} }) {
  dragging = isDragging;
  draggedNow = dragged;
  attachSurface = attach;
}

const NARROW = window.matchMedia('(max-width: 900px)');
export function resizeCanvas() {
  const c = $('scene');
  const dpr = window.devicePixelRatio || 1;
  if (NARROW.matches && model.scene && !document.body.classList.contains('embed')) {
    // On a phone the map fills the width: the canvas takes the scene's aspect ratio.
    const [x0, y0, x1, y1] = model.scene.bounds;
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
  canvasState.view = makeView(c, model.scene.bounds, dpr, ui.zoom);
  return canvasState.view;
}

let draggedNow = () => null;
function stillDuring(vehicle) {
  const d = draggedNow();
  if (!d || vehicle.moving) return null;
  return { token: d, index: d.kind === 'obstacle' || d.kind === 'handle' ? d.index : -1 };
}

// The handles of the selected box, wall or polygon (none for a disc, or while one is drawn).
function selectedHandles(view = canvasState.view) {
  const sel = model.selected;
  if (!sel || sel.kind !== 'obstacle' || draft.current || ui.tool === 'delete') return null;
  const o = model.scene.obstacles[sel.index];
  if (!o || !rings(o)) return null;
  return handlesOf(o, view.scale).map((h) => ({ ...h, pivot: pivotOf(o) }));
}

// Draw the map; returns the time it took (ms).
export function paint() {
  const t0 = performance.now();
  resizeCanvas();
  const ok = resultOk();
  const ghosts = [];
  if (ok && ui.compareOn) {
    for (const [name, color, dash] of GHOSTS) {
      if (results.compare[name]) ghosts.push({ path: results.compare[name].path, color, dash, label: name });
    }
  }
  if (ok && results.shortest && (ui.layers.shortest || ui.compareOn)) {
    ghosts.push({ path: results.shortest.path, color: rgba('shortest', 0.85), dash: [2, 4], width: 2, label: en('shortest possible (yardstick)') });
  }
  const rrt = rrtOk();
  const { trap } = targetAt(robot.index);
  const heat = heatOk();
  const showRobot = ok && (robot.index > 0 || robot.playing);
  const vehicle = vehicleView(ok, showRobot);
  // The forces at the robot (worker's or computed here; one lookup per frame).
  const forcesShown = showRobot && !ui.hidePlan ? forceAtIndex(robot.index) : null;
  const frame = {
    scene: vehicle.scene,
    vehicle,
    params: model.params,
    // Never a path, a tree or a field computed for a scene that is no longer on screen.
    result: ok ? results.result : null,
    improvements: model.improvements,
    heat: heat ? results.heat : null,
    seen: seenMap(ok),
    contours: heat ? results.contours : null,
    arrows: ok && arrowsOk() ? results.arrows : null,
    rrt: (ui.layers.rrt || ui.compareOn) && rrt ? results.rrt : null,
    rrtGrow: ui.rrtGrow,
    ghosts: ui.hidePlan ? [] : ghosts,
    // While a lesson waits for a prediction the run is hidden (ours).
    layers: ui.hidePlan
      ? { ...ui.layers, path: false, events: false, rrt: false, shortest: false }
      : { ...ui.layers, rrt: ui.layers.rrt || ui.compareOn },
    selected: model.selected,
    // Ours: while an obstacle is dragged the others stand still: the map keeps
    // their picture (token: the drag) and repaints only the dragged one.
    still: stillDuring(vehicle),
    // Ours: the selected shape's handles and the shape being drawn.
    handles: selectedHandles(),
    draft: draftPicture(),
    robot: showRobot && !ui.hidePlan ? robot : null,
    activeTrap: robot.index > 0 ? trap : null,
    bins: ok ? results.bins : null,
    mark: model.mark,
    prediction: ui.hidePlan ? null : model.prediction,
    // The force parts at the robot, drawn to scale as arrows during playback.
    robotForces: forcesShown ? { ...forcesShown, kind: fieldKind() } : null,
  };
  const drawn = draw($('scene').getContext('2d'), canvasState.view, frame);
  // How many trap markers the map shows of how many (the key says so).
  frame.trapMarkers = drawn.trapMarkers;
  canvasState.lastFrame = frame;
  paintSplit(frame, ok);
  canvasState.lastHeatOk = heat;
  scheduleKey();
  document.body.dataset.drawnVersion = String(model.version);
  document.body.dataset.pathShown = String(ok && !ui.hidePlan);
  renderLog.push({ version: model.version, path: ok ? results.resultVersion : null, heat: heat ? results.heatVersion : null,
    rrt: rrt ? results.rrtVersion : null, segments: drawn.segments, ghostSegments: drawn.ghostSegments });
  if (renderLog.length > 2000) renderLog.shift();
  return performance.now() - t0;
}

// Ours: the split view, in the map's place: one map per planner of the
// comparison with the heat map of the field it plans on, the same scene and one playback
// (each path at the same step, or at the same moment of time), and a line of differences.
export const splitState = { maps: [], diff: '' };
/** @type {(canvas: HTMLCanvasElement) => void} */
let attachSurface = () => {};
// The time at each point of a path (s): its own clock in a moving scene, else the distance
// driven at the vehicle's speed. Cached per path array.
const CLOCKS = new WeakMap();
function clockOf(r) {
  if (r.times && r.times.length === pointCount(r.path)) return r.times;
  let t = CLOCKS.get(r.path);
  if (t) return t;
  const n = pointCount(r.path);
  const speed = model.params.robot_speed > 0 ? model.params.robot_speed : 1;
  t = new Float64Array(n);
  for (let i = 1; i < n; i++) t[i] = t[i - 1] + Math.hypot(r.path[2 * i] - r.path[2 * i - 2], r.path[2 * i + 1] - r.path[2 * i - 1]) / speed;
  CLOCKS.set(r.path, t);
  return t;
}
// The last point of `r` at or before time `t`.
function indexAtTime(r, t) {
  const c = clockOf(r);
  let lo = 0; let hi = c.length - 1;
  if (t >= c[hi]) return hi;
  while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (c[mid] <= t) lo = mid; else hi = mid - 1; }
  return lo;
}

function paintSplit(frame, ok) {
  const box = $('split');
  box.hidden = !ui.split;
  $('scene').closest('.canvas-wrap').dataset.split = String(!!ui.split);
  $('split-diff').hidden = !ui.split;
  $('view-split')?.setAttribute('aria-pressed', String(!!ui.split));
  $('view-overlay')?.setAttribute('aria-pressed', String(!ui.split));
  if ($('split-sync')) { $('split-sync').hidden = !ui.split; $('split-sync').value = ui.splitSync; }
  if (!ui.split) { splitState.maps = []; return; }
  const holder = $('split-maps');
  if (holder.children.length !== GHOSTS.length) {
    holder.replaceChildren();
    for (const [name] of GHOSTS) {
      const fig = document.createElement('figure');
      const c = document.createElement('canvas');
      c.dataset.planner = name;
      c.tabIndex = 0;
      const cap = document.createElement('figcaption');
      fig.append(c, cap);
      holder.append(fig);
      attachSurface(c);
    }
  }
  const dpr = window.devicePixelRatio || 1;
  const maps = [];
  const parts = [];
  // The main run's moment: its step, or its time (same time: every run at that moment).
  const main = ok ? results.result : null;
  const t = main && ui.splitSync === 'time' ? clockOf(main)[Math.min(robot.index, pointCount(main.path) - 1)] : null;
  [...holder.children].forEach((fig, k) => {
    const [name, color] = GHOSTS[k];
    const c = fig.querySelector('canvas');
    const rect = c.getBoundingClientRect();
    const w = Math.max(1, Math.round(rect.width * dpr));
    const h = Math.max(1, Math.round(rect.height * dpr));
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    const view = makeView(c, model.scene.bounds, dpr, ui.zoom);
    c.apfView = view;
    const r = ok && !ui.hidePlan ? results.compare[name] ?? null : null;
    const n = r ? pointCount(r.path) : 0;
    const index = !r ? 0 : t !== null ? indexAtTime(r, t) : Math.min(robot.index, n - 1);
    const kind = kindOf(registry.presets[name]);
    const heat = ui.layers.heat ? splitHeatOf(kind) : null;
    // A moving scene by step: each map's obstacles at its own run's moment (by time they are
    // all at the main run's moment, which is the frame's).
    let scene = frame.scene;
    if (frame.vehicle.moving && r && t === null && index > 0) {
      const flat = model.world.obstaclesAt(clockOf(r)[index]);
      scene = { ...model.scene, obstacles: model.scene.obstacles.map((o, i) => ({ ...o, center: [flat[3 * i], flat[3 * i + 1]] })) };
    }
    draw(c.getContext('2d'), view, {
      ...frame, scene, result: r, ghosts: [], rrt: null, heat: heat ? heat.bitmap : null, contours: null, arrows: null, bins: null,
      layers: { ...frame.layers, contours: false, arrows: false, rrt: false, legend: false },
      robot: r && frame.robot ? { ...robot, index } : null, robotForces: null, activeTrap: null, mark: null, prediction: null,
      handles: selectedHandles(view),
    });
    const m = r ? r.metrics : null;
    const traps = r ? (r.events ?? []).filter((e) => e.kind === 'trap').length : 0;
    const ratio = m && Number.isFinite(m.length_ratio) ? tl('{ratio}x the shortest', { ratio: fmt(m.length_ratio, 2) }) : null;
    const outcome = r ? tl(SPLIT_OUTCOMES[r.outcome] ?? r.outcome.replace(/_/g, ' ')) : null;
    const steps = r ? tl('{n} steps', { n: m.steps }) : null;
    const words = !r ? (ui.hidePlan ? tl('hidden until you predict') : results.skipped?.[name] ? tl('not run') : tl('pending'))
      : [outcome, ratio, steps, traps ? (traps === 1 ? tl('1 trap') : tl('{n} traps', { n: traps })) : null].filter(Boolean).join(', ');
    const field = kind === 'bounded' ? tl('bounded, ours') : { traditional: 'Eq. 3', improved: 'Eq. 5' }[kind];
    // The caption under a small map: short (the line under the maps has the long words).
    const short = !r ? words : [outcome, m && Number.isFinite(m.length_ratio) ? `${fmt(m.length_ratio, 2)}x` : null, steps].filter(Boolean).join(', ');
    const said = { planner: plannerName(name), field, words, kind: tl(FIELD_WORDS[kind]) };
    fig.querySelector('figcaption').textContent = `${said.planner}: ${short}`;
    fig.title = tl('{planner}, on the {kind} field ({field}): {words}', said);
    fig.querySelector('figcaption').style.borderColor = color;
    c.setAttribute('aria-label', tl('Split view, {planner}, on the {kind} field ({field}): {words}. Drag, keys and zoom work as on the single map.', said));
    maps.push({ planner: name, outcome: r ? r.outcome : null, ratio: m ? m.length_ratio ?? null : null, steps: m ? m.steps : null, traps, index,
      version: r ? results.resultVersion : null, kind, heat: !!heat, time: r ? clockOf(r)[index] : null });
    parts.push(`${plannerName(name)} ${words}`);
  });
  splitState.maps = maps;
  splitState.sync = ui.splitSync;
  splitState.diff = ui.hidePlan ? '' : parts.join('; ');
  $('split-diff').textContent = splitState.diff;
}

// Where the robot faces at path point `idx` (radians): the direction of its last step that
// moved, else its start heading, else toward the goal (as the planner's laser).
function facingAt(path, idx) {
  for (let k = Math.min(idx, pointCount(path) - 1); k > 0; k--) {
    const dx = path[2 * k] - path[2 * k - 2]; const dy = path[2 * k + 1] - path[2 * k - 1];
    if (dx || dy) return Math.atan2(dy, dx);
  }
  const s = model.scene;
  return s.start_heading ?? Math.atan2(s.goal[1] - s.start[1], s.goal[0] - s.start[0]);
}

let tracksCache = { key: null, value: null };

// Ours: the occupancy grid the robot's laser built over the whole run, replayed from its
// path by the plan worker once per result (null until it comes).
function seenMap(ok) {
  if (!ok || !ui.layers.seen || !seenWanted()) return null;
  return results.seenVersion === model.version ? results.seen : null;
}

// Ours (the vehicle): where the obstacles are at the robot's moment (moving scenes), the
// vehicle's disc, its sensor range and LiDAR hits, all from the model World (same formulas as
// the planner in the worker).
function vehicleView(ok, showRobot) {
  const p = model.params;
  const r = results.result;
  const idx = ok && showRobot ? Math.min(robot.index, pointCount(r.path) - 1) : 0;
  const at = idx > 0 ? pointAt(r.path, idx) : model.scene.start;
  const times = ok && r.times && r.times.length ? r.times : null;
  const t = times ? times[Math.min(idx, times.length - 1)] : 0;
  const moving = sceneMoves();
  let scene = model.scene;
  if (moving && t > 0) {
    const flat = model.world.obstaclesAt(t);
    scene = { ...model.scene, obstacles: model.scene.obstacles.map((o, i) => ({ ...o, center: [flat[3 * i], flat[3 * i + 1]] })) };
  }
  const range = Number.isFinite(p.sensor_range) ? p.sensor_range : null;
  let rays = null;
  if (p.lidar_beams > 0 && range !== null) {
    // The physical laser faces where the robot last moved.
    const facing = ok ? facingAt(r.path, idx) : undefined;
    try { rays = model.world.lidarScan(at[0], at[1], t, idx, facing); } catch { rays = null; }
  }
  // Ours: among moving obstacles the LiDAR feeds a tracker; what it believes at
  // the robot's moment (replayed by the model World, once per result and step).
  let tracks = null;
  if (ok && moving && p.lidar_beams > 0 && !(p.lidar_grid > 0) && range !== null && ui.layers.seen) {
    const key = `${results.resultVersion}|${idx}`;
    if (tracksCache.key !== key) {
      let value = null;
      try { value = model.world.seenTracks(r.path, Float64Array.from(r.times ?? []), idx); } catch { value = null; }
      tracksCache = { key, value };
    }
    tracks = tracksCache.value;
  }
  return { scene, moving, t, at, radius: p.robot_radius ?? 0, range, rays, tracks, heading: p.min_turn_radius > 0 ? model.scene.start_heading ?? null : null };
}

// The key under the map: every symbol on the canvas, the step-size bins of this run, the
// heat-map scale with ticks (when the heat map is shown) and the compare ghosts.
let RAMP = null;
export function keyInfo(frame, heat) {
  return { frame, heat: heat && ui.layers.heat ? { ...results.legend, ramp: RAMP ??= colorRamp(256), shared: !!ui.sharedScale } : null };
}

// Work that follows the picture but is off the critical path from an edit to the repainted
// map (the key, the charts): one run on the next frame, at most every 150 ms while a drag moves.
export function deferred(fn) {
  let waiting = false;
  return () => {
    if (waiting) return;
    waiting = true;
    const run = () => { waiting = false; fn(); };
    if (dragging()) setTimeout(run, 150); else requestAnimationFrame(run);
  };
}

let keySig = '';
const scheduleKey = deferred(() => drawKeyCanvas(canvasState.lastFrame, canvasState.lastHeatOk));
function drawKeyCanvas(frame, heat) {
  const c = $('key');
  c.hidden = !ui.layers.legend;
  if (!ui.layers.legend) return;
  const info = keyInfo(frame, heat);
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

// The picture for Save PNG: the map as on screen, the key under it (always, even when the key
// is hidden on the page) and the outcome and metrics as text.
export function exportCanvas() {
  const scene = $('scene');
  const dpr = window.devicePixelRatio || 1;
  const w = scene.width / dpr; const h = scene.height / dpr;
  const info = keyInfo(canvasState.lastFrame, heatOk());
  const kh = keyHeight(w, info);
  const lines = [$('outcome').textContent];
  for (const tr of $('metrics').querySelectorAll('tbody tr')) {
    const c = [...tr.children].map((td) => td.textContent);
    lines.push(tl('{planner}: {outcome}, length {length} m, ratio {ratio}, smoothness {turn} rad, min. safety {safe} m, {steps} steps, {ms} ms',
      { planner: c[0], outcome: c[1], length: c[2], ratio: c[3], turn: c[4], safe: c[5], steps: c[6], ms: c[7] }));
  }
  const th = 16 * lines.length + 10;
  const out = document.createElement('canvas');
  out.width = Math.round(w * dpr); out.height = Math.round((h + kh + th) * dpr);
  const ctx = out.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = C.paper; ctx.fillRect(0, 0, w, h + kh + th);
  ctx.drawImage(scene, 0, 0, w, h);
  const items = drawKey(ctx, 0, h, w, info);
  ctx.fillStyle = C.text; ctx.font = '12px system-ui, sans-serif'; ctx.textBaseline = 'top';
  lines.forEach((l, i) => ctx.fillText(l, 6, h + kh + 4 + 16 * i, w - 12));
  canvasState.lastExport = { width: out.width, height: out.height, dpr, sceneHeight: h, keyTop: h, keyHeight: kh, keyItems: items, lines };
  return out;
}
