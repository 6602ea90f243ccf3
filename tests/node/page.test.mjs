// The page's pure helpers (www/js/util.js, the lesson checks of www/js/lessons/lessons.js, the lesson
// engine of www/js/lessons/lesson-engine.js) and the
// lesson files themselves: every lesson is well formed and refers to things that exist.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { niceTicks, heatPosition, heatTicks, stepBins, targetsFor, humanize, nextStep, roundForHumans } from '../../www/js/util.js';
import { actionDone, expectationsFailed, evidence, predictionVerdict } from '../../www/js/lessons/lessons.js';
import { nextLessonOf, parseLessonHash, replayStart, stepView } from '../../www/js/lessons/lesson-engine.js';

const root = fileURLToPath(new URL('../..', import.meta.url));
const json = (p) => JSON.parse(readFileSync(`${root}/${p}`, 'utf8'));

test('niceTicks gives round, increasing ticks inside the range', () => {
  const t = niceTicks(0.13, 9.7, 4);
  assert.deepEqual(t, [2, 4, 6, 8], `got ${t}`);
  assert.deepEqual(niceTicks(5, 5), [5]);
  assert.deepEqual(niceTicks(NaN, 1), []);
  for (const [lo, hi] of [[0, 1], [-3, 17], [1e-4, 3e-4], [100, 99300]]) {
    const ts = niceTicks(lo, hi, 3);
    assert.ok(ts.length >= 2 && ts.length <= 7, `${lo}..${hi}: ${ts}`);
    assert.ok(ts.every((v, i) => v >= lo - 1e-9 && v <= hi + 1e-9 && (i === 0 || v > ts[i - 1])), `${lo}..${hi}: ${ts}`);
  }
});

test('niceTicks ends at once for ranges whose round steps float arithmetic cannot tell apart', () => {
  // A chart of a run whose potential sits near 1e17 used to loop here: 1e17 + 16 === 1e17, so
  // stepping from tick to tick never passed `hi`, and the page froze until the tick array
  // overflowed (RangeError: Invalid array length).
  assert.deepEqual(niceTicks(1e17, 1e17 + 32, 2), [1e17, 1e17 + 32], 'a step under the values\' resolution: the two ends');
  assert.deepEqual(niceTicks(-1e308, 1e308, 2), [-1e308, 1e308], 'a span that overflows: the two ends');
  for (const [lo, hi] of [[1e15, 1e15 + 3], [7.3e12, 7.3e12 + 0.5], [-5e20, 5e20], [1e-300, 3e-300], [123456789.123, 123456789.125]]) {
    const ts = niceTicks(lo, hi, 2);
    assert.ok(ts.length >= 2 && ts.length <= 12, `${lo}..${hi}: expected 2-12 ticks, got ${ts.length}`);
    assert.ok(ts.every((v, i) => Number.isFinite(v) && (i === 0 || v > ts[i - 1])), `${lo}..${hi}: increasing finite ticks, got ${ts}`);
  }
});

test('heat ticks sit where the Rust raster puts their colour, ends included', () => {
  // The raster's ramp: t = ln(1 + (u - min)) / ln(1 + (max - min)).
  const [min, max] = [2.17e-3, 9.93e4];
  assert.equal(heatPosition(min, min, max), 0);
  assert.equal(heatPosition(max, min, max), 1);
  assert.equal(heatPosition(2 * max, min, max), 1, 'saturates above the scale');
  const want = Math.log1p(10 - min) / Math.log1p(max - min);
  assert.ok(Math.abs(heatPosition(10, min, max) - want) < 1e-12);
  const ticks = heatTicks(min, max);
  assert.equal(ticks[0].u, min);
  assert.equal(ticks[ticks.length - 1].u, max);
  assert.ok(ticks.length >= 4, `ticks: ${JSON.stringify(ticks)}`);
  for (let i = 1; i < ticks.length; i++) assert.ok(ticks[i].t - ticks[i - 1].t >= 0.08 - 1e-12, 'ticks never crowd');
  assert.deepEqual(heatTicks(1, 1), []);
});

test('step bins follow the run\'s own steps and spread a skewed run over several colours', () => {
  // S5-like: most steps at the top of the range, a few short ones near obstacles.
  const steps = [...Array(153).fill(0.5), ...Array.from({ length: 33 }, (_, i) => 0.1 + i * 0.012)];
  const b = stepBins(Float64Array.from(steps), 5);
  assert.equal(b.edges[0], 0.1);
  assert.equal(b.edges[b.edges.length - 1], 0.5);
  assert.ok(b.edges.length >= 3, `more than one bin: ${b.edges}`);
  // Lower edges increase; the top edge may equal the last lower one (a bin of one step size).
  for (let i = 1; i < b.edges.length; i++) assert.ok(b.edges[i] > b.edges[i - 1] || i === b.edges.length - 1, `edges increase: ${b.edges}`);
  const counts = new Array(b.edges.length - 1).fill(0);
  for (const s of steps) counts[b.bin(s)] += 1;
  assert.ok(counts.every((c) => c > 0), `every bin is used: ${counts}`);
  assert.equal(b.bin(0.5), b.edges.length - 2, 'the longest step is in the top bin');
  assert.equal(b.bin(0.1), 0, 'the shortest step is in the bottom bin');
  const fixed = stepBins(Float64Array.from([0.1, 0.1, 0.1]));
  assert.equal(fixed.edges.length, 2, 'a fixed step is one bin');
  assert.equal(stepBins(new Float64Array(0)).edges.length, 0);
});

test('targetsFor follows escapes from their trap to their release', () => {
  const goal = [9, 9];
  const events = [
    { kind: 'trap', step: 2, escape: true, subgoal: [1, 5] },
    { kind: 'release', step: 4 },
    { kind: 'trap', step: 6, escape: false, subgoal: [7, 7] },
  ];
  const t = targetsFor(events, 8, goal);
  const at = (i) => [t[2 * i], t[2 * i + 1]];
  assert.deepEqual(at(0), goal);
  assert.deepEqual(at(2), [1, 5]);
  assert.deepEqual(at(3), [1, 5]);
  assert.deepEqual(at(4), goal, 'released');
  assert.deepEqual(at(7), goal, 'a trap without escape keeps the goal');
});

test('errors read like a person wrote them and say what to do next', () => {
  const raw = 'goal (16.99999954108905, 4.300000001) lies inside obstacles[3] (centre (17.2, 4.1), radius 0.6)';
  assert.equal(humanize(raw), 'the goal (17.0, 4.3) is inside obstacle 4 (centre (17.2, 4.1), radius 0.6)');
  assert.equal(humanize('step_min (0.9) must not exceed step_max (0.5)'), 'step_min (0.9) must not exceed step_max (0.5)', 'short numbers stay');
  assert.equal(roundForHumans(0.0004567), '0.000457');
  assert.equal(humanize('obstacles[0].radius must be >= 0, got -1'), "obstacle 1's radius must be >= 0, got -1");
  // Right for a goal inside an obstacle and for one dragged off the map alike.
  assert.match(nextStep('Goal'), /Move the goal to a free spot inside the map, clear of every obstacle/);
  assert.match(nextStep('Obstacle 2'), /smaller/);
  assert.match(nextStep('Parameter k_rep'), /within these limits/);
  assert.doesNotMatch(nextStep('Parameter k_rep'), /next to the slider/, 'no range is shown next to the slider');
});

const TOGGLES = ['field', 'subgoal', 'adaptive', 'bounded', 'sliding', 'walls', 'damping', 'inflate', 'sensing', 'tangent', 'follow', 'waypoints'];
const PRESETS = ['traditional', 'improved', 'robust', 'guided'];
const PARAMS = Object.keys(json('scenarios/s1_open.json').params ?? {});

test('every lesson file is listed, well formed and refers to scenes, toggles and presets that exist', () => {
  const order = json('www/lessons/index.json');
  const files = readdirSync(`${root}/www/lessons`).filter((f) => f.endsWith('.json') && f !== 'index.json').map((f) => f.replace('.json', ''));
  assert.deepEqual([...files].sort(), [...order].sort(), 'index.json lists exactly the lesson files');
  const scenarios = readdirSync(`${root}/scenarios`);
  for (const name of order) {
    const l = json(`www/lessons/${name}.json`);
    assert.equal(l.name, name, `${name}: its name matches its file`);
    assert.ok(l.title && l.steps.length >= 2, `${name}: a title and at least two steps`);
    assert.ok(l.steps[0].setup && l.steps[0].setup.scenario, `${name}: the first step loads a scene`);
    l.steps.forEach((s, i) => {
      const where = `${name} step ${i + 1}`;
      assert.ok(s.text, `${where}: has text`);
      if (s.setup) {
        if (s.setup.scenario) assert.ok(scenarios.includes(s.setup.scenario) || existsSync(`${root}/scenarios/${s.setup.scenario}`), `${where}: scenario ${s.setup.scenario} exists`);
        if (s.setup.planner) assert.ok(PRESETS.includes(s.setup.planner), `${where}: preset ${s.setup.planner}`);
        for (const k of Object.keys(s.setup.improvements ?? {})) assert.ok(TOGGLES.includes(k), `${where}: toggle ${k}`);
        for (const k of Object.keys(s.setup.params ?? {})) assert.ok(PARAMS.length === 0 || PARAMS.includes(k), `${where}: parameter ${k}`);
      }
      if (s.predict) {
        const p = s.predict;
        assert.ok(p.question, `${where}: a prediction asks a question`);
        assert.ok(['choice', 'point'].includes(p.kind), `${where}: prediction kind ${p.kind}`);
        if (p.kind === 'choice') assert.ok(Array.isArray(p.options) && p.options.length >= 2 && Number.isInteger(p.answer) && p.answer >= 0 && p.answer < p.options.length, `${where}: choice prediction`);
        if (p.kind === 'point') assert.ok(['trap', 'end'].includes(p.answer) && p.within > 0, `${where}: point prediction`);
      }
      if (s.sweep) {
        const w = s.sweep;
        assert.ok(w.claim && ['random', 'density'].includes(w.kind), `${where}: a sweep link names its claim and kind`);
        assert.ok(Number.isInteger(w.fields) && w.fields >= 1 && w.fields <= 10000 && Number.isInteger(w.seed) && w.seed >= 0, `${where}: sweep fields and seed`);
        if (w.kind === 'density') assert.ok(Array.isArray(w.densities) && w.densities.every((d) => d > 0 && d <= 1), `${where}: sweep densities`);
      }
      if (s.do) {
        assert.ok(s.task, `${where}: an action comes with a task in words`);
        const d = s.do;
        assert.ok(['toggle', 'preset', 'drag', 'param', 'play'].includes(d.kind), `${where}: action kind ${d.kind}`);
        if (d.kind === 'play') assert.ok(Number.isInteger(d.past_step) && d.past_step > 0, `${where}: play action`);
        if (d.kind === 'toggle') assert.ok(TOGGLES.includes(d.toggle) && typeof d.on === 'boolean', `${where}: toggle action`);
        if (d.kind === 'preset') assert.ok(PRESETS.includes(d.preset), `${where}: preset action`);
        if (d.kind === 'drag') assert.ok(['start', 'goal', 'obstacle'].includes(d.target) && d.to.length === 2 && d.within > 0, `${where}: drag action`);
      }
    });
  }
});

test('lesson checks read the page state as a learner would expect', () => {
  const st = { improvements: { field: true, subgoal: false }, params: { n: 2 }, scene: { start: [1, 1], goal: [11.3, 10.8], obstacles: [{ center: [5, 5], radius: 1 }] } };
  assert.ok(actionDone({ kind: 'toggle', toggle: 'field', on: true }, st, {}));
  assert.ok(!actionDone({ kind: 'toggle', toggle: 'subgoal', on: true }, st, {}));
  assert.ok(actionDone({ kind: 'drag', target: 'goal', to: [11, 11], within: 0.8 }, st, {}));
  assert.ok(!actionDone({ kind: 'drag', target: 'obstacle', index: 0, to: [11, 11], within: 0.8 }, st, {}));
  assert.ok(actionDone({ kind: 'preset', preset: 'x' }, st, { x: { field: true, subgoal: false } }));
  assert.ok(actionDone({ kind: 'param', param: 'n', value: 2 }, st, {}));
  const r = { outcome: 'reached', metrics: { strict_success: true, inside_bounds: true, length_ratio: 1.4, steps: 80 } };
  assert.deepEqual(expectationsFailed({ reached: true, ratio_above: 1.2, steps_below: 100 }, r), []);
  assert.deepEqual(expectationsFailed({ reached: false }, r), ['the goal should not be reached']);
  assert.deepEqual(expectationsFailed({ ratio_below: 1.1 }, r), ['the length should be below 1.1x the shortest']);
  assert.deepEqual(expectationsFailed({ reached: true }, null), ['the plan is still being computed']);
});

test('a lesson quotes the numbers its "look for" points at, and checks playback', () => {
  const r = { outcome: 'reached', events: [{ kind: 'trap' }, { kind: 'release' }], path: new Float64Array(2 * 101),
    metrics: { steps: 100, length: 25.04, length_ratio: 1.0, min_clearance: 0.251 } };
  assert.equal(evidence(r), 'On screen now: reached the goal, 100 steps, 25.0 m, 1.00x the shortest, min. safety 0.25 m, 1 trap.');
  assert.match(evidence(null), /still being computed/);
  const st = { result: r, playback: 40 };
  assert.ok(!actionDone({ kind: 'play', past_step: 70 }, st, {}), 'not yet past step 70');
  assert.ok(actionDone({ kind: 'play', past_step: 70 }, { ...st, playback: 70 }, {}), 'past step 70');
  assert.ok(actionDone({ kind: 'play', past_step: 500 }, { ...st, playback: 100 }, {}), 'the end of a shorter run counts');
});

test('each of the paper\'s lessons asks for a prediction, and a prediction is judged against the run', () => {
  for (const name of ['gnron', 'u-trap', 'symmetric', 'narrow', 'factor', 'adaptive']) {
    const l = json(`www/lessons/${name}.json`);
    assert.ok(l.steps.some((s) => s.predict), `${name}: a predict-then-reveal step`);
  }
  const choice = { kind: 'choice', question: 'q', options: ['a', 'b'], answer: 1, explain: 'it does b' };
  assert.deepEqual(predictionVerdict(choice, 1, null), { right: true, text: 'Right: you chose "b"; it does b.' });
  assert.equal(predictionVerdict(choice, 0, null).right, false);
  const run = { path: [0, 0, 1, 0, 2, 0], events: [{ kind: 'trap', step: 1, point: [1, 0] }] };
  const trap = { kind: 'point', question: 'q', answer: 'trap', within: 0.5 };
  const near = predictionVerdict(trap, [1.3, 0], run);
  assert.equal(near.right, true);
  assert.match(near.text, /^Your mark is 0\.3 m from where the robot got stuck \(1\.0, 0\.0\): well predicted\.$/);
  assert.equal(predictionVerdict(trap, [3, 0], run).right, false);
  assert.match(predictionVerdict({ ...trap, answer: 'end' }, [2, 0.2], run).text, /0\.2 m from where the robot ended \(2\.0, 0\.0\)/);
  assert.equal(predictionVerdict(trap, [0, 0], { path: [0, 0], events: [] }).right, false);
});

test('the lesson engine replays from the right step and says what a learner must do next', () => {
  const steps = [{ setup: { scenario: 'a.json' } }, { do: { kind: 'toggle', toggle: 'field', on: true } }, { setup: { scenario: 'b.json' } }, {}];
  assert.deepEqual([0, 1, 2, 3].map((k) => replayStart(steps, k)), [0, 0, 2, 2], 'each step replays from the latest scenario at or before it');
  assert.equal(replayStart([{}, {}], 1), 0, 'no scenario: from the first step');
  assert.equal(nextLessonOf(['a', 'b'], 'a'), 'b');
  assert.equal(nextLessonOf(['a', 'b'], 'b'), null, 'no lesson after the last');
  assert.deepEqual(parseLessonHash('#lesson=u-trap&step=3&at=40'), { name: 'u-trap', step: 2, at: 40 });
  assert.deepEqual(parseLessonHash('#lesson=a%20b'), { name: 'a b', step: 0, at: null });
  assert.equal(parseLessonHash('#state=x'), null, 'not a lesson address');
  const r = { outcome: 'reached', events: [], path: [0, 0, 1, 1], metrics: { steps: 1, length: 1.4, strict_success: true } };
  const st = { improvements: { field: false }, params: {}, scene: {}, result: r };
  const s = { task: 'switch the field on', do: { kind: 'toggle', toggle: 'field', on: true }, expect: { reached: true } };
  const at = { index: 0, last: false, predicted: null, detour: null, hasNext: true };
  const waiting = stepView(s, st, {}, at, null);
  assert.equal(waiting.done, false, 'the action is not done yet');
  assert.equal(waiting.status, 'Waiting for you: switch the field on');
  const done = stepView(s, { ...st, improvements: { field: true } }, {}, { ...at, last: true }, () => 'it escaped');
  assert.deepEqual([done.done, done.nextLabel, done.why], [true, 'Next lesson', 'it escaped'], 'done on the last step, with a lesson after it');
  assert.match(done.status, /^✓ Done\. That was the last step/);
  const hidden = stepView({ ...s, predict: { kind: 'choice', question: 'q', options: ['a'], answer: 0 } }, { ...st, improvements: { field: true } }, {}, at, () => 'x');
  assert.deepEqual([hidden.done, hidden.why], [false, ''], 'nothing of the run is told before the prediction');
  assert.match(hidden.evidence, /hidden until you predict/);
  const paused = stepView(s, st, {}, { ...at, detour: 'S3' }, null);
  assert.equal(paused.paused, true);
  assert.match(paused.status, /^Paused: the map shows S3\..*step 1\./);
});

test('the page\'s event bus calls every subscriber in order with the detail, until it unsubscribes', async () => {
  const { on, emit } = await import('../../www/js/state/events.js');
  const seen = [];
  const off = on('plan-shown', (d) => seen.push(['a', d.version]));
  on('plan-shown', (d) => seen.push(['b', d.version]));
  on('robot-moved', () => seen.push(['robot']));
  emit('plan-shown', { version: 3 });
  off();
  emit('plan-shown', { version: 4 });
  assert.deepEqual(seen, [['a', 3], ['b', 3], ['b', 4]], 'both subscribers in order, then only the one still subscribed; no other event');
});
