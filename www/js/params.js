import { en } from './i18n.js';

// Labels, units and slider ranges of every planner parameter (JSON names of the scenario
// format; the labels in English, translated where they are shown). The ranges are for the
// sliders only; the planner validates every value itself.
export const PARAMS = [
  { group: en('Field (Table 1)'), name: 'k_att', label: en('Attraction gain k_att'), unit: '—', min: 0.1, max: 20, step: 0.1 },
  { group: en('Field (Table 1)'), name: 'k_rep', label: en('Repulsion gain k_rep'), unit: '—', min: 1, max: 500, step: 1 },
  { group: en('Field (Table 1)'), name: 'rho0', label: en('Influence radius rho0'), unit: 'm', min: 0.5, max: 8, step: 0.1 },
  { group: en('Field (Table 1)'), name: 'n', label: en('Distance-factor exponent n'), unit: '—', min: 1, max: 5, step: 0.5 },
  { group: en('Steps (Table 1)'), name: 'step_min', label: en('Smallest step δmin (Eq. 11)'), unit: 'm', min: 0.01, max: 1, step: 0.01 },
  { group: en('Steps (Table 1)'), name: 'step_max', label: en('Largest step δmax (Eq. 11)'), unit: 'm', min: 0.05, max: 2, step: 0.01 },
  { group: en('Steps (Table 1)'), name: 'step_fixed', label: en('Fixed step (when Eq. 11 is off)'), unit: 'm', min: 0.01, max: 1, step: 0.01 },
  { group: en('Run (Table 1)'), name: 'max_iterations', label: en('Maximum iterations N_max'), unit: 'it', min: 100, max: 10000, step: 100 },
  { group: en('Run (Table 1)'), name: 'goal_tolerance', label: en('Goal-reaching threshold d_goal'), unit: 'm', min: 0.05, max: 2, step: 0.05 },
  { group: en('Traps (Table 1)'), name: 'trap_window', label: en('Trap-detection window K'), unit: 'steps', min: 2, max: 50, step: 1 },
  { group: en('Traps (Table 1)'), name: 'trap_threshold', label: en('Trap-detection threshold ε_trap'), unit: 'm', min: 0.05, max: 3, step: 0.05 },
  { group: en('Traps (Table 1)'), name: 'subgoal_distance', label: en('Escape-target distance d_sub'), unit: 'm', min: 0.5, max: 15, step: 0.1 },
  { group: en('Traps (Table 1)'), name: 'max_escape_steps', label: en('Maximum escape steps N_esc'), unit: 'steps', min: 10, max: 1000, step: 10 },
  { group: en('RRT baseline'), name: 'rrt_step', label: en('RRT extend step'), unit: 'm', min: 0.1, max: 3, step: 0.1 },
  { group: en('RRT baseline'), name: 'rrt_goal_bias', label: en('RRT goal bias'), unit: 'p', min: 0, max: 1, step: 0.01 },
  { group: en('RRT baseline'), name: 'rrt_max_samples', label: en('RRT sample budget'), unit: 'n', min: 100, max: 50000, step: 100 },
  { group: en('Beyond the paper (ours)'), name: 'safety_margin', label: en('Safety margin (inflate)'), unit: 'm', min: 0, max: 2, step: 0.05 },
  { group: en('Beyond the paper (ours)'), name: 'sensing_radius', label: en('Sensing radius (sensing)'), unit: 'm', min: 0.5, max: 30, step: 0.5 },
  { group: en('Beyond the paper (ours)'), name: 'factor_distance', label: en('Bounded-factor distance d (bounded)'), unit: 'm', min: 0.2, max: 20, step: 0.1 },
  { group: en('The vehicle (ours)'), name: 'robot_radius', label: en('Vehicle radius (footprint)'), unit: 'm', min: 0, max: 2, step: 0.05 },
  { group: en('The vehicle (ours)'), name: 'min_turn_radius', label: en('Smallest turning radius (0: turns on the spot)'), unit: 'm', min: 0, max: 5, step: 0.1 },
  // The slider's top position (and an empty number box) means "sees everything".
  { group: en('The vehicle (ours)'), name: 'sensor_range', label: en('Sensor range (top of the slider or empty: unlimited)'), unit: 'm', min: 0.5, max: 30.5, step: 0.5, unlimitedAt: 30.5 },
  { group: en('The vehicle (ours)'), name: 'lidar_beams', label: en('LiDAR beams (0: off; needs a sensor range)'), unit: 'n', min: 0, max: 720, step: 1 },
  { group: en('The vehicle (ours)'), name: 'lidar_noise', label: en('LiDAR range noise (std. dev.)'), unit: 'm', min: 0, max: 0.5, step: 0.01 },
  { group: en('The vehicle (ours)'), name: 'lidar_seed', label: en('LiDAR noise seed'), unit: '#', min: 0, max: 100, step: 1 },
  { group: en('The vehicle (ours)'), name: 'lidar_fov', label: en('LiDAR field of view, about the heading (360: all round)'), unit: '°', min: 10, max: 360, step: 5 },
  { group: en('The vehicle (ours)'), name: 'lidar_min_range', label: en('LiDAR shortest range (closer returns are dropped)'), unit: 'm', min: 0, max: 2, step: 0.05 },
  { group: en('The vehicle (ours)'), name: 'lidar_offset', label: en('LiDAR mount, ahead of the centre (negative: behind)'), unit: 'm', min: -1, max: 1, step: 0.005 },
  { group: en('The vehicle (ours)'), name: 'lidar_grid', label: en('Occupancy grid cell (0: fit discs to the hits; > 0: the laser sees true surfaces and robust/guided map them)'), unit: 'm', min: 0, max: 0.5, step: 0.005 },
  { group: en('The vehicle (ours)'), name: 'max_turn_rate', label: en('Largest turn rate (0: turning takes no time)'), unit: 'rad/s', min: 0, max: 10, step: 0.1 },
  { group: en('The vehicle (ours)'), name: 'robot_speed', label: en('Vehicle speed (sets how far obstacles move per step)'), unit: 'm/s', min: 0.1, max: 5, step: 0.1 },
];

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
