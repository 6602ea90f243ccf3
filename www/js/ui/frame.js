// Ours: the playground inside another page. Owns the embed mode and the
// postMessage API (both public contracts, docs/playground.md "Embed it").
//
// - `?embed` shows the map, the outcome line and the controls named in `&controls=` (any of
//   CONTROLS, comma-separated), nothing else, sized to its frame; `&scenario=FILE`,
//   `&planner=NAME`, `&lesson=NAME&step=K` choose what it opens with. An embedded page never
//   writes the visitor's saved scene and never offers the first lesson.
// - The API: a host page posts `{type: "apf:load", id, scenario}`, `{type: "apf:set", id,
//   planner?, toggles?, params?}`, `{type: "apf:play", id}`, `{type: "apf:step", id}` or
//   `{type: "apf:result", id}`; each is answered with the same `id` by `{type: "apf:result", id,
//   result, playback}` (`result` in the hook's `getState().result` shape) once the plan is on
//   screen, or by `{type: "apf:error", id, message}`. Only origins in the frame's allow list
//   (`&origin=https://host.example`, repeatable) and the page's own are heard; the page says
//   `{type: "apf:ready"}` to them once it is ready.
import { $ } from '../dom.js';
import { tl } from '../i18n.js';

// The controls an embed can show, by name: the elements moved under its outcome line.
export const CONTROLS = {
  play: () => [document.querySelector('.playback')],
  presets: () => [$('presets')],
  toggles: () => ['t-field', 't-subgoal', 't-adaptive'].map((id) => $(id).closest('label')),
  tools: () => [document.querySelector('.toolbar')],
};

// The embed's options from the page's address, or null when the page is not embedded.
// `problems`: what could not be read (shown once the page is up).
export function embedOptions(search = location.search) {
  const q = new URLSearchParams(search);
  if (!q.has('embed')) return null;
  const problems = [];
  const controls = [];
  for (const name of (q.get('controls') ?? '').split(',').map((s) => s.trim()).filter(Boolean)) {
    if (CONTROLS[name]) controls.push(name);
    else problems.push(tl('unknown control "{name}" in controls= (use {list})', { name, list: Object.keys(CONTROLS).join(', ') }));
  }
  const step = q.get('step');
  if (step !== null && !/^\d+$/.test(step)) problems.push(tl('step= must be a step number from 1, got "{step}"', { step }));
  return {
    controls,
    scenario: q.get('scenario'),
    planner: q.get('planner'),
    lesson: q.get('lesson'),
    step: step !== null && /^\d+$/.test(step) ? Math.max(1, Number(step)) : null,
    problems,
  };
}

// The origins the API hears: each `origin=` of the address (as an origin: scheme, host, port)
// and the page's own.
export function allowedOrigins(search = location.search, own = location.origin) {
  const out = new Set([own]);
  for (const o of new URLSearchParams(search).getAll('origin')) {
    try {
      const u = new URL(o);
      if (u.origin !== 'null') out.add(u.origin);
    } catch { /* not an origin: ignored (and never matches) */ }
  }
  return out;
}

export const embed = typeof location === 'undefined' ? null : embedOptions();

// The embed layout: only the map, the outcome line and the chosen controls (moved under the
// outcome, their listeners with them).
export function applyEmbedLayout() {
  if (!embed) return;
  document.body.classList.add('embed');
  const box = $('embed-controls');
  for (const name of embed.controls) for (const el of CONTROLS[name]()) if (el) box.append(el);
  box.hidden = embed.controls.length === 0;
}

// The API's answer to one request: resolves to the reply message.
async function answer(m, app) {
  const hook = /** @type {any} */ (window).playground;
  const result = async () => {
    await hook.settled();
    const s = hook.getState();
    return { type: 'apf:result', id: m.id, result: s.result, playback: hook.playback() };
  };
  switch (m.type) {
    case 'apf:load': {
      let scene = m.scenario;
      if (typeof scene === 'string') {
        // A file of the page's scenarios, as `&scenario=` names one.
        await app.loadNamed(scene);
        return result();
      }
      if (!scene || typeof scene !== 'object') throw new Error('apf:load needs `scenario`: a scenario object, or the name of one of the page\'s scenario files');
      await hook.loadScenario(scene);
      return result();
    }
    case 'apf:set': {
      const known = ['planner', 'toggles', 'params'];
      if (!known.some((k) => m[k] !== undefined)) throw new Error('apf:set needs at least one of planner, toggles, params');
      if (m.planner !== undefined) await hook.setPlanner(m.planner);
      if (m.toggles !== undefined) {
        if (!m.toggles || typeof m.toggles !== 'object') throw new Error('apf:set: toggles must be an object of booleans, e.g. {"field": true}');
        const names = Object.keys(hook.getState().improvements);
        for (const [k, v] of Object.entries(m.toggles)) {
          if (!names.includes(k)) throw new Error(`apf:set: unknown toggle "${k}" (use ${names.join(', ')})`);
          if (typeof v !== 'boolean') throw new Error(`apf:set: toggle "${k}" must be true or false, got ${JSON.stringify(v)}`);
        }
        await hook.setImprovements(m.toggles);
      }
      if (m.params !== undefined) {
        if (!m.params || typeof m.params !== 'object') throw new Error('apf:set: params must be an object of numbers, e.g. {"k_rep": 100}');
        app.setParams(m.params);
      }
      return result();
    }
    case 'apf:play':
      await hook.settled();
      app.play();
      return result();
    case 'apf:step':
      await hook.settled();
      app.step();
      return result();
    case 'apf:result':
      return result();
    default:
      throw new Error(`unknown request type "${m.type}" (use apf:load, apf:set, apf:play, apf:step, apf:result)`);
  }
}

// Hear the host page: requests from allowed origins only, answered in order.
export function setupFrameApi(app) {
  const origins = allowedOrigins();
  let queue = Promise.resolve();
  window.addEventListener('message', (e) => {
    const m = e.data;
    if (!m || typeof m !== 'object' || typeof m.type !== 'string' || !m.type.startsWith('apf:')) return;
    if (m.type === 'apf:ready' || m.type === 'apf:error' || (m.type === 'apf:result' && 'result' in m)) return; // our own answers
    if (!origins.has(e.origin)) {
      console.warn(`apf: a request from ${e.origin} was ignored: it is not in this frame's allow list (add &origin=${e.origin} to the frame's address)`);
      return;
    }
    const reply = (msg) => { if (e.source) /** @type {Window} */ (e.source).postMessage(msg, e.origin); };
    queue = queue.then(() => answer(m, app)
      .then(reply, (err) => reply({ type: 'apf:error', id: m.id, message: String(err && err.message ? err.message : err) })));
  });
  if (window.parent !== window) for (const o of origins) window.parent.postMessage({ type: 'apf:ready' }, o);
}

// The HTML that embeds what is on screen (the *Copy embed code* button): the script and an
// element with the lesson step, or the scene inline with its planner (or its toggles), in the
// page's language.
export function embedSnippet({ script, scene, preset = null, improvements = {}, lesson = null, lang = 'en' }) {
  const attr = (v) => String(v).replace(/&/g, '&amp;').replace(/'/g, '&#39;').replace(/</g, '&lt;');
  const parts = [];
  if (lesson) {
    parts.push(`lesson='${attr(lesson.name)}'`, `step='${lesson.index + 1}'`);
  } else {
    parts.push(`scene='${attr(JSON.stringify(scene))}'`);
    if (preset) parts.push(`planner='${attr(preset)}'`);
    else parts.push(`toggles='${attr(Object.keys(improvements).filter((k) => improvements[k]).join(','))}'`);
  }
  parts.push("controls='play,presets'");
  // The page's language (ours): the embed speaks it too.
  if (lang && lang !== 'en') parts.push(`lang='${attr(lang)}'`);
  return `<script src="${attr(script)}"></script>\n<apf-playground ${parts.join(' ')}></apf-playground>`;
}
