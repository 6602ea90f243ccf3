//! The APF planner of Algorithm 1 with the paper's three improvements as independent toggles,
//! as a [`Policy`] of the simulation loop ([`crate::sim::simulate`]).
//!
//! - [`plan_in`]: Algorithm 1 on pre-indexed obstacles (repeated runs, the wasm handle); the
//!   scenario-level entry point is [`crate::planners::plan`] (re-exported as `apf::plan`).
//! - [`plan_vehicle`]: ours, Algorithm 1 with the vehicle (sensor, turning limit, moving discs).
//! - [`PlanResult`], [`Outcome`], [`Event`]: the results (defined in [`crate::sim::result`]);
//!   the JSON form is the CLI's output contract.
//!
//! One iteration (DESIGN.md section 2): (1) stop as `reached` within `goal_tolerance` (the
//! loop); (2) sub-goal release, then trap check (Eq. 9, net displacement over `trap_window`
//! steps); (3) resultant force, `stalled` below 1e-12; (4) step from Eq. (11) or `step_fixed`;
//! (5) move along the unit force (the loop); (6) `collision` when the new point is on or in an
//! obstacle (the loop).

use glam::DVec2;

use crate::field::{force_breakdown, FieldKind};
use crate::geometry::{max_num, min_num, segment_circle_entry, Bounds};
use crate::params::{Params, Toggles};
pub use crate::sim::result::{
    Event, FollowEndReason, Hand, Outcome, PlanResult, ReleaseReason, Side,
};
use crate::sim::vehicle::{judge_over_time, Drive, Vehicle};
use crate::sim::{simulate, Decision, Policy, Static};
use crate::spatial::ObstacleSet;

/// Below this magnitude the resultant force counts as zero (the robot is `stalled`).
pub const ZERO_FORCE: f64 = 1e-12;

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
    improvements: Toggles,
) -> PlanResult {
    let clock = web_time::Instant::now();
    let mut policy = Algorithm1::new(goal, bounds, params, improvements);
    let run = simulate(
        start,
        goal,
        params.goal_tolerance,
        params.max_iterations,
        &mut policy,
        &mut Static(obstacles),
    );
    run.finish(improvements, goal, bounds, obstacles, params, clock)
}

/// Ours: Algorithm 1 with the vehicle: sensing, turning limit and moving discs. With moving
/// discs, clearance is the smallest over time (each path point against the discs at its
/// moment, [`judge_over_time`]); the result carries the time of every point.
#[must_use]
pub fn plan_vehicle(d: &Drive<'_>, improvements: Toggles) -> PlanResult {
    let clock = web_time::Instant::now();
    let mut world = Vehicle::new(
        d.discs,
        d.obstacles,
        d.motion(),
        d.bounds,
        d.params,
        d.start,
        d.goal,
        d.start_heading,
    );
    let mut policy = Algorithm1::new(d.goal, &d.bounds, d.params, improvements);
    let run = simulate(
        d.start,
        d.goal,
        d.params.goal_tolerance,
        d.params.max_iterations,
        &mut policy,
        &mut world,
    );
    let times = world.take_times();
    let moving = world.moving();
    let mut result = run.finish(
        improvements,
        d.goal,
        &d.bounds,
        d.obstacles,
        d.params,
        clock,
    );
    if moving {
        judge_over_time(&mut result.metrics, &result.path, &times, d);
        result.times = times;
    } else if d.params.max_turn_rate > 0.0 {
        // Time is no longer length / speed: the turns take their own.
        result.times = times;
    }
    result
}

/// The decision rule of Algorithm 1 (lines 4-13), with the paper's three toggles.
struct Algorithm1<'a> {
    goal: DVec2,
    bounds: &'a Bounds,
    params: &'a Params,
    improvements: Toggles,
    kind: FieldKind,
    target: DVec2,
    escape: Option<Escape>,
    /// Detection looks back `trap_window` steps from here; reset after every trap/release.
    window_origin: usize,
    traps: Vec<(DVec2, Side)>,
}

impl<'a> Algorithm1<'a> {
    fn new(goal: DVec2, bounds: &'a Bounds, params: &'a Params, improvements: Toggles) -> Self {
        Self {
            goal,
            bounds,
            params,
            improvements,
            kind: FieldKind::from_toggle(improvements.field),
            target: goal,
            escape: None,
            window_origin: 0,
            traps: Vec::new(),
        }
    }
}

impl Algorithm1<'_> {
    /// (2a) Release the sub-goal: Algorithm 1 lines 5-6, plus the escape budget.
    fn release(&mut self, q: DVec2, step_no: usize, events: &mut Vec<Event>) {
        let params = self.params;
        if let Some(e) = &self.escape {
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
                self.escape = None;
                self.target = self.goal;
                self.window_origin = step_no;
            }
        }
    }

    /// (2b) Trap detection, Eq. (9), read as net displacement over the window; with sub-goals
    /// on, a trap places one (Eq. 10) and the target becomes it.
    fn detect_trap(
        &mut self,
        q: DVec2,
        path: &[DVec2],
        obstacles: &ObstacleSet,
        events: &mut Vec<Event>,
    ) {
        let params = self.params;
        let step_no = path.len() - 1;
        let k = params.trap_window;
        if step_no >= self.window_origin + k
            && (q - path[step_no - k]).length() < params.trap_threshold
        {
            let f = force_breakdown(q, self.target, obstacles, params, self.kind).total;
            let (subgoal, side, blocked) = place_subgoal(
                q,
                f,
                self.target,
                self.bounds,
                obstacles,
                params,
                &self.traps,
            );
            self.window_origin = step_no;
            // With sub-goals off the robot stays stuck and Eq. (9) fires every K steps; report
            // a diagnostic trap only where none was reported within trap_threshold.
            let repeat = !self.improvements.subgoal
                && self
                    .traps
                    .iter()
                    .any(|(p, _)| (*p - q).length() < params.trap_threshold);
            if !repeat {
                self.traps.push((q, side));
            }
            if self.improvements.subgoal {
                if self.escape.is_some() {
                    events.push(Event::Release {
                        step: step_no,
                        point: q,
                        reason: ReleaseReason::Retrapped,
                    });
                }
                self.escape = Some(Escape {
                    subgoal,
                    trap_point: q,
                    since: step_no,
                });
                self.target = subgoal;
            }
            if !repeat {
                events.push(Event::Trap {
                    step: step_no,
                    point: q,
                    subgoal,
                    side,
                    blocked,
                    escape: self.improvements.subgoal,
                });
            }
        }
    }

    /// (4) Step size: Eq. (11) or the fixed step.
    fn step_size(&self, q: DVec2, obstacles: &ObstacleSet) -> f64 {
        let params = self.params;
        if self.improvements.adaptive {
            let rho_min = max_num(obstacles.nearest_distance_capped(q), 0.0);
            params.step_min
                + (params.step_max - params.step_min) * min_num(rho_min / params.rho0, 1.0)
        } else {
            params.step_fixed
        }
    }
}

impl Policy for Algorithm1<'_> {
    #[inline]
    fn decide(
        &mut self,
        q: DVec2,
        path: &[DVec2],
        obstacles: &ObstacleSet,
        events: &mut Vec<Event>,
    ) -> Decision {
        self.release(q, path.len() - 1, events);
        self.detect_trap(q, path, obstacles, events);
        // (3) Resultant force toward the current target (Algorithm 1 lines 8-10).
        let f = force_breakdown(q, self.target, obstacles, self.params, self.kind).total;
        let Some(dir) = unit_direction(f) else {
            return Decision::Stop(Outcome::Stalled);
        };
        let delta = self.step_size(q, obstacles);
        Decision::Move { dir, delta }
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
            free = min_num(free, s);
        }
    });
    // Distance to the bounds along the ray (from is inside or on them while planning).
    for (p, d, lo, hi) in [
        (from.x, dir.x, bounds.min.x, bounds.max.x),
        (from.y, dir.y, bounds.min.y, bounds.max.y),
    ] {
        if d > 0.0 {
            free = min_num(free, max_num((hi - p) / d, 0.0));
        } else if d < 0.0 {
            free = min_num(free, max_num((lo - p) / d, 0.0));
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
