// Ours: boxes, walls and polygons as the page draws and picks them.
//
// A scene obstacle is the scenario file's object: a disc `{center, radius}`, or `{box}`,
// `{wall}`, `{polygon, holes}`. A moving scene's drawn copy also carries `center`: the shape's
// anchor at that moment (a box's centre, a wall's midpoint, a polygon's first vertex, as in
// the Rust `Obstacle`), so the shape is drawn moved by translation.
//
// - `rings(o)`: the outline in scene coordinates (outer ring, then holes), or null for a disc.
// - `anchorOf(o)`: where the obstacle is (a disc's centre, a shape's anchor).
// - `kindOf(o)`: 'disc', 'box', 'wall' or 'polygon'.
// - `gap(o, x, y)`: the surface distance (negative inside) from (x, y).
// - `traceGrown(ctx, view, o, grow)`: fill (and for a shape stroke) the obstacle grown by `grow`.

const rect = (c, w, h, yaw) => {
  const [s, k] = [Math.sin(yaw), Math.cos(yaw)];
  return [[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]]
    .map(([x, y]) => [c[0] + k * x - s * y, c[1] + s * x + k * y]);
};

export const kindOf = (o) => (o.box ? 'box' : o.wall ? 'wall' : o.polygon ? 'polygon' : 'disc');

// The anchor the file gives (before any motion).
function fileAnchor(o) {
  if (o.box) return o.box.center;
  if (o.wall) return [(o.wall.from[0] + o.wall.to[0]) / 2, (o.wall.from[1] + o.wall.to[1]) / 2];
  if (o.polygon) return o.polygon[0];
  return o.center;
}

export const anchorOf = (o) => o.center || fileAnchor(o);

const RINGS = new WeakMap(); // obstacle object -> rings (the scene's objects are replaced, not edited)

export function rings(o) {
  if (!o.box && !o.wall && !o.polygon) return null;
  let out = RINGS.get(o);
  if (out) return out;
  if (o.box) {
    out = [rect(o.box.center, o.box.size[0], o.box.size[1], o.box.yaw || 0)];
  } else if (o.wall) {
    const { from, to, thickness } = o.wall;
    const c = fileAnchor(o);
    out = [rect(c, Math.hypot(to[0] - from[0], to[1] - from[1]), thickness, Math.atan2(to[1] - from[1], to[0] - from[0]))];
  } else {
    out = [o.polygon, ...(o.holes || [])];
  }
  if (o.center) {
    const a = fileAnchor(o);
    const [dx, dy] = [o.center[0] - a[0], o.center[1] - a[1]];
    if (dx || dy) out = out.map((r) => r.map(([x, y]) => [x + dx, y + dy]));
  }
  RINGS.set(o, out);
  return out;
}

const segDist = (px, py, [ax, ay], [bx, by]) => {
  const [dx, dy] = [bx - ax, by - ay];
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2)) : 0;
  return Math.hypot(ax + dx * t - px, ay + dy * t - py);
};

// Surface distance from (x, y): negative inside (even-odd over the rings, as in Rust).
export function gap(o, x, y) {
  const rs = rings(o);
  if (!rs) return Math.hypot(o.center[0] - x, o.center[1] - y) - o.radius;
  let d = Infinity;
  let inside = false;
  for (const r of rs) {
    for (let i = 0; i < r.length; i += 1) {
      const a = r[i]; const b = r[(i + 1) % r.length];
      d = Math.min(d, segDist(x, y, a, b));
      if ((a[1] > y) !== (b[1] > y) && x < a[0] + ((y - a[1]) / (b[1] - a[1])) * (b[0] - a[0])) inside = !inside;
    }
  }
  return (inside ? -d : d) - (o.radius || 0);
}

// Add the obstacle's outline to the current path (a disc of its radius plus `grow`; a shape's
// rings), for one fill with the others. Returns whether the shape needs `strokeGrown` too.
export function traceOutline(path, view, o, grow, minPx = 0) {
  const rs = rings(o);
  if (!rs) {
    const [cx, cy] = view.toPx(o.center);
    const rr = Math.max(minPx, (o.radius + grow) * view.scale);
    path.moveTo(cx + rr, cy);
    path.arc(cx, cy, rr, 0, 2 * Math.PI);
    return false;
  }
  for (const r of rs) {
    r.forEach((p, i) => {
      const [px, py] = view.toPx(p);
      if (i === 0) path.moveTo(px, py); else path.lineTo(px, py);
    });
    path.closePath();
  }
  return grow + (o.radius || 0) > 0;
}

// Fill every obstacle grown by `grow` in `style`: discs and shape outlines in one even-odd
// path per shape, and each shape's growth as a round-joined stroke of width 2 grow (the
// outline swept by a disc: the grown shape exactly).
export function fillGrown(ctx, view, obstacles, grow, style, minPx = 0) {
  ctx.fillStyle = style;
  ctx.beginPath();
  const shapes = [];
  for (const o of obstacles) {
    if (rings(o)) shapes.push(o); else traceOutline(ctx, view, o, grow, minPx);
  }
  ctx.fill();
  for (const o of shapes) {
    ctx.beginPath();
    const strokes = traceOutline(ctx, view, o, grow);
    ctx.fill('evenodd');
    const w = 2 * (grow + (o.radius || 0)) * view.scale;
    if (strokes && w > 0) {
      ctx.save();
      ctx.strokeStyle = style;
      ctx.setLineDash([]);
      ctx.lineJoin = 'round';
      ctx.lineWidth = w;
      ctx.stroke();
      ctx.restore();
    }
  }
}

// How many corners the exact shortest path searches among (a disc is one): the live yardstick
// runs up to 8 per obstacle on average, as the wasm side does (src/planners/mod.rs).
export function cornerCount(obstacles) {
  let n = 0;
  for (const o of obstacles) {
    const rs = rings(o);
    n += rs ? rs.reduce((k, r) => k + r.length, 0) : 1;
  }
  return n;
}
