//! Ours: the space-time yardstick: the earliest arrival for a vehicle that knows every disc's
//! future, waiting where that helps (`time_ratio` of any result is over this one's).
//!
//! - [`plan_spacetime`]: one search (an earliest-arrival A* over a grid of about 20 000 cells,
//!   32 directions, waits of 0.1 s), or `unreachable` within its horizon.
//!
//! How and why (the method, its known gap, the horizon): docs/design/spacetime.md.

use glam::DVec2;

use crate::geometry::Obstacle;
use crate::metrics::Metrics;
use crate::params::Toggles;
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

impl<'a> Clearance<'a> {
    /// The discs of `d` for a grid of side `h`: the moving ones with their top speeds, the
    /// still ones grown by the footprint.
    fn of(d: &'a Drive<'a>, h: f64) -> Self {
        let motion = d.motion();
        let moving = motion.moving_discs(d.discs);
        let still: Vec<Obstacle> = d
            .discs
            .iter()
            .enumerate()
            .filter(|(i, _)| !motion.moves(*i))
            .map(|(_, o)| o.grown(d.params.robot_radius))
            .collect();
        let speeds = moving.iter().map(|(i, _)| motion.top_speed(*i)).collect();
        Self {
            d,
            moving,
            speeds,
            still: crate::spatial::ObstacleSet::new(&still, 4.5 * h),
        }
    }

    /// The earliest departure from `q` at or after `t` (waiting in place in steps of
    /// [`WAIT_STEP`], at most [`MAX_WAIT`]) whose move to `b`, taking `travel` seconds, is
    /// clear and arrives before `best`: (departure, arrival).
    fn earliest(&self, q: DVec2, b: DVec2, t: f64, travel: f64, best: f64) -> Option<(f64, f64)> {
        let mut dep = t;
        while dep - t <= MAX_WAIT {
            if dep > t && !self.clear(q, q, dep - WAIT_STEP, dep) {
                return None;
            }
            let at = dep + travel;
            if at >= best {
                return None;
            }
            if self.clear(q, b, dep, at) {
                return Some((dep, at));
            }
            dep += WAIT_STEP;
        }
        None
    }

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
    let finish =
        |path: Vec<DVec2>, times: Vec<f64>, outcome| result(d, clock, path, times, outcome);
    if (d.start - d.goal).length() <= d.params.goal_tolerance {
        return finish(vec![d.start], vec![0.0], Outcome::Reached);
    }
    let grid = Cells::over(d);
    let check = Clearance::of(d, grid.h);
    let mut search = Search::new(grid.n + 2);
    match search.run(d, &grid, &check) {
        Some(arrival) => {
            let (path, times) = search.trace(&grid, &arrival);
            finish(path, times, Outcome::Reached)
        }
        None => finish(vec![d.start], vec![0.0], Outcome::Unreachable),
    }
}

/// The search's labels, one per node.
struct Search {
    /// The earliest arrival found at each node (settled or not).
    best: Vec<f64>,
    done: Vec<bool>,
    /// `parent[v]` = (u, departure time from u).
    parent: Vec<Option<(usize, f64)>>,
    arrive: Vec<f64>,
}

/// How the search reached the goal: when, at which point of the tolerance circle, from where.
struct Arrival {
    at: f64,
    point: DVec2,
    /// The node it left for the goal and when.
    from: (usize, f64),
}

impl Search {
    fn new(size: usize) -> Self {
        Self {
            best: vec![f64::INFINITY; size],
            done: vec![false; size],
            parent: vec![None; size],
            arrive: vec![f64::INFINITY; size],
        }
    }

    /// The earliest arrival within the horizon (A* on time), if any.
    fn run(&mut self, d: &Drive<'_>, grid: &Cells, check: &Clearance<'_>) -> Option<Arrival> {
        let p = d.params;
        let speed = p.robot_speed;
        let horizon = 4.0 * (d.goal - d.start).length() / speed + 30.0;
        let (start, goal) = (grid.start(), grid.goal());
        let togo = |q: DVec2| ((d.goal - q).length() - p.goal_tolerance).max(0.0) / speed;
        let mut heap = std::collections::BinaryHeap::new();
        self.arrive[start] = 0.0;
        self.best[start] = 0.0;
        heap.push(Open {
            f: togo(d.start),
            t: 0.0,
            node: start,
        });
        let mut found: Option<Arrival> = None;
        while let Some(Open { f, t, node }) = heap.pop() {
            if found.as_ref().is_some_and(|a| f >= a.at) {
                break;
            }
            if t > horizon || node == goal || self.done[node] {
                continue;
            }
            self.done[node] = true;
            let q = grid.pos(node);
            let to_goal = (d.goal - q).length();
            for v in grid.targets(node, to_goal - p.goal_tolerance) {
                let b = if v == goal {
                    // Straight to the tolerance circle.
                    q + (d.goal - q) * ((to_goal - p.goal_tolerance).max(0.0) / to_goal.max(1e-12))
                } else {
                    grid.pos(v)
                };
                let travel = (b - q).length() / speed;
                let Some((dep, at)) = check.earliest(q, b, t, travel, self.best[v]) else {
                    continue;
                };
                self.best[v] = at;
                if v == goal {
                    if found.as_ref().map_or(true, |a| at < a.at) {
                        found = Some(Arrival {
                            at,
                            point: b,
                            from: (node, dep),
                        });
                    }
                } else {
                    self.arrive[v] = at;
                    self.parent[v] = Some((node, dep));
                    heap.push(Open {
                        f: at + togo(b),
                        t: at,
                        node: v,
                    });
                }
            }
        }
        found
    }

    /// The path and times back from `arrival`: each hop is (node, departure); a wait shows as
    /// a repeated point.
    fn trace(&self, grid: &Cells, arrival: &Arrival) -> (Vec<DVec2>, Vec<f64>) {
        let mut rev: Vec<(DVec2, f64)> = vec![(arrival.point, arrival.at)];
        let mut hop = Some(arrival.from);
        while let Some((u, dep)) = hop {
            rev.push((grid.pos(u), dep));
            if self.arrive[u] < dep - 1e-12 {
                rev.push((grid.pos(u), self.arrive[u]));
            }
            hop = self.parent[u];
        }
        rev.reverse();
        rev.into_iter().unzip()
    }
}

/// The search's nodes: square cells of side `h` over the bounds, then the start (`n`) and the
/// goal (`n + 1`).
struct Cells {
    min: DVec2,
    bounds: crate::geometry::Bounds,
    h: f64,
    nx: usize,
    ny: usize,
    n: usize,
    start: DVec2,
    goal: DVec2,
    /// The moves from a cell: every offset within three cells in a direction of its own.
    offsets: Vec<(i64, i64)>,
}

impl Cells {
    /// About [`CELLS`] cells over `d`'s bounds, none smaller than a quarter of `step_max`.
    fn over(d: &Drive<'_>) -> Self {
        let size = d.bounds.max - d.bounds.min;
        let h = (size.x * size.y / CELLS)
            .sqrt()
            .max(d.params.step_max / 4.0)
            .max(1e-6);
        let (nx, ny) = (
            ((size.x / h).ceil() as usize).max(1),
            ((size.y / h).ceil() as usize).max(1),
        );
        let mut offsets: Vec<(i64, i64)> = Vec::new();
        for dj in -3i64..=3 {
            for di in -3i64..=3 {
                if (di, dj) != (0, 0) && gcd(di.abs(), dj.abs()) == 1 {
                    offsets.push((di, dj));
                }
            }
        }
        Self {
            min: d.bounds.min,
            bounds: d.bounds,
            h,
            nx,
            ny,
            n: nx * ny,
            start: d.start,
            goal: d.goal,
            offsets,
        }
    }

    fn start(&self) -> usize {
        self.n
    }

    fn goal(&self) -> usize {
        self.n + 1
    }

    fn centre(&self, c: usize) -> DVec2 {
        self.min
            + DVec2::new(
                ((c % self.nx) as f64 + 0.5) * self.h,
                ((c / self.nx) as f64 + 0.5) * self.h,
            )
    }

    fn pos(&self, v: usize) -> DVec2 {
        if v == self.start() {
            self.start
        } else if v == self.goal() {
            self.goal
        } else {
            self.centre(v)
        }
    }

    /// The cell `(i, j)` if it is on the grid.
    fn cell(&self, a: i64, b: i64) -> Option<usize> {
        (a >= 0 && b >= 0 && a < self.nx as i64 && b < self.ny as i64)
            .then(|| b as usize * self.nx + a as usize)
    }

    /// Where a move from `node` may lead: its offsets (from the start also its own cell and
    /// the eight around it), and the goal when `beyond` (the distance past the goal's
    /// tolerance) is within three diagonal cells; never a cell whose centre is out of bounds.
    fn targets(&self, node: usize, beyond: f64) -> Vec<usize> {
        let mut targets: Vec<usize> = Vec::with_capacity(self.offsets.len() + 1);
        let (i, j) = if node == self.start() {
            let v = (self.start - self.min) / self.h;
            (v.x.floor() as i64, v.y.floor() as i64)
        } else {
            ((node % self.nx) as i64, (node / self.nx) as i64)
        };
        if node == self.start() {
            for dj in -1..=1 {
                for di in -1..=1 {
                    targets.extend(self.cell(i + di, j + dj));
                }
            }
        }
        for &(di, dj) in &self.offsets {
            targets.extend(self.cell(i + di, j + dj));
        }
        // The last row and column of cells may reach past the bounds.
        targets.retain(|&v| self.bounds.contains(self.centre(v)));
        if beyond <= 3.0 * self.h * std::f64::consts::SQRT_2 {
            targets.push(self.goal());
        }
        targets
    }
}

/// The run's result from its path and times: metrics (judged over time in a moving scene).
fn result(
    d: &Drive<'_>,
    clock: web_time::Instant,
    path: Vec<DVec2>,
    times: Vec<f64>,
    outcome: Outcome,
) -> PlanResult {
    let moving = d.motion().moving();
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
    if moving {
        judge_over_time(&mut metrics, &path, &times, d);
    }
    PlanResult {
        planner: "spacetime".to_string(),
        improvements: Toggles::default(),
        outcome,
        path,
        steps,
        events: Vec::new(),
        metrics,
        times: if moving { times } else { Vec::new() },
    }
}
