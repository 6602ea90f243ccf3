// The offline copy of the playground (ours): a service worker that keeps every file
// of one version (www/precache.json, written by `make stage`) in one cache and serves the
// page from it, so after one visit every planner, lesson, scenario (BARN worlds where staged)
// and the Robustness panel work with the network off.
//
// Its version is in its URL (`sw.js?v=VERSION`, registered by www/js/ui/offline.js): a new
// version of the page is a new worker, which fills a cache of its own, waits until the page
// says to take over (the page shows "a new version is ready"), then deletes the old cache. A
// page is served by one worker from one cache, so never a mix of two versions.
/** @type {ServiceWorkerGlobalScope} the worker's own scope, typed (make lint checks this file) */
const sw = /** @type {any} */ (self);
const VERSION = new URL(sw.location.href).searchParams.get('v') || 'dev';
const CACHE = `apf-${VERSION}`;

sw.addEventListener('install', (ev) => {
  ev.waitUntil((async () => {
    const list = await (await fetch('precache.json', { cache: 'no-store' })).json();
    const cache = await caches.open(CACHE);
    // `reload`: past the HTTP cache, so the copy is this version's files.
    await cache.addAll(['./', 'precache.json', ...list.files].map((f) => new Request(f, { cache: 'reload' })));
  })());
});

sw.addEventListener('activate', (ev) => {
  ev.waitUntil((async () => {
    for (const name of await caches.keys()) if (name.startsWith('apf-') && name !== CACHE) await caches.delete(name);
    await sw.clients.claim();
  })());
});

// The page asks the waiting worker to take over once the user agrees (the update note).
sw.addEventListener('message', (ev) => { if (ev.data === 'apf:take-over') sw.skipWaiting(); });

sw.addEventListener('fetch', (ev) => {
  const req = ev.request;
  const url = new URL(req.url);
  if (req.method !== 'GET' || url.origin !== sw.location.origin) return;
  // The version list: from the network when there is one (so the page finds a new version),
  // else this worker's copy.
  if (url.pathname.endsWith('/precache.json')) {
    ev.respondWith(fetch(req, { cache: 'no-store' }).catch(async () => (await caches.open(CACHE)).match('precache.json') ?? Response.error()));
    return;
  }
  ev.respondWith((async () => {
    const cache = await caches.open(CACHE);
    // A page address with a query (?lesson=..., ?embed) is the page itself.
    const hit = await cache.match(req, { ignoreSearch: true });
    if (hit) return hit;
    try {
      return await fetch(req);
    } catch (e) {
      return new Response(`offline, and ${url.pathname} is not in the offline copy (version ${VERSION})`, { status: 503, headers: { 'content-type': 'text/plain' } });
    }
  })());
});
