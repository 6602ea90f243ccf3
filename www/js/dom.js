// Messages and the small DOM helpers every module of the page uses: `$` by id, the one
// message line (showError / clearError) and number formats for people. Owns nothing but the
// message element's text.
import { humanize, nextStep } from './util.js';

export const $ = (id) => document.getElementById(id);

export function showError(text) {
  const m = $('message');
  m.textContent = text;
  m.hidden = false;
}

export function clearError() {
  $('message').hidden = true;
  $('message').textContent = '';
}

export function errorText(e) {
  return e instanceof Error ? e.message : String(e);
}

// Run an edit; on error show it (rounded for people, with what to do next) and report false.
// The wasm World rejects an invalid edit without changing anything, so the last good scene
// stays. `onTry` runs first (the model stamps the input time there).
export function tryEdit(what, fn, onTry = () => {}) {
  onTry();
  try {
    fn();
    clearError();
    return true;
  } catch (e) {
    showError(`${what}: ${humanize(errorText(e))}. ${nextStep(what)}`);
    return false;
  }
}

export const fmt = (v, d = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(d));
export const pt = (p) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`;
