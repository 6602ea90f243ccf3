// The Robustness panel: seed sweeps of every planner on a pool of workers of their own (one per
// core the browser reports; the editing workers stay free), with progress, cancel, a chart and
// CSV export. The numbers come from the wasm Sweep, the same trials as `apf robustness` for the
// same seeds: each worker runs chunks of trials, and the page puts them back in order into one
// Sweep, so the rows are exactly one worker's (ours).
import { Sweep } from '../../pkg/apf.js';
import { rgb } from '../canvas/palette.js';
import { tl, num, plain } from '../i18n.js';
import { plannerName } from '../state/model.js';

/** @type {(id: string) => any} the element of that id (its kind is the page's: an input, a canvas...) */
const $ = (id) => document.getElementById(id);
const CHUNK = 4; // trials a worker runs per request (small, so the cores stay evenly busy)
const POOL_MAX = 8;
// Workers in the pool: `?sweepWorkers=N` (1 to 8) for a comparison, else one per core.
export function poolSize() {
  const asked = Number(new URLSearchParams(location.search).get('sweepWorkers'));
  if (Number.isInteger(asked) && asked >= 1) return Math.min(POOL_MAX, asked);
  return Math.max(1, Math.min(POOL_MAX, navigator.hardwareConcurrency || 1));
}

const COLORS = Object.fromEntries(['traditional', 'improved', 'rrt', 'shortest', 'robust', 'guided'].map((n) => [n, rgb(n)]));
const fmt = (v, d = 3) => num(v, d);
// A group of rows: the paper's random fields, or one clutter density.
const groupOf = (r) => (r.random ? tl('random fields') : `${plain(r.density)}/m²`);

// Success rate bars (strict success, % of reachable, with the 95 % interval) and, on a second
// axis, the length ratio's median and p90 among the successes.
function drawChart(canvas, rows) {
  const ctx = canvas.getContext('2d');
  canvas.bars = []; // where each row's bar is, for a click (ours)
  const W = canvas.width; const H = canvas.height;
  ctx.clearRect(0, 0, W, H);
  ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, W, H);
  if (!rows.length) return;
  const groups = [...new Set(rows.map(groupOf))];
  const planners = [...new Set(rows.map((r) => r.planner))];
  const left = 34; const right = 34; const top = 34; const bottom = 34;
  const plotH = H - top - bottom; const plotW = W - left - right;
  const gw = plotW / groups.length; const bw = Math.max(2, (gw - 8) / planners.length);
  // The length ratio on a log axis, so one planner's 27x does not flatten everyone's 1.0x.
  const maxRatio = Math.max(1.5, ...rows.map((r) => r.ratio_p90 ?? 1));
  const yRate = (v) => top + plotH * (1 - v / 100);
  const yRatio = (v) => top + plotH * (1 - Math.log(Math.max(1, v)) / Math.log(maxRatio));
  ctx.strokeStyle = '#d0d7de'; ctx.fillStyle = '#57606a'; ctx.font = '10px sans-serif';
  ctx.fillText(tl('bars: strict success in % (left), line: its 95 % interval'), 2, 10);
  ctx.fillText(tl('dot: length ratio median, tick: its p90 (right axis, log scale)'), 2, 22);
  for (const v of [0, 50, 100]) {
    ctx.beginPath(); ctx.moveTo(left, yRate(v)); ctx.lineTo(W - right, yRate(v)); ctx.stroke();
    ctx.fillText(`${v}%`, 2, yRate(v) + 3);
  }
  const ticks = [1, 1.1, 1.5, 2, 3, 5, 10, 20, 50, 100].filter((v) => v <= maxRatio * 1.0001);
  // At most five labels, always the first and the last.
  const shown = ticks.length <= 5 ? ticks : ticks.filter((_, i) => i === 0 || i === ticks.length - 1 || i % Math.ceil(ticks.length / 4) === 0);
  for (const v of shown) if (yRatio(v) - top > 12) ctx.fillText(`x${plain(v)}`, W - right + 3, yRatio(v) + 3);
  ctx.fillText(`x${num(maxRatio, 2)}`, W - right + 3, top + 3);
  groups.forEach((g, gi) => {
    ctx.fillStyle = '#24292f';
    ctx.fillText(g, left + gi * gw + 4, H - bottom + 22);
    planners.forEach((p, pi) => {
      const r = rows.find((x) => x.planner === p && groupOf(x) === g);
      if (!r) return;
      const x = left + gi * gw + 4 + pi * bw;
      ctx.fillStyle = COLORS[p] ?? '#888';
      ctx.globalAlpha = 0.75;
      ctx.fillRect(x, yRate(r.success_rate), bw - 2, yRate(0) - yRate(r.success_rate));
      canvas.bars.push({ x0: x, x1: x + bw - 2, row: r });
      ctx.globalAlpha = 1;
      // 95 % interval
      ctx.strokeStyle = '#24292f';
      ctx.beginPath(); ctx.moveTo(x + bw / 2 - 1, yRate(r.ci_low)); ctx.lineTo(x + bw / 2 - 1, yRate(r.ci_high)); ctx.stroke();
      // length ratio median (dot) to p90 (tick), right axis
      if (r.ratio_median !== null) {
        ctx.fillStyle = '#000';
        ctx.beginPath(); ctx.arc(x + bw / 2 - 1, yRatio(r.ratio_median), 2.5, 0, 2 * Math.PI); ctx.fill();
        ctx.beginPath(); ctx.moveTo(x + bw / 2 - 1, yRatio(r.ratio_median)); ctx.lineTo(x + bw / 2 - 1, yRatio(r.ratio_p90)); ctx.stroke();
      }
    });
  });
  // Legend
  let lx = left;
  planners.forEach((p) => {
    ctx.fillStyle = COLORS[p] ?? '#888';
    ctx.fillRect(lx, H - bottom + 4, 8, 8);
    ctx.fillStyle = '#24292f';
    ctx.fillText(plannerName(p), lx + 10, H - bottom + 12);
    lx += ctx.measureText(p).width + 18;
  });
}

// The best value of each column within its group (density): the highest strict rate and
// paper's success, the lowest median ratio. Ties are all best; a column of one row has none.
function bestOf(rows) {
  const best = new Set();
  const groups = new Map();
  for (const r of rows) {
    const g = r.random ? 'random' : String(r.density);
    if (!groups.has(g)) groups.set(g, []);
    groups.get(g).push(r);
  }
  for (const list of groups.values()) {
    if (list.length < 2) continue;
    /** @type {[string, (r: any) => number | null, boolean][]} */
    const columns = [['strict', (r) => r.success_rate, true], ['paper', (r) => r.paper_successes, true],
      ['ratio', (r) => r.ratio_median, false]];
    for (const [col, get, hi] of columns) {
      const vals = list.map(get).filter((v) => v !== null && v !== undefined && Number.isFinite(v));
      if (!vals.length) continue;
      const top = hi ? Math.max(...vals) : Math.min(...vals);
      for (const r of list) if (get(r) === top) best.add(`${r.planner}|${r.random ? 'random' : r.density}|${col}`);
    }
  }
  return best;
}

function fillTable(rows, open) {
  const body = $('sweep-table').querySelector('tbody');
  body.replaceChildren();
  const best = bestOf(rows);
  let group = null;
  for (const r of rows) {
    // A density sweep's groups are headed by a row of their own (no density column: the
    // table fits its panel).
    const g = r.random ? null : r.density;
    if (g !== null && g !== group) {
      const head = document.createElement('tr');
      head.className = 'group';
      const th = document.createElement('th');
      th.scope = 'colgroup';
      th.colSpan = 6;
      th.textContent = tl('{density} discs per m²', { density: plain(g) });
      head.append(th);
      body.append(head);
    }
    group = g;
    const tr = document.createElement('tr');
    tr.dataset.planner = r.planner;
    tr.dataset.density = r.random ? 'random' : String(r.density);
    const key = `${r.planner}|${r.random ? 'random' : r.density}`;
    const ci = `${num(r.ci_low, 1)}-${num(r.ci_high, 1)}%`;
    const cells = [
      ['planner', tl(r.label)],
      ['solvable', `${r.reachable}/${r.fields}`, tl('{reachable} of {fields} scenes have a collision-free way to the goal', r)],
      ['strict', `${r.successes} (${num(r.success_rate, 1)}%)`, tl('strict successes of the solvable scenes; 95 % interval {ci}', { ci }), ci],
      ['paper', `${r.paper_successes}`, tl("reached the goal (the paper's success), whatever the path crossed")],
      ['ratio', fmt(r.ratio_median, 2), tl('length over the shortest: median {median}, 90th percentile {p90}', { median: fmt(r.ratio_median), p90: fmt(r.ratio_p90) }), `p90 ${fmt(r.ratio_p90, 2)}`, 'p90'],
    ];
    for (const [col, v, title, sub, subCol = 'ci'] of cells) {
      const td = document.createElement('td');
      td.dataset.col = col;
      td.textContent = v;
      if (title) td.title = title;
      if (sub) {
        const s = document.createElement('span');
        s.className = 'sub';
        s.dataset.col = subCol;
        s.textContent = sub;
        td.append(s);
      }
      if (best.has(`${key}|${col}`)) {
        td.classList.add('best');
        td.title = `${td.title ? `${td.title}; ` : ''}${tl('best in this column')}`;
      }
      tr.append(td);
    }
    // Ours: down from the hundred to the one: the row's first failure (or, when it
    // never failed, its first scene) in the map with this planner.
    const td = document.createElement('td');
    td.dataset.col = 'see';
    if (open) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'see-it';
      const i = r.failed && r.failed.length ? r.failed[0] : 0;
      const v = { k: i + 1, planner: tl(r.label), n: r.failed ? r.failed.length : 0 };
      b.textContent = r.failed && r.failed.length ? tl('fail {k}', v) : `#${i + 1}`;
      b.title = r.failed && r.failed.length
        ? (v.n === 1 ? tl('Open scene {k}, where {planner} did not succeed (1 such scene in this row)', v) : tl('Open scene {k}, where {planner} did not succeed ({n} such scenes in this row)', v))
        : tl('{planner} succeeded in every reachable scene: open scene {k}', v);
      // The name begins with the words on the button (WCAG 2.5.3, label in name).
      b.setAttribute('aria-label', tl('{button}: see it. {title}', { button: b.textContent, title: b.title }));
      b.addEventListener('click', () => open(r, i));
      td.append(b);
    }
    tr.append(td);
    body.append(tr);
  }
}

const CSV_KEYS = ['density', 'planner', 'fields', 'reachable', 'reachable_margin', 'successes', 'success_rate',
  'ci_low', 'ci_high', 'paper_successes', 'ratio_median', 'ratio_p90', 'ratio_min', 'ratio_max', 'min_clearance'];

function toCsv(rows, meta) {
  const lines = [`# ${meta}`, CSV_KEYS.join(',')];
  for (const r of rows) lines.push(CSV_KEYS.map((k) => (r[k] === null || r[k] === undefined ? '' : (k === 'density' && r.random ? 'random' : r[k]))).join(','));
  return `${lines.join('\n')}\n`;
}

// Parse the panel's inputs; throws with a message naming the bad field.
function readInputs() {
  const kind = $('sweep-kind').value;
  const fields = Number($('sweep-fields').value);
  const seed = Number($('sweep-seed').value);
  if (!Number.isInteger(fields) || fields < 1 || fields > 10000) throw new Error(tl('scenes must be a whole number from 1 to 10000, got "{value}"', { value: $('sweep-fields').value }));
  if (!Number.isInteger(seed) || seed < 0 || seed > 2 ** 53) throw new Error(tl('the first seed must be a whole number from 0 to 2^53, got "{value}"', { value: $('sweep-seed').value }));
  let densities = null;
  if (kind === 'density') {
    densities = $('sweep-densities').value.split(',').map((t) => t.trim()).filter((t) => t.length).map(Number);
    if (!densities.length || densities.some((d) => !(Number.isFinite(d) && d > 0 && d <= 1))) {
      throw new Error(tl('densities must be numbers in (0, 1] discs per m², comma-separated, got "{value}"', { value: $('sweep-densities').value }));
    }
  }
  return { kind, fields, seed, densities };
}

// Ours: fill the panel's inputs (a lesson's claim "tested over 100 scenes") and run.
export function runSweepWith({ kind = 'random', fields = 100, seed = 0, densities = null } = {}) {
  $('sweep-kind').value = kind;
  $('sweep-fields').value = String(fields);
  $('sweep-seed').value = String(seed);
  if (densities) $('sweep-densities').value = densities.join(',');
  for (let p = $('sweep-run').parentElement; p; p = p.parentElement) if (p.tagName === 'DETAILS') p.open = true;
  $('sweep-run').click();
  chartIntoView();
  // Again once the sweep is done: its table above the chart has grown by then.
  chartWanted = true;
}

let chartWanted = false; // a lesson ran the sweep: keep its chart in view when it finishes

// The chart into view inside the side panel when the panel scrolls by itself (desktop: the
// page and the lesson box stay where they are); the page scrolls only on a phone, where the
// panel does not. Nothing moves when the chart is already in view.
function chartIntoView() {
  const chart = $('sweep-chart');
  const panel = chart.closest('.panel');
  if (panel && getComputedStyle(panel).overflowY !== 'visible' && panel.scrollHeight > panel.clientHeight) {
    const r = chart.getBoundingClientRect();
    const pr = panel.getBoundingClientRect();
    const top = Math.max(pr.top, 0);
    const bottom = Math.min(pr.bottom, window.innerHeight);
    if (r.top < top || r.bottom > bottom) {
      // The chart's foot at the visible foot, unless that would hide its head.
      const by = r.height + 24 <= bottom - top ? r.bottom - bottom + 12 : r.top - top - 12;
      panel.scrollTop += by;
    }
    // A tall lesson box above leaves the panel less room than the chart needs (long texts,
    // wide fonts): the window moves just enough to show the chart's foot, never so far that
    // the lesson box's head leaves the screen.
    const after = chart.getBoundingClientRect();
    const lesson = document.getElementById('lesson');
    const head = lesson && !lesson.hidden ? lesson.getBoundingClientRect().top : Infinity;
    const need = after.bottom - window.innerHeight + 8;
    if (need > 0) window.scrollBy(0, Math.min(need, Math.max(0, head - 4)));
  } else {
    chart.scrollIntoView({ block: 'nearest' });
  }
}

const IDLE_MS = 120000;

// Save the rows as CSV (with the command line that gives the same numbers).
function saveCsv(rows, meta) {
  const blob = new Blob([toCsv(rows, meta)], { type: 'text/csv' });
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = 'apf-robustness.csv';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// The panel's sweeps. The pool: workers started when a sweep's settings are first touched (so
// they are ready by the time Run is pressed) and kept for the next sweep, IDLE_MS after the
// last; Cancel or a failure ends them. Each is {w, ready}; `cur` is the running sweep's
// dispatcher.
class SweepPanel {
  constructor({ module, showError, openScene }) {
    this.module = module;
    this.showError = showError;
    /** @type {{w: Worker, ready: boolean}[]} */
    this.pool = [];
    /** @type {{give: (slot: any) => void, take: (m: any) => void} | null} the sweep running */
    this.cur = null;
    this.idleTimer = 0;
    this.sweeps = 0; // sweeps started: each chunk carries its sweep's number
    this.acc = null; // the Sweep the chunks are put back into, in order
    this.rows = [];
    this.meta = '';
    this.ran = null; // the inputs of the sweep on screen
    // A row's scene: the same scene the sweep's trial planned (seed + index, its density).
    this.open = openScene ? (r, i) => openScene({ seed: this.ran.seed, index: i, density: r.random ? null : r.density, planner: r.planner }) : null;
  }

  status(t) { $('sweep-status').textContent = t; }

  endPool() {
    clearTimeout(this.idleTimer);
    for (const slot of this.pool) slot.w.terminate();
    this.pool = [];
  }

  warm() {
    clearTimeout(this.idleTimer);
    while (this.pool.length < poolSize()) this.pool.push(this.startWorker());
  }

  startWorker() {
    const slot = { w: new Worker(new URL('../workers/worker.js', import.meta.url), { type: 'module' }), ready: false };
    const failed = (why) => { this.showError(why); this.finish(tl('failed'), 'failed'); };
    slot.w.onmessage = (ev) => {
      const m = ev.data;
      if (m.type === 'ready') { slot.ready = true; if (this.cur) this.cur.give(slot); } else if (m.type === 'trials') { if (this.cur) { this.cur.take(m); if (this.cur) this.cur.give(slot); } } else if ((m.type === 'error' || m.type === 'fatal') && this.cur) {
        failed(tl('Robustness: {why}', { why: m.message }));
      }
    };
    slot.w.onerror = (e) => { if (!this.cur) { this.endPool(); return; } failed(tl('Robustness: the sweep worker failed ({why})', { why: e.message || tl('unknown error') })); };
    slot.w.postMessage({ type: 'init', module: this.module() });
    return slot;
  }

  stop(keepPool) {
    this.cur = null;
    if (!keepPool) this.endPool();
    else { clearTimeout(this.idleTimer); this.idleTimer = setTimeout(() => this.endPool(), IDLE_MS); }
    if (this.acc) { this.acc.free(); this.acc = null; }
  }

  finish(text, state) {
    this.stop(state === 'done');
    $('sweep-run').disabled = false;
    $('sweep-cancel').disabled = true;
    $('sweep-csv').disabled = this.rows.length === 0;
    this.status(text);
    if (chartWanted) { chartWanted = false; chartIntoView(); }
    document.body.dataset.sweep = state;
  }

  show(summary) {
    this.rows = summary;
    fillTable(this.rows, this.open);
    drawChart($('sweep-chart'), this.rows);
  }

  // Run: read the settings, start a Sweep and hand its chunks to the pool.
  run() {
    let inputs;
    try { inputs = readInputs(); } catch (e) { this.showError(tl('Robustness: {why}', { why: e.message }), $('sweep-run').parentElement); return; }
    this.stop(true);
    try {
      this.acc = new Sweep(inputs.kind, inputs.fields, inputs.seed, inputs.densities ? Float64Array.from(inputs.densities) : undefined);
    } catch (e) { this.showError(tl('Robustness: {why}', { why: e.message || e }), $('sweep-run').parentElement); return; }
    this.ran = inputs;
    this.rows = [];
    this.show([]);
    this.meta = `apf robustness equivalent: ${inputs.kind} scenes, ${inputs.fields} per density from seed ${inputs.seed}${inputs.densities ? `, densities ${inputs.densities.join(' ')}` : ''}`;
    $('sweep-run').disabled = true;
    $('sweep-cancel').disabled = false;
    $('sweep-csv').disabled = true;
    $('sweep-progress').value = 0;
    document.body.dataset.sweep = 'running';
    this.status(tl('starting…'));
    this.cur = this.dispatcher(inputs);
    this.warm();
    for (const slot of this.pool) if (slot.ready) this.cur.give(slot);
  }

  // The running sweep's chunks: `give(slot)` hands the next one to a worker, `take(message)`
  // puts what came back into the Sweep in order and shows progress, then the rows.
  dispatcher(inputs) {
    const t0 = performance.now();
    const total = this.acc.total();
    const chunks = [];
    for (let k = 0; k < total; k += CHUNK) chunks.push([k, Math.min(total, k + CHUNK)]);
    let next = 0; // the next chunk to hand out
    const back = new Map(); // from -> trials that came back ahead of their turn
    let shownAt = 0;
    const used = new Set();
    const tag = ++this.sweeps;
    return {
      give: (slot) => {
        if (next >= chunks.length) return;
        const [from, to] = chunks[next++];
        used.add(slot);
        slot.w.postMessage({ type: 'trials', ...inputs, from, to, tag });
      },
      take: (m) => {
        if (m.tag !== tag) return; // a chunk of an earlier sweep
        const { acc } = this;
        back.set(m.from, m.flat);
        // Put every chunk whose turn has come into the Sweep, in order.
        while (back.has(acc.done())) {
          const k = acc.done();
          acc.pushTrials(back.get(k));
          back.delete(k);
        }
        const done = acc.done();
        const now = performance.now();
        if (done === total) {
          this.show(acc.summary());
          $('sweep-progress').value = 1;
          const v = { n: this.rows.length ? this.rows[0].fields : 0, s: num((now - t0) / 1000, 1), workers: used.size };
          this.finish(used.size === 1 ? tl('done: {n} scenes per group in {s} s (1 worker)', v) : tl('done: {n} scenes per group in {s} s ({workers} workers)', v), 'done');
        } else if (now - shownAt > 250) {
          shownAt = now;
          $('sweep-progress').value = done / total;
          this.status(tl('{done} of {total} scenes', { done, total }));
          this.show(acc.summary());
        }
      },
    };
  }

  // A click on a bar opens that row's scene, as its See it button does (ours).
  chartClick(ev) {
    const c = $('sweep-chart');
    const rect = c.getBoundingClientRect();
    const x = (ev.clientX - rect.left) * (c.width / rect.width);
    const bar = (c.bars || []).find((b) => x >= b.x0 - 1 && x <= b.x1 + 1);
    if (bar && this.open) this.open(bar.row, bar.row.failed && bar.row.failed.length ? bar.row.failed[0] : 0);
  }
}

export function setupRobustness(host) {
  const panel = new SweepPanel(host);
  // Touching a sweep's settings starts the workers.
  for (const id of ['sweep-kind', 'sweep-fields', 'sweep-seed', 'sweep-densities']) $(id)?.addEventListener('focus', () => panel.warm());
  $('sweep-run').addEventListener('click', () => panel.run());
  $('sweep-chart').addEventListener('click', (ev) => panel.chartClick(ev));
  $('sweep-cancel').addEventListener('click', () => panel.finish(tl('cancelled after {progress}', { progress: $('sweep-status').textContent }), 'cancelled'));
  $('sweep-csv').addEventListener('click', () => saveCsv(panel.rows, panel.meta));
}
