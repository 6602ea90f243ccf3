// Undo and redo: owns the two stacks of snapshots {scene, text, improvements} and the
// snapshot on screen. The scene is kept as an object (exact numbers through
// serde-wasm-bindgen) and compared by its JSON text. A drag is one step (recorded when it
// ends); moves of one slider within COALESCE_MS are one step too.
import { $ } from '../dom.js';
import { model } from './model.js';

const UNDO_LIMIT = 200;  // edits kept for undo
const COALESCE_MS = 800; // slider moves of one parameter within this long are one undo step

const history = { undo: [], redo: [], current: null, key: null, at: 0 };

function snapshot() {
  const scene = model.world.scenario();
  return { scene, text: JSON.stringify(scene), improvements: { ...model.improvements } };
}
const same = (a, b) => a && b && a.text === b.text && JSON.stringify(a.improvements) === JSON.stringify(b.improvements);

// After an edit: the state before it goes on the undo stack (`dragging`: not yet, the drag
// is recorded when it ends).
export function recordHistory(undoKey, dragging) {
  const h = history;
  if (dragging) return;
  const now = snapshot();
  if (!h.current) { h.current = now; return; }
  if (same(now, h.current)) return;
  const t = performance.now();
  const coalesce = undoKey && undoKey === h.key && t - h.at < COALESCE_MS && h.undo.length;
  if (!coalesce) {
    h.undo.push(h.current);
    if (h.undo.length > UNDO_LIMIT) h.undo.shift();
  }
  h.current = now;
  h.redo = [];
  h.key = undoKey;
  h.at = t;
  updateUndoButtons();
}

// `apply(snap)` puts a snapshot on screen (the app loads its scene and toggles and replans).
export function undo(apply) {
  if (!history.undo.length) return false;
  history.redo.push(history.current);
  restore(history.undo.pop(), apply);
  return true;
}

export function redo(apply) {
  if (!history.redo.length) return false;
  history.undo.push(history.current);
  restore(history.redo.pop(), apply);
  return true;
}

function restore(snap, apply) {
  history.current = snap;
  history.key = null;
  apply(snap);
  updateUndoButtons();
}

export function updateUndoButtons() {
  $('undo').disabled = !history.undo.length;
  $('redo').disabled = !history.redo.length;
}

export const historySize = () => ({ undo: history.undo.length, redo: history.redo.length });
