// Messages and the small DOM helpers every module of the page uses: `$` by id, the one
// message line (showError / clearError) and number formats for people. Owns nothing but the
// message element's text. Numbers for people follow the page's language (i18n.js).
import { humanize, nextStep } from './util.js';
import { tl, en, num, coordSeparator } from './i18n.js';

/** @type {(id: string) => any} the element of that id (its kind is the page's: an input, a canvas...) */
export const $ = (id) => document.getElementById(id);

// Show a message under the outcome line (an ARIA alert, so it is also read out) and, when
// `near` is given, right after the control that caused it too, where the user is looking.
export function showError(text, near = null) {
  const m = $('message');
  m.textContent = text;
  m.hidden = false;
  for (const old of document.querySelectorAll('.near-message')) old.remove();
  if (near) {
    const p = document.createElement('p');
    p.className = 'near-message';
    p.textContent = text;
    near.insertAdjacentElement('afterend', p);
  }
}

export function clearError() {
  $('message').hidden = true;
  $('message').textContent = '';
  for (const old of document.querySelectorAll('.near-message')) old.remove();
}

export function errorText(e) {
  return e instanceof Error ? e.message : String(e);
}

// Run an edit; on error show it (rounded for people, with what to do next) and report false.
// The wasm World rejects an invalid edit without changing anything, so the last good scene
// stays. `onTry` runs first (the model stamps the input time there).
// The edit's name in the page's language ("Obstacle 3 radius" -> "障碍物 3 的半径").
function whatWords(what) {
  const o = /^Obstacle (\d+)( shape| radius| velocity)?$/.exec(what);
  if (o) {
    const forms = { '': en('Obstacle {n}'), ' shape': en('Obstacle {n} shape'), ' radius': en('Obstacle {n} radius'), ' velocity': en('Obstacle {n} velocity') };
    return tl(forms[o[2] ?? ''], { n: o[1] });
  }
  const p = /^Parameter (\w+)$/.exec(what);
  if (p) return tl('Parameter {name}', { name: p[1] });
  return tl(what);
}

export function tryEdit(what, fn, onTry = () => {}, near = null) {
  onTry();
  try {
    fn();
    clearError();
    return true;
  } catch (e) {
    showError(`${whatWords(what)}: ${humanize(errorText(e))}. ${nextStep(what)}`, near);
    return false;
  }
}

// The number typed in a number box; throws with a plain message when the box holds none (an
// empty box, or letters, which the browser reports as an empty value), so a typo is never
// read as 0. `empty`: the value an empty box stands for (undefined: an empty box is refused).
export function numberIn(input, empty = undefined) {
  if (input.validity && input.validity.badInput) throw new Error(tl('what you typed is not a number; type digits, e.g. {example}', { example: num(2.5, 1) }));
  const raw = String(input.value).trim();
  if (raw === '') {
    if (empty !== undefined) return empty;
    throw new Error(tl('the box is empty; type a number'));
  }
  // A decimal comma typed in a text box (Spanish) reads as the decimal mark.
  const v = Number(/^-?\d+,\d+$/.test(raw) ? raw.replace(',', '.') : raw);
  if (Number.isNaN(v)) throw new Error(tl('"{text}" is not a number', { text: raw }));
  return v;
}

// In the page's language: "1.50" in English and Chinese, "1,50" in Spanish.
export const fmt = (v, d = 2) => num(v, d);
// (A point not known yet, say during a result's hand-over, reads as dashes, never a crash.)
export const pt = (p) => `(${fmt(p?.[0], 1)}${coordSeparator()}${fmt(p?.[1], 1)})`;
