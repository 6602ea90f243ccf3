// Playback: owns the robot's place on the path (index, playing) and the animation clock.
// `onFrame()` (given to setupPlayback) repaints the map, the readout and the field's target
// whenever the robot moves.
import { $ } from '../dom.js';
import { fmt } from '../dom.js';
import { tl } from '../i18n.js';
import { resultOk, lastIndex, results } from './results.js';

export const robot = { index: 0, playing: false, last: 0, acc: 0 };
let onFrame = () => {};

export function resetRobot() {
  robot.index = 0; robot.playing = false; robot.last = 0; robot.acc = 0;
  $('play').textContent = tl('Play');
}

export function pause() {
  robot.playing = false;
  $('play').textContent = tl('Play');
}

// Move the robot to path index `i` (chart hover, lessons, the hook); false when nothing moved.
export function seek(i) {
  if (!resultOk()) return false;
  const idx = Math.max(0, Math.min(lastIndex(), i));
  if (idx === robot.index) return false;
  robot.index = idx;
  pause();
  onFrame();
  return true;
}

function tick(now) {
  if (!robot.playing) return;
  // (A frame's timestamp may precede the moment Play was pressed: never a negative step.)
  const dt = Math.max(0, Math.min(0.1, (now - robot.last) / 1000));
  robot.last = now;
  robot.acc = (robot.acc ?? 0) + dt * Number($('speed').value);
  const advance = Math.floor(robot.acc);
  robot.acc -= advance;
  // An edit during playback: wait for the new path, then play it from its start.
  if (!resultOk()) { requestAnimationFrame(tick); return; }
  const last = lastIndex();
  robot.index = Math.max(0, Math.min(last, robot.index + advance));
  if (advance > 0) onFrame();
  if (robot.index >= last) { pause(); return; }
  requestAnimationFrame(tick);
}

// Ours: the Moment slider follows the robot (path index; in a moving scene the
// time there too) and drags it to any moment.
export function syncScrub() {
  const last = Math.max(0, lastIndex());
  const s = $('scrub');
  s.max = String(last);
  const idx = Math.max(0, Math.min(robot.index, last));
  s.value = String(idx);
  const times = resultOk() ? results.result.times : null;
  // (A result being handed over may hold no times yet, or an empty path: then no time.)
  const t = times && idx < times.length && Number.isFinite(times[idx]) ? times[idx] : null;
  $('scrub-value').textContent = t === null ? `${idx}/${last}` : `t ${fmt(t, 2)} s (${idx}/${last})`;
  s.setAttribute('aria-valuetext', t === null ? `step ${idx} of ${last}` : `t = ${t.toFixed(2)} s, step ${idx} of ${last}`);
}

export function setupPlayback(frame) {
  onFrame = () => { frame(); syncScrub(); };
  $('scrub').addEventListener('input', () => { if (!seek(Number($('scrub').value))) syncScrub(); });
  $('play').addEventListener('click', () => {
    robot.playing = !robot.playing;
    $('play').textContent = (robot.playing ? tl('Pause') : tl('Play'));
    if (robot.playing && !resultOk()) { pause(); return; }
    if (robot.playing) {
      if (robot.index >= lastIndex()) robot.index = 0;
      robot.last = performance.now();
      requestAnimationFrame(tick);
    }
  });
  $('step').addEventListener('click', () => {
    pause();
    if (!resultOk()) return;
    robot.index = Math.min(lastIndex(), robot.index + 1);
    onFrame();
  });
  $('reset').addEventListener('click', () => {
    resetRobot();
    onFrame();
  });
  $('speed').addEventListener('input', () => { $('speed-value').textContent = $('speed').value; });
}
