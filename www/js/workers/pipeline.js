// The worker client: owns the two workers and the job queue to each. The
// plan lane plans (plan, compare, yardstick, forces, RRT); the field lane paints the heat map,
// the contours and the arrows; on two cores an edit's field and plan are computed at the same
// time. In each lane at most one job is in flight and the newest waiting job replaces older
// ones (latest wins); a superseded job still running after SUPERSEDE_MS is abandoned by
// restarting that lane's worker; Cancel does the same to the plan lane at once. Each lane's
// worker holds the scene and receives the edits since the scene it holds (sync.js), or the
// scene text after a restart or a load. Every message from a worker goes to the handler given
// to `startPipeline`, with `lane` set; the protocol is documented at the top of worker.js.
import { showError, errorText } from '../dom.js';
import { sceneFor } from '../state/sync.js';
import { tl } from '../i18n.js';

const SUPERSEDE_MS = 250; // a job running this long is abandoned (worker restarted) once a newer one waits
const SLOW_PLAN_MS = 120; // a plan this slow is not started while a drag moves (it would be superseded)

const lane = (role) => ({ role, worker: null, starting: null, busy: null, pending: null, have: -1, restarts: 0, timer: 0, sent: null, lastMs: 0, deferred: 0 });
const lanes = { plan: lane('plan'), field: lane('field') };
const pipe = { module: null, seq: 0, waiters: [], sent: { seq: -1, at: 0 } };
/** @type {(m: any) => void} */
let handler = () => {};
let onSettle = () => {};

// `module`: the compiled WebAssembly.Module every worker instantiates; `onMessage(m)` takes
// the workers' messages; `onStarted()` runs whenever a worker came up (also after Cancel) and
// after each job is done and the next one sent (the app updates its busy state there).
export function startPipeline(module, onMessage, onStarted) {
  pipe.module = module;
  handler = onMessage;
  onSettle = onStarted;
  return Promise.all([spawnWorker(lanes.plan), spawnWorker(lanes.field)]);
}

export const wasmModule = () => pipe.module;
// When the plan lane sent job `seq` (performance.now()), or null.
export const sentAt = (seq) => (pipe.sent.seq === seq ? pipe.sent.at : null);
export const nextSeq = () => { pipe.seq += 1; return pipe.seq; };
// The plan lane's running job (the page's Cancel and latency follow the plan).
export const busyJob = () => lanes.plan.busy;
const laneIdle = (l) => !l.busy && !l.pending && !l.starting;
export const idle = () => laneIdle(lanes.plan) && laneIdle(lanes.field);
// Both lanes free: a drag's next move is applied now (else when both have answered).
export const accepting = () => !lanes.plan.busy && !lanes.plan.starting && !lanes.field.busy && !lanes.field.starting;
// The newest plan was not started (a slow plan while a drag moves): `{lastMs}`, or null.
export const planDeferred = () => (lanes.plan.deferredNow && !lanes.plan.pending && !lanes.plan.busy ? { lastMs: lanes.plan.lastMs } : null);
export const stats = () => ({ restarts: lanes.plan.restarts, fieldRestarts: lanes.field.restarts, deferred: lanes.plan.deferred });

function spawnWorker(l) {
  const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  l.worker = w;
  l.have = -1;
  l.starting = new Promise((resolve, reject) => {
    w.onmessage = (ev) => {
      const m = ev.data;
      if (m.type === 'ready') { w.onmessage = (e) => onWorkerMessage(l, e.data); resolve(); }
      else if (m.type === 'fatal') reject(new Error(m.message));
    };
    w.onerror = (e) => reject(new Error(e.message || 'the planning worker did not start'));
  }).then(() => {
    l.starting = null;
    w.onerror = (e) => showError((l.role === 'field' ? tl('The field worker failed: {why}; reload the page.', { why: e.message || tl('unknown error') }) : tl('The planning worker failed: {why}; reload the page.', { why: e.message || tl('unknown error') })));
    pump(l);
    // A restart with nothing to send (Cancel) settles here: tell whoever waits.
    onSettle();
  });
  w.postMessage({ type: 'init', module: pipe.module, role: l.role });
  return l.starting;
}

// Stop the lane's running job at once (terminate its worker) and start a fresh worker.
function restartWorker(l) {
  if (l.worker) l.worker.terminate();
  l.busy = null;
  l.restarts += 1;
  spawnWorker(l).catch((e) => showError(tl('The planning worker could not restart: {why}; reload the page (your scene is saved).', { why: errorText(e) })));
}

function onWorkerMessage(l, m) {
  m.lane = l.role;
  if (m.type === 'resync') {
    // The edits did not apply in the worker (it says why): send the whole scene instead.
    l.have = -1;
    if (!l.pending && l.sent) l.pending = l.sent;
    return;
  }
  if (m.type === 'done') {
    // A plan with the resting yardstick (ours) is not what a drag runs: its time
    // does not defer the drag's plans.
    if (l.busy && l.busy.seq === m.seq) { if (!l.busy.rest) l.lastMs = performance.now() - l.busy.sentAt; l.busy = null; }
  }
  handler(m);
  if (m.type === 'done') { pump(l); onSettle(); }
}

// Queue `job` (it replaces a waiting one in each lane) and send it when the lane is free: the
// heat map and the arrows to the field lane, everything else to the plan lane.
//
// `moving`: a drag is moving. Then a plan is not started when the last one took SLOW_PLAN_MS
// or longer (a huge iteration budget): it would be superseded by the next move before it
// ends, and would only take the core the page's frames need; the plan follows when the
// pointer rests (ours: skip work whose result is superseded).
export function submit(job, { moving = false } = {}) {
  const { field, arrows, splitFields, ...rest } = job.wants;
  const skipPlan = moving && lanes.plan.lastMs >= SLOW_PLAN_MS;
  lanes.plan.deferredNow = skipPlan;
  if (skipPlan) {
    lanes.plan.deferred += 1;
    // A slow plan of an older scene still running is of no use either: stop it now.
    if (lanes.plan.busy && lanes.plan.busy.version !== job.version) restartWorker(lanes.plan);
  }
  lanes.plan.pending = skipPlan ? null : { ...job, wants: { ...rest, field: null, arrows: null, splitFields: null } };
  lanes.field.pending = field || arrows || splitFields ? { type: 'job', seq: job.seq, version: job.version, inputAt: job.inputAt, wants: { field, arrows, splitFields } } : null;
  pump(lanes.plan);
  pump(lanes.field);
}

export function pump(l = null) {
  if (!l) { pump(lanes.plan); pump(lanes.field); return; }
  clearTimeout(l.timer);
  if (!l.pending || l.starting) return;
  if (l.busy) {
    const age = performance.now() - l.busy.sentAt;
    // A superseded job that is still running after SUPERSEDE_MS is abandoned rather than
    // waited for: its result would be dropped anyway.
    if (age >= SUPERSEDE_MS && l.busy.version !== l.pending.version) { if (!l.busy.rest) l.lastMs = Math.max(l.lastMs, age); restartWorker(l); return; }
    l.timer = setTimeout(() => pump(l), Math.max(5, SUPERSEDE_MS - age + 1));
    return;
  }
  const job = l.pending;
  l.pending = null;
  // The scene as of now (every edit since this job was queued queued a newer job, so the
  // scene on the page is this job's scene).
  job.scene = sceneFor(l.have);
  l.have = job.scene.id;
  l.sent = { ...job, scene: undefined };
  l.busy = { seq: job.seq, version: job.version, sentAt: performance.now(), inputAt: job.inputAt, rest: !!(job.wants && job.wants.restYardstick) };
  if (l.role === 'plan') pipe.sent = { seq: job.seq, at: l.busy.sentAt };
  l.worker.postMessage(job);
}

// Drop the waiting plan and abandon the running one (Cancel); the field lane goes on.
export function cancelAll() {
  lanes.plan.pending = null;
  restartWorker(lanes.plan);
}

// Promises waiting for the page to settle; `release()` resolves them (the app calls it when
// nothing is pending and the scene on screen is answered).
export function wait() {
  return new Promise((resolve) => pipe.waiters.push(resolve));
}
export function release() {
  const w = pipe.waiters.splice(0);
  for (const f of w) f();
}
