// Painting the scene on a 2-D canvas. Nothing here computes physics: every number comes from
// the planning worker (paths, events, the heat-map bitmap painted by Rust, force grids).
// Paths are flat Float64Arrays [x0, y0, x1, y1, ...] (the packed results of the wasm API).

// Point i of a flat path.
export const pointAt = (flat, i) => [flat[2 * i], flat[2 * i + 1]];
// Number of points of a flat path.
export const pointCount = (flat) => flat.length >> 1;

import { heatTicks } from './util.js';

// CSS px around the bounds (less on a narrow screen, where the map should fill the width).
const margin = (w) => (w < 500 ? 4 : 14);

// The world <-> canvas transform for `bounds` ([xmin, ymin, xmax, ymax]) on a canvas whose
// backing store is `dpr` times its CSS size. y points up in the world and down on the canvas.
export function makeView(canvas, bounds, dpr) {
  const [x0, y0, x1, y1] = bounds;
  const w = canvas.width / dpr;
  const h = canvas.height / dpr;
  const MARGIN = margin(w);
  // Never zero or negative, even on a canvas not laid out yet.
  const scale = Math.max(1e-3, Math.min((w - 2 * MARGIN) / (x1 - x0), (h - 2 * MARGIN) / (y1 - y0)));
  const ox = (w - scale * (x1 - x0)) / 2;
  const oy = (h - scale * (y1 - y0)) / 2;
  return {
    scale, dpr, bounds,
    // world -> CSS px inside the canvas
    toPx: ([x, y]) => [ox + (x - x0) * scale, oy + (y1 - y) * scale],
    // CSS px inside the canvas -> world
    toWorld: (px, py) => [x0 + (px - ox) / scale, y1 - (py - oy) / scale],
    rect: { x: ox, y: oy, w: (x1 - x0) * scale, h: (y1 - y0) * scale },
  };
}

function stepColor(t) {
  // Short steps (near obstacles) orange, long steps (open space) deep blue.
  const a = [230, 110, 20];
  const b = [25, 60, 200];
  const c = a.map((v, i) => Math.round(v + (b[i] - v) * Math.min(1, Math.max(0, t))));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

function polyline(ctx, view, path, style, width, dash = []) {
  const n = pointCount(path);
  if (n < 2) return;
  ctx.save();
  ctx.strokeStyle = style;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  const k = Math.max(1, Math.ceil(n / 6000)); // see the main path below
  for (let i = 0; i < n; i += k) {
    const [x, y] = view.toPx(pointAt(path, i));
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  const [ex, ey] = view.toPx(pointAt(path, n - 1));
  ctx.lineTo(ex, ey);
  ctx.stroke();
  ctx.restore();
}

function dot(ctx, [x, y], color, size = 7) {
  ctx.save();
  ctx.fillStyle = color;
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(x, y, size, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  ctx.restore();
}

// An arrow from (x, y) by (dx, dy) px, outlined so it shows over any background.
function arrow(ctx, x, y, dx, dy, color, width = 2.5) {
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
  const parts = [['F_att, attractive (Eq. 2)', f.attractive, '#067647']];
  if (f.kind === 'traditional') parts.push(['F_rep, repulsive (Eq. 4)', f.repulsive, '#c1121f']);
  else {
    parts.push(['F_rep1, away from obstacles (Eq. 7)', f.rep1, '#c1121f']);
    parts.push(['F_rep2, toward the target (Eq. 8)', f.rep2, '#e07a00']);
  }
  parts.push(['F, resultant', f.total, '#111111']);
  return parts;
}
const FORCE_PX = 70; // the longest force arrow at the robot, in CSS px

// Draw one frame. `s` holds what the app computed:
// { scene, params, result, improvements, heat: ImageBitmap|null, contours: Float64Array|null,
//   arrows: {nx, ny, force}|null, rrt: {path, tree}|null, ghosts: [{path, color, label}],
//   layers: {...}, selected: {kind, index}|null, robot: {index}|null, activeTrap: index|null }
export function draw(ctx, view, s) {
  const { scene, params, layers } = s;
  const { dpr } = view;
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

  // Obstacles and their influence discs (radius r + rho0, measured from the surface), each
  // kind batched into one path: a cloud of a thousand discs is two fills and one stroke.
  // Influence rings of hundreds of obstacles are clutter (and cost a frame): drawn up to 300,
  // dashed up to 60 (dashes are slow to rasterise).
  const n = scene.obstacles.length;
  if (layers.influence && n <= 300) {
    ctx.save();
    if (n <= 60) ctx.setLineDash([4, 4]);
    ctx.strokeStyle = 'rgba(30,30,30,0.35)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (const o of scene.obstacles) {
      const [cx, cy] = view.toPx(o.center);
      const rr = (o.radius + params.rho0) * view.scale;
      ctx.moveTo(cx + rr, cy);
      ctx.arc(cx, cy, rr, 0, 2 * Math.PI);
    }
    ctx.stroke();
    ctx.restore();
  }
  ctx.fillStyle = '#3d4450';
  ctx.beginPath();
  for (const o of scene.obstacles) {
    const [cx, cy] = view.toPx(o.center);
    const rr = Math.max(2, o.radius * view.scale);
    ctx.moveTo(cx + rr, cy);
    ctx.arc(cx, cy, rr, 0, 2 * Math.PI);
  }
  ctx.fill();
  if (s.selected && s.selected.kind === 'obstacle' && s.selected.index < n) {
    const o = scene.obstacles[s.selected.index];
    const [cx, cy] = view.toPx(o.center);
    ctx.strokeStyle = '#ffb000';
    ctx.lineWidth = 3;
    ctx.beginPath();
    ctx.arc(cx, cy, Math.max(2, o.radius * view.scale), 0, 2 * Math.PI);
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
    for (let i = 0; i + 3 < t.length; i += 4) {
      const [ax, ay] = view.toPx([t[i], t[i + 1]]);
      const [bx, by] = view.toPx([t[i + 2], t[i + 3]]);
      ctx.moveTo(ax, ay); ctx.lineTo(bx, by);
    }
    ctx.stroke();
    ctx.restore();
    polyline(ctx, view, s.rrt.path, 'rgb(130,40,170)', 2.5);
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
    // A path of a huge iteration budget is drawn through every k-th point (at most 6000
    // segments), so a million-step run still repaints in milliseconds; segments are grouped
    // into 16 colour bands (one stroke each) instead of one stroke per segment.
    const np = pointCount(res.path);
    const k = Math.max(1, Math.ceil(np / 6000));
    const bands = Array.from({ length: nb }, () => []);
    for (let i = k; i < np + k - 1; i += k) {
      const j = Math.min(i, np - 1);
      const b = adaptive ? bins.bin(res.steps[j - 1]) : 0;
      bands[b].push(j - Math.min(k, j), j);
    }
    bands.forEach((segs, b) => {
      if (!segs.length) return;
      ctx.strokeStyle = adaptive ? binColor(b, nb) : '#d62828';
      ctx.beginPath();
      for (let q = 0; q < segs.length; q += 2) {
        const [ax, ay] = view.toPx(pointAt(res.path, segs[q]));
        const [bx, by] = view.toPx(pointAt(res.path, segs[q + 1]));
        ctx.moveTo(ax, ay); ctx.lineTo(bx, by);
      }
      ctx.stroke();
    });
    ctx.restore();
  }

  // Compare ghosts and the yardstick over the current path (dashed, so both stay visible).
  for (const g of s.ghosts) polyline(ctx, view, g.path, g.color, g.width ?? 2.5, g.dash ?? [7, 5]);

  if (layers.events && res) {
    // During playback a trap appears when the robot gets there and stays highlighted until
    // its release; otherwise every trap of the run is shown. Markers are batched per style.
    const upTo = s.robot ? s.robot.index : Infinity;
    const traps = res.events.map((e, i) => [e, i]).filter(([e]) => e.kind === 'trap' && e.step <= upTo);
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
      if (!o.velocity || !(o.velocity[0] || o.velocity[1])) continue;
      const [cx, cy] = view.toPx(o.center);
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
  dot(ctx, g, '#b42318', 8);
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
  for (const [kind, p] of [['start', scene.start], ['goal', scene.goal]]) {
    if (s.selected && s.selected.kind === kind) {
      const [x, y] = view.toPx(p);
      ctx.strokeStyle = '#ffb000'; ctx.lineWidth = 3;
      ctx.beginPath(); ctx.arc(x, y, 11, 0, 2 * Math.PI); ctx.stroke();
    }
  }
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
}

// Colour of step-size bin b of n: orange (short steps, near obstacles) to deep blue (long).
export function binColor(b, n) {
  return stepColor(n <= 1 ? 1 : b / (n - 1));
}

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
  items.push([sw((c, x, y) => dot(c, [x + 11, y], '#067647', 6)), 'start (drag it, or key s)']);
  items.push([sw((c, x, y) => { dot(c, [x + 11, y], '#b42318', 6); c.strokeStyle = '#b42318'; c.setLineDash([2, 3]); c.beginPath(); c.arc(x + 11, y, 9, 0, 7); c.stroke(); }),
    'goal, dashed: goal tolerance (drag it, or key g)']);
  items.push([sw((c, x, y) => { c.fillStyle = '#3d4450'; c.beginPath(); c.arc(x + 11, y, 6, 0, 7); c.fill(); }), 'obstacle (drag; wheel, +/- or pinch resize)']);
  if (L.influence && f.scene.obstacles.length <= 300) {
    items.push([sw((c, x, y) => { c.strokeStyle = 'rgba(30,30,30,0.6)'; c.setLineDash([4, 4]); c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }),
      'influence radius rho0 around an obstacle']);
  }
  if (f.selected) items.push([sw((c, x, y) => { c.strokeStyle = '#ffb000'; c.lineWidth = 3; c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }), 'selected (Esc deselects)']);
  const res = f.result;
  if (L.path && res) {
    const bins = f.bins && f.bins.edges.length > 2 ? f.bins : null;
    if (bins) {
      const n = bins.edges.length - 1;
      for (let b = 0; b < n; b++) {
        const [a, z] = [bins.edges[b], bins.edges[b + 1]];
        items.push([line(binColor(b, n)), a === z ? `path, step ${a.toFixed(3)} m` : `path, step ${a.toFixed(3)}-${z.toFixed(3)} m`]);
      }
    } else {
      const st = res.steps && res.steps.length ? res.steps[0] : null;
      items.push([line('#d62828'), `path${st !== null ? `, fixed step ${st.toFixed(3)} m` : ''}`]);
    }
  }
  if (L.events && res && res.events.some((e) => e.kind === 'trap')) {
    items.push([sw((c, x, y) => { c.strokeStyle = '#c1121f'; c.lineWidth = 2.5; c.beginPath(); c.moveTo(x + 6, y - 5); c.lineTo(x + 16, y + 5); c.moveTo(x + 16, y - 5); c.lineTo(x + 6, y + 5); c.stroke(); }),
      'x: trap detected (Eq. 9)']);
    items.push([sw((c, x, y) => { c.strokeStyle = '#ff006e'; c.lineWidth = 2.5; c.beginPath(); c.moveTo(x + 11, y - 6); c.lineTo(x + 17, y); c.lineTo(x + 11, y + 6); c.lineTo(x + 5, y); c.closePath(); c.stroke(); }),
      'diamond: its virtual sub-goal (Eq. 10)']);
    items.push([line('#ff006e', [3, 3], 1.5), 'dashes: trap to sub-goal']);
  }
  for (const g of f.ghosts) items.push([line(g.color, g.dash ?? [7, 5], g.width ?? 2.5), g.label === 'shortest possible (yardstick)' ? g.label : `compare: ${g.label}`]);
  if (L.rrt && f.rrt) items.push([line('rgb(130,40,170)', [], 2.5), 'RRT path (thin: its tree)']);
  if (L.arrows && f.arrows) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, 'rgba(255,255,255,0.95)', 1.2)), 'force direction of the field']);
  if (L.contours && f.contours) items.push([line('rgba(120,120,120,0.9)', [], 1), 'equipotential contour']);
  if (f.robot) items.push([sw((c, x, y) => { c.fillStyle = '#fff'; c.strokeStyle = '#111'; c.lineWidth = 2; c.beginPath(); c.arc(x + 11, y, 6, 0, 7); c.fill(); c.stroke(); }), 'robot (playback)']);
  for (const [label, , color] of forceParts(f.robotForces)) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, color, 2.5)), `${label}, to scale`]);
  const v = f.vehicle;
  if (v) {
    if (f.scene.obstacles.some((o) => o.velocity && (o.velocity[0] || o.velocity[1]))) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, '#7a3cc8', 2)), `obstacle velocity (1 s of motion)${v.t > 0 ? `; shown at t = ${v.t.toFixed(1)} s` : ''}`]);
    if (v.radius > 0) items.push([sw((c, x, y) => { c.strokeStyle = '#111'; c.setLineDash([3, 2]); c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }), `vehicle, to scale (robot_radius ${v.radius} m)`]);
    if (v.range !== null) items.push([sw((c, x, y) => { c.strokeStyle = 'rgba(31,111,235,0.8)'; c.setLineDash([4, 3]); c.beginPath(); c.arc(x + 11, y, 8, 0, 7); c.stroke(); }), `sensor range ${v.range} m`]);
    if (v.rays && v.rays.length) items.push([sw((c, x, y) => { c.fillStyle = '#e07a00'; c.beginPath(); c.arc(x + 11, y, 3, 0, 7); c.fill(); }), `LiDAR hits (${v.rays.length / 2} of ${f.params.lidar_beams} beams)`]);
    if (f.params.min_turn_radius > 0) items.push([sw((c, x, y) => arrow(c, x + 2, y, 18, 0, '#067647', 2.5)), `start heading (turning radius ${f.params.min_turn_radius} m)`]);
  }
  if (f.mark) items.push([sw((c, x, y) => { c.strokeStyle = '#111'; c.lineWidth = 2.5; c.setLineDash([4, 3]); c.beginPath(); c.arc(x + 11, y, 7, 0, 7); c.stroke(); }), 'lesson: the spot to drag to']);
  return items;
}

// The key's entries in words (the heat-map scale as its title), for the automation hook.
export function keyLabels(info) {
  const labels = keyItems(info).map(([, l]) => l);
  if (info.heat) labels.push(`potential U, log colour scale${info.heat.shared ? ' (shared across fields)' : ' (this field)'}`);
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
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(x0, y0, w, keyHeight(w, info));
  ctx.font = '11px system-ui, -apple-system, sans-serif';
  ctx.textBaseline = 'middle';
  items.forEach(([swatch, label], i) => {
    const x = x0 + (i % cols) * colW + 4;
    const y = y0 + Math.floor(i / cols) * ROW + ROW / 2 + 2;
    swatch(ctx, x, y);
    ctx.fillStyle = '#1d232b';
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
    ctx.strokeStyle = '#8c959f'; ctx.lineWidth = 1; ctx.strokeRect(bx, y + 12, bw, 10);
    ctx.fillStyle = '#1d232b';
    ctx.fillText(`potential U, log colour scale${shared ? ' (shared across fields)' : ' (this field)'}`, bx, y + 4);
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
