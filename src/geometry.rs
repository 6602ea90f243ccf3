//! Obstacles and the geometric queries the planners need.
//!
//! - [`Obstacle`]: a disc `{center, radius}` (radius 0 is a point obstacle), or ours
//!   a box, wall or polygon ([`crate::shape`]) anchored at `center` and grown by `radius`
//!   (0 in the file; the vehicle's footprint and safety margins add to it).
//! - [`distance_point_circle`]: surface distance rho(q, obs), for a disc |q - c| - r (negative
//!   inside), for a shape the signed distance to its outline minus `radius`.
//! - [`gradient_point_circle`]: grad rho, for a disc (q - c) / |q - c|.
//! - [`segment_intersects_circle`]: does a segment touch an obstacle (RRT edges, "blocked" sides).
//! - [`segment_circle_entry`]: how far along a segment it first touches an obstacle.
//! - [`Bounds`]: the axis-aligned scene rectangle.
//!
//! The names say "circle" because discs came first; every function takes every shape, and a
//! disc keeps exactly the arithmetic it always had (the paper's results stay bit for bit).

use std::sync::Arc;

use glam::DVec2;

use crate::shape::Shape;

/// Serde for a point as the JSON pair `[x, y]`, with a clear message for any other length.
pub mod point {
    use glam::DVec2;
    use serde::{de::Error, Deserialize, Deserializer, Serialize, Serializer};

    /// Write `[x, y]`.
    pub fn serialize<S: Serializer>(p: &DVec2, s: S) -> Result<S::Ok, S::Error> {
        [p.x, p.y].serialize(s)
    }

    /// Read `[x, y]`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<DVec2, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        match v.as_slice() {
            [x, y] => Ok(DVec2::new(*x, *y)),
            _ => Err(D::Error::custom(format!(
                "expected a point [x, y] of 2 numbers, got {} numbers",
                v.len()
            ))),
        }
    }
}

/// Serde for an optional point `[x, y]`.
pub mod opt_point {
    use glam::DVec2;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Write `[x, y]` (only called for `Some`).
    pub fn serialize<S: Serializer>(p: &Option<DVec2>, s: S) -> Result<S::Ok, S::Error> {
        p.map(|p| [p.x, p.y]).serialize(s)
    }

    /// Read `[x, y]`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<DVec2>, D::Error> {
        #[derive(Deserialize)]
        struct P(#[serde(with = "super::point")] DVec2);
        Ok(Some(P::deserialize(d)?.0))
    }
}

/// An obstacle: a disc, or a shape grown by `radius`.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// A disc's centre; a shape's anchor (a box's centre, a wall's midpoint, a polygon's first
    /// vertex), which motion moves. Metres, JSON `[x, y]`.
    pub center: DVec2,
    /// A disc's radius; how far a shape is grown (0 as the file gives it). Metres, `>= 0`.
    pub radius: f64,
    /// `None` for a disc; else the shape, relative to `center`.
    pub shape: Option<Arc<Shape>>,
}

impl Obstacle {
    /// A disc at `(x, y)` with radius `r`.
    #[must_use]
    pub fn new(x: f64, y: f64, r: f64) -> Self {
        Self::disc(DVec2::new(x, y), r)
    }

    /// A disc at `c` with radius `r`.
    #[must_use]
    pub const fn disc(c: DVec2, r: f64) -> Self {
        Self {
            center: c,
            radius: r,
            shape: None,
        }
    }

    /// A shape anchored at `c`, not grown.
    #[must_use]
    pub fn shaped(c: DVec2, shape: Shape) -> Self {
        Self {
            center: c,
            radius: 0.0,
            shape: Some(Arc::new(shape)),
        }
    }

    /// The same obstacle with its anchor at `c` (moved by translation).
    #[must_use]
    pub fn at(&self, c: DVec2) -> Self {
        Self {
            center: c,
            radius: self.radius,
            shape: self.shape.clone(),
        }
    }

    /// The same obstacle grown by `r` more.
    #[must_use]
    pub fn grown(&self, r: f64) -> Self {
        Self {
            center: self.center,
            radius: self.radius + r,
            shape: self.shape.clone(),
        }
    }

    /// Whether this is a disc.
    #[must_use]
    #[inline]
    pub fn is_disc(&self) -> bool {
        self.shape.is_none()
    }

    /// The axis-aligned box `(lo, hi)` that holds the grown obstacle.
    #[must_use]
    pub fn bbox(&self) -> (DVec2, DVec2) {
        let r = DVec2::splat(self.radius);
        match &self.shape {
            None => (self.center - r, self.center + r),
            Some(s) => {
                let (lo, hi) = s.bbox();
                (self.center + lo - r, self.center + hi + r)
            }
        }
    }

    /// The radius of a disc about `center` that holds the grown obstacle.
    #[must_use]
    pub fn bounding_radius(&self) -> f64 {
        match &self.shape {
            None => self.radius,
            Some(s) => s.reach() + self.radius,
        }
    }

    /// The point of the obstacle's surface nearest to `q` (for a disc, toward `q` from the
    /// centre; the centre itself gives the point on the +x side).
    #[must_use]
    pub fn nearest_point(&self, q: DVec2) -> DVec2 {
        let g = gradient_point_circle(q, self);
        let g = if g == DVec2::ZERO { DVec2::X } else { g };
        q - g * distance_point_circle(q, self)
    }
}

/// `a.min(b)` for a `b` that is not NaN (the result is `a` when `b` is NaN, as with `f64::min`;
/// `a` must not be NaN). The same value as `f64::min` for such arguments, but a compare and
/// a select in WebAssembly, where `f64::min` is a call to `fmin` (its NaN rule has no
/// instruction there): the hot folds of the planners' loop use it.
#[must_use]
#[inline]
pub fn min_num(a: f64, b: f64) -> f64 {
    if b < a {
        b
    } else {
        a
    }
}

/// `a.max(b)` under the terms of [`min_num`].
#[must_use]
#[inline]
pub fn max_num(a: f64, b: f64) -> f64 {
    if b > a {
        b
    } else {
        a
    }
}

/// Surface distance from `q` to the obstacle: `|q - c| - r` for a disc, negative inside;
/// for a shape, its signed distance minus `radius`. The sign is exact for every obstacle, and
/// so is the value outside; inside a grown non-convex shape the depth is a bound (the true
/// depth can be larger in a notch), which no planner relies on.
#[must_use]
#[inline]
pub fn distance_point_circle(q: DVec2, obs: &Obstacle) -> f64 {
    match &obs.shape {
        None => (q - obs.center).length() - obs.radius,
        Some(s) => s.distance(q - obs.center).0 - obs.radius,
    }
}

/// Ours: whether `obs` is a shape provably farther than `d` from `q` (its bounding
/// box, grown by its radius, is; with a margin of a few ulps over the distance's rounding), so
/// a caller comparing the distance with `d` can skip computing it. Never true for a disc, whose
/// distance costs no more than the test.
#[must_use]
#[inline]
pub fn shape_beyond(q: DVec2, obs: &Obstacle, d: f64) -> bool {
    obs.shape
        .as_ref()
        .is_some_and(|s| s.box_distance(q - obs.center) - obs.radius > d + (d.abs() + 1.0) * 1e-9)
}

/// Ours: for a shape, [`distance_point_circle`] and [`gradient_point_circle`] from one
/// nearest-point search (the same numbers); `None` for a disc, whose two stay separate.
#[must_use]
#[inline]
pub fn shape_distance_gradient(q: DVec2, obs: &Obstacle) -> Option<(f64, DVec2)> {
    obs.shape.as_ref().map(|s| {
        let (d, g) = s.distance_gradient(q - obs.center);
        (d - obs.radius, g)
    })
}

/// Unit gradient of the surface distance, `(q - c)/|q - c|` for a disc.
///
/// Returns the zero vector where the direction is undefined (a disc's centre, a shape's
/// outline).
#[must_use]
#[inline]
pub fn gradient_point_circle(q: DVec2, obs: &Obstacle) -> DVec2 {
    if let Some(s) = &obs.shape {
        return s.gradient(q - obs.center);
    }
    let d = q - obs.center;
    let len = d.length();
    if len > 0.0 {
        d / len
    } else {
        DVec2::ZERO
    }
}

/// Parameter `t` in `[0, 1]` of the closest point to `c` on the segment `a`-`b`.
#[must_use]
#[inline]
fn closest_t(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    if len2 == 0.0 {
        0.0
    } else {
        ((c - a).dot(ab) / len2).clamp(0.0, 1.0)
    }
}

/// True when the closed segment `a`-`b` touches or crosses the obstacle.
#[must_use]
pub fn segment_intersects_circle(a: DVec2, b: DVec2, obs: &Obstacle) -> bool {
    if let Some(s) = &obs.shape {
        return s.segment_within(a - obs.center, b - obs.center, obs.radius, false);
    }
    let t = closest_t(a, b, obs.center);
    let p = a + (b - a) * t;
    (p - obs.center).length() <= obs.radius
}

/// True when the segment `a`-`b` goes deeper than `tol` into the obstacle (touching, and
/// grazing within `tol`, are allowed): for a disc, it passes closer than `radius - tol` to the
/// centre.
#[must_use]
pub fn segment_enters(a: DVec2, b: DVec2, obs: &Obstacle, tol: f64) -> bool {
    match &obs.shape {
        None => closest_distance(a, b, obs.center) < obs.radius - tol,
        Some(s) => s.segment_enters(a - obs.center, b - obs.center, obs.radius, tol),
    }
}

/// Surface distance from the segment `a`-`b` to the obstacle (at most 0 when they meet; a
/// disc's is negative inside by how near the centre it passes).
#[must_use]
pub fn closest_obstacle_distance(a: DVec2, b: DVec2, obs: &Obstacle) -> f64 {
    match &obs.shape {
        None => closest_distance(a, b, obs.center) - obs.radius,
        Some(s) => s.segment_distance(a - obs.center, b - obs.center) - obs.radius,
    }
}

/// Distance from `c` to the segment `a`-`b`.
#[must_use]
#[inline]
pub fn closest_distance(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let t = closest_t(a, b, c);
    (a + (b - a) * t - c).length()
}

/// Distance from `a` along the segment `a`-`b` to where it first touches the obstacle, or
/// `None` when it never does. Returns `Some(0.0)` when `a` is already inside.
#[must_use]
pub fn segment_circle_entry(a: DVec2, b: DVec2, obs: &Obstacle) -> Option<f64> {
    if let Some(s) = &obs.shape {
        return s.entry(a - obs.center, b - obs.center, obs.radius);
    }
    let ab = b - a;
    let len = ab.length();
    let f = a - obs.center;
    let r2 = obs.radius * obs.radius;
    if f.length_squared() <= r2 {
        return Some(0.0);
    }
    if len == 0.0 {
        return None;
    }
    let dir = ab / len;
    // Solve |f + s dir|^2 = r^2 for the smaller root s.
    let bq = f.dot(dir);
    let cq = f.length_squared() - r2;
    let disc = bq * bq - cq;
    if disc < 0.0 {
        return None;
    }
    let s = -bq - disc.sqrt();
    (0.0..=len).contains(&s).then_some(s)
}

/// Axis-aligned scene rectangle `[xmin, ymin, xmax, ymax]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
}

impl Bounds {
    /// From the JSON array `[xmin, ymin, xmax, ymax]`.
    #[must_use]
    pub fn from_array(b: [f64; 4]) -> Self {
        Self {
            min: DVec2::new(b[0], b[1]),
            max: DVec2::new(b[2], b[3]),
        }
    }

    /// True when `q` lies inside or on the rectangle.
    #[must_use]
    pub fn contains(&self, q: DVec2) -> bool {
        q.x >= self.min.x && q.x <= self.max.x && q.y >= self.min.y && q.y <= self.max.y
    }

    /// Width and height.
    #[must_use]
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }
}
