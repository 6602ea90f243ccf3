//! The RRT baseline the paper compares against (section 4.1, refs [16, 17]).
//!
//! - [`rrt_in`]: grow a seeded tree from the start on pre-indexed obstacles; the
//!   scenario-level entry point is [`crate::planners::rrt()`] (re-exported as `apf::rrt`).
//! - [`RrtRun`]: the [`PlanResult`] (same JSON shape as APF) plus the tree's edges for drawing.
//!
//! Each sample is the goal with probability `rrt_goal_bias`, else uniform in the bounds; the
//! nearest node (an R*-tree query) is extended by at most `rrt_step`; the edge is kept only if
//! it touches no obstacle disc (every obstacle that can reach it is checked; see
//! [`ObstacleSet::segment_free`]). When a new node is within `goal_tolerance`
//! of the goal and the edge to the goal is free, the goal is joined and the path read back.
//! The RNG is ChaCha8 seeded from the caller's `seed`, so a run replays exactly everywhere.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::geometry::Bounds;
use crate::metrics::Metrics;
use crate::params::{Improvements, Params};
use crate::sim::{Outcome, PlanResult};
use crate::spatial::ObstacleSet;
use rstar::primitives::GeomWithData;
use rstar::RTree;

/// An RRT result with its tree.
#[derive(Debug, Clone, PartialEq)]
pub struct RrtRun {
    /// Same shape as the APF result; `planner` is `rrt`, `events` is empty.
    pub result: PlanResult,
    /// Every tree edge as `(parent, child)`.
    pub tree: Vec<(DVec2, DVec2)>,
}

fn edge_free(a: DVec2, b: DVec2, obstacles: &ObstacleSet) -> bool {
    obstacles.segment_free(a, b)
}

/// RRT on validated inputs.
#[must_use]
pub fn rrt_in(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    params: &Params,
    seed: u64,
) -> RrtRun {
    let clock = web_time::Instant::now();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut nodes = vec![start];
    let mut parent = vec![usize::MAX];
    // Nearest-node queries in O(log n) instead of a scan of the whole tree.
    let mut index: RTree<GeomWithData<[f64; 2], usize>> = RTree::new();
    index.insert(GeomWithData::new([start.x, start.y], 0));
    let mut reached: Option<usize> = None;

    if (goal - start).length() <= params.goal_tolerance && edge_free(start, goal, obstacles) {
        reached = Some(0);
    }
    let mut samples = 0;
    while reached.is_none() && samples < params.rrt_max_samples {
        samples += 1;
        let sample = if rng.gen::<f64>() < params.rrt_goal_bias {
            goal
        } else {
            DVec2::new(
                bounds.min.x + rng.gen::<f64>() * (bounds.max.x - bounds.min.x),
                bounds.min.y + rng.gen::<f64>() * (bounds.max.y - bounds.min.y),
            )
        };
        let Some(hit) = index.nearest_neighbor(&[sample.x, sample.y]) else {
            continue;
        };
        let near = hit.data;
        let dist = (nodes[near] - sample).length();
        if dist == 0.0 {
            continue;
        }
        let from = nodes[near];
        let new = if dist <= params.rrt_step {
            sample
        } else {
            from + (sample - from) * (params.rrt_step / dist)
        };
        if !edge_free(from, new, obstacles) {
            continue;
        }
        nodes.push(new);
        parent.push(near);
        let idx = nodes.len() - 1;
        index.insert(GeomWithData::new([new.x, new.y], idx));
        if (goal - new).length() <= params.goal_tolerance && edge_free(new, goal, obstacles) {
            reached = Some(idx);
        }
    }

    let mut tree: Vec<(DVec2, DVec2)> = (1..nodes.len())
        .map(|i| (nodes[parent[i]], nodes[i]))
        .collect();
    let (outcome, path) = match reached {
        Some(last) => {
            let mut path = Vec::new();
            if nodes[last] != goal {
                path.push(goal);
                tree.push((nodes[last], goal));
            }
            let mut i = last;
            loop {
                path.push(nodes[i]);
                if i == 0 {
                    break;
                }
                i = parent[i];
            }
            path.reverse();
            (Outcome::Reached, path)
        }
        None => (Outcome::MaxIterations, vec![start]),
    };
    let steps = path.windows(2).map(|w| (w[1] - w[0]).length()).collect();
    let time_ms = clock.elapsed().as_secs_f64() * 1e3;
    let metrics = Metrics::of_path(
        &path,
        obstacles,
        bounds,
        goal,
        outcome == Outcome::Reached,
        time_ms,
    );
    RrtRun {
        result: PlanResult {
            planner: "rrt".into(),
            improvements: Improvements::TRADITIONAL,
            outcome,
            path,
            steps,
            events: Vec::new(),
            metrics,
            times: Vec::new(),
        },
        tree,
    }
}
