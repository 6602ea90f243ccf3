// The scene's edits for the workers: owns the edit log. Every change of the
// page's wasm World is logged: the edits a worker can replay (move, resize, add or delete an
// obstacle, move the start or the goal, one parameter, one velocity) with their arguments,
// anything else (load a scene, undo, reset the parameters) as a load. A worker that holds the
// scene as of log entry k then receives the edits after k instead of the whole scene, so a
// drag in a 1000-disc scene sends a few numbers per move, not 60 kB of JSON to re-parse.
// The worker applies them with the same validating World methods, so its scene is the page's
// to the bit (tests/browser/sync.test.mjs compares the plans).

// The World methods a worker replays; each validates and throws without changing anything.
const REPLAYED = ['moveObstacle', 'resizeObstacle', 'addObstacle', 'removeObstacle', 'addShape', 'setShape', 'setStart', 'setGoal', 'setParam', 'setVelocity'];
// The World methods that replace the scene or many values at once: the worker gets the text.
const LOADS = ['loadScenario', 'setParams'];
const KEEP = 4096; // entries kept; a worker further behind gets the scene text

const log = { id: 0, loadAt: 0, entries: [], world: null, edits: 0, loads: 0 };

// Log every successful change of `world` (the page's model World) from now on.
export function track(world) {
  log.world = world;
  for (const op of REPLAYED) {
    const f = world[op].bind(world);
    world[op] = (...args) => {
      const out = f(...args); // throws (nothing logged) when the edit is refused
      log.id += 1;
      log.entries.push({ id: log.id, op, args });
      if (log.entries.length > KEEP) log.entries.splice(0, log.entries.length - KEEP);
      return out;
    };
  }
  for (const op of LOADS) {
    const f = world[op].bind(world);
    world[op] = (...args) => { const out = f(...args); loaded(); return out; };
  }
  loaded();
  return world;
}

function loaded() {
  log.id += 1;
  log.loadAt = log.id;
  log.entries = [];
}

// The newest entry: the scene as the page holds it now.
export const sceneId = () => log.id;

// The scene message for a worker that holds the scene as of entry `have` (-1: none): the
// edits after `have` when the log still has them all, else the whole scene as JSON text.
export function sceneFor(have) {
  const first = log.entries.length ? log.entries[0].id : log.id + 1;
  if (have === log.id) return { id: log.id, edits: [] };
  if (have >= log.loadAt && have >= first - 1 && have < log.id) {
    log.edits += 1;
    return { id: log.id, edits: log.entries.filter((e) => e.id > have).map(({ op, args }) => ({ op, args })) };
  }
  log.loads += 1;
  return { id: log.id, text: log.world.scenarioJson() };
}

// For the hook: how many scene messages went as edits and how many as the whole text.
export const syncStats = () => ({ edits: log.edits, loads: log.loads, id: log.id });
