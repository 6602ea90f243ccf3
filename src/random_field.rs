//! Seeded random obstacle fields (the playground's "random field" and `apf robustness`).
//!
//! - [`random_scenario`]: a valid scenario drawn from a [`FieldSpec`] with a seed.
//! - [`FieldSpec`]: the generator's documented knobs (area, count and radius ranges, clearance).
//! - [`clutter_scenario`] / [`ClutterSpec`]: ours, the cluttered scenes of the density sweep
//!   (30 x 30 m, discs of radius 0.3-1.5 m at a given density, overlaps allowed, start and goal
//!   on opposite sides).
//!
//! Generator: start and goal at opposite corners, `margin` in from the bounds; obstacle count
//! uniform in `count`; each centre uniform in the bounds and each radius uniform in `radius`,
//! redrawn (up to 1000 times each) while the disc comes within `clearance` of start or goal.
//! ChaCha8 from the seed, so a seed names the same field on every platform.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::geometry::Obstacle;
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
    // Drawn as u64, not usize: a usize range samples 32-bit words on wasm32 and 64-bit words
    // natively, which gave the page other scenes than `apf` for the same seed.
    let (lo, hi) = (spec.count.0 as u64, spec.count.1.max(spec.count.0) as u64);
    let count = rng.gen_range(lo..=hi) as usize;
    let obstacles = draw_discs(
        &mut rng,
        count,
        spec.size,
        spec.radius,
        spec.clearance,
        [start, goal],
    );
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
        ..Scenario::still([0.0, 0.0, spec.size, spec.size], start, goal, obstacles)
    }
}

/// Knobs of the cluttered-scene generator of the density sweep (ours).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClutterSpec {
    /// Side of the square area (m).
    pub size: f64,
    /// Discs per square metre; the count is `round(density * size^2)`.
    pub density: f64,
    /// Range of disc radii (m).
    pub radius: (f64, f64),
    /// Smallest surface distance from start and goal to any disc (m).
    pub clearance: f64,
    /// Distance of start and goal from the left and right sides (m).
    pub margin: f64,
}

impl Default for ClutterSpec {
    /// 30 x 30 m, 0.03 discs per square metre of radius 0.3-1.5 m, 1 m clear around start and
    /// goal, which stand 1.5 m in from the left and right sides.
    fn default() -> Self {
        Self {
            size: 30.0,
            density: 0.03,
            radius: (0.3, 1.5),
            clearance: 1.0,
            margin: 1.5,
        }
    }
}

/// A cluttered scene from `spec` and `seed`: start at `(margin, y0)`, goal at
/// `(size - margin, y1)` with `y0`, `y1` uniform in the middle 80 %; disc centres uniform in
/// the square (so discs may overlap each other and the sides), radii uniform in `radius`, a disc
/// redrawn (up to 1000 times) while it comes within `clearance` of start or goal.
#[must_use]
pub fn clutter_scenario(spec: &ClutterSpec, seed: u64) -> Scenario {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let size = spec.size;
    let y = |rng: &mut ChaCha8Rng| size * (0.1 + 0.8 * rng.gen::<f64>());
    let start = DVec2::new(spec.margin, y(&mut rng));
    let goal = DVec2::new(size - spec.margin, y(&mut rng));
    let count = (spec.density * size * size).round().max(0.0) as usize;
    let obstacles = draw_discs(
        &mut rng,
        count,
        size,
        spec.radius,
        spec.clearance,
        [start, goal],
    );
    Scenario {
        name: format!("Clutter {} /m2 (seed {seed})", spec.density),
        description: format!(
            "{} discs of radius {}-{} m in {size} x {size} m (density {} per m2), overlaps allowed",
            obstacles.len(),
            spec.radius.0,
            spec.radius.1,
            spec.density
        ),
        ..Scenario::still([0.0, 0.0, size, size], start, goal, obstacles)
    }
}

/// `count` discs with centres uniform in the `size` x `size` square and radii uniform in
/// `radius`; a disc is redrawn (up to 1000 times, then dropped) while it comes within
/// `clearance` of one of `keep_clear`.
fn draw_discs(
    rng: &mut ChaCha8Rng,
    count: usize,
    size: f64,
    radius: (f64, f64),
    clearance: f64,
    keep_clear: [DVec2; 2],
) -> Vec<Obstacle> {
    let mut obstacles = Vec::with_capacity(count);
    for _ in 0..count {
        for _ in 0..1000 {
            let c = DVec2::new(rng.gen::<f64>() * size, rng.gen::<f64>() * size);
            let r = radius.0 + rng.gen::<f64>() * (radius.1 - radius.0);
            if keep_clear
                .iter()
                .all(|&p| (p - c).length() - r >= clearance)
            {
                obstacles.push(Obstacle::disc(c, r));
                break;
            }
        }
    }
    obstacles
}
