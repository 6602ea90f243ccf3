// A lesson as a handout to print (ours): each step entered in turn, its action done
// and its run shown, the map (with its key) captured with the step's words as caption; a step
// that asks for a prediction first shows its question over the scene without its run.
import { tl } from '../i18n.js';
import { evidence } from './lesson-check.js';

// Fill `section` with the handout of lesson `l` (named `name`). `enter(name, k)` opens step k,
// `apply(do)` does a step's action, `answered(p)` marks the step's prediction made, `api` is
// the lessons' page interface (snapshot, hidePlan, settled, state, why).
export async function buildHandout(section, l, name, { enter, apply, api, answered }) {
  section.replaceChildren();
  const h = document.createElement('h1');
  h.textContent = l.title ? tl(l.title) : name;
  section.append(h);
  if (l.summary) para(section, tl(l.summary));
  document.body.dataset.printing = 'building';
  for (let k = 0; k < l.steps.length; k++) {
    await enter(name, k);
    const s = l.steps[k];
    const at = { k, n: l.steps.length, text: s.text ? tl(s.text) : '' };
    // The question first, over the scene without its run, with the choices and room to
    // answer; the run that answers it comes after.
    if (s.predict) section.append(questionFigure(s.predict, at, api.snapshot()));
    answered(s.predict ? { right: true, text: '' } : null);
    api.hidePlan(false);
    if (s.do) { apply(s.do); await api.settled(); }
    section.append(runFigure(s, at, api));
  }
}

function para(parent, text, cls = '') {
  const p = document.createElement('p');
  p.textContent = text;
  if (cls) p.className = cls;
  parent.append(p);
  return p;
}

// A figure of the map as it is now (`src`, a data URL) with an empty caption to fill.
function snapshotFigure(className, src, alt) {
  const fig = document.createElement('figure');
  fig.className = className;
  const img = document.createElement('img');
  img.src = src;
  img.alt = alt;
  const cap = document.createElement('figcaption');
  fig.append(img, cap);
  return { fig, cap };
}

// Step `at.k`'s question over its scene without the run: the choices, or room for a spot.
function questionFigure(p, { k, n, text }, src) {
  const { fig, cap } = snapshotFigure('handout-step handout-question', src, tl('Step {k}, before the run: {text}', { k: k + 1, text }));
  para(cap, tl('Step {k} of {n}. {text}', { k: k + 1, n, text }));
  para(cap, tl('Predict: {question}', { question: tl(p.question) }), 'handout-ask');
  if (p.kind === 'choice') {
    const ol = document.createElement('ol');
    ol.className = 'handout-choices';
    for (const o of p.options) { const li = document.createElement('li'); li.textContent = `\u2610 ${tl(o)}`; ol.append(li); }
    cap.append(ol);
  } else {
    para(cap, tl('Mark the spot on the picture, or write it down: x = ______ m, y = ______ m'));
  }
  para(cap, tl('Why? ________________________________________________'), 'handout-room');
  return fig;
}

// Step `at.k`'s run, with its words, the answer of its prediction, the evidence and the why.
function runFigure(s, { k, n, text }, api) {
  const { fig, cap } = snapshotFigure('handout-step', api.snapshot(), tl('Step {k}: {text}', { k: k + 1, text }));
  const parts = s.predict ? [tl('Step {k}, the answer: the run.', { k: k + 1 })] : [tl('Step {k} of {n}. {text}', { k: k + 1, n, text })];
  if (s.predict && s.predict.kind === 'choice') {
    const answer = tl(s.predict.options[s.predict.answer]);
    parts.push(s.predict.explain ? tl('Answer: {answer} ({explain}).', { answer, explain: tl(s.predict.explain) }) : tl('Answer: {answer}.', { answer }));
  }
  if (s.task) parts.push(tl('Do: {task}', { task: tl(s.task) }));
  if (s.look) parts.push(tl('Look for: {look}', { look: tl(s.look) }));
  parts.push(evidence(api.state().result));
  if (api.why) { const why = api.why(); if (why) parts.push(why); }
  for (const t of parts) para(cap, t);
  return fig;
}
