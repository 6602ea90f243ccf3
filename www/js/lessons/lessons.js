// Lesson mode: one lesson per phenomenon, each a JSON file in www/lessons/ (listed, in order,
// by www/lessons/index.json), so a teacher adds a lesson without touching the code. A step
// may set the scene up, asks for one action (`do`), says what to look for and checks the
// outcome the page computed (`expect`); Next unlocks when both hold. `#lesson=NAME` opens a
// lesson directly. The format is documented in docs/lessons.md.
//
// step = { setup?: {scenario?, planner?, improvements?, params?}, text, task?, look?, success?,
//          do?: {kind: 'toggle', toggle, on} | {kind: 'preset', preset}
//             | {kind: 'drag', target: 'start'|'goal'|'obstacle', index?, to: [x, y], within}
//             | {kind: 'param', param, value} | {kind: 'play', past_step},
//          expect?: {reached?, strict?, inside_bounds?, ratio_below?, ratio_above?,
//                    steps_below?, steps_above?},
//          predict?: {kind: 'choice', question, options: [..], answer: k, explain?}
//                  | {kind: 'point', question, answer: 'trap'|'end', within},
//          sweep?: {claim, kind: 'random'|'density', fields, seed, densities?} }
// A step with `predict` hides the run (path, events, outcome, metrics, charts) until the
// learner has predicted; then the run is revealed, played from its start, and the lesson box
// says how close the prediction was (ours). This file is the lesson box (the panel); what it
// says is lesson-engine.js's (pure), the checks are lesson-check.js's, the answers of a
// prediction lesson-predict.js's, the printed handout handout.js's.
import { tl } from '../i18n.js';
import { actionDone, evidence, predictionVerdict, recordPrediction, tally, tallyText, expectationsFailed } from './lesson-check.js';
import { nextLessonOf, parseLessonHash, replayStart, stepView } from './lesson-engine.js';
import { fillAnswers } from './lesson-predict.js';
import { buildHandout } from './handout.js';
import { on } from '../state/events.js';

// The checks, for the page's other modules and the tests.
export { actionDone, evidence, predictionVerdict, tally, tallyText, expectationsFailed };

const SEEN_KEY = 'apf-lessons-seen';

/** @type {(id: string) => any} the element of that id (its kind is the page's: an input, a canvas...) */
const $ = (id) => document.getElementById(id);

// api: {loadNamed(key), setPreset(name), setToggles(obj), setParams(obj), moveTo(target, index,
//       [x, y]), state() -> {scene, improvements, params, result}, settled(), presets(),
//       setMark(mark|null), showError(text)}
// A phone-sized window (the lesson is a sheet at its foot); false outside a browser (the
// lesson checks run under Node too).
const narrow = () => typeof window !== 'undefined' && window.matchMedia('(max-width: 900px)').matches;

const markSeen = () => { try { localStorage.setItem(SEEN_KEY, '1'); } catch { /* storage blocked */ } };

// The control a step's action asks for, or null.
function targetOf(d) {
  if (!d) return null;
  if (d.kind === 'toggle') return $(`t-${d.toggle}`)?.closest('label') ?? null;
  if (d.kind === 'preset') return $(`preset-${d.preset}`);
  if (d.kind === 'param') return $(`p-${d.param}`)?.closest('.param') ?? $(`p-${d.param}`);
  if (d.kind === 'drag') return $('scene');
  if (d.kind === 'play') return $('play');
  return null;
}

// The control a step's action asks for: highlighted, its section opened, and scrolled into
// view inside the side panel (the lesson box stays where it is); "Show me" scrolls the page.
function bringTarget(d) {
  for (const el of document.querySelectorAll('.lesson-target')) el.classList.remove('lesson-target');
  const el = targetOf(d);
  $('lesson-show').hidden = !el;
  if (!el) return;
  el.classList.add('lesson-target');
  for (let p = el.parentElement; p; p = p.parentElement) if (p.tagName === 'DETAILS') p.open = true;
  const panel = el.closest('.panel');
  if (panel && getComputedStyle(panel).overflowY !== 'visible') {
    // What of the panel is on screen: bring the control to the top of that.
    const r = el.getBoundingClientRect();
    const pr = panel.getBoundingClientRect();
    const top = Math.max(pr.top, 0);
    const bottom = Math.min(pr.bottom, window.innerHeight);
    if (r.top < top || r.bottom > bottom) panel.scrollTop += r.top - top - 12;
  }
}

// "Show me": the step's control inside the side panel first (the lesson box stays); the page
// only if still off screen, and just enough to bring it in.
function showTarget(d, box) {
  const el = targetOf(d);
  if (!el) return;
  bringTarget(d);
  const r = el.getBoundingClientRect();
  // What of the window is free: above the lesson sheet on a phone, all of it elsewhere.
  const free = narrow() && getComputedStyle(box).position === 'fixed' ? box.getBoundingClientRect().top : window.innerHeight;
  if (r.bottom > free) window.scrollBy({ top: Math.min(r.top - 8, r.bottom - free + 12), behavior: 'instant' });
  else if (r.top < 0) window.scrollBy({ top: r.top - 12, behavior: 'instant' });
  const input = el.matches('input, button, canvas') ? el : el.querySelector('input, button');
  input?.focus({ preventScroll: true });
}

// The lesson box: the lessons read, the step on screen, its words and check kept current.
class LessonBox {
  constructor(api) {
    this.api = api;
    this.box = $('lesson');
    this.select = $('lesson-select');
    /** @type {Map<string, any>} each lesson read, by name */
    this.lessons = new Map();
    /** @type {string[]} */
    this.order = [];
    /** @type {{name: string, index: number, predicted: any, detour: string | null} | null} */
    this.current = null;
    this.applying = false;
    this.printing = false;
  }

  async loadIndex() {
    const { api } = this;
    try {
      this.order = await (await fetch('lessons/index.json')).json();
    } catch (e) {
      api.showError(tl('The lessons could not be listed (lessons/index.json: {why}); the playground works without them.', { why: e.message }));
      this.order = [];
    }
    for (const name of this.order) {
      try {
        const l = await (await fetch(`lessons/${name}.json`)).json();
        if (!Array.isArray(l.steps) || !l.steps.length) throw new Error(tl('it has no steps'));
        this.lessons.set(name, l);
        this.select.append(new Option(l.title ? tl(l.title) : name, name));
      } catch (e) {
        api.showError(tl('Lesson "{name}" could not be read ({why}); the other lessons still work.', { name, why: e.message }));
      }
    }
    this.order = this.order.filter((n) => this.lessons.has(n));
  }

  // Step `index` of lesson `name`, entered as a learner who followed the lesson would be.
  async enter(name, index) {
    const { api, box } = this;
    const steps = this.lessons.get(name).steps;
    // A step that asks for a prediction never shows its run first.
    api.hidePlan(!!steps[index].predict);
    await this.replay(steps, index);
    this.current = { name, index, predicted: null, detour: null };
    $('lesson-detour').hidden = true;
    delete box.dataset.detour;
    api.setPrediction(null);
    // The Lessons menu names the lesson that runs (also when a link opened it).
    this.select.value = name;
    box.hidden = false;
    document.body.dataset.lesson = name;
    history.replaceState(null, '', `#lesson=${encodeURIComponent(name)}`);
    markSeen();
    $('lesson-offer').hidden = true;
    this.render();
    // On a phone the lesson is a sheet at the screen's foot: the map goes to the top above it.
    if (narrow() && !this.printing) $('scene').scrollIntoView({ block: 'start' });
    await api.settled();
    this.update();
  }

  // Every setup from the step that loads the scenario, and every earlier step's action.
  async replay(steps, index) {
    const { api } = this;
    this.applying = true;
    try {
      for (let j = replayStart(steps, index); j <= index; j++) {
        const s = steps[j].setup || {};
        if (s.scenario) await api.loadNamed(s.scenario);
        if (s.planner) api.setPreset(s.planner);
        if (s.improvements) api.setToggles(s.improvements);
        if (s.params) api.setParams(s.params);
        if (j < index) this.apply(steps[j].do);
      }
    } finally {
      this.applying = false;
    }
  }

  apply(d) {
    const { api } = this;
    if (!d) return;
    if (d.kind === 'toggle') api.setToggles({ [d.toggle]: d.on });
    else if (d.kind === 'preset') api.setPreset(d.preset);
    else if (d.kind === 'param') api.setParams({ [d.param]: d.value });
    else if (d.kind === 'drag') api.moveTo(d.target, d.index, d.to);
  }

  step() {
    return this.current ? this.lessons.get(this.current.name).steps[this.current.index] : null;
  }

  render() {
    const { current } = this;
    const l = this.lessons.get(current.name);
    const s = this.step();
    $('lesson-title').textContent = l.title ? tl(l.title) : current.name;
    $('lesson-progress').textContent = tl('Step {k} of {n}', { k: current.index + 1, n: l.steps.length });
    $('lesson-text').textContent = s.text ? tl(s.text) : '';
    $('lesson-task').textContent = s.task ? tl('Do: {task}', { task: tl(s.task) }) : tl('Do: read, look, then press Next.');
    $('lesson-back').disabled = current.index === 0;
    const d = s.do;
    this.api.setMark(d && d.kind === 'drag' ? { at: d.to, r: d.within } : null);
    bringTarget(d);
    this.renderPrediction(s);
    // A claim worth testing beyond this one scene: one click runs the Robustness sweep.
    $('lesson-claim').hidden = !s.sweep;
    if (s.sweep) {
      $('lesson-claim-text').textContent = tl(s.sweep.claim);
      $('lesson-sweep').textContent = tl('Test it over {n} scenes', { n: s.sweep.fields });
    }
  }

  // The prediction a step asks for before its run is shown.
  renderPrediction(s) {
    const { api, current } = this;
    const p = s.predict;
    const panel = $('lesson-predict');
    const options = $('lesson-options');
    options.replaceChildren();
    panel.hidden = !p;
    api.hidePlan(!!p && !current.predicted);
    api.wantPoint(null);
    // "Look for" says what the run shows: never before the learner has predicted it.
    const waiting = !!p && !current.predicted;
    $('lesson-look').textContent = !s.look ? '' : waiting ? tl('Look for: shown once you have made your prediction.') : tl('Look for: {look}', { look: tl(s.look) });
    $('lesson-tally').textContent = tallyText(tally());
    if (!p) return;
    $('lesson-question').textContent = tl('Predict: {question}', { question: tl(p.question) });
    $('lesson-verdict').textContent = current.predicted ? current.predicted.text : '';
    panel.dataset.predicted = String(!!current.predicted);
    if (current.predicted) return;
    const reveal = (answer) => this.reveal(answer);
    fillAnswers(options, p, api.state().scene.bounds, reveal);
    if (p.kind !== 'choice') api.wantPoint(reveal);
  }

  // The learner's prediction: reveal the run, play it from its start, say how close it was.
  async reveal(answer) {
    const { api, current } = this;
    const s = this.step();
    if (!s || !s.predict || current.predicted) return;
    api.wantPoint(null);
    await api.settled();
    current.predicted = predictionVerdict(s.predict, answer, api.state().result);
    recordPrediction(`${current.name}:${current.index}`, current.predicted.right);
    // A point prediction stays on the map beside where the robot really went.
    if (s.predict.kind === 'point') {
      api.setPrediction({ mark: answer, target: current.predicted.target ?? null,
        label: s.predict.answer === 'trap' ? tl('where it got stuck') : tl('where it ended') });
    }
    api.hidePlan(false);
    this.renderPrediction(s);
    api.play();
    this.update();
  }

  // Ours: the lesson as a handout to print: each step entered in turn, its action
  // done and its run shown, the map (with its key) captured with the step's words as caption;
  // then the browser's print dialog, then back to the step the learner was on.
  async handout() {
    if (!this.current) return;
    const { name, index } = this.current;
    this.printing = true;
    await buildHandout($('handout'), this.lessons.get(name), name, {
      enter: (n, k) => this.enter(n, k), apply: (d) => this.apply(d), api: this.api,
      answered: (predicted) => { this.current.predicted = predicted; },
    });
    this.printing = false;
    await this.enter(name, index);
    document.body.dataset.printing = 'ready';
    $('handout').hidden = false;
    window.print();
    $('handout').hidden = true;
    document.body.dataset.printing = 'done';
  }

  // The map shows a scene of the step's sweep (a bar or a See it button): the lesson says so
  // and waits; its words are about its own scene, which one click brings back.
  detour(label) {
    if (!this.current) return;
    this.current.detour = label;
    $('lesson-detour-text').textContent = tl("On the map now: {scene}, a scene of the sweep, not this step's scene. The step's words and its check wait for you to come back.", { scene: label });
    $('lesson-detour').hidden = false;
    this.box.dataset.detour = 'true';
    this.update();
  }

  // Re-check the current step against the page's state (called after every settled plan).
  update() {
    const { api, current, box } = this;
    if (!current || this.applying) return;
    const steps = this.lessons.get(current.name).steps;
    const last = current.index === steps.length - 1;
    const at = { index: current.index, last, predicted: current.predicted, detour: current.detour, hasNext: !!nextLessonOf(this.order, current.name) };
    const v = stepView(this.step(), api.state(), api.presets(), at, api.why);
    const status = $('lesson-status');
    status.dataset.done = String(v.done);
    box.dataset.done = String(v.done);
    status.textContent = v.status;
    $('lesson-evidence').textContent = v.evidence;
    $('lesson-why').textContent = v.why;
    $('lesson-why').hidden = !v.why;
    const next = $('lesson-next');
    next.disabled = !v.done;
    if (v.paused) return;
    box.dataset.step = String(current.index);
    next.textContent = v.nextLabel;
  }

  // Open the lesson step of a `#lesson=NAME&step=K&at=I` address (at load, and when such a
  // link is pasted into the open tab); true when the address named a lesson.
  async openHash() {
    const h = parseLessonHash(location.hash);
    if (!h) return false;
    if (!this.lessons.has(h.name)) {
      this.api.showError(tl('There is no lesson called "{name}"; the lessons are: {list}. Pick one under Lessons.', { name: h.name, list: this.order.join(', ') }));
      return false;
    }
    const k = Math.min(h.step, this.lessons.get(h.name).steps.length - 1);
    await this.enter(h.name, Math.max(0, k));
    // The moment of the run the link was made at (ours).
    if (h.at !== null) { await this.api.settled(); this.api.seek(h.at); }
    return true;
  }

  exit() {
    const { api } = this;
    this.current = null;
    this.box.hidden = true;
    api.hidePlan(false);
    api.wantPoint(null);
    bringTarget(null);
    delete document.body.dataset.lesson;
    api.setMark(null);
    api.setPrediction(null);
    if (location.hash.startsWith('#lesson=')) history.replaceState(null, '', location.pathname + location.search);
  }

  next() {
    const { current } = this;
    if (!current) return;
    if (current.index + 1 < this.lessons.get(current.name).steps.length) this.enter(current.name, current.index + 1);
    else {
      const n = nextLessonOf(this.order, current.name);
      if (n) this.enter(n, 0); else { this.exit(); $('lesson-done').hidden = false; }
    }
  }

  fold() {
    const folded = this.box.dataset.folded !== 'true';
    this.box.dataset.folded = String(folded);
    $('lesson-fold').textContent = (folded ? tl('Unfold') : tl('Fold'));
    $('lesson-fold').setAttribute('aria-expanded', String(!folded));
  }

  // The lesson box's buttons.
  wire() {
    const on = (id, f) => $(id).addEventListener('click', f);
    const here = () => this.current;
    on('lesson-print', () => { this.handout(); });
    on('lesson-fold', () => this.fold());
    on('lesson-sweep', () => { const s = this.step(); if (s && s.sweep) this.api.runSweep(s.sweep); });
    on('lesson-show', () => showTarget(this.step()?.do, this.box));
    on('lesson-detour-back', () => { if (here()) this.enter(here().name, here().index); });
    on('lesson-next', () => this.next());
    on('lesson-back', () => { if (here() && here().index > 0) this.enter(here().name, here().index - 1); });
    on('lesson-exit', () => this.exit());
    on('lesson-start', () => { $('lesson-done').hidden = true; if (this.select.value) this.enter(this.select.value, 0); });
    on('lesson-offer-yes', () => { if (this.order.length) this.enter(this.order[0], 0); });
    on('lesson-offer-no', () => { $('lesson-offer').hidden = true; markSeen(); });
  }

  // Load the lesson list; then open `#lesson=NAME` or offer the first lesson on a first visit.
  // `offer: false` (a shared scene was opened) never puts the lesson offer over it.
  async start({ offer = true } = {}) {
    await this.loadIndex();
    if (await this.openHash()) return;
    let seen = false;
    try { seen = localStorage.getItem(SEEN_KEY) === '1'; } catch { seen = true; }
    if (offer && !seen && this.order.length) $('lesson-offer').hidden = false;
  }
}

// The lesson box on the page, driven through `api` (the page's lesson host).
export function setupLessons(api) {
  const lessons = new LessonBox(api);
  lessons.wire();
  // Re-check the step after every plan shown and every move of the robot.
  on('plan-shown', () => lessons.update());
  on('robot-moved', () => lessons.update());
  return {
    start: (opts) => lessons.start(opts),
    openHash: () => lessons.openHash(),
    detour: (label) => lessons.detour(label),
    exit: () => { if (lessons.current) lessons.exit(); },
    update: () => lessons.update(),
    active: () => {
      const c = lessons.current;
      return c ? { name: c.name, index: c.index, done: lessons.box.dataset.done === 'true', predicted: c.predicted, detour: c.detour } : null;
    },
    list: () => lessons.order.map((n) => ({ name: n, title: lessons.lessons.get(n).title, steps: lessons.lessons.get(n).steps })),
    open: (name, index = 0) => lessons.enter(name, index),
  };
}
