// Pointer, touch and keyboard editing of the map: owns the drag in progress (what is dragged,
// its offset, the move waiting to be applied). Every edit goes through the model World
// (`edit`) and then `app.changed()`; `app` (given to setupInput) also repaints and updates
// the selection box.
import { gap, anchorOf, rings } from '../canvas/shapes.js';
import { draft, DRAW_TOOLS, TURN_STEP, SCALE_STEP, defaultShape, draftShape, handleAt, dragHandle, turned, scaled } from '../canvas/draw.js';
import { $, fmt } from '../dom.js';
import { tl, en } from '../i18n.js';
import { model, ui, edit, select } from '../state/model.js';
import { canvasState } from '../canvas/render.js';
import { zoomAbout, panBy } from '../canvas/view.js';
import { robot, seek } from '../state/playback.js';
import { accepting } from '../workers/pipeline.js';
import { results, resultOk } from '../state/results.js';

const REFINE_MS = 60; // the coarse drag-time field is refined this long after the last move

let drag = null;
let refineTimer = 0;
let frameQueued = false;
let app = null;

export const dragState = () => drag;
// The heat map is coarse while a drag is moving (refined REFINE_MS after the last move).
export const dragMoving = () => !!drag && performance.now() - drag.movedAt < REFINE_MS;

// The view of a map surface: the map's, or a split map's own (ours).
const viewOf = (c) => (c && c.apfView) || canvasState.view;

function eventWorld(ev, c = $('scene')) {
  const rect = c.getBoundingClientRect();
  return viewOf(c).toWorld(ev.clientX - rect.left, ev.clientY - rect.top);
}

export function hitTest([x, y], pointerType = 'mouse', view = canvasState.view) {
  // 9 CSS px around a target for a mouse, 22 for a finger (a 44 px wide target, WCAG 2.5.5).
  const tol = (pointerType === 'mouse' || pointerType === 'pen' ? 9 : 22) / view.scale;
  // Start and goal: the nearer of the two within reach.
  const dStart = Math.hypot(model.scene.start[0] - x, model.scene.start[1] - y);
  const dGoal = Math.hypot(model.scene.goal[0] - x, model.scene.goal[1] - y);
  let handle = null;
  let handleGap = Infinity;
  if (dStart <= tol) { handle = { kind: 'start' }; handleGap = dStart; }
  if (dGoal <= tol && dGoal < handleGap) { handle = { kind: 'goal' }; handleGap = dGoal; }
  // Obstacles where they are drawn (a moving scene shows them at the robot's moment): the
  // nearest one whose disc (plus the tolerance) holds the point, by distance to its surface,
  // so a tap on an obstacle's centre never grabs a neighbour whose rim is also in reach.
  const drawn = canvasState.lastFrame ? canvasState.lastFrame.scene.obstacles : model.scene.obstacles;
  let best = null;
  let bestGap = Infinity;
  for (let i = 0; i < drawn.length; i++) {
    const o = drawn[i];
    const g = gap(o, x, y);
    if (g <= tol && g < bestGap) { best = i; bestGap = g; }
  }
  // Start and goal (small point handles) come first, the nearer of the two.
  if (handle) return handle;
  if (best !== null) return { kind: 'obstacle', index: best };
  return null;
}

// Ours: the handle of the selected shape within reach of `p` (turn, size, a wall's
// end), or null.
export function handleHit(p, pointerType = 'mouse', view = canvasState.view) {
  const sel = model.selected;
  if (!sel || sel.kind !== 'obstacle' || sel.index >= model.scene.obstacles.length || ui.tool === 'delete') return null;
  const shape = model.scene.obstacles[sel.index];
  if (!rings(shape)) return null;
  const reach = (pointerType === 'mouse' || pointerType === 'pen' ? 9 : 22) / view.scale;
  const h = handleAt(shape, p, view.scale, reach);
  return h ? { index: sel.index, handle: h, shape } : null;
}

// Ours: the point of the path on screen nearest `[x, y]` within the same
// reach as hitTest (9 CSS px for a mouse, 22 for a finger), or -1.
export function pathHit([x, y], pointerType = 'mouse', view = canvasState.view) {
  const lf = canvasState.lastFrame;
  if (!resultOk() || !lf || !lf.layers.path) return -1;
  const reach = (pointerType === 'mouse' || pointerType === 'pen' ? 9 : 22) / view.scale;
  const path = results.result.path;
  let best = -1;
  let gap = reach;
  for (let i = 0; i < path.length >> 1; i++) {
    const d = Math.hypot(path[2 * i] - x, path[2 * i + 1] - y);
    if (d <= gap) { best = i; gap = d; }
  }
  return best;
}

function moveSelected(kind, index, p, d = null) {
  if (kind === 'handle') return edit(`Obstacle ${index + 1} shape`, () => model.world.setShape(index, dragHandle(d.shape, d.handle, p, viewOf(d.surface).scale)));
  if (kind === 'start') return edit(en('Start'), () => model.world.setStart(p[0], p[1]));
  if (kind === 'goal') return edit(en('Goal'), () => model.world.setGoal(p[0], p[1]));
  return edit(`Obstacle ${index + 1}`, () => model.world.moveObstacle(index, p[0], p[1]));
}

// Paused in a moving scene: stay at the robot's moment, so the dragged obstacle stays put.
const keepMoment = () => !!(canvasState.lastFrame && canvasState.lastFrame.vehicle.moving && !robot.playing && robot.index > 0);

// Apply the latest move of the drag (the moves in between coalesce while the worker is busy).
export function applyDrag() {
  const d = drag;
  if (!d || !d.pending) return;
  const p = d.pending;
  d.pending = null;
  model.inputAt = d.pendingAt;
  d.movedAt = performance.now();
  if (moveSelected(d.kind, d.index, [p[0] - d.offset[0], p[1] - d.offset[1]], d)) app.changed({ keepPlayback: keepMoment() });
  // Refine the coarse drag-time field once the pointer rests.
  clearTimeout(refineTimer);
  refineTimer = setTimeout(() => { if (drag) app.repaintField(); }, REFINE_MS + 2);
}

let renderQueued = false;
function queueRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => { renderQueued = false; app.render(); });
}

function queueFrame() {
  if (frameQueued) return;
  frameQueued = true;
  requestAnimationFrame(() => { frameQueued = false; applyDrag(); });
}

function addObstacleAt(p) {
  let index = -1;
  if (edit(en('Add obstacle'), () => { index = model.world.addObstacle(p[0], p[1], 0.5); })) {
    select({ kind: 'obstacle', index });
    app.changed();
  }
}

function deleteObstacle(index) {
  if (edit(en('Delete obstacle'), () => model.world.removeObstacle(index))) {
    select(null);
    app.changed();
  }
}

// Ours: add a drawn shape and select it; a refused one (crossing edges, outside
// the limits, over the start) changes nothing and the message line says why.
function addShape(o, what) {
  let index = -1;
  if (edit(what, () => { index = model.world.addShape(o); })) {
    select({ kind: 'obstacle', index });
    app.changed();
    return true;
  }
  return false;
}

// Replace obstacle `index` by `o` (turned, scaled, resized), one undo step per `undoKey` run.
export function reshape(index, o, undoKey = null) {
  if (edit(`Obstacle ${index + 1} shape`, () => model.world.setShape(index, o))) { app.changed({ undoKey }); return true; }
  return false;
}

const DRAFT_WORDS = { wall: en('Draw wall'), box: en('Draw box'), polygon: en('Draw polygon') };

// Close the polygon being drawn (Enter, a double-click, a click on its first vertex).
function closePolygon() {
  const d = draft.current;
  if (!d || d.kind !== 'polygon') return false;
  const s = draftShape({ ...d, hover: null });
  if (!s) { sayDraft(); return true; }
  if (addShape(s, DRAFT_WORDS.polygon)) draft.current = null; // refused: the corners stay to fix
  app.render();
  return true;
}

// The selection line tells how far a polygon is (aria-live: a screen reader hears it too).
function sayDraft() {
  const d = draft.current;
  if (!d || d.kind !== 'polygon') return;
  const n = d.points.length;
  const corners = n === 1 ? tl('polygon: 1 corner') : tl('polygon: {n} corners', { n });
  const next = n < 3 ? tl('click at least three') : tl('click more, or double-click, Enter or a click on the first corner closes it');
  $('selection').textContent = `${corners}; ${next}; ${tl('Backspace takes one back, Escape stops')}`;
}

export const cancelDraft = () => { const had = !!draft.current; draft.current = null; if (had) app.render(); return had; };

function resize(index, r, undoKey = null) {
  if (edit(`Obstacle ${index + 1} radius`, () => model.world.resizeObstacle(index, r))) { app.changed({ undoKey }); return true; }
  return false;
}

export function setupInput(appApi) {
  app = appApi;
  attachInput($('scene'));
}

// Every way of editing the map on surface `c`: the map itself, or one of the split maps
// (ours: they share the scene, so an edit on any of them is an edit of all).
export function attachInput(c) {
  // Touch: a finger on empty map scrolls the page (touch-action: pan-x pan-y); on a start, goal
  // or obstacle it drags it (the touchstart is claimed so the page does not scroll). Two
  // fingers resize the selected obstacle (pinch). Ours: a drag on empty map with the mouse
  // pans a zoomed map (`pan`); two fingers without a selected obstacle zoom about their
  // midpoint and pan with it (`twoFinger`).
  const g = { c, touches: new Map(), pinch: null, pan: null, twoFinger: null };
  c.addEventListener('touchstart', (ev) => claimTouch(g, ev), { passive: false });
  c.addEventListener('pointerdown', (ev) => onPointerDown(g, ev));
  c.addEventListener('pointermove', (ev) => onPointerMove(g, ev));
  c.addEventListener('pointerup', (ev) => onPointerEnd(g, ev));
  c.addEventListener('pointercancel', (ev) => onPointerEnd(g, ev));
  c.addEventListener('dblclick', (ev) => onDoubleClick(c, ev));
  c.addEventListener('wheel', (ev) => onWheel(c, ev), { passive: false });
  c.addEventListener('keydown', (ev) => onKey(ev));
}

// A drawing tool takes every touch on the map (ours); so do the shape's handles, the start,
// the goal and the obstacles.
function claimTouch(g, ev) {
  const at = eventWorld(ev.touches[0], g.c);
  const view = viewOf(g.c);
  const claim = ev.touches.length > 1 || DRAW_TOOLS.includes(ui.tool) || !!handleHit(at, 'touch', view) || !!hitTest(at, 'touch', view);
  if (claim && ev.cancelable) ev.preventDefault();
}

/** @type {(pair: number[][]) => number} two fingers' distance apart (px) */
const spread = ([a, b]) => Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1]));
/** @type {(pair: number[][]) => number[]} the point half-way between two fingers */
const midpoint = ([a, b]) => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];

// A second finger down: a pinch of the selected obstacle, or (none selected) a two-finger
// zoom and pan; true when it started one.
function startTwoFingers(g, ev) {
  if (g.touches.size !== 2) return false;
  const pair = [...g.touches.values()];
  const sel = model.selected;
  drag = null;
  if (sel && sel.kind === 'obstacle') {
    draft.current = null;
    const o = model.scene.obstacles[sel.index];
    // A shape is scaled by the pinch (ours), a disc's radius follows it.
    g.pinch = { d0: spread(pair), r0: o.radius, index: sel.index, shape: rings(o) ? o : null };
  } else {
    g.twoFinger = { d: spread(pair), mid: midpoint(pair) };
  }
  g.c.setPointerCapture(ev.pointerId);
  return true;
}

function onPointerDown(g, ev) {
  const { c } = g;
  if (ev.pointerType === 'touch') {
    g.touches.set(ev.pointerId, [ev.clientX, ev.clientY]);
    if (startTwoFingers(g, ev)) return;
  }
  if (ev.button !== 0) return;
  c.focus({ preventScroll: true });
  const p = eventWorld(ev, c);
  // A lesson waiting for a predicted point takes this click (ours).
  if (ui.predictPoint) { const take = ui.predictPoint; ui.predictPoint = null; take(p); return; }
  const view = viewOf(c);
  // Ours: a selected shape's handles come first (turn, resize, a wall's ends).
  const grip = draft.current ? null : handleHit(p, ev.pointerType, view);
  if (grip) {
    drag = { kind: 'handle', ...grip, surface: c, offset: [0, 0], pending: null, movedAt: 0 };
    c.setPointerCapture(ev.pointerId);
    ev.preventDefault();
    app.render();
    return;
  }
  if (startDrawing(c, ev, p, view)) return;
  pressMap(g, ev, p, view);
}

// The drawing tools: a drag draws a wall or a box (a click places one), clicks place a
// polygon's corners; true when a drawing tool took the press.
function startDrawing(c, ev, p, view) {
  if (ui.tool === 'wall' || ui.tool === 'box') {
    draft.current = { kind: ui.tool, from: p, to: null, down: [ev.clientX, ev.clientY] };
    c.setPointerCapture(ev.pointerId);
    ev.preventDefault();
    return true;
  }
  if (ui.tool !== 'polygon') return false;
  if (!draft.current || draft.current.kind !== 'polygon') draft.current = { kind: 'polygon', points: [], hover: null };
  const d = draft.current;
  const reach = (ev.pointerType === 'mouse' || ev.pointerType === 'pen' ? 9 : 22) / view.scale;
  const near = (q) => Math.hypot(q[0] - p[0], q[1] - p[1]) <= reach;
  ev.preventDefault();
  if (d.points.length >= 3 && near(d.points[0])) { closePolygon(); return true; }
  // The second click of a double-click lands on the last corner: it closes, not adds.
  if (!d.points.length || !near(d.points[d.points.length - 1])) d.points.push(p);
  sayDraft();
  app.render();
  return true;
}

// A press with the move, add or delete tool: add or delete an obstacle, select what is under
// it and start dragging it, inspect a moment of the path, or start panning a zoomed map.
function pressMap(g, ev, p, view) {
  const { c } = g;
  const hit = hitTest(p, ev.pointerType, view);
  if (ui.tool === 'add' && !hit) { addObstacleAt(p); return; }
  if (ui.tool === 'delete') { if (hit && hit.kind === 'obstacle') deleteObstacle(hit.index); return; }
  select(hit);
  // A click on the path (away from the start, goal and obstacles) inspects that moment: the
  // robot goes there and the readout tells the forces, the step and the decision.
  if (!hit) {
    const i = pathHit(p, ev.pointerType, view);
    if (i >= 0) { seek(i); app.updateSelection(); app.render(); return; }
  }
  if (!hit && ev.pointerType === 'mouse' && ui.tool === 'move' && ui.zoom) {
    g.pan = { x: ev.clientX, y: ev.clientY };
    c.setPointerCapture(ev.pointerId);
  }
  if (hit) {
    drag = { ...hit, offset: grabOffset(hit, p), pending: null, movedAt: 0 };
    c.setPointerCapture(ev.pointerId);
    ev.preventDefault();
  }
  app.updateSelection();
  app.render();
}

// Where on the thing `hit` the pointer grabbed it. A moving obstacle is dragged where it is
// drawn; the scene keeps its position at t = 0.
function grabOffset(hit, p) {
  const lf = canvasState.lastFrame;
  const drawnAt = hit.kind === 'obstacle' && lf ? anchorOf(lf.scene.obstacles[hit.index]) : null;
  const at = hit.kind === 'obstacle' ? (drawnAt ?? anchorOf(model.scene.obstacles[hit.index])) : model.scene[hit.kind];
  const base = hit.kind === 'obstacle' ? anchorOf(model.scene.obstacles[hit.index]) : at;
  return [p[0] - at[0] + (at[0] - base[0]), p[1] - at[1] + (at[1] - base[1])];
}

// Two fingers moving: the pinch resizes (a disc) or scales (a shape); the two-finger gesture
// zooms and pans. True when a gesture took the move.
function moveGesture(g, ev) {
  if (g.touches.size < 2 || !(g.pinch || g.twoFinger)) return false;
  const pair = [...g.touches.values()];
  const { pinch } = g;
  if (pinch) {
    const k = Math.hypot(pair[0][0] - pair[1][0], pair[0][1] - pair[1][1]) / pinch.d0;
    const key = `pinch:${pinch.index}`;
    const done = pinch.shape ? reshape(pinch.index, scaled(pinch.shape, Math.round(k * 100) / 100), key) : resize(pinch.index, Math.round(Math.max(0.05, pinch.r0 * k) * 100) / 100, key);
    if (done) pinch.moved = true;
    return true;
  }
  const d = spread(pair);
  const mid = midpoint(pair);
  const rect = g.c.getBoundingClientRect();
  const view = viewOf(g.c);
  let z = zoomAbout(view, mid[0] - rect.left, mid[1] - rect.top, d / g.twoFinger.d);
  if (z) z = panBy(view, z, mid[0] - g.twoFinger.mid[0], mid[1] - g.twoFinger.mid[1]);
  g.twoFinger = { d, mid };
  setZoom(z);
  return true;
}

function onPointerMove(g, ev) {
  const { c } = g;
  if (g.touches.has(ev.pointerId)) g.touches.set(ev.pointerId, [ev.clientX, ev.clientY]);
  if (moveGesture(g, ev)) return;
  if (g.pan) {
    ui.zoom = panBy(viewOf(c), ui.zoom, ev.clientX - g.pan.x, ev.clientY - g.pan.y);
    g.pan = { x: ev.clientX, y: ev.clientY };
    app.render();
    return;
  }
  const d = draft.current;
  if (d) {
    if (d.kind === 'polygon') d.hover = eventWorld(ev, c); else if (c.hasPointerCapture(ev.pointerId)) d.to = eventWorld(ev, c);
    queueRender();
    return;
  }
  if (!drag) {
    const at = eventWorld(ev, c);
    c.style.cursor = DRAW_TOOLS.includes(ui.tool) ? 'crosshair' : handleHit(at, 'mouse', viewOf(c)) || hitTest(at, 'mouse', viewOf(c)) ? 'grab' : 'crosshair';
    return;
  }
  // The first move since the last applied one stamps the input time; while the worker is
  // busy the moves coalesce (latest wins) and are applied when it answers.
  if (!drag.pending) drag.pendingAt = performance.now();
  drag.pending = eventWorld(ev, c);
  if (accepting()) applyDrag(); else queueFrame();
}

const release = (c, ev) => { if (c.hasPointerCapture(ev.pointerId)) c.releasePointerCapture(ev.pointerId); };

function onPointerEnd(g, ev) {
  const { c } = g;
  g.touches.delete(ev.pointerId);
  if (g.pinch) { if (g.touches.size < 2) g.pinch = null; return; }
  if (g.twoFinger) { if (g.touches.size < 2) g.twoFinger = null; return; }
  if (g.pan) { g.pan = null; release(c, ev); return; }
  const d = draft.current;
  if (d && d.kind !== 'polygon') { endDrawing(c, ev, d); return; }
  if (!drag) return;
  if (drag.pending) applyDrag();
  drag = null;
  clearTimeout(refineTimer);
  release(c, ev);
  model.inputAt = performance.now();
  app.changed({ keepPlayback: keepMoment() }); // full-resolution field and the RRT that waits for the drag to end
}

// A wall or box drawn by a drag ends: it is added (a click with no drag places the tool's
// default shape there); a cancelled pointer adds nothing.
function endDrawing(c, ev, d) {
  draft.current = null;
  release(c, ev);
  if (ev.type === 'pointercancel') { app.render(); return; }
  const moved = Math.hypot(ev.clientX - d.down[0], ev.clientY - d.down[1]) >= 5;
  const shape = moved ? draftShape({ ...d, to: eventWorld(ev, c) }) : defaultShape(d.kind, d.from);
  if (!shape || !addShape(shape, DRAFT_WORDS[d.kind])) app.render();
}

function onDoubleClick(c, ev) {
  if (ui.tool === 'polygon') { closePolygon(); return; }
  if (DRAW_TOOLS.includes(ui.tool)) return;
  const p = eventWorld(ev, c);
  if (!hitTest(p, 'mouse', viewOf(c))) addObstacleAt(p);
}

function onWheel(c, ev) {
  const hit = hitTest(eventWorld(ev, c), 'mouse', viewOf(c));
  ev.preventDefault();
  // A box, wall or polygon is not resized by the wheel (its size is in the file): zoom.
  if (!hit || hit.kind !== 'obstacle' || rings(model.scene.obstacles[hit.index])) {
    // Ours: the wheel over the map (not over an obstacle) zooms about the pointer.
    const rect = c.getBoundingClientRect();
    setZoom(zoomAbout(viewOf(c), ev.clientX - rect.left, ev.clientY - rect.top, Math.exp(-ev.deltaY * 0.002)));
    return;
  }
  const o = model.scene.obstacles[hit.index];
  select(hit);
  resize(hit.index, Math.max(0, o.radius + (ev.deltaY < 0 ? 0.1 : -0.1)));
}

function onKey(ev) {
  const n = model.scene.obstacles.length;
  const sel = model.selected;
  const pick = (s) => { select(s); app.updateSelection(); app.render(); ev.preventDefault(); };
  // Ours: the polygon being drawn takes Enter (close), Backspace (take back the
  // last corner) and Escape (stop); with a drawing tool on, Enter places its default shape at
  // the centre of the view (then arrows move it, r turns it, + and - resize it).
  const dr = draft.current;
  if (dr && dr.kind === 'polygon' && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
    if (ev.key === 'Enter') { closePolygon(); ev.preventDefault(); return; }
    if (ev.key === 'Escape') { cancelDraft(); app.updateSelection(); ev.preventDefault(); return; }
    if (ev.key === 'Backspace' || ev.key === 'Delete') {
      dr.points.pop();
      if (!dr.points.length) { draft.current = null; app.updateSelection(); } else sayDraft();
      app.render();
      ev.preventDefault();
      return;
    }
  }
  if (ev.key === 'Enter' && DRAW_TOOLS.includes(ui.tool) && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
    const v = canvasState.view;
    addShape(defaultShape(ui.tool, v.toWorld(v.size[0] / 2, v.size[1] / 2)), DRAFT_WORDS[ui.tool]);
    ev.preventDefault();
    return;
  }
  if (ev.key === 'Escape') { pick(null); return; }
  if ((ev.key === 's' || ev.key === 'g') && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
    pick({ kind: ev.key === 's' ? 'start' : 'goal' });
    return;
  }
  if (ev.key === ']' || ev.key === '[') {
    if (!n) return;
    const cur = sel && sel.kind === 'obstacle' ? sel.index : -1;
    pick({ kind: 'obstacle', index: ev.key === ']' ? (cur + 1) % n : (cur - 1 + n) % n });
    return;
  }
  // Ours: + and - zoom about the map's centre (unless they resize the selected obstacle); 0
  // fits the whole map again.
  const obstacleSelected = sel && sel.kind === 'obstacle';
  if (!ev.ctrlKey && !ev.metaKey && !ev.altKey && (ev.key === '0' || (!obstacleSelected && ['+', '=', '-'].includes(ev.key)))) {
    const v = canvasState.view;
    setZoom(ev.key === '0' ? null : zoomAbout(v, v.size[0] / 2, v.size[1] / 2, ev.key === '-' ? 1 / 1.5 : 1.5));
    ev.preventDefault();
    return;
  }
  if (!sel) return;
  const d = ev.shiftKey ? 1 : 0.1;
  const moves = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
  if (moves[ev.key]) {
    const at = sel.kind === 'obstacle' ? anchorOf(model.scene.obstacles[sel.index]) : model.scene[sel.kind];
    if (moveSelected(sel.kind, sel.index, [at[0] + moves[ev.key][0], at[1] + moves[ev.key][1]])) app.changed();
    ev.preventDefault();
  } else if (sel.kind === 'obstacle' && (ev.key === 'r' || ev.key === 'R') && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
    // Ours: r turns the selected shape 15 degrees counter-clockwise, R clockwise.
    const o = model.scene.obstacles[sel.index];
    if (rings(o)) reshape(sel.index, turned(o, ev.key === 'r' ? TURN_STEP : -TURN_STEP), `turn:${sel.index}`);
    ev.preventDefault();
  } else if (sel.kind === 'obstacle' && rings(model.scene.obstacles[sel.index]) && (ev.key === '+' || ev.key === '=' || ev.key === '-')) {
    reshape(sel.index, scaled(model.scene.obstacles[sel.index], ev.key === '-' ? 1 / SCALE_STEP : SCALE_STEP), `scale:${sel.index}`);
    ev.preventDefault();
  } else if (sel.kind === 'obstacle' && (ev.key === '+' || ev.key === '=' || ev.key === '-')) {
    const o = model.scene.obstacles[sel.index];
    resize(sel.index, Math.max(0, o.radius + (ev.key === '-' ? -0.1 : 0.1)));
    ev.preventDefault();
  } else if (sel.kind === 'obstacle' && (ev.key === 'Delete' || ev.key === 'Backspace')) {
    deleteObstacle(sel.index);
    ev.preventDefault();
  }
}

// Ours: set the map's zoom (null: fitted) and repaint; the buttons by the map follow.
export function setZoom(z) {
  ui.zoom = z;
  const level = $('zoom-level');
  if (level) level.textContent = z ? `${fmt(z.k, 1)}x` : '';
  const reset = $('zoom-reset');
  if (reset) reset.disabled = !z;
  app.render();
}
