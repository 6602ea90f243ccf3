//! What both searches share: the solved path, the graph's edges, the arcs of a disc that
//! are free, the tangents between two discs, reading a path back, and the heap's entries.

use std::cmp::Ordering;
use std::f64::consts::{PI, TAU};

use glam::DVec2;

use super::corners::Walls;
use crate::geometry::{Bounds, Obstacle};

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
    /// Ours: whether `disc` lies wholly outside the ellipse of the points `p` with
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

/// Relative growth of the discs for the search (see [`shortest_in`]).
pub(super) const HAIR: f64 = 1e-7;

#[derive(Debug, Clone, Copy)]
pub(super) enum Edge {
    Segment,
    /// Along disc `disc` counter-clockwise from angle `from` by `sweep` radians (negative:
    /// clockwise).
    Arc {
        disc: usize,
        from: f64,
        sweep: f64,
    },
}

/// Wrap an angle to `[0, 2 pi)`.
pub(super) fn wrap_0_tau(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    if w >= TAU {
        0.0
    } else {
        w
    }
}

pub(super) fn rotate(v: DVec2, angle: f64) -> DVec2 {
    let (s, c) = angle.sin_cos();
    DVec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// The arcs of disc `i` between angularly consecutive nodes `(angle, node)` (sorted by
/// angle) where the arc is free, each way, as `push(from, to, length, edge)`; a point
/// obstacle joins its nodes at no length. The whole-graph and the lazy search both build their
/// arcs here, in the same order (the lazy search equals the eager one to the bit).
pub(super) fn disc_arcs(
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
pub(super) fn blocked_intervals(
    discs: &[Obstacle],
    bounds: &Bounds,
    tol: f64,
    i: usize,
) -> Vec<(f64, f64)> {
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
pub(super) fn read_back(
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
pub(super) fn push_arc(path: &mut Vec<DVec2>, c: DVec2, r: f64, from: f64, sweep: f64, b: &Bounds) {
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
pub(super) fn arc_free(a0: f64, sweep: f64, blocked: &[(f64, f64)]) -> bool {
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
pub(super) fn tangents(c1: DVec2, r1: f64, c2: DVec2, r2: f64, inner: bool) -> Vec<(DVec2, DVec2)> {
    tangent_pair(c1, r1, c2, r2, inner).map_or_else(Vec::new, |p| p.to_vec())
}

/// [`tangents`] without an allocation: both tangents, or `None`.
pub(super) fn tangent_pair(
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
pub(super) struct State {
    pub(super) cost: f64,
    pub(super) node: usize,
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
