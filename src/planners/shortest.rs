//! The exact shortest collision-free path for a point among discs, inside the bounds: the
//! yardstick every other planner is measured against (ours; not in the paper).
//!
//! - [`shortest_path`]: validate a scenario and solve it; `None` inside means unreachable.
//! - [`shortest_in`]: the same on already validated inputs (any disc list, e.g. inflated).
//! - [`ShortestPath`]: the exact length, the turning points and a drawable polyline.
//! - [`plan_shortest`]: the result in the common [`PlanResult`] shape (outcome `reached` or
//!   `unreachable`).
//!
//! Method: the *tangent visibility graph*. A shortest path among discs consists of straight
//! segments tangent to discs and arcs of disc boundaries; its nodes are start, goal and every
//! tangent point of a bitangent (four per pair of discs: two outer, two inner) or of a tangent
//! from start or goal (two per disc). A segment is an edge when it enters no disc (touching is
//! allowed: the yardstick is the limit for a point); consecutive tangent points on a disc are
//! joined by an arc when the arc is not covered by another disc and stays inside the bounds.
//! Dijkstra over this graph gives the exact length. The bounds rectangle is convex, so a path
//! never bends at it: it only restricts where tangent points and arcs may lie.
//!
//! The polyline [`ShortestPath::path`] draws each arc as a *circumscribed* polygon (corners at
//! angles of at most [`ARC_STEP`]), so it touches the disc without entering it and is longer
//! than the exact curve by a factor `tan(a/2)/(a/2)`, under 3e-5 for 1 degree.
//!
//! Search: A* from the start with the straight distance to the goal as its estimate, over the
//! graph built as the search reaches it ([`shortest_in`]): a disc's tangent points and arcs
//! are made when the search first reaches the disc, a segment is tested for collision when
//! the search relaxes it. The nodes, edges and lengths are those of the whole graph
//! ([`shortest_in_eager`], Dijkstra over every bitangent: tested equal to the bit on random
//! scenes), so the length is the same; the work is that of the discs the search reaches.
//! Cost (native, clutter at 0.03 discs per m2): about 0.2 ms for 40 discs, 7 ms for 400 and
//! 50-60 ms for 1000, against 2 ms, 0.45 s and seconds for the whole graph (README;
//! `cargo run --release --example beyond_cost`).

use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::{PI, TAU};

use glam::DVec2;

use super::corners::{self, Walls};
use super::disc_grid::DiscGrid;
use crate::error::Error;
use crate::geometry::{distance_point_circle, Bounds, Obstacle};
use crate::metrics::{segment_distance, Metrics};
use crate::params::Improvements;
use crate::scenario::Scenario;
use crate::sim::{Outcome, PlanResult};
use crate::spatial::ObstacleSet;

/// Largest angle (radians) between corners of an arc's drawn polygon: 1 degree.
pub const ARC_STEP: f64 = PI / 180.0;

/// The solved shortest path.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortestPath {
    /// Exact length of the optimal curve (segments plus arcs), in metres.
    pub length: f64,
    /// The path's turning points: start, tangent points in order, goal.
    pub vertices: Vec<DVec2>,
    /// A drawable polyline that never enters a disc (arcs as circumscribed polygons).
    pub path: Vec<DVec2>,
    /// Time to build and search the graph (ms).
    pub time_ms: f64,
}

impl ShortestPath {
    /// Ours (issue 19): whether `disc` lies wholly outside the ellipse of the points `p` with
    /// `|p - start| + |p - goal| <= length` (with a margin over the search's hair). No path
    /// as short as this one can touch such a disc, so adding, removing or moving it (from and
    /// to such places) leaves this the shortest path: the live yardstick skips its search.
    #[must_use]
    pub fn beyond_reach(
        &self,
        start: DVec2,
        goal: DVec2,
        bounds: &Bounds,
        disc: &Obstacle,
    ) -> bool {
        let margin = 4.0 * HAIR * bounds.size().max_element().max(1.0) + 1e-9 * self.length;
        (disc.center - start).length() + (disc.center - goal).length()
            - 2.0 * (disc.bounding_radius() + margin)
            > self.length + margin
    }
}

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

/// Ours (issue 34): among polygons that are not grown (a grid map, an any-angle problem), the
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
    // Ours (issue 34): a start or goal on a shape (a grid vertex of an any-angle problem):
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

/// Relative growth of the discs for the search (see [`shortest_in`]).
const HAIR: f64 = 1e-7;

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
        improvements: Improvements::TRADITIONAL,
        outcome,
        path,
        steps,
        events: Vec::new(),
        metrics,
        times: Vec::new(),
    }
}

#[derive(Debug, Clone, Copy)]
enum Edge {
    Segment,
    /// Along disc `disc` counter-clockwise from angle `from` by `sweep` radians (negative:
    /// clockwise).
    Arc {
        disc: usize,
        from: f64,
        sweep: f64,
    },
}

struct Graph<'a> {
    discs: &'a [Obstacle],
    walls: &'a Walls,
    bounds: Bounds,
    points: Vec<DVec2>,
    adj: Vec<Vec<(usize, f64, Edge)>>,
    /// Which disc a node lies on and at which angle (start and goal: none).
    on_disc: Vec<Vec<(f64, usize)>>,
    near: DiscGrid,
    tol: f64,
}

/// Wrap an angle to `[0, 2 pi)`.
fn wrap_0_tau(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    if w >= TAU {
        0.0
    } else {
        w
    }
}

fn rotate(v: DVec2, angle: f64) -> DVec2 {
    let (s, c) = angle.sin_cos();
    DVec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

impl<'a> Graph<'a> {
    fn build(
        start: DVec2,
        goal: DVec2,
        bounds: &Bounds,
        discs: &'a [Obstacle],
        walls: &'a Walls,
    ) -> Self {
        let scale = bounds.size().max_element().max(1.0);
        let mut g = Self {
            discs,
            walls,
            bounds: *bounds,
            points: vec![start, goal],
            adj: vec![Vec::new(), Vec::new()],
            on_disc: vec![Vec::new(); discs.len()],
            near: DiscGrid::new(discs),
            tol: 1e-9 * scale,
        };
        g.try_segment(0, 1, start, goal);
        // Tangents from start and goal to every disc.
        for (endpoint, p) in [(0usize, start), (1usize, goal)] {
            for (i, d) in discs.iter().enumerate() {
                for (_, q) in tangents(p, 0.0, d.center, d.radius, false) {
                    if !g.point_free(q) {
                        continue;
                    }
                    let a = g.add_point(Some(i), q);
                    g.try_segment(endpoint, a, p, q);
                }
            }
        }
        // Bitangents between every pair of discs.
        for i in 0..discs.len() {
            for j in i + 1..discs.len() {
                let (a, b) = (&discs[i], &discs[j]);
                let both_points = a.radius == 0.0 || b.radius == 0.0;
                let mut pairs = tangents(a.center, a.radius, b.center, b.radius, false);
                if !both_points {
                    pairs.extend(tangents(a.center, a.radius, b.center, b.radius, true));
                }
                for (pa, pb) in pairs {
                    if !g.point_free(pa) || !g.point_free(pb) {
                        continue;
                    }
                    let na = g.add_point(Some(i), pa);
                    let nb = g.add_point(Some(j), pb);
                    g.try_segment(na, nb, pa, pb);
                }
            }
        }
        g.add_arcs();
        g
    }

    /// A node at `p` (on disc `disc`, if any).
    fn add_point(&mut self, disc: Option<usize>, p: DVec2) -> usize {
        let id = self.points.len();
        self.points.push(p);
        self.adj.push(Vec::new());
        if let Some(i) = disc {
            let c = self.discs[i].center;
            let angle = wrap_0_tau((p - c).y.atan2((p - c).x));
            self.on_disc[i].push((angle, id));
        }
        id
    }

    /// Inside the bounds and not strictly inside any disc.
    fn point_free(&self, p: DVec2) -> bool {
        let b = &self.bounds;
        if p.x < b.min.x - self.tol
            || p.x > b.max.x + self.tol
            || p.y < b.min.y - self.tol
            || p.y > b.max.y + self.tol
        {
            return false;
        }
        !self.near.any_on_segment(self.discs, p, p, |o| {
            (p - o.center).length() < o.radius - self.tol
        }) && self.walls.point_free(p)
    }

    /// Add the segment `a`-`b` between nodes `na`, `nb` when it enters no disc (its ends are
    /// already known to be free).
    fn try_segment(&mut self, na: usize, nb: usize, a: DVec2, b: DVec2) {
        let tol = self.tol;
        let blocked = self.near.any_on_segment(self.discs, a, b, |o| {
            segment_distance(a, b, o.center) < o.radius - tol
        });
        if !blocked && self.walls.segment_free(a, b) {
            let len = (b - a).length();
            self.adj[na].push((nb, len, Edge::Segment));
            self.adj[nb].push((na, len, Edge::Segment));
        }
    }

    /// Arcs between angularly consecutive nodes of each disc, where the arc is free.
    fn add_arcs(&mut self) {
        for i in 0..self.discs.len() {
            let mut nodes = std::mem::take(&mut self.on_disc[i]);
            if nodes.len() < 2 {
                self.on_disc[i] = nodes;
                continue;
            }
            nodes.sort_by(|x, y| x.0.total_cmp(&y.0));
            let adj = &mut self.adj;
            disc_arcs(
                i,
                self.discs,
                self.walls,
                &self.bounds,
                self.tol,
                &nodes,
                |a, b, len, e| {
                    adj[a].push((b, len, e));
                },
            );
            self.on_disc[i] = nodes;
        }
    }

    fn solve(&self) -> Option<ShortestPath> {
        let n = self.points.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut prev: Vec<Option<(usize, Edge)>> = vec![None; n];
        let mut heap = BinaryHeap::new();
        dist[0] = 0.0;
        heap.push(State { cost: 0.0, node: 0 });
        while let Some(State { cost, node }) = heap.pop() {
            if node == 1 {
                break;
            }
            if cost > dist[node] {
                continue;
            }
            for &(next, len, edge) in &self.adj[node] {
                let c = cost + len;
                if c < dist[next] {
                    dist[next] = c;
                    prev[next] = Some((node, edge));
                    heap.push(State {
                        cost: c,
                        node: next,
                    });
                }
            }
        }
        if !dist[1].is_finite() {
            return None;
        }
        // Read the chain back from the goal.
        read_back(&self.points, &prev, dist[1], self.discs, &self.bounds)
    }
}

/// The tangent graph built as the search needs it (ours): A* from the start with the straight
/// distance to the goal as its (consistent) estimate. A disc's nodes (its tangent points with
/// the start, the goal and every other disc, in the eager graph's order) and its free arcs are
/// made when the search first reaches the disc; a tangent segment is tested for collision only
/// when the search relaxes it. The nodes, edges and lengths are the eager graph's, so the
/// length found is the same; the work is that of the discs the search reaches.
struct Lazy<'a> {
    discs: &'a [Obstacle],
    walls: &'a Walls,
    bounds: Bounds,
    near: DiscGrid,
    tol: f64,
    points: Vec<DVec2>,
    /// Per node: the other end of its tangent segment, with the segment's canonical ends
    /// (`None` for start and goal, which have many).
    partner: Vec<Option<(usize, DVec2, DVec2)>>,
    /// Per node: its disc and angle there.
    place: Vec<Option<(usize, f64)>>,
    /// Per node: its arcs (to the angular neighbours on its disc), once the disc is open.
    arcs: Vec<Vec<(usize, f64, Edge)>>,
    /// Per disc: its nodes `(rank, node)` in the eager graph's insertion order, and whether
    /// it is open (all its nodes and arcs made).
    on_disc: Vec<Vec<(usize, usize)>>,
    open: Vec<bool>,
    /// The start's tangent nodes (made at its expansion).
    from_start: Vec<(usize, DVec2)>,
    goal: DVec2,
}

impl<'a> Lazy<'a> {
    fn new(
        start: DVec2,
        goal: DVec2,
        bounds: &Bounds,
        discs: &'a [Obstacle],
        walls: &'a Walls,
    ) -> Self {
        let scale = bounds.size().max_element().max(1.0);
        Self {
            discs,
            walls,
            bounds: *bounds,
            near: DiscGrid::new(discs),
            tol: 1e-9 * scale,
            points: vec![start, goal],
            partner: vec![None, None],
            place: vec![None, None],
            arcs: vec![Vec::new(), Vec::new()],
            on_disc: vec![Vec::new(); discs.len()],
            open: vec![false; discs.len()],
            from_start: Vec::new(),
            goal,
        }
    }

    fn point_free(&self, p: DVec2) -> bool {
        let b = &self.bounds;
        if p.x < b.min.x - self.tol
            || p.x > b.max.x + self.tol
            || p.y < b.min.y - self.tol
            || p.y > b.max.y + self.tol
        {
            return false;
        }
        !self.near.any_at(self.discs, p, |o| {
            (p - o.center).length() < o.radius - self.tol
        }) && self.walls.point_free(p)
    }

    fn segment_free(&self, a: DVec2, b: DVec2) -> bool {
        let tol = self.tol;
        !self.near.any_on_segment(self.discs, a, b, |o| {
            segment_distance(a, b, o.center) < o.radius - tol
        }) && self.walls.segment_free(a, b)
    }

    /// A node at `p` on disc `i` with rank `rank` there (the eager insertion order).
    fn add_node(&mut self, i: usize, rank: usize, p: DVec2) -> usize {
        let id = self.points.len();
        let c = self.discs[i].center;
        self.points.push(p);
        self.partner.push(None);
        self.place
            .push(Some((i, wrap_0_tau((p - c).y.atan2((p - c).x)))));
        self.arcs.push(Vec::new());
        self.on_disc[i].push((rank, id));
        id
    }

    /// The nodes of the pair `(i, j)`, `i < j`, as the eager loop makes them (once: when the
    /// first of the two discs opens).
    fn pair(&mut self, i: usize, j: usize) {
        let (a, b) = (&self.discs[i], &self.discs[j]);
        let outer = tangent_pair(a.center, a.radius, b.center, b.radius, false);
        let inner = if a.radius == 0.0 || b.radius == 0.0 {
            None
        } else {
            tangent_pair(a.center, a.radius, b.center, b.radius, true)
        };
        let all = outer
            .into_iter()
            .flatten()
            .chain(inner.into_iter().flatten());
        for (k, (pa, pb)) in all.enumerate() {
            if self.point_free(pa) && self.point_free(pb) {
                // Ranks after the start's and goal's (2 each): by partner disc, then tangent.
                let na = self.add_node(i, 4 + 4 * j + k, pa);
                let nb = self.add_node(j, 4 + 4 * i + k, pb);
                self.partner[na] = Some((nb, pa, pb));
                self.partner[nb] = Some((na, pa, pb));
            }
        }
    }

    /// Make the start's tangent nodes on every disc (its expansion).
    fn expand_start(&mut self) {
        let start = self.points[0];
        for i in 0..self.discs.len() {
            let d = &self.discs[i];
            let mut rank = 0;
            for (_, q) in tangents(start, 0.0, d.center, d.radius, false) {
                if self.point_free(q) {
                    let id = self.add_node(i, rank, q);
                    rank += 1;
                    self.partner[id] = Some((0, start, q));
                    self.from_start.push((id, q));
                }
            }
        }
    }

    /// Open disc `i`: its goal tangents, every pair, then its arcs (as the eager graph).
    fn open_disc(&mut self, i: usize) {
        self.open[i] = true;
        let goal = self.goal;
        let d = &self.discs[i];
        for (k, (_, q)) in tangents(goal, 0.0, d.center, d.radius, false)
            .into_iter()
            .enumerate()
        {
            if self.point_free(q) {
                let id = self.add_node(i, 2 + k, q);
                self.partner[id] = Some((1, goal, q));
            }
        }
        for j in 0..self.discs.len() {
            if j != i && !self.open[j] {
                self.pair(i.min(j), i.max(j));
            }
        }
        let mut nodes: Vec<(f64, usize, usize)> = self.on_disc[i]
            .iter()
            .map(|&(rank, id)| (self.place[id].map_or(0.0, |p| p.1), rank, id))
            .collect();
        // The eager graph sorts by angle, stably over its insertion order.
        nodes.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        let nodes: Vec<(f64, usize)> = nodes.into_iter().map(|(a, _, id)| (a, id)).collect();
        let arcs = &mut self.arcs;
        disc_arcs(
            i,
            self.discs,
            self.walls,
            &self.bounds,
            self.tol,
            &nodes,
            |a, b, len, e| {
                arcs[a].push((b, len, e));
            },
        );
    }

    /// The edges out of `u`, made as needed: `(next, length, edge)`.
    fn edges(&mut self, u: usize) -> Vec<(usize, f64, Edge)> {
        let mut out = Vec::new();
        if u == 0 {
            let (start, goal) = (self.points[0], self.points[1]);
            if self.segment_free(start, goal) {
                out.push((1, (goal - start).length(), Edge::Segment));
            }
            self.expand_start();
            for &(id, q) in &self.from_start {
                if self.segment_free(start, q) {
                    out.push((id, (q - start).length(), Edge::Segment));
                }
            }
            return out;
        }
        if let Some((i, _)) = self.place[u] {
            if !self.open[i] {
                self.open_disc(i);
            }
        }
        if let Some((v, a, b)) = self.partner[u] {
            if self.segment_free(a, b) {
                out.push((v, (b - a).length(), Edge::Segment));
            }
        }
        out.extend(self.arcs[u].iter().copied());
        out
    }

    fn solve(mut self) -> Option<ShortestPath> {
        let goal = self.goal;
        let mut dist: Vec<f64> = vec![f64::INFINITY; 2];
        let mut prev: Vec<Option<(usize, Edge)>> = vec![None; 2];
        let mut done: Vec<bool> = vec![false; 2];
        let mut heap = BinaryHeap::new();
        dist[0] = 0.0;
        heap.push(State {
            cost: (goal - self.points[0]).length(),
            node: 0,
        });
        while let Some(State { node, .. }) = heap.pop() {
            if done[node] {
                continue;
            }
            done[node] = true;
            if node == 1 {
                break;
            }
            let g = dist[node];
            for (next, len, edge) in self.edges(node) {
                let n = self.points.len();
                if dist.len() < n {
                    dist.resize(n, f64::INFINITY);
                    prev.resize(n, None);
                    done.resize(n, false);
                }
                let c = g + len;
                if c < dist[next] && !done[next] {
                    dist[next] = c;
                    prev[next] = Some((node, edge));
                    heap.push(State {
                        cost: c + (goal - self.points[next]).length(),
                        node: next,
                    });
                }
            }
        }
        if !dist[1].is_finite() {
            return None;
        }
        read_back(&self.points, &prev, dist[1], self.discs, &self.bounds)
    }
}

/// The arcs of disc `i` between angularly consecutive nodes `(angle, node)` (sorted by
/// angle) where the arc is free, each way, as `push(from, to, length, edge)`; a point
/// obstacle joins its nodes at no length. The whole-graph and the lazy search both build their
/// arcs here, in the same order (the lazy search equals the eager one to the bit).
fn disc_arcs(
    i: usize,
    discs: &[Obstacle],
    walls: &Walls,
    bounds: &Bounds,
    tol: f64,
    nodes: &[(f64, usize)],
    mut push: impl FnMut(usize, usize, f64, Edge),
) {
    if nodes.len() < 2 {
        return;
    }
    let d = &discs[i];
    if d.radius == 0.0 {
        // A point obstacle: all its nodes are one place.
        for w in nodes.windows(2) {
            let (a, b) = (w[0].1, w[1].1);
            let arc = Edge::Arc {
                disc: i,
                from: 0.0,
                sweep: 0.0,
            };
            push(a, b, 0.0, arc);
            push(b, a, 0.0, arc);
        }
        return;
    }
    let blocked = blocked_intervals(discs, bounds, tol, i);
    if blocked.iter().any(|&(_, w)| w >= TAU) {
        return;
    }
    let m = nodes.len();
    for k in 0..m {
        let (a0, na) = nodes[k];
        let (mut a1, nb) = nodes[(k + 1) % m];
        if k + 1 == m {
            a1 += TAU;
        }
        let sweep = a1 - a0;
        if sweep < 0.0
            || !arc_free(a0, sweep, &blocked)
            || !walls.arc_free(d.center, d.radius, a0, sweep)
        {
            continue;
        }
        let len = d.radius * sweep;
        push(
            na,
            nb,
            len,
            Edge::Arc {
                disc: i,
                from: a0,
                sweep,
            },
        );
        push(
            nb,
            na,
            len,
            Edge::Arc {
                disc: i,
                from: a1,
                sweep: -sweep,
            },
        );
    }
}

/// Angular intervals `(start, width)` of disc `i`'s boundary that lie inside another disc
/// or outside the bounds (width >= 2 pi: all of it).
fn blocked_intervals(discs: &[Obstacle], bounds: &Bounds, tol: f64, i: usize) -> Vec<(f64, f64)> {
    let d = &discs[i];
    let (c, r) = (d.center, d.radius);
    let mut out = Vec::new();
    for (j, o) in discs.iter().enumerate() {
        if j == i {
            continue;
        }
        let v = o.center - c;
        let dist = v.length();
        if dist >= r + o.radius - tol {
            continue;
        }
        if o.radius >= r + dist {
            out.push((0.0, TAU));
            return out;
        }
        if r >= o.radius + dist {
            continue;
        }
        let cos = ((r * r + dist * dist - o.radius * o.radius) / (2.0 * r * dist)).clamp(-1.0, 1.0);
        let half = cos.acos();
        out.push((wrap_0_tau(v.y.atan2(v.x) - half), 2.0 * half));
    }
    let b = bounds;
    // (inward distance from the wall to the centre, the wall's outward direction angle)
    for (inside, dir) in [
        (c.x - b.min.x, PI),
        (b.max.x - c.x, 0.0),
        (c.y - b.min.y, 1.5 * PI),
        (b.max.y - c.y, 0.5 * PI),
    ] {
        if inside >= r {
            continue;
        }
        if inside <= -r {
            out.push((0.0, TAU));
            return out;
        }
        let half = (inside / r).clamp(-1.0, 1.0).acos();
        out.push((wrap_0_tau(dir - half), 2.0 * half));
    }
    out
}

/// The path from node 0 (start) to node 1 (goal) read back from `prev`: its turning points
/// and the drawable polyline (arcs as circumscribed polygons), of exact length `length`.
fn read_back(
    points: &[DVec2],
    prev: &[Option<(usize, Edge)>],
    length: f64,
    discs: &[Obstacle],
    bounds: &Bounds,
) -> Option<ShortestPath> {
    let mut chain = Vec::new();
    let mut at = 1;
    while let Some((p, e)) = prev[at] {
        chain.push((p, at, e));
        at = p;
    }
    chain.reverse();
    let mut vertices = vec![points[0]];
    let mut path = vec![points[0]];
    for (_, to, edge) in chain {
        if let Edge::Arc { disc, from, sweep } = edge {
            let d = &discs[disc];
            if d.radius > 0.0 && sweep != 0.0 {
                push_arc(&mut path, d.center, d.radius, from, sweep, bounds);
            }
        }
        let p = points[to];
        if path.last() != Some(&p) {
            path.push(p);
        }
        if vertices.last() != Some(&p) {
            vertices.push(p);
        }
    }
    Some(ShortestPath {
        length,
        vertices,
        path,
        time_ms: 0.0,
    })
}

/// The circumscribed polygon's corners of an arc (the end point itself is pushed by the
/// caller), clamped to the bounds.
fn push_arc(path: &mut Vec<DVec2>, c: DVec2, r: f64, from: f64, sweep: f64, b: &Bounds) {
    let pieces = (sweep.abs() / ARC_STEP).ceil().max(1.0) as usize;
    let delta = sweep / pieces as f64;
    let corner = r / (delta / 2.0).cos();
    for k in 0..pieces {
        let a = from + delta * (k as f64 + 0.5);
        let p = c + DVec2::new(a.cos(), a.sin()) * corner;
        path.push(p.clamp(b.min, b.max));
    }
}

/// Whether the counter-clockwise arc from `a0` over `sweep` misses every blocked interval.
fn arc_free(a0: f64, sweep: f64, blocked: &[(f64, f64)]) -> bool {
    const EPS: f64 = 1e-12;
    blocked.iter().all(|&(s, w)| {
        // Interval start relative to the arc start, in [0, 2 pi).
        let rel = wrap_0_tau(s - a0);
        let starts_inside = rel + EPS < sweep;
        let covers_start = rel + w > TAU + EPS;
        !(starts_inside || covers_start)
    })
}

/// Common tangent segments of discs `(c1, r1)` and `(c2, r2)`: outer ones, or the inner
/// (crossing) ones when `inner`. Each is `(point on disc 1, point on disc 2)`. None when one
/// disc holds the other (outer) or the discs overlap (inner).
pub(crate) fn tangents(c1: DVec2, r1: f64, c2: DVec2, r2: f64, inner: bool) -> Vec<(DVec2, DVec2)> {
    tangent_pair(c1, r1, c2, r2, inner).map_or_else(Vec::new, |p| p.to_vec())
}

/// [`tangents`] without an allocation: both tangents, or `None`.
fn tangent_pair(
    c1: DVec2,
    r1: f64,
    c2: DVec2,
    r2: f64,
    inner: bool,
) -> Option<[(DVec2, DVec2); 2]> {
    let v = c2 - c1;
    let d = v.length();
    let cos = if inner { (r1 + r2) / d } else { (r1 - r2) / d };
    if d == 0.0 || !cos.is_finite() || cos.abs() >= 1.0 {
        return None;
    }
    let u = v / d;
    let theta = cos.acos();
    let sign2 = if inner { -1.0 } else { 1.0 };
    let at = |t: f64| {
        let n = rotate(u, t);
        (c1 + n * r1, c2 + n * (r2 * sign2))
    };
    Some([at(theta), at(-theta)])
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct State {
    cost: f64,
    node: usize,
}

impl Eq for State {}

impl Ord for State {
    fn cmp(&self, other: &Self) -> Ordering {
        // Smallest cost first; ties by node for a deterministic order.
        other
            .cost
            .total_cmp(&self.cost)
            .then_with(|| other.node.cmp(&self.node))
    }
}

impl PartialOrd for State {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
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
