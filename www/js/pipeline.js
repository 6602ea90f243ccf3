// The worker client: owns the planning worker and the job queue to it. At most one job is in
// flight and the newest waiting job replaces older ones (latest wins); a superseded job still
// running after SUPERSEDE_MS is abandoned by restarting the worker; Cancel does the same at
// once. Every message from the worker goes to the handler given to `startPipeline`; the
// message protocol is documented at the top of worker.js.
import { showError, errorText } from './dom.js';

const SUPERSEDE_MS = 250; // a job running this long is abandoned (worker restarted) once a newer one waits

const pipe = { module: null, worker: null, starting: null, busy: null, pending: null, seq: 0, restarts: 0, timer: 0, waiters: [] };
let handler = () => {};
let onSettle = () => {};

// `module`: the compiled WebAssembly.Module every worker instantiates; `onMessage(m)` takes
// the worker's messages; `onStarted()` runs whenever a worker came up (also after Cancel) and
// after each job is done and the next one sent (the app updates its busy state there).
export function startPipeline(module, onMessage, onStarted) {
  pipe.module = module;
  handler = onMessage;
  onSettle = onStarted;
  return spawnWorker();
}

export const wasmModule = () => pipe.module;
export const nextSeq = () => { pipe.seq += 1; return pipe.seq; };
export const busyJob = () => pipe.busy;
export const idle = () => !pipe.busy && !pipe.pending && !pipe.starting;
export const accepting = () => !pipe.busy && !pipe.starting;
export const stats = () => ({ restarts: pipe.restarts });

function spawnWorker() {
  const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  pipe.worker = w;
  pipe.starting = new Promise((resolve, reject) => {
    w.onmessage = (ev) => {
      const m = ev.data;
      if (m.type === 'ready') { w.onmessage = (e) => onWorkerMessage(e.data); resolve(); }
      else if (m.type === 'fatal') reject(new Error(m.message));
    };
    w.onerror = (e) => reject(new Error(e.message || 'the planning worker did not start'));
  }).then(() => {
    pipe.starting = null;
    w.onerror = (e) => showError(`The planning worker failed: ${e.message || 'unknown error'}; reload the page.`);
    pump();
    // A restart with nothing to send (Cancel) settles here: tell whoever waits.
    onSettle();
  });
  w.postMessage({ type: 'init', module: pipe.module });
  return pipe.starting;
}

// Stop the running job at once (terminate the worker) and start a fresh worker.
function restartWorker() {
  if (pipe.worker) pipe.worker.terminate();
  pipe.busy = null;
  pipe.restarts += 1;
  spawnWorker().catch((e) => showError(`The planning worker could not restart: ${errorText(e)}; reload the page (your scene is saved).`));
}

function onWorkerMessage(m) {
  if (m.type === 'done') {
    if (pipe.busy && pipe.busy.seq === m.seq) pipe.busy = null;
  }
  handler(m);
  if (m.type === 'done') { pump(); onSettle(); }
}

// Queue `job` (it replaces a waiting one) and send it when the worker is free.
export function submit(job) {
  pipe.pending = job;
  pump();
}

export function pump() {
  clearTimeout(pipe.timer);
  if (!pipe.pending || pipe.starting) return;
  if (pipe.busy) {
    const age = performance.now() - pipe.busy.sentAt;
    // A superseded job that is still running after SUPERSEDE_MS is abandoned rather than
    // waited for: its result would be dropped anyway.
    if (age >= SUPERSEDE_MS && pipe.busy.version !== pipe.pending.version) { restartWorker(); return; }
    pipe.timer = setTimeout(pump, Math.max(5, SUPERSEDE_MS - age + 1));
    return;
  }
  const job = pipe.pending;
  pipe.pending = null;
  pipe.busy = { seq: job.seq, version: job.version, sentAt: performance.now(), inputAt: job.inputAt };
  pipe.worker.postMessage(job);
}

// Drop the waiting job and abandon the running one (Cancel).
export function cancelAll() {
  pipe.pending = null;
  restartWorker();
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
