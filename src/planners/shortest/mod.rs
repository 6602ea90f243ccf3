//! The exact shortest collision-free path for a point among discs, inside the bounds: the
//! yardstick every other planner is measured against (ours; not in the paper).
//!
//! - [`shortest_path`]: validate a scenario and solve it; `None` inside means unreachable.
//! - [`shortest_in`]: the same on validated inputs (any disc list, e.g. inflated), by A* over
//!   the tangent visibility graph built as the search reaches it; [`shortest_in_eager`]: the
//!   whole graph, the reference it is tested equal to.
//! - [`ShortestPath`]: the exact length, the turning points and a drawable polyline.
//! - [`plan_shortest`]: the result in the common [`PlanResult`] shape.
//! - `graph.rs` (the solved path, edges, free arcs, tangents), `lazy.rs` (the A* search),
//!   `eager.rs` (the whole graph), `corners.rs` (a shape's corners as discs of radius zero),
//!   `disc_grid.rs` (the grid that finds the discs near a segment).
//!
//! How and why (the method, the polyline, the search, the cost): docs/design/shortest.md.

mod corners;
mod disc_grid;
mod eager;
mod graph;
mod lazy;

use glam::DVec2;

use self::eager::Graph;
use self::graph::HAIR;
pub use self::graph::{ShortestPath, ARC_STEP};
use self::lazy::Lazy;
use crate::error::Error;
use crate::geometry::{distance_point_circle, Bounds, Obstacle};
use crate::metrics::Metrics;
use crate::params::Toggles;
use crate::scenario::Scenario;
use crate::sim::{Outcome, PlanResult};
use crate::spatial::ObstacleSet;

/// Validate `scenario` and find its shortest path; `Ok(None)` when the goal is unreachable.
///
/// ```
/// use apf::{planners::shortest::shortest_path, Scenario};
/// let s = Scenario::from_json(r#"{"bounds": [0,0,10,10], "start": [1,5], "goal": [9,5],
///     "obstacles": [{"center": [5,5], "radius": 1}]}"#).unwrap();
/// let p = shortest_path(&s).unwrap().unwrap();
/// assert!(p.length > 8.0 && p.length < 8.6);
/// ```
pub fn shortest_path(scenario: &Scenario) -> Result<Option<ShortestPath>, Error> {
    scenario.validate()?;
    Ok(shortest_in(
        scenario.start,
        scenario.goal,
        &scenario.bounds_rect(),
        &scenario.obstacles,
    ))
}

/// Shortest path from `start` to `goal` among `discs` inside `bounds`, or `None` when none
/// exists (start or goal enclosed). Start and goal must be inside the bounds and outside every
/// disc; a disc may overlap others or the bounds.
#[must_use]
pub fn shortest_in(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    discs: &[Obstacle],
) -> Option<ShortestPath> {
    // Discs that touch (or nearly) leave no gap a point could use: solve among discs grown by
    // a hair (1e-7 of the scene size), so a contact point is closed and every tangent keeps a
    // strictly positive clearance from the true discs (start or goal within a hair of a disc:
    // the true discs).
    let grown = grown_discs(start, goal, bounds, discs);
    let all = grown.as_deref().unwrap_or(discs);
    let (circles, walls) = corners::split(all, tolerance(bounds));
    let out = timed(|| Lazy::new(start, goal, bounds, &circles, &walls).solve());
    snap_to_corners(out, discs, bounds)
}

/// Ours: among polygons that are not grown (a grid map, an any-angle problem), the
/// search's turning points lie a hair off the true corners (on the corner discs of the grown
/// polygons): put them on the corners and measure the polyline, so the length is the exact
/// one of the polygons themselves (with the corners where two polygons touch still closed).
/// Any other scene is left as it is.
fn snap_to_corners(
    out: Option<ShortestPath>,
    obstacles: &[Obstacle],
    bounds: &Bounds,
) -> Option<ShortestPath> {
    let mut p = out?;
    if obstacles.is_empty() || !obstacles.iter().all(|o| !o.is_disc() && o.radius == 0.0) {
        return Some(p);
    }
    let reach = 3.0 * HAIR * bounds.size().max_element().max(1.0);
    let mut corners = Vec::new();
    for o in obstacles {
        corners::corner_discs(o, &mut corners);
    }
    let last = p.vertices.len().saturating_sub(1);
    let mut snapped: Vec<DVec2> = Vec::with_capacity(p.vertices.len());
    for (k, v) in p.vertices.iter().enumerate() {
        let near = if k == 0 || k == last {
            None
        } else {
            corners
                .iter()
                .map(|c| c.center)
                .filter(|c| (*c - *v).length() <= reach)
                .min_by(|a, b| (*a - *v).length().total_cmp(&(*b - *v).length()))
        };
        let q = near.unwrap_or(*v);
        if snapped.last() != Some(&q) {
            snapped.push(q);
        }
    }
    p.length = snapped.windows(2).map(|w| (w[1] - w[0]).length()).sum();
    p.vertices = snapped;
    Some(p)
}

/// The same as [`shortest_in`] with the whole tangent graph built first (every bitangent of
/// every pair, `O(n^2)`) and searched by Dijkstra: the reference the lazy search is tested
/// against, and the cost it saves (`cargo bench --bench planners`).
#[must_use]
pub fn shortest_in_eager(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    discs: &[Obstacle],
) -> Option<ShortestPath> {
    let grown = grown_discs(start, goal, bounds, discs);
    let all = grown.as_deref().unwrap_or(discs);
    let (circles, walls) = corners::split(all, tolerance(bounds));
    let out = timed(|| Graph::build(start, goal, bounds, &circles, &walls).solve());
    snap_to_corners(out, discs, bounds)
}

/// The discs grown by a hair (see [`shortest_in`]), or `None` when start or goal lies within
/// a hair of one (then the true discs are searched).
fn grown_discs(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    discs: &[Obstacle],
) -> Option<Vec<Obstacle>> {
    let hair = HAIR * bounds.size().max_element().max(1.0);
    let clear = |o: &Obstacle| {
        distance_point_circle(start, o) > 0.0 && distance_point_circle(goal, o) > 0.0
    };
    let grown = discs
        .iter()
        .map(|o| o.grown(hair))
        .filter(clear)
        .collect::<Vec<_>>();
    if grown.len() == discs.len() {
        return Some(grown);
    }
    // Ours: a start or goal on a shape (a grid vertex of an any-angle problem):
    // the discs as they are (as before), every shape grown but the ones it touches, so the
    // corners where shapes meet stay closed.
    discs.iter().any(|o| !o.is_disc()).then(|| {
        discs
            .iter()
            .map(|o| {
                let g = o.grown(hair);
                if o.is_disc() || !clear(&g) {
                    o.clone()
                } else {
                    g
                }
            })
            .collect()
    })
}

fn timed(f: impl FnOnce() -> Option<ShortestPath>) -> Option<ShortestPath> {
    let clock = web_time::Instant::now();
    let mut out = f();
    if let Some(p) = &mut out {
        p.time_ms = clock.elapsed().as_secs_f64() * 1e3;
    }
    out
}

/// How deep a node, segment or arc may touch an obstacle: 1e-9 of the scene size.
fn tolerance(bounds: &Bounds) -> f64 {
    1e-9 * bounds.size().max_element().max(1.0)
}

/// A solved shortest path (`None`: unreachable) as a planner result: `reached` with the
/// polyline, or `unreachable` with the start alone; `time_ms` is the search's.
#[must_use]
pub fn plan_shortest(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    sp: Option<&ShortestPath>,
) -> PlanResult {
    let time_ms = sp.map_or(0.0, |p| p.time_ms);
    let (outcome, path) = match sp {
        Some(p) => (Outcome::Reached, p.path.clone()),
        None => (Outcome::Unreachable, vec![start]),
    };
    let mut metrics = Metrics::of_path(
        &path,
        obstacles,
        bounds,
        goal,
        outcome == Outcome::Reached,
        time_ms,
    );
    metrics.set_yardstick(sp.map(|p| p.length));
    let steps = path.windows(2).map(|w| (w[1] - w[0]).length()).collect();
    PlanResult {
        planner: "shortest".into(),
        improvements: Toggles::TRADITIONAL,
        outcome,
        path,
        steps,
        events: Vec::new(),
        metrics,
        times: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The lazy search finds the eager graph's length to the bit (and reachability) on random
    /// scenes: sparse and dense, overlapping and touching discs, discs past the bounds, point
    /// obstacles, enclosed goals.
    #[test]
    fn the_lazy_search_finds_the_eager_graphs_length() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let bounds = Bounds {
            min: DVec2::ZERO,
            max: DVec2::splat(20.0),
        };
        let (mut reached, mut enclosed) = (0, 0);
        for round in 0..300 {
            let n = rng.gen_range(0..80);
            let big = round % 3 == 0;
            let mut discs: Vec<Obstacle> = (0..n)
                .map(|_| {
                    let r = if rng.gen_bool(0.05) {
                        0.0
                    } else {
                        rng.gen::<f64>() * if big { 3.0 } else { 1.0 }
                    };
                    Obstacle::new(
                        rng.gen::<f64>() * 22.0 - 1.0,
                        rng.gen::<f64>() * 22.0 - 1.0,
                        r,
                    )
                })
                .collect();
            if round % 10 == 0 {
                // Two touching discs.
                discs.push(Obstacle::new(10.0, 10.0, 1.0));
                discs.push(Obstacle::new(12.0, 10.0, 1.0));
            }
            let start = DVec2::new(0.5, rng.gen::<f64>() * 20.0);
            let goal = DVec2::new(19.5, rng.gen::<f64>() * 20.0);
            if discs.iter().any(|o| {
                (o.center - start).length() <= o.radius || (o.center - goal).length() <= o.radius
            }) {
                continue;
            }
            let lazy = shortest_in(start, goal, &bounds, &discs);
            let eager = shortest_in_eager(start, goal, &bounds, &discs);
            match (&lazy, &eager) {
                (Some(l), Some(e)) => {
                    assert_eq!(
                        l.length.to_bits(),
                        e.length.to_bits(),
                        "round {round}: lazy {} m, eager {} m",
                        l.length,
                        e.length
                    );
                    reached += 1;
                }
                (None, None) => enclosed += 1,
                _ => panic!(
                    "round {round}: lazy {:?}, eager {:?} (reachability differs)",
                    lazy.map(|p| p.length),
                    eager.map(|p| p.length)
                ),
            }
        }
        assert!(
            reached > 150 && enclosed > 0,
            "{reached} reached, {enclosed} enclosed"
        );
    }
}
