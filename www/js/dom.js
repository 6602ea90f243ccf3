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

export const fmt = (v, d = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(d));
// (A point not known yet, say during a result's hand-over, reads as dashes, never a crash.)
export const pt = (p) => `(${fmt(p?.[0], 1)}, ${fmt(p?.[1], 1)})`;
