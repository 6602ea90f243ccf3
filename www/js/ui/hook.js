// The automation hook `window.playground` (a public contract, docs/automation-hook.md):
// installed once the first scene is planned and painted. Calls that change the scene return a
// Promise that resolves when its new plan is on screen. Owns nothing; `app` supplies the
// actions and the waiting.
import { $, showError, errorText } from '../dom.js';
import { model, ui, registry, heatKind, edit } from '../state/model.js';
import { results, resultOk, heatOk } from '../state/results.js';
import { robot } from '../state/playback.js';
import { canvasState, renderLog, keyInfo, splitState } from '../canvas/render.js';
import { lastRecording } from '../canvas/record.js';
import { historySize } from '../state/history.js';
import { stats } from '../workers/pipeline.js';
import { syncStats } from '../state/sync.js';
import { chartsObject } from './panels.js';
import { setImprovements, setTool } from './controls.js';
import { humanize } from '../util.js';
import { pointAt, pointCount } from '../canvas/view.js';
import { keyLabels } from '../canvas/key.js';
import { tally } from '../lessons/lessons.js';
import { setZoom } from './input.js';
import { offlineState } from './offline.js';
import { tl, locale, missingStrings } from '../i18n.js';

// A value as a message quotes it (the hook's argument errors name what came).
function shown(v) {
  if (v === undefined) return 'nothing';
  if (typeof v === 'function' || typeof v === 'symbol') return `a ${typeof v}`;
  try { return JSON.stringify(v) ?? String(v); } catch { return String(v); }
}

// A world point `[x, y]` of two finite numbers, or an error naming the call.
function worldPoint(p, call) {
  if (!Array.isArray(p) || p.length !== 2 || !p.every((v) => typeof v === 'number' && Number.isFinite(v))) {
    throw new Error(`${call}: expected a world point [x, y] of two finite numbers, got ${shown(p)}`);
  }
  return p;
}

// The packed result (flat Float64Array path) in the CLI's JSON shape: path as [x, y] pairs.
function unpack(r) {
  if (!r) return null;
  const path = [];
  for (let i = 0; i < pointCount(r.path); i++) path.push(pointAt(r.path, i));
  const out = { ...r, path, steps: Array.from(r.steps) };
  delete out.display;
  // While a drag moves, a long path is its display decimation (ours): `decimated`
  // gives each point's index in the full path.
  if (r.decimated) out.decimated = Array.from(r.decimated);
  // As in the CLI's JSON: `times` only for a scene whose obstacles move.
  if (r.times && r.times.length) out.times = Array.from(r.times); else delete out.times;
  return out;
}

export function installHook(app) {
  /** @type {any} */ (window).playground = { ...sceneCalls(app), ...viewCalls(), ...pageCalls(app) };
}

// The scene, its toggles, parameters and plan: read, set, undone; each change resolves once
// its plan is on screen.
function sceneCalls(app) {
  const { settled } = app;
  return {
    // The current scene (scenario format), toggles, parameters and plan (CLI JSON shape);
    // `result` is null while the plan for the scene on screen is pending (see `settled`).
    getState: () => ({
      scene: model.world.scenario(),
      improvements: { ...model.improvements },
      params: model.world.params(),
      result: resultOk() ? unpack(results.result) : null,
      pending: !app.settledNow(),
    }),
    // Load a scenario object; throws (and shows the message) when it is invalid; the Promise
    // resolves to true once the new plan is on screen.
    loadScenario: (obj) => {
      try {
        app.loadScene(obj);
        app.markCustom();
      } catch (e) {
        showError(tl('Scenario: {why}. The scene is unchanged.', { why: humanize(errorText(e)) }));
        throw e;
      }
      return settled().then(() => true);
    },
    setImprovements: (imp) => { setImprovements({ ...model.improvements, ...imp }); app.changed(); return settled(); },
    // Switch every toggle to a registry preset: 'traditional', 'improved', 'robust', 'guided'.
    setPlanner: (name) => {
      if (!registry.presets[name]) throw new Error(`unknown planner preset "${name}"; use ${Object.keys(registry.presets).join(', ')}`);
      setImprovements(registry.presets[name]);
      app.changed();
      return settled();
    },
    // Set one parameter by name (validated like the number box); resolves once replanned.
    setParam: (name, value) => {
      if (!edit(`Parameter ${name}`, () => model.world.setParam(name, Number(value)))) {
        throw new Error($('message').textContent);
      }
      app.changed();
      return settled();
    },
    // The exact shortest length of the scene on screen (null: unreachable or too large).
    yardstick: () => settled().then(() => (resultOk() ? results.result.metrics.shortest_length ?? null : null)),
    // Resolves when no job is pending and the current scene's plan is drawn.
    settled,
    // Stop a long plan now (as the Cancel button does).
    cancel: () => app.cancel(),
    // Undo / redo one edit (as Ctrl+Z / Ctrl+Shift+Z do); resolve once replanned, to false
    // when there was nothing to undo / redo.
    undo: () => (app.undo() ? settled().then(() => true) : Promise.resolve(false)),
    redo: () => (app.redo() ? settled().then(() => true) : Promise.resolve(false)),
    history: () => historySize(),
    // Ours: the editing tool (`move`, `add`, `delete`, `wall`, `box`, `polygon`),
    // as its toolbar button sets it; `tool()` reads it.
    setTool: (name) => { setTool(name); return settled(); },
    tool: () => ui.tool,
  };
}

// What the map and the charts show, for tests that look and point like a user.
function viewCalls() {
  return {
    // Client (CSS pixel) coordinates of a world point, for tests that drag like a user.
    // `planner` (ours): on that planner's split map instead of the map.
    worldToClient: (point, planner = null) => {
      const [x, y] = worldPoint(point, 'worldToClient');
      const c = planner ? document.querySelector(`#split-maps canvas[data-planner="${planner}"]`) : $('scene');
      if (!c) throw new Error(`no split map for planner "${planner}" (is the split view on?)`);
      const rect = c.getBoundingClientRect();
      const [px, py] = (planner ? c.apfView : canvasState.view).toPx([x, y]);
      return [rect.left + px, rect.top + py];
    },
    // Ours: the split view's maps `{maps: [{planner, outcome, ratio, steps, traps,
    // index, version}], diff}` (index: the step each map shows), or null when it is off.
    split: () => (ui.split ? { maps: splitState.maps.map((m) => ({ ...m })), diff: splitState.diff, sync: ui.splitSync } : null),
    // Ours: RRT's tree as drawn, `{shown, total}` edges (growth order), or null.
    rrtGrowth: () => {
      const lf = canvasState.lastFrame;
      if (!lf || !lf.rrt || !lf.layers.rrt) return null;
      const total = Math.floor(lf.rrt.tree.length / 4);
      return { shown: (lf.rrtGrow ?? 1) >= 1 ? total : Math.floor(total * Math.max(0, lf.rrtGrow)), total };
    },
    // Ours: the indices of the current path's points the map draws (a long path is
    // decimated to what the canvas shows, exact at every event), or null when it draws them all.
    displayPath: () => {
      if (!resultOk()) return null;
      const d = results.result.display || results.result.decimated;
      return d ? Array.from(d) : null;
    },
    // Ours: the map's zoom {k, c: [x, y]} (k times the fitted scale, c the world point at the
    // centre) or null when the whole map is fitted; setZoom(z) sets it (null fits again).
    zoom: () => (ui.zoom ? { k: ui.zoom.k, c: [...ui.zoom.c] } : null),
    setZoom: (z) => setZoom(z && Number.isFinite(z.k) && z.k > 1 && Array.isArray(z.c) ? { k: Math.min(40, z.k), c: [Number(z.c[0]), Number(z.c[1])] } : null),
    // Ours: the selected shape's handles as drawn, `[{kind, at}]` (kind `turn`, `size`,
    // `from`, `to`), in scene units.
    handles: () => (canvasState.lastFrame && canvasState.lastFrame.handles ? canvasState.lastFrame.handles.map(({ kind, at }) => ({ kind, at: [...at] })) : []),
    // Ours (the vehicle): the obstacles as drawn now ({center, radius, velocity?}; a moving
    // scene shows them at the robot's moment) and that moment's time in seconds.
    drawnObstacles: () => (canvasState.lastFrame ? { t: canvasState.lastFrame.vehicle.t, obstacles: canvasState.lastFrame.scene.obstacles } : null),
    // Ours: the robot's occupancy grid as the "What the robot saw" layer draws it
    // ({cell, occupied, free, unknown, discs}: cell counts and the confirmed discs), or null
    // when the layer draws nothing (no laser grid, the layer off, or no plan on screen).
    seen: () => {
      const g = canvasState.lastFrame ? canvasState.lastFrame.seen : null;
      return g ? { cell: g.cell, occupied: g.occupied.length / 2, free: g.free.length / 2, unknown: g.unknown.length / 2, discs: g.discs.length / 3 } : null;
    },
    // Ours: the LiDAR tracker's tracks as drawn at the robot's moment
    // ([{center, velocity, radius, known}]), or null when none are drawn.
    tracks: () => {
      const v = canvasState.lastFrame ? canvasState.lastFrame.vehicle : null;
      if (!v || !v.tracks) return null;
      const tr = v.tracks.tracks; const out = [];
      for (let i = 0; i + 5 < tr.length; i += 6) out.push({ center: [tr[i], tr[i + 1]], velocity: [tr[i + 2], tr[i + 3]], radius: tr[i + 4], known: tr[i + 5] > 0 });
      return out;
    },
    // The key's entries in words, as drawn under the map (and into Save PNG).
    key: () => (canvasState.lastFrame ? keyLabels(keyInfo(canvasState.lastFrame, heatOk())) : []),
    // Client x of path index i on the charts (for tests that hover like a user).
    chartX: (i) => {
      if (!Number.isInteger(i) || i < 0) throw new Error(`chartX: expected a path index (a whole number from 0), got ${shown(i)}`);
      return chartsObject()?.clientX(i) ?? null;
    },
    // The layout of the last Save PNG picture: {width, height, dpr, sceneHeight, keyTop,
    // keyHeight, keyItems, lines} (CSS px but width/height, which are device px).
    lastExport: () => canvasState.lastExport ?? null,
    // The heat map as painted (RGBA of the worker's bitmap) at the given cells [[i, j], ...],
    // with its size and colour scale, for checking it against the native sampler.
    heatPixels: (cells) => heatPixels(cells),
    // Ours: the revealed point prediction as drawn on the map ({mark, target, label}) or null,
    // and this session's prediction tally {right, total}.
    predictionMark: () => (canvasState.lastFrame ? canvasState.lastFrame.prediction ?? null : null),
  };
}

// The page around the map: its repaints and timings, the worker pipeline, playback and
// recording, the lessons, the offline copy and the language.
function pageCalls(app) {
  return {
    // Ours: the last playback video recorded with Record, `{type, size,
    // seconds}`, or null.
    lastRecording: () => lastRecording(),
    // The last repaints: {version, path, heat, rrt, segments, ghostSegments}, each the version
    // of what was drawn; `segments` / `ghostSegments` (ours): the segments stroked of
    // the path / of the Compare ghosts and the yardstick, distinct ones only.
    renders: () => renderLog.slice(),
    // Per result: {plan, field, draw, latency (input to repainted picture), dragging} in ms.
    timings: () => results.timings.slice(),
    // The worker pipeline: restarts (superseded or cancelled jobs) and dropped stale messages;
    // ours: `fieldRestarts` of the field worker, `deferred`: plans not started while
    // a drag moved (the last plan was slow), `sync` = {edits, loads, id}: how many scene
    // messages to the workers were edits and how many the whole scene.
    pipeline: () => ({ restarts: stats().restarts, fieldRestarts: stats().fieldRestarts, deferred: stats().deferred, sync: syncStats(), dropped: results.dropped, version: model.version,
      resultVersion: results.resultVersion, heatVersion: results.heatVersion, heat: results.heatInfo ?? null }),
    // Playback: the robot's path index and whether it is playing.
    playback: () => ({ index: robot.index, playing: robot.playing }),
    // The lesson on screen ({name, index, done}) or null, and the lessons with their steps.
    lesson: () => (app.lessons() ? app.lessons().active() : null),
    lessons: () => (app.lessons() ? app.lessons().list() : []),
    tally: () => tally(),
    // Ours: the offline copy: `{controlled, version, updateReady}` (served by the
    // service worker; the version of the files it keeps; whether a newer one waits).
    offline: () => offlineState(),
    // Ours: the page's language ({locale: 'en' | 'zh-Hans' | 'es', missing: the
    // English source strings asked for on this page that its locale file does not translate}).
    language: () => ({ locale: locale(), missing: missingStrings() }),
  };
}

// The heat map as painted (RGBA of the worker's bitmap) at cells [[i, j], ...], with its size
// and colour scale; `null` for a cell beyond the map.
function heatPixels(cells) {
  const cell = (c) => Array.isArray(c) && c.length === 2 && c.every((v) => Number.isInteger(v) && v >= 0);
  if (!Array.isArray(cells) || !cells.every(cell)) {
    throw new Error(`heatPixels: expected a list of cells [[i, j], ...] (whole numbers from 0), got ${shown(cells)}`);
  }
  if (!heatOk()) return null;
  const { width, height } = results.heat;
  const c = new OffscreenCanvas(width, height);
  const g = c.getContext('2d');
  g.drawImage(results.heat, 0, 0);
  const d = g.getImageData(0, 0, width, height).data;
  return { nx: width, ny: height, min: results.legend.min, max: results.legend.max,
    kind: heatKind(), pixels: cells.map(([i, j]) => (i < width && j < height ? Array.from(d.subarray(4 * (j * width + i), 4 * (j * width + i) + 4)) : null)) };
}
