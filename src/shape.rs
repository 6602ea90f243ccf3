//! Ours (issue 34): obstacles that are not discs: boxes, walls and polygons (with holes).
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
//!   [`Shape::entry`] (where a segment first reaches the grown region), [`Shape::problems`].

use glam::DVec2;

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

/// Bucketed edges for shapes with many vertices (a map's walls).
#[derive(Debug, Clone, PartialEq)]
struct EdgeGrid {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    /// `starts[k]..starts[k+1]` indexes `items` for cell `k`.
    starts: Vec<u32>,
    items: Vec<u32>,
}

/// Shapes with more edges than this get an [`EdgeGrid`].
const GRID_EDGES: usize = 32;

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

fn cross(a: DVec2, b: DVec2) -> f64 {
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
fn segment_segment(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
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
            Spec::Polygon { rings } => {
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
        }
        out
    }
}

/// Whether the segments `a`-`b` and `c`-`d` cross at a point inside both (not at an end).
fn proper_cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (d1, d2) = (cross(b - a, c - a), cross(b - a, d - a));
    let (d3, d4) = (cross(d - c, a - c), cross(d - c, b - c));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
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

impl EdgeGrid {
    /// A grid of about one cell per edge over the box `lo..hi`, or `None` for few edges.
    fn build(edges: &[(DVec2, DVec2)], lo: DVec2, hi: DVec2) -> Option<Self> {
        if edges.len() <= GRID_EDGES || !lo.is_finite() || !hi.is_finite() {
            return None;
        }
        let span = (hi - lo).max(DVec2::splat(1e-12));
        let cell = ((span.x * span.y) / edges.len() as f64)
            .sqrt()
            .max(span.max_element() / 2048.0);
        let nx = ((span.x / cell) as usize + 1).min(2048);
        let ny = ((span.y / cell) as usize + 1).min(2048);
        let grid = Self {
            origin: lo,
            cell,
            nx,
            ny,
            starts: Vec::new(),
            items: Vec::new(),
        };
        let mut counts = vec![0u32; nx * ny + 1];
        for (a, b) in edges {
            let (x0, x1, y0, y1) = grid.range(a.min(*b), a.max(*b));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    counts[y * nx + x + 1] += 1;
                }
            }
        }
        for k in 1..counts.len() {
            counts[k] += counts[k - 1];
        }
        let starts = counts.clone();
        let mut fill = counts;
        let mut items = vec![0u32; starts[nx * ny] as usize];
        for (i, (a, b)) in edges.iter().enumerate() {
            let (x0, x1, y0, y1) = grid.range(a.min(*b), a.max(*b));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let k = y * nx + x;
                    items[fill[k] as usize] = i as u32;
                    fill[k] += 1;
                }
            }
        }
        Some(Self {
            starts,
            items,
            ..grid
        })
    }

    /// The cells `(x0, x1, y0, y1)` that the box `l..h` covers, clamped to the grid.
    fn range(&self, l: DVec2, h: DVec2) -> (usize, usize, usize, usize) {
        let c = |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n - 1);
        let (l, h) = (l - self.origin, h - self.origin);
        (
            c(l.x, self.nx),
            c(h.x, self.nx),
            c(l.y, self.ny),
            c(h.y, self.ny),
        )
    }

    /// The edges of every cell within `r` (plus a cell) of the segment `a`-`b`, sorted, once
    /// each: the segment clipped to the grid's box grown by that margin, sampled every half
    /// cell, each sample's cells and their neighbours within the margin.
    fn near_segment(&self, a: DVec2, b: DVec2, r: f64) -> Vec<u32> {
        let margin = r + self.cell;
        let lo = self.origin - DVec2::splat(margin);
        let hi = self.origin
            + DVec2::new(self.nx as f64, self.ny as f64) * self.cell
            + DVec2::splat(margin);
        // Liang-Barsky clip of a-b to [lo, hi].
        let d = b - a;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, dv, l, h) in [(a.x, d.x, lo.x, hi.x), (a.y, d.y, lo.y, hi.y)] {
            if dv == 0.0 {
                if p < l || p > h {
                    return Vec::new();
                }
            } else {
                let (u, v) = ((l - p) / dv, (h - p) / dv);
                t0 = t0.max(u.min(v));
                t1 = t1.min(u.max(v));
            }
        }
        if t0 > t1 || t0.is_nan() || t1.is_nan() {
            return Vec::new();
        }
        let (p0, p1) = (a + d * t0, a + d * t1);
        let steps = (((p1 - p0).length() / (0.5 * self.cell)).ceil() as usize).max(1);
        let k = (r / self.cell).ceil() as usize + 1;
        let mut cells: Vec<usize> = Vec::new();
        for i in 0..=steps {
            let p = p0.lerp(p1, i as f64 / steps as f64);
            let (cx, _, cy, _) = self.range(p, p);
            for y in cy.saturating_sub(k)..=(cy + k).min(self.ny - 1) {
                for x in cx.saturating_sub(k)..=(cx + k).min(self.nx - 1) {
                    cells.push(y * self.nx + x);
                }
            }
        }
        cells.sort_unstable();
        cells.dedup();
        let mut out = Vec::new();
        for c in cells {
            out.extend_from_slice(
                &self.items[self.starts[c] as usize..self.starts[c + 1] as usize],
            );
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    fn cell_items(&self, x: usize, y: usize) -> &[u32] {
        let k = y * self.nx + x;
        &self.items[self.starts[k] as usize..self.starts[k + 1] as usize]
    }

    /// Visit the edges in square rings of cells around `p`'s cell until none closer than the
    /// best found so far can remain (`best` reads it); `p` must lie in the grid's box.
    fn nearest(&self, p: DVec2, best: impl Fn() -> f64, visit: &mut impl FnMut(usize)) {
        let (cx, _, cy, _) = self.range(p, p);
        let reach = self.nx.max(self.ny);
        for k in 0..=reach {
            let (x0, x1) = (cx.saturating_sub(k), (cx + k).min(self.nx - 1));
            let (y0, y1) = (cy.saturating_sub(k), (cy + k).min(self.ny - 1));
            for y in y0..=y1 {
                let row = y == cy.wrapping_sub(k) || y == cy + k;
                for x in x0..=x1 {
                    if row || x == cx.wrapping_sub(k) || x == cx + k {
                        self.cell_items(x, y)
                            .iter()
                            .for_each(|&i| visit(i as usize));
                    }
                }
            }
            // Every point within k cells of p's cell has been seen.
            if best() <= k as f64 * self.cell {
                return;
            }
        }
    }
}
