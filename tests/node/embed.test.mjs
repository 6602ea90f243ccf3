// Ours: the embed's address and snippet, as pure functions (the browser
// suite drives the real thing: tests/browser/embed.test.mjs).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { embedOptions, allowedOrigins, embedSnippet } from '../../www/js/ui/frame.js';

test('the embed reads its address and says what it could not read', () => {
  assert.equal(embedOptions('?scenario=s3_u_trap.json'), null, 'not embedded without ?embed');
  const e = embedOptions('?embed&controls=play,presets,warp&scenario=s3_u_trap.json&planner=robust&lesson=u-trap&step=2');
  assert.deepEqual(e.controls, ['play', 'presets']);
  assert.equal(e.scenario, 's3_u_trap.json');
  assert.equal(e.planner, 'robust');
  assert.equal(e.lesson, 'u-trap');
  assert.equal(e.step, 2);
  assert.equal(e.problems.length, 1);
  assert.match(e.problems[0], /unknown control "warp"/);
  assert.match(embedOptions('?embed&step=two').problems[0], /step= must be a step number/);
  assert.deepEqual(embedOptions('?embed').controls, [], 'no controls unless asked');
});

test('the allow list: the page\'s own origin and each origin= as an origin', () => {
  const own = 'https://apf.example';
  assert.deepEqual([...allowedOrigins('?embed', own)], [own]);
  const list = allowedOrigins('?embed&origin=https://host.example/notes/page.html&origin=http://localhost:8000&origin=not a url', own);
  assert.deepEqual([...list].sort(), [own, 'http://localhost:8000', 'https://host.example'].sort(),
    'paths dropped to the origin; a value that is no origin never matches');
});

test('the snippet embeds the scene, its planner or toggles, or the lesson step, escaped', () => {
  const scene = { name: "Ada's <scene> & more", bounds: [0, 0, 1, 1], start: [0, 0], goal: [1, 1], obstacles: [] };
  const code = embedSnippet({ script: 'https://apf.example/embed.js', scene, preset: 'guided' });
  assert.match(code, /^<script src="https:\/\/apf\.example\/embed\.js"><\/script>\n<apf-playground /);
  assert.match(code, /planner='guided'/);
  assert.ok(!code.includes("Ada's") && code.includes('Ada&#39;s') && code.includes('&lt;scene>') && code.includes('&amp; more'), code);
  // Reading the attribute back as a browser does gives the scene.
  const attr = /scene='([^']*)'/.exec(code)[1].replace(/&#39;/g, "'").replace(/&lt;/g, '<').replace(/&amp;/g, '&');
  assert.deepEqual(JSON.parse(attr), scene);
  const mixed = embedSnippet({ script: 's', scene, improvements: { field: true, subgoal: false, tangent: true } });
  assert.match(mixed, /toggles='field,tangent'/);
  const lesson = embedSnippet({ script: 's', scene, lesson: { name: 'u-trap', index: 2 } });
  assert.match(lesson, /lesson='u-trap' step='3'/);
  assert.ok(!lesson.includes('scene='), 'a lesson step names its own scene');
  assert.ok(!lesson.includes('lang='), 'an English page adds no language');
  assert.match(embedSnippet({ script: 's', scene, lesson: { name: 'u-trap', index: 0 }, lang: 'zh-Hans' }), / lang='zh-Hans'>/, 'the page\'s language goes along');
});
