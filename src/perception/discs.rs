//! Ours: discs from LiDAR hit points, for the planners that need whole discs (`robust`,
//! `guided`) among still obstacles.
//!
//! - [`DiscMap`]: the union of every sighting, indices never changing.
//! - [`discs_from_scan`], [`discs_split`], [`pulled`]: one scan's hits as discs.
//! - [`fit_circle`], [`fit_circle_geometric`], [`on_circle`]: the circle fits.
//! - [`max_track_radius`] ([`MAX_MOVER`]): the largest disc a tracked mover may be.
//!
//! How and why (noise, segments, circles, the map; the assumptions): docs/design/discs-from-scans.md.

use glam::DVec2;

use crate::geometry::Obstacle;
use crate::params::Params;
use crate::spatial::ObstacleSet;

/// Fewest hits for a least-squares circle.
const FIT_MIN_HITS: usize = 3;
/// How close (m) to a known disc a hit must be to count as explained by it: a hit farther
/// out shows surface the map does not cover yet.
const EXPLAINED: f64 = 0.005;
/// Slack (m, plus three noise deviations) when deciding that a disc repeats a known one.
const SAME_SLACK: f64 = 0.01;

/// The discs perceived so far, in the order first seen.
#[derive(Debug, Default, Clone)]
pub struct DiscMap {
    discs: Vec<Obstacle>,
    /// The discs indexed for "is this hit already explained?".
    index: Option<ObstacleSet>,
}

impl DiscMap {
    /// An empty map.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Every disc perceived so far.
    #[must_use]
    pub fn discs(&self) -> &[Obstacle] {
        &self.discs
    }

    /// Add the discs of one scan taken at `q`; returns those that are new (appended in this
    /// order). Hits the map already explains (on or inside a known disc, within 5 mm) are
    /// set aside first, so only newly seen surface makes new discs.
    pub fn update(&mut self, q: DVec2, hits: &[DVec2], params: &Params) -> Vec<Obstacle> {
        let fresh = self.unexplained(hits);
        self.insert(discs_from_scan(q, &fresh, params), params)
    }

    /// The hits the map does not explain yet (farther than 5 mm outside every known disc).
    #[must_use]
    pub fn unexplained(&self, hits: &[DVec2]) -> Vec<DVec2> {
        match &self.index {
            Some(ix) => hits
                .iter()
                .copied()
                .filter(|h| ix.nearest_distance_capped(*h) > EXPLAINED)
                .collect(),
            None => hits.to_vec(),
        }
    }

    /// The hits that do not lie on the surface of a known disc (at most `tolerance` m outside
    /// it, at most twice that inside): a hit well inside one is something else in front of it
    /// (the tracker's test: a moving disc may pass over a still one).
    #[must_use]
    pub fn off_surface(&self, hits: &[DVec2], tolerance: f64) -> Vec<DVec2> {
        match &self.index {
            Some(ix) => hits
                .iter()
                .copied()
                .filter(|h| {
                    !ix.candidates(*h).any(|o| {
                        let d = (*h - o.center).length() - o.radius;
                        (-2.0 * tolerance..=tolerance).contains(&d)
                    })
                })
                .collect(),
            None => hits.to_vec(),
        }
    }

    /// Append `discs` but those a known disc (or an earlier one of `discs`) already holds;
    /// returns the appended ones, in order.
    pub fn insert(&mut self, discs: Vec<Obstacle>, params: &Params) -> Vec<Obstacle> {
        let slack = SAME_SLACK + 3.0 * params.lidar_noise.max(0.0);
        let mut new: Vec<Obstacle> = Vec::new();
        for d in discs {
            let inside =
                |e: &Obstacle| (e.center - d.center).length() + d.radius <= e.radius + slack;
            // A known disc that holds `d` holds its centre, so the index's candidates there
            // are the only ones to test.
            let known = self
                .index
                .as_ref()
                .is_some_and(|ix| ix.candidates(d.center).any(inside));
            if !known && !new.iter().any(inside) {
                new.push(d);
            }
        }
        if !new.is_empty() {
            self.discs.extend_from_slice(&new);
            // (Cells of a quarter metre at least: a grid as fine as the slack would be huge.)
            self.index = Some(ObstacleSet::with_index(&self.discs, slack.max(0.25), true));
        }
        new
    }
}

/// The discs one scan from `q` shows (steps 1 and 2 of the module's documentation).
#[must_use]
pub fn discs_from_scan(q: DVec2, hits: &[DVec2], params: &Params) -> Vec<Obstacle> {
    discs_from_pulled(q, &pulled(q, hits, params), params)
}

/// Each hit pulled three noise deviations toward the vehicle at `q` (step 0; the direction
/// is exact, only the range is noisy): the surface is then almost surely at or behind it.
#[must_use]
pub fn pulled(q: DVec2, hits: &[DVec2], params: &Params) -> Vec<DVec2> {
    let pull = 3.0 * params.lidar_noise.max(0.0);
    hits.iter()
        .filter(|h| (**h - q).length() > 1e-9)
        .map(|&h| {
            let v = h - q;
            q + v * ((v.length() - pull).max(0.5 * v.length()) / v.length())
        })
        .collect()
}

/// Steps 1 and 2 for hits already pulled toward `q`.
#[must_use]
pub fn discs_from_pulled(q: DVec2, hits: &[DVec2], params: &Params) -> Vec<Obstacle> {
    discs_split(q, hits, params, false)
}

/// Steps 1 and 2 for hits already pulled toward `q`; with `valleys` (the tracker's, on raw
/// hits) a segment is one circle by the tolerant test of [`on_circle`], a fitted circle is
/// not grown to cover its hits, and a segment that is not one circle is split first
/// where it is most concave (the hit farthest behind the line between its ends' ranges, the
/// seam between two overlapping discs), else in halves.
#[must_use]
pub fn discs_split(q: DVec2, hits: &[DVec2], params: &Params, valleys: bool) -> Vec<Obstacle> {
    let n = params.lidar_beams.max(1);
    let spacing = std::f64::consts::TAU / n as f64;
    let mut beams: Vec<(usize, DVec2)> = hits
        .iter()
        .map(|&h| {
            let v = h - q;
            let a = v.y.atan2(v.x).rem_euclid(std::f64::consts::TAU);
            (((a / spacing).round() as usize) % n, h)
        })
        .collect();
    beams.sort_by_key(|(b, _)| *b);
    beams.dedup_by_key(|(b, _)| *b);
    if beams.is_empty() {
        return Vec::new();
    }
    let noise = 3.0 * params.lidar_noise.max(0.0);
    let together = |(b1, h1): (usize, DVec2), (b2, h2): (usize, DVec2)| {
        let next = (b1 + 1) % n == b2;
        let range = (h1 - q).length().max((h2 - q).length());
        next && (h1 - h2).length() <= 2.5 * range * spacing + noise
    };
    // Segments of neighbouring beams; the last joins the first when the scan wraps.
    let mut segments: Vec<Vec<DVec2>> = Vec::new();
    let mut current = vec![beams[0].1];
    for w in beams.windows(2) {
        if together(w[0], w[1]) {
            current.push(w[1].1);
        } else {
            segments.push(std::mem::take(&mut current));
            current.push(w[1].1);
        }
    }
    segments.push(current);
    if segments.len() > 1 && together(beams[beams.len() - 1], beams[0]) {
        let last = segments.pop().unwrap_or_default();
        let first = std::mem::take(&mut segments[0]);
        segments[0] = last.into_iter().chain(first).collect();
    }
    segments
        .iter()
        .flat_map(|s| discs_of_segment(q, s, spacing, params, valleys))
        .collect()
}

/// Discs for one segment of hits seen from `q` (step 2): one fitted circle when the hits lie
/// on one, else the two halves in turn (a segment over several touching discs, as in BARN),
/// down to conservative discs of at most two hits.
fn discs_of_segment(
    q: DVec2,
    hits: &[DVec2],
    spacing: f64,
    params: &Params,
    valleys: bool,
) -> Vec<Obstacle> {
    if hits.len() >= FIT_MIN_HITS {
        if let Some(d) = fitted(q, hits, params, valleys) {
            return vec![d];
        }
    }
    if hits.len() >= 2 * FIT_MIN_HITS - 1 {
        let mid = if valleys {
            valley(q, hits, params).unwrap_or(hits.len() / 2)
        } else {
            hits.len() / 2
        };
        // The halves share the middle hit, so no gap opens between their discs.
        let mut out = discs_of_segment(q, &hits[..=mid], spacing, params, valleys);
        out.extend(discs_of_segment(q, &hits[mid..], spacing, params, valleys));
        return out;
    }
    if hits.len() > 2 {
        return hits
            .windows(2)
            .map(|w| conservative(q, w, spacing))
            .collect();
    }
    vec![conservative(q, hits, spacing)]
}

/// Whether `hits` lie on the circle `(c, r)`: each within three noise deviations plus 1 cm;
/// or, `tolerant` (the tracker's test, where one scan must do), a root mean square residual of
/// at most 1.5 deviations plus 5 mm and none beyond five deviations plus 1 cm.
#[must_use]
pub fn on_circle(hits: &[DVec2], c: DVec2, r: f64, params: &Params, tolerant: bool) -> bool {
    let sigma = params.lidar_noise.max(0.0);
    let residual = |h: &DVec2| ((*h - c).length() - r).abs();
    if !tolerant {
        return hits.iter().all(|h| residual(h) <= 3.0 * sigma + 0.01);
    }
    let rms = (hits.iter().map(|h| residual(h).powi(2)).sum::<f64>() / hits.len() as f64).sqrt();
    rms <= 1.5 * sigma + 0.005 && hits.iter().all(|h| residual(h) <= 5.0 * sigma + 0.01)
}

/// The interior hit of `hits` (leaving at least [`FIT_MIN_HITS`] on each side, itself
/// included) lying farthest behind the straight interpolation of the ends' ranges, if it lies
/// behind by more than the fit's tolerance: on one convex arc every hit lies in front.
fn valley(q: DVec2, hits: &[DVec2], params: &Params) -> Option<usize> {
    let n = hits.len();
    let (r0, r1) = ((hits[0] - q).length(), (hits[n - 1] - q).length());
    let tolerance = 3.0 * params.lidar_noise.max(0.0) + 0.01;
    (FIT_MIN_HITS - 1..=n - FIT_MIN_HITS)
        .map(|k| {
            let f = k as f64 / (n - 1) as f64;
            (k, (hits[k] - q).length() - (r0 + (r1 - r0) * f))
        })
        .filter(|(_, bump)| *bump > tolerance)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(k, _)| k)
}

/// The largest disc (m, before the vehicle's footprint) the tracker follows as one mover.
pub const MAX_MOVER: f64 = 1.5;

/// The largest radius (m) of a tracked disc: [`MAX_MOVER`] grown by the footprint. A short arc
/// fits circles of almost any size within the noise; a circle larger than this is cut into
/// smaller pieces instead (it would otherwise swallow the movers inside it).
#[must_use]
pub fn max_track_radius(params: &Params) -> f64 {
    MAX_MOVER + params.robot_radius.max(0.0)
}

/// The least-squares circle of `hits` if it is plausible (module documentation) and every hit
/// lies within three noise deviations plus 1 cm of it.
fn fitted(q: DVec2, hits: &[DVec2], params: &Params, tracking: bool) -> Option<Obstacle> {
    let (c, r) = fit_circle(hits)?;
    // The tracker refines it geometrically (the algebraic fit comes out small on a short
    // noisy arc, and a track keeps its radius).
    let (c, r) = if tracking && r.is_finite() {
        fit_circle_geometric(c, r, hits)
    } else {
        (c, r)
    };
    let half = 0.5 * (hits[0] - hits[hits.len() - 1]).length();
    let mean = hits.iter().copied().sum::<DVec2>() / hits.len() as f64;
    let plausible = r.is_finite()
        && r >= half
        && r <= params.sensor_range.min(1e6)
        && (!tracking || r <= max_track_radius(params))
        && (c - q).length() > (mean - q).length()
        && (c - q).length() > r
        && on_circle(hits, c, r, params, tracking);
    // Grown to cover every hit: the surface behind each (pulled) hit is then inside it. (The
    // tracker fits raw hits and keeps the circle itself: it adds its noise margin when it
    // reports the disc.)
    let cover = if tracking {
        r
    } else {
        hits.iter().map(|h| (*h - c).length()).fold(r, f64::max)
    };
    plausible.then_some(Obstacle::disc(c, cover))
}

/// The conservative disc of one or two hits (or the ends of a short segment): centre half a
/// chord behind the chord's middle, through both ends, at least half a beam spacing wide.
fn conservative(q: DVec2, hits: &[DVec2], spacing: f64) -> Obstacle {
    let a = hits[0];
    let b = hits[hits.len() - 1];
    let range = ((a + b) * 0.5 - q).length();
    let half = (0.5 * (a - b).length()).max(0.5 * spacing * range);
    let away = ((a + b) * 0.5 - q).normalize_or(DVec2::X);
    let center = (a + b) * 0.5 + away * half;
    let radius = hits
        .iter()
        .map(|h| (*h - center).length())
        .fold(half * std::f64::consts::SQRT_2, f64::max);
    Obstacle::disc(center, radius)
}

/// The circle (centre, radius) near `(c0, r0)` that fits `hits` best in the geometric sense
/// (the sum of squared distances to the circle), by Levenberg-Marquardt over all three.
/// Unlike the algebraic fit it is not biased toward small circles on a short noisy arc.
#[must_use]
pub fn fit_circle_geometric(c0: DVec2, r0: f64, hits: &[DVec2]) -> (DVec2, f64) {
    let cost = |c: DVec2, r: f64| {
        hits.iter()
            .map(|h| ((*h - c).length() - r).powi(2))
            .sum::<f64>()
    };
    let (mut c, mut r) = (c0, r0);
    let mut now = cost(c, r);
    let mut lambda = 1e-3;
    for _ in 0..50 {
        // J_i = [-(h_i - c) / |h_i - c|, -1], e_i = |h_i - c| - r.
        let mut a = [[0.0f64; 3]; 3];
        let mut g = [0.0f64; 3];
        for h in hits {
            let v = *h - c;
            let len = v.length();
            if len < 1e-9 {
                continue;
            }
            let j = [-v.x / len, -v.y / len, -1.0];
            let e = len - r;
            for (row, jr) in a.iter_mut().zip(j) {
                for (cell, jc) in row.iter_mut().zip(j) {
                    *cell += jr * jc;
                }
            }
            for (gi, ji) in g.iter_mut().zip(j) {
                *gi += ji * e;
            }
        }
        let mut damped = a;
        for (i, row) in damped.iter_mut().enumerate() {
            row[i] += lambda * a[i][i].max(1e-12);
        }
        let Some(d) = solve3(damped, [-g[0], -g[1], -g[2]]) else {
            break;
        };
        let (nc, nr) = (c + DVec2::new(d[0], d[1]), r + d[2]);
        let next = cost(nc, nr);
        if nr > 0.0 && next < now {
            (c, r, now) = (nc, nr, next);
            lambda = (lambda * 0.3).max(1e-9);
            if d.iter().map(|x| x.abs()).fold(0.0, f64::max) < 1e-10 {
                break;
            }
        } else {
            lambda *= 10.0;
            if lambda > 1e9 {
                break;
            }
        }
    }
    (c, r)
}

/// `a x = b` for a 3 x 3 system by Cramer's rule (`None` when singular).
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    if d.abs() < 1e-12 {
        return None;
    }
    let mut x = [0.0; 3];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut m = a;
        for (row, bi) in m.iter_mut().zip(b) {
            row[k] = bi;
        }
        *xk = det(m) / d;
    }
    Some(x)
}

/// The algebraic least-squares circle through `points` (Kåsa 1976): minimise the sum of
/// `(x^2 + y^2 + D x + E y + F)^2`. `None` when the points are (nearly) collinear.
#[must_use]
pub fn fit_circle(points: &[DVec2]) -> Option<(DVec2, f64)> {
    // Centred coordinates for conditioning.
    let m = points.iter().copied().sum::<DVec2>() / points.len() as f64;
    let (mut suu, mut suv, mut svv, mut suuu, mut svvv, mut suvv, mut svuu) =
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for p in points {
        let (u, v) = ((p.x - m.x), (p.y - m.y));
        suu += u * u;
        suv += u * v;
        svv += v * v;
        suuu += u * u * u;
        svvv += v * v * v;
        suvv += u * v * v;
        svuu += v * u * u;
    }
    // [suu suv; suv svv] [uc; vc] = 0.5 [suuu + suvv; svvv + svuu]
    let det = suu * svv - suv * suv;
    let scale = (suu + svv).powi(2);
    if scale == 0.0 || det.abs() <= 1e-12 * scale {
        return None;
    }
    let r1 = 0.5 * (suuu + suvv);
    let r2 = 0.5 * (svvv + svuu);
    let uc = (r1 * svv - r2 * suv) / det;
    let vc = (suu * r2 - suv * r1) / det;
    let n = points.len() as f64;
    let r = (uc * uc + vc * vc + (suu + svv) / n).sqrt();
    Some((m + DVec2::new(uc, vc), r))
}
