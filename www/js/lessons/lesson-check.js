// The lessons' checks, without the page (pure, tested in tests/node/page.test.mjs): whether
// a step's action is done, which expectations a run fails, how close a prediction was, the
// evidence line, and this session's tally of predictions.
import { anchorOf } from '../canvas/shapes.js';
import { tl, en, num } from '../i18n.js';

// Whether the page's state satisfies a step's action.
export function actionDone(d, st, presets) {
  if (!d) return true;
  if (d.kind === 'toggle') return st.improvements[d.toggle] === d.on;
  if (d.kind === 'preset') {
    const p = presets[d.preset];
    return !!p && Object.entries(p).every(([k, v]) => st.improvements[k] === v);
  }
  if (d.kind === 'param') return Math.abs(st.params[d.param] - d.value) <= 1e-9 * Math.max(1, Math.abs(d.value));
  // Playback has carried the robot past step `past_step` (or to the end of a shorter run).
  if (d.kind === 'play') {
    const last = st.result ? (st.result.path.length >> 1) - 1 : 0;
    return !!st.result && (st.playback ?? 0) >= Math.min(d.past_step, last);
  }
  if (d.kind === 'drag') {
    const p = d.target === 'obstacle' ? (st.scene.obstacles[d.index] && anchorOf(st.scene.obstacles[d.index])) : st.scene[d.target];
    return !!p && Math.hypot(p[0] - d.to[0], p[1] - d.to[1]) <= d.within;
  }
  return false;
}

// The numbers a step's "look for" points at, quoted in the lesson box (so the evidence is on
// screen with the task, wherever the metrics table and the charts are).
export function evidence(r) {
  if (!r) return tl('On screen now: the plan is still being computed.');
  const m = r.metrics;
  const words = { reached: en('reached the goal'), max_iterations: en('ran out of steps'), stalled: en('stalled'), collision: en('collided with an obstacle'), unreachable: en('found the goal unreachable') };
  const parts = [words[r.outcome] ? tl(words[r.outcome]) : r.outcome, tl('{n} steps', { n: m.steps }), `${num(m.length, 1)} m`];
  if (m.length_ratio !== null && m.length_ratio !== undefined) parts.push(tl('{ratio}x the shortest', { ratio: num(m.length_ratio, 2) }));
  if (m.min_clearance !== null && m.min_clearance !== undefined) parts.push(tl('min. safety {d} m', { d: num(m.min_clearance, 2) }));
  const traps = (r.events ?? []).filter((e) => e.kind === 'trap').length;
  if (traps) parts.push(traps === 1 ? tl('1 trap') : tl('{n} traps', { n: traps }));
  return tl('On screen now: {parts}.', { parts: parts.join(', ') });
}

// How close a prediction was, in words: `answer` is the option index (choice) or the clicked
// world point (point); `r` the revealed run.
export function predictionVerdict(p, answer, r) {
  if (p.kind === 'choice') {
    const right = answer === p.answer;
    const v = { chose: tl(p.options[answer]), truth: p.explain ? tl(p.explain) : tl('the run: {option}', { option: tl(p.options[p.answer]) }) };
    return { right, text: right ? tl('Right: you chose "{chose}"; {truth}.', v) : tl('Not quite: you chose "{chose}"; {truth}.', v) };
  }
  const n = r ? r.path.length >> 1 : 0;
  let target = null;
  if (r && p.answer === 'trap') {
    const t = (r.events ?? []).find((e) => e.kind === 'trap');
    if (t) target = t.point;
  } else if (r && n) {
    target = [r.path[2 * (n - 1)], r.path[2 * (n - 1) + 1]];
  }
  const trap = p.answer === 'trap';
  if (!target) {
    return { right: false, target: null, text: trap ? tl('The run has no such point (the robot never got stuck): watch where it goes.')
      : tl('The run has no such point (the robot never moved): watch where it goes.') };
  }
  const d = Math.hypot(answer[0] - target[0], answer[1] - target[1]);
  const right = d <= p.within;
  const sep = num(0.5, 1).includes(',') ? '; ' : ', ';
  const v = { d: num(d, 1), point: `(${num(target[0], 1)}${sep}${num(target[1], 1)})` };
  const text = trap
    ? (right ? tl('Your mark is {d} m from where the robot got stuck {point}: well predicted.', v) : tl('Your mark is {d} m from where the robot got stuck {point}: watch where it really goes.', v))
    : (right ? tl('Your mark is {d} m from where the robot ended {point}: well predicted.', v) : tl('Your mark is {d} m from where the robot ended {point}: watch where it really goes.', v));
  return { right, text, target };
}

// The predictions of this browser session (ours): the first prediction of each lesson step,
// right or not, kept in sessionStorage; `tally()` = {right, total}.
const TALLY_KEY = 'apf-predictions';
function readTally() {
  try { return JSON.parse(sessionStorage.getItem(TALLY_KEY) ?? '{}') ?? {}; } catch { return {}; }
}
export function recordPrediction(key, right) {
  const t = readTally();
  if (key in t) return;
  t[key] = !!right;
  try { sessionStorage.setItem(TALLY_KEY, JSON.stringify(t)); } catch { /* storage blocked */ }
}
export function tally() {
  const v = Object.values(readTally());
  return { right: v.filter(Boolean).length, total: v.length };
}
export function tallyText({ right, total }) {
  return total ? tl('Your predictions this session: {right} of {total} right.', { right, total }) : '';
}

// Which expectations the result fails, in words (empty: all hold).
export function expectationsFailed(e, r) {
  if (!e) return [];
  if (!r) return [tl('the plan is still being computed')];
  const m = r.metrics;
  const reached = r.outcome === 'reached';
  const out = [];
  if (e.reached === true && !reached) out.push(tl('the goal should be reached'));
  if (e.reached === false && reached) out.push(tl('the goal should not be reached'));
  if (e.strict === true && !m.strict_success) out.push(tl('the path should stay on the map and clear of every obstacle'));
  if (e.inside_bounds === true && !m.inside_bounds) out.push(tl('the path should stay on the map'));
  if (e.inside_bounds === false && m.inside_bounds) out.push(tl('the path should leave the map'));
  const ratio = m.length_ratio;
  const plainNum = (v) => (num(0.5, 1).includes(',') ? String(v).replace('.', ',') : String(v));
  if (e.ratio_below !== undefined && !(ratio !== null && ratio < e.ratio_below)) out.push(tl('the length should be below {ratio}x the shortest', { ratio: plainNum(e.ratio_below) }));
  if (e.ratio_above !== undefined && !(ratio !== null && ratio > e.ratio_above)) out.push(tl('the length should be above {ratio}x the shortest', { ratio: plainNum(e.ratio_above) }));
  if (e.steps_below !== undefined && !(m.steps < e.steps_below)) out.push(tl('fewer than {n} steps', { n: e.steps_below }));
  if (e.steps_above !== undefined && !(m.steps > e.steps_above)) out.push(tl('more than {n} steps', { n: e.steps_above }));
  return out;
}
