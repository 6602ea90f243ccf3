// Ours: put the APF playground into any page. Load this one script from
// where the playground is served, then place the element (docs/playground.md, "Embed it"):
//
//   <script src="https://where.the.playground.is/embed.js"></script>
//   <apf-playground scenario="s3_u_trap.json" planner="improved" controls="play,presets"></apf-playground>
//
// Attributes: `scenario` (a scenario file of the playground), `scene` (a scenario object as
// JSON, instead), `planner` (traditional, improved, robust, guided), `toggles` (the
// improvements to switch on, comma-separated, instead of a planner), `lesson` and `step` (a
// lesson step), `controls` (play, presets, toggles, tools; default play,presets), `height`
// (CSS, default 420px), `lang` (en, zh-Hans or es: the frame's language). The element runs
// the playground in a frame on its own origin and talks to it with the frame's postMessage
// API; its methods return Promises of the answer: `load(scenario)`, `set({planner, toggles,
// params})`, `play()`, `step()`, `result()`. It fires `apf-ready` once the frame is ready and
// `apf-error` when an attribute's request fails.
(function () {
  'use strict';
  if (window.customElements && window.customElements.get('apf-playground')) return;
  // Where this script (and so the playground) is served from.
  const script = /** @type {HTMLScriptElement | null | undefined} */ (document.currentScript
    || [...document.querySelectorAll('script[src]')].find((s) => /embed\.js(\?|#|$)/.test(/** @type {HTMLScriptElement} */ (s).src)));
  const base = new URL('.', script ? script.src : location.href);

  class ApfPlayground extends HTMLElement {
    static get observedAttributes() { return ['scenario', 'scene', 'planner', 'toggles', 'lesson', 'step', 'controls', 'height', 'lang']; }

    constructor() {
      super();
      this._pending = new Map();
      this._next = 1;
      this._ready = null;
      this._onMessage = (e) => this._message(e);
    }

    connectedCallback() {
      if (this._frame) return;
      this.style.display = this.style.display || 'block';
      const frame = document.createElement('iframe');
      frame.title = this.getAttribute('title') || 'APF playground';
      frame.style.cssText = 'width:100%;border:1px solid #d0d7de;border-radius:6px;display:block';
      frame.style.height = this.getAttribute('height') || '420px';
      frame.setAttribute('allow', 'clipboard-write');
      this._frame = frame;
      this._origin = base.origin;
      let markReady;
      this._ready = new Promise((resolve) => { markReady = resolve; });
      this._markReady = markReady;
      window.addEventListener('message', this._onMessage);
      frame.src = this._src();
      this.append(frame);
    }

    disconnectedCallback() {
      window.removeEventListener('message', this._onMessage);
      for (const { reject } of this._pending.values()) reject(new Error('the apf-playground element was removed'));
      this._pending.clear();
      if (this._frame) this._frame.remove();
      this._frame = null;
    }

    attributeChangedCallback(name, old, value) {
      if (!this._frame || old === value) return;
      if (name === 'height') { this._frame.style.height = value || '420px'; return; }
      // What the frame opens with changed: open it again.
      let markReady;
      this._ready = new Promise((resolve) => { markReady = resolve; });
      this._markReady = markReady;
      this._frame.src = this._src();
    }

    // The frame's address: embed mode, what to open, and this page's origin in the allow list.
    _src() {
      const u = new URL('index.html', base);
      u.searchParams.set('embed', '');
      for (const a of ['scenario', 'planner', 'lesson', 'step', 'lang']) {
        const v = this.getAttribute(a);
        if (v) u.searchParams.set(a, v);
      }
      u.searchParams.set('controls', this.getAttribute('controls') ?? 'play,presets');
      u.searchParams.append('origin', location.origin);
      return u.href;
    }

    _message(e) {
      if (!this._frame || e.source !== this._frame.contentWindow || e.origin !== this._origin) return;
      const m = e.data;
      if (!m || typeof m !== 'object') return;
      if (m.type === 'apf:ready') {
        this._opened().then(() => {
          this._markReady();
          this.dispatchEvent(new CustomEvent('apf-ready'));
        }, (err) => {
          this._markReady();
          this.dispatchEvent(new CustomEvent('apf-error', { detail: { message: err.message } }));
        });
        return;
      }
      const p = this._pending.get(m.id);
      if (!p) return;
      this._pending.delete(m.id);
      if (m.type === 'apf:error') p.reject(new Error(m.message));
      else p.resolve(m);
    }

    // Once the frame is up: the inline scene and the toggles of the attributes.
    async _opened() {
      const scene = this.getAttribute('scene');
      if (scene) {
        let obj;
        try { obj = JSON.parse(scene); } catch (err) { throw new Error(`the scene attribute is not JSON: ${err.message}`); }
        await this._post({ type: 'apf:load', scenario: obj });
      }
      const toggles = this.getAttribute('toggles');
      if (toggles !== null && !this.getAttribute('planner')) {
        // Every toggle off (the traditional preset), then the ones named on; the frame refuses
        // a name it does not know.
        const on = toggles.split(',').map((s) => s.trim()).filter(Boolean);
        await this._post({ type: 'apf:set', planner: 'traditional' });
        if (on.length) await this._post({ type: 'apf:set', toggles: Object.fromEntries(on.map((t) => [t, true])) });
      }
    }

    _post(msg) {
      return new Promise((resolve, reject) => {
        if (!this._frame) { reject(new Error('the apf-playground element is not in the page')); return; }
        const id = this._next++;
        this._pending.set(id, { resolve, reject });
        this._frame.contentWindow.postMessage({ ...msg, id }, this._origin);
      });
    }

    // The public methods: each resolves to the answer `{type: "apf:result", id, result,
    // playback}` or rejects with the frame's message.
    async _request(msg) { await this._ready; return this._post(msg); }
    ready() { return this._ready; }
    load(scenario) { return this._request({ type: 'apf:load', scenario }); }
    set(changes) { return this._request({ type: 'apf:set', ...changes }); }
    play() { return this._request({ type: 'apf:play' }); }
    step() { return this._request({ type: 'apf:step' }); }
    result() { return this._request({ type: 'apf:result' }); }
  }

  window.customElements.define('apf-playground', ApfPlayground);
}());
