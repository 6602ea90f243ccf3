import { en } from '../i18n.js';

/**
 * The planner's parameters as the core declares them (the wasm module's `paramInfo()`: JSON
 * name, group, label and unit in English, translated where they are shown, and the slider's
 * range; the planner validates every value itself). Filled by `useParamInfo` once the module
 * has loaded; the same array throughout, so a module that imported it sees it filled.
 * @type {{group: string, name: string, label: string, unit: string, min: number, max: number, step: number, unlimitedAt?: number}[]}
 */
export const PARAMS = [];

// Fill PARAMS from `paramInfo()`: the slider's top position means "unlimited" where the core
// says so (an empty number box too).
export function useParamInfo(info) {
  PARAMS.splice(0, PARAMS.length, ...info.map((p) => ({
    group: p.group, name: p.name, label: p.label, unit: p.unit,
    min: p.slider[0], max: p.slider[1], step: p.slider[2],
    ...(p.unlimited ? { unlimitedAt: p.slider[1] } : {}),
  })));
}

// What each toggle changes, in plain words, with its equation.
export const EXPLAIN = {
  field: {
    on: en('Repulsive field (Eq. 5-8): repulsion is multiplied by ρ_g^n, the distance to the target to the power n, so it vanishes at the goal (Theorem 1) and the robot can reach a goal next to obstacles. Far from the target the same factor makes repulsion much stronger.'),
    off: en('Repulsive field off: classic Eq. (3)-(4). Obstacles within ρ0 of the goal still push at the goal, so the robot may settle short of it (GNRON).'),
  },
  subgoal: {
    on: en('Sub-goal (Eq. 9-10): when the robot moves less than ε_trap over K steps, a temporary goal d_sub away, perpendicular to the force (clockwise first), leads it out; the real goal returns when it gets there or leaves the trap region.'),
    off: en('Sub-goal off: traps are still detected and marked, but the robot keeps heading for the goal and stays stuck.'),
  },
  adaptive: {
    on: en('Adaptive step (Eq. 11): the step grows from δmin next to an obstacle to δmax once the nearest obstacle is ρ0 away, so the path is fine where it must be and fast in the open.'),
    off: en('Adaptive step off: every step is the fixed step.'),
  },
};
