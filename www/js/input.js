// Pointer, touch and keyboard editing of the map: owns the drag in progress (what is dragged,
// its offset, the move waiting to be applied). Every edit goes through the model World
// (`edit`) and then `app.changed()`; `app` (given to setupInput) also repaints and updates
// the selection box.
import { gap, anchorOf, rings } from './shapes.js';
import { $ } from './dom.js';
import { model, ui, edit } from './model.js';
import { canvasState } from './render.js';
import { zoomAbout, panBy } from './view.js';
import { robot, seek } from './playback.js';
import { accepting } from './pipeline.js';
import { results, resultOk } from './results.js';

const REFINE_MS = 60; // the coarse drag-time field is refined this long after the last move

let drag = null;
let refineTimer = 0;
let frameQueued = false;
let app = null;

export const dragState = () => drag;
// The heat map is coarse while a drag is moving (refined REFINE_MS after the last move).
export const dragMoving = () => !!drag && performance.now() - drag.movedAt < REFINE_MS;

// The view of a map surface: the map's, or a split map's own (ours, issue 30).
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

// Ours (issue 20, part 4): the point of the path on screen nearest `[x, y]` within the same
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

function moveSelected(kind, index, p) {
  if (kind === 'start') return edit('Start', () => model.world.setStart(p[0], p[1]));
  if (kind === 'goal') return edit('Goal', () => model.world.setGoal(p[0], p[1]));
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
  if (moveSelected(d.kind, d.index, [p[0] - d.offset[0], p[1] - d.offset[1]])) app.changed({ keepPlayback: keepMoment() });
  // Refine the coarse drag-time field once the pointer rests.
  clearTimeout(refineTimer);
  refineTimer = setTimeout(() => { if (drag) app.repaintField(); }, REFINE_MS + 2);
}

function queueFrame() {
  if (frameQueued) return;
  frameQueued = true;
  requestAnimationFrame(() => { frameQueued = false; applyDrag(); });
}

function addObstacleAt(p) {
  let index = -1;
  if (edit('Add obstacle', () => { index = model.world.addObstacle(p[0], p[1], 0.5); })) {
    model.selected = { kind: 'obstacle', index };
    app.changed();
  }
}

function deleteObstacle(index) {
  if (edit('Delete obstacle', () => model.world.removeObstacle(index))) {
    model.selected = null;
    app.changed();
  }
}

function resize(index, r, undoKey = null) {
  if (edit(`Obstacle ${index + 1} radius`, () => model.world.resizeObstacle(index, r))) { app.changed({ undoKey }); return true; }
  return false;
}

export function setupInput(appApi) {
  app = appApi;
  attachInput($('scene'));
}

// Every way of editing the map on surface `c`: the map itself, or one of the split maps
// (ours, issue 30: they share the scene, so an edit on any of them is an edit of all).
export function attachInput(c) {
  // Touch: a finger on empty map scrolls the page (touch-action: pan-x pan-y); on a start, goal
  // or obstacle it drags it (the touchstart is claimed so the page does not scroll). Two
  // fingers resize the selected obstacle (pinch).
  const touches = new Map();
  let pinch = null;
  // Ours: a drag on empty map with the mouse pans a zoomed map; two fingers without a selected
  // obstacle zoom about their midpoint and pan with it.
  let pan = null;
  let twoFinger = null;
  c.addEventListener('touchstart', (ev) => {
    const t = ev.touches[0];
    const claim = ev.touches.length > 1 ? true : !!hitTest(eventWorld(t, c), 'touch', viewOf(c));
    if (claim && ev.cancelable) ev.preventDefault();
  }, { passive: false });
  c.addEventListener('pointerdown', (ev) => {
    if (ev.pointerType === 'touch') {
      touches.set(ev.pointerId, [ev.clientX, ev.clientY]);
      const sel = model.selected;
      if (touches.size === 2 && sel && sel.kind === 'obstacle') {
        const [a, b] = [...touches.values()];
        drag = null;
        pinch = { d0: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])), r0: model.scene.obstacles[sel.index].radius, index: sel.index };
        c.setPointerCapture(ev.pointerId);
        return;
      }
      if (touches.size === 2) {
        const [a, b] = [...touches.values()];
        drag = null;
        twoFinger = { d: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])), mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2] };
        c.setPointerCapture(ev.pointerId);
        return;
      }
    }
    if (ev.button !== 0) return;
    c.focus({ preventScroll: true });
    const p = eventWorld(ev, c);
    // A lesson waiting for a predicted point takes this click (ours, issue 20).
    if (ui.predictPoint) { const take = ui.predictPoint; ui.predictPoint = null; take(p); return; }
    const hit = hitTest(p, ev.pointerType, viewOf(c));
    if (ui.tool === 'add' && !hit) { addObstacleAt(p); return; }
    if (ui.tool === 'delete') { if (hit && hit.kind === 'obstacle') deleteObstacle(hit.index); return; }
    model.selected = hit;
    // A click on the path (away from the start, goal and obstacles) inspects that moment: the
    // robot goes there and the readout tells the forces, the step and the decision.
    if (!hit) {
      const i = pathHit(p, ev.pointerType, viewOf(c));
      if (i >= 0) { seek(i); app.updateSelection(); app.render(); return; }
    }
    if (!hit && ev.pointerType === 'mouse' && ui.tool === 'move' && ui.zoom) {
      pan = { x: ev.clientX, y: ev.clientY };
      c.setPointerCapture(ev.pointerId);
    }
    if (hit) {
      const lf = canvasState.lastFrame;
      const drawnAt = hit.kind === 'obstacle' && lf ? anchorOf(lf.scene.obstacles[hit.index]) : null;
      const at = hit.kind === 'obstacle' ? (drawnAt ?? anchorOf(model.scene.obstacles[hit.index])) : model.scene[hit.kind];
      // A moving obstacle is dragged where it is drawn; the scene keeps its position at t = 0.
      const base = hit.kind === 'obstacle' ? anchorOf(model.scene.obstacles[hit.index]) : at;
      drag = { ...hit, offset: [p[0] - at[0] + (at[0] - base[0]), p[1] - at[1] + (at[1] - base[1])], pending: null, movedAt: 0 };
      c.setPointerCapture(ev.pointerId);
      ev.preventDefault();
    }
    app.updateSelection();
    app.render();
  });
  c.addEventListener('pointermove', (ev) => {
    if (touches.has(ev.pointerId)) touches.set(ev.pointerId, [ev.clientX, ev.clientY]);
    if (pinch && touches.size >= 2) {
      const [a, b] = [...touches.values()];
      const r = Math.max(0.05, pinch.r0 * Math.hypot(a[0] - b[0], a[1] - b[1]) / pinch.d0);
      if (resize(pinch.index, Math.round(r * 100) / 100, `pinch:${pinch.index}`)) pinch.moved = true;
      return;
    }
    if (twoFinger && touches.size >= 2) {
      const [a, b] = [...touches.values()];
      const d = Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1]));
      const mid = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      const rect = c.getBoundingClientRect();
      const view = viewOf(c);
      let z = zoomAbout(view, mid[0] - rect.left, mid[1] - rect.top, d / twoFinger.d);
      if (z) z = panBy(view, z, mid[0] - twoFinger.mid[0], mid[1] - twoFinger.mid[1]);
      twoFinger = { d, mid };
      setZoom(z);
      return;
    }
    if (pan) {
      ui.zoom = panBy(viewOf(c), ui.zoom, ev.clientX - pan.x, ev.clientY - pan.y);
      pan = { x: ev.clientX, y: ev.clientY };
      app.render();
      return;
    }
    if (!drag) {
      c.style.cursor = hitTest(eventWorld(ev, c), 'mouse', viewOf(c)) ? 'grab' : 'crosshair';
      return;
    }
    // The first move since the last applied one stamps the input time; while the worker is
    // busy the moves coalesce (latest wins) and are applied when it answers.
    if (!drag.pending) drag.pendingAt = performance.now();
    drag.pending = eventWorld(ev, c);
    if (accepting()) applyDrag(); else queueFrame();
  });
  const end = (ev) => {
    touches.delete(ev.pointerId);
    if (pinch) { if (touches.size < 2) pinch = null; return; }
    if (twoFinger) { if (touches.size < 2) twoFinger = null; return; }
    if (pan) { pan = null; if (c.hasPointerCapture(ev.pointerId)) c.releasePointerCapture(ev.pointerId); return; }
    if (!drag) return;
    if (drag.pending) applyDrag();
    drag = null;
    clearTimeout(refineTimer);
    if (c.hasPointerCapture(ev.pointerId)) c.releasePointerCapture(ev.pointerId);
    model.inputAt = performance.now();
    app.changed({ keepPlayback: keepMoment() }); // full-resolution field and the RRT that waits for the drag to end
  };
  c.addEventListener('pointerup', end);
  c.addEventListener('pointercancel', end);
  c.addEventListener('dblclick', (ev) => {
    const p = eventWorld(ev, c);
    if (!hitTest(p, 'mouse', viewOf(c))) addObstacleAt(p);
  });
  c.addEventListener('wheel', (ev) => {
    const hit = hitTest(eventWorld(ev, c), 'mouse', viewOf(c));
    // A box, wall or polygon is not resized by the wheel (its size is in the file): zoom.
    if (!hit || hit.kind !== 'obstacle' || rings(model.scene.obstacles[hit.index])) {
      // Ours: the wheel over the map (not over an obstacle) zooms about the pointer.
      ev.preventDefault();
      const rect = c.getBoundingClientRect();
      setZoom(zoomAbout(viewOf(c), ev.clientX - rect.left, ev.clientY - rect.top, Math.exp(-ev.deltaY * 0.002)));
      return;
    }
    ev.preventDefault();
    const o = model.scene.obstacles[hit.index];
    model.selected = hit;
    resize(hit.index, Math.max(0, o.radius + (ev.deltaY < 0 ? 0.1 : -0.1)));
  }, { passive: false });
  c.addEventListener('keydown', (ev) => onKey(ev));
}

function onKey(ev) {
  const n = model.scene.obstacles.length;
  const sel = model.selected;
  const select = (s) => { model.selected = s; app.updateSelection(); app.render(); ev.preventDefault(); };
  if (ev.key === 'Escape') { select(null); return; }
  if ((ev.key === 's' || ev.key === 'g') && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
    select({ kind: ev.key === 's' ? 'start' : 'goal' });
    return;
  }
  if (ev.key === ']' || ev.key === '[') {
    if (!n) return;
    const cur = sel && sel.kind === 'obstacle' ? sel.index : -1;
    select({ kind: 'obstacle', index: ev.key === ']' ? (cur + 1) % n : (cur - 1 + n) % n });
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
  if (level) level.textContent = z ? `${z.k.toFixed(1)}x` : '';
  const reset = $('zoom-reset');
  if (reset) reset.disabled = !z;
  app.render();
}
