//! Seeded random obstacle fields (the playground's "random field" and `apf robustness`).
//!
//! - [`random_scenario`]: a valid scenario drawn from a [`FieldSpec`] with a seed.
//! - [`FieldSpec`]: the generator's documented knobs (area, count and radius ranges, clearance).
//!
//! Generator: start and goal at opposite corners, `margin` in from the bounds; obstacle count
//! uniform in `count`; each centre uniform in the bounds and each radius uniform in `radius`,
//! redrawn (up to 1000 times each) while the disc comes within `clearance` of start or goal.
//! ChaCha8 from the seed, so a seed names the same field on every platform.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::geometry::Obstacle;
use crate::params::Params;
use crate::scenario::Scenario;

/// Knobs of the random-field generator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldSpec {
    /// Side of the square area (m).
    pub size: f64,
    /// Inclusive range of the obstacle count.
    pub count: (usize, usize),
    /// Range of obstacle radii (m).
    pub radius: (f64, f64),
    /// Smallest surface distance from start and goal to any obstacle (m).
    pub clearance: f64,
    /// Distance of start and goal from the bounds (m).
    pub margin: f64,
}

impl Default for FieldSpec {
    /// 20 x 20 m, 8-15 obstacles of radius 0.4-1.2 m, 1.5 m clear around start and goal.
    fn default() -> Self {
        Self {
            size: 20.0,
            count: (8, 15),
            radius: (0.4, 1.2),
            clearance: 1.5,
            margin: 1.0,
        }
    }
}

/// A random scenario from `spec` and `seed`, with default parameters.
#[must_use]
pub fn random_scenario(spec: &FieldSpec, seed: u64) -> Scenario {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let start = DVec2::splat(spec.margin);
    let goal = DVec2::splat(spec.size - spec.margin);
    let count = rng.gen_range(spec.count.0..=spec.count.1.max(spec.count.0));
    let mut obstacles = Vec::with_capacity(count);
    for _ in 0..count {
        for _ in 0..1000 {
            let c = DVec2::new(rng.gen::<f64>() * spec.size, rng.gen::<f64>() * spec.size);
            let r = spec.radius.0 + rng.gen::<f64>() * (spec.radius.1 - spec.radius.0);
            let clear = |p: DVec2| (p - c).length() - r >= spec.clearance;
            if clear(start) && clear(goal) {
                obstacles.push(Obstacle {
                    center: c,
                    radius: r,
                });
                break;
            }
        }
    }
    Scenario {
        name: format!("Random field (seed {seed})"),
        description: format!(
            "{} obstacles, radius {}-{} m, in {} x {} m; {} m clear around start and goal",
            obstacles.len(),
            spec.radius.0,
            spec.radius.1,
            spec.size,
            spec.size,
            spec.clearance
        ),
        bounds: [0.0, 0.0, spec.size, spec.size],
        start,
        goal,
        obstacles,
        params: Params::default(),
        expect: Default::default(),
    }
}
