// Charts under the canvas: potential U, |F|, step size and distance to the goal along the
// path, one panel each, with the playback cursor and the trap / release events marked.
// Hovering (or touching) a panel moves the robot to that step. A small canvas plotter of ours:
// the page has no bundler and the four panels need only lines, ticks and a cursor.
import { niceTicks } from '../util.js';
import { tl, en, plain } from '../i18n.js';

const PANELS = [
  { key: 'u', label: en('potential U (log10 1+U)'), color: '#7a3cc8', log: true },
  { key: 'f', label: en('|F| resultant (log10 1+|F|)'), color: '#b42318', log: true },
  { key: 'step', label: en('step size (m)'), color: '#1f6feb', log: false },
  { key: 'dist', label: en('distance to goal (m)'), color: '#067647', log: false },
];
const LEFT = 46; const RIGHT = 8; const TOP = 4; const GAP = 16;

// The x of step `i` of an `n`-step run in a plot `w` wide, and the step under x `px`.
const xAt = (i, n, w) => LEFT + (i / Math.max(1, n - 1)) * (w - LEFT - RIGHT);
const stepAt = (px, n, w) => Math.round(Math.min(1, Math.max(0, (px - LEFT) / Math.max(1, w - LEFT - RIGHT))) * Math.max(1, n - 1));

// The canvas sized to its box at the device's pixel ratio; its 2-D context in CSS pixels.
function fitCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const rect = canvas.getBoundingClientRect();
  const w = Math.max(1, rect.width); const h = Math.max(1, rect.height);
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return { ctx, w, h };
}

// The finite range of a series after `tx`, never empty.
function rangeOf(series, tx) {
  let lo = Infinity; let hi = -Infinity;
  for (let i = 0; i < series.length; i++) {
    const v = tx(series[i]);
    if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  }
  if (!Number.isFinite(lo)) { lo = 0; hi = 1; }
  if (hi === lo) { hi = lo + 1; }
  return [lo, hi];
}

// Panel `p` of the charts, `ph` high from `y0`: its frame, ticks, the run's events and the series.
function drawPanel(ctx, p, data, y0, ph, w) {
  const series = data[p.key];
  const tx = (v) => (p.log ? Math.log10(1 + Math.max(0, v)) : v);
  const [lo, hi] = rangeOf(series, tx);
  const yOf = (v) => y0 + ph - ((tx(v) - lo) / (hi - lo)) * ph;
  ctx.fillStyle = '#1d232b';
  ctx.fillText(tl(p.label), LEFT, y0 - 3);
  ctx.strokeStyle = '#d0d7de'; ctx.lineWidth = 1;
  ctx.strokeRect(LEFT, y0, w - LEFT - RIGHT, ph);
  ctx.fillStyle = '#5b6570';
  for (const t of niceTicks(lo, hi, 2)) {
    const y = y0 + ph - ((t - lo) / (hi - lo)) * ph;
    ctx.fillText(plain(Number(t.toPrecision(3))), 2, y + 3);
    ctx.beginPath(); ctx.moveTo(LEFT - 3, y); ctx.lineTo(LEFT, y); ctx.stroke();
  }
  // Events: traps dashed red, releases dashed green.
  ctx.save();
  ctx.setLineDash([3, 3]);
  for (const e of data.events) {
    ctx.strokeStyle = e.kind === 'trap' || e.kind === 'follow_start' ? 'rgba(193,18,31,0.8)' : 'rgba(6,118,71,0.8)';
    const x = xAt(e.step, data.n, w);
    ctx.beginPath(); ctx.moveTo(x, y0); ctx.lineTo(x, y0 + ph); ctx.stroke();
  }
  ctx.restore();
  ctx.strokeStyle = p.color; ctx.lineWidth = 1.5;
  ctx.beginPath();
  const stride = data.stride[p.key] ?? 1;
  for (let i = 0; i < series.length; i++) {
    const x = xAt(i * stride, data.n, w); const y = yOf(series[i]);
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  ctx.stroke();
}

// Every panel and the playback cursor across them (or a note while there is no path).
function drawCharts(canvas, data) {
  const { ctx, w, h } = fitCanvas(canvas);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, w, h);
  ctx.font = '10px system-ui, sans-serif';
  if (!data || data.n < 2) {
    ctx.fillStyle = '#5b6570';
    ctx.fillText(tl('Charts appear once a path is planned.'), LEFT, 16);
    return { w, h };
  }
  const ph = (h - TOP - GAP * PANELS.length) / PANELS.length;
  PANELS.forEach((p, k) => drawPanel(ctx, p, data, TOP + k * (ph + GAP) + 12, ph, w));
  const x = xAt(Math.min(data.cursor, data.n - 1), data.n, w);
  ctx.strokeStyle = '#111'; ctx.lineWidth = 1.5;
  ctx.beginPath(); ctx.moveTo(x, TOP); ctx.lineTo(x, h - 2); ctx.stroke();
  ctx.fillStyle = '#5b6570';
  ctx.fillText(tl('step {step} of {last}', { step: data.cursor, last: data.n - 1 }), Math.min(w - 80, x + 4), h - 4);
  return { w, h };
}

export function makeCharts(canvas, { onHover }) {
  let data = null;
  let layout = null;
  const draw = () => { layout = drawCharts(canvas, data); };
  const hover = (ev) => {
    if (!data || data.n < 2 || !layout) return;
    const rect = canvas.getBoundingClientRect();
    onHover(stepAt(ev.clientX - rect.left, data.n, layout.w));
  };
  canvas.addEventListener('pointermove', hover);
  canvas.addEventListener('pointerdown', hover);

  return {
    // data: {n, events, cursor, u, f, step, dist (Float64Arrays), stride: {u, f, step, dist}}
    update(next) { data = next; draw(); },
    cursor(i) { if (data) { data.cursor = i; draw(); } },
    redraw: draw,
    // For tests: the client x of step i, or null while the charts show no run.
    clientX(i) {
      if (!data || !layout) return null;
      const r = canvas.getBoundingClientRect();
      return r.left + xAt(i, data.n, layout.w);
    },
  };
}
