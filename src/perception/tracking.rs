//! Ours: tracking discs from LiDAR scans among moving obstacles, so `robust` and `guided` get
//! the positions and velocities their velocity obstacles need.
//!
//! - [`Tracker`]: the tracks and the map of still discs; one update per scan (still discs set
//!   aside, association within [`GATE`], update, new tracks), what it believes as [`Seen`].
//! - [`replay`]: what the tracker believed at a point of a finished run (the page's layer).
//! - The constants below: each the threshold of one step, with its unit.
//!
//! How and why (the four steps, the assumptions): docs/design/tracking.md.

use std::collections::VecDeque;

use glam::DVec2;

use super::discs::{
    discs_split, fit_circle, fit_circle_geometric, max_track_radius, on_circle, DiscMap,
};
use super::walls::{split_walls, WALL_TOLERANCE};
use crate::geometry::Obstacle;
use crate::params::Params;

/// How far (m) outside a settling disc the vehicle must be for it to join the map.
const CLEAR: f64 = 0.05;
/// How far (m, plus three noise deviations) off a still disc's surface a hit may lie and still
/// be that disc's.
const EXPLAINED: f64 = 0.01;
/// How far (m, plus three noise deviations) outside a track's predicted disc a hit may lie and
/// still be the track's.
pub const GATE: f64 = 0.2;
/// The span (s) of the centres a velocity is fitted to.
pub const WINDOW: f64 = 0.6;
/// Below this speed (m/s) a track is standing still.
pub const STILL_SPEED: f64 = 0.15;
/// How long (s) a track must stay put to join the map of still discs.
pub const SETTLE: f64 = 0.5;
/// How long (s) a track that has moved must stand still to join the map (a human who has
/// arrived).
pub const REST: f64 = 2.0;
/// How long (s) an unseen track is kept, predicted at constant velocity.
pub const COAST: f64 = 2.0;
/// How long (s) an unseen track is kept that was not seen often enough to be trusted (a
/// glimpse: a fragment, a grazing edge).
pub const GLIMPSE: f64 = 0.25;
/// How far (m, plus six noise deviations) a still track's centre may wander.
const WANDER: f64 = 0.05;
/// The fewest centres a velocity is fitted to.
const MIN_FIXES: usize = 2;
/// The fewest centres since a track appeared or turned for its velocity to be trusted.
const SURE_FIXES: usize = 3;
/// How far (m, plus three noise deviations) from its prediction an established track may be
/// found before its centres restart (it was re-acquired, not moved).
const JUMP: f64 = 0.15;
/// How far (m, plus three noise deviations) from its prediction a track may be found before
/// it is taken to have turned (its velocity restarts from its last centre).
const TURN: f64 = 0.02;
/// A least-squares circle this much (m, plus six noise deviations) larger than a track shows
/// it was a sliver of a disc.
const SLIVER: f64 = 0.01;
/// Hits on a least-squares circle for its radius to count, and how much it counts.
const RADIUS_HITS: usize = 6;
const RADIUS_GAIN: f64 = 0.2;
/// How far (m, beyond the fit's tolerance) off a track's fitted circle a hit may lie and
/// still be the track's.
const OFF: f64 = 0.02;

/// One scan as the tracks take it: from `q` at time `t`, each beam's range, `noise` (three
/// deviations).
struct View<'a> {
    q: DVec2,
    t: f64,
    noise: f64,
    ranges: &'a [f64],
    params: &'a Params,
}

impl View<'_> {
    /// How far (m) off a track's circle a hit may lie and still be the track's.
    fn tolerance(&self) -> f64 {
        self.noise + 0.01 + OFF
    }

    /// How far (m) a still track's centre may wander.
    fn wander(&self) -> f64 {
        WANDER + 2.0 * self.noise
    }
}

/// A disc followed over several scans.
#[derive(Debug, Clone)]
struct Track {
    center: DVec2,
    radius: f64,
    velocity: DVec2,
    /// When it was last seen (s).
    seen: f64,
    /// Since when (s) its centre has stayed within the wander limit of `first`.
    still_since: f64,
    /// Its centre at each sighting (s, m), at most [`WINDOW`] seconds back.
    fixes: VecDeque<(f64, DVec2)>,
    /// Every centre since `still_since` lay within this distance (m) of `first`.
    wander: f64,
    first: DVec2,
    /// Whether it ever moved faster than [`STILL_SPEED`].
    moved: bool,
    /// The farthest (m) of its last hits from its centre, its radius at least.
    reach: f64,
}

impl Track {
    fn new(d: Obstacle, t: f64) -> Self {
        Self {
            center: d.center,
            radius: d.radius,
            velocity: DVec2::ZERO,
            seen: t,
            still_since: t,
            fixes: VecDeque::from([(t, d.center)]),
            wander: 0.0,
            first: d.center,
            moved: false,
            reach: d.radius,
        }
    }

    /// Whether its circle, centred where it fits `hits` best from `predicted`, has at least
    /// half of them within `tolerance` (m) of its edge.
    fn explains(&self, predicted: DVec2, hits: &[DVec2], tolerance: f64) -> bool {
        let c = fit_center(predicted, self.radius, hits);
        let on = hits
            .iter()
            .filter(|h| ((**h - c).length() - self.radius).abs() <= tolerance)
            .count();
        2 * on >= hits.len()
    }

    /// Take this scan's view of the track (predicted centre `c`, its hits `mine`); hits off
    /// its circle go to `free`. Whether it is gone (unseen where a beam just passed through).
    fn observe(&mut self, c: DVec2, mine: &[DVec2], view: &View, free: &mut Vec<DVec2>) -> bool {
        if mine.is_empty() {
            // Unseen: hidden, out of range, or not there. The beam toward its predicted
            // centre tells: a beam that passed where its nearer half would be says gone.
            return self.passed_through(c, view);
        }
        if !self.regrow(c, mine, view) {
            self.refit(c, mine, view, free);
        }
        false
    }

    /// Whether the beam toward predicted centre `c` passed where the nearer half would be.
    fn passed_through(&self, c: DVec2, view: &View) -> bool {
        let v = c - view.q;
        let d = v.length();
        if d <= self.radius || d - self.radius >= view.params.sensor_range {
            return false;
        }
        let n = view.ranges.len();
        let a = v.y.atan2(v.x).rem_euclid(std::f64::consts::TAU);
        let b = ((a / (std::f64::consts::TAU / n as f64)).round() as usize) % n;
        view.ranges[b] > d - 0.5 * self.radius + view.noise
    }

    /// A better view of a disc first seen as a sliver: a plausible circle fitted to `mine`
    /// much larger than the track replaces it (its centre jumps, which is not motion: the
    /// centres restart, the velocity stands). Not for an established track whose circle still
    /// explains most of its hits: with noise, its hits and a neighbour's within the gate (two
    /// people side by side) fit one big circle that would swallow both. Whether it did.
    fn regrow(&mut self, c: DVec2, mine: &[DVec2], view: &View) -> bool {
        if mine.len() < 3 {
            return false;
        }
        let Some((kc, kr)) = fit_circle(mine) else {
            return false;
        };
        let grows = on_circle(mine, kc, kr, view.params, true)
            && (kc - view.q).length() > kr
            && kr > self.radius + SLIVER + 2.0 * view.noise
            && kr <= (2.0 * self.radius + 0.5).min(max_track_radius(view.params))
            && (self.fixes.len() < SURE_FIXES || !self.explains(c, mine, view.tolerance()));
        if grows {
            self.radius = kr;
            self.fixes.clear();
            self.first = kc;
            self.wander = 0.0;
            self.still_since = view.t;
            self.fix(view.t, kc, f64::INFINITY, f64::INFINITY, view.wander());
        }
        grows
    }

    /// Its radius kept, the centre that fits its hits; hits that then lie off its circle (a
    /// neighbour's, within the gate) are released to `free` to make their own tracks. With a
    /// good view the radius follows the geometric fit slowly (noise averages out).
    fn refit(&mut self, c: DVec2, mine: &[DVec2], view: &View, free: &mut Vec<DVec2>) {
        let center = fit_center(c, self.radius, mine);
        let (inliers, outliers): (Vec<DVec2>, Vec<DVec2>) = mine
            .iter()
            .partition(|h| ((**h - center).length() - self.radius).abs() <= view.tolerance());
        free.extend(outliers);
        if inliers.is_empty() {
            return;
        }
        if inliers.len() >= RADIUS_HITS {
            let (_, gr) = fit_circle_geometric(center, self.radius, &inliers);
            if gr > 0.5 * self.radius && gr < (2.0 * self.radius).min(max_track_radius(view.params))
            {
                self.radius += RADIUS_GAIN * (gr - self.radius);
            }
        }
        let center = fit_center(c, self.radius, &inliers);
        self.reach = inliers
            .iter()
            .map(|h| (*h - center).length())
            .fold(self.radius, f64::max);
        self.fix(
            view.t,
            center,
            JUMP + view.noise,
            TURN + view.noise,
            view.wander(),
        );
    }

    fn predicted(&self, t: f64) -> DVec2 {
        self.center + self.velocity * (t - self.seen)
    }

    /// Record a sighting at `t` with centre `c`; refit the velocity.
    fn fix(&mut self, t: f64, c: DVec2, jump: f64, turn: f64, limit: f64) {
        let off = (c - self.predicted(t)).length();
        if self.fixes.len() > MIN_FIXES && off > jump {
            self.fixes.clear();
        } else if self.fixes.len() > MIN_FIXES && off > turn {
            // It turned (a keyframe, a bounce): the velocity from the last centre on.
            let last = self.fixes.pop_back();
            self.fixes.clear();
            self.fixes.extend(last);
        }
        self.center = c;
        self.seen = t;
        self.fixes.push_back((t, c));
        while self.fixes.front().is_some_and(|(s, _)| t - s > WINDOW) {
            self.fixes.pop_front();
        }
        let away = (c - self.first).length();
        if away > limit {
            // It has left the place it stood: standing still starts again from here.
            self.first = c;
            self.still_since = t;
            self.wander = 0.0;
        } else {
            self.wander = self.wander.max(away);
        }
        // Too few centres since a restart: the estimate so far stands.
        if self.fixes.len() >= MIN_FIXES {
            self.velocity = slope(&self.fixes);
        }
        if self.velocity.length() >= STILL_SPEED {
            self.moved = true;
        }
    }
}

/// The range (m) each beam of the scan from `q` measured (the sensor range when it hit nothing).
fn beam_ranges(q: DVec2, hits: &[DVec2], params: &Params, facing: Option<f64>) -> Vec<f64> {
    let n = params.lidar_beams.max(1);
    let spacing = std::f64::consts::TAU / n as f64;
    let mut ranges = vec![params.sensor_range; n];
    // Bearings the laser does not cover measured nothing (NaN: never "passed through").
    if let Some(f) = facing.filter(|_| params.lidar_fov < 360.0) {
        let half = params.lidar_fov.to_radians() / 2.0;
        for (b, r) in ranges.iter_mut().enumerate() {
            let off = (b as f64 * spacing - f + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            if off.abs() > half {
                *r = f64::NAN;
            }
        }
    }
    for h in hits {
        let v = *h - q;
        let a = v.y.atan2(v.x).rem_euclid(std::f64::consts::TAU);
        let b = ((a / spacing).round() as usize) % n;
        ranges[b] = ranges[b].min(v.length());
    }
    ranges
}

/// The least-squares velocity of `fixes` (0 without a time span).
fn slope(fixes: &VecDeque<(f64, DVec2)>) -> DVec2 {
    let n = fixes.len() as f64;
    let tm = fixes.iter().map(|(t, _)| t).sum::<f64>() / n;
    let cm = fixes.iter().map(|(_, c)| *c).sum::<DVec2>() / n;
    let (mut stt, mut stc) = (0.0, DVec2::ZERO);
    for (t, c) in fixes {
        stt += (t - tm) * (t - tm);
        stc += (*c - cm) * (t - tm);
    }
    if stt <= 1e-12 {
        DVec2::ZERO
    } else {
        stc / stt
    }
}

/// The centre near `c0` of the circle of radius `r` that fits `hits` best: a few damped
/// Gauss-Newton steps on `sum (|h - c| - r)^2` (the damping keeps the directions one or two
/// hits cannot tell at the prediction).
fn fit_center(c0: DVec2, r: f64, hits: &[DVec2]) -> DVec2 {
    let mut c = c0;
    for _ in 0..5 {
        // Normal equations (J^T J + mu I) d = -J^T e, with J_i = -(h_i - c) / |h_i - c|.
        let (mut a11, mut a12, mut a22, mut g) = (0.0, 0.0, 0.0, DVec2::ZERO);
        for h in hits {
            let v = *h - c;
            let len = v.length();
            if len < 1e-9 {
                continue;
            }
            let j = -v / len;
            let e = len - r;
            a11 += j.x * j.x;
            a12 += j.x * j.y;
            a22 += j.y * j.y;
            g += j * e;
        }
        let mu = 0.05 * hits.len() as f64;
        let (a11, a22) = (a11 + mu, a22 + mu);
        let det = a11 * a22 - a12 * a12;
        if det <= 1e-12 {
            break;
        }
        let d = DVec2::new(
            -(a22 * g.x - a12 * g.y) / det,
            -(a11 * g.y - a12 * g.x) / det,
        );
        c += d;
        if d.length() < 1e-6 {
            break;
        }
    }
    c
}

/// A moving (or not yet settled) disc as the tracker reports it now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seen {
    /// Its centre now (predicted to the scan's time).
    pub center: DVec2,
    /// Its estimated velocity (m/s), exactly 0 below [`STILL_SPEED`].
    pub velocity: DVec2,
    /// Its radius as perceived (the scan sees the footprint-inflated disc).
    pub radius: f64,
    /// Whether the velocity is trusted: seen at least three times since it appeared or last
    /// turned (a track seen once reports 0).
    pub known: bool,
}

/// The tracker: the map of still discs and the tracks of the others.
#[derive(Debug, Default, Clone)]
pub struct Tracker {
    still: DiscMap,
    tracks: Vec<Track>,
}

impl Tracker {
    /// An empty tracker.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The still discs found so far.
    #[must_use]
    pub fn still(&self) -> &[Obstacle] {
        self.still.discs()
    }

    /// Take one scan from `q` at time `t` (s); returns the discs that joined the map of still
    /// discs with it (steps 1-4 of the module's documentation).
    pub fn update(&mut self, q: DVec2, t: f64, hits: &[DVec2], params: &Params) -> Vec<Obstacle> {
        self.update_facing(q, None, t, hits, params)
    }

    /// [`Self::update`] for a laser facing `facing` (radians; `None`: all round): a track
    /// outside the laser's `lidar_fov` is not seen, which does not mean it is gone.
    pub fn update_facing(
        &mut self,
        q: DVec2,
        facing: Option<f64>,
        t: f64,
        hits: &[DVec2],
        params: &Params,
    ) -> Vec<Obstacle> {
        let noise = 3.0 * params.lidar_noise.max(0.0);
        let ranges = beam_ranges(q, hits, params, facing);
        // Raw hits: a circle fitted to hits pulled toward the vehicle comes out too small and
        // too near, and moves as the view does; the noise margin is added when reporting.
        // 0. Walls: long straight runs of hits (in the whole scan) are still structure,
        // mapped at once (a wall tracked as discs slides along itself as the view moves, and
        // looks like movers).
        let (walls, hits) = split_walls(q, hits, WALL_TOLERANCE + noise);
        let mut joined = if walls.is_empty() {
            Vec::new()
        } else {
            self.still.update(q, &walls, params)
        };
        // 1. Hits on the surface of a still disc are that disc's.
        let hits = self.still.off_surface(&hits, noise + EXPLAINED + WANDER);
        // 2. Each hit to the track with the nearest predicted surface, within the gate.
        let predicted: Vec<DVec2> = self.tracks.iter().map(|k| k.predicted(t)).collect();
        let (claimed, mut free) = self.associate(&predicted, hits, noise);
        // 3. Update the tracks that were seen; drop those a beam has just passed through.
        let view = View {
            q,
            t,
            noise,
            ranges: &ranges,
            params,
        };
        let gone: Vec<bool> = self
            .tracks
            .iter_mut()
            .zip(predicted)
            .zip(&claimed)
            .map(|((k, c), mine)| k.observe(c, mine, &view, &mut free))
            .collect();
        let mut gone = gone.into_iter();
        self.tracks.retain(|_| !gone.next().unwrap_or(false));
        // 4. New tracks from the hits nobody claims (not inside a track already).
        self.spawn(q, t, &free, params);
        // 5. Tracks that stood still long enough join the still map; lost ones go.
        joined.extend(self.settle(q, t, noise, params));
        joined
    }

    /// Each hit to the track whose predicted surface (centres `predicted`) is nearest, if
    /// within [`GATE`] plus `noise`: (the hits of each track, the hits nobody claims).
    fn associate(
        &self,
        predicted: &[DVec2],
        hits: Vec<DVec2>,
        noise: f64,
    ) -> (Vec<Vec<DVec2>>, Vec<DVec2>) {
        let mut claimed: Vec<Vec<DVec2>> = vec![Vec::new(); self.tracks.len()];
        let mut free: Vec<DVec2> = Vec::new();
        for h in hits {
            let best = self
                .tracks
                .iter()
                .zip(predicted)
                .enumerate()
                .map(|(i, (k, c))| (i, (h - *c).length() - k.radius))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match best {
                Some((i, d)) if d <= GATE + noise => claimed[i].push(h),
                _ => free.push(h),
            }
        }
        (claimed, free)
    }

    /// New tracks from the discs the unclaimed hits `free` make (split at their seams), unless
    /// inside a track already; tracks inside a new disc were fragments of it and go.
    fn spawn(&mut self, q: DVec2, t: f64, free: &[DVec2], params: &Params) {
        for d in discs_split(q, free, params, true) {
            let inside = self
                .tracks
                .iter()
                .any(|k| (k.predicted(t) - d.center).length() <= k.radius);
            if !inside {
                self.tracks
                    .retain(|k| (k.predicted(t) - d.center).length() + k.radius > d.radius + GATE);
                self.tracks.push(Track::new(d, t));
            }
        }
    }

    /// Move the tracks that stood still for [`SETTLE`] ([`REST`] if they ever moved) into the
    /// still map once the vehicle at `q` is clear of them, drop those unseen for [`COAST`]
    /// ([`GLIMPSE`] if never trusted); the discs the still map gained.
    fn settle(&mut self, q: DVec2, t: f64, noise: f64, params: &Params) -> Vec<Obstacle> {
        let settle = |k: &Track| Obstacle::disc(k.center, k.reach.max(k.radius) + k.wander + noise);
        // (Not while the vehicle is at its edge: the extended loop keeps out of discs, it
        // does not leave one it is in; until then the track's hard check keeps it clear.)
        let (settled, kept): (Vec<Track>, Vec<Track>) =
            std::mem::take(&mut self.tracks).into_iter().partition(|k| {
                let rest = if k.moved { REST } else { SETTLE };
                k.seen == t
                    && t - k.still_since >= rest
                    && k.velocity.length() < STILL_SPEED
                    && (q - k.center).length() > settle(k).radius + CLEAR
            });
        self.tracks = kept
            .into_iter()
            .filter(|k| {
                t - k.seen
                    <= if k.fixes.len() >= SURE_FIXES {
                        COAST
                    } else {
                        GLIMPSE
                    }
            })
            .collect();
        let discs = settled.iter().map(settle).collect();
        self.still.insert(discs, params)
    }

    /// The tracks (every disc not in the still map) predicted to time `t`.
    #[must_use]
    pub fn seen(&self, t: f64, params: &Params) -> Vec<Seen> {
        let margin = 3.0 * params.lidar_noise.max(0.0);
        self.tracks
            .iter()
            .map(|k| Seen {
                center: k.predicted(t),
                velocity: if k.velocity.length() < STILL_SPEED {
                    DVec2::ZERO
                } else {
                    k.velocity
                },
                radius: k.radius + margin,
                known: k.fixes.len() >= SURE_FIXES,
            })
            .collect()
    }
}

/// The tracks a vehicle's LiDAR keeps along `path` (point `k` at `times[k]`) up to point
/// `upto`, replayed scan by scan as the time-aware planner takes them (the fitted-disc LiDAR
/// on the footprint-grown discs where they are at each moment, noise stream `k`): what the
/// robot believes moves around it there (the page draws them with their velocities). A
/// decision the planner takes twice at one point is replayed once, so the picture may differ
/// from the planner's own in that detail.
#[must_use]
pub fn replay(
    s: &crate::scenario::Scenario,
    path: &[DVec2],
    times: &[f64],
    upto: usize,
) -> (Vec<Seen>, Vec<Obstacle>) {
    let p = &s.params;
    let mut tracker = Tracker::new();
    if p.lidar_beams == 0 || path.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let bounds = s.bounds_rect();
    let motion = crate::world::Motion::of(s);
    let last = upto.min(path.len() - 1);
    let heads = super::occupancy::facings(&path[..=last], s.start_heading, s.goal);
    let mut t = 0.0;
    for k in 0..=last {
        t = times.get(k).copied().unwrap_or(t);
        let now = motion.footprint_at(&s.obstacles, &bounds, t, p);
        let hits = if p.lidar_shaped() {
            crate::world::laser_scan(path[k], heads[k], &now, p, k as u64).hits()
        } else {
            crate::world::lidar_scan(path[k], &now, p, k as u64)
        };
        tracker.update_facing(path[k], Some(heads[k]), t, &hits, p);
    }
    (tracker.seen(t, p), tracker.still().to_vec())
}
