// Painting the scene on a 2-D canvas, layer by layer (`draw`, composed of one function per
// layer from the map up to the robot). Nothing here computes physics: every number comes from
// the planning worker (paths, events, the heat-map bitmap painted by Rust, force grids); the
// view and the symbols come from view.js.
import { C } from './colors.js';
import { cspaceGrowth } from '../util.js';
import { rings, fillGrown, traceOutline, anchorOf } from './shapes.js';
import { rgb } from './palette.js';
import { tl } from '../i18n.js';
import { pointAt, pointCount, distinctSegments, segXY, polyline, thinTraps, square, dot, arrow, forceParts, FORCE_PX, RINGS_EACH, unionArcs, binColor } from './view.js';

const UNION_CACHE = new WeakMap(); // obstacles array -> {grow, arcs}
// Above this many obstacles the region is shaded without its outline (the outline's arcs cost
// more than a frame to find in a thousand-disc cloud).
const OUTLINE_MAX = 300;
// The union of the influence discs: a light fill (one nonzero fill, so overlaps do not
// darken) and, up to OUTLINE_MAX obstacles, the outline of the union, from `unionArcs`
// (cached per obstacle list).
function influenceUnion(ctx, view, obstacles, grow) {
  let hit = obstacles.length > OUTLINE_MAX ? { grow, arcs: [] } : UNION_CACHE.get(obstacles);
  if (!hit || hit.grow !== grow) {
    hit = { grow, arcs: unionArcs(obstacles.filter((o) => !rings(o)).map((o) => [o.center[0], o.center[1], o.radius + grow])) };
    UNION_CACHE.set(obstacles, hit);
  }
  fillGrown(ctx, view, obstacles, grow, C.influenceFill);
  ctx.strokeStyle = C.influenceEdge;
  ctx.lineWidth = 1.2;
  ctx.beginPath();
  for (const [x, y, r, a0, a1] of hit.arcs) {
    const [cx, cy] = view.toPx([x, y]);
    const rr = r * view.scale;
    // The world's y points up, the canvas's down: world angles are negated on screen.
    ctx.moveTo(cx + rr * Math.cos(-a0), cy + rr * Math.sin(-a0));
    ctx.arc(cx, cy, rr, -a0, -a1, true);
  }
  ctx.stroke();
}

// The obstacles' layers in drawing order: influence (dashed rings up to RINGS_EACH obstacles,
// `many`: their union above), configuration space (growth `g` from cspaceGrowth) and the
// obstacles themselves.
function obstacleLayers(ctx, view, layers, params, obstacles, g, many) {
  // Obstacles and their influence discs (radius r + rho0, measured from the surface). Up to
  // RINGS_EACH obstacles each ring is dashed; above, the rings would fog the map where they
  // overlap (a BARN world, a cloud), so the region they cover is drawn once: one light fill
  // of their union and its outline (ours).
  if (layers.influence && obstacles.length > 0) {
    ctx.save();
    if (!many) {
      ctx.setLineDash([4, 4]);
      ctx.strokeStyle = C.influenceRing;
      ctx.lineWidth = 1;
      ctx.beginPath();
      for (const o of obstacles) if (!rings(o)) traceOutline(ctx, view, o, params.rho0);
      ctx.stroke();
      // A shape's influence region (its outline swept by rho0) is shaded, not outlined.
      const shapes = obstacles.filter((o) => rings(o));
      if (shapes.length) fillGrown(ctx, view, shapes, params.rho0, C.influenceFill);
    } else {
      influenceUnion(ctx, view, obstacles, params.rho0);
    }
    ctx.restore();
  }
  // Ours: the configuration space, each obstacle grown by the vehicle's radius
  // (solid rim) and by the safety margin our `inflate` keeps (shaded): where the vehicle's
  // centre may not go.
  if (layers.cspace && g) {
    ctx.save();
    fillGrown(ctx, view, obstacles, g.footprint + g.margin, C.cspaceMargin);
    fillGrown(ctx, view, obstacles, g.footprint, C.cspaceFootprint);
    // The discs' solid rim (a shape's grown outline is its shaded edge).
    ctx.beginPath();
    for (const o of obstacles) if (!rings(o)) traceOutline(ctx, view, o, g.footprint);
    ctx.strokeStyle = C.cspaceRim;
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.restore();
  }
  fillGrown(ctx, view, obstacles, 0, C.obstacle, 2);
}

const LAYER_CACHE = new WeakMap(); // canvas -> {token, key, canvas}: the still obstacles of a drag
let sceneGeneration = 0;
// A change of the scene that is not the drag's own move (an undo or a load during a drag)
// makes the kept picture of the still obstacles stale: the next frame draws them again.
export const sceneReplaced = () => { sceneGeneration += 1; };

// The frame, layer by layer from the bottom up. `s` is what render.js hands over (never
// written); returns what was drawn: {segments, ghostSegments} (the distinct segments stroked)
// and trapMarkers {shown, total} when trap markers were drawn.
export function draw(ctx, view, s) {
  const info = { segments: 0, ghostSegments: 0, trapMarkers: null };
  drawMap(ctx, view, s);
  if (s.layers.contours && s.contours) drawContours(ctx, view, s.contours);
  if (s.layers.seen && s.seen) drawSeen(ctx, view, s.scene.bounds, s.seen);
  drawObstacles(ctx, view, s);
  if (s.layers.arrows && s.arrows) drawArrows(ctx, view, s.scene.bounds, s.arrows);
  if (s.layers.rrt && s.rrt) drawRrt(ctx, view, s.rrt, s.rrtGrow ?? 1);
  const res = s.result;
  if (s.layers.path && res && pointCount(res.path) > 1) info.segments = drawPath(ctx, view, res, s.bins);
  // Compare ghosts and the yardstick over the current path (dashed, so both stay visible).
  for (const g of s.ghosts) info.ghostSegments += polyline(ctx, view, g.path, g.color, g.width ?? 2.5, g.dash ?? [7, 5]);
  if (s.layers.events && res) info.trapMarkers = drawTraps(ctx, view, res.events, s.robot ? s.robot.index : Infinity, s.activeTrap);
  if (s.vehicle) drawVehicle(ctx, view, s.scene, s.params, s.vehicle);
  drawEnds(ctx, view, s);
  if (s.handles && s.handles.length) drawHandles(ctx, view, s.handles);
  if (s.draft) drawDraft(ctx, view, s.draft);
  if (s.robot && res && pointCount(res.path)) drawRobot(ctx, view, res, s.robot.index, s.robotForces);
  return info;
}

// The background, the heat map (or white) and the map's frame.
function drawMap(ctx, view, s) {
  const { dpr } = view;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, ctx.canvas.width / dpr, ctx.canvas.height / dpr);
  ctx.fillStyle = C.outside;
  ctx.fillRect(0, 0, ctx.canvas.width / dpr, ctx.canvas.height / dpr);
  const r = view.rect;
  if (s.layers.heat && s.heat) {
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(s.heat, r.x, r.y, r.w, r.h);
  } else {
    ctx.fillStyle = C.paper;
    ctx.fillRect(r.x, r.y, r.w, r.h);
  }
  ctx.strokeStyle = C.frame;
  ctx.lineWidth = 1;
  ctx.strokeRect(r.x, r.y, r.w, r.h);
}

// Equipotential contours: flat [ax, ay, bx, by, ...] segments.
function drawContours(ctx, view, c) {
  ctx.save();
  ctx.strokeStyle = C.contour;
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let i = 0; i + 3 < c.length; i += 4) {
    const [ax, ay] = view.toPx([c[i], c[i + 1]]);
    const [bx, by] = view.toPx([c[i + 2], c[i + 3]]);
    ctx.moveTo(ax, ay); ctx.lineTo(bx, by);
  }
  ctx.stroke();
  ctx.restore();
}

// Ours: what the robot saw, its occupancy grid: unknown grey over the map, the
// cells its beams crossed white (free), those they hit black (occupied), the rest of what
// they touched left grey (unknown).
function drawSeen(ctx, view, bounds, g) {
  const [x0, y0, x1, y1] = bounds;
  const [ax, ay] = view.toPx([x0, y1]);
  const [bx, by] = view.toPx([x1, y0]);
  const side = g.cell * view.scale;
  ctx.save();
  ctx.fillStyle = C.seenUnknown;
  ctx.fillRect(ax, ay, bx - ax, by - ay);
  const cells = (list, style) => {
    ctx.fillStyle = style;
    ctx.beginPath();
    for (let i = 0; i + 1 < list.length; i += 2) {
      const [px, py] = view.toPx([list[i], list[i + 1] + g.cell]);
      ctx.rect(px, py, side + 0.5, side + 0.5);
    }
    ctx.fill();
  };
  cells(g.free, C.seenFree);
  cells(g.occupied, C.seenOccupied);
  ctx.restore();
}

// Obstacles, their influence and the configuration space (obstacleLayers), and the selected
// one's outline. While one obstacle (or the start or goal) is dragged in a crowded scene the
// others stand still: their picture is kept in an offscreen canvas for the drag and only the
// dragged one is drawn (ours: a thousand shapes' influence bands are a few ms a
// frame).
function drawObstacles(ctx, view, s) {
  const { scene, params, layers } = s;
  const { dpr } = view;
  const r = view.rect;
  const n = scene.obstacles.length;
  const growth = layers.cspace ? cspaceGrowth(scene.obstacles, scene.start, scene.goal, params, s.improvements) : null;
  const many = n > RINGS_EACH;
  if (s.still && many && typeof document !== 'undefined') {
    const c = ctx.canvas;
    const key = [sceneGeneration, n, view.scale, r.x, r.y, r.w, r.h, c.width, c.height, dpr, layers.influence, layers.cspace, params.rho0, growth && growth.footprint, growth && growth.margin].join('|');
    let cache = LAYER_CACHE.get(c);
    if (!cache || cache.token !== s.still.token || cache.key !== key) {
      const off = cache ? cache.canvas : document.createElement('canvas');
      off.width = c.width; off.height = c.height;
      const octx = off.getContext('2d');
      octx.setTransform(dpr, 0, 0, dpr, 0, 0);
      octx.clearRect(0, 0, c.width, c.height);
      obstacleLayers(octx, view, layers, params, scene.obstacles.filter((_, i) => i !== s.still.index), growth, true);
      cache = { token: s.still.token, key, canvas: off };
      LAYER_CACHE.set(c, cache);
    }
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(cache.canvas, 0, 0);
    ctx.restore();
    if (s.still.index >= 0 && s.still.index < n) obstacleLayers(ctx, view, layers, params, [scene.obstacles[s.still.index]], growth, true);
  } else {
    obstacleLayers(ctx, view, layers, params, scene.obstacles, growth, many);
  }
  if (s.selected && s.selected.kind === 'obstacle' && s.selected.index < n) {
    const o = scene.obstacles[s.selected.index];
    ctx.strokeStyle = C.selected;
    ctx.lineWidth = 3;
    ctx.beginPath();
    traceOutline(ctx, view, o, 0, 2);
    ctx.stroke();
  }
}

// The field's direction on a grid ({nx, ny, force}), dark under light so the arrows show on
// the heat map's dark and light colours and on white.
function drawArrows(ctx, view, bounds, { nx, ny, force }) {
  const r = view.rect;
  const [x0, y0, x1, y1] = bounds;
  const len = Math.min(r.w / nx, r.h / ny) * 0.42;
  ctx.save();
  ctx.beginPath();
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const k = 2 * (j * nx + i);
      const fx = force[k]; const fy = force[k + 1];
      const m = Math.hypot(fx, fy);
      if (!(m > 0) || !Number.isFinite(m)) continue;
      const wx = x0 + (i + 0.5) * (x1 - x0) / nx;
      const wy = y1 - (j + 0.5) * (y1 - y0) / ny;
      const [px, py] = view.toPx([wx, wy]);
      const dx = (fx / m) * len; const dy = -(fy / m) * len;
      ctx.moveTo(px - dx, py - dy); ctx.lineTo(px + dx, py + dy);
      const hx = px + dx; const hy = py + dy;
      const a = Math.atan2(dy, dx);
      ctx.moveTo(hx, hy); ctx.lineTo(hx - 4 * Math.cos(a - 0.5), hy - 4 * Math.sin(a - 0.5));
      ctx.moveTo(hx, hy); ctx.lineTo(hx - 4 * Math.cos(a + 0.5), hy - 4 * Math.sin(a + 0.5));
    }
  }
  ctx.strokeStyle = C.arrowUnder; ctx.lineWidth = 3; ctx.stroke();
  ctx.strokeStyle = C.halo; ctx.lineWidth = 1.2; ctx.stroke();
  ctx.restore();
}

// RRT's tree as grown so far (ours: edges in the order RRT added them; `grow` the
// part shown) and its path once the whole tree is shown.
function drawRrt(ctx, view, rrt, grow) {
  ctx.save();
  ctx.strokeStyle = C.rrtTree;
  ctx.lineWidth = 1;
  ctx.beginPath();
  const t = rrt.tree;
  const edges = Math.floor(t.length / 4);
  const shown = grow >= 1 ? edges : Math.floor(edges * Math.max(0, grow));
  for (let i = 0; i < 4 * shown; i += 4) {
    const [ax, ay] = view.toPx([t[i], t[i + 1]]);
    const [bx, by] = view.toPx([t[i + 2], t[i + 3]]);
    ctx.moveTo(ax, ay); ctx.lineTo(bx, by);
  }
  ctx.stroke();
  ctx.restore();
  if (shown >= edges) polyline(ctx, view, rrt.path, rgb('rrt'), 2.5);
}

// The run's path, coloured by its step sizes (bins of about equal counts, util.stepBins);
// returns the distinct segments stroked. A path of a huge iteration budget is drawn through
// its display indices (at most 6000 segments), so a million-step run still repaints in
// milliseconds; segments are grouped into colour bands (one stroke each).
function drawPath(ctx, view, res, binsIn) {
  let segments = 0;
  ctx.save();
  ctx.lineWidth = 3;
  ctx.lineCap = 'round';
  const bins = binsIn && binsIn.edges.length > 2 ? binsIn : null;
  const adaptive = !!bins;
  const nb = bins ? bins.edges.length - 1 : 1;
  const np = pointCount(res.path);
  const bands = Array.from({ length: nb }, () => []);
  // A long path comes with the worker's display indices (within half a pixel of every point,
  // exact at every event); more than 6000 of them are strided as well.
  const at = res.display ? (q) => res.display[q] : (q) => q;
  const count = res.display ? res.display.length : np;
  const k = Math.max(1, Math.ceil(count / 6000));
  for (let q = k; q < count + k - 1; q += k) {
    const j = at(Math.min(q, count - 1));
    const i = at(Math.max(0, Math.min(q, count - 1) - k));
    const b = adaptive ? bins.bin(res.steps[j - 1]) : 0;
    bands[b].push(i, j);
  }
  // Each band strokes its distinct segments only (segments.js: a run stuck in a trap
  // retraces a few segments thousands of times; the same pixels, a fraction of the work).
  bands.forEach((segs, b) => {
    if (!segs.length) return;
    ctx.strokeStyle = adaptive ? binColor(b, nb) : rgb('path');
    const m = distinctSegments(view, res.path, segs);
    segments += m;
    ctx.beginPath();
    for (let q = 0; q < m; q++) { ctx.moveTo(segXY[4 * q], segXY[4 * q + 1]); ctx.lineTo(segXY[4 * q + 2], segXY[4 * q + 3]); }
    ctx.stroke();
  });
  ctx.restore();
  return segments;
}

// Trap points (x), their sub-goals (diamonds) and the dashes between, batched per style;
// returns {shown, total}. During playback (`upTo`) a trap appears when the robot gets there
// and the active one stays highlighted until its release. Many traps (a stall that re-traps
// hundreds of times) would bury the map: a trap within TRAP_GAP px of one already drawn is
// left out (the active one never); the key says how many are shown.
function drawTraps(ctx, view, events, upTo, activeTrap) {
  const all = events.map((e, i) => [e, i]).filter(([e]) => e.kind === 'trap' && e.step <= upTo);
  const traps = all.length > 20 ? thinTraps(all, view, activeTrap) : all;
  const dashed = traps.length <= 60;
  const styles = [
    { pick: ([e, i]) => activeTrap !== i && e.escape, color: C.escape, size: 7, width: 1.5 },
    { pick: ([e, i]) => activeTrap !== i && !e.escape, color: C.trapFaint, size: 7, width: 1.5 },
    { pick: ([, i]) => activeTrap === i, color: C.escape, size: 9, width: 2.5 },
  ];
  for (const st of styles) {
    const mine = traps.filter(st.pick);
    if (!mine.length) continue;
    ctx.save();
    ctx.lineWidth = st.width;
    ctx.strokeStyle = st.color;
    if (dashed) ctx.setLineDash([3, 3]);
    ctx.beginPath();
    for (const [e] of mine) {
      const p = view.toPx(e.point); const q = view.toPx(e.subgoal);
      ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]);
    }
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineWidth = 2.5;
    ctx.beginPath();
    const z = st.size;
    for (const [e] of mine) {
      const [qx, qy] = view.toPx(e.subgoal);
      ctx.moveTo(qx, qy - z); ctx.lineTo(qx + z, qy); ctx.lineTo(qx, qy + z); ctx.lineTo(qx - z, qy); ctx.closePath();
    }
    ctx.stroke();
    // The trap point itself: an x in the trap colour.
    ctx.strokeStyle = st.size > 7 ? C.escape : C.trap;
    ctx.beginPath();
    for (const [e] of mine) {
      const [x, y] = view.toPx(e.point);
      ctx.moveTo(x - z, y - z); ctx.lineTo(x + z, y + z);
      ctx.moveTo(x + z, y - z); ctx.lineTo(x - z, y + z);
    }
    ctx.stroke();
    ctx.restore();
  }
  return { shown: traps.length, total: all.length };
}

// Ours (the vehicle): obstacle velocities (an arrow for one second of motion) or keyframed
// routes, its sensor range, LiDAR hits and tracks, its disc to scale and the start heading.
function drawVehicle(ctx, view, scene, params, v) {
  for (const o of scene.obstacles) {
    // A keyframed trajectory (ours): its route, dashed, through every keyframe.
    if (o.trajectory && o.trajectory.keyframes.length > 1) {
      ctx.save();
      ctx.strokeStyle = C.route; ctx.lineWidth = 1.5; ctx.setLineDash([4, 4]);
      ctx.beginPath();
      o.trajectory.keyframes.forEach(([, x, y], k) => { const [px, py] = view.toPx([x, y]); if (k) ctx.lineTo(px, py); else ctx.moveTo(px, py); });
      if (o.trajectory.loop) ctx.closePath();
      ctx.stroke();
      ctx.restore();
      continue;
    }
    if (!o.velocity || !(o.velocity[0] || o.velocity[1])) continue;
    const [cx, cy] = view.toPx(anchorOf(o));
    arrow(ctx, cx, cy, o.velocity[0] * view.scale, -o.velocity[1] * view.scale, C.velocity, 2);
  }
  const [vx, vy] = view.toPx(v.at);
  if (v.range !== null) {
    ctx.save();
    ctx.strokeStyle = C.sensor; ctx.lineWidth = 1.5; ctx.setLineDash([6, 4]);
    ctx.beginPath(); ctx.arc(vx, vy, v.range * view.scale, 0, 2 * Math.PI); ctx.stroke();
    ctx.restore();
  }
  if (v.rays && v.rays.length) drawRays(ctx, view, [vx, vy], v.rays);
  if (v.tracks && v.tracks.tracks.length) drawTracks(ctx, view, v.tracks.tracks);
  if (v.radius > 0) {
    ctx.save();
    ctx.fillStyle = C.vehicle; ctx.strokeStyle = C.ink; ctx.lineWidth = 1.5; ctx.setLineDash([3, 2]);
    ctx.beginPath(); ctx.arc(vx, vy, v.radius * view.scale, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    ctx.restore();
  }
  if (v.heading !== null || params.min_turn_radius > 0) {
    const h = v.heading ?? Math.atan2(scene.goal[1] - scene.start[1], scene.goal[0] - scene.start[0]);
    const [sx, sy] = view.toPx(scene.start);
    arrow(ctx, sx, sy, 26 * Math.cos(h), -26 * Math.sin(h), C.start, 2.5);
  }
}

// The LiDAR's beams from the vehicle at `from` to their hits, and the hits.
function drawRays(ctx, view, [vx, vy], rays) {
  ctx.save();
  ctx.strokeStyle = C.beam; ctx.lineWidth = 1;
  ctx.beginPath();
  for (let i = 0; i + 1 < rays.length; i += 2) {
    const [hx, hy] = view.toPx([rays[i], rays[i + 1]]);
    ctx.moveTo(vx, vy); ctx.lineTo(hx, hy);
  }
  ctx.stroke();
  ctx.fillStyle = C.hit;
  ctx.beginPath();
  for (let i = 0; i + 1 < rays.length; i += 2) {
    const [hx, hy] = view.toPx([rays[i], rays[i + 1]]);
    ctx.moveTo(hx + 2, hy); ctx.arc(hx, hy, 2, 0, 2 * Math.PI);
  }
  ctx.fill();
  ctx.restore();
}

// Ours: the tracks the LiDAR keeps (flat [x, y, vx, vy, r, known] each; dashed:
// the disc it estimates, grown by the footprint as the scan sees it; the arrow: its velocity,
// 1 s of motion; grey until the velocity is trusted).
function drawTracks(ctx, view, tr) {
  ctx.save();
  ctx.setLineDash([5, 3]); ctx.lineWidth = 1.5;
  for (let i = 0; i + 5 < tr.length; i += 6) {
    const [cx, cy] = view.toPx([tr[i], tr[i + 1]]);
    const known = tr[i + 5] > 0;
    ctx.strokeStyle = known ? C.track : C.trackUnsure;
    ctx.beginPath(); ctx.arc(cx, cy, tr[i + 4] * view.scale, 0, 2 * Math.PI); ctx.stroke();
    if (known && (tr[i + 2] || tr[i + 3])) arrow(ctx, cx, cy, tr[i + 2] * view.scale, -tr[i + 3] * view.scale, C.track, 2);
  }
  ctx.restore();
}

// The goal with its tolerance ring, the start, a lesson's mark and a revealed prediction, and
// the selection ring of the start or the goal.
function drawEnds(ctx, view, s) {
  const { scene, params } = s;
  const g = view.toPx(scene.goal);
  ctx.save();
  ctx.strokeStyle = C.goal;
  ctx.setLineDash([2, 3]);
  ctx.beginPath(); ctx.arc(g[0], g[1], params.goal_tolerance * view.scale, 0, 2 * Math.PI); ctx.stroke();
  ctx.restore();
  // The goal is a square and the start a disc: they differ in shape, not only in colour.
  square(ctx, g, C.goal, 8);
  dot(ctx, view.toPx(scene.start), C.start, 8);
  if (s.mark) {
    const [mx, my] = view.toPx(s.mark.at);
    const mr = Math.max(8, s.mark.r * view.scale);
    ctx.save();
    ctx.lineWidth = 3; ctx.setLineDash([6, 4]);
    ctx.strokeStyle = C.ink; ctx.beginPath(); ctx.arc(mx, my, mr, 0, 2 * Math.PI); ctx.stroke();
    ctx.strokeStyle = C.mark; ctx.lineDashOffset = 5; ctx.beginPath(); ctx.arc(mx, my, mr, 0, 2 * Math.PI); ctx.stroke();
    ctx.restore();
  }
  if (s.prediction) drawPrediction(ctx, view, s.prediction);
  for (const [kind, p] of [['start', scene.start], ['goal', scene.goal]]) {
    if (s.selected && s.selected.kind === kind) {
      const [x, y] = view.toPx(p);
      ctx.strokeStyle = C.selected; ctx.lineWidth = 3;
      ctx.beginPath(); ctx.arc(x, y, 11, 0, 2 * Math.PI); ctx.stroke();
    }
  }
}

// The robot at path index `index` (playback) with the forces at it, to one scale: the longest
// part is FORCE_PX long.
function drawRobot(ctx, view, res, index, forces) {
  const p = pointAt(res.path, Math.min(index, pointCount(res.path) - 1));
  const [x, y] = view.toPx(p);
  ctx.fillStyle = C.light; ctx.strokeStyle = C.ink; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.arc(x, y, 7, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
  const parts = forceParts(forces);
  const top = Math.max(...parts.map(([, v]) => Math.hypot(v[0], v[1])), 0);
  if (top > 0 && Number.isFinite(top)) {
    for (const [, v, color] of parts) arrow(ctx, x, y, (v[0] / top) * FORCE_PX, -(v[1] / top) * FORCE_PX, color, 2.5);
  }
}

// Ours: the handles of the selected shape (a round grip each; the turn handle is
// joined to the shape's pivot by a thin line) and the shape being drawn (dashed, in blue).
function drawHandles(ctx, view, handles) {
  ctx.save();
  for (const h of handles) {
    const [x, y] = view.toPx(h.at);
    if (h.kind === 'turn' && h.pivot) {
      const [px, py] = view.toPx(h.pivot);
      ctx.strokeStyle = C.selected; ctx.lineWidth = 1.5; ctx.setLineDash([3, 3]);
      ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(x, y); ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.fillStyle = h.kind === 'turn' ? C.selected : C.light;
    ctx.strokeStyle = C.ink; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(x, y, 6, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
  }
  ctx.restore();
}

function drawDraft(ctx, view, { outline, line }) {
  ctx.save();
  ctx.strokeStyle = C.yours; ctx.lineWidth = 2; ctx.setLineDash([6, 4]);
  ctx.fillStyle = C.yoursFill;
  if (outline) {
    ctx.beginPath();
    for (const r of outline) {
      r.forEach((p, i) => { const [x, y] = view.toPx(p); if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y); });
      ctx.closePath();
    }
    ctx.fill('evenodd'); ctx.stroke();
  }
  if (line && line.length) {
    ctx.beginPath();
    line.forEach((p, i) => { const [x, y] = view.toPx(p); if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y); });
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = C.yours;
    for (const p of line) { const [x, y] = view.toPx(p); ctx.beginPath(); ctx.arc(x, y, 3.5, 0, 2 * Math.PI); ctx.fill(); }
  }
  ctx.restore();
}

// Ours: a revealed point prediction: the learner's mark (a cross) beside where the robot really
// got stuck or ended (a ring), joined by a dotted line, each labelled in words.
function drawPrediction(ctx, view, { mark, target, label }) {
  const [mx, my] = view.toPx(mark);
  ctx.save();
  if (target) {
    const [tx, ty] = view.toPx(target);
    ctx.strokeStyle = C.ink; ctx.lineWidth = 1.5; ctx.setLineDash([2, 3]);
    ctx.beginPath(); ctx.moveTo(mx, my); ctx.lineTo(tx, ty); ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineWidth = 3; ctx.strokeStyle = C.truth;
    ctx.beginPath(); ctx.arc(tx, ty, 10, 0, 2 * Math.PI); ctx.stroke();
    labelAt(ctx, label, tx + 13, ty + 4);
  }
  ctx.lineWidth = 3; ctx.strokeStyle = C.yours;
  ctx.beginPath(); ctx.moveTo(mx - 8, my - 8); ctx.lineTo(mx + 8, my + 8); ctx.moveTo(mx + 8, my - 8); ctx.lineTo(mx - 8, my + 8); ctx.stroke();
  labelAt(ctx, tl('your mark'), mx + 11, my - 8);
  ctx.restore();
}

function labelAt(ctx, text, x, y) {
  ctx.font = '12px system-ui, sans-serif';
  ctx.lineWidth = 3; ctx.strokeStyle = C.light; ctx.strokeText(text, x, y);
  ctx.fillStyle = C.ink; ctx.fillText(text, x, y);
}
