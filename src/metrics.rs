//! Path metrics of the paper's section 4.1, read as DESIGN.md section 2 defines them.
//!
//! - [`path_length`]: sum of segment lengths (m).
//! - [`smoothness`]: sum of |heading change| between consecutive segments (rad).
//! - [`min_clearance`]: smallest surface distance from any path point to any obstacle (m).
//! - [`Metrics`]: all of them plus success, step count and planning time.

use glam::DVec2;
use serde::Serialize;

use crate::spatial::ObstacleSet;

/// The metrics block of a plan result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Metrics {
    /// The goal was reached.
    pub success: bool,
    /// Path length in metres.
    pub length: f64,
    /// Sum of turning angles in radians.
    pub smoothness: f64,
    /// Minimum safety distance in metres; `null` in JSON for a scene without obstacles.
    pub min_clearance: Option<f64>,
    /// Number of steps (path points minus one).
    pub steps: usize,
    /// Wall-clock planning time in milliseconds.
    pub time_ms: f64,
}

impl Metrics {
    /// Compute every path metric; `time_ms` is passed in by the planner that measured it.
    #[must_use]
    pub fn of_path(path: &[DVec2], obstacles: &ObstacleSet, success: bool, time_ms: f64) -> Self {
        Self {
            success,
            length: path_length(path),
            smoothness: smoothness(path),
            min_clearance: min_clearance(path, obstacles),
            steps: path.len().saturating_sub(1),
            time_ms,
        }
    }
}

/// Sum of the segment lengths.
#[must_use]
pub fn path_length(path: &[DVec2]) -> f64 {
    path.windows(2).map(|w| (w[1] - w[0]).length()).sum()
}

/// Sum of absolute heading changes between consecutive non-degenerate segments, each wrapped
/// to `[-pi, pi]`. Zero-length segments carry no heading and are skipped.
#[must_use]
pub fn smoothness(path: &[DVec2]) -> f64 {
    let mut total = 0.0;
    let mut prev: Option<f64> = None;
    for w in path.windows(2) {
        let d = w[1] - w[0];
        if d == DVec2::ZERO {
            continue;
        }
        let heading = d.y.atan2(d.x);
        if let Some(p) = prev {
            total += wrap_angle(heading - p).abs();
        }
        prev = Some(heading);
    }
    total
}

/// Wrap an angle to `[-pi, pi]`.
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let mut a = a % TAU;
    if a > PI {
        a -= TAU;
    } else if a < -PI {
        a += TAU;
    }
    a
}

/// Smallest surface distance from any path point (start included) to any obstacle, or `None`
/// without obstacles.
#[must_use]
pub fn min_clearance(path: &[DVec2], obstacles: &ObstacleSet) -> Option<f64> {
    if obstacles.all().is_empty() || path.is_empty() {
        return None;
    }
    Some(
        path.iter()
            .map(|&q| obstacles.nearest_distance(q))
            .fold(f64::INFINITY, f64::min),
    )
}
