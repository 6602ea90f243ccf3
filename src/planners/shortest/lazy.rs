//! The lazy search: A* that opens a disc's tangents and arcs only when the search reaches
//! it, so a path through a crowd touches few of its discs.

use std::collections::BinaryHeap;

use glam::DVec2;

use super::corners::Walls;
use super::disc_grid::DiscGrid;
use super::graph::*;
use crate::geometry::{Bounds, Obstacle};
use crate::metrics::segment_distance;

/// The tangent graph built as the search needs it (ours): A* from the start with the straight
/// distance to the goal as its (consistent) estimate. A disc's nodes (its tangent points with
/// the start, the goal and every other disc, in the eager graph's order) and its free arcs are
/// made when the search first reaches the disc; a tangent segment is tested for collision only
/// when the search relaxes it. The nodes, edges and lengths are the eager graph's, so the
/// length found is the same; the work is that of the discs the search reaches.
pub(super) struct Lazy<'a> {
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
    pub(super) fn new(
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

    pub(super) fn point_free(&self, p: DVec2) -> bool {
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

    pub(super) fn segment_free(&self, a: DVec2, b: DVec2) -> bool {
        let tol = self.tol;
        !self.near.any_on_segment(self.discs, a, b, |o| {
            segment_distance(a, b, o.center) < o.radius - tol
        }) && self.walls.segment_free(a, b)
    }

    /// A node at `p` on disc `i` with rank `rank` there (the eager insertion order).
    pub(super) fn add_node(&mut self, i: usize, rank: usize, p: DVec2) -> usize {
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
    pub(super) fn pair(&mut self, i: usize, j: usize) {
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
    pub(super) fn expand_start(&mut self) {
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
    pub(super) fn open_disc(&mut self, i: usize) {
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
    pub(super) fn edges(&mut self, u: usize) -> Vec<(usize, f64, Edge)> {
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

    pub(super) fn solve(mut self) -> Option<ShortestPath> {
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
