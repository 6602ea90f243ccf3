// Messages and the small DOM helpers every module of the page uses: `$` by id, the one
// message line (showError / clearError) and number formats for people. Owns nothing but the
// message element's text.
import { humanize, nextStep } from './util.js';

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
export function tryEdit(what, fn, onTry = () => {}, near = null) {
  onTry();
  try {
    fn();
    clearError();
    return true;
  } catch (e) {
    showError(`${what}: ${humanize(errorText(e))}. ${nextStep(what)}`, near);
    return false;
  }
}

// The number typed in a number box; throws with a plain message when the box holds none (an
// empty box, or letters, which the browser reports as an empty value), so a typo is never
// read as 0. `empty`: the value an empty box stands for (undefined: an empty box is refused).
export function numberIn(input, empty = undefined) {
  if (input.validity && input.validity.badInput) throw new Error('what you typed is not a number; type digits, e.g. 2.5');
  const raw = String(input.value).trim();
  if (raw === '') {
    if (empty !== undefined) return empty;
    throw new Error('the box is empty; type a number');
  }
  const v = Number(raw);
  if (Number.isNaN(v)) throw new Error(`"${raw}" is not a number`);
  return v;
}

export const fmt = (v, d = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(d));
// (A point not known yet, say during a result's hand-over, reads as dashes, never a crash.)
export const pt = (p) => `(${fmt(p?.[0], 1)}, ${fmt(p?.[1], 1)})`;
