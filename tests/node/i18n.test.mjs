// Ours: every locale file translates exactly the page's source strings
// (none missing, none unused), keeps each string's {placeholders} and inline markup, and
// leaves no English in its translations but names, units and numbers; the language is picked
// from ?lang=, the saved choice and the browser's list; numbers in prose follow the locale.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sourceStrings, allStrings, locales, readLocale } from '../../scripts/i18n.mjs';
import { matchLocale, pickLocale, useLocale, tl, num, plain, coordSeparator, tlName } from '../../www/js/i18n.js';

const from = sourceStrings();
const all = allStrings(from);
const others = locales().filter((c) => c !== 'en');
const placeholders = (s) => (s.match(/\{\w+\}/g) ?? []).sort();
const tags = (s) => (s.match(/<\/?\w+/g) ?? []).sort();
// Words a translation may keep in Latin letters: names, keys, formats and abbreviations.
const NAMES = new Set(['APF', 'RRT', 'BARN', 'GNRON', 'LiDAR', 'Jackal', 'TangentBug', 'Bug', 'WebAssembly', 'Rust', 'wasm',
  'JSON', 'CSV', 'PNG', 'WebM', 'HTML', 'HTTP', 'ROS', 'Moving', 'Ctrl', 'Shift', 'Enter', 'Esc', 'Escape', 'Backspace', 'Delete',
  'Tab', 'Cmd', 'MediaRecorder', 'Wilson', 'README', 'min', 'max', 'rad', 'log', 'DIR', 'yaml', 'pgm', 'png', 'map']);
// Function words of English that no Spanish sentence has.
const STOPWORDS = /\b(the|and|with|of|to|is|are|for|from|this|that|its|when|what|where|which|into|has|have|than)\b/i;

test('the source strings come from the page, the scripts, the lessons, the scenarios and the planners', () => {
  assert.ok(from.registry, 'pkg-node is built (make test builds it first): the planners\' labels are source strings');
  for (const [k, v] of Object.entries(from)) assert.ok(v.size > 10, `${k} gives source strings (${v.size})`);
  assert.ok(from.html.has('Play') && from.scripts.has('Pause'), 'the play button in both its states');
  assert.ok(from.registry.has('Improved repulsive field (Eq. 5-8)'), 'a toggle label from the wasm registry');
  assert.ok(from.lessons.has('1. The goal next to obstacles (GNRON)'), 'a lesson title');
});

for (const code of others) {
  test(`${code}: no source string is missing and no key is unused`, () => {
    const file = readLocale(code);
    assert.equal(file.locale, code, 'the file names its locale');
    const have = file.messages;
    const missing = [...all].filter((s) => typeof have[s] !== 'string' || !have[s].trim());
    const unused = Object.keys(have).filter((s) => !all.has(s));
    assert.deepEqual(missing, [], `${code} translates every source string (node scripts/i18n.mjs --missing ${code} lists them)`);
    assert.deepEqual(unused, [], `${code} has no key that is no longer a source string`);
  });

  test(`${code}: every translation keeps its placeholders and its markup`, () => {
    const bad = [];
    for (const [k, v] of Object.entries(readLocale(code).messages)) {
      if (placeholders(k).join() !== placeholders(v).join()) bad.push(`${k} -> ${v} (placeholders)`);
      if (tags(k).join() !== tags(v).join()) bad.push(`${k} -> ${v} (markup)`);
    }
    assert.deepEqual(bad, [], 'the same {placeholders} and the same tags');
  });

  test(`${code}: no English is left in a translation (names, units and numbers aside)`, () => {
    const left = [];
    for (const [k, v] of Object.entries(readLocale(code).messages)) {
      // Placeholders, quotations (a title, a command), markup and paths are not prose.
      const bare = v.replace(/\{\w+\}/g, ' ').replace(/“[^”]*”|«[^»]*»|"[^"]*"|`[^`]*`|<code>.*?<\/code>|<kbd>.*?<\/kbd>|<[^>]*>/g, ' ')
        .replace(/\S*[/_]\S*/g, ' ');
      if (code === 'es') {
        const m = STOPWORDS.exec(bare);
        if (m) left.push(`${k} -> ${v} ("${m[1]}")`);
      } else {
        const word = (bare.match(/[A-Za-z0-9_./\-+^=]+/g) ?? []).find((t) => /^[A-Za-z]{3,}$/.test(t) && !NAMES.has(t));
        if (word) left.push(`${k} -> ${v} ("${word}")`);
      }
      if (v === k && /[a-z]{3,} [a-z]{3,}/.test(k)) left.push(`${k} (not translated)`);
    }
    assert.deepEqual(left, [], `${code}: English left over`);
  });
}

test('the language: ?lang= first, then the saved choice, then the browser, else English', () => {
  assert.equal(matchLocale('zh-CN'), 'zh-Hans');
  assert.equal(matchLocale('zh_Hans_SG'), 'zh-Hans');
  assert.equal(matchLocale('zh-TW'), null, 'traditional characters are not guessed');
  assert.equal(matchLocale('es-419'), 'es');
  assert.equal(matchLocale('EN-gb'), 'en');
  assert.equal(matchLocale('fr'), null);
  assert.deepEqual(pickLocale({ query: 'es', stored: 'zh-Hans', languages: ['en'] }), { code: 'es', problem: null });
  assert.equal(pickLocale({ stored: 'zh-Hans', languages: ['es'] }).code, 'zh-Hans');
  assert.equal(pickLocale({ languages: ['fr-FR', 'es-MX', 'en'] }).code, 'es', 'the first language the page has');
  assert.equal(pickLocale({ languages: ['fr', 'de'] }).code, 'en');
  const wrong = pickLocale({ query: 'klingon', languages: ['es'] });
  assert.equal(wrong.code, 'es', 'an unknown lang= falls back to the browser');
  assert.equal(wrong.problem.lang, 'klingon');
});

test('numbers in prose follow the locale; a string without translation is reported', () => {
  useLocale('es', { 'Play': 'Reproducir', '{n} steps': '{n} pasos' });
  assert.equal(num(1.5, 2), '1,50');
  assert.equal(num(12345.678, 1), '12345,7', 'no grouping: a count never reads as a decimal');
  assert.equal(plain(0.27), '0,27');
  assert.equal(coordSeparator(), '; ', 'a decimal comma separates coordinates with a semicolon');
  assert.equal(tl('Play'), 'Reproducir');
  assert.equal(tl('{n} steps', { n: 3 }), '3 pasos');
  assert.equal(tl('Nope'), 'Nope');
  assert.equal(tlName('S1 my scene'), 'S1 my scene', 'a user\'s scene name stays as it is');
  useLocale('zh-Hans', {});
  assert.equal(num(1.5, 2), '1.50');
  assert.equal(coordSeparator(), ', ');
  useLocale('en', {});
  assert.equal(num(2, 1), '2.0');
  assert.equal(num(NaN), '—');
});
