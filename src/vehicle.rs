//! Ours: the vehicle the paper leaves out (its section 5.1 lists vehicle dimensions, kinematic
//! constraints, sensor limits and dynamic obstacles; section 5.2 names dynamic scenes and
//! LiDAR as future work). All of it is off by default, so the paper's runs never come here.
//!
//! - Footprint (`robot_radius`): the planners work on the discs inflated by the radius
//!   ([`inflate`]), so every distance they use, and collision and clearance, is measured from
//!   the vehicle's disc.
//! - Turning limit (`min_turn_radius`, scenario `start_heading`): the direction the field
//!   gives becomes a heading command; the heading turns by at most `step / min_turn_radius`
//!   per step, so the path's curvature ([`crate::metrics::max_curvature`]) stays below
//!   `1 / min_turn_radius`.
//! - Sensing (`sensor_range`; `lidar_beams`, `lidar_noise`, `lidar_seed`): the planner uses
//!   only the discs whose surface is within range, or the hit points of a simulated LiDAR as
//!   point obstacles ([`lidar_scan`]).
//! - Moving obstacles (obstacle `velocity`, `robot_speed`): a step of length d takes
//!   `d / robot_speed` seconds; every disc moves in a straight line and bounces off the
//!   bounds ([`position_at`]); the loop replans from the positions of the moment at every
//!   step and collision is checked against them.
//!
//! [`Vehicle`] is the world the paper's loop runs in; [`plan_vehicle`] runs it and measures the
//! path against the obstacles over time.

use glam::DVec2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::geometry::{distance_point_circle, Bounds, Obstacle};
use crate::metrics::{segment_distance, Metrics, TOUCH_TOLERANCE};
use crate::params::{Improvements, Params};
use crate::planners::apf::{plan_loop, PlanResult, Surroundings};
use crate::spatial::ObstacleSet;

/// The discs grown by `r` (the vehicle's radius): planning a point among them is planning the
/// vehicle's disc among the originals (the same growth as the `inflate` ingredient's margin).
#[must_use]
pub fn inflate(obstacles: &[Obstacle], r: f64) -> Vec<Obstacle> {
    crate::planners::robust::inflated(obstacles, r)
}

/// Where a disc that starts at `o.center` with velocity `v` is at time `t`: a straight line,
/// reflected at the bounds (the disc's edge bounces off each side). On an axis where the disc
/// does not fit between the sides, or starts beyond them, it moves on unreflected.
#[must_use]
pub fn position_at(o: &Obstacle, v: DVec2, bounds: &Bounds, t: f64) -> DVec2 {
    let axis = |c: f64, v: f64, min: f64, max: f64| -> f64 {
        if v == 0.0 || t == 0.0 {
            return c;
        }
        let (lo, hi) = (min + o.radius, max - o.radius);
        let span = hi - lo;
        if span.is_nan() || span <= 0.0 || c < lo || c > hi {
            return c + v * t;
        }
        let u = (c - lo + v * t).rem_euclid(2.0 * span);
        lo + if u <= span { u } else { 2.0 * span - u }
    };
    DVec2::new(
        axis(o.center.x, v.x, bounds.min.x, bounds.max.x),
        axis(o.center.y, v.y, bounds.min.y, bounds.max.y),
    )
}

/// Every disc at time `t` (`velocities` empty: nothing moves).
#[must_use]
pub fn obstacles_at(
    obstacles: &[Obstacle],
    velocities: &[DVec2],
    bounds: &Bounds,
    t: f64,
) -> Vec<Obstacle> {
    if velocities.is_empty() {
        return obstacles.to_vec();
    }
    obstacles
        .iter()
        .zip(velocities)
        .map(|(o, v)| Obstacle {
            center: position_at(o, *v, bounds, t),
            radius: o.radius,
        })
        .collect()
}

/// The discs at time `t` as the vehicle's footprint meets them: each disc where the scene puts
/// it ([`obstacles_at`], from its own radius), then grown by `robot_radius`.
#[must_use]
pub fn footprint_at(
    discs: &[Obstacle],
    velocities: &[DVec2],
    bounds: &Bounds,
    t: f64,
    params: &Params,
) -> Vec<Obstacle> {
    let now = obstacles_at(discs, velocities, bounds, t);
    let r = params.robot_radius;
    if r > 0.0 {
        inflate(&now, r)
    } else {
        now
    }
}

/// One LiDAR scan from `q` over `discs`: `params.lidar_beams` beams evenly over 360 degrees
/// (beam 0 along +x), each reaching `sensor_range`; a beam that hits a disc returns the hit
/// distance plus Gaussian noise of `lidar_noise` (clamped to the range). Returns the hit points.
/// The noise of scan `step` comes from its own stream of the `lidar_seed` generator, so a run
/// (and any single scan of it) replays exactly.
#[must_use]
pub fn lidar_scan(q: DVec2, discs: &[Obstacle], params: &Params, step: u64) -> Vec<DVec2> {
    let range = params.sensor_range;
    let near: Vec<&Obstacle> = discs
        .iter()
        .filter(|o| distance_point_circle(q, o) <= range)
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(params.lidar_seed);
    rng.set_stream(step);
    let noise = Normal::new(0.0, params.lidar_noise).ok();
    let n = params.lidar_beams;
    let mut hits = Vec::with_capacity(n);
    for b in 0..n {
        let a = std::f64::consts::TAU * b as f64 / n as f64;
        // libm, not the platform's maths: the same beams natively and in the browser.
        let dir = DVec2::new(libm::cos(a), libm::sin(a));
        let mut best = f64::INFINITY;
        for o in &near {
            if let Some(s) = ray_circle(q, dir, o) {
                best = best.min(s);
            }
        }
        if best <= range {
            let e = match noise {
                Some(d) if params.lidar_noise > 0.0 => d.sample(&mut rng),
                _ => 0.0,
            };
            hits.push(q + dir * (best + e).clamp(0.0, range));
        }
    }
    hits
}

/// Distance along the unit ray `q + s dir` (s >= 0) to the circle `o` (0 from inside).
fn ray_circle(q: DVec2, dir: DVec2, o: &Obstacle) -> Option<f64> {
    let f = q - o.center;
    let c = f.length_squared() - o.radius * o.radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = f.dot(dir);
    let disc = b * b - c;
    if b > 0.0 || disc < 0.0 {
        return None;
    }
    Some(-b - disc.sqrt())
}

/// Whether any vehicle feature is on for `params` and these velocities (else the paper's
/// static loop runs unchanged).
#[must_use]
pub fn active(params: &Params, velocities: &[DVec2]) -> bool {
    params.min_turn_radius > 0.0
        || params.sensor_range.is_finite()
        || params.lidar_beams > 0
        || velocities.iter().any(|v| *v != DVec2::ZERO)
}

/// The loop's world with the vehicle: what it senses, how it turns, how time moves the discs.
pub struct Vehicle<'a> {
    /// The scene's discs at time 0, as the scene gives them (not inflated).
    base: &'a [Obstacle],
    velocities: &'a [DVec2],
    bounds: Bounds,
    params: &'a Params,
    time: f64,
    step: u64,
    /// The current heading when the turning limit is on.
    heading: Option<DVec2>,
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
        velocities: &'a [DVec2],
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
        Self {
            base,
            velocities,
            bounds,
            params,
            time: 0.0,
            step: 0,
            heading,
            truth: inflated.clone(),
            view: None,
            times: vec![0.0],
        }
    }

    fn moving(&self) -> bool {
        self.velocities.iter().any(|v| *v != DVec2::ZERO)
    }
}

impl Surroundings for Vehicle<'_> {
    fn sensed(&mut self, q: DVec2) -> &ObstacleSet {
        let p = self.params;
        if p.lidar_beams > 0 {
            let hits = lidar_scan(q, self.truth.all(), p, self.step);
            let points: Vec<Obstacle> = hits
                .into_iter()
                .map(|c| Obstacle {
                    center: c,
                    radius: 0.0,
                })
                .collect();
            return self.view.insert(ObstacleSet::new(&points, p.rho0));
        }
        if p.sensor_range.is_finite() {
            let seen: Vec<Obstacle> = self
                .truth
                .all()
                .iter()
                .filter(|o| distance_point_circle(q, o) <= p.sensor_range)
                .copied()
                .collect();
            return self.view.insert(ObstacleSet::new(&seen, p.rho0));
        }
        &self.truth
    }

    fn steer(&mut self, dir: DVec2, delta: f64) -> DVec2 {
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

    fn advance(&mut self, delta: f64) {
        self.time += delta / self.params.robot_speed;
        self.step += 1;
        self.times.push(self.time);
        if self.moving() {
            // Issue 21: every disc moves as the scene says (its own radius decides where it
            // bounces); the footprint is added to the positions afterwards.
            let now = footprint_at(self.base, self.velocities, &self.bounds, self.time, self.params);
            self.truth = ObstacleSet::new(&now, self.params.rho0);
        }
    }

    fn collides(&self, q: DVec2) -> bool {
        self.truth.nearest_distance_capped(q) <= 0.0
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
    /// The start heading (radians), default toward the goal.
    pub start_heading: Option<f64>,
    /// Parameters.
    pub params: &'a Params,
}

/// Algorithm 1 with the vehicle: sensing, turning limit and moving discs. With moving discs,
/// clearance is the smallest over time (each path point against the discs at its moment) and
/// `segments_clear` checks each step against the discs at both of its ends; the result carries
/// the time of every point.
#[must_use]
pub fn plan_vehicle(d: &Drive<'_>, improvements: Improvements) -> PlanResult {
    let clock = web_time::Instant::now();
    let mut world = Vehicle::new(
        d.discs,
        d.obstacles,
        d.velocities,
        d.bounds,
        d.params,
        d.start,
        d.goal,
        d.start_heading,
    );
    let run = plan_loop(
        d.start,
        d.goal,
        &d.bounds,
        d.params,
        improvements,
        &mut world,
    );
    let times = std::mem::take(&mut world.times);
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
        over_time(&mut result.metrics, &result.path, &times, d);
        result.times = times;
    }
    result
}

/// A path planned on the discs at time 0 (RRT, the shortest path: global planners that do not
/// know about motion), driven at `robot_speed` through the moving scene: the result gets each
/// point's time and its clearance and segment checks over time, so a static plan that a moving
/// disc would hit is no strict success.
pub fn replay_over_time(result: &mut PlanResult, d: &Drive<'_>) {
    if !d.velocities.iter().any(|v| *v != DVec2::ZERO) {
        return;
    }
    let mut t = 0.0;
    let mut times = vec![0.0];
    for w in result.path.windows(2) {
        t += (w[1] - w[0]).length() / d.params.robot_speed;
        times.push(t);
    }
    over_time(&mut result.metrics, &result.path, &times, d);
    result.times = times;
}

/// Clearance and segment checks against the discs where they were at each point's time.
fn over_time(m: &mut Metrics, path: &[DVec2], times: &[f64], d: &Drive<'_>) {
    if d.discs.is_empty() {
        return;
    }
    let at = |k: usize| {
        let t = times[k.min(times.len() - 1)];
        footprint_at(d.discs, d.velocities, &d.bounds, t, d.params)
    };
    let mut clearance = f64::INFINITY;
    let mut clear = true;
    let mut prev = at(0);
    for (k, q) in path.iter().enumerate() {
        let now = if k == 0 { prev.clone() } else { at(k) };
        for o in &now {
            clearance = clearance.min(distance_point_circle(*q, o));
        }
        if k > 0 {
            let a = path[k - 1];
            for o in prev.iter().chain(&now) {
                if segment_distance(a, *q, o.center) < o.radius - TOUCH_TOLERANCE {
                    clear = false;
                }
            }
        }
        prev = now;
    }
    m.min_clearance = Some(clearance);
    m.segments_clear = clear;
    m.strict_success = m.success && m.inside_bounds && clear;
}
