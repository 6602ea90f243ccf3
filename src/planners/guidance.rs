//! Ours: the guidance path of `guided` (the `waypoints` toggle) and the safety margin it
//! keeps through a doorway narrower than the vehicle plus twice the margin.

use glam::DVec2;

use crate::geometry::Bounds;
use crate::params::Params;
use crate::planners::robust;
use crate::planners::shortest::{self, ShortestPath};
use crate::spatial::ObstacleSet;

/// Bisection steps of [`guidance_path`]'s narrowed margin (to 1/128 of the effective one).
const MARGIN_BISECTIONS: usize = 7;

/// Ours: the guidance path of `waypoints` among `obstacles` and the safety margin it keeps.
/// The effective margin ([`robust::effective_margin`]) when the discs grown by it leave a way
/// from start to goal; otherwise, when the discs themselves leave one (a doorway narrower
/// than the vehicle plus twice the margin), half the largest margin that still does (found by
/// bisection), so the passage is taken with equal room on both sides. `None` only when no way
/// reaches the goal at all.
#[must_use]
pub fn guidance_path(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    params: &Params,
) -> Option<(ShortestPath, f64)> {
    let among = |margin: f64| {
        let discs = crate::world::inflate(obstacles.all(), margin);
        shortest::shortest_in(start, goal, bounds, &discs)
    };
    let m = robust::effective_margin(start, goal, obstacles, params);
    if let Some(path) = among(m) {
        return Some((path, m));
    }
    if m <= 0.0 {
        return None;
    }
    let (mut open, mut closed) = (0.0, m);
    among(0.0)?;
    for _ in 0..MARGIN_BISECTIONS {
        let mid = 0.5 * (open + closed);
        if among(mid).is_some() {
            open = mid;
        } else {
            closed = mid;
        }
    }
    let kept = 0.5 * open;
    among(kept).map(|path| (path, kept))
}
