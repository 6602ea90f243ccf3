// Painting the scene on a 2-D canvas. Nothing here computes physics: every number comes from
// the planning worker (paths, events, the heat-map bitmap painted by Rust, force grids).
// Paths are flat Float64Arrays [x0, y0, x1, y1, ...] (the packed results of the wasm API).

// Point i of a flat path.
export const pointAt = (flat, i) => [flat[2 * i], flat[2 * i + 1]];
// Number of points of a flat path.
export const pointCount = (flat) => flat.length >> 1;

const MARGIN = 14; // CSS px around the bounds

// The world <-> canvas transform for `bounds` ([xmin, ymin, xmax, ymax]) on a canvas whose
// backing store is `dpr` times its CSS size. y points up in the world and down on the canvas.
export function makeView(canvas, bounds, dpr) {
  const [x0, y0, x1, y1] = bounds;
  const w = canvas.width / dpr;
  const h = canvas.height / dpr;
  const scale = Math.min((w - 2 * MARGIN) / (x1 - x0), (h - 2 * MARGIN) / (y1 - y0));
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

function marker(ctx, [x, y], kind, color, size = 7) {
  ctx.save();
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = 2.5;
  ctx.beginPath();
  if (kind === 'x') {
    ctx.moveTo(x - size, y - size); ctx.lineTo(x + size, y + size);
    ctx.moveTo(x + size, y - size); ctx.lineTo(x - size, y + size);
    ctx.stroke();
  } else if (kind === 'diamond') {
    ctx.moveTo(x, y - size); ctx.lineTo(x + size, y); ctx.lineTo(x, y + size); ctx.lineTo(x - size, y);
    ctx.closePath(); ctx.stroke();
  } else {
    ctx.arc(x, y, size, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.restore();
}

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
    ctx.strokeStyle = 'rgba(255,255,255,0.85)';
    ctx.lineWidth = 1.2;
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
    ctx.stroke();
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

  for (const g of s.ghosts) polyline(ctx, view, g.path, g.color, g.width ?? 3, g.dash ?? [7, 5]);

  const res = s.result;
  if (layers.path && res && pointCount(res.path) > 1) {
    ctx.save();
    ctx.lineWidth = 3;
    ctx.lineCap = 'round';
    const adaptive = s.improvements.adaptive;
    const span = Math.max(1e-9, params.step_max - params.step_min);
    // A path of a huge iteration budget is drawn through every k-th point (at most 6000
    // segments), so a million-step run still repaints in milliseconds; segments are grouped
    // into 16 colour bands (one stroke each) instead of one stroke per segment.
    const np = pointCount(res.path);
    const k = Math.max(1, Math.ceil(np / 6000));
    const BANDS = 16;
    const bands = Array.from({ length: adaptive ? BANDS : 1 }, () => []);
    for (let i = k; i < np + k - 1; i += k) {
      const j = Math.min(i, np - 1);
      const b = adaptive ? Math.min(BANDS - 1, Math.max(0, Math.floor(((res.steps[j - 1] - params.step_min) / span) * BANDS))) : 0;
      bands[b].push(j - Math.min(k, j), j);
    }
    bands.forEach((segs, b) => {
      if (!segs.length) return;
      ctx.strokeStyle = adaptive ? stepColor((b + 0.5) / BANDS) : '#d62828';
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

  // Goal with its tolerance ring, start, robot.
  const g = view.toPx(scene.goal);
  ctx.save();
  ctx.strokeStyle = '#b42318';
  ctx.setLineDash([2, 3]);
  ctx.beginPath(); ctx.arc(g[0], g[1], params.goal_tolerance * view.scale, 0, 2 * Math.PI); ctx.stroke();
  ctx.restore();
  marker(ctx, g, 'dot', '#b42318', 8);
  marker(ctx, view.toPx(scene.start), 'dot', '#067647', 8);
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
  }
}
