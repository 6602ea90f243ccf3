// Ours: record the playback as a WebM video for slides. The map canvas's
// stream goes through a MediaRecorder while the run plays from its start; the video is
// downloaded when the playback ends (or the button is pressed again).
import { C } from './colors.js';
import { $ } from '../dom.js';
import { robot } from '../state/playback.js';
import { results, resultOk, lastIndex } from '../state/results.js';
import { download } from '../state/persist.js';
import { decisionAt } from '../ui/panels.js';
import { tl } from '../i18n.js';
import { plannerName } from '../state/model.js';

let recorder = null;
let last = null; // {type, size, seconds} of the last recording

export const lastRecording = () => last;

function supported() {
  return typeof MediaRecorder !== 'undefined' && typeof $('scene').captureStream === 'function';
}

function mimeType() {
  for (const t of ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm']) {
    if (MediaRecorder.isTypeSupported(t)) return t;
  }
  return '';
}

function stop() {
  if (recorder && recorder.state !== 'inactive') recorder.stop();
}

export function setupRecording({ showError }) {
  const button = $('record');
  if (!supported()) {
    button.disabled = true;
    button.title = tl('This browser cannot record a canvas (no MediaRecorder): use Save PNG, or another browser.');
    return;
  }
  button.addEventListener('click', () => {
    if (recorder) { stop(); return; }
    if (!resultOk()) { showError(tl('Record: there is no plan on screen yet; wait for it, then record.'), button); return; }
    const type = mimeType();
    // Ours: the video carries a caption under the map, the readout's decision line
    // at each moment ("step 41: trap detected ...: head for the sub-goal ..."), so a slide
    // shows why the robot turns, not only that it does. Each frame is the map copied onto a
    // taller canvas with the caption drawn under it.
    const scene = $('scene');
    const dpr = window.devicePixelRatio || 1;
    const capH = Math.round(34 * dpr);
    const out = document.createElement('canvas');
    out.width = scene.width; out.height = scene.height + capH;
    const octx = out.getContext('2d');
    const captions = [];
    const planner = results.result.planner;
    const frame = () => {
      octx.fillStyle = C.paper; octx.fillRect(0, 0, out.width, out.height);
      octx.drawImage(scene, 0, 0);
      const r = results.result;
      const line = r ? tl('{planner} · step {step}: {decision}', { planner: plannerName(planner), step: robot.index, decision: decisionAt(r.events, robot.index) }) : '';
      if (captions[captions.length - 1] !== line) captions.push(line);
      octx.fillStyle = C.text; octx.font = `${Math.round(14 * dpr)}px system-ui, sans-serif`; octx.textBaseline = 'middle';
      octx.fillText(line, 8 * dpr, scene.height + capH / 2, out.width - 16 * dpr);
    };
    frame();
    const stream = out.captureStream(30);
    const chunks = [];
    const started = performance.now();
    recorder = type ? new MediaRecorder(stream, { mimeType: type }) : new MediaRecorder(stream);
    recorder.ondataavailable = (e) => { if (e.data && e.data.size) chunks.push(e.data); };
    recorder.onstop = () => {
      const blob = new Blob(chunks, { type: recorder.mimeType || 'video/webm' });
      last = { type: blob.type, size: blob.size, seconds: (performance.now() - started) / 1000, captions: captions.slice(0, 200) };
      recorder = null;
      for (const t of stream.getTracks()) t.stop();
      button.textContent = tl('Record');
      button.setAttribute('aria-pressed', 'false');
      document.body.dataset.recording = 'false';
      download('apf-playback.webm', blob);
    };
    recorder.start(250);
    button.textContent = tl('Stop recording');
    button.setAttribute('aria-pressed', 'true');
    document.body.dataset.recording = 'true';
    // The run from its start: Reset, then Play; the video ends a moment after the playback.
    $('reset').click();
    $('play').click();
    const watch = () => {
      if (!recorder) return;
      frame();
      if (!robot.playing && robot.index >= lastIndex()) { setTimeout(stop, 300); return; }
      requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
  });
}
