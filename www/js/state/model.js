// The scene model and the view settings: the one place that owns them.
//
// - `model`: the edited scene's wasm World (validation only, it never plans), the scene,
//   parameters and toggles as last read from it, the scene `version` (bumped by every change
//   that can alter the plan), the selection, the lesson mark and the loaded scenario's key.
//   Written by the edit functions below, `select()` (the selection) and app.js's
//   `changed()`; read by every module. What happened is announced on events.js's bus.
// - `ui`: what is shown (layers, heat field, shared scale, compare) and the editing tool.
// - `registry`: the planners' presets and the toggles, read from the wasm module at start.
import { tryEdit } from '../dom.js';
import { cornerCount } from '../canvas/shapes.js';
import { rgba } from '../canvas/palette.js';
import { tl, en } from '../i18n.js';

export const model = {
  world: null,
  scene: null,
  params: null,
  // The first screen opens in Traditional on S3, where traditional stalls: break it, then fix it.
  /** @type {Record<string, boolean>} every toggle by name (the paper's three and ours) */
  improvements: { field: false, subgoal: false, adaptive: false },
  version: 0,
  selected: null,
  scenarioKey: 's3_u_trap.json',
  scenarioNames: {},
  inputAt: 0,
  mark: null, // a lesson's target spot {at, r}
  prediction: null, // ours: a revealed point prediction {mark: [x, y], target: [x, y] | null, label}
};

export const ui = {
  rrtGrow: 1, // ours: the fraction of RRT's tree drawn, in the order it grew
  hidePlan: false, // ours: a lesson's prediction is pending, so the run is hidden
  predictPoint: null, // ours: a lesson takes the next map click as a prediction
  layers: { heat: true, contours: false, arrows: false, influence: true, cspace: false, path: true, events: true, rrt: false, shortest: true, legend: true, seen: true },
  zoom: null, // ours: the map's zoom {k, c: [x, y]} (k times the fitted scale, c at the centre), or null: fitted
  sharedScale: null, // {min, max}: the heat-map scale kept across fields, or null (each field its own)
  heatField: 'auto',
  compareOn: false,
  split: false, // ours: one map per planner, side by side, in the map's place
  splitSync: 'step', // ours: the split maps show the same step, or the same time
  tool: 'move',
};

export const registry = { presets: {}, toggles: [] };

// The selection (`{kind: 'start' | 'goal'}`, `{kind: 'obstacle', index}` or null): set here
// only, whichever module the user selected through.
export function select(sel) {
  model.selected = sel;
}

// Ghost colours of the compare view (the legend in the Compare panel uses the same words).
// Each ghost has its own dash pattern too, so the paths stay apart without colour vision.
// The planners' names as the page says them (in prose, the key and the tables; the CLI's and
// the hook's names stay as they are). A mix of toggles keeps its own name.
const PLANNER_WORDS = { traditional: en('traditional'), improved: en('improved'), robust: en('robust'), guided: en('guided'), shortest: en('shortest') };
export const plannerName = (name) => (PLANNER_WORDS[name] ? tl(PLANNER_WORDS[name]) : name);

/** @type {[string, string, number[]][]} each planner's name, colour and dash pattern */
export const GHOSTS = [
  ['traditional', rgba('traditional', 0.9), [10, 5]],
  ['improved', rgba('improved', 0.9), [2, 4]],
  ['robust', rgba('robust', 0.9), [12, 4, 2, 4]],
  ['guided', rgba('guided', 0.9), [6, 3, 6, 9]],
];

// Scenes up to this many obstacles get the live yardstick (the exact shortest path), and up to
// 8 corners per obstacle on average (ours: a map's polygons have thousands).
export const LIVE_YARDSTICK = 400;
export const liveYardstick = (scene) => scene.obstacles.length <= LIVE_YARDSTICK
  && cornerCount(scene.obstacles) <= 8 * LIVE_YARDSTICK;

// Ours: a larger scene gets its yardstick once the pointer rests (not while a drag
// moves), up to the automatic yardstick's 1000 obstacles and REST_CORNERS corners: a 500-wall
// house (2000 corners, about 2 s native) has its ratio; a city map of 5000 corners, whose
// search can take a minute, is left to `apf plan --planner shortest`.
export const REST_YARDSTICK = 1000;
export const REST_CORNERS = 4000;
export const restYardstick = (scene) => !liveYardstick(scene) && scene.obstacles.length <= REST_YARDSTICK
  && cornerCount(scene.obstacles) <= REST_CORNERS;

export const stampInput = () => { model.inputAt = performance.now(); };

// An edit of the model World, stamped with the input time (see dom.js `tryEdit`).
// `near`: the control's element, after which the message is shown too.
export const edit = (what, fn, near = null) => tryEdit(what, fn, stampInput, near);

export function fieldKind() {
  return kindOf(model.improvements);
}

// The field kind a set of toggles plans on (the heat map of that planner).
export const kindOf = (t) => (t && t.bounded ? 'bounded' : t && t.field ? 'improved' : 'traditional');

export function heatKind() {
  return ui.heatField === 'auto' ? fieldKind() : ui.heatField;
}

// Cells of a grid over the bounds with `cells` along the longer side.
export function gridSize(cells) {
  const [x0, y0, x1, y1] = model.scene.bounds;
  const w = x1 - x0; const h = y1 - y0;
  return w >= h ? [cells, Math.max(1, Math.round(cells * h / w))] : [Math.max(1, Math.round(cells * w / h)), cells];
}

// Every toggle (the paper's three and ours) as booleans; unknown keys are dropped.
export function fullToggles(imp) {
  /** @type {Record<string, boolean>} */
  const out = {};
  for (const t of registry.toggles) out[t.name] = !!(imp && imp[t.name]);
  return out;
}

// Whether any obstacle of the scene moves (ours, the vehicle).
export const sceneMoves = () => model.scene.obstacles.some((o) => (o.velocity && (o.velocity[0] || o.velocity[1])) || (o.trajectory && o.trajectory.keyframes.length > 1));
