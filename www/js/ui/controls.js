// The controls around the map: the toggles and presets, the parameter sliders, layers,
// tools, the selected obstacle's radius and velocity, import/export, share, PNG and CSV.
// Owns no state of its own: each control edits the model (through the World) and calls
// `app.changed()`; `app` (given to setupControls) supplies the app's actions.
import { $, showError, errorText, numberIn } from '../dom.js';
import { World, mapScenario } from '../../pkg/apf.js';
import { PARAMS } from '../state/params.js';
import { model, ui, registry, fullToggles, stampInput, edit } from '../state/model.js';
import { results, resultOk } from '../state/results.js';
import { updateExplain, toggleChanges, activePreset } from './panels.js';
import { shareUrl, download, persistSoon } from '../state/persist.js';
import { robot } from '../state/playback.js';
import { exportCanvas, canvasState } from '../canvas/render.js';
import { setZoom, cancelDraft } from './input.js';
import { DRAW_TOOLS, sized, sizeOf, withAngle } from '../canvas/draw.js';
import { humanize } from '../util.js';
import { tl, en, locale } from '../i18n.js';
import { embedSnippet } from './frame.js';
import { pointCount, zoomAbout } from '../canvas/view.js';

// Put every toggle on (the paper's three and ours) in the model, the World and the boxes.
export function setImprovements(imp) {
  model.improvements = fullToggles(imp);
  if (model.world) model.world.setToggles(model.improvements);
  for (const t of registry.toggles) {
    const box = $(`t-${t.name}`);
    if (box) box.checked = model.improvements[t.name];
  }
  updateExplain();
}

export function buildOurToggles() {
  const box = $('ours-toggles');
  for (const t of registry.toggles.filter((x) => x.ours)) {
    const label = document.createElement('label');
    label.className = 'check';
    label.title = tl(t.description);
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.id = `t-${t.name}`;
    label.append(input, ` ${tl(t.label)}`);
    const hint = document.createElement('p');
    hint.className = 'hint';
    hint.textContent = tl(t.description);
    box.append(label, hint);
  }
}

// The units that are words (the others, m, m/s, rad/s, are symbols in every language).
const UNIT_WORDS = { it: en('it'), steps: en('steps') };

export function buildParams(app) {
  const box = $('params');
  let group = '';
  for (const p of PARAMS) {
    if (p.group !== group) {
      group = p.group;
      const h = document.createElement('h3');
      h.textContent = tl(group);
      h.style.fontSize = '0.85rem';
      h.style.margin = '0.5rem 0 0.1rem';
      box.append(h);
    }
    const row = document.createElement('div');
    row.className = 'param';
    const id = `p-${p.name}`;
    row.innerHTML = `<label for="${id}"></label>
      <input type="range" id="${id}-range" min="${p.min}" max="${p.max}" step="${p.step}">
      <input type="number" id="${id}" step="${p.step}">
      <span class="unit"></span>`;
    row.querySelector('label').textContent = `${tl(p.label)} (${p.name})`;
    row.querySelector('input[type=range]').setAttribute('aria-label', tl('{label} slider', { label: tl(p.label) }));
    row.querySelector('.unit').textContent = UNIT_WORDS[p.unit] ? tl(UNIT_WORDS[p.unit]) : p.unit;
    box.append(row);
    const range = /** @type {HTMLInputElement} */ (row.querySelector('input[type=range]'));
    const num = /** @type {HTMLInputElement} */ (row.querySelector('input[type=number]'));
    const apply = (value, box = null) => {
      const read = () => {
        // A typed value: a typo is refused with its reason (never read as 0); a slider's is a number.
        let v = box ? numberIn(box, p.unlimitedAt !== undefined ? Infinity : undefined) : Number(value);
        if (p.unlimitedAt !== undefined && v >= p.unlimitedAt) v = Infinity;
        return v;
      };
      if (edit(`Parameter ${p.name}`, () => model.world.setParam(p.name, read()), row)) app.changed({ undoKey: `param:${p.name}` });
      // A refused value does not stay in its box: the box and the slider show the value the
      // plan keeps (the message says what was refused and why).
      else syncParamInputs({ force: true });
    };
    if (p.unlimitedAt !== undefined) num.placeholder = tl('unlimited');
    range.addEventListener('input', () => apply(range.value));
    num.addEventListener('change', () => apply(num.value, num));
  }
}

// Show the kept parameters in their boxes and sliders; the one being typed into is left alone
// unless `force` (after an undo, or a refused value).
export function syncParamInputs({ force = false } = {}) {
  if (!model.params) return; // no scene yet: the boxes are filled when the first one loads
  for (const p of PARAMS) {
    const v = model.params[p.name];
    const num = $(`p-${p.name}`);
    const range = $(`p-${p.name}-range`);
    const finite = Number.isFinite(v);
    if (force || document.activeElement !== num) num.value = finite ? String(+v.toPrecision(6)) : '';
    if (force || document.activeElement !== range) range.value = String(finite ? v : (p.unlimitedAt ?? p.max));
  }
  // Told or seen: seen whenever the planners see through the laser's grid.
  const seen = model.params.lidar_beams > 0 && model.params.lidar_grid > 0;
  $('vehicle').value = seen ? 'jackal' : 'told';
}

// The editing tools (ours: wall, box, polygon); a tool change drops a half-drawn shape.
const TOOLS = ['move', 'add', 'delete', ...DRAW_TOOLS];
export function setTool(tool) {
  if (!TOOLS.includes(tool)) throw new Error(`unknown tool "${tool}"; the tools are ${TOOLS.join(', ')}`);
  ui.tool = tool;
  for (const t of TOOLS) $(`tool-${t}`).setAttribute('aria-pressed', String(t === tool));
  cancelDraft();
}

export function setupControls(app) {
  setupToggles(app);
  setupLayers(app);
  setupRrtGrow(app);
  setupView(app);
  setupUndoKeys(app);
  setupScenePickers(app);
  setupSelectionEdits(app);
  setupVehicle(app);
  setupFiles(app);
  window.addEventListener('resize', () => { app.render(); app.repaintField(); });
  $('cancel').addEventListener('click', () => app.cancel());
  $('replan').addEventListener('click', () => { stampInput(); app.changed({ keepPlayback: true }); });
}

// The toggles' boxes and the presets' buttons; the note under the presets says what is on.
function setupToggles(app) {
  for (const t of registry.toggles) {
    const box = $(`t-${t.name}`);
    box.addEventListener('change', () => {
      setImprovements({ ...model.improvements, [t.name]: box.checked });
      // The note under the presets says what is on now, never what a preset did before.
      const now = activePreset();
      const what = box.checked ? tl('{toggle} on', { toggle: tl(t.label) }) : tl('{toggle} off', { toggle: tl(t.label) });
      $('preset-note').textContent = now ? tl('{what}: that is the {preset} preset.', { what, preset: $(`preset-${now}`).textContent })
        : tl('{what}: a mix of your own (no preset).', { what });
      app.changed();
    });
  }
  for (const name of ['traditional', 'improved', 'robust', 'guided']) {
    $(`preset-${name}`).addEventListener('click', () => {
      const before = { ...model.improvements };
      setImprovements(registry.presets[name]);
      const changed = toggleChanges(before, model.improvements);
      const label = $(`preset-${name}`).textContent;
      $('preset-note').textContent = changed ? `${label}: ${changed}.` : tl('{preset} is already on.', { preset: label });
      app.changed();
    });
  }
}

// The map's layers, each a box.
function setupLayers(app) {
  for (const [id, key] of [['l-heat', 'heat'], ['l-contours', 'contours'], ['l-arrows', 'arrows'], ['l-influence', 'influence'],
    ['l-cspace', 'cspace'], ['l-seen', 'seen'], ['l-path', 'path'], ['l-events', 'events'], ['l-rrt', 'rrt'], ['l-shortest', 'shortest'], ['l-legend', 'legend']]) {
    $(id).checked = ui.layers[key];
    $(id).addEventListener('change', () => { ui.layers[key] = $(id).checked; app.changed(); });
  }
}

// Ours: RRT's tree grown edge by edge (the slider, or Grow to play it; the RRT layer
// switches on with it).
function setupRrtGrow(app) {
  const showGrow = () => { $('rrt-grow-value').textContent = ui.rrtGrow >= 1 ? tl('all') : `${Math.round(ui.rrtGrow * 100)} %`; };
  const growTo = (f) => {
    ui.rrtGrow = Math.max(0, Math.min(1, f));
    $('rrt-grow').value = String(Math.round(ui.rrtGrow * 1000));
    showGrow();
    if (!ui.layers.rrt) { ui.layers.rrt = true; $('l-rrt').checked = true; app.changed(); } else app.render();
  };
  $('rrt-grow').addEventListener('input', () => growTo(Number($('rrt-grow').value) / 1000));
  let growing = 0;
  $('rrt-play').addEventListener('click', () => {
    cancelAnimationFrame(growing);
    const t0 = performance.now();
    const step = (now) => {
      const f = (now - t0) / 3000; // three seconds from the root to the whole tree
      growTo(f);
      if (f < 1) growing = requestAnimationFrame(step);
    };
    growTo(0);
    growing = requestAnimationFrame(step);
  });
  showGrow();
}

// The split view, the shared heat scale, the shortcuts' sheet and the zoom buttons.
function setupView(app) {
  // Ours: the split view (its maps need the comparison's plans).
  // The switch on the map and the box in the Compare panel are one setting.
  const setSplit = (on) => { ui.split = on; $('split-view').checked = on; app.changed({ keepPlayback: true, record: false }); };
  $('split-view').checked = !!ui.split;
  $('split-view').addEventListener('change', () => setSplit($('split-view').checked));
  $('view-split').addEventListener('click', () => setSplit(true));
  $('view-overlay').addEventListener('click', () => setSplit(false));
  $('split-sync').value = ui.splitSync;
  $('split-sync').addEventListener('change', () => { ui.splitSync = $('split-sync').value === 'time' ? 'time' : 'step'; app.render(); });
  // One colour scale for every field: the scale on screen now is kept until unticked.
  $('heat-shared').checked = !!ui.sharedScale;
  $('heat-shared').addEventListener('change', () => {
    ui.sharedScale = $('heat-shared').checked && results.legend ? { min: results.legend.min, max: results.legend.max } : null;
    app.repaintField();
    persistSoon();
  });
  $('shortcuts-open').addEventListener('click', () => $('shortcuts').showModal());
  // Ours: zoom the map about its centre, or fit it again.
  const zoomBy = (f) => { const v = canvasState.view; if (v) setZoom(zoomAbout(v, v.size[0] / 2, v.size[1] / 2, f)); };
  $('zoom-in').addEventListener('click', () => zoomBy(1.5));
  $('zoom-out').addEventListener('click', () => zoomBy(1 / 1.5));
  $('zoom-reset').addEventListener('click', () => setZoom(null));
}

// Undo and redo (the buttons, Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y) and ? for the shortcuts.
function setupUndoKeys(app) {
  $('undo').addEventListener('click', () => app.undo());
  $('redo').addEventListener('click', () => app.redo());
  document.addEventListener('keydown', (ev) => {
    const t = /** @type {any} */ (ev.target);
    const typing = t && (t.tagName === 'TEXTAREA' || (t.tagName === 'INPUT' && !['checkbox', 'range', 'radio', 'button', 'file'].includes(t.type)));
    if (!typing && ev.key === '?' && !ev.ctrlKey && !ev.metaKey && !ev.altKey) {
      const d = $('shortcuts');
      if (!d.open) d.showModal();
      ev.preventDefault();
      return;
    }
    if (!(ev.ctrlKey || ev.metaKey)) return;
    const k = ev.key.toLowerCase();
    const isUndo = k === 'z' && !ev.shiftKey;
    const isRedo = (k === 'z' && ev.shiftKey) || k === 'y';
    if (!isUndo && !isRedo) return;
    // In a number box Ctrl+Z is the page's undo too, never the browser's text undo (which
    // showed an old value the plan did not use, and on leaving the box made it a new edit
    // that lost Redo): what was typed and not yet applied is dropped, and every box shows
    // the values of the state undone to.
    const numberBox = t && t.tagName === 'INPUT' && t.type === 'number';
    if (typing && !numberBox) return;
    if (numberBox) ev.preventDefault();
    const done = isUndo ? app.undo() : app.redo();
    if (done) ev.preventDefault();
    if (numberBox) { syncParamInputs({ force: true }); app.updateSelection({ force: true }); }
  });
}

// What is planned and shown: the heat field, compare, RRT's seed, and the scene pickers.
function setupScenePickers(app) {
  $('heat-field').value = ui.heatField;
  $('heat-field').addEventListener('change', () => { ui.heatField = $('heat-field').value; app.changed(); });
  $('compare').checked = ui.compareOn;
  $('compare').addEventListener('change', () => { ui.compareOn = $('compare').checked; app.changed(); });
  $('rrt-seed').addEventListener('change', () => app.changed());

  $('scenario').addEventListener('change', () => {
    // "Custom scene" names what is loaded; choosing it keeps the scene on screen.
    if ($('scenario').value === 'custom') { document.body.dataset.scenario = 'custom'; return; }
    app.loadNamed($('scenario').value, { keepVehicle: true }).catch((e) => showError(tl('Scenario: {why}. Pick another scenario or reload the page.', { why: humanize(errorText(e)) })));
  });
  // A number box loads its scene on a change and on Enter, so typing the number already
  // shown loads it again (a fresh copy of an edited world, or this world from another scene).
  const loadFrom = (id, key, fail) => {
    const go = () => app.loadNamed(key, { keepVehicle: true }).catch((e) => showError(fail(e), $(id).parentElement));
    let committed = $(id).value;
    $(id).addEventListener('change', () => { committed = $(id).value; go(); });
    $(id).addEventListener('keydown', (ev) => {
      // Enter on a new number: its change event loads it; on the number already there: here.
      if (ev.key === 'Enter' && $(id).value === committed) { ev.preventDefault(); go(); }
    });
  };
  loadFrom('seed', 'random', (e) => tl('Random field: {why}. Try another seed.', { why: humanize(errorText(e)) }));
  loadFrom('barn-world', 'barn', (e) => tl('BARN world: {why}. Pick a number from 0 to 299.', { why: humanize(errorText(e)) }));
}

// The tools, and the selection's position, size, turn, radius and velocity, typed.
function setupSelectionEdits(app) {
  for (const tool of TOOLS) $(`tool-${tool}`).addEventListener('click', () => setTool(tool));
  // Ours: a shape's size and turn, typed.
  const shapeEdit = (id, change) => $(id).addEventListener('change', () => {
    const sel = model.selected;
    if (!sel || sel.kind !== 'obstacle') return;
    const o = model.scene.obstacles[sel.index];
    if (edit(`Obstacle ${sel.index + 1} shape`, () => model.world.setShape(sel.index, change(o)), $(id).closest('.toolbar'))) app.changed();
    else app.updateSelection({ force: true });
  });
  shapeEdit('sel-w', (o) => sized(o, [numberIn($('sel-w')), sizeOf(o)[1]]));
  shapeEdit('sel-h', (o) => sized(o, [sizeOf(o)[0], numberIn($('sel-h'))]));
  shapeEdit('sel-turn', (o) => withAngle(o, (numberIn($('sel-turn')) * Math.PI) / 180));
  $('sel-radius').addEventListener('change', () => {
    const sel = model.selected;
    if (!sel || sel.kind !== 'obstacle') return;
    if (edit(`Obstacle ${sel.index + 1} radius`, () => model.world.resizeObstacle(sel.index, numberIn($('sel-radius'))), $('sel-radius').closest('.toolbar'))) app.changed();
    else app.updateSelection({ force: true });
  });
  // Typed coordinates for the selection (a way to place start, goal and obstacles without a
  // drag, WCAG 2.5.7).
  for (const id of ['sel-x', 'sel-y']) {
    $(id).addEventListener('change', () => {
      const sel = model.selected;
      if (!sel) return;
      const near = $('sel-x').closest('.toolbar');
      const xy = () => [numberIn($('sel-x')), numberIn($('sel-y'))];
      const ok = sel.kind === 'start' ? edit(en('Start'), () => model.world.setStart(...xy()), near)
        : sel.kind === 'goal' ? edit(en('Goal'), () => model.world.setGoal(...xy()), near)
          : edit(`Obstacle ${sel.index + 1}`, () => model.world.moveObstacle(sel.index, ...xy()), near);
      if (ok) app.changed(); else app.updateSelection({ force: true });
    });
  }
  for (const id of ['sel-vx', 'sel-vy']) {
    $(id).addEventListener('change', () => {
      const sel = model.selected;
      if (!sel || sel.kind !== 'obstacle') return;
      // An empty velocity box is 0 (standing still); letters are refused.
      if (edit(`Obstacle ${sel.index + 1} velocity`, () => model.world.setVelocity(sel.index, numberIn($('sel-vx'), 0), numberIn($('sel-vy'), 0)), $('sel-vx').closest('.toolbar'))) app.changed();
      else app.updateSelection({ force: true });
    });
  }
}

// Ours: told the map, or seeing it through the Jackal's own laser; the parameters reset.
function setupVehicle(app) {
  // Ours: told the map, or seeing it through the Jackal's own laser.
  $('vehicle').addEventListener('change', () => {
    const v = $('vehicle').value;
    const ok = v === 'told'
      ? edit(en('Told: the map'), () => model.world.setParams({ ...model.world.params(), lidar_beams: 0, lidar_grid: 0, sensor_range: null }), $('vehicle'))
      : edit(en('Seen: the Jackal\'s laser'), () => model.world.setParams(model.world.vehicleParams(v)), $('vehicle'));
    if (ok) app.changed(); else syncParamInputs({ force: true });
  });
  $('reset-params').addEventListener('click', () => {
    if (edit(en('Reset parameters'), () => model.world.setParams(World.defaultParams()))) app.changed();
  });
}


// Export / import JSON, share link, Save PNG, Save path CSV.
function setupFiles(app) {
  setupImport(app);
  setupShare(app);
  setupSaves();
}

// Export JSON; Import (the button, the file dialog, a file dropped on the map).
function setupImport(app) {
  $('export').addEventListener('click', () => {
    download('scene.json', new Blob([model.world.scenarioJson()], { type: 'application/json' }));
  });
  // The visible Import button is a focusable label: Enter or Space opens the file dialog.
  $('import-button').addEventListener('keydown', (ev) => {
    if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); $('import').click(); }
  });
  $('import').addEventListener('change', async () => {
    const files = [...$('import').files];
    $('import').value = '';
    if (files.length) await openFiles(app, files);
  });
  // Ours: a scenario or a map dropped on the map opens as Import does.
  const wrap = $('scene').closest('.canvas-wrap') || $('scene');
  wrap.addEventListener('dragover', (ev) => {
    if (ev.dataTransfer && [...ev.dataTransfer.types].includes('Files')) { ev.preventDefault(); ev.dataTransfer.dropEffect = 'copy'; }
  });
  wrap.addEventListener('drop', async (ev) => {
    const files = ev.dataTransfer ? [...ev.dataTransfer.files] : [];
    if (!files.length) return;
    ev.preventDefault();
    await openFiles(app, files);
  });
}

async function openJson(app, file) {
  const text = await file.text();
  try {
    JSON.parse(text);
  } catch (e) {
    showError(tl('Import of {file} failed: the file is not JSON ({why}); the scene is unchanged. Pick a scenario file (Export JSON shows the format).', { file: file.name, why: errorText(e) }));
    return;
  }
  try {
    app.loadScene(text);
    app.markCustom();
  } catch (e) {
    showError(tl('Import of {file} failed: {why}; the scene is unchanged. Fix that in the file (README, "The scenario format") and import it again.', { file: file.name, why: humanize(errorText(e)) }));
  }
}

// A scenario (.json), a Moving AI map (.map), or a ROS map (.yaml with its image, picked or
// dropped together): maps become exact polygons, start and goal on the first and last free
// cell, to be dragged.
async function openFiles(app, files) {
  const map = files.find((f) => /\.(map|ya?ml)$/i.test(f.name));
  if (!map) {
    const json = files.find((f) => /\.json$/i.test(f.name)) || files[0];
    if (/\.(pgm|png)$/i.test(json.name)) {
      showError(tl('Import of {file} failed: a map image needs its .yaml (resolution and origin); pick or drop both files together. The scene is unchanged.', { file: json.name }));
      return;
    }
    await openJson(app, json);
    return;
  }
  try {
    const bytes = new Uint8Array(await map.arrayBuffer());
    const image = files.find((f) => f !== map && /\.(pgm|png)$/i.test(f.name));
    const imageBytes = image ? new Uint8Array(await image.arrayBuffer()) : new Uint8Array(0);
    const text = mapScenario(map.name, bytes, image ? image.name : '', imageBytes, false);
    app.loadScene(text);
    app.markCustom();
  } catch (e) {
    showError(tl('Import of {file} failed: {why}; the scene is unchanged.', { file: map.name, why: humanize(errorText(e)) }));
  }
}

// Show `text` selected in `box` and copy it; the status line says what happened: copied
// (`copied`), or where to copy it from (`refused`: the clipboard may be refused).
async function offerCopy(box, text, copied, refused) {
  box.hidden = false;
  box.value = text;
  box.select();
  const status = $('share-status');
  status.hidden = false;
  try {
    await navigator.clipboard.writeText(text);
    status.textContent = copied;
    status.dataset.copied = 'true';
  } catch {
    status.textContent = refused;
    status.dataset.copied = 'false';
  }
}

// The share link and the embed code, copied.
function setupShare(app) {
  $('share').addEventListener('click', async () => {
    const lesson = app.lessons ? app.lessons()?.active() : null;
    // The link is copied, not kept in the address bar: a reload shows the latest edits (from
    // local storage), never the scene as it was when the link was made.
    await offerCopy($('share-url'), shareUrl({ at: robot.index, lesson }),
      tl('Link copied to the clipboard: paste it into a message or a tab.'),
      tl('The browser did not let the page copy: the link is selected in the box above, copy it with Ctrl+C (Cmd+C).'));
  });
  // Ours: the HTML that puts what is on screen into another page.
  $('embed-copy').addEventListener('click', async () => {
    const lesson = app.lessons ? app.lessons()?.active() : null;
    const code = embedSnippet({
      script: new URL('embed.js', location.href).href,
      scene: model.world.scenario(),
      preset: activePreset(),
      improvements: model.improvements,
      lesson,
      lang: locale(),
    });
    await offerCopy($('embed-code'), code,
      tl('Embed code copied: paste it into your page (course notes, a slide made in HTML); the script comes from this server.'),
      tl('The browser did not let the page copy: the embed code is selected in the box above, copy it with Ctrl+C (Cmd+C).'));
  });
}

// Save PNG and Save path CSV.
function setupSaves() {
  $('save-png').addEventListener('click', () => {
    exportCanvas().toBlob((blob) => blob && download('apf-scene.png', blob), 'image/png');
  });
  $('save-csv').addEventListener('click', () => {
    if (!resultOk()) { showError(tl('Save path CSV: the path for this scene is still being planned; try again in a moment.')); return; }
    const r = results.result;
    const rows = ['step,x,y,step_size'];
    for (let i = 0; i < pointCount(r.path); i++) rows.push(`${i},${r.path[2 * i]},${r.path[2 * i + 1]},${i < r.steps.length ? r.steps[i] : ''}`);
    download('apf-path.csv', new Blob([rows.join('\n') + '\n'], { type: 'text/csv' }));
  });
}
