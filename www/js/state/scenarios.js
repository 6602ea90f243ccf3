// The Scenario menu: the bundled scenarios listed in the page's language, the generated ones,
// and the "Custom scene" entry that names whatever else is loaded.

import { $, showError, errorText } from '../dom.js';
import { model } from './model.js';
import { tl, en, tlName } from '../i18n.js';

// The Scenario menu always names what is loaded: a scene from a share link, an import or the
// hook shows as "Custom scene".
export function markCustom() {
  model.scenarioKey = 'custom';
  $('scenario').value = 'custom';
  document.body.dataset.scenario = 'custom';
  // The menu names the scene on screen (a sweep's scene, an import, a link).
  const opt = [...$('scenario').options].find((o) => o.value === 'custom');
  if (opt) opt.textContent = model.scene && model.scene.name ? tl('Custom scene: {name}', { name: tlName(model.scene.name) }) : tl(CUSTOM_LABEL);
}
const CUSTOM_LABEL = en('Custom scene (a share link, an import or your saved edits)');


export async function buildScenarioSelect() {
  const sel = $('scenario');
  let files = [];
  try {
    files = await (await fetch('scenarios/index.json')).json();
  } catch (e) {
    showError(tl('Cannot list the scenarios: {why}. Run `make serve` (it copies them next to the page), or use Import JSON.', { why: errorText(e) }));
  }
  for (const f of files) {
    let name = f;
    try { name = (await (await fetch(`scenarios/${f}`)).json()).name || f; } catch { /* keep file name */ }
    model.scenarioNames[f] = name;
    // A bundled scenario's name is in the page's language (the source strings hold them all).
    sel.append(new Option(tlName(name), f));
  }
  sel.append(new Option(tl('Random field (seeded)'), 'random'));
  sel.append(new Option(tl('BARN world (numbered; ours)'), 'barn'));
  sel.append(new Option(tl(CUSTOM_LABEL), 'custom'));
}
