// The map's view and its drawing vocabulary: the world <-> canvas transform and zoom, path
// helpers, symbols (square, dot, arrow), the force parts, the union of influence discs and the
// step colours. The layers themselves are painted by layers.js. Paths are flat
// Float64Arrays [x0, y0, x1, y1, ...] (the packed results of the wasm API).
import { C } from './colors.js';
import { uniqueSegments } from './segments.js';
import { en } from '../i18n.js';

export let segXY = new Float64Array(0); // the path's segments in canvas px, reused from frame to frame

// Point i of a flat path.
export const pointAt = (flat, i) => [flat[2 * i], flat[2 * i + 1]];
// Number of points of a flat path.
export const pointCount = (flat) => flat.length >> 1;

// The segments `pairs` ([i0, j0, i1, j1, ...], point indices of `path`) in canvas px, the
// distinct ones first in segXY (segments.js, ends compared at 1/16 device px); returns their count.
export function distinctSegments(view, path, pairs) {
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
export function polyline(ctx, view, path, style, width, dash = []) {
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
  ctx.strokeStyle = C.light;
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
  ctx.strokeStyle = C.halo; ctx.lineWidth = width + 2.5; path(); ctx.stroke();
  ctx.strokeStyle = color; ctx.lineWidth = width; path(); ctx.stroke();
  ctx.restore();
}

// The force parts drawn at the robot, in the order of the key.
export function forceParts(f) {
  if (!f) return [];
  // The labels in English (the key translates them).
  const parts = [[en('F_att, attractive (Eq. 2)'), f.attractive, C.attract]];
  if (f.kind === 'traditional') parts.push([en('F_rep, repulsive (Eq. 4)'), f.repulsive, C.repel]);
  else {
    parts.push([en('F_rep1, away from obstacles (Eq. 7)'), f.rep1, C.repel]);
    parts.push([en('F_rep2, toward the target (Eq. 8)'), f.rep2, C.pull]);
  }
  parts.push([en('F, resultant'), f.total, C.ink]);
  return parts;
}
export const FORCE_PX = 70; // the longest force arrow at the robot, in CSS px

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

// Colour of step-size bin b of n: orange (short steps, near obstacles) to deep blue (long).
export function binColor(b, n) {
  return stepColor(n <= 1 ? 1 : b / (n - 1));
}

