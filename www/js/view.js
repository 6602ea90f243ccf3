// Painting the scene on a 2-D canvas. Nothing here computes physics: every number comes from
// the planning worker (paths, events, the heat-map bitmap painted by Rust, force grids).
// Paths are flat Float64Arrays [x0, y0, x1, y1, ...] (the packed results of the wasm API).
import { cspaceGrowth } from './util.js';
import { rings, fillGrown, traceOutline, anchorOf } from './shapes.js';
import { uniqueSegments } from './segments.js';
import { rgb } from './palette.js';
import { tl, en } from './i18n.js';

let segXY = new Float64Array(0); // the path's segments in canvas px, reused from frame to frame

// Point i of a flat path.
export const pointAt = (flat, i) => [flat[2 * i], flat[2 * i + 1]];
// Number of points of a flat path.
export const pointCount = (flat) => flat.length >> 1;

// The segments `pairs` ([i0, j0, i1, j1, ...], point indices of `path`) in canvas px, the
// distinct ones first in segXY (segments.js, ends compared at 1/16 device px); returns their count.
function distinctSegments(view, path, pairs) {
  const n = pairs.length >> 1;
  if (segXY.length < 4 * n) segXY = new Float64Array(4 * n);
  for (let q = 0; q < n; q++) {
    const [ax, ay] = view.toPx(pointAt(path, pairs[2 * q]));
    const [bx, by] = view.toPx(pointAt(path, pairs[2 * q + 1]));
    segXY[4 * q] = ax; segXY[4 * q + 1] = ay; segXY[4 * q + 2] = bx; segXY[4 * q + 3] = by;
  }
  return uniqueSegments(segXY, n, 16 * view.dpr);
}

// CSS px around the bounds (less on a narrow screen, where the map should fill the width).
const margin = (w) => (w < 500 ? 4 : 14);

// The world <-> canvas transform for `bounds` ([xmin, ymin, xmax, ymax]) on a canvas whose
// backing store is `dpr` times its CSS size. y points up in the world and down on the canvas.
// `zoom` (ours): null for the whole map fitted to the canvas, or {k, c}: k times that scale
// (1 to MAX_ZOOM) with the world point c at the canvas centre.
export const MAX_ZOOM = 40;
export function makeView(canvas, bounds, dpr, zoom = null) {
  const [x0, y0, x1, y1] = bounds;
  const w = canvas.width / dpr;
  const h = canvas.height / dpr;
  const MARGIN = margin(w);
  // Never zero or negative, even on a canvas not laid out yet.
  const fit = Math.max(1e-3, Math.min((w - 2 * MARGIN) / (x1 - x0), (h - 2 * MARGIN) / (y1 - y0)));
  const k = zoom ? Math.min(MAX_ZOOM, Math.max(1, zoom.k)) : 1;
  const scale = fit * k;
  const c = zoom && zoom.c ? zoom.c : [(x0 + x1) / 2, (y0 + y1) / 2];
  const ox = w / 2 - (c[0] - x0) * scale;
  const oy = h / 2 - (y1 - c[1]) * scale;
  return {
    scale, dpr, bounds, fit, k, size: [w, h],
    // world -> CSS px inside the canvas
    toPx: ([x, y]) => [ox + (x - x0) * scale, oy + (y1 - y) * scale],
    // CSS px inside the canvas -> world
    toWorld: (px, py) => [x0 + (px - ox) / scale, y1 - (py - oy) / scale],
    rect: { x: ox, y: oy, w: (x1 - x0) * scale, h: (y1 - y0) * scale },
  };
}

// Ours: the zoom that scales the view by `factor` about the canvas point (px, py) (the world
// point under it stays put), its centre kept on the map; null when it comes back to 1.
export function zoomAbout(view, px, py, factor) {
  const [x0, y0, x1, y1] = view.bounds;
  const k = Math.min(MAX_ZOOM, Math.max(1, view.k * factor));
  if (k <= 1.0001) return null;
  const p = view.toWorld(px, py);
  const s = view.fit * k;
  const [w, h] = view.size;
  const c = [p[0] - (px - w / 2) / s, p[1] + (py - h / 2) / s];
  return { k, c: [Math.min(x1, Math.max(x0, c[0])), Math.min(y1, Math.max(y0, c[1]))] };
}

// Ours: the zoom moved by (dx, dy) CSS px (a pan), its centre kept on the map.
export function panBy(view, zoom, dx, dy) {
  if (!zoom) return null;
  const [x0, y0, x1, y1] = view.bounds;
  const c = [zoom.c[0] - dx / view.scale, zoom.c[1] + dy / view.scale];
  return { k: zoom.k, c: [Math.min(x1, Math.max(x0, c[0])), Math.min(y1, Math.max(y0, c[1]))] };
}

function stepColor(t) {
  // Short steps (near obstacles) orange, long steps (open space) deep blue.
  const a = [230, 110, 20];
  const b = [25, 60, 200];
  const c = a.map((v, i) => Math.round(v + (b[i] - v) * Math.min(1, Math.max(0, t))));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

// A path as one dashed or solid line. Its distinct segments only (segments.js): where a run
// retraces itself (a ghost of traditional APF stuck in a trap) the repeats are skipped and the
// line goes on from the next new segment; a path that never retraces is one unbroken line as
// before. Returns the segments stroked.
function polyline(ctx, view, path, style, width, dash = []) {
  const n = pointCount(path);
  if (n < 2) return 0;
  const k = Math.max(1, Math.ceil(n / 6000)); // see the main path below
  const pairs = [];
  let last = 0;
  for (let i = k; i < n; i += k) { pairs.push(last, i); last = i; }
  pairs.push(last, n - 1);
  const m = distinctSegments(view, path, pairs);
  ctx.save();
  ctx.strokeStyle = style;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  for (let q = 0; q < m; q++) {
    const o = 4 * q;
    if (q === 0 || segXY[o] !== segXY[o - 2] || segXY[o + 1] !== segXY[o - 1]) ctx.moveTo(segXY[o], segXY[o + 1]);
    ctx.lineTo(segXY[o + 2], segXY[o + 3]);
  }
  ctx.stroke();
  ctx.restore();
  return m;
}

// Markers closer than this (px) are thinned when a run has many traps.
export const TRAP_GAP = 14;

// The traps to draw: greedily, in order, each at least TRAP_GAP px from every one kept; the
// active trap always.
export function thinTraps(traps, view, active) {
  const kept = [];
  const at = [];
  for (const t of traps) {
    const p = view.toPx(t[0].point);
    if (t[1] === active || at.every((q) => Math.hypot(p[0] - q[0], p[1] - q[1]) >= TRAP_GAP)) {
      kept.push(t);
      at.push(p);
    }
  }
  return kept;
}

// A filled shape (`trace` adds its path) with a white rim, so it shows on any background.
function rimmed(ctx, color, trace) {
  ctx.save();
  ctx.fillStyle = color;
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  trace();
  ctx.fill();
  ctx.stroke();
  ctx.restore();
}

// A filled square of half-side `size` (the goal's symbol).
export function square(ctx, [x, y], color, size = 7) {
  rimmed(ctx, color, () => ctx.rect(x - size, y - size, 2 * size, 2 * size));
}

// A filled disc of radius `size` (the start's symbol, the robot).
export function dot(ctx, [x, y], color, size = 7) {
  rimmed(ctx, color, () => ctx.arc(x, y, size, 0, 2 * Math.PI));
}

// An arrow from (x, y) by (dx, dy) px, outlined so it shows over any background.
export function arrow(ctx, x, y, dx, dy, color, width = 2.5) {
  const len = Math.hypot(dx, dy);
  if (!(len > 0.5)) return;
  const a = Math.atan2(dy, dx);
  const head = Math.min(9, 0.45 * len + 3);
  const path = () => {
    ctx.beginPath();
    ctx.moveTo(x, y); ctx.lineTo(x + dx, y + dy);
    ctx.moveTo(x + dx, y + dy); ctx.lineTo(x + dx - head * Math.cos(a - 0.45), y + dy - head * Math.sin(a - 0.45));
    ctx.moveTo(x + dx, y + dy); ctx.lineTo(x + dx - head * Math.cos(a + 0.45), y + dy - head * Math.sin(a + 0.45));
  };
  ctx.save();
  ctx.lineCap = 'round';
  ctx.strokeStyle = 'rgba(255,255,255,0.95)'; ctx.lineWidth = width + 2.5; path(); ctx.stroke();
  ctx.strokeStyle = color; ctx.lineWidth = width; path(); ctx.stroke();
  ctx.restore();
}

// The force parts drawn at the robot, in the order of the key.
export function forceParts(f) {
  if (!f) return [];
  // The labels in English (the key translates them).
  const parts = [[en('F_att, attractive (Eq. 2)'), f.attractive, '#067647']];
  if (f.kind === 'traditional') parts.push([en('F_rep, repulsive (Eq. 4)'), f.repulsive, '#c1121f']);
  else {
    parts.push([en('F_rep1, away from obstacles (Eq. 7)'), f.rep1, '#c1121f']);
    parts.push([en('F_rep2, toward the target (Eq. 8)'), f.rep2, '#e07a00']);
  }
  parts.push([en('F, resultant'), f.total, '#111111']);
  return parts;
}
const FORCE_PX = 70; // the longest force arrow at the robot, in CSS px

// Draw one frame. `s` holds what the app computed:
// { scene, params, result, improvements, heat: ImageBitmap|null, contours: Float64Array|null,
//   arrows: {nx, ny, force}|null, rrt: {path, tree}|null, ghosts: [{path, color, label}],
//   layers: {...}, selected: {kind, index}|null, robot: {index}|null, activeTrap: index|null }
// Obstacles up to this count get a dashed influence ring each; above it, their union.
export const RINGS_EACH = 60;
// The outline of the union of discs `[x, y, r]` (world units): for each disc, the arcs of its
// circle that no other disc covers, as `[x, y, r, a0, a1]` (radians, counter-clockwise, world
// frame). Neighbours come from a uniform grid of the largest diameter, so a cloud of a
// thousand overlapping discs costs a few milliseconds, not a frame of compositing.
export function unionArcs(discs) {
  const out = [];
  const n = discs.length;
  if (!n) return out;
  const X = new Float64Array(n); const Y = new Float64Array(n); const R = new Float64Array(n);
  let big = 0;
  for (let k = 0; k < n; k++) { X[k] = discs[k][0]; Y[k] = discs[k][1]; R[k] = discs[k][2]; if (R[k] > big) big = R[k]; }
  const cell = Math.max(1e-9, 2 * big);
  // Cells as sorted runs of disc indices (counting sort on the cell key).
  let minI = Infinity; let minJ = Infinity; let maxI = -Infinity; let maxJ = -Infinity;
  const ci = new Int32Array(n); const cj = new Int32Array(n);
  for (let k = 0; k < n; k++) {
    ci[k] = Math.floor(X[k] / cell); cj[k] = Math.floor(Y[k] / cell);
    if (ci[k] < minI) minI = ci[k]; if (ci[k] > maxI) maxI = ci[k];
    if (cj[k] < minJ) minJ = cj[k]; if (cj[k] > maxJ) maxJ = cj[k];
  }
  const w = maxI - minI + 1; const h = maxJ - minJ + 1;
  const start = new Int32Array(w * h + 1);
  for (let k = 0; k < n; k++) start[(ci[k] - minI) * h + (cj[k] - minJ) + 1] += 1;
  for (let c = 0; c < w * h; c++) start[c + 1] += start[c];
  const fill = start.slice(0, w * h);
  const order = new Int32Array(n);
  for (let k = 0; k < n; k++) order[fill[(ci[k] - minI) * h + (cj[k] - minJ)]++] = k;
  const TAU = 2 * Math.PI;
  let lo = new Float64Array(64); let hi = new Float64Array(64);
  const idx = [];
  for (let k = 0; k < n; k++) {
    const x = X[k]; const y = Y[k]; const r = R[k];
    if (!(r > 0)) continue;
    let m = 0;
    let hidden = false;
    for (let a = Math.max(0, ci[k] - minI - 1); a <= Math.min(w - 1, ci[k] - minI + 1) && !hidden; a++) {
      for (let b = Math.max(0, cj[k] - minJ - 1); b <= Math.min(h - 1, cj[k] - minJ + 1) && !hidden; b++) {
        const c = a * h + b;
        for (let q = start[c]; q < start[c + 1]; q++) {
          const o = order[q];
          if (o === k) continue;
          const dx = X[o] - x; const dy = Y[o] - y; const r2 = R[o];
          const dist = Math.sqrt(dx * dx + dy * dy);
          if (dist >= r + r2) continue;
          // Inside the other disc (a tie keeps the lower index's circle): no outline.
          if (dist + r < r2 || (dist + r === r2 && o < k)) { hidden = true; break; }
          if (dist + r2 <= r) continue; // the other lies inside this one
          const mid = Math.atan2(dy, dx);
          const half = Math.acos(Math.max(-1, Math.min(1, (r * r + dist * dist - r2 * r2) / (2 * r * dist))));
          if (m === lo.length) { const l2 = new Float64Array(2 * m); l2.set(lo); lo = l2; const h2 = new Float64Array(2 * m); h2.set(hi); hi = h2; }
          lo[m] = mid - half; hi[m] = mid + half; m += 1;
        }
      }
    }
    if (hidden) continue;
    if (!m) { out.push([x, y, r, 0, TAU]); continue; }
    // The covered intervals on [0, 2 pi), one wrapping past 2 pi split in two; the gaps
    // between them are the arcs of the outline.
    let m2 = m;
    for (let q = 0; q < m; q++) {
      let t = lo[q] % TAU; if (t < 0) t += TAU;
      const len = Math.min(TAU, hi[q] - lo[q]);
      lo[q] = t; hi[q] = t + len;
      if (hi[q] > TAU) {
        if (m2 === lo.length) { const l2 = new Float64Array(2 * m2); l2.set(lo); lo = l2; const h2 = new Float64Array(2 * m2); h2.set(hi); hi = h2; }
        lo[m2] = 0; hi[m2] = hi[q] - TAU; m2 += 1;
        hi[q] = TAU;
      }
    }
    idx.length = m2;
    for (let q = 0; q < m2; q++) idx[q] = q;
    idx.sort((p, q) => lo[p] - lo[q]);
    let end = 0;
    for (let q = 0; q < m2 && end < TAU; q++) {
      const s0 = lo[idx[q]];
      if (s0 > end) out.push([x, y, r, end, s0]);
      if (hi[idx[q]] > end) end = hi[idx[q]];
    }
    if (end < TAU) out.push([x, y, r, end, TAU]);
  }
  return out;
}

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
  fillGrown(ctx, view, obstacles, grow, 'rgba(30,30,30,0.05)');
  ctx.strokeStyle = 'rgba(30,30,30,0.55)';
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
  // of their union and its outline (ours, issue 30).
  if (layers.influence && obstacles.length > 0) {
    ctx.save();
    if (!many) {
      ctx.setLineDash([4, 4]);
      ctx.strokeStyle = 'rgba(30,30,30,0.35)';
      ctx.lineWidth = 1;
      ctx.beginPath();
      for (const o of obstacles) if (!rings(o)) traceOutline(ctx, view, o, params.rho0);
      ctx.stroke();
      // A shape's influence region (its outline swept by rho0) is shaded, not outlined.
      const shapes = obstacles.filter((o) => rings(o));
      if (shapes.length) fillGrown(ctx, view, shapes, params.rho0, 'rgba(30,30,30,0.05)');
    } else {
      influenceUnion(ctx, view, obstacles, params.rho0);
    }
    ctx.restore();
  }
  // Ours (issue 20): the configuration space, each obstacle grown by the vehicle's radius
  // (solid rim) and by the safety margin our `inflate` keeps (shaded): where the vehicle's
  // centre may not go.
  if (layers.cspace && g) {
    ctx.save();
    fillGrown(ctx, view, obstacles, g.footprint + g.margin, 'rgba(230,120,20,0.28)');
    fillGrown(ctx, view, obstacles, g.footprint, 'rgba(200,90,10,0.45)');
    // The discs' solid rim (a shape's grown outline is its shaded edge).
    ctx.beginPath();
    for (const o of obstacles) if (!rings(o)) traceOutline(ctx, view, o, g.footprint);
    ctx.strokeStyle = 'rgba(160,70,0,0.9)';
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.restore();
  }
  fillGrown(ctx, view, obstacles, 0, '#3d4450', 2);
}

const LAYER_CACHE = new WeakMap(); // canvas -> {token, key, canvas}: the still obstacles of a drag
let sceneGeneration = 0;
// A change of the scene that is not the drag's own move (an undo or a load during a drag)
// makes the kept picture of the still obstacles stale: the next frame draws them again.
export const sceneReplaced = () => { sceneGeneration += 1; };

export function draw(ctx, view, s) {
  const { scene, params, layers } = s;
  const { dpr } = view;
  // What was drawn: the path's and the ghosts' segments stroked (distinct ones only).
  const info = { segments: 0, ghostSegments: 0 };
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, ctx.canvas.width / dpr, ctx.canvas.height / dpr);
  ctx.fillStyle = '#eef1f4';
  ctx.fillRect(0, 0, ctx.canvas.width / dpr, ctx.canvas.height / dpr);
  const r = view.rect;

  if (layers.heat && s.heat) {
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(s.heat, r.x, r.y, r.w, r.h);
  } else {
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(r.x, r.y, r.w, r.h);
  }
  ctx.strokeStyle = '#8c959f';
  ctx.lineWidth = 1;
  ctx.strokeRect(r.x, r.y, r.w, r.h);

  if (layers.contours && s.contours) {
    ctx.save();
    ctx.strokeStyle = 'rgba(255,255,255,0.55)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    const c = s.contours;
    for (let i = 0; i + 3 < c.length; i += 4) {
      const [ax, ay] = view.toPx([c[i], c[i + 1]]);
      const [bx, by] = view.toPx([c[i + 2], c[i + 3]]);
      ctx.moveTo(ax, ay); ctx.lineTo(bx, by);
    }
    ctx.stroke();
    ctx.restore();
  }

  // Ours (issue 31): what the robot saw, its occupancy grid: unknown grey over the map, the
  // cells its beams crossed white (free), those they hit black (occupied), the rest of what
  // they touched left grey (unknown).
  if (layers.seen && s.seen) {
    const g = s.seen;
    const [x0, y0, x1, y1] = scene.bounds;
    const [ax, ay] = view.toPx([x0, y1]);
    const [bx, by] = view.toPx([x1, y0]);
    const side = g.cell * view.scale;
    ctx.save();
    ctx.fillStyle = 'rgba(80,80,80,0.55)';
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
    cells(g.free, 'rgba(255,255,255,0.8)');
    cells(g.occupied, 'rgba(0,0,0,0.85)');
    ctx.restore();
  }

  // Obstacles, their influence and the configuration space (obstacleLayers). While one
  // obstacle (or the start or goal) is dragged in a crowded scene the others stand still:
  // their picture is kept in an offscreen canvas for the drag and only the dragged one is
  // drawn (ours, issue 34: a thousand shapes' influence bands are a few ms a frame).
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
    ctx.strokeStyle = '#ffb000';
    ctx.lineWidth = 3;
    ctx.beginPath();
    traceOutline(ctx, view, o, 0, 2);
    ctx.stroke();
  }

  if (layers.arrows && s.arrows) {
    const { nx, ny, force } = s.arrows;
    const [x0, y0, x1, y1] = scene.bounds;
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
    // Dark under light: visible on the heat map's dark and light colours and on white.
    ctx.strokeStyle = 'rgba(20,20,20,0.8)'; ctx.lineWidth = 3; ctx.stroke();
    ctx.strokeStyle = 'rgba(255,255,255,0.95)'; ctx.lineWidth = 1.2; ctx.stroke();
    ctx.restore();
  }

  if (layers.rrt && s.rrt) {
    ctx.save();
    ctx.strokeStyle = 'rgba(120,40,160,0.25)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    const t = s.rrt.tree;
    // Ours (issue 20): the tree as grown so far (edges in the order RRT added them); its
    // path only once the whole tree is shown.
    const grow = s.rrtGrow ?? 1;
    const edges = Math.floor(t.length / 4);
    const shown = grow >= 1 ? edges : Math.floor(edges * Math.max(0, grow));
    for (let i = 0; i < 4 * shown; i += 4) {
      const [ax, ay] = view.toPx([t[i], t[i + 1]]);
      const [bx, by] = view.toPx([t[i + 2], t[i + 3]]);
      ctx.moveTo(ax, ay); ctx.lineTo(bx, by);
    }
    ctx.stroke();
    ctx.restore();
    if (shown >= edges) polyline(ctx, view, s.rrt.path, rgb('rrt'), 2.5);
  }

  const res = s.result;
  if (layers.path && res && pointCount(res.path) > 1) {
    ctx.save();
    ctx.lineWidth = 3;
    ctx.lineCap = 'round';
    // Colours follow the run's own step sizes (bins of about equal counts, see util.stepBins).
    const bins = s.bins && s.bins.edges.length > 2 ? s.bins : null;
    const adaptive = !!bins;
    const nb = bins ? bins.edges.length - 1 : 1;
    // A path of a huge iteration budget is drawn through its display indices (at most 6000
    // segments), so a million-step run still repaints in milliseconds; segments are grouped
    // into 16 colour bands (one stroke each) instead of one stroke per segment.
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
      info.segments += m;
      ctx.beginPath();
      for (let q = 0; q < m; q++) { ctx.moveTo(segXY[4 * q], segXY[4 * q + 1]); ctx.lineTo(segXY[4 * q + 2], segXY[4 * q + 3]); }
      ctx.stroke();
    });
    ctx.restore();
  }

  // Compare ghosts and the yardstick over the current path (dashed, so both stay visible).
  for (const g of s.ghosts) info.ghostSegments += polyline(ctx, view, g.path, g.color, g.width ?? 2.5, g.dash ?? [7, 5]);

  if (layers.events && res) {
    // During playback a trap appears when the robot gets there and stays highlighted until
    // its release; otherwise every trap of the run is shown. Markers are batched per style.
    const upTo = s.robot ? s.robot.index : Infinity;
    const all = res.events.map((e, i) => [e, i]).filter(([e]) => e.kind === 'trap' && e.step <= upTo);
    // Many traps (a stall that re-traps hundreds of times) would bury the map: a trap whose
    // point lies within TRAP_GAP px of one already drawn is left out (the active one never);
    // the key says how many are shown.
    const traps = all.length > 20 ? thinTraps(all, view, s.activeTrap) : all;
    s.trapMarkers = { shown: traps.length, total: all.length };
    const dashed = traps.length <= 60;
    const styles = [
      { pick: ([e, i]) => s.activeTrap !== i && e.escape, color: '#ff006e', size: 7, width: 1.5 },
      { pick: ([e, i]) => s.activeTrap !== i && !e.escape, color: 'rgba(193,18,31,0.6)', size: 7, width: 1.5 },
      { pick: ([, i]) => s.activeTrap === i, color: '#ff006e', size: 9, width: 2.5 },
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
      ctx.strokeStyle = st.size > 7 ? '#ff006e' : '#c1121f';
      ctx.beginPath();
      for (const [e] of mine) {
        const [x, y] = view.toPx(e.point);
        ctx.moveTo(x - z, y - z); ctx.lineTo(x + z, y + z);
        ctx.moveTo(x + z, y - z); ctx.lineTo(x - z, y + z);
      }
      ctx.stroke();
      ctx.restore();
    }
  }

  // Ours (the vehicle): obstacle velocities (an arrow for one second of motion), the start
  // heading, the vehicle's disc to scale, its sensor range and LiDAR hits.
  const v = s.vehicle;
  if (v) {
    for (const o of scene.obstacles) {
      // A keyframed trajectory (ours): its route, dashed, through every keyframe.
      if (o.trajectory && o.trajectory.keyframes.length > 1) {
        ctx.save();
        ctx.strokeStyle = 'rgba(122,60,200,0.7)'; ctx.lineWidth = 1.5; ctx.setLineDash([4, 4]);
        ctx.beginPath();
        o.trajectory.keyframes.forEach(([, x, y], k) => { const [px, py] = view.toPx([x, y]); if (k) ctx.lineTo(px, py); else ctx.moveTo(px, py); });
        if (o.trajectory.loop) ctx.closePath();
        ctx.stroke();
        ctx.restore();
        continue;
      }
      if (!o.velocity || !(o.velocity[0] || o.velocity[1])) continue;
      const [cx, cy] = view.toPx(anchorOf(o));
      arrow(ctx, cx, cy, o.velocity[0] * view.scale, -o.velocity[1] * view.scale, '#7a3cc8', 2);
    }
    const [vx, vy] = view.toPx(v.at);
    if (v.range !== null) {
      ctx.save();
      ctx.strokeStyle = 'rgba(31,111,235,0.8)'; ctx.lineWidth = 1.5; ctx.setLineDash([6, 4]);
      ctx.beginPath(); ctx.arc(vx, vy, v.range * view.scale, 0, 2 * Math.PI); ctx.stroke();
      ctx.restore();
    }
    if (v.rays && v.rays.length) {
      ctx.save();
      ctx.strokeStyle = 'rgba(224,122,0,0.45)'; ctx.lineWidth = 1;
      ctx.beginPath();
      for (let i = 0; i + 1 < v.rays.length; i += 2) {
        const [hx, hy] = view.toPx([v.rays[i], v.rays[i + 1]]);
        ctx.moveTo(vx, vy); ctx.lineTo(hx, hy);
      }
      ctx.stroke();
      ctx.fillStyle = '#e07a00';
      ctx.beginPath();
      for (let i = 0; i + 1 < v.rays.length; i += 2) {
        const [hx, hy] = view.toPx([v.rays[i], v.rays[i + 1]]);
        ctx.moveTo(hx + 2, hy); ctx.arc(hx, hy, 2, 0, 2 * Math.PI);
      }
      ctx.fill();
      ctx.restore();
    }
    // Ours (issue 31): the tracks the LiDAR keeps (dashed: the disc it estimates, grown by
    // the footprint as the scan sees it; the arrow: its velocity, 1 s of motion; grey until
    // the velocity is trusted).
    if (v.tracks && v.tracks.tracks.length) {
      const tr = v.tracks.tracks;
      ctx.save();
      ctx.setLineDash([5, 3]); ctx.lineWidth = 1.5;
      for (let i = 0; i + 5 < tr.length; i += 6) {
        const [cx, cy] = view.toPx([tr[i], tr[i + 1]]);
        const known = tr[i + 5] > 0;
        ctx.strokeStyle = known ? 'rgba(200,90,0,0.95)' : 'rgba(120,120,120,0.9)';
        ctx.beginPath(); ctx.arc(cx, cy, tr[i + 4] * view.scale, 0, 2 * Math.PI); ctx.stroke();
        if (known && (tr[i + 2] || tr[i + 3])) arrow(ctx, cx, cy, tr[i + 2] * view.scale, -tr[i + 3] * view.scale, 'rgba(200,90,0,0.95)', 2);
      }
      ctx.restore();
    }
    if (v.radius > 0) {
      ctx.save();
      ctx.fillStyle = 'rgba(255,255,255,0.35)'; ctx.strokeStyle = '#111'; ctx.lineWidth = 1.5; ctx.setLineDash([3, 2]);
      ctx.beginPath(); ctx.arc(vx, vy, v.radius * view.scale, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.restore();
    }
    if (v.heading !== null || s.params.min_turn_radius > 0) {
      const h = v.heading ?? Math.atan2(scene.goal[1] - scene.start[1], scene.goal[0] - scene.start[0]);
      const [sx, sy] = view.toPx(scene.start);
      arrow(ctx, sx, sy, 26 * Math.cos(h), -26 * Math.sin(h), '#067647', 2.5);
    }
  }

  // Goal with its tolerance ring, start, robot.
  const g = view.toPx(scene.goal);
  ctx.save();
  ctx.strokeStyle = '#b42318';
  ctx.setLineDash([2, 3]);
  ctx.beginPath(); ctx.arc(g[0], g[1], params.goal_tolerance * view.scale, 0, 2 * Math.PI); ctx.stroke();
  ctx.restore();
  // The goal is a square and the start a disc: they differ in shape, not only in colour.
  square(ctx, g, '#b42318', 8);
  dot(ctx, view.toPx(scene.start), '#067647', 8);
  if (s.mark) {
    const [mx, my] = view.toPx(s.mark.at);
    const mr = Math.max(8, s.mark.r * view.scale);
    ctx.save();
    ctx.lineWidth = 3; ctx.setLineDash([6, 4]);
    ctx.strokeStyle = '#111'; ctx.beginPath(); ctx.arc(mx, my, mr, 0, 2 * Math.PI); ctx.stroke();
    ctx.strokeStyle = '#ffd60a'; ctx.lineDashOffset = 5; ctx.beginPath(); ctx.arc(mx, my, mr, 0, 2 * Math.PI); ctx.stroke();
    ctx.restore();
  }
  if (s.prediction) drawPrediction(ctx, view, s.prediction);
  for (const [kind, p] of [['start', scene.start], ['goal', scene.goal]]) {
    if (s.selected && s.selected.kind === kind) {
      const [x, y] = view.toPx(p);
      ctx.strokeStyle = '#ffb000'; ctx.lineWidth = 3;
      ctx.beginPath(); ctx.arc(x, y, 11, 0, 2 * Math.PI); ctx.stroke();
    }
  }
  if (s.handles && s.handles.length) drawHandles(ctx, view, s.handles);
  if (s.draft) drawDraft(ctx, view, s.draft);
  if (s.robot && res && pointCount(res.path)) {
    const p = pointAt(res.path, Math.min(s.robot.index, pointCount(res.path) - 1));
    const [x, y] = view.toPx(p);
    ctx.fillStyle = '#ffffff'; ctx.strokeStyle = '#111'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(x, y, 7, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    // The forces at the robot, to one scale: the longest part is FORCE_PX long.
    const parts = forceParts(s.robotForces);
    const top = Math.max(...parts.map(([, v]) => Math.hypot(v[0], v[1])), 0);
    if (top > 0 && Number.isFinite(top)) {
      for (const [, v, color] of parts) arrow(ctx, x, y, (v[0] / top) * FORCE_PX, -(v[1] / top) * FORCE_PX, color, 2.5);
    }
  }
  return info;
}

// Colour of step-size bin b of n: orange (short steps, near obstacles) to deep blue (long).
export function binColor(b, n) {
  return stepColor(n <= 1 ? 1 : b / (n - 1));
}

// Ours (issue 34): the handles of the selected shape (a round grip each; the turn handle is
// joined to the shape's pivot by a thin line) and the shape being drawn (dashed, in blue).
function drawHandles(ctx, view, handles) {
  ctx.save();
  for (const h of handles) {
    const [x, y] = view.toPx(h.at);
    if (h.kind === 'turn' && h.pivot) {
      const [px, py] = view.toPx(h.pivot);
      ctx.strokeStyle = '#ffb000'; ctx.lineWidth = 1.5; ctx.setLineDash([3, 3]);
      ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(x, y); ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.fillStyle = h.kind === 'turn' ? '#ffb000' : '#ffffff';
    ctx.strokeStyle = '#111'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(x, y, 6, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
  }
  ctx.restore();
}

function drawDraft(ctx, view, { outline, line }) {
  ctx.save();
  ctx.strokeStyle = '#0b57d0'; ctx.lineWidth = 2; ctx.setLineDash([6, 4]);
  ctx.fillStyle = 'rgba(11,87,208,0.25)';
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
    ctx.fillStyle = '#0b57d0';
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
    ctx.strokeStyle = '#111'; ctx.lineWidth = 1.5; ctx.setLineDash([2, 3]);
    ctx.beginPath(); ctx.moveTo(mx, my); ctx.lineTo(tx, ty); ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineWidth = 3; ctx.strokeStyle = '#7a2e98';
    ctx.beginPath(); ctx.arc(tx, ty, 10, 0, 2 * Math.PI); ctx.stroke();
    labelAt(ctx, label, tx + 13, ty + 4);
  }
  ctx.lineWidth = 3; ctx.strokeStyle = '#0b57d0';
  ctx.beginPath(); ctx.moveTo(mx - 8, my - 8); ctx.lineTo(mx + 8, my + 8); ctx.moveTo(mx + 8, my - 8); ctx.lineTo(mx - 8, my + 8); ctx.stroke();
  labelAt(ctx, tl('your mark'), mx + 11, my - 8);
  ctx.restore();
}

function labelAt(ctx, text, x, y) {
  ctx.font = '12px system-ui, sans-serif';
  ctx.lineWidth = 3; ctx.strokeStyle = '#ffffff'; ctx.strokeText(text, x, y);
  ctx.fillStyle = '#111'; ctx.fillText(text, x, y);
}
