// What the planning worker sent for the scene on screen: the plan, the compare plans, the
// yardstick, RRT, the field picture, the arrows, the forces at the robot, the chart profile.
// Owned here, written only by `accept()` (worker messages) and the status setters; everything
// carries the scene version it was computed for, and a reader asks `resultOk()` / `heatOk()`
// / `rrtOk()` before drawing it, so nothing of another scene is ever shown.
import { model, fieldKind } from './model.js';
import { stepBins } from '../util.js';
import { pointCount, pointAt } from '../canvas/view.js';

export const results = {
  result: null, resultVersion: -1,
  compare: {}, skipped: {}, shortest: null, shortestResult: null,
  rrt: null, rrtVersion: -1,
  seen: null, seenVersion: -1, // ours: the laser's occupancy grid along the plan (worker.js)
  heat: null, heatVersion: -1, heatInfo: null, contours: null, legend: { min: 0, max: 1 },
  arrows: null, arrowsVersion: -1, profile: null, bins: null,
  force: null, forceIndex: -1, forceVersion: -1,
  timings: [], timingsField: 0, dropped: 0,
  // Status of the scene on screen: the version whose plan failed or was cancelled, and
  // whether the stale picture (scene without the old path) is shown.
  errorVersion: -1, errorMessage: '', cancelled: -1, staleShown: false,
};

// The plan for the scene on screen was refused or failed (the worker said why).
export const planFailed = () => results.errorVersion === model.version;
export const resultOk = () => !!results.result && results.resultVersion === model.version;
export const heatOk = () => !!results.heat && results.heatVersion === model.version;
// The split view's heat map of field `kind` for the scene on screen, or null.
export const splitHeatOf = (kind) => (results.splitHeat && results.splitHeat.version === model.version ? results.splitHeat.maps[kind] ?? null : null);
export const arrowsOk = () => !!results.arrows && results.arrowsVersion === model.version;
export const rrtOk = () => !!results.rrt && results.rrtVersion === model.version;
// Ours: the scene's vehicle builds an occupancy grid from its laser (`lidar_grid` > 0).
export const seenWanted = () => !!model.params && model.params.lidar_beams > 0 && model.params.lidar_grid > 0;
export const forceOk = (index) => !!results.force && results.forceVersion === model.version && results.forceIndex === index;

// The target the robot is heading for at path index `idx`: the active sub-goal or the goal,
// and the index of the trap event that placed it.
// The forces at the robot at path index `idx`, for the arrows and the readout: the worker's
// answer when it is for this index; otherwise (during playback the robot moves on every
// frame, faster than a worker round trip) one `forceAt` of the page's own World, the same
// wasm call the worker makes (one force, microseconds), kept for the index it was asked for.
const localForce = { version: -1, index: -1, kind: '', force: null };
export function forceAtIndex(idx) {
  if (forceOk(idx)) return results.force;
  if (!resultOk() || !model.world) return null;
  const kind = fieldKind();
  const L = localForce;
  if (L.version === model.version && L.index === idx && L.kind === kind) return L.force;
  const r = results.result;
  if (idx < 0 || idx >= pointCount(r.path)) return null;
  const q = pointAt(r.path, idx);
  const { target } = targetAt(idx);
  try {
    L.force = model.world.forceAt(q[0], q[1], kind, target[0], target[1]);
  } catch {
    L.force = null;
  }
  Object.assign(L, { version: model.version, index: idx, kind });
  return L.force;
}

export function targetAt(idx) {
  let target = model.scene.goal;
  let trap = null;
  if (!resultOk()) return { target, trap };
  results.result.events.forEach((e, i) => {
    if (e.step > idx) return;
    if (e.kind === 'trap' && e.escape) { target = e.subgoal; trap = i; }
    if (e.kind === 'release') { target = model.scene.goal; trap = null; }
  });
  return { target, trap };
}

// Take one worker message for the current scene; returns what it was ('field', 'result',
// 'arrows', 'rrt', 'error') or null when it belonged to another version (and was dropped).
export function accept(m) {
  const current = m.version === model.version;
  if (!current) {
    if (m.type === 'field') m.bitmap.close();
    if (m.type === 'splitFields') for (const f of Object.values(m.maps)) f.bitmap.close();
    if (m.type === 'field' || m.type === 'result' || m.type === 'rrt' || m.type === 'arrows') results.dropped += 1;
    return null;
  }
  if (m.type === 'field') {
    if (results.heat && results.heat.close) results.heat.close();
    results.heat = m.bitmap;
    results.heatVersion = m.version;
    results.heatInfo = { nx: m.nx, ny: m.ny, key: m.key, ms: m.ms };
    results.contours = m.contours;
    results.legend = { min: m.min, max: m.max };
    results.timingsField = m.ms;
    results.fieldSplit = { paint: m.paint, bitmap: m.bitmapMs };
  } else if (m.type === 'splitFields') {
    // Ours: the split view's heat maps, one per field kind.
    for (const f of Object.values(results.splitHeat?.maps ?? {})) f.bitmap.close?.();
    results.splitHeat = { version: m.version, key: m.key, maps: m.maps };
  } else if (m.type === 'arrows') {
    results.arrows = m.arrows;
    results.arrowsVersion = m.version;
  } else if (m.type === 'result') {
    results.result = m.result;
    results.resultVersion = m.version;
    results.compare = m.compare;
    results.skipped = m.skipped || {};
    results.shortest = m.shortest;
    results.shortestResult = m.shortestResult;
    results.profile = m.profile;
    results.bins = stepBins(m.result.steps);
    results.force = m.force;
    results.forceIndex = m.forceIndex;
    results.forceVersion = m.version;
    results.staleShown = false;
  } else if (m.type === 'seen') {
    results.seen = m.seen;
    results.seenVersion = m.version;
  } else if (m.type === 'rrt') {
    results.rrt = m.rrt.error ? null : { result: m.rrt.result, path: m.rrt.result.path, tree: m.rrt.tree };
    results.rrtError = m.rrt.error || null;
    results.rrtVersion = m.version;
  } else if (m.type === 'error' && m.lane === 'field') {
    results.fieldError = m.message;
    results.fieldErrorVersion = m.version;
  } else if (m.type === 'error') {
    results.errorVersion = m.version;
    results.errorMessage = m.message;
  }
  return m.type;
}

// The last path index of the plan on screen (0 without one).
export const lastIndex = () => (resultOk() ? pointCount(results.result.path) - 1 : 0);

// Keep the per-result timings for the hook (the newest 500).
export function recordTiming(t) {
  results.timings.push(t);
  if (results.timings.length > 500) results.timings.shift();
}
