// The lesson engine, without the page (pure; tests/node/page.test.mjs): where a step's replay
// starts, what the lesson box says about a step given the page's state, the next lesson, and
// the `#lesson=` address. The panel that shows it is lessons.js; the checks it combines are
// lesson-check.js.
import { tl } from '../i18n.js';
import { actionDone, evidence, expectationsFailed } from './lesson-check.js';

// The step a replay of step `index` starts at: the latest step at or before it that loads a
// scenario (0 when none does). Entering a step replays every setup from there and every
// earlier step's action, so Back and a link to any step land where a learner would be.
export function replayStart(steps, index) {
  for (let j = index; j >= 0; j--) if (steps[j].setup && steps[j].setup.scenario) return j;
  return 0;
}

// The lesson after `name` in `order`, or null after the last.
export function nextLessonOf(order, name) {
  const i = order.indexOf(name);
  return i >= 0 && i + 1 < order.length ? order[i + 1] : null;
}

// A `#lesson=NAME&step=K&at=I` address as {name, step (0-based, unclamped), at | null}, or null.
export function parseLessonHash(hash) {
  const m = /^#lesson=([^&]+)(?:&step=(\d+))?(?:&at=(\d+))?/.exec(hash);
  if (!m) return null;
  return { name: decodeURIComponent(m[1]), step: Number(m[2] ?? 1) - 1, at: m[3] ? Number(m[3]) : null };
}

// What the lesson box shows for step `s` given the page's state `st` (its scene, toggles,
// params, playback and result): {done, paused, status, evidence, why, nextLabel (unless paused)}. `at` is
// {index, last, predicted, detour, hasNext}: the step's place, whether the learner has
// predicted, the sweep scene on the map instead of the step's (or null) and whether a next
// lesson exists; `presets` the planners' presets; `why()` the run's decisions quoted.
export function stepView(s, st, presets, at, why) {
  if (at.detour) {
    return {
      done: false, paused: true, why: '',
      status: tl('Paused: the map shows {scene}. Press "Back to the lesson\'s scene" to go on with step {k}.', { scene: at.detour, k: at.index + 1 }),
      evidence: evidence(st.result),
    };
  }
  const did = actionDone(s.do, st, presets);
  const failed = expectationsFailed(s.expect, st.result);
  const predicted = !s.predict || !!at.predicted;
  const done = predicted && did && failed.length === 0 && !!st.result;
  const success = s.success ? tl(s.success) : tl('Done.');
  let status;
  if (done) status = `✓ ${success} ${at.last ? tl('That was the last step of this lesson.') : tl('Press Next.')}`;
  else if (!predicted) status = tl('Waiting for you: make your prediction above; then the run is shown.');
  else if (!did) status = tl('Waiting for you: {task}', { task: s.task ? tl(s.task) : tl('follow the text.') });
  else status = tl('Not yet: {failed}.', { failed: failed.join('; ') });
  return {
    done, paused: false, status,
    evidence: predicted ? evidence(st.result) : tl('On screen now: the run is hidden until you predict.'),
    // Why, not only that: the planner's own decisions in this run, once it is shown.
    why: predicted && why ? why() : '',
    nextLabel: at.last ? (at.hasNext ? tl('Next lesson') : tl('Finish')) : tl('Next'),
  };
}
