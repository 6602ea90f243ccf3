//! Ours: the vehicle in the loop (the paper's section 5.1 lists vehicle dimensions, kinematic
//! constraints, sensor limits and dynamic obstacles; section 5.2 names dynamic scenes and
//! LiDAR as future work). All of it is off by default, so the paper's runs never come here.
//!
//! - [`Vehicle`]: the [`Surroundings`] of a vehicle: what it senses (`sensor_range`, LiDAR),
//!   how it turns (`min_turn_radius`), how time moves the discs (obstacle `velocity`,
//!   `robot_speed`); the discs it meets are the scene's, grown by its footprint where they are
//!   ([`crate::world::footprint_at`]).
//! - [`Drive`]: a scene as the vehicle drives it.
//! - [`judge_over_time`] / [`replay_over_time`]: clearance and segment checks against the
//!   discs where they were at each point's time.
//! - [`active`]: whether any vehicle feature is on.

use glam::DVec2;

use crate::geometry::{distance_point_circle, Bounds, Obstacle};
use crate::metrics::{Metrics, TOUCH_TOLERANCE};
use crate::params::Params;
use crate::scenario::Trajectory;
use crate::sim::{PlanResult, Surroundings};
use crate::spatial::ObstacleSet;
use crate::world::{in_range, laser_scan, lidar_scan, Motion, Scan};

/// Whether any vehicle feature is on for `params` and these velocities (else the paper's
/// static loop runs unchanged).
#[must_use]
pub fn active(params: &Params, velocities: &[DVec2]) -> bool {
    active_with(
        params,
        Motion {
            velocities,
            trajectories: &[],
        },
    )
}

/// [`active`] for any motion (velocities and keyframed trajectories).
#[must_use]
pub fn active_with(params: &Params, motion: Motion<'_>) -> bool {
    params.min_turn_radius > 0.0
        || params.max_turn_rate > 0.0
        || params.sensor_range.is_finite()
        || params.lidar_beams > 0
        || motion.moving()
}

/// The loop's world with the vehicle: what it senses, how it turns, how time moves the discs.
pub struct Vehicle<'a> {
    /// The scene's discs at time 0, as the scene gives them (not inflated).
    base: &'a [Obstacle],
    motion: Motion<'a>,
    bounds: Bounds,
    params: &'a Params,
    time: f64,
    step: u64,
    /// The current heading when the turning limit is on.
    heading: Option<DVec2>,
    /// Where the vehicle faces (radians): its last step's direction (the laser's frame).
    facing: f64,
    /// The time (s) the turn of the step just steered takes at `max_turn_rate`.
    turning: f64,
    /// The last scan of the physical laser (`lidar_grid > 0`) and the step it was taken at.
    scan: Option<Scan>,
    scanned_at: Option<u64>,
    /// The true discs now.
    truth: ObstacleSet,
    /// What the planner uses now (rebuilt per step when sensing is limited).
    view: Option<ObstacleSet>,
    /// Time (s) at each path point.
    pub times: Vec<f64>,
}

impl<'a> Vehicle<'a> {
    /// A vehicle at `start` (heading `start_heading`, default toward `goal`) among `base` (the
    /// scene's true discs at time 0) moving with `velocities`; `inflated` is `base` grown by the
    /// footprint, indexed with reach rho0 (the discs as the planner meets them at time 0).
    #[must_use]
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        base: &'a [Obstacle],
        inflated: &ObstacleSet,
        motion: Motion<'a>,
        bounds: Bounds,
        params: &'a Params,
        start: DVec2,
        goal: DVec2,
        start_heading: Option<f64>,
    ) -> Self {
        let heading = (params.min_turn_radius > 0.0).then(|| match start_heading {
            Some(h) => DVec2::new(h.cos(), h.sin()),
            None => (goal - start).try_normalize().unwrap_or(DVec2::X),
        });
        let facing = crate::world::initial_facing(start_heading, start, goal);
        Self {
            base,
            motion,
            bounds,
            params,
            time: 0.0,
            step: 0,
            heading,
            facing,
            turning: 0.0,
            scan: None,
            scanned_at: None,
            truth: inflated.clone(),
            view: None,
            times: vec![0.0],
        }
    }

    /// Whether any disc moves.
    #[must_use]
    pub fn moving(&self) -> bool {
        self.motion.moving()
    }

    /// The direction the vehicle can take toward `dir` for a step of `delta` under the turning
    /// limit (`dir` itself without one).
    fn turn_toward(&mut self, dir: DVec2, delta: f64) -> DVec2 {
        let Some(h) = self.heading else {
            return dir;
        };
        let max = delta / self.params.min_turn_radius;
        let turn = h.perp_dot(dir).atan2(h.dot(dir));
        let next = if turn.abs() <= max {
            dir
        } else {
            DVec2::from_angle(max.copysign(turn)).rotate(h).normalize()
        };
        self.heading = Some(next);
        next
    }

    /// Take the time (s) of each path point out of the vehicle.
    pub fn take_times(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.times)
    }
}

impl Surroundings for Vehicle<'_> {
    fn sensed_scan(&mut self, q: DVec2) -> (&ObstacleSet, Option<&Scan>) {
        let p = self.params;
        if p.lidar_beams > 0 && p.lidar_grid > 0.0 {
            // No time passed since the last scan (the policy decided again): the same view,
            // and no new scan to map.
            let fresh = self.scanned_at != Some(self.step) || self.view.is_none();
            if fresh {
                self.scanned_at = Some(self.step);
                // The physical laser: true surfaces (the scene's obstacles where they are
                // now), from its mount, over its field of view; the paper's planners meet each
                // hit grown by the footprint.
                let now = self.motion.discs_at(self.base, &self.bounds, self.time);
                let scan = laser_scan(q, self.facing, &now, p, self.step);
                let points: Vec<Obstacle> = scan
                    .hits()
                    .into_iter()
                    .map(|c| Obstacle::disc(c, p.robot_radius))
                    .collect();
                self.view = Some(ObstacleSet::new(&points, p.rho0));
                self.scan = Some(scan);
            }
            let view = match &self.view {
                Some(v) => v,
                None => &self.truth,
            };
            return (view, if fresh { self.scan.as_ref() } else { None });
        }
        (self.sensed(q), None)
    }

    fn sensed(&mut self, q: DVec2) -> &ObstacleSet {
        let p = self.params;
        if p.lidar_beams > 0 {
            // A narrower view, a mount off the centre or a shortest range: the same beams as
            // the physical laser's, on the footprint-grown discs of this mode.
            let hits = if p.lidar_shaped() {
                laser_scan(q, self.facing, self.truth.all(), p, self.step).hits()
            } else {
                lidar_scan(q, self.truth.all(), p, self.step)
            };
            let points: Vec<Obstacle> = hits.into_iter().map(|c| Obstacle::disc(c, 0.0)).collect();
            return self.view.insert(ObstacleSet::new(&points, p.rho0));
        }
        if p.sensor_range.is_finite() {
            let seen = in_range(q, self.truth.all(), p.sensor_range);
            return self.view.insert(ObstacleSet::new(&seen, p.rho0));
        }
        &self.truth
    }

    fn steer(&mut self, dir: DVec2, delta: f64) -> DVec2 {
        let taken = self.turn_toward(dir, delta);
        if taken != DVec2::ZERO {
            let a = libm::atan2(taken.y, taken.x);
            if self.params.max_turn_rate > 0.0 {
                let turn = (a - self.facing + std::f64::consts::PI)
                    .rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
                self.turning = turn.abs() / self.params.max_turn_rate;
            }
            self.facing = a;
        }
        taken
    }

    fn advance(&mut self, delta: f64) {
        self.wait(delta / self.params.robot_speed);
    }

    fn wait(&mut self, seconds: f64) {
        // A step's turn at `max_turn_rate` may take longer than its drive (0 without a limit).
        let seconds = seconds.max(std::mem::take(&mut self.turning));
        self.time += seconds;
        self.step += 1;
        self.times.push(self.time);
        if self.moving() {
            // Every disc moves as the scene says (its own radius decides where it
            // bounces); the footprint is added to the positions afterwards.
            let now = self
                .motion
                .footprint_at(self.base, &self.bounds, self.time, self.params);
            self.truth = ObstacleSet::new(&now, self.params.rho0);
        }
    }

    fn collides(&self, q: DVec2) -> bool {
        self.truth.touches(q)
    }
}

/// The scene as the paper loop's vehicle runs it.
pub struct Drive<'a> {
    /// Start.
    pub start: DVec2,
    /// Goal.
    pub goal: DVec2,
    /// Bounds.
    pub bounds: Bounds,
    /// The scene's true discs at time 0 (positions over time come from these).
    pub discs: &'a [Obstacle],
    /// The discs at time 0, inflated by `robot_radius`.
    pub obstacles: &'a ObstacleSet,
    /// One velocity per disc, or empty.
    pub velocities: &'a [DVec2],
    /// One keyframed trajectory per disc, or empty.
    pub trajectories: &'a [Option<Trajectory>],
    /// The start heading (radians), default toward the goal.
    pub start_heading: Option<f64>,
    /// Parameters.
    pub params: &'a Params,
}

impl<'a> Drive<'a> {
    /// How its discs move.
    #[must_use]
    pub fn motion(&self) -> Motion<'a> {
        Motion {
            velocities: self.velocities,
            trajectories: self.trajectories,
        }
    }
}

/// A path planned on the discs at time 0 (RRT, the shortest path: global planners that do not
/// know about motion), driven at `robot_speed` through the moving scene: the result gets each
/// point's time and its clearance and segment checks over time, so a static plan that a moving
/// disc would hit is no strict success.
pub fn replay_over_time(result: &mut PlanResult, d: &Drive<'_>) {
    if !d.motion().moving() {
        return;
    }
    let mut t = 0.0;
    let mut times = vec![0.0];
    for w in result.path.windows(2) {
        t += (w[1] - w[0]).length() / d.params.robot_speed;
        times.push(t);
    }
    judge_over_time(&mut result.metrics, &result.path, &times, d);
    result.times = times;
}

/// Longest stretch of time (s) the judge treats as a straight motion of both the vehicle and a
/// disc (a bounce inside it is the only thing it may miss).
pub const JUDGE_PIECE: f64 = 0.05;

/// The closest distance between a vehicle moving straight from `a` to `b` and a disc centre
/// moving straight from `c0` to `c1` over the same interval (their relative motion).
fn closest_relative(a: DVec2, b: DVec2, c0: DVec2, c1: DVec2) -> f64 {
    let r0 = a - c0;
    let w = (b - a) - (c1 - c0);
    let u = if w == DVec2::ZERO {
        0.0
    } else {
        (-r0.dot(w) / w.length_squared()).clamp(0.0, 1.0)
    };
    (r0 + w * u).length()
}

/// Clearance and segment checks of `path` (point `k` at `times[k]`) against the discs where
/// they are *at every instant*: each step is cut into pieces of at most [`JUDGE_PIECE`] s, in
/// which the vehicle and every disc move straight (the disc's ends exactly where the scene puts
/// it), and the closest approach within each piece is found in closed form. `min_clearance` is
/// the smallest over time, `segments_clear` says no step entered a disc between its ends
/// either, `strict_success` follows.
pub fn judge_over_time(m: &mut Metrics, path: &[DVec2], times: &[f64], d: &Drive<'_>) {
    if d.discs.is_empty() {
        return;
    }
    let motion = d.motion();
    let at = |t: f64| motion.footprint_at(d.discs, &d.bounds, t, d.params);
    let time = |k: usize| times[k.min(times.len() - 1)];
    let mut clearance = f64::INFINITY;
    let mut clear = true;
    let mut prev = at(time(0));
    if let Some(q) = path.first() {
        for o in &prev {
            clearance = clearance.min(distance_point_circle(*q, o));
        }
    }
    for k in 1..path.len() {
        let (a, b) = (path[k - 1], path[k]);
        let (t0, t1) = (time(k - 1), time(k));
        let pieces = (((t1 - t0) / JUDGE_PIECE).ceil() as usize).clamp(1, 64);
        for piece in 1..=pieces {
            let s = piece as f64 / pieces as f64;
            let s0 = (piece - 1) as f64 / pieces as f64;
            let now = at(t0 + (t1 - t0) * s);
            let (p0, p1) = (a.lerp(b, s0), a.lerp(b, s));
            let (ta, tb) = (t0 + (t1 - t0) * s0, t0 + (t1 - t0) * s);
            for (i, (o0, o1)) in prev.iter().zip(&now).enumerate() {
                if let Some((tw, before, after)) = motion.jump(i, ta, tb) {
                    // A loop that teleports back to its start: the disc's two ends of the
                    // piece, each against where the vehicle is then (not a sweep across).
                    let f = if tb > ta { (tw - ta) / (tb - ta) } else { 1.0 };
                    let pw = p0.lerp(p1, f);
                    for (a, b, c0, c1) in [(p0, pw, o0.center, before), (pw, p1, after, o1.center)]
                    {
                        let closest = closest_relative(a, b, c0, c1);
                        clearance = clearance.min(closest - o1.radius);
                        if closest < o1.radius - TOUCH_TOLERANCE {
                            clear = false;
                        }
                    }
                    continue;
                }
                if !o1.is_disc() {
                    // A shape moves by translation: the vehicle's motion relative to it, as a
                    // segment against the shape where it is at the piece's end.
                    let a = p0 + (o1.center - o0.center);
                    clearance =
                        clearance.min(crate::geometry::closest_obstacle_distance(a, p1, o1));
                    if crate::geometry::segment_enters(a, p1, o1, TOUCH_TOLERANCE) {
                        clear = false;
                    }
                    continue;
                }
                let closest = closest_relative(p0, p1, o0.center, o1.center);
                clearance = clearance.min(closest - o1.radius);
                if closest < o1.radius - TOUCH_TOLERANCE {
                    clear = false;
                }
            }
            prev = now;
        }
    }
    m.min_clearance = Some(clearance);
    m.segments_clear = clear;
    m.strict_success = m.success && m.inside_bounds && clear;
}
