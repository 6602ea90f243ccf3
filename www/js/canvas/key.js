// The key under the map (and in Save PNG): every symbol the frame shows, in words, with the
// step-size bins of the run and the heat-map scale with ticks. Owns no state.
import { C } from './colors.js';
import { RINGS_EACH, dot, square, arrow, binColor, forceParts } from './view.js';
import { heatTicks, cspaceGrowth } from '../util.js';
import { rgb } from './palette.js';
import { tl, plain } from '../i18n.js';
import { fmt } from '../dom.js';

// ---- the key (legend) -------------------------------------------------------------------------

const ROW = 17; const COL = 230; const HEAT_H = 40;

// Every symbol the frame shows, as [draw(ctx, x, y), label].
function keyItems(info) {
  const f = info.frame;
  const L = f.layers;
  const items = [];
  const sw = (fn) => (ctx, x, y) => { ctx.save(); fn(ctx, x, y); ctx.restore(); };
  const line = (color, dash = [], width = 3) => sw((ctx, x, y) => {
    ctx.strokeStyle = color; ctx.lineWidth = width; ctx.setLineDash(dash);
    ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + 22, y); ctx.stroke();
  });
  items.push([sw((c, x, y) => dot(c, [x + 11, y], C.start, 6)), tl('start (disc; drag it, or key s)')]);
  items.push([sw((c, x, y) => { square(c, [x + 11, y], C.goal, 6); c.strokeStyle = C.goal; c.setLineDash([2, 3]); c.beginPath(); c.arc(x + 11, y, 9, 0, 7); c.stroke(); }),
    tl('goal (square), dashed: goal tolerance (drag it, or key g)')]);
  items.push([sw((c, x, y) => { c.fillStyle = C.obstacle; c.beginPath(); c.arc(x + 11, y, 6, 0, 7); c.fill(); }), tl('obstacle (drag; wheel, +/- or pinch resize)')]);
  if (L.influence && f.scene.obstacles.length > 0 && f.scene.obstacles.length <= RINGS_EACH) {
    items.push([sw((c, x, y) => { c.strokeStyle = C.keyInfluenceRing; c.setLineDash([4, 4]); c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }),
      tl('influence radius rho0 around an obstacle')]);
  } else if (L.influence && f.scene.obstacles.length > RINGS_EACH) {
    items.push([sw((c, x, y) => { c.fillStyle = C.keyInfluenceFill; c.strokeStyle = C.keyInfluenceRing; c.beginPath(); c.arc(x + 7, y, 6, 0, 7); c.arc(x + 15, y, 6, 0, 7); c.fill(); c.beginPath(); c.arc(x + 7, y, 6, 0.95, 5.33); c.stroke(); c.beginPath(); c.arc(x + 15, y, 6, -2.19, 2.19); c.stroke(); }),
      tl('shaded, outlined: within rho0 of some obstacle (where repulsion acts)')]);
  }
  if (L.cspace) {
    const g = cspaceGrowth(f.scene.obstacles, f.scene.start, f.scene.goal, f.params, f.improvements);
    const v = { r: fmt(g.footprint, 2), m: fmt(g.margin, 2) };
    const grown = g.margin > 0 ? tl("the vehicle's radius {r} m (solid rim) and the safety margin {m} m (shaded)", v) : tl("the vehicle's radius {r} m (solid rim)", v);
    items.push([sw((c, x, y) => { c.fillStyle = C.keyCspaceMargin; c.beginPath(); c.arc(x + 11, y, 9, 0, 7); c.fill(); c.fillStyle = C.keyCspaceFootprint; c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.fill(); c.strokeStyle = C.cspaceRim; c.stroke(); }),
      tl("configuration space: each obstacle grown by {grown}; the vehicle's centre stays outside", { grown })]);
  }
  if (L.seen && f.seen) {
    items.push([sw((c, x, y) => { c.fillStyle = C.seenUnknown; c.fillRect(x + 2, y - 6, 6, 12); c.fillStyle = C.light; c.strokeStyle = C.keySeenEdge; c.fillRect(x + 8, y - 6, 6, 12); c.strokeRect(x + 8, y - 6, 6, 12); c.fillStyle = C.ink; c.fillRect(x + 14, y - 6, 6, 12); }),
      tl('what the robot saw (its occupancy grid, {cell} m cells): grey unknown, white free, black occupied', { cell: plain(f.seen.cell) })]);
  }
  if (f.selected) items.push([sw((c, x, y) => { c.strokeStyle = C.selected; c.lineWidth = 3; c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }), tl('selected (Esc deselects)')]);
  const res = f.result;
  if (L.path && res) {
    const bins = f.bins && f.bins.edges.length > 2 ? f.bins : null;
    if (bins) {
      const n = bins.edges.length - 1;
      for (let b = 0; b < n; b++) {
        const [a, z] = [bins.edges[b], bins.edges[b + 1]];
        items.push([line(binColor(b, n)), a === z ? tl('path, step {a} m', { a: fmt(a, 3) }) : tl('path, step {a}-{z} m', { a: fmt(a, 3), z: fmt(z, 3) })]);
      }
    } else {
      const st = res.steps && res.steps.length ? res.steps[0] : null;
      items.push([line(rgb('path')), st !== null ? tl('path, fixed step {d} m', { d: fmt(st, 3) }) : tl('path')]);
    }
  }
  if (L.events && res && res.events.some((e) => e.kind === 'trap')) {
    items.push([sw((c, x, y) => { c.strokeStyle = C.trap; c.lineWidth = 2.5; c.beginPath(); c.moveTo(x + 6, y - 5); c.lineTo(x + 16, y + 5); c.moveTo(x + 16, y - 5); c.lineTo(x + 6, y + 5); c.stroke(); }),
      f.trapMarkers && f.trapMarkers.total > f.trapMarkers.shown ? tl('x: trap detected (Eq. 9); {shown} of {total} shown (the others lie within 14 px of one)', f.trapMarkers) : tl('x: trap detected (Eq. 9)')]);
    items.push([sw((c, x, y) => { c.strokeStyle = C.escape; c.lineWidth = 2.5; c.beginPath(); c.moveTo(x + 11, y - 6); c.lineTo(x + 17, y); c.lineTo(x + 11, y + 6); c.lineTo(x + 5, y); c.closePath(); c.stroke(); }),
      tl('diamond: its virtual sub-goal (Eq. 10)')]);
    items.push([line(C.escape, [3, 3], 1.5), tl('dashes: trap to sub-goal')]);
  }
  for (const g of f.ghosts) items.push([line(g.color, g.dash ?? [7, 5], g.width ?? 2.5), g.label === 'shortest possible (yardstick)' ? tl(g.label) : tl('compare: {planner}', { planner: tl(g.label) })]);
  if (L.rrt && f.rrt) items.push([line(rgb('rrt'), [], 2.5), tl('RRT path (thin: its tree)')]);
  if (L.arrows && f.arrows) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, C.halo, 1.2)), tl('force direction of the field')]);
  if (L.contours && f.contours) items.push([line(C.keyContour, [], 1), tl('equipotential contour')]);
  if (f.robot) items.push([sw((c, x, y) => { c.fillStyle = C.light; c.strokeStyle = C.ink; c.lineWidth = 2; c.beginPath(); c.arc(x + 11, y, 6, 0, 7); c.fill(); c.stroke(); }), tl('robot (playback)')]);
  for (const [label, , color] of forceParts(f.robotForces)) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, color, 2.5)), tl('{force}, to scale', { force: tl(label) })]);
  const v = f.vehicle;
  if (v) {
    if (f.scene.obstacles.some((o) => o.velocity && (o.velocity[0] || o.velocity[1]))) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, C.velocity, 2)), v.t > 0 ? tl('obstacle velocity (1 s of motion); shown at t = {t} s', { t: fmt(v.t, 1) }) : tl('obstacle velocity (1 s of motion)')]);
    if (v.radius > 0) items.push([sw((c, x, y) => { c.strokeStyle = C.ink; c.setLineDash([3, 2]); c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }), tl('vehicle, to scale (robot_radius {r} m)', { r: plain(v.radius) })]);
    if (v.range !== null) items.push([sw((c, x, y) => { c.strokeStyle = C.sensor; c.setLineDash([4, 3]); c.beginPath(); c.arc(x + 11, y, 8, 0, 7); c.stroke(); }), tl('sensor range {r} m', { r: plain(v.range) })]);
    if (v.rays && v.rays.length) items.push([sw((c, x, y) => { c.fillStyle = C.hit; c.beginPath(); c.arc(x + 11, y, 3, 0, 7); c.fill(); }), tl('LiDAR hits ({hits} of {beams} beams)', { hits: v.rays.length / 2, beams: f.params.lidar_beams })]);
    if (v.tracks && v.tracks.tracks.length) items.push([sw((c, x, y) => { c.strokeStyle = C.track; c.setLineDash([4, 2]); c.beginPath(); c.arc(x + 7, y, 6, 0, 7); c.stroke(); c.setLineDash([]); arrow(c, x + 7, y, 12, 0, C.track, 2); }),
      tl('tracked by the LiDAR ({n}): the disc it estimates and its velocity (1 s; grey until trusted)', { n: v.tracks.tracks.length / 6 })]);
    if (f.params.min_turn_radius > 0) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, C.start, 2.5)), tl('start heading (turning radius {r} m)', { r: plain(f.params.min_turn_radius) })]);
  }
  if (f.mark) items.push([sw((c, x, y) => { c.strokeStyle = C.ink; c.lineWidth = 2.5; c.setLineDash([4, 3]); c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }), tl('lesson: the spot to drag to')]);
  return items;
}

const heatTitle = (shared) => (shared ? tl('potential U, log colour scale (shared across fields)') : tl('potential U, log colour scale (this field)'));

// The key's entries in words (the heat-map scale as its title), for the automation hook.
export function keyLabels(info) {
  const labels = keyItems(info).map(([, l]) => l);
  if (info.heat) labels.push(heatTitle(info.heat.shared));
  return labels;
}

// Height in CSS px of the key for a width `w`.
export function keyHeight(w, info) {
  const cols = Math.max(1, Math.floor(w / COL));
  return Math.ceil(keyItems(info).length / cols) * ROW + (info.heat ? HEAT_H : 0) + 6;
}

// Draw the key at (x0, y0), `w` wide; returns how many entries it drew (the heat scale counts
// as one). `info` = {frame (what draw() got), heat: {min, max, ramp, shared}|null}.
export function drawKey(ctx, x0, y0, w, info) {
  const items = keyItems(info);
  const cols = Math.max(1, Math.floor(w / COL));
  const colW = w / cols;
  ctx.save();
  ctx.fillStyle = C.paper;
  ctx.fillRect(x0, y0, w, keyHeight(w, info));
  ctx.font = '11px system-ui, -apple-system, sans-serif';
  ctx.textBaseline = 'middle';
  items.forEach(([swatch, label], i) => {
    const x = x0 + (i % cols) * colW + 4;
    const y = y0 + Math.floor(i / cols) * ROW + ROW / 2 + 2;
    swatch(ctx, x, y);
    ctx.fillStyle = C.text;
    ctx.fillText(label, x + 28, y, colW - 34);
  });
  let n = items.length;
  if (info.heat) {
    const { min, max, ramp, shared } = info.heat;
    const y = y0 + Math.ceil(items.length / cols) * ROW + 6;
    const bx = x0 + 8; const bw = Math.max(40, w - 16);
    const steps = ramp.length / 4;
    const grad = ctx.createLinearGradient(bx, 0, bx + bw, 0);
    for (let i = 0; i <= 32; i++) {
      const k = 4 * Math.min(steps - 1, Math.round((i / 32) * (steps - 1)));
      grad.addColorStop(i / 32, `rgb(${ramp[k]},${ramp[k + 1]},${ramp[k + 2]})`);
    }
    ctx.fillStyle = grad;
    ctx.fillRect(bx, y + 12, bw, 10);
    ctx.strokeStyle = C.frame; ctx.lineWidth = 1; ctx.strokeRect(bx, y + 12, bw, 10);
    ctx.fillStyle = C.text;
    ctx.fillText(heatTitle(shared), bx, y + 4);
    ctx.textBaseline = 'top';
    let lastX = -Infinity;
    for (const { u, t } of heatTicks(min, max)) {
      const x = bx + t * bw;
      ctx.beginPath(); ctx.moveTo(x, y + 22); ctx.lineTo(x, y + 26); ctx.stroke();
      const label = Number(u.toPrecision(3)).toString();
      const lw = ctx.measureText(label).width;
      const lx = Math.min(bx + bw - lw, Math.max(bx, x - lw / 2));
      if (lx > lastX + 4) { ctx.fillText(label, lx, y + 27); lastX = lx + lw; }
    }
    n += 1;
  }
  ctx.restore();
  return n;
}
