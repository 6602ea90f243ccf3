//! The APF planner of Algorithm 1 with the paper's three improvements as independent toggles.
//!
//! - [`plan`]: validate a scenario and run Algorithm 1 with the given [`Improvements`].
//! - [`plan_in`]: the same on pre-indexed obstacles (repeated runs, the wasm handle).
//! - [`PlanResult`]: outcome, path, step sizes, trap/release [`Event`]s and [`Metrics`]; its
//!   JSON form is the CLI's output contract.
//!
//! One iteration (DESIGN.md section 2): (1) stop as `reached` within `goal_tolerance`;
//! (2) sub-goal release, then trap check (Eq. 9, net displacement over `trap_window` steps);
//! (3) resultant force, `stalled` below 1e-12; (4) step from Eq. (11) or `step_fixed`;
//! (5) move along the unit force; (6) `collision` when the new point is on or in an obstacle.

use glam::DVec2;
use serde::Serialize;

use crate::error::Error;
use crate::field::{force_breakdown, FieldKind};
use crate::geometry::{segment_circle_entry, Bounds};
use crate::metrics::Metrics;
use crate::params::{Improvements, Params};
use crate::scenario::Scenario;
use crate::spatial::ObstacleSet;

/// Below this magnitude the resultant force counts as zero (the robot is `stalled`).
pub const ZERO_FORCE: f64 = 1e-12;

/// How a planning run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Within `goal_tolerance` of the goal.
    Reached,
    /// A step ended on or inside an obstacle.
    Collision,
    /// The resultant force vanished away from the goal (an exact equilibrium).
    Stalled,
    /// The iteration (or, for RRT, sample) budget ran out.
    MaxIterations,
    /// No collision-free path exists (the start or the goal is enclosed); reported by the
    /// planners that can prove it (`shortest`, and `robust`/`guided` after a closed loop).
    Unreachable,
}

impl Outcome {
    /// The JSON name (`reached`, `collision`, `stalled`, `max_iterations`, `unreachable`).
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            Outcome::Reached => "reached",
            Outcome::Collision => "collision",
            Outcome::Stalled => "stalled",
            Outcome::MaxIterations => "max_iterations",
            Outcome::Unreachable => "unreachable",
        }
    }
}

/// Which perpendicular of the force direction a sub-goal was placed on (Eq. 10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// `g` rotated by -90 degrees: `(g.y, -g.x)`. The paper's first choice.
    Clockwise,
    /// `g` rotated by +90 degrees: `(-g.y, g.x)`, used when clockwise is blocked.
    Counterclockwise,
}

/// Why the original goal was restored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ReleaseReason {
    /// Within `goal_tolerance` of the sub-goal.
    SubgoalReached,
    /// At least `subgoal_distance` away from the trap point.
    LeftTrapRegion,
    /// `max_escape_steps` steps passed.
    EscapeTimeout,
    /// A new trap was detected while escaping; a new sub-goal replaces this one.
    Retrapped,
}

/// Something the planner noticed, for the user to see.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Event {
    /// Eq. (9) fired. With the sub-goal toggle off this is a diagnostic only (`escape: false`):
    /// the sub-goal is where the strategy would have led, but the target stays the goal.
    Trap {
        /// Steps taken when the trap was detected.
        step: usize,
        /// Where the robot was.
        point: DVec2,
        /// The sub-goal of Eq. (10).
        subgoal: DVec2,
        /// The side it was placed on.
        side: Side,
        /// Which sides were blocked, `[clockwise, counterclockwise]`.
        blocked: [bool; 2],
        /// Whether the robot now heads for the sub-goal (sub-goal toggle on).
        escape: bool,
    },
    /// The original goal was restored.
    Release {
        /// Steps taken at release.
        step: usize,
        /// Where the robot was.
        point: DVec2,
        /// Why.
        reason: ReleaseReason,
    },
    /// Ours (`follow`): boundary following began at a local minimum.
    FollowStart {
        /// Steps taken.
        step: usize,
        /// Where the robot was.
        point: DVec2,
        /// Which hand the obstacle is kept on.
        side: Hand,
        /// Distance to the goal there (the first `d_followed`).
        goal_distance: f64,
    },
    /// Ours (`follow`): boundary following ended.
    FollowEnd {
        /// Steps taken.
        step: usize,
        /// Where the robot was.
        point: DVec2,
        /// `left`: a free ray reached closer to the goal than the boundary did (the leave rule);
        /// `loop`: the boundary closed on itself, so the goal is unreachable.
        reason: FollowEndReason,
    },
}

/// Which hand an obstacle being followed is kept on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Hand {
    /// The obstacle is on the vehicle's left.
    Left,
    /// The obstacle is on the vehicle's right.
    Right,
}

/// Why boundary following ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FollowEndReason {
    /// The leave rule held.
    Left,
    /// The followed boundary closed into a loop.
    Loop,
}

/// The result of one planning run; serialises to the CLI's JSON shape.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanResult {
    /// `traditional`, `improved`, a `+`-joined list of the toggles on, or `rrt`.
    pub planner: String,
    /// The toggles used (all false for RRT).
    pub improvements: Improvements,
    /// How the run ended.
    pub outcome: Outcome,
    /// Every position, start included.
    pub path: Vec<DVec2>,
    /// The step length used for each move (`path.len() - 1` entries).
    pub steps: Vec<f64>,
    /// Trap detections and releases, in order.
    pub events: Vec<Event>,
    /// Path metrics.
    pub metrics: Metrics,
    /// Ours: the time (s) at each path point when obstacles move (replay them with
    /// `crate::vehicle::obstacles_at`); empty, and absent from JSON, otherwise.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub times: Vec<f64>,
}

impl PlanResult {
    /// The result as compact JSON (the CLI's `--format json`).
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}

/// Validate `scenario` and run Algorithm 1 with `improvements` and the scenario's parameters.
///
/// Errors only for an invalid scenario; every planning failure is an [`Outcome`].
///
/// ```
/// use apf::{plan, Improvements, Scenario};
/// let s = Scenario::from_json(r#"{"bounds": [0,0,10,10], "start": [1,1], "goal": [9,9],
///     "obstacles": [{"center": [5,5.5], "radius": 0.5}]}"#).unwrap();
/// let r = plan(&s, Improvements::IMPROVED).unwrap();
/// assert_eq!(r.outcome, apf::Outcome::Reached);
/// ```
pub fn plan(scenario: &Scenario, improvements: Improvements) -> Result<PlanResult, Error> {
    // Ours: a footprint, a sensor, a turning limit or moving obstacles go through the vehicle.
    if scenario.params.robot_radius > 0.0
        || crate::vehicle::active(&scenario.params, &scenario.velocities)
    {
        return crate::planners::Context::new(scenario)?.run_toggles(improvements);
    }
    scenario.validate()?;
    let obstacles = ObstacleSet::new(&scenario.obstacles, scenario.params.rho0);
    Ok(plan_in(
        scenario.start,
        scenario.goal,
        &scenario.bounds_rect(),
        &obstacles,
        &scenario.params,
        improvements,
    ))
}

pub(crate) struct Escape {
    subgoal: DVec2,
    trap_point: DVec2,
    since: usize,
}

/// Algorithm 1 on already validated inputs; `obstacles` must be indexed with `params.rho0`.
#[must_use]
pub fn plan_in(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    params: &Params,
    improvements: Improvements,
) -> PlanResult {
    let clock = web_time::Instant::now();
    let run = plan_loop(
        start,
        goal,
        bounds,
        params,
        improvements,
        &mut Static(obstacles),
    );
    run.finish(improvements, goal, bounds, obstacles, params, clock)
}

/// What the loop of Algorithm 1 perceives and collides with. The paper's static, all-seeing
/// point robot is [`Static`]; ours (`crate::vehicle`) adds a sensor, moving obstacles and a
/// turning limit. Everything is generic, so the paper's run compiles to the same arithmetic.
pub(crate) trait Surroundings {
    /// The obstacles the planner uses now, from `q`.
    fn sensed(&mut self, q: DVec2) -> &ObstacleSet;
    /// The direction the vehicle can actually take toward `dir` for a step of `delta`.
    fn steer(&mut self, dir: DVec2, delta: f64) -> DVec2;
    /// Time passes by one step of length `delta`.
    fn advance(&mut self, delta: f64);
    /// The vehicle at `q` touches an obstacle (true positions, now).
    fn collides(&self, q: DVec2) -> bool;
}

/// The paper's world: every obstacle known, nothing moves, the robot turns on the spot.
pub(crate) struct Static<'a>(pub(crate) &'a ObstacleSet);

impl Surroundings for Static<'_> {
    #[inline]
    fn sensed(&mut self, _q: DVec2) -> &ObstacleSet {
        self.0
    }
    #[inline]
    fn steer(&mut self, dir: DVec2, _delta: f64) -> DVec2 {
        dir
    }
    #[inline]
    fn advance(&mut self, _delta: f64) {}
    #[inline]
    fn collides(&self, q: DVec2) -> bool {
        self.0.nearest_distance_capped(q) <= 0.0
    }
}

/// Algorithm 1 in `world` (see [`Surroundings`]); the caller computes the metrics.
pub(crate) fn plan_loop<W: Surroundings>(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    params: &Params,
    improvements: Improvements,
    world: &mut W,
) -> Run {
    let kind = FieldKind::from_toggle(improvements.field);
    let mut q = start;
    let mut path = vec![start];
    let mut steps = Vec::new();
    let mut events = Vec::new();
    let mut target = goal;
    let mut escape: Option<Escape> = None;
    // Detection looks back `trap_window` steps from here; reset after every trap/release.
    let mut window_origin = 0usize;
    let mut traps: Vec<(DVec2, Side)> = Vec::new();
    let mut outcome = Outcome::MaxIterations;

    for _ in 0..params.max_iterations {
        if (q - goal).length() <= params.goal_tolerance {
            outcome = Outcome::Reached;
            break;
        }
        let step_no = path.len() - 1;

        // (2a) Release: Algorithm 1 lines 5-6, plus the escape budget.
        if let Some(e) = &escape {
            let reason = if (q - e.subgoal).length() <= params.goal_tolerance {
                Some(ReleaseReason::SubgoalReached)
            } else if (q - e.trap_point).length() >= params.subgoal_distance {
                Some(ReleaseReason::LeftTrapRegion)
            } else if step_no - e.since >= params.max_escape_steps {
                Some(ReleaseReason::EscapeTimeout)
            } else {
                None
            };
            if let Some(reason) = reason {
                events.push(Event::Release {
                    step: step_no,
                    point: q,
                    reason,
                });
                escape = None;
                target = goal;
                window_origin = step_no;
            }
        }

        let obstacles = world.sensed(q);
        // (2b) Trap detection, Eq. (9), read as net displacement over the window.
        let k = params.trap_window;
        if step_no >= window_origin + k && (q - path[step_no - k]).length() < params.trap_threshold
        {
            let f = force_breakdown(q, target, obstacles, params, kind).total;
            let (subgoal, side, blocked) =
                place_subgoal(q, f, target, bounds, obstacles, params, &traps);
            window_origin = step_no;
            // With sub-goals off the robot stays stuck and Eq. (9) fires every K steps; report
            // a diagnostic trap only where none was reported within trap_threshold.
            let repeat = !improvements.subgoal
                && traps
                    .iter()
                    .any(|(p, _)| (*p - q).length() < params.trap_threshold);
            if !repeat {
                traps.push((q, side));
            }
            if improvements.subgoal {
                if escape.is_some() {
                    events.push(Event::Release {
                        step: step_no,
                        point: q,
                        reason: ReleaseReason::Retrapped,
                    });
                }
                escape = Some(Escape {
                    subgoal,
                    trap_point: q,
                    since: step_no,
                });
                target = subgoal;
            }
            if !repeat {
                events.push(Event::Trap {
                    step: step_no,
                    point: q,
                    subgoal,
                    side,
                    blocked,
                    escape: improvements.subgoal,
                });
            }
        }

        // (3) Resultant force toward the current target (Algorithm 1 lines 8-10).
        let f = force_breakdown(q, target, obstacles, params, kind).total;
        let Some(dir) = unit_direction(f) else {
            outcome = Outcome::Stalled;
            break;
        };

        // (4) Step size: Eq. (11) or the fixed step.
        let delta = if improvements.adaptive {
            let rho_min = obstacles.nearest_distance_capped(q).max(0.0);
            params.step_min + (params.step_max - params.step_min) * (rho_min / params.rho0).min(1.0)
        } else {
            params.step_fixed
        };

        // (5) Move along the unit force (as far as the vehicle can turn toward it).
        let dir = world.steer(dir, delta);
        q += dir * delta;
        path.push(q);
        steps.push(delta);
        world.advance(delta);

        // (6) Collision: on or inside an obstacle's disc.
        if world.collides(q) {
            outcome = Outcome::Collision;
            break;
        }
    }
    Run {
        outcome,
        path,
        steps,
        events,
    }
}

/// What a planning loop produced, before its metrics (shared by the paper's loop and ours).
pub(crate) struct Run {
    pub(crate) outcome: Outcome,
    pub(crate) path: Vec<DVec2>,
    pub(crate) steps: Vec<f64>,
    pub(crate) events: Vec<Event>,
}

impl Run {
    /// The result: a budget that ran out within `goal_tolerance` counts as reached, and the
    /// metrics (time measured from `clock`).
    pub(crate) fn finish(
        mut self,
        improvements: Improvements,
        goal: DVec2,
        bounds: &Bounds,
        obstacles: &ObstacleSet,
        params: &Params,
        clock: web_time::Instant,
    ) -> PlanResult {
        let end = self.path.last().copied().unwrap_or(goal);
        if self.outcome == Outcome::MaxIterations && (end - goal).length() <= params.goal_tolerance
        {
            self.outcome = Outcome::Reached;
        }
        let time_ms = clock.elapsed().as_secs_f64() * 1e3;
        let metrics = Metrics::of_path(
            &self.path,
            obstacles,
            bounds,
            goal,
            self.outcome == Outcome::Reached,
            time_ms,
        );
        PlanResult {
            planner: improvements.label(),
            improvements,
            outcome: self.outcome,
            path: self.path,
            steps: self.steps,
            events: self.events,
            metrics,
            times: Vec::new(),
        }
    }
}

/// The unit vector along `f`, or `None` when `|f| < ZERO_FORCE` or `f` is NaN.
///
/// Right next to an obstacle surface the force can overflow to infinity; its direction is
/// still well defined and is recovered by rescaling (or, for infinite components, their signs).
#[must_use]
pub fn unit_direction(f: DVec2) -> Option<DVec2> {
    if f.is_nan() {
        return None;
    }
    let norm = f.length();
    if norm.is_finite() {
        return (norm >= ZERO_FORCE).then(|| f / norm);
    }
    let scaled = if f.is_finite() {
        f / f.abs().max_element()
    } else {
        DVec2::new(
            if f.x.is_infinite() { f.x.signum() } else { 0.0 },
            if f.y.is_infinite() { f.y.signum() } else { 0.0 },
        )
    };
    Some(scaled.normalize())
}

/// How far a ray from `from` along unit `dir` runs, up to `len`, before it touches an obstacle
/// or leaves the bounds.
fn free_length(from: DVec2, dir: DVec2, len: f64, bounds: &Bounds, obstacles: &ObstacleSet) -> f64 {
    let to = from + dir * len;
    let mut free = len;
    obstacles.for_each_near_segment(from, to, |o| {
        if let Some(s) = segment_circle_entry(from, to, o) {
            free = free.min(s);
        }
    });
    // Distance to the bounds along the ray (from is inside or on them while planning).
    for (p, d, lo, hi) in [
        (from.x, dir.x, bounds.min.x, bounds.max.x),
        (from.y, dir.y, bounds.min.y, bounds.max.y),
    ] {
        if d > 0.0 {
            free = free.min(((hi - p) / d).max(0.0));
        } else if d < 0.0 {
            free = free.min(((lo - p) / d).max(0.0));
        }
    }
    free
}

/// Eq. (10): the sub-goal `q_trap + d_sub * g_perp` and the side chosen.
///
/// `g` is the unit resultant force at the trap point (the direction to `target` where the force
/// vanishes). Clockwise first, as the paper says; a side is *blocked* when the segment to its
/// sub-goal touches an obstacle or leaves the bounds. Two rules of ours make the choice
/// deterministic where the paper is silent: when both sides are blocked the side with the
/// longer free run is taken (clockwise on a tie); when an earlier trap lies within `rho0` of
/// this one, the side it used is tried last, so a robot falling back into the same trap tries
/// the other way around.
pub(crate) fn place_subgoal(
    q: DVec2,
    force: DVec2,
    target: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    params: &Params,
    traps: &[(DVec2, Side)],
) -> (DVec2, Side, [bool; 2]) {
    let g = unit_direction(force).unwrap_or_else(|| (target - q).normalize_or(DVec2::X));
    let cw = DVec2::new(g.y, -g.x);
    let ccw = -cw;
    let d = params.subgoal_distance;
    let free_cw = free_length(q, cw, d, bounds, obstacles);
    let free_ccw = free_length(q, ccw, d, bounds, obstacles);
    let blocked = [free_cw < d, free_ccw < d];
    let mut order = [Side::Clockwise, Side::Counterclockwise];
    if let Some((_, used)) = traps
        .iter()
        .rev()
        .find(|(p, _)| (*p - q).length() <= params.rho0)
    {
        if *used == Side::Clockwise {
            order.swap(0, 1);
        }
    }
    let is_blocked = |s: Side| match s {
        Side::Clockwise => blocked[0],
        Side::Counterclockwise => blocked[1],
    };
    let side = if !is_blocked(order[0]) {
        order[0]
    } else if !is_blocked(order[1]) {
        order[1]
    } else if free_ccw > free_cw {
        Side::Counterclockwise
    } else {
        Side::Clockwise
    };
    let dir = match side {
        Side::Clockwise => cw,
        Side::Counterclockwise => ccw,
    };
    (q + dir * d, side, blocked)
}
