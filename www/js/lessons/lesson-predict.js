// The ways a learner answers a step's prediction, in the lesson box (ours): a button per
// option for a choice; for a point, a click on the map or the spot typed as x and y (m).
import { tl, num } from '../i18n.js';

/** @type {(id: string) => any} the element of that id */
const $ = (id) => document.getElementById(id);

// Fill `options` with the answers of prediction `p`; `answer(k | [x, y])` takes the learner's.
// `bounds` [x0, y0, x1, y1] are the scene's (a typed spot must lie on the map).
export function fillAnswers(options, p, bounds, answer) {
  if (p.kind === 'choice') options.append(...choiceButtons(p.options, answer));
  else options.append(pointHint(), pointForm(bounds, answer));
}

function choiceButtons(list, answer) {
  return list.map((o, k) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'predict-option';
    b.textContent = tl(o);
    b.addEventListener('click', () => answer(k));
    return b;
  });
}

function pointHint() {
  const hint = document.createElement('span');
  hint.className = 'muted';
  hint.textContent = tl('Click (or tap) the map where you think, or type the spot: the run is shown after.');
  return hint;
}

// The keyboard way: typed x and y (m) and Enter or "Place my mark".
function pointForm(bounds, answer) {
  const form = document.createElement('form');
  form.className = 'predict-at row';
  const [x0, y0, x1, y1] = bounds;
  const place = document.createElement('button');
  place.type = 'submit';
  place.id = 'lesson-predict-place';
  place.textContent = tl('Place my mark');
  form.append(axisBox('x', +((x0 + x1) / 2).toFixed(1)), axisBox('y', +((y0 + y1) / 2).toFixed(1)), place);
  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    const x = Number($('lesson-predict-x').value);
    const y = Number($('lesson-predict-y').value);
    if (!Number.isFinite(x) || !Number.isFinite(y) || x < x0 || x > x1 || y < y0 || y > y1) {
      $('lesson-verdict').textContent = tl('Type a spot on the map: x from {x0} to {x1}, y from {y0} to {y1} (m).', { x0: num(x0, 1), x1: num(x1, 1), y0: num(y0, 1), y1: num(y1, 1) });
      return;
    }
    answer([x, y]);
  });
  return form;
}

function axisBox(axis, value) {
  const label = document.createElement('label');
  label.textContent = `${axis} (m) `;
  const input = document.createElement('input');
  input.type = 'number';
  input.step = '0.1';
  input.id = `lesson-predict-${axis}`;
  input.value = String(value);
  label.append(input);
  return label;
}
