// A lesson as a handout to print (ours): each step entered in turn, its action done
// and its run shown, the map (with its key) captured with the step's words as caption; a step
// that asks for a prediction first shows its question over the scene without its run.
import { tl } from './i18n.js';
import { evidence } from './lesson-check.js';

// Fill `section` with the handout of lesson `l` (named `name`). `enter(name, k)` opens step k,
// `apply(do)` does a step's action, `answered(p)` marks the step's prediction made, `api` is
// the lessons' page interface (snapshot, hidePlan, settled, state, why).
export async function buildHandout(section, l, name, { enter, apply, api, answered }) {
  section.replaceChildren();
  const h = document.createElement('h1');
  h.textContent = l.title ? tl(l.title) : name;
  section.append(h);
  if (l.summary) { const p = document.createElement('p'); p.textContent = tl(l.summary); section.append(p); }
  document.body.dataset.printing = 'building';
  for (let k = 0; k < l.steps.length; k++) {
    await enter(name, k);
    const s = l.steps[k];
    const text = s.text ? tl(s.text) : '';
    const question = s.predict ? tl(s.predict.question) : '';
    const para = (parent, text, cls) => { const p = document.createElement('p'); p.textContent = text; if (cls) p.className = cls; parent.append(p); return p; };
    if (s.predict) {
      // The question first, over the scene without its run, with the choices and room to
      // answer; the run that answers it comes after.
      const q = document.createElement('figure');
      q.className = 'handout-step handout-question';
      const img = document.createElement('img');
      img.src = api.snapshot();
      img.alt = tl('Step {k}, before the run: {text}', { k: k + 1, text });
      const cap = document.createElement('figcaption');
      para(cap, tl('Step {k} of {n}. {text}', { k: k + 1, n: l.steps.length, text }));
      para(cap, tl('Predict: {question}', { question }), 'handout-ask');
      if (s.predict.kind === 'choice') {
        const ol = document.createElement('ol');
        ol.className = 'handout-choices';
        for (const o of s.predict.options) { const li = document.createElement('li'); li.textContent = `\u2610 ${tl(o)}`; ol.append(li); }
        cap.append(ol);
      } else {
        para(cap, tl('Mark the spot on the picture, or write it down: x = ______ m, y = ______ m'));
      }
      para(cap, tl('Why? ________________________________________________'), 'handout-room');
      q.append(img, cap);
      section.append(q);
    }
    answered(s.predict ? { right: true, text: '' } : null);
    api.hidePlan(false);
    if (s.do) { apply(s.do); await api.settled(); }
    const fig = document.createElement('figure');
    fig.className = 'handout-step';
    const img = document.createElement('img');
    img.src = api.snapshot();
    img.alt = tl('Step {k}: {text}', { k: k + 1, text });
    const cap = document.createElement('figcaption');
    const parts = s.predict ? [tl('Step {k}, the answer: the run.', { k: k + 1 })] : [tl('Step {k} of {n}. {text}', { k: k + 1, n: l.steps.length, text })];
    if (s.predict && s.predict.kind === 'choice') {
      const answer = tl(s.predict.options[s.predict.answer]);
      parts.push(s.predict.explain ? tl('Answer: {answer} ({explain}).', { answer, explain: tl(s.predict.explain) }) : tl('Answer: {answer}.', { answer }));
    }
    if (s.task) parts.push(tl('Do: {task}', { task: tl(s.task) }));
    if (s.look) parts.push(tl('Look for: {look}', { look: tl(s.look) }));
    parts.push(evidence(api.state().result));
    if (api.why) { const why = api.why(); if (why) parts.push(why); }
    for (const t of parts) para(cap, t);
    fig.append(img, cap);
    section.append(fig);
  }
}
