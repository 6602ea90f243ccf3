//! The simulation loop: the layer under every local planner (DESIGN.md section 1, "a plan is
//! a simulation loop"). It sits on the world model ([`crate::world`]) and below
//! [`crate::planners`]; a planner supplies only its decision.
//!
//! - [`simulate`]: one run. Each iteration: stop as `reached` within the goal tolerance;
//!   *sense* ([`Surroundings::sensed`]); *decide* ([`Policy::decide`]); *move* with the
//!   vehicle's kinematics ([`Surroundings::steer`], [`Surroundings::advance`]); *judge* the new
//!   pose ([`Surroundings::collides`]). The loop owns the path, the steps and the events.
//! - [`Static`]: the paper's world (everything known, nothing moves, turns on the spot).
//! - [`vehicle`]: ours, the world with a vehicle: a sensor, a turning limit, moving discs and
//!   the judge over time.
//! - [`result`]: what a run produces ([`PlanResult`], [`Outcome`], [`Event`]).
//!
//! Everything is generic, so with every vehicle feature off a policy compiles to the same
//! arithmetic as a hand-written loop (the golden files check the paper's paths bit for bit).

pub mod result;
pub mod vehicle;

use glam::DVec2;

use crate::spatial::ObstacleSet;
use crate::world::Scan;
pub use result::{Event, FollowEndReason, Hand, Outcome, PlanResult, ReleaseReason, Run, Side};

/// What the loop perceives and collides with.
pub trait Surroundings {
    /// The obstacles the planner may use now, from `q` (what its sensor returns).
    fn sensed(&mut self, q: DVec2) -> &ObstacleSet;
    /// [`Self::sensed`] and, when the vehicle carries the physical laser (ours),
    /// the scan it took: the policy builds its own map from it ([`Policy::scanned`]).
    #[inline]
    fn sensed_scan(&mut self, q: DVec2) -> (&ObstacleSet, Option<&Scan>) {
        (self.sensed(q), None)
    }
    /// The direction the vehicle can actually take toward `dir` for a step of `delta`.
    fn steer(&mut self, dir: DVec2, delta: f64) -> DVec2;
    /// Time passes by one step of length `delta`.
    fn advance(&mut self, delta: f64);
    /// Time passes by `seconds` while the vehicle stands still (ours: the time-aware planners
    /// wait for a moving disc to pass). The paper's world has no time.
    #[inline]
    fn wait(&mut self, _seconds: f64) {}
    /// The vehicle at `q` touches an obstacle (true positions, now).
    fn collides(&self, q: DVec2) -> bool;
}

/// The paper's world: every obstacle known, nothing moves, the robot turns on the spot.
pub struct Static<'a>(pub &'a ObstacleSet);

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
        self.0.touches(q)
    }
}

/// A policy's decision for one iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Decision {
    /// Move along the unit direction `dir` by `delta` metres (the vehicle may turn less).
    Move {
        /// Unit direction wanted.
        dir: DVec2,
        /// Step length (m).
        delta: f64,
    },
    /// Nothing moves this iteration; decide again in the next (the policy changed its mode).
    Again,
    /// Ours: move `delta` metres along `dir` taking `seconds` (at least `delta / robot_speed`):
    /// the time-aware planners' slower speeds.
    Drive {
        /// Unit direction wanted.
        dir: DVec2,
        /// Step length (m).
        delta: f64,
        /// How long the step takes (s).
        seconds: f64,
    },
    /// Ours: stand still for `seconds` while the world moves on (a path point repeats, with a
    /// step of 0 m and the time advanced).
    Wait {
        /// How long (s).
        seconds: f64,
    },
    /// The run ends with this outcome.
    Stop(Outcome),
}

/// A local planner's decision rule: everything a planner supplies to [`simulate`].
pub trait Policy {
    /// The move at `q`: `path` holds every point so far (`q` is its last), `seen` what the
    /// sensor returns now; trap, release and follow events go to `events`.
    fn decide(
        &mut self,
        q: DVec2,
        path: &[DVec2],
        seen: &ObstacleSet,
        events: &mut Vec<Event>,
    ) -> Decision;

    /// The vehicle moved along `dir` (after steering) by the step decided.
    #[inline]
    fn moved(&mut self, _dir: DVec2) {}

    /// Ours: the laser's scan at `q`, before [`Self::decide`] (only when the vehicle
    /// carries the physical laser).
    #[inline]
    fn scanned(&mut self, _q: DVec2, _scan: &Scan) {}
}

/// Run `policy` in `world` from `start` until it is within `goal_tolerance` of `goal`, stops,
/// collides, or `max_iterations` iterations pass. The caller computes the metrics
/// ([`Run::finish`]).
pub fn simulate<P: Policy, W: Surroundings>(
    start: DVec2,
    goal: DVec2,
    goal_tolerance: f64,
    max_iterations: usize,
    policy: &mut P,
    world: &mut W,
) -> Run {
    let mut q = start;
    let mut path = vec![start];
    let mut steps = Vec::new();
    let mut events = Vec::new();
    let mut outcome = Outcome::MaxIterations;

    for _ in 0..max_iterations {
        if (q - goal).length() <= goal_tolerance {
            outcome = Outcome::Reached;
            break;
        }
        // Sense, decide.
        let (seen, scan) = world.sensed_scan(q);
        if let Some(scan) = scan {
            policy.scanned(q, scan);
        }
        let (dir, delta, seconds) = match policy.decide(q, &path, seen, &mut events) {
            Decision::Move { dir, delta } => (dir, delta, None),
            Decision::Drive {
                dir,
                delta,
                seconds,
            } => (dir, delta, Some(seconds)),
            Decision::Again => continue,
            Decision::Wait { seconds } => {
                path.push(q);
                steps.push(0.0);
                world.wait(seconds);
                if world.collides(q) {
                    outcome = Outcome::Collision;
                    break;
                }
                continue;
            }
            Decision::Stop(o) => {
                outcome = o;
                break;
            }
        };
        // Move, as far as the vehicle can turn toward the decision.
        let dir = world.steer(dir, delta);
        q += dir * delta;
        path.push(q);
        steps.push(delta);
        match seconds {
            None => world.advance(delta),
            Some(s) => world.wait(s),
        }
        policy.moved(dir);
        // Judge: on or inside an obstacle's disc.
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
