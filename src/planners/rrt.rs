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
use crate::params::{Params, Toggles};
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
    let mut tree = Tree::new(start);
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
        let Some(idx) = tree.extend(sample, params.rrt_step, obstacles) else {
            continue;
        };
        let new = tree.nodes[idx];
        if (goal - new).length() <= params.goal_tolerance && edge_free(new, goal, obstacles) {
            reached = Some(idx);
        }
    }
    let mut edges = tree.edges();
    let (outcome, path) = match reached {
        Some(last) => {
            if tree.nodes[last] != goal {
                edges.push((tree.nodes[last], goal));
            }
            (Outcome::Reached, tree.path(last, goal))
        }
        None => (Outcome::MaxIterations, vec![start]),
    };
    let tree = edges;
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
            improvements: Toggles::TRADITIONAL,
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

/// The tree as it grows: nodes, each one's parent, and an index for nearest-node queries in
/// O(log n) instead of a scan of the whole tree.
struct Tree {
    nodes: Vec<DVec2>,
    parent: Vec<usize>,
    index: RTree<GeomWithData<[f64; 2], usize>>,
}

impl Tree {
    /// The tree of the start alone.
    fn new(start: DVec2) -> Self {
        let mut index = RTree::new();
        index.insert(GeomWithData::new([start.x, start.y], 0));
        Self {
            nodes: vec![start],
            parent: vec![usize::MAX],
            index,
        }
    }

    /// A new node at most `step` from the nearest node toward `sample`, when the edge is free:
    /// its index.
    fn extend(&mut self, sample: DVec2, step: f64, obstacles: &ObstacleSet) -> Option<usize> {
        let near = self.index.nearest_neighbor(&[sample.x, sample.y])?.data;
        let from = self.nodes[near];
        let dist = (from - sample).length();
        if dist == 0.0 {
            return None;
        }
        let new = if dist <= step {
            sample
        } else {
            from + (sample - from) * (step / dist)
        };
        if !edge_free(from, new, obstacles) {
            return None;
        }
        self.nodes.push(new);
        self.parent.push(near);
        let idx = self.nodes.len() - 1;
        self.index.insert(GeomWithData::new([new.x, new.y], idx));
        Some(idx)
    }

    /// Every edge, parent first, in the order the nodes were added.
    fn edges(&self) -> Vec<(DVec2, DVec2)> {
        (1..self.nodes.len())
            .map(|i| (self.nodes[self.parent[i]], self.nodes[i]))
            .collect()
    }

    /// The path from the start to node `last`, then on to `goal` when that is not the node.
    fn path(&self, last: usize, goal: DVec2) -> Vec<DVec2> {
        let mut path = Vec::new();
        if self.nodes[last] != goal {
            path.push(goal);
        }
        let mut i = last;
        loop {
            path.push(self.nodes[i]);
            if i == 0 {
                break;
            }
            i = self.parent[i];
        }
        path.reverse();
        path
    }
}
