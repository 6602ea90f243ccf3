// Ours: the page in English, Simplified Chinese or Spanish. English is the
// source: every visible string is written in English where it is used (the page, the scripts,
// the lessons, the planners' own labels) and that English text is its key; one file per other
// locale, `www/locales/<code>.json`, maps each source string to its translation
// (`{placeholders}` carried over). The language comes from `?lang=`, else the one picked in
// the switcher (kept in local storage), else the browser's; English when none matches.
// Numbers in prose follow the locale (`num`), never numbers in data (CSV, JSON).
// tests/node/i18n.test.mjs checks every locale against the source strings (missing, unused,
// placeholders, English left over); tests/browser/i18n.test.mjs checks the page itself.

export const LOCALES = [
  { code: 'en', name: 'English' },
  { code: 'zh-Hans', name: '简体中文' },
  { code: 'es', name: 'Español' },
];
export const LANG_KEY = 'apf-playground-lang';

// The locale a language tag asks for ("zh-CN", "zh-Hans-TW", "es-419", "EN_us"), or null.
export function matchLocale(tag) {
  if (typeof tag !== 'string') return null;
  const t = tag.trim().replace(/_/g, '-').toLowerCase();
  if (!t) return null;
  const exact = LOCALES.find((l) => l.code.toLowerCase() === t);
  if (exact) return exact.code;
  const base = t.split('-')[0];
  // Chinese written in traditional characters (zh-Hant, zh-TW, zh-HK) is not ours to guess:
  // Simplified Chinese is offered for every other Chinese tag.
  if (base === 'zh') return /-(hant|tw|hk|mo)\b/.test(t) ? null : 'zh-Hans';
  return LOCALES.find((l) => l.code === base)?.code ?? null;
}

// The locale to show and, when `?lang=` names none of ours, the tag it named and the list.
export function pickLocale({ query = null, stored = null, languages = [] } = {}) {
  if (query !== null && query !== undefined && query !== '') {
    const hit = matchLocale(query);
    if (hit) return { code: hit, problem: null };
    const fallback = pickLocale({ stored, languages }).code;
    return { code: fallback, problem: { lang: query, list: LOCALES.map((l) => l.code).join(', ') } };
  }
  const saved = matchLocale(stored);
  if (saved) return { code: saved, problem: null };
  for (const l of languages || []) {
    const hit = matchLocale(l);
    if (hit) return { code: hit, problem: null };
  }
  return { code: 'en', problem: null };
}

let current = 'en';
let messages = {};
const missing = new Set();

export const locale = () => current;
// The source strings asked for in this locale that have no translation (the browser test's
// evidence that nothing on screen was left in English).
export const missingStrings = () => [...missing];

// Install a locale's messages (tests and the page's start).
export function useLocale(code, table = {}) {
  current = code;
  messages = table || {};
  missing.clear();
  numberFormats.clear();
}

// Marks an English source string that is translated later, through `tl(variable)` (a table of
// outcomes, say): it returns the string itself; the catalogue of source strings reads it.
export const en = (s) => s;

// The translation of the English `text`, with `{name}` replaced by `vars.name` (numbers are
// formatted by the caller, with `num`, so a count stays a count).
export function tl(text, vars = null) {
  let out = text;
  if (current !== 'en') {
    const hit = messages[text];
    if (typeof hit === 'string' && hit) out = hit;
    else missing.add(text);
  }
  if (vars) out = out.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? String(vars[k]) : m));
  return out;
}

// A name that may be ours (a bundled scenario's) or the user's (an imported scene's): ours is
// translated, any other is shown as it is (and is not counted as missing).
export const tlName = (text) => (current !== 'en' && typeof messages[text] === 'string' && messages[text] ? messages[text] : text);

// A number for a person in this locale's format ("1.50" in English and Chinese, "1,50" in
// Spanish), with `d` decimals; no grouping, so a count never reads as a decimal.
const numberFormats = new Map();
export function num(v, d = 2) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  if (current === 'en') return v.toFixed(d);
  let f = numberFormats.get(d);
  if (!f) {
    f = new Intl.NumberFormat(current, { minimumFractionDigits: d, maximumFractionDigits: d, useGrouping: false });
    numberFormats.set(d, f);
  }
  return f.format(v);
}
// A number as it is, without rounding ("0.27"; "0,27" in Spanish).
export const plain = (v) => (current === 'en' || !Number.isFinite(v) ? String(v)
  : new Intl.NumberFormat(current, { maximumFractionDigits: 6, useGrouping: false }).format(v));
// The separator between a point's coordinates: a comma, or a semicolon where the comma is the
// decimal mark.
export const coordSeparator = () => (num(0.5, 1).includes(',') ? '; ' : ', ');

// ---- the page's own text (index.html) ---------------------------------------------------------

const ATTRIBUTES = ['title', 'aria-label', 'placeholder', 'alt'];
const SKIP = new Set(['SCRIPT', 'STYLE', 'KBD', 'CODE', 'TEXTAREA']);
export const normalize = (s) => String(s).replace(/\s+/g, ' ').trim();
// Text worth translating: it has a word in it (not a bare "+", "0/0" or "—").
export const wordy = (s) => /[A-Za-z]{2,}/.test(s);

// Translate the static text under `root` in place: text nodes, the attributes people read, and
// an element marked `data-i18n-html` as one piece (its inline markup, <kbd> or <code>, kept).
// An element marked `translate="no"` is left alone.
export function translateDom(root) {
  if (current === 'en' || !root) return;
  const visit = (el) => {
    if (SKIP.has(el.tagName) || el.getAttribute?.('translate') === 'no') return;
    for (const a of ATTRIBUTES) {
      const v = el.getAttribute?.(a);
      if (v && wordy(v)) el.setAttribute(a, tl(normalize(v)));
    }
    if (el.hasAttribute?.('data-i18n-html')) {
      const key = normalize(el.innerHTML);
      if (wordy(key)) el.innerHTML = tl(key);
      return;
    }
    for (const node of [...el.childNodes]) {
      if (node.nodeType === 3) {
        const key = normalize(node.data);
        if (!wordy(key)) continue;
        const lead = /^\s/.test(node.data) ? ' ' : '';
        const trail = /\s$/.test(node.data) ? ' ' : '';
        node.data = `${lead}${tl(key)}${trail}`;
      } else if (node.nodeType === 1) {
        visit(node);
      }
    }
  };
  visit(root);
}

// Load the locale the address, the saved choice or the browser asks for, translate the page
// and build the switcher. `embedded`: an embedded page reads `?lang=` and the browser only
// (it never reads or writes the visitor's saved choice) and shows no switcher.
export async function setupI18n({ embedded = false } = {}) {
  const params = new URLSearchParams(location.search);
  let stored = null;
  if (!embedded) { try { stored = localStorage.getItem(LANG_KEY); } catch { /* storage blocked */ } }
  const { code, problem } = pickLocale({ query: params.get('lang'), stored, languages: [...(navigator.languages || [navigator.language])] });
  let table = {};
  let loadProblem = null;
  if (code !== 'en') {
    try {
      const res = await fetch(new URL(`../locales/${code}.json`, import.meta.url));
      if (!res.ok) throw new Error(`HTTP ${res.status}`);
      table = (await res.json()).messages || {};
    } catch (e) {
      loadProblem = `The ${code} translation could not be loaded (${e instanceof Error ? e.message : e}); the page is in English.`;
    }
  }
  useLocale(loadProblem ? 'en' : code, table);
  document.documentElement.lang = current;
  document.title = tl(normalize(document.title));
  translateDom(document.body);
  buildSwitcher(embedded);
  const name = LOCALES.find((l) => l.code === current).name;
  return { code: current, problem: problem ? tl('There is no language "{lang}" (lang= takes {list}); the page is shown in {name}.', { ...problem, name }) : loadProblem };
}

function buildSwitcher(embedded) {
  const sel = /** @type {HTMLSelectElement | null} */ (document.getElementById('lang'));
  if (!sel) return;
  if (embedded) { sel.closest('.lang')?.setAttribute('hidden', ''); return; }
  sel.replaceChildren(...LOCALES.map((l) => {
    const o = new Option(l.name, l.code, false, l.code === current);
    o.lang = l.code;
    return o;
  }));
  sel.addEventListener('change', () => {
    try { localStorage.setItem(LANG_KEY, sel.value); } catch { /* storage blocked: the address still says it */ }
    // Every string is drawn once in its language: the page reopens in the new one, with the
    // scene and settings from local storage (saved on the way out) and an open lesson's step
    // from its link.
    const url = new URL(location.href);
    url.searchParams.set('lang', sel.value);
    const lesson = /** @type {any} */ (window).playground?.lesson?.();
    if (lesson) url.hash = `#lesson=${encodeURIComponent(lesson.name)}&step=${lesson.index + 1}`;
    location.assign(url.href);
  });
}
