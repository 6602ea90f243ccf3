//! Path metrics of the paper's section 4.1, read as DESIGN.md section 2 defines them.
//!
//! - [`path_length`]: sum of segment lengths (m).
//! - [`smoothness`]: sum of |heading change| between consecutive segments (rad).
//! - [`min_clearance`]: smallest surface distance from any path point to any obstacle (m).
//! - [`Metrics`]: all of them plus success, step count and planning time, and the honest
//!   flags of ours: whether the path stayed inside the bounds, whether any segment enters a
//!   disc, the gap left to the goal and the length ratio against the shortest path.

use glam::DVec2;
use serde::Serialize;

use crate::geometry::{max_num, Bounds};
use crate::spatial::ObstacleSet;

/// The metrics block of a plan result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Metrics {
    /// The goal was reached.
    pub success: bool,
    /// Path length in metres.
    pub length: f64,
    /// Sum of turning angles in radians.
    pub smoothness: f64,
    /// Minimum safety distance in metres; `null` in JSON for a scene without obstacles.
    pub min_clearance: Option<f64>,
    /// Number of steps (path points minus one).
    pub steps: usize,
    /// Wall-clock planning time in milliseconds.
    pub time_ms: f64,
    /// Every path point lies inside the bounds (ours; the paper does not check it).
    pub inside_bounds: bool,
    /// Path points outside the bounds.
    pub points_outside: usize,
    /// No segment between consecutive path points enters a disc (a path checked only at its
    /// points can cut an obstacle's edge between two of them).
    pub segments_clear: bool,
    /// Distance from the last path point to the goal (m); up to `goal_tolerance` on success.
    pub goal_gap: f64,
    /// `success` and `inside_bounds` and `segments_clear`: the success that counts in the
    /// experiments beyond the paper.
    pub strict_success: bool,
    /// Exact shortest possible length from start to goal (m), when it was computed and the goal
    /// is reachable; `null` otherwise.
    pub shortest_length: Option<f64>,
    /// `(length + goal_gap) / shortest_length`: 1 is the physical limit; `null` without a
    /// yardstick.
    pub length_ratio: Option<f64>,
    /// Ours: the largest curvature of the path (1/m): at each point, the turn between the
    /// segments meeting there divided by the length of the segment that follows; 0 for a
    /// straight path. `min_turn_radius` R keeps it at most 1/R.
    pub max_curvature: f64,
    /// Ours, moving scenes only: the time (s) the goal was reached; absent from JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub arrival_time: Option<f64>,
    /// Ours, moving scenes only: the space-time yardstick's arrival (s), the earliest the
    /// vehicle could be there.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub earliest_arrival: Option<f64>,
    /// Ours, moving scenes only: `arrival_time / earliest_arrival` (1 is the limit, up to the
    /// yardstick's grid).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_ratio: Option<f64>,
    /// Ours, runs with the `inflate` toggle only: the safety margin (m) the run kept
    /// from the discs: `safety_margin`, narrowed at a start or goal close to a disc, and for
    /// `waypoints` to what the tightest passage of the way allows; absent from JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub margin_kept: Option<f64>,
}

impl Metrics {
    /// Compute every path metric; `time_ms` is passed in by the planner that measured it.
    /// The yardstick fields stay `null` until [`Metrics::set_yardstick`].
    #[must_use]
    pub fn of_path(
        path: &[DVec2],
        obstacles: &ObstacleSet,
        bounds: &Bounds,
        goal: DVec2,
        success: bool,
        time_ms: f64,
    ) -> Self {
        let points_outside = path.iter().filter(|&&q| !bounds.contains(q)).count();
        let segments_clear = segments_clear(path, obstacles);
        let (length, smooth, curvature) = lengths_and_turns(path);
        Self {
            success,
            length,
            smoothness: smooth,
            min_clearance: min_clearance(path, obstacles),
            steps: path.len().saturating_sub(1),
            time_ms,
            inside_bounds: points_outside == 0,
            points_outside,
            segments_clear,
            goal_gap: path.last().map_or(f64::INFINITY, |&q| (q - goal).length()),
            strict_success: success && points_outside == 0 && segments_clear,
            shortest_length: None,
            length_ratio: None,
            max_curvature: curvature,
            arrival_time: None,
            earliest_arrival: None,
            time_ratio: None,
            margin_kept: None,
        }
    }

    /// Ours: record the arrival time and the space-time yardstick's (`None`: not reached /
    /// unknown) and their ratio.
    pub fn set_time_yardstick(&mut self, arrival: Option<f64>, earliest: Option<f64>) {
        self.arrival_time = arrival;
        self.earliest_arrival = earliest;
        self.time_ratio = arrival
            .zip(earliest)
            .filter(|(_, e)| *e > 0.0)
            .map(|(a, e)| a / e);
    }

    /// Record the shortest possible length (`None`: unknown or unreachable) and the ratio.
    pub fn set_yardstick(&mut self, shortest: Option<f64>) {
        self.shortest_length = shortest;
        self.length_ratio = shortest
            .filter(|&s| s > 0.0)
            .map(|s| (self.length + self.goal_gap) / s);
    }
}

/// Tolerance (m) below which a segment only *touches* a disc: the shortest path touches discs
/// by construction, and rounding must not call that an entry.
pub const TOUCH_TOLERANCE: f64 = 1e-7;

/// True when no segment of `path` comes closer than `radius - TOUCH_TOLERANCE` to a centre.
#[must_use]
pub fn segments_clear(path: &[DVec2], obstacles: &ObstacleSet) -> bool {
    let mut seen = Recent::default();
    path.windows(2).all(|w| {
        // A run stuck in a trap retraces the same few segments thousands of times: a segment
        // equal (to the bit) to one just checked has the same answer.
        seen.repeat((w[0], w[1]))
            || !obstacles.any_near_segment(w[0], w[1], |o| {
                crate::geometry::segment_enters(w[0], w[1], o, TOUCH_TOLERANCE)
            })
    })
}

/// The last few segments (or points) looked at, to skip an exact repeat (ours: a
/// stalled run's metrics cost more than its plan among polygons). Exact: only a value equal
/// to the bit is skipped, and every metric it serves (all clear, the minimum clearance) is
/// the same over a list with or without repeats.
#[derive(Default)]
struct Recent<T> {
    items: [Option<T>; 16],
    next: usize,
}

impl<T: PartialEq + Copy> Recent<T> {
    /// Whether `x` was among the last 16 seen; records it when it was not.
    fn repeat(&mut self, x: T) -> bool {
        if self.items.contains(&Some(x)) {
            return true;
        }
        self.items[self.next] = Some(x);
        self.next = (self.next + 1) % self.items.len();
        false
    }
}

/// Distance from `c` to the segment `a`-`b`.
#[must_use]
pub fn segment_distance(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    crate::geometry::closest_distance(a, b, c)
}

/// Sum of the segment lengths.
#[must_use]
pub fn path_length(path: &[DVec2]) -> f64 {
    // From +0.0, not `Sum`'s -0.0: a path of one point is 0 m long, never "-0.0"; for any
    // longer path the same bits (`0.0 + x == x` for every length).
    path.windows(2)
        .fold(0.0, |total, w| total + (w[1] - w[0]).length())
}

/// The path length, the smoothness and the largest curvature in one pass, each segment's
/// length computed once (the faithful plan's cost): the same sums in the same order
/// as [`path_length`], [`smoothness`] and [`max_curvature`], so the same bits.
fn lengths_and_turns(path: &[DVec2]) -> (f64, f64, f64) {
    if path.len() < 2 {
        return (path_length(path), 0.0, 0.0);
    }
    // The first length starts the sum: `+-0.0 + x` is `x` for every length `x`, whatever
    // zero `Sum` starts from.
    let mut length: Option<f64> = None;
    let (mut smooth, mut best) = (0.0, 0.0f64);
    let mut prev: Option<f64> = None;
    for w in path.windows(2) {
        let d = w[1] - w[0];
        let len = d.length();
        length = Some(length.map_or(len, |t| t + len));
        if d == DVec2::ZERO {
            continue;
        }
        let heading = d.y.atan2(d.x);
        if let Some(p) = prev {
            let turn = wrap_angle(heading - p).abs();
            smooth += turn;
            best = max_num(best, turn / len);
        }
        prev = Some(heading);
    }
    (length.unwrap_or(0.0), smooth, best)
}

/// Sum of absolute heading changes between consecutive non-degenerate segments, each wrapped
/// to `[-pi, pi]`. Zero-length segments carry no heading and are skipped.
#[must_use]
pub fn smoothness(path: &[DVec2]) -> f64 {
    turns(path).fold(0.0, |total, (turn, _)| total + turn)
}

/// The largest turn-per-metre of `path`: at each interior point, the heading change between
/// the segment arriving and the one leaving (zero-length segments skipped), over the leaving
/// segment's length.
#[must_use]
pub fn max_curvature(path: &[DVec2]) -> f64 {
    turns(path).fold(0.0, |best, (turn, len)| best.max(turn / len))
}

/// Each absolute heading change of `path` (wrapped to `[-pi, pi]`) with the length of the
/// segment that leaves the turn; zero-length segments carry no heading and are skipped.
fn turns(path: &[DVec2]) -> impl Iterator<Item = (f64, f64)> + '_ {
    let mut prev: Option<f64> = None;
    path.windows(2).filter_map(move |w| {
        let d = w[1] - w[0];
        if d == DVec2::ZERO {
            return None;
        }
        let heading = d.y.atan2(d.x);
        let turn = prev.map(|p| (wrap_angle(heading - p).abs(), d.length()));
        prev = Some(heading);
        turn
    })
}

/// Wrap an angle to `[-pi, pi]`.
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let mut a = a % TAU;
    if a > PI {
        a -= TAU;
    } else if a < -PI {
        a += TAU;
    }
    a
}

/// Smallest surface distance from any path point (start included) to any obstacle, or `None`
/// without obstacles.
#[must_use]
pub fn min_clearance(path: &[DVec2], obstacles: &ObstacleSet) -> Option<f64> {
    if obstacles.all().is_empty() || path.is_empty() {
        return None;
    }
    let mut seen = Recent::default();
    Some(
        path.iter()
            .filter(|&&q| !seen.repeat(q))
            .map(|&q| obstacles.nearest_distance(q))
            .fold(f64::INFINITY, f64::min),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one-pass metrics are the three functions' to the bit, on paths with repeated
    /// points (zero-length segments), straight runs and sharp turns, and on one point.
    #[test]
    fn one_pass_equals_the_three_functions() {
        let mut x = 0.123_f64;
        let mut next = move || {
            x = (x * 9301.0 + 0.49297).fract();
            x
        };
        for n in [0, 1, 2, 3, 10, 200] {
            for _ in 0..20 {
                let mut path = Vec::new();
                let mut q = DVec2::new(next() * 10.0, next() * 10.0);
                for _ in 0..n {
                    path.push(q);
                    if next() > 0.2 {
                        q += DVec2::new(next() - 0.5, next() - 0.5);
                    }
                }
                let (l, s, c) = lengths_and_turns(&path);
                assert_eq!(
                    l.to_bits(),
                    path_length(&path).to_bits(),
                    "length of {n} points"
                );
                assert_eq!(
                    s.to_bits(),
                    smoothness(&path).to_bits(),
                    "smoothness of {n} points"
                );
                assert_eq!(
                    c.to_bits(),
                    max_curvature(&path).to_bits(),
                    "curvature of {n} points"
                );
            }
        }
    }
}
