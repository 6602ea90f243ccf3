//! Circle obstacles and the geometric queries the planners need.
//!
//! - [`Obstacle`]: a disc `{center, radius}`; radius 0 is a point obstacle.
//! - [`distance_point_circle`]: surface distance rho(q, obs) = |q - c| - r (negative inside).
//! - [`gradient_point_circle`]: grad rho = (q - c) / |q - c|.
//! - [`segment_intersects_circle`]: does a segment touch a disc (RRT edges, "blocked" sides).
//! - [`segment_circle_entry`]: how far along a segment it first touches a disc.
//! - [`Bounds`]: the axis-aligned scene rectangle.

use glam::DVec2;
use serde::{Deserialize, Serialize};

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

/// A circular obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// Centre in metres, JSON `[x, y]`.
    #[serde(with = "point")]
    pub center: DVec2,
    /// Radius in metres, `>= 0`.
    pub radius: f64,
}

impl Obstacle {
    /// A disc at `(x, y)` with radius `r`.
    #[must_use]
    pub fn new(x: f64, y: f64, r: f64) -> Self {
        Self {
            center: DVec2::new(x, y),
            radius: r,
        }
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

/// Surface distance from `q` to the obstacle: `|q - c| - r`, negative inside the disc.
#[must_use]
#[inline]
pub fn distance_point_circle(q: DVec2, obs: &Obstacle) -> f64 {
    (q - obs.center).length() - obs.radius
}

/// Unit gradient of the surface distance, `(q - c)/|q - c|`.
///
/// Returns the zero vector at the centre itself, where the direction is undefined.
#[must_use]
#[inline]
pub fn gradient_point_circle(q: DVec2, obs: &Obstacle) -> DVec2 {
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

/// True when the closed segment `a`-`b` touches or crosses the obstacle's disc.
#[must_use]
pub fn segment_intersects_circle(a: DVec2, b: DVec2, obs: &Obstacle) -> bool {
    let t = closest_t(a, b, obs.center);
    let p = a + (b - a) * t;
    (p - obs.center).length() <= obs.radius
}

/// Distance from `a` along the segment `a`-`b` to where it first touches the disc, or `None`
/// when it never does. Returns `Some(0.0)` when `a` is already inside.
#[must_use]
pub fn segment_circle_entry(a: DVec2, b: DVec2, obs: &Obstacle) -> Option<f64> {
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
