//! Ours: the space-time yardstick. A global planner that knows every disc's future (velocities
//! with their bounces, keyframed trajectories) and finds the **earliest arrival** within
//! `goal_tolerance` of the goal for the vehicle at `robot_speed`, waiting where that helps, or
//! says `unreachable` (at its resolution, within its horizon). It is to moving scenes what
//! `shortest` is to static ones: `time_ratio` of any result is its arrival time over this one's.
//!
//! Method: an earliest-arrival search (Dijkstra on time, in the spirit of Safe Interval Path
//! Planning, Phillips & Likhachev 2011; A* with the straight-line time as heuristic) over a grid of about 20 000 cells. From a cell the
//! vehicle may drive straight at `robot_speed` to any cell up to 3 cells away in one of 32
//! directions, or to the goal's tolerance circle when it is that close; before leaving it may
//! wait in steps of 0.1 s, up to 10 s. A move or a wait is allowed when the vehicle's disc stays
//! clear of every footprint (disc grown by `robot_radius`) **at every instant**: the still discs
//! by an exact segment test, the moving ones piecewise (pieces of at most 0.05 s in which both
//! move straight, closest approach in closed form), as the judge does. Each cell keeps its
//! earliest arrival (label setting); later departures come from waiting. Known gap: a way that
//! must reach a cell *later* than its earliest arrival, because the cell is swept by a disc in
//! between and the vehicle cannot wait there, is found only through a wait one cell earlier.
//! The arrival is the earliest this grid allows: 32 directions cost at most about 1 % in
//! length, so a planner may come in a hair earlier (`time_ratio` just under 1).
//!
//! The horizon is 4x the straight-line time plus 30 s.

use glam::DVec2;

use crate::geometry::Obstacle;
use crate::metrics::Metrics;
use crate::params::Improvements;
use crate::sim::vehicle::{judge_over_time, Drive};
use crate::sim::{Outcome, PlanResult};

/// Cells the grid aims for.
const CELLS: f64 = 20_000.0;
/// Wait step (s) and the longest wait tried before one move.
const WAIT_STEP: f64 = 0.1;
const MAX_WAIT: f64 = 10.0;
/// Longest stretch (s) checked as straight motion of the vehicle and a disc.
const PIECE: f64 = 0.05;

#[derive(Clone, Copy, PartialEq)]
struct Open {
    /// Arrival plus the straight-line time still to go (A*).
    f: f64,
    t: f64,
    node: usize,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        other.f.total_cmp(&self.f).then(other.node.cmp(&self.node))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

/// The moving discs' footprints and the still ones, for clearance tests over time.
struct Clearance<'a> {
    d: &'a Drive<'a>,
    moving: Vec<(usize, Obstacle)>,
    /// The largest speed of each moving disc.
    speeds: Vec<f64>,
    still: crate::spatial::ObstacleSet,
}

impl Clearance<'_> {
    /// The vehicle moving straight from `a` at `t0` to `b` at `t1` stays clear of every disc.
    fn clear(&self, a: DVec2, b: DVec2, t0: f64, t1: f64) -> bool {
        if a != b && !self.still.segment_free(a, b) {
            return false;
        }
        if self.still.nearest_distance_capped(b) <= 0.0 {
            return false;
        }
        if self.moving.is_empty() {
            return true;
        }
        let motion = self.d.motion();
        let r = self.d.params.robot_radius;
        let pieces = (((t1 - t0) / PIECE).ceil() as usize).clamp(1, 400);
        for (k, (i, o)) in self.moving.iter().enumerate() {
            let rad = o.radius + r;
            let mut prev = motion.state(*i, o, &self.d.bounds, t0).0;
            // Too far to reach the segment in the time: clear without the pieces.
            let far = crate::metrics::segment_distance(a, b, prev);
            if far > rad + self.speeds[k] * (t1 - t0) + 1e-9 {
                continue;
            }
            for k in 1..=pieces {
                let (s0, s1) = ((k - 1) as f64 / pieces as f64, k as f64 / pieces as f64);
                let now = motion.state(*i, o, &self.d.bounds, t0 + (t1 - t0) * s1).0;
                let (p0, p1) = (a.lerp(b, s0), a.lerp(b, s1));
                let r0 = p0 - prev;
                let w = (p1 - p0) - (now - prev);
                let u = if w == DVec2::ZERO {
                    0.0
                } else {
                    (-r0.dot(w) / w.length_squared()).clamp(0.0, 1.0)
                };
                if (r0 + w * u).length() <= rad {
                    return false;
                }
                prev = now;
            }
        }
        true
    }
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// The earliest-arrival path through the moving scene `d`, as a result (`reached` with
/// `times`, or `unreachable` within the horizon).
#[must_use]
pub fn plan_spacetime(d: &Drive<'_>) -> PlanResult {
    let clock = web_time::Instant::now();
    let p = d.params;
    let speed = p.robot_speed;
    let size = d.bounds.max - d.bounds.min;
    let h = (size.x * size.y / CELLS)
        .sqrt()
        .max(p.step_max / 4.0)
        .max(1e-6);
    let (nx, ny) = (
        ((size.x / h).ceil() as usize).max(1),
        ((size.y / h).ceil() as usize).max(1),
    );
    let n = nx * ny;
    let motion = d.motion();
    let moving = motion.moving_discs(d.discs);
    let still_discs: Vec<Obstacle> = d
        .discs
        .iter()
        .enumerate()
        .filter(|(i, _)| !motion.moves(*i))
        .map(|(_, o)| o.grown(p.robot_radius))
        .collect();
    let speeds: Vec<f64> = moving.iter().map(|(i, _)| motion.top_speed(*i)).collect();
    let check = Clearance {
        d,
        moving,
        speeds,
        still: crate::spatial::ObstacleSet::new(&still_discs, 4.5 * h),
    };
    let horizon = 4.0 * (d.goal - d.start).length() / speed + 30.0;
    let centre = |c: usize| {
        d.bounds.min + DVec2::new(((c % nx) as f64 + 0.5) * h, ((c / nx) as f64 + 0.5) * h)
    };
    let mut offsets: Vec<(i64, i64)> = Vec::new();
    for dj in -3i64..=3 {
        for di in -3i64..=3 {
            if (di, dj) != (0, 0) && gcd(di.abs(), dj.abs()) == 1 {
                offsets.push((di, dj));
            }
        }
    }
    // Nodes: the cells, then the start (n) and the goal (n + 1).
    let (start, goal) = (n, n + 1);
    let pos = |v: usize| {
        if v == start {
            d.start
        } else if v == goal {
            d.goal
        } else {
            centre(v)
        }
    };
    let mut best = vec![f64::INFINITY; n + 2];
    let mut done = vec![false; n + 2];
    let mut parent: Vec<Option<(usize, f64)>> = vec![None; n + 2];
    // parent[v] = (u, departure time from u).
    let mut arrive = vec![f64::INFINITY; n + 2];
    let mut heap = std::collections::BinaryHeap::new();
    arrive[start] = 0.0;
    best[start] = 0.0;
    let togo = |q: DVec2| ((d.goal - q).length() - p.goal_tolerance).max(0.0) / speed;
    heap.push(Open {
        f: togo(d.start),
        t: 0.0,
        node: start,
    });
    let mut found: Option<f64> = None;
    let mut end_point = d.goal;
    let mut goal_parent: Option<(usize, f64)> = None;
    if (d.start - d.goal).length() <= p.goal_tolerance {
        found = Some(0.0);
        end_point = d.start;
    }
    while let Some(Open { f, t, node }) = heap.pop() {
        if found.is_some_and(|best| f >= best) {
            break;
        }
        if t > horizon {
            continue;
        }
        if node == goal || done[node] {
            continue;
        }
        done[node] = true;
        let q = pos(node);
        let mut targets: Vec<usize> = Vec::with_capacity(offsets.len() + 1);
        let (i, j) = if node == start {
            let v = (d.start - d.bounds.min) / h;
            (v.x.floor() as i64, v.y.floor() as i64)
        } else {
            ((node % nx) as i64, (node / nx) as i64)
        };
        if node == start {
            // The start's own cell and its neighbours.
            for dj in -1..=1 {
                for di in -1..=1 {
                    let (a, b) = (i + di, j + dj);
                    if a >= 0 && b >= 0 && a < nx as i64 && b < ny as i64 {
                        targets.push(b as usize * nx + a as usize);
                    }
                }
            }
        }
        for &(di, dj) in &offsets {
            let (a, b) = (i + di, j + dj);
            if a >= 0 && b >= 0 && a < nx as i64 && b < ny as i64 {
                targets.push(b as usize * nx + a as usize);
            }
        }
        let to_goal = (d.goal - q).length();
        if to_goal - p.goal_tolerance <= 3.0 * h * std::f64::consts::SQRT_2 {
            targets.push(goal);
        }
        for v in targets {
            if v < n && !d.bounds.contains(centre(v)) {
                // The last row and column of cells may reach past the bounds.
                continue;
            }
            let b = if v == goal {
                // Straight to the tolerance circle.
                q + (d.goal - q) * ((to_goal - p.goal_tolerance).max(0.0) / to_goal.max(1e-12))
            } else {
                pos(v)
            };
            let travel = (b - q).length() / speed;
            let mut dep = t;
            while dep - t <= MAX_WAIT {
                if dep > t && !check.clear(q, q, dep - WAIT_STEP, dep) {
                    break;
                }
                let at = dep + travel;
                if at >= best[v] {
                    break;
                }
                if check.clear(q, b, dep, at) {
                    best[v] = at;
                    if v == goal {
                        if found.map_or(true, |f| at < f) {
                            found = Some(at);
                            end_point = b;
                            goal_parent = Some((node, dep));
                        }
                    } else {
                        arrive[v] = at;
                        parent[v] = Some((node, dep));
                        heap.push(Open {
                            f: at + togo(b),
                            t: at,
                            node: v,
                        });
                    }
                    break;
                }
                dep += WAIT_STEP;
            }
        }
    }
    let label = "spacetime".to_string();
    let finish = |path: Vec<DVec2>, times: Vec<f64>, outcome: Outcome| {
        let steps: Vec<f64> = path.windows(2).map(|w| (w[1] - w[0]).length()).collect();
        let time_ms = clock.elapsed().as_secs_f64() * 1e3;
        let mut metrics = Metrics::of_path(
            &path,
            d.obstacles,
            &d.bounds,
            d.goal,
            outcome == Outcome::Reached,
            time_ms,
        );
        if motion.moving() {
            judge_over_time(&mut metrics, &path, &times, d);
        }
        PlanResult {
            planner: label.clone(),
            improvements: Improvements::default(),
            outcome,
            path,
            steps,
            events: Vec::new(),
            metrics,
            times: if motion.moving() { times } else { Vec::new() },
        }
    };
    let Some(arrival) = found else {
        return finish(vec![d.start], vec![0.0], Outcome::Unreachable);
    };
    if goal_parent.is_none() {
        return finish(vec![d.start], vec![0.0], Outcome::Reached);
    }
    // Back from the goal: each hop is (node, departure); a wait shows as a repeated point.
    let mut rev: Vec<(DVec2, f64)> = vec![(end_point, arrival)];
    let mut hop = goal_parent;
    while let Some((u, dep)) = hop {
        rev.push((pos(u), dep));
        if arrive[u] < dep - 1e-12 {
            rev.push((pos(u), arrive[u]));
        }
        hop = parent[u];
    }
    rev.reverse();
    let (path, times): (Vec<DVec2>, Vec<f64>) = rev.into_iter().unzip();
    finish(path, times, Outcome::Reached)
}
