// Ours: the shape tools and the handles of a selected shape. Owns the shape
// being drawn (`draft`: a wall or a box being dragged out, a polygon's vertices so far). The
// rest are pure functions from a scenario-format obstacle to another one (turned, scaled,
// resized, a handle dragged), which input.js applies through the World's `addShape` and
// `setShape` (validated there: a refused shape changes nothing and says why).
import { rings } from './shapes.js';

export const WALL_THICKNESS = 0.2; // m: a drawn wall (the toolbar's size boxes change it)
export const TURN_STEP = Math.PI / 12; // r / R turn the selected shape by 15 degrees
export const SCALE_STEP = 1.1; // + / - scale the selected shape by this factor
const MIN_SIZE = 0.05; // m: the smallest box side or wall length a drag leaves
const HANDLE_OFFSET_PX = 26; // the turn handle sits this far beyond the shape
export const DRAW_TOOLS = ['wall', 'box', 'polygon'];

// The shape being drawn: {kind: 'wall'|'box', from, to} while a drag draws it, or
// {kind: 'polygon', points, hover} while a polygon's vertices are clicked; null otherwise.
export const draft = { current: null };

const r6 = (v) => Math.round(v * 1e6) / 1e6;
/** @type {(p: number[]) => [number, number]} */
const P = ([x, y]) => [r6(x), r6(y)];
const rot = ([x, y], [cx, cy], a) => {
  const [s, k] = [Math.sin(a), Math.cos(a)];
  const [dx, dy] = [x - cx, y - cy];
  return [cx + k * dx - s * dy, cy + s * dx + k * dy];
};
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

export const wallFrom = (a, b, thickness = WALL_THICKNESS) => ({ wall: { from: P(a), to: P(b), thickness } });

export function boxFrom(a, b) {
  const size = [Math.max(MIN_SIZE, Math.abs(b[0] - a[0])), Math.max(MIN_SIZE, Math.abs(b[1] - a[1]))];
  return { box: { center: P([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2]), size: size.map(r6) } };
}

export const polygonOf = (points) => ({ polygon: points.map(P) });

// What a click (no drag) with a tool places at `p`, or Enter with the map focused places at
// the view's centre: a 2 m wall, a 1 m box, a hexagon 1 m across its corners.
export function defaultShape(tool, p) {
  if (tool === 'wall') return wallFrom([p[0] - 1, p[1]], [p[0] + 1, p[1]]);
  if (tool === 'box') return boxFrom([p[0] - 0.5, p[1] - 0.5], [p[0] + 0.5, p[1] + 0.5]);
  const pts = [];
  for (let i = 0; i < 6; i++) pts.push([p[0] + 0.5 * Math.cos((i * Math.PI) / 3), p[1] + 0.5 * Math.sin((i * Math.PI) / 3)]);
  return polygonOf(pts);
}

function bbox(o) {
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of rings(o)[0]) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
  return [x0, y0, x1, y1];
}

// The point a shape turns and scales about: a box's centre, a wall's midpoint, the centre of a
// polygon's bounding box (a disc's centre).
export function pivotOf(o) {
  if (o.box) return o.box.center;
  if (o.wall) return [(o.wall.from[0] + o.wall.to[0]) / 2, (o.wall.from[1] + o.wall.to[1]) / 2];
  if (o.polygon) { const [x0, y0, x1, y1] = bbox(o); return [(x0 + x1) / 2, (y0 + y1) / 2]; }
  return o.center;
}

const mapPolygon = (o, f) => ({ polygon: o.polygon.map((p) => P(f(p))), ...(o.holes ? { holes: o.holes.map((h) => h.map((p) => P(f(p)))) } : {}) });

// `o` turned by `a` radians (counter-clockwise) about its pivot.
export function turned(o, a) {
  const c = pivotOf(o);
  if (o.box) return { box: { ...o.box, yaw: r6(wrap((o.box.yaw || 0) + a)) } };
  if (o.wall) return { wall: { from: P(rot(o.wall.from, c, a)), to: P(rot(o.wall.to, c, a)), thickness: o.wall.thickness } };
  if (o.polygon) return mapPolygon(o, (p) => rot(p, c, a));
  return o;
}

// `o` scaled by `k` about its pivot (a wall gets longer, its thickness stays).
export function scaled(o, k) {
  const c = pivotOf(o);
  const s = (p) => [c[0] + (p[0] - c[0]) * k, c[1] + (p[1] - c[1]) * k];
  if (o.box) return { box: { ...o.box, size: o.box.size.map((v) => r6(Math.max(MIN_SIZE, v * k))) } };
  if (o.wall) return { wall: { from: P(s(o.wall.from)), to: P(s(o.wall.to)), thickness: o.wall.thickness } };
  if (o.polygon) return mapPolygon(o, s);
  return { center: o.center, radius: r6(o.radius * k) };
}

// The two numbers the toolbar's size boxes show: a box's width and height, a wall's length
// and thickness, a polygon's bounding box, a disc's diameter twice.
export function sizeOf(o) {
  if (o.box) return o.box.size;
  if (o.wall) return [Math.hypot(o.wall.to[0] - o.wall.from[0], o.wall.to[1] - o.wall.from[1]), o.wall.thickness];
  if (o.polygon) { const [x0, y0, x1, y1] = bbox(o); return [x1 - x0, y1 - y0]; }
  return [2 * o.radius, 2 * o.radius];
}

// `o` with the size boxes' numbers `[w, h]` (see sizeOf; a polygon is stretched about its pivot).
export function sized(o, [w, h]) {
  if (o.box) return { box: { ...o.box, size: [w, h] } };
  if (o.wall) {
    const c = pivotOf(o);
    const a = Math.atan2(o.wall.to[1] - o.wall.from[1], o.wall.to[0] - o.wall.from[0]);
    const d = [(Math.cos(a) * w) / 2, (Math.sin(a) * w) / 2];
    return { wall: { from: P([c[0] - d[0], c[1] - d[1]]), to: P([c[0] + d[0], c[1] + d[1]]), thickness: h } };
  }
  if (o.polygon) {
    const [w0, h0] = sizeOf(o);
    const c = pivotOf(o);
    const [kx, ky] = [w0 > 0 ? w / w0 : 1, h0 > 0 ? h / h0 : 1];
    return mapPolygon(o, (p) => [c[0] + (p[0] - c[0]) * kx, c[1] + (p[1] - c[1]) * ky]);
  }
  return o;
}

// The turn the toolbar shows (radians): a box's yaw, a wall's direction; null for a polygon
// (its file has no angle: r, R and the turn handle turn it) and a disc.
export function angleOf(o) {
  if (o.box) return o.box.yaw || 0;
  if (o.wall) return Math.atan2(o.wall.to[1] - o.wall.from[1], o.wall.to[0] - o.wall.from[0]);
  return null;
}

export const withAngle = (o, a) => turned(o, a - angleOf(o));

// The handles of a selected shape in scene coordinates (`scale`: CSS px per metre):
// `turn` (beyond the shape: drag to turn it), `size` (a corner: drag to resize), and a wall's
// two ends `from` / `to` (drag to move that end). None for a disc (its rim and the wheel).
export function handlesOf(o, scale) {
  const off = HANDLE_OFFSET_PX / scale;
  if (o.box) {
    const { center: c, size: [w, h] } = o.box;
    const yaw = o.box.yaw || 0;
    const at = (x, y) => rot([c[0] + x, c[1] + y], c, yaw);
    return [{ kind: 'size', at: at(w / 2, h / 2) }, { kind: 'turn', at: at(0, h / 2 + off) }];
  }
  if (o.wall) return [{ kind: 'from', at: o.wall.from }, { kind: 'to', at: o.wall.to }];
  if (o.polygon) {
    const [x0, , x1, y1] = bbox(o);
    return [{ kind: 'size', at: [x1, y1] }, { kind: 'turn', at: [(x0 + x1) / 2, y1 + off] }];
  }
  return [];
}

// The shape `o` (as it was when the drag began) with handle `h` dragged to `p`.
export function dragHandle(o, h, p, scale) {
  const c = pivotOf(o);
  const from = handlesOf(o, scale).find((x) => x.kind === h)?.at ?? c;
  if (h === 'turn') return turned(o, Math.atan2(p[1] - c[1], p[0] - c[0]) - Math.atan2(from[1] - c[1], from[0] - c[0]));
  if (h === 'from' || h === 'to') {
    const other = h === 'from' ? o.wall.to : o.wall.from;
    if (Math.hypot(p[0] - other[0], p[1] - other[1]) < MIN_SIZE) return o;
    return h === 'from' ? wallFrom(p, o.wall.to, o.wall.thickness) : wallFrom(o.wall.from, p, o.wall.thickness);
  }
  if (o.box) {
    const [lx, ly] = rot(p, c, -(o.box.yaw || 0));
    return { box: { ...o.box, size: [r6(Math.max(MIN_SIZE, 2 * Math.abs(lx - c[0]))), r6(Math.max(MIN_SIZE, 2 * Math.abs(ly - c[1])))] } };
  }
  const d0 = Math.hypot(from[0] - c[0], from[1] - c[1]);
  const d = Math.hypot(p[0] - c[0], p[1] - c[1]);
  return d0 > 0 && d > 0 ? scaled(o, Math.max(d / d0, MIN_SIZE / Math.max(...sizeOf(o)))) : o;
}

// The handle of `o` within `reach` (scene units) of `p`, or null.
export function handleAt(o, p, scale, reach) {
  let best = null;
  let gap = reach;
  for (const h of handlesOf(o, scale)) {
    const d = Math.hypot(h.at[0] - p[0], h.at[1] - p[1]);
    if (d <= gap) { best = h.kind; gap = d; }
  }
  return best;
}

// The shape the draft would add now (null: not enough of it yet).
export function draftShape(d = draft.current) {
  if (!d) return null;
  if (d.kind === 'wall') return d.to && Math.hypot(d.to[0] - d.from[0], d.to[1] - d.from[1]) >= MIN_SIZE ? wallFrom(d.from, d.to) : null;
  if (d.kind === 'box') return d.to ? boxFrom(d.from, d.to) : null;
  return d.points.length >= 3 ? polygonOf(d.points) : null;
}

// What the map draws for the draft: {outline: rings | null, line: [[x, y], ...] | null}.
export function draftPicture(d = draft.current) {
  if (!d) return null;
  if (d.kind === 'polygon') return { outline: null, line: d.hover ? [...d.points, d.hover] : d.points };
  const s = draftShape(d);
  return { outline: s ? rings(s) : null, line: null };
}
