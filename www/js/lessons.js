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
// says how close the prediction was (ours). This file is the lesson box; the checks
// are in lesson-check.js (pure), the printed handout in handout.js.
import { tl, num } from './i18n.js';
import { actionDone, evidence, predictionVerdict, recordPrediction, tally, tallyText, expectationsFailed } from './lesson-check.js';
import { buildHandout } from './handout.js';

// The checks, for the page's other modules and the tests.
export { actionDone, evidence, predictionVerdict, tally, tallyText, expectationsFailed };

const SEEN_KEY = 'apf-lessons-seen';

// api: {loadNamed(key), setPreset(name), setToggles(obj), setParams(obj), moveTo(target, index,
//       [x, y]), state() -> {scene, improvements, params, result}, settled(), presets(),
//       setMark(mark|null), showError(text)}
// A phone-sized window (the lesson is a sheet at its foot); false outside a browser (the
// lesson checks run under Node too).
const narrow = () => typeof window !== 'undefined' && window.matchMedia('(max-width: 900px)').matches;

export function setupLessons(api) {
  /** @type {(id: string) => any} the element of that id (its kind is the page's: an input, a canvas...) */
  const $ = (id) => document.getElementById(id);
  let printing = false;
  const box = $('lesson');
  const select = $('lesson-select');
  const lessons = new Map();
  let order = [];
  let current = null; // {lesson, step}
  let applying = false;

  async function loadIndex() {
    try {
      order = await (await fetch('lessons/index.json')).json();
    } catch (e) {
      api.showError(tl('The lessons could not be listed (lessons/index.json: {why}); the playground works without them.', { why: e.message }));
      order = [];
    }
    for (const name of order) {
      try {
        const l = await (await fetch(`lessons/${name}.json`)).json();
        if (!Array.isArray(l.steps) || !l.steps.length) throw new Error(tl('it has no steps'));
        lessons.set(name, l);
        select.append(new Option(l.title ? tl(l.title) : name, name));
      } catch (e) {
        api.showError(tl('Lesson "{name}" could not be read ({why}); the other lessons still work.', { name, why: e.message }));
      }
    }
    order = order.filter((n) => lessons.has(n));
  }

  // The state a step starts from: the latest scenario at or before it, then every setup and
  // every earlier step's action in order (so Back, and a link to any step, land where a
  // learner who followed the lesson would be).
  async function enter(name, index) {
    const lesson = lessons.get(name);
    const steps = lesson.steps;
    // A step that asks for a prediction never shows its run first.
    api.hidePlan(!!steps[index].predict);
    let first = 0;
    for (let j = index; j >= 0; j--) if (steps[j].setup && steps[j].setup.scenario) { first = j; break; }
    applying = true;
    try {
      for (let j = first; j <= index; j++) {
        const s = steps[j].setup || {};
        if (s.scenario) await api.loadNamed(s.scenario);
        if (s.planner) api.setPreset(s.planner);
        if (s.improvements) api.setToggles(s.improvements);
        if (s.params) api.setParams(s.params);
        if (j < index) apply(steps[j].do);
      }
    } finally {
      applying = false;
    }
    current = { name, index, predicted: null, detour: null };
    $('lesson-detour').hidden = true;
    delete box.dataset.detour;
    api.setPrediction(null);
    // The Lessons menu names the lesson that runs (also when a link opened it).
    select.value = name;
    box.hidden = false;
    document.body.dataset.lesson = name;
    history.replaceState(null, '', `#lesson=${encodeURIComponent(name)}`);
    try { localStorage.setItem(SEEN_KEY, '1'); } catch { /* storage blocked */ }
    $('lesson-offer').hidden = true;
    render();
    // On a phone the lesson is a sheet at the screen's foot: the map goes to the top above it.
    if (narrow() && !printing) $('scene').scrollIntoView({ block: 'start' });
    await api.settled();
    update();
  }

  function apply(d) {
    if (!d) return;
    if (d.kind === 'toggle') api.setToggles({ [d.toggle]: d.on });
    else if (d.kind === 'preset') api.setPreset(d.preset);
    else if (d.kind === 'param') api.setParams({ [d.param]: d.value });
    else if (d.kind === 'drag') api.moveTo(d.target, d.index, d.to);
  }

  function step() {
    return current ? lessons.get(current.name).steps[current.index] : null;
  }

  function render() {
    const l = lessons.get(current.name);
    const s = step();
    $('lesson-title').textContent = l.title ? tl(l.title) : current.name;
    $('lesson-progress').textContent = tl('Step {k} of {n}', { k: current.index + 1, n: l.steps.length });
    $('lesson-text').textContent = s.text ? tl(s.text) : '';
    $('lesson-task').textContent = s.task ? tl('Do: {task}', { task: tl(s.task) }) : tl('Do: read, look, then press Next.');
    $('lesson-back').disabled = current.index === 0;
    const d = s.do;
    api.setMark(d && d.kind === 'drag' ? { at: d.to, r: d.within } : null);
    bringTarget(d);
    renderPrediction(s);
    // A claim worth testing beyond this one scene: one click runs the Robustness sweep.
    $('lesson-claim').hidden = !s.sweep;
    if (s.sweep) {
      $('lesson-claim-text').textContent = tl(s.sweep.claim);
      $('lesson-sweep').textContent = tl('Test it over {n} scenes', { n: s.sweep.fields });
    }
  }

  // The prediction a step asks for before its run is shown.
  function renderPrediction(s) {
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
    if (p.kind === 'choice') {
      p.options.forEach((o, k) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.className = 'predict-option';
        b.textContent = tl(o);
        b.addEventListener('click', () => reveal(k));
        options.append(b);
      });
    } else {
      const hint = document.createElement('span');
      hint.className = 'muted';
      hint.textContent = tl('Click (or tap) the map where you think, or type the spot: the run is shown after.');
      // The keyboard way: typed x and y (m) and Enter or "Place my mark".
      const form = document.createElement('form');
      form.className = 'predict-at row';
      const box = (axis, value) => {
        const label = document.createElement('label');
        label.textContent = `${axis} (m) `;
        const input = document.createElement('input');
        input.type = 'number';
        input.step = '0.1';
        input.id = `lesson-predict-${axis}`;
        input.value = String(value);
        label.append(input);
        return label;
      };
      const sc = api.state().scene;
      const mid = [(sc.bounds[0] + sc.bounds[2]) / 2, (sc.bounds[1] + sc.bounds[3]) / 2];
      const place = document.createElement('button');
      place.type = 'submit';
      place.id = 'lesson-predict-place';
      place.textContent = tl('Place my mark');
      form.append(box('x', +mid[0].toFixed(1)), box('y', +mid[1].toFixed(1)), place);
      form.addEventListener('submit', (ev) => {
        ev.preventDefault();
        const x = Number($('lesson-predict-x').value);
        const y = Number($('lesson-predict-y').value);
        const [x0, y0, x1, y1] = sc.bounds;
        if (!Number.isFinite(x) || !Number.isFinite(y) || x < x0 || x > x1 || y < y0 || y > y1) {
          $('lesson-verdict').textContent = tl('Type a spot on the map: x from {x0} to {x1}, y from {y0} to {y1} (m).', { x0: num(x0, 1), x1: num(x1, 1), y0: num(y0, 1), y1: num(y1, 1) });
          return;
        }
        reveal([x, y]);
      });
      options.append(hint, form);
      api.wantPoint((at) => reveal(at));
    }
  }

  // The learner's prediction: reveal the run, play it from its start, say how close it was.
  async function reveal(answer) {
    const s = step();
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
    renderPrediction(s);
    api.play();
    update();
  }

  // The control a step's action asks for: highlighted, its section opened, and scrolled into
  // view inside the side panel (the lesson box stays where it is); "Show me" scrolls the page.
  function targetOf(d) {
    if (!d) return null;
    if (d.kind === 'toggle') return $(`t-${d.toggle}`)?.closest('label') ?? null;
    if (d.kind === 'preset') return $(`preset-${d.preset}`);
    if (d.kind === 'param') return $(`p-${d.param}`)?.closest('.param') ?? $(`p-${d.param}`);
    if (d.kind === 'drag') return $('scene');
    if (d.kind === 'play') return $('play');
    return null;
  }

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

  // Ours: the lesson as a handout to print: each step entered in turn, its action
  // done and its run shown, the map (with its key) captured with the step's words as caption;
  // then the browser's print dialog, then back to the step the learner was on.
  async function handout() {
    if (!current) return;
    const { name, index } = current;
    printing = true;
    await buildHandout($('handout'), lessons.get(name), name, {
      enter, apply, api,
      answered: (predicted) => { current.predicted = predicted; },
    });
    printing = false;
    await enter(name, index);
    document.body.dataset.printing = 'ready';
    $('handout').hidden = false;
    window.print();
    $('handout').hidden = true;
    document.body.dataset.printing = 'done';
  }
  $('lesson-print').addEventListener('click', () => { handout(); });
  $('lesson-fold').addEventListener('click', () => {
    const folded = box.dataset.folded !== 'true';
    box.dataset.folded = String(folded);
    $('lesson-fold').textContent = (folded ? tl('Unfold') : tl('Fold'));
    $('lesson-fold').setAttribute('aria-expanded', String(!folded));
  });
  $('lesson-sweep').addEventListener('click', () => { const s = step(); if (s && s.sweep) api.runSweep(s.sweep); });
  $('lesson-show').addEventListener('click', () => {
    const el = targetOf(step()?.do);
    if (!el) return;
    // Inside the side panel first (the lesson box stays); the page only if still off screen.
    bringTarget(step()?.do);
    const r = el.getBoundingClientRect();
    // What of the window is free: above the lesson sheet on a phone, all of it elsewhere.
    const free = narrow() && getComputedStyle(box).position === 'fixed' ? box.getBoundingClientRect().top : window.innerHeight;
    // Just enough to bring it in, so the map above it stays as much as it can.
    if (r.bottom > free) window.scrollBy({ top: Math.min(r.top - 8, r.bottom - free + 12), behavior: 'instant' });
    else if (r.top < 0) window.scrollBy({ top: r.top - 12, behavior: 'instant' });
    const input = el.matches('input, button, canvas') ? el : el.querySelector('input, button');
    input?.focus({ preventScroll: true });
  });

  // The map shows a scene of the step's sweep (a bar or a See it button): the lesson says so
  // and waits; its words are about its own scene, which one click brings back.
  function detour(label) {
    if (!current) return;
    current.detour = label;
    $('lesson-detour-text').textContent = tl("On the map now: {scene}, a scene of the sweep, not this step's scene. The step's words and its check wait for you to come back.", { scene: label });
    $('lesson-detour').hidden = false;
    box.dataset.detour = 'true';
    update();
  }
  $('lesson-detour-back').addEventListener('click', () => { if (current) enter(current.name, current.index); });

  // Re-check the current step against the page's state (called after every settled plan).
  function update() {
    if (!current || applying) return;
    const s = step();
    const st = api.state();
    if (current.detour) {
      $('lesson-why').hidden = true;
      const status = $('lesson-status');
      status.dataset.done = 'false';
      box.dataset.done = 'false';
      status.textContent = tl('Paused: the map shows {scene}. Press "Back to the lesson\'s scene" to go on with step {k}.', { scene: current.detour, k: current.index + 1 });
      $('lesson-evidence').textContent = evidence(st.result);
      $('lesson-next').disabled = true;
      return;
    }
    $('lesson-evidence').textContent = evidence(st.result);
    const did = actionDone(s.do, st, api.presets());
    const failed = expectationsFailed(s.expect, st.result);
    const predicted = !s.predict || !!current.predicted;
    const done = predicted && did && failed.length === 0 && !!st.result;
    if (!predicted) $('lesson-evidence').textContent = tl('On screen now: the run is hidden until you predict.');
    // Why, not only that: the planner's own decisions in this run, once it is shown.
    const why = predicted && api.why ? api.why() : '';
    $('lesson-why').textContent = why;
    $('lesson-why').hidden = !why;
    const last = current.index === lessons.get(current.name).steps.length - 1;
    const status = $('lesson-status');
    status.dataset.done = String(done);
    box.dataset.done = String(done);
    box.dataset.step = String(current.index);
    const success = s.success ? tl(s.success) : tl('Done.');
    if (done) status.textContent = `✓ ${success} ${last ? tl('That was the last step of this lesson.') : tl('Press Next.')}`;
    else if (!predicted) status.textContent = tl('Waiting for you: make your prediction above; then the run is shown.');
    else if (!did) status.textContent = tl('Waiting for you: {task}', { task: s.task ? tl(s.task) : tl('follow the text.') });
    else status.textContent = tl('Not yet: {failed}.', { failed: failed.join('; ') });
    const next = $('lesson-next');
    next.disabled = !done;
    next.textContent = last ? (nextLesson() ? tl('Next lesson') : tl('Finish')) : tl('Next');
  }

  function nextLesson() {
    const i = order.indexOf(current.name);
    return i >= 0 && i + 1 < order.length ? order[i + 1] : null;
  }

  // Open the lesson step of a `#lesson=NAME&step=K&at=I` address (at load, and when such a
  // link is pasted into the open tab); true when the address named a lesson.
  async function openHash() {
    const m = /^#lesson=([^&]+)(?:&step=(\d+))?(?:&at=(\d+))?/.exec(location.hash);
    if (!m) return false;
    const name = decodeURIComponent(m[1]);
    if (!lessons.has(name)) {
      api.showError(tl('There is no lesson called "{name}"; the lessons are: {list}. Pick one under Lessons.', { name, list: order.join(', ') }));
      return false;
    }
    const k = Math.min(Number(m[2] ?? 1) - 1, lessons.get(name).steps.length - 1);
    await enter(name, Math.max(0, k));
    // The moment of the run the link was made at (ours).
    if (m[3]) { await api.settled(); api.seek(Number(m[3])); }
    return true;
  }

  function exit() {
    current = null;
    box.hidden = true;
    api.hidePlan(false);
    api.wantPoint(null);
    bringTarget(null);
    delete document.body.dataset.lesson;
    api.setMark(null);
    api.setPrediction(null);
    if (location.hash.startsWith('#lesson=')) history.replaceState(null, '', location.pathname + location.search);
  }

  $('lesson-next').addEventListener('click', () => {
    if (!current) return;
    const l = lessons.get(current.name);
    if (current.index + 1 < l.steps.length) enter(current.name, current.index + 1);
    else {
      const n = nextLesson();
      if (n) enter(n, 0); else { exit(); $('lesson-done').hidden = false; }
    }
  });
  $('lesson-back').addEventListener('click', () => { if (current && current.index > 0) enter(current.name, current.index - 1); });
  $('lesson-exit').addEventListener('click', exit);
  $('lesson-start').addEventListener('click', () => { $('lesson-done').hidden = true; if (select.value) enter(select.value, 0); });
  $('lesson-offer-yes').addEventListener('click', () => { if (order.length) enter(order[0], 0); });
  $('lesson-offer-no').addEventListener('click', () => {
    $('lesson-offer').hidden = true;
    try { localStorage.setItem(SEEN_KEY, '1'); } catch { /* storage blocked */ }
  });

  return {
    // Load the lesson list; then open `#lesson=NAME` or offer the first lesson on a first visit.
    // `offer: false` (a shared scene was opened) never puts the lesson offer over it.
    async start({ offer = true } = {}) {
      await loadIndex();
      if (await openHash()) return;
      let seen = false;
      try { seen = localStorage.getItem(SEEN_KEY) === '1'; } catch { seen = true; }
      if (offer && !seen && order.length) $('lesson-offer').hidden = false;
    },
    openHash,
    detour,
    exit: () => { if (current) exit(); },
    update,
    active: () => (current ? { name: current.name, index: current.index, done: box.dataset.done === 'true', predicted: current.predicted, detour: current.detour } : null),
    list: () => order.map((n) => ({ name: n, title: lessons.get(n).title, steps: lessons.get(n).steps })),
    open: (name, index = 0) => enter(name, index),
  };
}
