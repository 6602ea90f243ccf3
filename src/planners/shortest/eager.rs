//! The eager search: the whole visibility graph among the discs (every tangent segment and
//! every free arc) built first, then Dijkstra over it. The reference the lazy search is
//! tested against.

use std::collections::BinaryHeap;

use glam::DVec2;

use super::corners::Walls;
use super::disc_grid::DiscGrid;
use super::graph::*;
use crate::geometry::{Bounds, Obstacle};
use crate::metrics::segment_distance;

pub(super) struct Graph<'a> {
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

impl<'a> Graph<'a> {
    pub(super) fn build(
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
    pub(super) fn add_point(&mut self, disc: Option<usize>, p: DVec2) -> usize {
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
    pub(super) fn point_free(&self, p: DVec2) -> bool {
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
    pub(super) fn try_segment(&mut self, na: usize, nb: usize, a: DVec2, b: DVec2) {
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
    pub(super) fn add_arcs(&mut self) {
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

    pub(super) fn solve(&self) -> Option<ShortestPath> {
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
