// The page as a lesson drives it (ours: the host lessons.js is given): load a scene, set a
// preset, toggles and parameters, move the start, goal or an obstacle, read the state, hide
// the run while the learner predicts, take a map click as the prediction, and quote the run's
// decisions.
import { $, showError } from '../dom.js';
import { model, ui, registry } from '../state/model.js';
import { results, resultOk } from '../state/results.js';
import { robot, resetRobot, seek } from '../state/playback.js';
import { setImprovements } from '../ui/controls.js';
import { updateOutcome, updateReadout, quoteDecisions } from '../ui/panels.js';
import { runSweepWith } from '../ui/robustness.js';
import { exportCanvas } from '../canvas/render.js';

// What the lessons may do to the page (lessons.js's host), through the app's own actions:
// `loadNamed`, `changed`, `render`, `settled` and `scheduleCharts` (app.js).
export function lessonHost({ loadNamed, changed, render, settled, scheduleCharts }) {
  return {
    loadNamed: (key) => loadNamed(key),
    setPreset: (name) => { setImprovements(registry.presets[name]); changed(); },
    setToggles: (t) => { setImprovements({ ...model.improvements, ...t }); changed(); },
    // All together, validated once (a LiDAR and its range in either order).
    setParams: (ps) => { model.world.setParams({ ...model.world.params(), ...ps }); changed(); },
    moveTo: (target, index, [x, y]) => {
      if (target === 'start') model.world.setStart(x, y);
      else if (target === 'goal') model.world.setGoal(x, y);
      else model.world.moveObstacle(index, x, y);
      changed();
    },
    state: () => ({ scene: model.scene, improvements: model.improvements, params: model.params, result: resultOk() ? results.result : null, playback: robot.index }),
    settled,
    presets: () => registry.presets,
    setMark: (mark) => { model.mark = mark; render(); },
    setPrediction: (prediction) => { model.prediction = prediction; render(); },
    seek: (i) => seek(i),
    // Predict, then reveal (ours): the run hidden while the learner predicts, a
    // click on the map taken as the prediction, and the revealed run played from its start.
    hidePlan: (on) => {
      if (ui.hidePlan === on) return;
      ui.hidePlan = on;
      document.body.dataset.hidePlan = String(on);
      render(); updateOutcome();
      if (!on) { if (resultOk()) updateReadout(); scheduleCharts(); }
    },
    wantPoint: (fn) => { ui.predictPoint = fn; },
    runSweep: (sw) => runSweepWith(sw),
    snapshot: () => exportCanvas().toDataURL('image/png'),
    // Ours: the run's decisions quoted, for the lesson box and the handout.
    why: () => (resultOk() && !ui.hidePlan ? quoteDecisions(results.result) : ''),
    play: () => { resetRobot(); $('play').click(); },
    showError,
  };
}
