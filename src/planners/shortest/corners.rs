//! Shapes in the exact shortest path (ours): the tangent graph of
//! [`shortest`](super) is built over discs, so a box, wall or polygon enters it twice.
//!
//! - As *corner discs*: a shortest path among polygons grown by a radius `r` bends only on the
//!   rounded corners of the grown outline, which are arcs of radius `r` about the convex
//!   vertices (convex as seen from the free side: for a hole, the reflex ones). So every such
//!   vertex becomes a disc of radius `r` in the graph, and the bitangents, start and goal
//!   tangents and arcs between those discs are the candidate edges. For `r = 0` (a polygon as
//!   the file gives it, searched without the hair) a corner disc is a point, where the path may
//!   turn.
//! - As *walls* ([`Walls`]): a corner disc lies inside its grown shape, but the shape is more
//!   than its corners, so every node, segment and arc is also tested against the real shapes
//!   (exactly: signed distance for points, [`segment_enters`] for segments, and for arcs the
//!   circle is cut where it can cross the grown outline and each piece is tested at its middle).
//!
//! A scene with discs only makes no corner discs and no walls, so its graph is the one it
//! always was (the golden files stay bit for bit).

use std::borrow::Cow;
use std::f64::consts::TAU;

use glam::DVec2;

use super::disc_grid::DiscGrid;
use crate::geometry::{distance_point_circle, segment_enters, Obstacle};
use crate::shape::ring_area;

/// The shaped obstacles of a scene with their index.
pub(crate) struct Walls {
    shapes: Vec<Obstacle>,
    grid: DiscGrid,
    tol: f64,
}

/// Split `all` into the discs of the tangent graph (every disc, in order, then the corner
/// discs of every shape) and the shapes themselves. Borrows when there is no shape.
pub(crate) fn split(all: &[Obstacle], tol: f64) -> (Cow<'_, [Obstacle]>, Walls) {
    if all.iter().all(Obstacle::is_disc) {
        return (Cow::Borrowed(all), Walls::new(Vec::new(), tol));
    }
    let mut circles: Vec<Obstacle> = all.iter().filter(|o| o.is_disc()).cloned().collect();
    let shapes: Vec<Obstacle> = all.iter().filter(|o| !o.is_disc()).cloned().collect();
    for o in &shapes {
        corner_discs(o, &mut circles);
    }
    (Cow::Owned(circles), Walls::new(shapes, tol))
}

/// The discs of radius `o.radius` about `o`'s corners that face the free side.
pub(crate) fn corner_discs(o: &Obstacle, out: &mut Vec<Obstacle>) {
    let Some(shape) = &o.shape else {
        out.push(o.clone());
        return;
    };
    for (k, ring) in shape.rings().iter().enumerate() {
        let n = ring.len();
        if n < 3 {
            continue;
        }
        let sense = ring_area(ring).signum();
        // The outer ring's material is on its inside, a hole's on its outside.
        let sense = if k == 0 { sense } else { -sense };
        for i in 0..n {
            let (p, v, q) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
            let turn = (v - p).perp_dot(q - v) * sense;
            if turn > 0.0 {
                out.push(Obstacle::disc(o.center + v, o.radius));
            }
        }
    }
}

impl Walls {
    fn new(shapes: Vec<Obstacle>, tol: f64) -> Self {
        // The grid indexes discs: give it, per shape, a disc about its bounding box's centre
        // that holds the box (same index), and test the shape itself.
        let proxies: Vec<Obstacle> = shapes
            .iter()
            .map(|o| {
                let (lo, hi) = o.bbox();
                Obstacle::disc((lo + hi) / 2.0, ((hi - lo) / 2.0).max_element())
            })
            .collect();
        Self {
            grid: DiscGrid::new(&proxies),
            shapes,
            tol,
        }
    }

    /// Whether there are no shapes (every test passes).
    pub(crate) fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }

    /// `p` is not deeper than the tolerance inside any shape.
    pub(crate) fn point_free(&self, p: DVec2) -> bool {
        self.is_empty()
            || !self
                .grid
                .any_at(&self.shapes, p, |o| distance_point_circle(p, o) < -self.tol)
    }

    /// The segment `a`-`b` enters no shape deeper than the tolerance.
    pub(crate) fn segment_free(&self, a: DVec2, b: DVec2) -> bool {
        self.is_empty()
            || !self
                .grid
                .any_on_segment(&self.shapes, a, b, |o| segment_enters(a, b, o, self.tol))
    }

    /// The arc of the circle `(c, r)` from angle `a0` over `sweep` (either sign) enters no
    /// shape deeper than the tolerance. Its ends are nodes, already tested.
    pub(crate) fn arc_free(&self, c: DVec2, r: f64, a0: f64, sweep: f64) -> bool {
        if self.is_empty() || r <= 0.0 || sweep == 0.0 {
            return true;
        }
        let (lo, hi) = (c - DVec2::splat(r), c + DVec2::splat(r));
        // The arc's own start: angles below are relative to it, in [0, |sweep|].
        let (from, width) = if sweep > 0.0 {
            (a0, sweep)
        } else {
            (a0 + sweep, -sweep)
        };
        self.shapes.iter().all(|o| {
            let (olo, ohi) = o.bbox();
            if olo.x > hi.x || olo.y > hi.y || ohi.x < lo.x || ohi.y < lo.y {
                return true;
            }
            let mut cuts = vec![0.0, width];
            for a in crossings(c, r, o) {
                let rel = (a - from).rem_euclid(TAU);
                if rel > 0.0 && rel < width {
                    cuts.push(rel);
                }
            }
            cuts.sort_by(f64::total_cmp);
            cuts.windows(2).all(|w| {
                let mid = from + (w[0] + w[1]) / 2.0;
                let p = c + DVec2::new(mid.cos(), mid.sin()) * r;
                distance_point_circle(p, o) >= -self.tol
            })
        })
    }
}

/// Angles at which the circle `(c, r)` may cross the outline of `o` grown by its radius: where
/// it meets an edge, an edge moved out by the radius on either side, or a circle of that
/// radius about a vertex; and where it comes nearest to each of those (tangency).
fn crossings(c: DVec2, r: f64, o: &Obstacle) -> Vec<f64> {
    let Some(shape) = &o.shape else {
        return Vec::new();
    };
    let grow = o.radius;
    let mut out = Vec::new();
    let angle = |p: DVec2| (p - c).y.atan2((p - c).x);
    for &(a, b) in shape.edges() {
        let (a, b) = (o.center + a, o.center + b);
        let d = b - a;
        let len = d.length();
        if len == 0.0 {
            continue;
        }
        let n = d.perp() / len;
        let offsets: &[f64] = if grow > 0.0 {
            &[0.0, 1.0, -1.0]
        } else {
            &[0.0]
        };
        for &s in offsets {
            let (p, q) = (a + n * (s * grow), b + n * (s * grow));
            for t in circle_segment(c, r, p, q) {
                out.push(angle(p + (q - p) * t));
            }
            let t = ((c - p).dot(d) / (len * len)).clamp(0.0, 1.0);
            let foot = p + d * t;
            if foot != c {
                out.push(angle(foot));
            }
        }
        if grow > 0.0 {
            let v = a - c;
            let dist = v.length();
            if dist > 0.0 {
                let base = v.y.atan2(v.x);
                out.push(base);
                out.push(base + std::f64::consts::PI);
                let cos = (r * r + dist * dist - grow * grow) / (2.0 * r * dist);
                if cos.abs() <= 1.0 {
                    let half = cos.acos();
                    out.push(base - half);
                    out.push(base + half);
                }
            }
        }
    }
    out
}

/// Parameters `t` in `[0, 1]` where the segment `p`-`q` meets the circle `(c, r)`.
fn circle_segment(c: DVec2, r: f64, p: DVec2, q: DVec2) -> Vec<f64> {
    let d = q - p;
    let f = p - c;
    let a = d.length_squared();
    if a == 0.0 {
        return Vec::new();
    }
    let b = f.dot(d);
    let disc = b * b - a * (f.length_squared() - r * r);
    if disc < 0.0 {
        return Vec::new();
    }
    let s = disc.sqrt();
    [(-b - s) / a, (-b + s) / a]
        .into_iter()
        .filter(|t| (0.0..=1.0).contains(t))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::{Shape, Spec};

    fn square(r: f64) -> Obstacle {
        Obstacle::shaped(
            DVec2::new(5.0, 5.0),
            Shape::new(Spec::Box {
                size: DVec2::new(2.0, 2.0),
                yaw: 0.0,
            }),
        )
        .grown(r)
    }

    #[test]
    fn a_box_has_four_corner_discs_and_a_hole_its_reflex_corners() {
        let mut out = Vec::new();
        corner_discs(&square(0.5), &mut out);
        assert_eq!(out.len(), 4, "a box has four convex corners: {out:?}");
        assert!(out.iter().all(|d| d.radius == 0.5), "radius is the growth");
        // A square ring with a square hole: the hole's corners are reflex for the material,
        // so only the outer four count.
        let ring = |h: f64| {
            vec![
                DVec2::new(-h, -h),
                DVec2::new(h, -h),
                DVec2::new(h, h),
                DVec2::new(-h, h),
            ]
        };
        let framed = Obstacle::shaped(
            DVec2::ZERO,
            Shape::new(Spec::Polygon {
                rings: vec![ring(3.0), ring(1.0)],
            }),
        );
        let mut out = Vec::new();
        corner_discs(&framed, &mut out);
        assert_eq!(
            out.len(),
            4,
            "only the outer corners face the free side: {out:?}"
        );
    }

    #[test]
    fn an_arc_about_a_corner_is_free_only_outside_the_box() {
        let o = square(0.5);
        let walls = Walls::new(vec![o], 1e-9);
        // The corner (6, 6): the free quarter of its circle runs from 0 to pi/2.
        let c = DVec2::new(6.0, 6.0);
        assert!(walls.arc_free(c, 0.5, 0.0, std::f64::consts::FRAC_PI_2));
        assert!(walls.arc_free(c, 0.5, std::f64::consts::FRAC_PI_2, -0.3));
        assert!(
            !walls.arc_free(c, 0.5, 0.0, -0.3),
            "below 0 the arc is inside"
        );
        assert!(
            !walls.arc_free(c, 0.5, 1.0, 1.0),
            "past pi/2 the arc is inside"
        );
    }
}
