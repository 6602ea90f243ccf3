// Ours: the offline copy. Registers the service worker (www/sw.js) of this page's
// version (read from precache.json; when offline, the worker's own copy answers) and, when a
// newer version has been fetched in the background, shows the update note: *Reload* hands the
// page to the new version at once (never a mix of two). Owns the note; nothing else.
import { $ } from '../dom.js';

export async function setupOffline() {
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return;
  let version = 'dev';
  try {
    const list = await (await fetch('precache.json', { cache: 'no-store' })).json();
    version = list.version;
  } catch (e) {
    return; // not staged (no precache.json): no offline copy
  }
  const hadController = !!navigator.serviceWorker.controller;
  let reg;
  try {
    reg = await navigator.serviceWorker.register(`sw.js?v=${encodeURIComponent(version)}`);
  } catch (e) {
    return; // a browser that refuses (private mode, a policy): the page works online as before
  }
  if (!reg) return; // service workers blocked (an automated browser's setting)
  const note = $('update-note');
  const offer = (worker) => {
    note.hidden = false;
    $('update-reload').onclick = () => worker.postMessage('apf:take-over');
  };
  // A worker of a newer version, installed while an older one serves the page, waits for the
  // page to agree.
  if (reg.waiting && hadController) offer(reg.waiting);
  reg.addEventListener('updatefound', () => {
    const w = reg.installing;
    if (!w) return;
    w.addEventListener('statechange', () => {
      if (w.state === 'installed' && navigator.serviceWorker.controller) offer(w);
    });
  });
  let controlled = hadController;
  let reloading = false;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    // The first visit's worker takes control without a reload; a new version reloads the page.
    if (!controlled) { controlled = true; return; }
    if (reloading) return;
    reloading = true;
    location.reload();
  });
  document.body.dataset.offlineVersion = version;
}

// For the hook: whether this page is served by the offline copy, and of which version.
export const offlineState = () => ({
  controlled: !!(navigator.serviceWorker && navigator.serviceWorker.controller),
  version: document.body.dataset.offlineVersion || null,
  updateReady: !$('update-note').hidden,
});
