//! A shape's footprint on the ground: a disc, a rectangle or the convex hull of its corners.

use glam::{DVec2, DVec3};

use crate::shape::ring_area;

/// A shape's footprint on the ground.
pub(super) enum Footprint {
    Disc(DVec2, f64),
    /// A rectangle: centre, length along `yaw`, width across.
    Rect(DVec2, f64, f64, f64),
    /// A convex polygon (counter-clockwise, at least three corners).
    Hull(Vec<DVec2>),
}

pub(super) fn z_range(points: &[DVec3]) -> (f64, f64) {
    points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.z), hi.max(p.z))
        })
}

/// The points' projection on the ground: its convex hull as a polygon (exact for a tilted
/// box or a mesh's convex footprint), or for a hull of fewer than three corners (a flat line)
/// the smallest rectangle that covers it.
pub(super) fn covering_rect(points: &[DVec3]) -> Footprint {
    let hull = convex_hull(points.iter().map(|p| p.truncate()).collect());
    if hull.len() == 1 {
        return Footprint::Disc(hull[0], 1e-3);
    }
    if hull.len() >= 3 && ring_area(&hull) > 1e-12 {
        return Footprint::Hull(hull);
    }
    let mut best: Option<(f64, DVec2, f64, f64, f64)> = None;
    for i in 0..hull.len() {
        let e = hull[(i + 1) % hull.len()] - hull[i];
        if e.length() <= 1e-12 {
            continue;
        }
        let u = e.normalize();
        let v = u.perp();
        let (mut a0, mut a1, mut b0, mut b1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for p in &hull {
            let (a, b) = (p.dot(u), p.dot(v));
            a0 = a0.min(a);
            a1 = a1.max(a);
            b0 = b0.min(b);
            b1 = b1.max(b);
        }
        let area = (a1 - a0) * (b1 - b0);
        if best.map_or(true, |b| area < b.0) {
            let c = u * (0.5 * (a0 + a1)) + v * (0.5 * (b0 + b1));
            best = Some((
                area,
                c,
                (a1 - a0).max(1e-3),
                (b1 - b0).max(1e-3),
                u.y.atan2(u.x),
            ));
        }
    }
    let (_, c, l, w, yaw) = best.expect("a hull of two or more points has an edge");
    Footprint::Rect(c, l, w, yaw)
}

/// The convex hull of `pts` (Andrew's monotone chain), counter-clockwise.
pub(super) fn convex_hull(mut pts: Vec<DVec2>) -> Vec<DVec2> {
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() <= 2 {
        return pts;
    }
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut lower: Vec<DVec2> = Vec::new();
    for p in &pts {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], *p) <= 0.0 {
            lower.pop();
        }
        lower.push(*p);
    }
    let mut upper: Vec<DVec2> = Vec::new();
    for p in pts.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], *p) <= 0.0 {
            upper.pop();
        }
        upper.push(*p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}
