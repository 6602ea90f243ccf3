//! What a simulation produced: the result types every planner returns.
//!
//! - [`PlanResult`]: outcome, path, step sizes, [`Event`]s, [`Metrics`] and (moving scenes)
//!   times; its JSON form is the CLI's output contract.
//! - [`Outcome`], [`Event`] and the enums they carry.
//! - `Run::finish`: the metrics of a finished loop (shared by every APF policy).

use glam::DVec2;
use serde::Serialize;

use crate::geometry::Bounds;
use crate::metrics::Metrics;
use crate::params::{Params, Toggles};
use crate::spatial::ObstacleSet;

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
    /// Ours (`follow`): a local minimum recurred near an earlier one, so the vehicle planned a
    /// way to the goal over every disc it has sensed so far (unseen space assumed free) and
    /// now heads along it; also when such a plan ran into newly sensed discs.
    Replan {
        /// Steps taken.
        step: usize,
        /// Where the robot was.
        point: DVec2,
        /// How many discs the vehicle remembered.
        remembered: usize,
        /// Length (m) of the planned way.
        length: f64,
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
    /// Ours: the follow ran longer than the straight line from its start to the goal, and a
    /// way over the remembered discs was found (a [`Event::Replan`] follows).
    Replanned,
}

/// The result of one planning run; serialises to the CLI's JSON shape.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanResult {
    /// `traditional`, `improved`, a `+`-joined list of the toggles on, or `rrt`.
    pub planner: String,
    /// The toggles used (all false for RRT).
    pub improvements: Toggles,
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

/// What a planning loop produced, before its metrics (shared by the paper's loop and ours).
#[derive(Debug, Clone)]
pub struct Run {
    /// How the loop ended.
    pub outcome: Outcome,
    /// The points visited, start first.
    pub path: Vec<DVec2>,
    /// The step size of each move.
    pub steps: Vec<f64>,
    /// What happened on the way (traps, sub-goals, escapes).
    pub events: Vec<Event>,
}

impl Run {
    /// The result: a budget that ran out within `goal_tolerance` counts as reached, and the
    /// metrics (time measured from `clock`).
    pub fn finish(
        mut self,
        improvements: Toggles,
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
