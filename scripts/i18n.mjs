#!/usr/bin/env node
// Ours: the page's source strings, the English every locale file of
// www/locales/ translates, gathered from where they are written: the text and the attributes
// people read in www/index.html (as www/js/i18n.js translateDom walks them), every literal
// tl('...') and en('...') of www/js/, the lessons' words, the bundled scenarios' names and
// the planners' own labels (the wasm module's registry, from pkg-node when it is built).
//
//   node scripts/i18n.mjs            how many strings, and what each locale misses or has extra
//   node scripts/i18n.mjs --missing zh-Hans   the missing ones as JSON, to translate
//
// tests/node/i18n.test.mjs uses the same functions.
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const www = `${root}/www`;

export const normalize = (s) => String(s).replace(/\s+/g, ' ').trim();
export const wordy = (s) => /[A-Za-z]{2,}/.test(s);
const ATTRIBUTES = ['title', 'aria-label', 'placeholder', 'alt'];
const SKIP = new Set(['script', 'style', 'kbd', 'code', 'textarea']);
const VOID = new Set(['input', 'meta', 'link', 'br', 'img', 'col', 'source', 'hr', 'area', 'base', 'wbr']);
const ENTITIES = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0', minus: '\u2212' };
const decode = (s) => s.replace(/&(#x[0-9a-f]+|#\d+|\w+);/gi, (m, e) => {
  if (e[0] === '#') return String.fromCodePoint(e[1] === 'x' || e[1] === 'X' ? parseInt(e.slice(2), 16) : Number(e.slice(1)));
  return ENTITIES[e] ?? m;
});
const attrsOf = (tag) => {
  const out = {};
  for (const m of tag.matchAll(/([\w:-]+)(?:\s*=\s*"([^"]*)")?/g)) out[m[1].toLowerCase()] = m[2] === undefined ? '' : decode(m[2]);
  return out;
};

// The strings translateDom finds in an HTML document (our own index.html: well formed, every
// attribute in double quotes). The <title> counts too.
export function htmlStrings(html) {
  const out = new Set();
  const add = (s) => { const k = normalize(s); if (wordy(k)) out.add(k); };
  const title = /<title>([\s\S]*?)<\/title>/i.exec(html);
  if (title) add(decode(title[1]));
  const bodyAt = html.search(/<body[\s>]/i);
  const src = html.slice(bodyAt).replace(/<!--[\s\S]*?-->/g, '');
  const tagRe = /<(\/?)([a-zA-Z][\w-]*)([^>]*)>/g;
  const stack = []; // {name, skip}
  let last = 0;
  let m;
  while ((m = tagRe.exec(src))) {
    const skipping = stack.some((e) => e.skip);
    if (!skipping) add(decode(src.slice(last, m.index)));
    last = tagRe.lastIndex;
    const [, close, rawName, rest] = m;
    const name = rawName.toLowerCase();
    if (close) {
      const i = stack.map((e) => e.name).lastIndexOf(name);
      if (i >= 0) stack.length = i;
      continue;
    }
    if (name === 'body') continue;
    const attrs = attrsOf(rest);
    const skip = SKIP.has(name) || attrs.translate === 'no';
    if (!skipping && !skip) for (const a of ATTRIBUTES) if (attrs[a]) add(attrs[a]);
    if (!skipping && !skip && 'data-i18n-html' in attrs) {
      // The element's inner HTML is one string: find its matching close tag.
      let depth = 1;
      const inner = new RegExp(`<(/?)${name}\\b[^>]*>`, 'gi');
      inner.lastIndex = last;
      let n;
      while (depth && (n = inner.exec(src))) depth += n[1] ? -1 : 1;
      add(src.slice(last, n.index));
      tagRe.lastIndex = inner.lastIndex;
      last = inner.lastIndex;
      continue;
    }
    if (!VOID.has(name) && !rest.trim().endsWith('/')) stack.push({ name, skip });
  }
  return out;
}

// The literal first arguments of tl(...) and en(...) in a script.
export function scriptStrings(js) {
  const out = new Set();
  for (const m of js.matchAll(/\b(?:tl|en)\(\s*(['"])((?:\\.|(?!\1)[^\\])*)\1/g)) {
    out.add(m[2].replace(/\\(u[0-9a-fA-F]{4}|.)/g, (_, c) => (c.length === 5 ? String.fromCharCode(parseInt(c.slice(1), 16)) : c === 'n' ? '\n' : c)));
  }
  return out;
}

// A lesson's words (title, summary, and each step's text, task, look, success, question,
// options, explanation and claim).
export function lessonStrings(lesson) {
  const out = new Set();
  const add = (s) => { if (typeof s === 'string' && s.trim()) out.add(s); };
  add(lesson.title); add(lesson.summary);
  for (const s of lesson.steps || []) {
    add(s.text); add(s.task); add(s.look); add(s.success);
    if (s.predict) { add(s.predict.question); add(s.predict.explain); for (const o of s.predict.options || []) add(o); }
    if (s.sweep) add(s.sweep.claim);
  }
  return out;
}

// Every source string, by where it comes from.
export function sourceStrings() {
  const from = {};
  from.html = htmlStrings(readFileSync(`${www}/index.html`, 'utf8'));
  from.scripts = new Set();
  // Every module of the page, in its folders too (ui/, canvas/, state/, workers/, lessons/).
  for (const f of readdirSync(`${www}/js`, { recursive: true }).map(String).filter((n) => n.endsWith('.js'))) {
    for (const s of scriptStrings(readFileSync(`${www}/js/${f}`, 'utf8'))) from.scripts.add(s);
  }
  from.lessons = new Set();
  for (const name of JSON.parse(readFileSync(`${www}/lessons/index.json`, 'utf8'))) {
    for (const s of lessonStrings(JSON.parse(readFileSync(`${www}/lessons/${name}.json`, 'utf8')))) from.lessons.add(s);
  }
  from.scenarios = new Set();
  // The scenarios `make stage` lists for the page: scenarios/*.json and scenarios/worlds/*.json.
  const bundled = [...readdirSync(`${root}/scenarios`).filter((f) => f.endsWith('.json')),
    ...readdirSync(`${root}/scenarios/worlds`).filter((f) => f.endsWith('.json')).map((f) => `worlds/${f}`)];
  for (const f of bundled) {
    const s = JSON.parse(readFileSync(`${root}/scenarios/${f}`, 'utf8'));
    if (s.name) from.scenarios.add(s.name);
  }
  from.registry = new Set();
  const pkg = `${root}/pkg-node/apf.js`;
  if (existsSync(pkg)) {
    const apf = createRequire(import.meta.url)(pkg);
    for (const t of apf.toggleInfo()) { from.registry.add(t.label); from.registry.add(t.description); }
    for (const p of apf.planners()) from.registry.add(p.label);
    for (const p of apf.paramInfo()) { from.registry.add(p.label); from.registry.add(p.group); }
  } else {
    from.registry = null; // not built: the registry's strings cannot be listed
  }
  return from;
}

export const allStrings = (from) => new Set(Object.values(from).filter(Boolean).flatMap((s) => [...s]));
export const locales = () => readdirSync(`${www}/locales`).filter((f) => f.endsWith('.json')).map((f) => f.slice(0, -5));
export const readLocale = (code) => JSON.parse(readFileSync(`${www}/locales/${code}.json`, 'utf8'));

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const from = sourceStrings();
  const all = allStrings(from);
  const want = process.argv.indexOf('--missing');
  if (want >= 0) {
    const code = process.argv[want + 1];
    const have = existsSync(`${www}/locales/${code}.json`) ? readLocale(code).messages : {};
    const missing = {};
    for (const s of all) if (!(s in have)) missing[s] = '';
    process.stdout.write(`${JSON.stringify(missing, null, 2)}\n`);
  } else {
    for (const [k, v] of Object.entries(from)) console.log(`${k}: ${v ? v.size : 'pkg-node not built (make test builds it)'}`);
    console.log(`source strings: ${all.size}`);
    for (const code of locales().filter((c) => c !== 'en')) {
      const have = readLocale(code).messages;
      const missing = [...all].filter((s) => !(s in have));
      const extra = Object.keys(have).filter((s) => !all.has(s));
      console.log(`${code}: ${missing.length} missing, ${extra.length} unused`);
    }
  }
}
