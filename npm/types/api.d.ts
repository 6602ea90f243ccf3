// The shapes the APF planner's WebAssembly API takes and returns (ours).
// They describe the scenario format and the CLI's JSON result contract (docs/scenario-format.md,
// docs/javascript.md); `scripts/npm-package.mjs` puts them in place of
// the `any` of the generated declarations, and the package test type-checks a script against
// them and compares them with what the module really returns.

/** A point or vector `[x, y]` in metres. */
export type Point = [number, number];

/** A keyframed motion: `[t, x, y]` rows, linear between them; `loop` repeats it. */
export interface Trajectory {
  keyframes: [number, number, number][];
  loop?: boolean;
}

/** An obstacle of the scenario format: a disc, or (ours) a box, a wall or a polygon. */
export type Obstacle = (
  | { center: Point; radius: number }
  | { box: { center: Point; size: Point; yaw?: number } }
  | { wall: { from: Point; to: Point; thickness: number } }
  | { polygon: Point[]; holes?: Point[][] }
) & {
  /** Ours: a constant velocity (m/s), bouncing off the bounds. */
  velocity?: Point;
  /** Ours: a keyframed motion instead of a velocity. */
  trajectory?: Trajectory;
};

/** What a scenario file expects of a planner (checked by `apf check`). */
export type Expectation = 'reach' | 'fail';

/** One planning problem, as stored in `scenarios/*.json`. */
export interface Scenario {
  name?: string;
  description?: string;
  /** `[x_min, y_min, x_max, y_max]`. */
  bounds: [number, number, number, number];
  start: Point;
  goal: Point;
  obstacles?: Obstacle[];
  /** Ours: the vehicle's heading at the start (radians). */
  start_heading?: number;
  /** Overrides of the Table 1 defaults. */
  params?: Partial<Params>;
  expect?: { traditional?: Expectation; improved?: Expectation; rrt?: Expectation };
}

/** The parameters (Table 1 of the paper, then ours), all numbers. */
export interface Params {
  k_att: number;
  k_rep: number;
  rho0: number;
  n: number;
  step_min: number;
  step_max: number;
  step_fixed: number;
  max_iterations: number;
  goal_tolerance: number;
  trap_window: number;
  trap_threshold: number;
  subgoal_distance: number;
  max_escape_steps: number;
  rrt_step: number;
  rrt_goal_bias: number;
  rrt_max_samples: number;
  safety_margin: number;
  sensing_radius: number;
  factor_distance: number;
  robot_radius: number;
  min_turn_radius: number;
  /** `null`: unlimited. */
  sensor_range: number | null;
  lidar_beams: number;
  lidar_noise: number;
  lidar_seed: number;
  lidar_fov: number;
  lidar_min_range: number;
  lidar_offset: number;
  lidar_grid: number;
  max_turn_rate: number;
  robot_speed: number;
  /** Ours: among moving discs, the cost of keeping close to them (0 = off). */
  crowd_weight: number;
}

/** The three improvements of the paper and the nine ingredients of ours, on or off. */
export interface Improvements {
  field: boolean;
  subgoal: boolean;
  adaptive: boolean;
  bounded: boolean;
  walls: boolean;
  sliding: boolean;
  damping: boolean;
  inflate: boolean;
  sensing: boolean;
  tangent: boolean;
  follow: boolean;
  waypoints: boolean;
}

/** How a run ended. */
export type Outcome = 'reached' | 'collision' | 'stalled' | 'max_iterations' | 'unreachable';

/** What the planner decided along the way, with the step it happened at. */
export type Event =
  | { kind: 'trap'; step: number; point: Point; subgoal: Point; side: 'clockwise' | 'counterclockwise'; blocked: [boolean, boolean]; escape: boolean }
  | { kind: 'release'; step: number; point: Point; reason: 'subgoal_reached' | 'left_trap_region' | 'escape_timeout' | 'retrapped' }
  | { kind: 'follow_start'; step: number; point: Point; side: 'left' | 'right'; goal_distance: number }
  | { kind: 'follow_end'; step: number; point: Point; reason: 'left' | 'loop' | 'replanned' }
  | { kind: 'replan'; step: number; point: Point; remembered: number; length: number };

/** What is measured on a path (docs/cli.md, the JSON result). */
export interface Metrics {
  success: boolean;
  length: number;
  smoothness: number;
  min_clearance: number | null;
  steps: number;
  time_ms: number;
  inside_bounds: boolean;
  points_outside: number;
  segments_clear: boolean;
  goal_gap: number;
  strict_success: boolean;
  shortest_length: number | null;
  length_ratio: number | null;
  max_curvature: number;
  /** Among moving obstacles only. */
  arrival_time?: number;
  earliest_arrival?: number;
  time_ratio?: number;
  /** With a safety margin only. */
  margin_kept?: number;
}

/** A plan in the CLI's JSON shape. */
export interface PlanResult {
  planner: string;
  improvements: Improvements;
  outcome: Outcome;
  path: Point[];
  steps: number[];
  events: Event[];
  metrics: Metrics;
  /** The time (s) at each path point, in a scene whose obstacles move. */
  times?: number[];
}

/** A plan with its path, steps and times as typed arrays (`path` as x0, y0, x1, y1, ...). */
export interface PackedResult extends Omit<PlanResult, 'path' | 'steps' | 'times'> {
  path: Float64Array;
  steps: Float64Array;
  times: Float64Array;
}

/** RRT's plan and its tree (`[x0, y0, x1, y1]` per edge, flattened). */
export interface RrtResult {
  result: PlanResult | PackedResult;
  tree: number[] | Float64Array;
}

/** The exact shortest path (the yardstick), `path` as x0, y0, x1, y1, ... */
export interface ShortestPath {
  length: number;
  path: Float64Array;
}

/** The field's forces at a point (Eq. 2, 4, 7, 8). */
export interface Forces {
  attractive: Point;
  repulsive: Point;
  rep1: Point;
  rep2: Point;
  total: Point;
}

/** A planner of the registry. */
export interface PlannerInfo {
  planner: string;
  name: string;
  label: string;
  description: string;
  /** Whether the improvements' toggles apply to it. */
  toggles: boolean;
  preset: Improvements;
  ours: boolean;
}

/** A toggle of the registry. */
export interface ToggleInfo {
  name: keyof Improvements;
  label: string;
  description: string;
  ours: boolean;
}

/** A parameter as the core declares it (`paramInfo()`). */
export interface ParamInfo {
  name: keyof Params;
  group: string;
  label: string;
  unit: string;
  /** `real`: any number the checks allow; `count`: a whole number from 1 to `max`; `whole`: from `min` to `max`. */
  kind: 'real' | 'count' | 'whole';
  min?: number;
  max?: number;
  /** The page's slider: lowest, highest, step. */
  slider: [number, number, number];
  /** Whether the slider's top position means "unlimited". */
  unlimited: boolean;
  /** The default; `null` for "unlimited". */
  default: number | null;
}

/** One planner's row of a seed sweep (`Sweep.summary()`). */
export interface SweepRow {
  density: number | null;
  random: boolean;
  planner: string;
  label: string;
  ours: boolean;
  fields: number;
  reachable: number;
  reachable_margin: number;
  successes: number;
  success_rate: number;
  ci_low: number;
  ci_high: number;
  paper_successes: number;
  ratio_median: number | null;
  ratio_p90: number | null;
  ratio_min: number | null;
  ratio_max: number | null;
  min_clearance: number | null;
  /** The indices of the scenes this planner failed. */
  failed: number[];
}

/** The occupancy grid the robot's laser built (`seenMap`): cell centres as x0, y0, ... */
export interface SeenMap {
  cell: number;
  occupied: number[];
  free: number[];
  unknown: number[];
  /** Confirmed discs as x, y, radius triples. */
  discs: number[];
}

/** The LiDAR tracker's state at a path point (`seenTracks`): tracks as
 * x, y, vx, vy, radius, known (0 or 1) rows, still discs as x, y, radius triples. */
export interface SeenTracks {
  tracks: number[];
  still: number[];
}

/** The layout of a flat plan result (`planFlat`), read by `www/js/flat.js`. */
export interface FlatLayout {
  version: number;
  head: number;
  event: number;
  planners: string[];
  toggles: string[];
  outcomes: Outcome[];
  metrics: [string, string][];
  events: string[];
  sides: string[];
  hands: string[];
  releaseReasons: string[];
  followEndReasons: string[];
  improvementKeys: (keyof Improvements)[];
}

/** What `paintField` drew: the colour scale's ends. */
export interface PaintedField {
  min: number;
  max: number;
}
