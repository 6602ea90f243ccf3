//! The world model, below every planner: where the discs are at any time, and what a sensor
//! returns from them. It knows nothing about planners or the loop that runs them.
//!
//! - [`position_at`] / [`obstacles_at`]: a disc's position at time `t` (static, or a straight
//!   line reflected at the bounds, in closed form).
//! - [`inflate`] / [`footprint_at`]: the discs as the vehicle's footprint meets them: each disc
//!   where the scene puts it, then grown by `robot_radius` (issue 21: never the other way round).
//! - [`planning_obstacles`]: the discs every planner works on at time 0, indexed.
//! - [`in_range`] / [`lidar_scan`]: what a sensor at `q` returns: the discs within
//!   `sensor_range`, or the hit points of a seeded, noisy LiDAR.
//! - [`moving`]: whether anything moves.

use glam::DVec2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::geometry::{distance_point_circle, Bounds, Obstacle};
use crate::params::Params;
use crate::scenario::Scenario;
use crate::spatial::ObstacleSet;

/// The discs grown by `r` (the vehicle's radius, or a safety margin): planning a point among
/// them is planning a disc of radius `r` among the originals.
#[must_use]
pub fn inflate(obstacles: &[Obstacle], r: f64) -> Vec<Obstacle> {
    obstacles
        .iter()
        .map(|o| Obstacle {
            center: o.center,
            radius: o.radius + r,
        })
        .collect()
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

/// The discs every planner works on at time 0: the scene's, inflated by `robot_radius` when
/// the vehicle has a footprint (ours), indexed with reach rho0.
#[must_use]
pub fn planning_obstacles(scenario: &Scenario) -> ObstacleSet {
    let r = scenario.params.robot_radius;
    if r > 0.0 {
        ObstacleSet::new(&inflate(&scenario.obstacles, r), scenario.params.rho0)
    } else {
        ObstacleSet::new(&scenario.obstacles, scenario.params.rho0)
    }
}

/// Whether any of these velocities is not zero.
#[must_use]
pub fn moving(velocities: &[DVec2]) -> bool {
    velocities.iter().any(|v| *v != DVec2::ZERO)
}

/// The discs of `discs` whose surface is within `range` of `q` (a range sensor's view).
#[must_use]
pub fn in_range(q: DVec2, discs: &[Obstacle], range: f64) -> Vec<Obstacle> {
    discs
        .iter()
        .filter(|o| distance_point_circle(q, o) <= range)
        .copied()
        .collect()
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
