//! Ours: what makes a shape unusable ([`Shape::problems`]): sizes, rings that cross
//! themselves or fold back, holes outside their polygon.

use glam::DVec2;

use crate::shape::cross;
use crate::shape::edge_grid::EdgeGrid;
use crate::shape::ring_area;
use crate::shape::segment_segment;
use crate::shape::Shape;
use crate::shape::Spec;

impl Shape {
    /// What is wrong with this shape, one message each (empty when it is usable).
    #[must_use]
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        match &self.spec {
            Spec::Box { size, yaw } => {
                for (k, v) in [size.x, size.y].into_iter().enumerate() {
                    if !v.is_finite() || v <= 0.0 {
                        out.push(format!(
                            "box.size[{k}] must be a positive finite number, got {v}"
                        ));
                    }
                }
                if !yaw.is_finite() {
                    out.push(format!("box.yaw must be a finite number, got {yaw}"));
                }
            }
            Spec::Wall { half, thickness } => {
                if !thickness.is_finite() || *thickness <= 0.0 {
                    out.push(format!(
                        "wall.thickness must be a positive finite number, got {thickness}"
                    ));
                }
                if !half.is_finite() {
                    out.push("wall.from and wall.to must be finite points".into());
                } else if *half == DVec2::ZERO {
                    out.push(
                        "wall.from and wall.to are the same point: a wall needs a length".into(),
                    );
                }
            }
            Spec::Polygon { rings } => polygon_problems(rings, &mut out),
        }
        out
    }
}

/// The problems of a polygon's rings (the outline first, then the holes): too few vertices,
/// a vertex not finite, no area, edges that cross, a hole outside the outline.
fn polygon_problems(rings: &[Vec<DVec2>], out: &mut Vec<String>) {
    for (k, ring) in rings.iter().enumerate() {
        let what = if k == 0 {
            "polygon".to_string()
        } else {
            format!("holes[{}]", k - 1)
        };
        if ring.len() < 3 {
            out.push(format!(
                "{what} needs at least 3 vertices, got {}",
                ring.len()
            ));
            continue;
        }
        if let Some((j, v)) = ring.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            out.push(format!(
                "{what}[{j}] must be finite, got [{}, {}]",
                v.x, v.y
            ));
            continue;
        }
        let flat = ring
            .iter()
            .all(|v| cross(ring[1] - ring[0], *v - ring[0]) == 0.0);
        if flat || ring_area(ring) == 0.0 && self_crossing(ring).is_none() {
            out.push(format!(
                "{what} is degenerate: its vertices enclose no area"
            ));
        } else if let Some((i, j)) = self_crossing(ring) {
            out.push(format!(
                "{what} is not simple: its edges {i} and {j} cross (edge k joins vertices k and k+1)"
            ));
        }
    }
    if out.is_empty() {
        for (k, ring) in rings.iter().enumerate().skip(1) {
            let outer = Shape::new(Spec::Polygon {
                rings: vec![rings[0].clone()],
            });
            // Inside; a vertex may touch the outline (a grid map's hole meets
            // its region's outline at a corner), an edge may not cross it.
            let outside = ring
                .iter()
                .any(|v| !outer.contains(*v) && outer.distance(*v).0 != 0.0);
            let crosses = (0..ring.len()).any(|i| {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                outer.edges.iter().any(|(c, d)| proper_cross(a, b, *c, *d))
            });
            if outside || crosses {
                out.push(format!(
                    "holes[{}] must lie inside the polygon (its vertices may touch the outline, its edges may not cross it)",
                    k - 1
                ));
            }
        }
    }
}

/// Whether the segments `a`-`b` and `c`-`d` cross at a point inside both (not at an end).
fn proper_cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (d1, d2) = (cross(b - a, c - a), cross(b - a, d - a));
    let (d3, d4) = (cross(d - c, a - c), cross(d - c, b - c));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

/// Two non-adjacent edges of `ring` that touch or cross, or adjacent ones that fold back;
/// `None` when the ring is simple. Edges are bucketed on a grid, so a map's long rings are
/// checked in about linear time.
fn self_crossing(ring: &[DVec2]) -> Option<(usize, usize)> {
    let n = ring.len();
    let edge = |k: usize| (ring[k], ring[(k + 1) % n]);
    let adjacent = |i: usize, j: usize| (i + 1) % n == j || (j + 1) % n == i;
    let edges: Vec<(DVec2, DVec2)> = (0..n).map(edge).collect();
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    for v in ring {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    let check = |i: usize, j: usize| -> bool {
        let ((a, b), (c, d)) = (edges[i], edges[j]);
        if adjacent(i, j) {
            // Adjacent edges share one vertex; they fold back when the far end of one lies
            // on the other.
            let (shared, p, q) = if (i + 1) % n == j {
                (b, a, d)
            } else {
                (a, b, c)
            };
            let (u, v) = (p - shared, q - shared);
            cross(u, v) == 0.0 && u.dot(v) > 0.0
        } else {
            segment_segment(a, b, c, d) == 0.0
        }
    };
    let Some(grid) = EdgeGrid::build(&edges, lo, hi) else {
        for i in 0..n {
            for j in i + 1..n {
                if check(i, j) {
                    return Some((i, j));
                }
            }
        }
        return None;
    };
    for k in 0..grid.nx * grid.ny {
        let items = &grid.items[grid.starts[k] as usize..grid.starts[k + 1] as usize];
        for (x, &i) in items.iter().enumerate() {
            for &j in &items[x + 1..] {
                if check(i as usize, j as usize) {
                    let (i, j) = (i.min(j) as usize, i.max(j) as usize);
                    return Some((i, j));
                }
            }
        }
    }
    None
}
