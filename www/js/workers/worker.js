// A planning worker: owns a wasm World, plans, paints the heat map from Rust into an
// OffscreenCanvas and runs RRT, so the page's main thread only takes input and paints. The
// page runs two of them: the plan worker (plan, compare, yardstick, forces,
// RRT) and the field worker (heat map, contours, arrows), so on two cores the field and the
// plan of an edit are computed at the same time.
//
// Protocol (every message is a plain object with a `type`):
//   main -> worker  {type: 'init', module, role}      the compiled WebAssembly.Module; role
//                                                      'plan' or 'field'
//                   {type: 'job', seq, version, scene, toggles, wants}
//                     scene: {id, text} (the whole scene) or {id, edits: [{op, args}]} (the
//                     World edits since the scene this worker holds: sync.js)
//                   {type: 'trials', tag, kind, fields, seed, densities, from, to}   (sweep workers:
//                     trials from..to, answered {type: 'trials', tag, from, to, flat})
//   worker -> main  {type: 'ready'} | {type: 'fatal', message}
//                   {type: 'field', seq, version, key, bitmap, min, max, contours, arrows, ms}
//                   {type: 'splitFields', seq, version, key, maps: {kind: {bitmap, min, max}}}
//                   {type: 'result', seq, version, result, compare, shortest, shortestResult,
//                    force, profile: {stride, u, f}, ms}
//                   {type: 'rrt', seq, version, rrt}
//                   {type: 'seen', seq, version, seen}   ours: the occupancy grid the robot's
//                     laser built along the plan's path (World.seenMap), when `wants.seen`
//                   {type: 'error', seq, version, message, lane}
//                   {type: 'resync', seq}   the edits did not apply: send the scene text
//                   {type: 'done', seq}
// A job is one complete description of what the page shows of one lane; the plan worker
// caches the plan per scene and toggles so a playback frame (same scene, new field target)
// plans nothing. Cancelling is the page's business: it terminates a worker and starts a new one.
import init, { World, Sweep, decimatePath, flatLayout } from '../../pkg/apf.js';
import { targetsFor } from '../util.js';
import { makeReader } from '../flat.js';

const PROFILE_POINTS = 2000; // chart points along a path (every k-th point of a longer one)
const DISPLAY_MIN = 6000; // a path of more points gets decimated display indices
const DISPLAY_PIXELS = 2000; // tolerance: the scene's larger side over this (half a pixel at 1000 px)

let world = null;
let read = null; // flat.js's reader of planFlat() results (one array per plan)
let role = 'plan';
let sceneId = -1; // the sync.js log entry this worker's scene is as of (-1: none)
let meta = null; // { goal, bounds } of the scene
let planKey = null;
let cached = null; // { result, compare, shortest, shortestResult, planMs }
let heat = null; // { canvas, ctx }
let lastSplit = { paint: 0, bitmap: 0 }; // ms of the last field: Rust paint, bitmap transfer

const post = (msg, transfer = []) => /** @type {any} */ (self).postMessage(msg, transfer);
const message = (e) => (e instanceof Error ? e.message : String(e));

class Resync extends Error {}

// Bring this worker's World to the page's scene: the whole text, or the page's edits replayed
// through the same validating World methods (so the scene is the same to the bit).
function syncScene(scene) {
  if (scene.id === sceneId && world) return;
  if (typeof scene.text === 'string') {
    if (world) world.loadScenario(scene.text); else world = new World(scene.text);
    const s = JSON.parse(scene.text);
    meta = { goal: s.goal, bounds: s.bounds };
  } else {
    if (!world || !meta) throw new Resync('no scene to apply the edits to');
    try {
      for (const e of scene.edits) {
        world[e.op](...e.args);
        if (e.op === 'setGoal') meta.goal = [e.args[0], e.args[1]];
      }
    } catch (e) {
      sceneId = -1;
      throw new Resync(message(e));
    }
  }
  sceneId = scene.id;
  planKey = null;
}

function paintField(job, f) {
  if (!heat) {
    const canvas = new OffscreenCanvas(f.nx, f.ny);
    heat = { canvas, ctx: canvas.getContext('2d') };
  }
  const t0 = performance.now();
  // Ours: a moving scene's field at the robot's moment during playback (0: as edited).
  world.setFieldTime(f.t ?? 0);
  const scale = world.paintField(heat.ctx, f.nx, f.ny, f.kind, f.tx, f.ty, f.scaleMin, f.scaleMax);
  const contours = f.contours > 0 ? world.contours(f.contourNx, f.contourNy, f.kind, f.contours, f.tx, f.ty) : null;
  const t1 = performance.now();
  const bitmap = heat.canvas.transferToImageBitmap();
  const ms = performance.now() - t0;
  lastSplit = { paint: t1 - t0, bitmap: performance.now() - t1 };
  post({ type: 'field', seq: job.seq, version: job.version, key: f.key, bitmap, min: scale.min, max: scale.max,
    contours, nx: f.nx, ny: f.ny, ms, paint: lastSplit.paint, bitmapMs: lastSplit.bitmap }, contours ? [bitmap, contours.buffer] : [bitmap]);
}

function plan(job) {
  const key = `${JSON.stringify(job.toggles)}|${job.wants.compare.join(',')}|${job.wants.shortest}|${job.wants.restYardstick || 0}`;
  if (key === planKey && cached) return cached;
  const t0 = performance.now();
  world.setToggles(job.toggles);
  // Ours: a scene beyond the live yardstick's size gets it once the pointer rests.
  const result = read(world.planFlat(job.wants.restYardstick || undefined));
  const compare = {};
  // A planner that cannot run this scene (ours with moving obstacles, say) is left out of
  // the comparison with its reason instead of failing the whole job.
  const skipped = {};
  for (const name of job.wants.compare) {
    try { compare[name] = read(world.planWithFlat(name)); } catch (e) { skipped[name] = message(e); }
  }
  let shortest = null;
  let shortestResult = null;
  if (job.wants.shortest) {
    try {
      shortest = world.shortestPath();
      shortestResult = read(world.planWithFlat('shortest'));
    } catch (e) {
      shortest = null; // a scene beyond the exact search's size: no yardstick drawn
      skipped.shortest = message(e);
    }
  }
  cached = { result, compare, skipped, shortest, shortestResult, planMs: performance.now() - t0, profile: profileOf(result, job.toggles) };
  planKey = key;
  return cached;
}

// Potential and |F| along the path for the charts, each point toward its own target (the goal
// or the active sub-goal), at most PROFILE_POINTS points.
function profileOf(result, toggles) {
  const n = result.path.length >> 1;
  const stride = Math.max(1, Math.ceil(n / PROFILE_POINTS));
  const m = Math.ceil(n / stride);
  const goal = meta.goal;
  const all = targetsFor(result.events, n, goal);
  const pts = new Float64Array(2 * m);
  const tgs = new Float64Array(2 * m);
  for (let k = 0; k < m; k++) {
    const i = k * stride;
    pts[2 * k] = result.path[2 * i]; pts[2 * k + 1] = result.path[2 * i + 1];
    tgs[2 * k] = all[2 * i]; tgs[2 * k + 1] = all[2 * i + 1];
  }
  const kind = toggles.bounded ? 'bounded' : toggles.field ? 'improved' : 'traditional';
  const flat = world.profile(pts, kind, tgs);
  const u = new Float64Array(m); const f = new Float64Array(m);
  for (let k = 0; k < m; k++) { u[k] = flat[2 * k]; f[k] = flat[2 * k + 1]; }
  return { stride, u, f };
}

function runJob(job) {
  const t0 = performance.now();
  try {
    syncScene(job.scene);
    const tLoad = performance.now() - t0;
    if (role === 'field') fieldJob(job);
    else planJob(job, t0, tLoad);
  } catch (e) {
    if (e instanceof Resync) post({ type: 'resync', seq: job.seq, message: e.message });
    else post({ type: 'error', seq: job.seq, version: job.version, message: message(e), lane: role });
  }
  post({ type: 'done', seq: job.seq });
}

// Ours: the split view's heat maps, one per field kind its planners use (toward
// the goal, each on its own colour scale), at a smaller size than the main map's.
const splitCanvases = new Map();
function paintSplitFields(job, sf) {
  const maps = {};
  const transfer = [];
  world.setFieldTime(sf.t ?? 0);
  for (const kind of sf.kinds) {
    let c = splitCanvases.get(kind);
    if (!c || c.canvas.width !== sf.nx || c.canvas.height !== sf.ny) {
      const canvas = new OffscreenCanvas(sf.nx, sf.ny);
      c = { canvas, ctx: canvas.getContext('2d') };
      splitCanvases.set(kind, c);
    }
    const scale = world.paintField(c.ctx, sf.nx, sf.ny, kind, undefined, undefined, undefined, undefined);
    const bitmap = c.canvas.transferToImageBitmap();
    maps[kind] = { bitmap, min: scale.min, max: scale.max };
    transfer.push(bitmap);
  }
  post({ type: 'splitFields', seq: job.seq, version: job.version, key: sf.key, maps }, transfer);
}

// The field worker's part: the heat map (and contours), then the force arrows.
function fieldJob(job) {
  const w = job.wants;
  if (w.field) paintField(job, w.field);
  if (w.splitFields) paintSplitFields(job, w.splitFields);
  if (w.arrows) {
    const a = w.arrows;
    const f = world.sampleField(a.nx, a.ny, a.kind, a.tx, a.ty);
    const force = f.force;
    f.free();
    post({ type: 'arrows', seq: job.seq, version: job.version, arrows: { nx: a.nx, ny: a.ny, force } }, [force.buffer]);
  }
}

// The plan worker's part: the plan, the comparison, the yardstick, the forces at the robot,
// then RRT.
function planJob(job, t0, tLoad) {
  const w = job.wants;
  const p = plan(job);
  const force = w.force ? world.forceAt(w.force.x, w.force.y, w.force.kind, w.force.tx, w.force.ty) : null;
  // Paths cross by transfer (no copy on the main thread, which matters for a million-step
  // path); the worker keeps its own copy in the cache for playback frames.
  const transfer = [];
  // While a drag moves (`wants.full` false) a path of more than DISPLAY_MIN points crosses as
  // its display decimation only: the points drawn, with the step arriving at each and its
  // time, and `decimated`, the index of each in the full path. The full
  // path follows once the pointer rests, for playback, CSV and the hook.
  // The compare planners' long paths are only drawn as ghosts: decimated unless the split
  // view plays them step by step (`wants.compareFull`).
  const give = (r, full = w.full !== false) => {
    if (!r) return r;
    const times = r.times || new Float64Array(0);
    let display = null;
    if ((r.path.length >> 1) > DISPLAY_MIN) {
      const b = meta.bounds;
      const tolerance = Math.max(b[2] - b[0], b[3] - b[1]) / DISPLAY_PIXELS;
      const keep = Uint32Array.from((r.events || []).map((e) => e.step).filter((k) => Number.isInteger(k) && k >= 0));
      display = decimatePath(r.path, keep, tolerance);
      transfer.push(display.buffer);
    }
    let out;
    if (display && !full) {
      const m = display.length;
      const path = new Float64Array(2 * m); const steps = new Float64Array(Math.max(0, m - 1)); const t = new Float64Array(times.length ? m : 0);
      for (let q = 0; q < m; q++) {
        const i = display[q];
        path[2 * q] = r.path[2 * i]; path[2 * q + 1] = r.path[2 * i + 1];
        if (q > 0) steps[q - 1] = r.steps[i - 1];
        if (t.length) t[q] = times[i];
      }
      out = { ...r, path, steps, times: t, decimated: display };
    } else {
      out = { ...r, path: r.path.slice(), steps: r.steps.slice(), times: times.slice(), ...(display ? { display } : {}) };
    }
    transfer.push(out.path.buffer, out.steps.buffer, out.times.buffer);
    return out;
  };
  const compare = {};
  for (const [name, r] of Object.entries(p.compare)) compare[name] = give(r, w.full !== false && w.compareFull === true);
  post({ type: 'result', seq: job.seq, version: job.version, result: give(p.result), compare, skipped: p.skipped,
    shortest: p.shortest, shortestResult: give(p.shortestResult), force, forceIndex: w.force ? w.force.index : -1,
    profile: p.profile,
    ms: { plan: p.planMs, load: tLoad, worker: performance.now() - t0 } }, transfer);
  // Ours: the grid the laser built along the whole path, replayed scan by scan; seconds for a
  // long run with a fine grid, so here and not on the page's main thread. Once per plan.
  if (w.seen) {
    if (p.seen === undefined) {
      const r = p.result;
      try { p.seen = world.seenMap(r.path, r.times && r.times.length ? r.times : undefined); } catch { p.seen = null; }
    }
    post({ type: 'seen', seq: job.seq, version: job.version, seen: p.seen });
  }
  if (w.rrtSeed !== null && w.rrtSeed !== undefined) {
    let rrt = null;
    try {
      const out = world.planRrt(w.rrtSeed, true);
      rrt = { result: out.result, tree: out.tree };
    } catch (e) {
      rrt = { error: message(e) };
    }
    post({ type: 'rrt', seq: job.seq, version: job.version, rrt });
  }
}

// Ours: one chunk of a sweep for the page's pool of sweep workers: trials
// `from..to` as numbers (the page puts the chunks back in order, so the rows are one worker's).
let poolSweep = null; // {key, sweep}: the sweep these chunks belong to
function runTrials(m) {
  try {
    const key = JSON.stringify([m.kind, m.fields, m.seed, m.densities]);
    if (!poolSweep || poolSweep.key !== key) {
      if (poolSweep) poolSweep.sweep.free();
      poolSweep = { key, sweep: new Sweep(m.kind, m.fields, m.seed, m.densities ? Float64Array.from(m.densities) : undefined) };
    }
    const flat = poolSweep.sweep.runTrials(m.from, m.to);
    post({ type: 'trials', tag: m.tag, from: m.from, to: m.to, flat }, [flat.buffer]);
  } catch (e) {
    post({ type: 'error', message: message(e) });
  }
}

self.onmessage = async (ev) => {
  const m = ev.data;
  if (m.type === 'init') {
    try {
      await init({ module_or_path: m.module });
      role = m.role === 'field' ? 'field' : 'plan';
      read = makeReader(flatLayout());
      post({ type: 'ready' });
    } catch (e) {
      post({ type: 'fatal', message: `the planning worker could not start WebAssembly: ${message(e)}` });
    }
  } else if (m.type === 'job') {
    runJob(m);
  } else if (m.type === 'trials') {
    runTrials(m);
  }
};
