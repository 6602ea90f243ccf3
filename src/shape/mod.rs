//! Ours: obstacles that are not discs: boxes, walls and polygons (with holes).
//!
//! The paper's equations need only rho(q), the distance from q to the nearest obstacle
//! surface, and its gradient (Eqs. 3-8). Every shape here answers those, in coordinates
//! relative to the obstacle's anchor (its `center`), as a region grown by a radius: an
//! obstacle is "this region plus every point within `radius` of it", so a disc is a point
//! grown by its radius and inflating any obstacle by the vehicle's radius only adds to
//! `radius` (rounded corners, exactly).
//!
//! - [`Spec`]: the shape as the scenario file states it (box, wall, polygon).
//! - [`Shape`]: its rings of vertices, bounding box and edge index; [`Shape::distance`] (signed,
//!   negative inside) with the nearest boundary point, [`Shape::segment_distance`],
//!   [`Shape::entry`] (where a segment first reaches the grown region).
//! - `checks.rs`: [`Shape::problems`], what makes a shape unusable; `edge_grid.rs`: the edge
//!   buckets of shapes with many vertices.

use glam::DVec2;

mod checks;
mod edge_grid;
use self::edge_grid::EdgeGrid;

/// A shape as the file states it, relative to its anchor.
#[derive(Debug, Clone, PartialEq)]
pub enum Spec {
    /// A rectangle `size = [w, h]` centred on the anchor, turned by `yaw` radians.
    Box {
        /// Width and height.
        size: DVec2,
        /// Counter-clockwise turn (radians).
        yaw: f64,
    },
    /// A rectangle along the segment from `anchor - half` to `anchor + half`, `thickness` across.
    Wall {
        /// Half the segment, `to - anchor`.
        half: DVec2,
        /// Full thickness.
        thickness: f64,
    },
    /// A simple polygon (`rings[0]`, either orientation) minus the holes `rings[1..]`; the
    /// anchor is the first vertex, so `rings[0][0]` is the origin.
    Polygon {
        /// Outer ring then holes, relative to the anchor.
        rings: Vec<Vec<DVec2>>,
    },
}

/// A non-disc obstacle's geometry, relative to its anchor.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// What the file said.
    pub spec: Spec,
    /// Every edge `(a, b)` of every ring.
    edges: Vec<(DVec2, DVec2)>,
    /// Bounding box of the vertices.
    lo: DVec2,
    hi: DVec2,
    grid: Option<EdgeGrid>,
    /// The anchor and the points as the file wrote them (a wall's ends, a polygon's rings in
    /// scene coordinates), so an unmoved shape is written back digit for digit.
    source: Option<(DVec2, Vec<Vec<DVec2>>)>,
}

/// Distance from `p` to the segment `a`-`b` and the nearest point on it.
#[inline]
fn point_segment(p: DVec2, a: DVec2, b: DVec2) -> (f64, DVec2) {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let n = a + ab * t;
    ((p - n).length(), n)
}

pub(crate) fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Where segment `p`-`p + d` crosses segment `a`-`b`: the parameter along `p`-`p + d` in
/// `[0, 1]`, or `None` (parallel segments count as not crossing; their touching is caught
/// by the endpoint distances).
fn segment_cross(p: DVec2, d: DVec2, a: DVec2, b: DVec2) -> Option<f64> {
    let e = b - a;
    let den = cross(d, e);
    if den == 0.0 {
        return None;
    }
    let w = a - p;
    let s = cross(w, e) / den;
    let u = cross(w, d) / den;
    ((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&u)).then_some(s)
}

/// Distance between two closed segments (0 when they cross).
pub(crate) fn segment_segment(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
    if segment_cross(a, b - a, c, d).is_some() {
        return 0.0;
    }
    point_segment(a, c, d)
        .0
        .min(point_segment(b, c, d).0)
        .min(point_segment(c, a, b).0)
        .min(point_segment(d, a, b).0)
}

/// The first parameter `s` in `[0, len]` along `p + s dir` (unit `dir`) at which the ray
/// is within `r` of the segment `a`-`b` (a capsule), or `None`. `p` itself is assumed outside.
fn capsule_entry(p: DVec2, dir: DVec2, len: f64, a: DVec2, b: DVec2, r: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    let mut keep = |s: f64| {
        if (0.0..=len).contains(&s) && best.map_or(true, |b| s < b) {
            best = Some(s);
        }
    };
    for c in [a, b] {
        let f = p - c;
        let bq = f.dot(dir);
        let disc = bq * bq - (f.length_squared() - r * r);
        if disc >= 0.0 {
            keep(-bq - disc.sqrt());
        }
    }
    let e = b - a;
    let elen = e.length();
    if elen > 0.0 && r > 0.0 {
        let n = DVec2::new(-e.y, e.x) / elen;
        let dn = dir.dot(n);
        if dn != 0.0 {
            for side in [r, -r] {
                let s = (side - (p - a).dot(n)) / dn;
                let t = (p + dir * s - a).dot(e) / (elen * elen);
                if (0.0..=1.0).contains(&t) {
                    keep(s);
                }
            }
        }
    }
    best
}

/// The four corners of a `w` x `h` rectangle centred on the origin, turned by `yaw`.
fn rectangle(w: f64, h: f64, yaw: f64) -> Vec<DVec2> {
    let (s, c) = yaw.sin_cos();
    let (u, v) = (DVec2::new(c, s) * (w / 2.0), DVec2::new(-s, c) * (h / 2.0));
    vec![-u - v, u - v, u + v, -u + v]
}

impl Shape {
    /// The geometry of `spec`. Never panics; a degenerate spec gives a degenerate shape, which
    /// [`Shape::problems`] reports.
    #[must_use]
    pub fn new(spec: Spec) -> Self {
        let rings: Vec<Vec<DVec2>> = match &spec {
            Spec::Box { size, yaw } => vec![rectangle(size.x, size.y, *yaw)],
            Spec::Wall { half, thickness } => {
                let len = half.length();
                let yaw = half.y.atan2(half.x);
                vec![rectangle(2.0 * len, *thickness, yaw)]
            }
            Spec::Polygon { rings } => rings.clone(),
        };
        let mut edges = Vec::new();
        for ring in &rings {
            for (k, a) in ring.iter().enumerate() {
                edges.push((*a, ring[(k + 1) % ring.len()]));
            }
        }
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for v in rings.iter().flatten() {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
        if edges.is_empty() {
            (lo, hi) = (DVec2::ZERO, DVec2::ZERO);
        }
        let grid = EdgeGrid::build(&edges, lo, hi);
        Self {
            spec,
            edges,
            lo,
            hi,
            grid,
            source: None,
        }
    }

    /// The same shape remembering the file's own numbers for `anchor` (see `source`).
    #[must_use]
    pub fn with_source(mut self, anchor: DVec2, points: Vec<Vec<DVec2>>) -> Self {
        self.source = Some((anchor, points));
        self
    }

    /// The anchor and points the file gave, if any.
    #[must_use]
    pub fn source(&self) -> Option<&(DVec2, Vec<Vec<DVec2>>)> {
        self.source.as_ref()
    }

    /// The rings (outer first), relative to the anchor.
    #[must_use]
    pub fn rings(&self) -> Vec<Vec<DVec2>> {
        match &self.spec {
            Spec::Polygon { rings } => rings.clone(),
            _ => vec![self.edges.iter().map(|e| e.0).collect()],
        }
    }

    /// Every edge of every ring.
    #[must_use]
    pub fn edges(&self) -> &[(DVec2, DVec2)] {
        &self.edges
    }

    /// The vertices' bounding box `(lo, hi)`, relative to the anchor.
    #[must_use]
    pub fn bbox(&self) -> (DVec2, DVec2) {
        (self.lo, self.hi)
    }

    /// Distance from `p` to the vertices' bounding box (0 inside it): a lower bound of the
    /// distance to the shape, at the cost of two comparisons.
    #[must_use]
    #[inline]
    pub fn box_distance(&self, p: DVec2) -> f64 {
        (self.lo - p).max(p - self.hi).max(DVec2::ZERO).length()
    }

    /// The largest distance from the anchor to a vertex.
    #[must_use]
    pub fn reach(&self) -> f64 {
        self.edges.iter().map(|e| e.0.length()).fold(0.0, f64::max)
    }

    /// Whether `p` lies inside (even-odd over every ring: holes are outside).
    #[must_use]
    pub fn contains(&self, p: DVec2) -> bool {
        if !(p.x >= self.lo.x && p.x <= self.hi.x && p.y >= self.lo.y && p.y <= self.hi.y) {
            return false;
        }
        let crosses = |a: &DVec2, b: &DVec2| -> Option<f64> {
            ((a.y > p.y) != (b.y > p.y)).then(|| a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x))
        };
        let mut inside = false;
        if let Some(g) = &self.grid {
            // The ray to +x through the cells of p's row; a crossing is counted in the one
            // cell that holds it (an edge is listed in every cell its box meets).
            let (cx, _, cy, _) = g.range(p, p);
            for x in cx..g.nx {
                for &i in g.cell_items(x, cy) {
                    let (a, b) = &self.edges[i as usize];
                    if let Some(at) = crosses(a, b) {
                        let here = g.range(DVec2::new(at, p.y), DVec2::new(at, p.y)).0;
                        if p.x < at && here == x {
                            inside = !inside;
                        }
                    }
                }
            }
            return inside;
        }
        for (a, b) in &self.edges {
            if let Some(at) = crosses(a, b) {
                if p.x < at {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Indices of the edges that can come within `r` of the segment `a`-`b` (all of them
    /// without a grid; with one, the edges of the cells near the segment).
    fn edges_near(&self, a: DVec2, b: DVec2, r: f64) -> Vec<u32> {
        match &self.grid {
            None => (0..self.edges.len() as u32).collect(),
            Some(g) => g.near_segment(a, b, r),
        }
    }

    /// Signed distance from `p` to the boundary (negative inside) and the nearest boundary point.
    #[must_use]
    pub fn distance(&self, p: DVec2) -> (f64, DVec2) {
        let best = std::cell::Cell::new((f64::INFINITY, p));
        let mut visit = |k: usize| {
            let (a, b) = self.edges[k];
            let (d, n) = point_segment(p, a, b);
            if d < best.get().0 {
                best.set((d, n));
            }
        };
        let inside_box =
            p.x >= self.lo.x && p.x <= self.hi.x && p.y >= self.lo.y && p.y <= self.hi.y;
        match &self.grid {
            Some(g) if inside_box => g.nearest(p, || best.get().0, &mut visit),
            _ => (0..self.edges.len()).for_each(visit),
        }
        let best = best.get();
        if self.contains(p) {
            (-best.0, best.1)
        } else {
            best
        }
    }

    /// The unit direction in which the signed distance grows fastest at `p` (zero where it is
    /// undefined: on the boundary).
    #[must_use]
    pub fn gradient(&self, p: DVec2) -> DVec2 {
        self.distance_gradient(p).1
    }

    /// The signed distance at `p` and its [`Shape::gradient`], from one nearest-point search
    /// (the force terms need both).
    #[must_use]
    pub fn distance_gradient(&self, p: DVec2) -> (f64, DVec2) {
        let (d, n) = self.distance(p);
        let v = if d < 0.0 { n - p } else { p - n };
        let len = v.length();
        (d, if len > 0.0 { v / len } else { DVec2::ZERO })
    }

    /// Distance between the closed segment `a`-`b` and the region (0 when they meet).
    #[must_use]
    pub fn segment_distance(&self, a: DVec2, b: DVec2) -> f64 {
        if self.contains(a) || self.contains(b) {
            return 0.0;
        }
        let mut best = f64::INFINITY;
        for (c, d) in &self.edges {
            best = best.min(segment_segment(a, b, *c, *d));
            if best == 0.0 {
                break;
            }
        }
        best
    }

    /// Whether the closed segment `a`-`b` comes within `r` of the region (`<= r`; `< r` when
    /// `strict`).
    #[must_use]
    pub fn segment_within(&self, a: DVec2, b: DVec2, r: f64, strict: bool) -> bool {
        if self.contains(a) || self.contains(b) {
            return if strict { r > 0.0 } else { r >= 0.0 };
        }
        self.edges_near(a, b, r.max(0.0)).into_iter().any(|i| {
            let (c, d) = self.edges[i as usize];
            let dist = segment_segment(a, b, c, d);
            if strict {
                dist < r
            } else {
                dist <= r
            }
        })
    }

    /// Whether the segment `a`-`b` goes deeper than `tol` into the region grown by `r`.
    #[must_use]
    pub fn segment_enters(&self, a: DVec2, b: DVec2, r: f64, tol: f64) -> bool {
        // A segment whose bounding box misses the grown bounding box cannot enter.
        let g = r.max(0.0);
        let (lo, hi) = (a.min(b), a.max(b));
        if lo.x > self.hi.x + g
            || lo.y > self.hi.y + g
            || hi.x < self.lo.x - g
            || hi.y < self.lo.y - g
        {
            return false;
        }
        if r > tol {
            return self.segment_within(a, b, r - tol, true);
        }
        // Thin or no growth: cut the segment where it crosses the outline and test the middle
        // of every piece (a piece lies wholly inside or outside the outline).
        let d = b - a;
        let mut cuts = vec![0.0, 1.0];
        for i in self.edges_near(a, b, 0.0) {
            let (c, e) = &self.edges[i as usize];
            if let Some(t) = segment_cross(a, d, *c, *e) {
                cuts.push(t);
            }
        }
        cuts.sort_by(f64::total_cmp);
        cuts.windows(2)
            .filter(|w| w[1] > w[0])
            .any(|w| self.distance(a + d * ((w[0] + w[1]) / 2.0)).0 - r < -tol)
    }

    /// How far from `a` along the segment `a`-`b` it first comes within `r` of the region, or
    /// `None`; `Some(0.0)` when `a` already is.
    #[must_use]
    pub fn entry(&self, a: DVec2, b: DVec2, r: f64) -> Option<f64> {
        if self.distance(a).0 <= r {
            return Some(0.0);
        }
        let ab = b - a;
        let len = ab.length();
        if len == 0.0 {
            return None;
        }
        let dir = ab / len;
        let mut best: Option<f64> = None;
        for i in self.edges_near(a, b, r.max(0.0)) {
            let (c, d) = &self.edges[i as usize];
            let s = if r > 0.0 {
                capsule_entry(a, dir, len, *c, *d, r)
            } else {
                segment_cross(a, ab, *c, *d).map(|u| u * len)
            };
            if let Some(s) = s {
                if best.map_or(true, |b| s < b) {
                    best = Some(s);
                }
            }
        }
        best
    }

    /// The enclosed area (the outer ring's minus the holes').
    #[must_use]
    pub fn area(&self) -> f64 {
        self.rings()
            .iter()
            .enumerate()
            .map(|(k, ring)| {
                let a = ring_area(ring).abs();
                if k == 0 {
                    a
                } else {
                    -a
                }
            })
            .sum()
    }
}

/// Twice the signed area over two (the shoelace formula): positive counter-clockwise.
#[must_use]
pub fn ring_area(ring: &[DVec2]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|k| cross(ring[k], ring[(k + 1) % n]))
        .sum::<f64>()
        / 2.0
}
