// Persistence and sharing: the scene and settings in local storage (a reload shows the latest
// edits), share links (`#state=` + base64url JSON of the scene and toggles), and applying
// saved settings. Owns the storage key and the save timer; reads the model and the view
// settings, writes them only in `applySettings`.
import { embed } from '../ui/frame.js';
import { $, errorText } from '../dom.js';
import { model, ui, fullToggles } from './model.js';
import { humanize } from '../util.js';
import { tl } from '../i18n.js';

const STORAGE_KEY = 'apf-playground-v1';
let saveTimer = 0;

function snapshot() {
  return {
    scene: model.world.scenario(),
    improvements: model.improvements,
    layers: ui.layers,
    heatField: ui.heatField,
    compare: ui.compareOn,
    scenarioKey: model.scenarioKey,
    seed: Number($('seed').value),
    rrtSeed: Number($('rrt-seed').value),
  };
}

function save() {
  saveTimer = 0;
  // An embedded playground (ours) shows its host's scene: it never replaces the
  // visitor's own saved scene.
  if (embed) return;
  try { localStorage.setItem(STORAGE_KEY, JSON.stringify(snapshot())); } catch { /* storage full or blocked */ }
}

export function persistSoon() {
  clearTimeout(saveTimer);
  saveTimer = setTimeout(save, 200);
}

// The last edit survives an immediate reload or closing the tab: a save still waiting is
// written at once when the page is hidden or unloaded.
function flush() {
  // A value typed into a box and not yet applied (no Enter, no Tab) is applied first: leaving
  // the box fires its change, which edits the scene and asks for a save.
  const a = /** @type {HTMLInputElement | null} */ (document.activeElement);
  if (a && a.tagName === 'INPUT' && (a.type === 'number' || a.type === 'text')) a.blur();
  if (saveTimer && model.world) { clearTimeout(saveTimer); save(); }
}
addEventListener('pagehide', flush);
document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });

export function loadSaved() {
  try { return JSON.parse(localStorage.getItem(STORAGE_KEY) || 'null'); } catch { return null; }
}

function b64urlEncode(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  bytes.forEach((b) => { bin += String.fromCharCode(b); });
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}
function b64urlDecode(text) {
  const bin = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

// A link to what is on screen: in a lesson, the lesson step (`#lesson=NAME&step=K`); else the
// scene and toggles (`#state=...`). Either way `at` is the playback position (path index) to
// reopen the run at, when the robot has moved (ours).
export function shareUrl({ at = 0, lesson = null } = {}) {
  const base = `${location.origin}${location.pathname}`;
  const moment = Number.isInteger(at) && at > 0 ? at : 0;
  if (lesson) return `${base}#lesson=${encodeURIComponent(lesson.name)}&step=${lesson.index + 1}${moment ? `&at=${moment}` : ''}`;
  const s = snapshot();
  const state = { scene: s.scene, improvements: s.improvements };
  if (moment) state.at = moment;
  if (ui.zoom) state.view = { k: ui.zoom.k, c: ui.zoom.c };
  return `${base}#state=${b64urlEncode(JSON.stringify(state))}`;
}

// The share link in the address bar, if any: {shared} or {problem} (a message for people).
export function readShareLink() {
  if (!location.hash.startsWith('#state=')) return {};
  try {
    const shared = JSON.parse(b64urlDecode(location.hash.slice(7)));
    if (!shared || typeof shared !== 'object' || !shared.scene) throw new Error(tl('it holds no scene'));
    return { shared };
  } catch (e) {
    return { problem: tl('The share link could not be read ({why}: it may be cut short or edited); showing your last scene instead. Ask for the link again, or use Import JSON.', { why: humanize(errorText(e)) }) };
  }
}

// The link has done its job once its scene is loaded: clean the address bar.
export function clearShareLink() {
  if (location.hash.startsWith('#state=')) history.replaceState(null, '', location.pathname + location.search);
}

export function applySettings(saved) {
  if (saved.improvements) model.improvements = fullToggles(saved.improvements);
  if (saved.layers) Object.assign(ui.layers, saved.layers);
  if (saved.heatField) ui.heatField = saved.heatField;
  if (typeof saved.compare === 'boolean') ui.compareOn = saved.compare;
  if (Number.isFinite(saved.seed)) $('seed').value = saved.seed;
  if (Number.isFinite(saved.rrtSeed)) $('rrt-seed').value = saved.rrtSeed;
  if (saved.scenarioKey) model.scenarioKey = saved.scenarioKey;
}

export function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
