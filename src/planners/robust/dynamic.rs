//! Ours: `robust` and `guided` among moving discs: the extended loop made time-aware with
//! velocity obstacles, the turning limit and a sensor range.
//!
//! - `plan_time_aware`: one run; each decision picks among 32 headings at full or half speed
//!   and waiting, by time to contact with every sensed disc.
//! - [`time_to_contact`], [`closest_approach`], [`crowding`]: what the choice is made with;
//!   `TimeAware::escape`: whether a turning vehicle told every disc keeps a way out.
//! - [`HORIZON`], [`DECISION`] and the costs below: the choice's horizon, its period, its weights.
//!
//! How and why (the cost, the turning vehicle, how it was tuned): docs/design/time-aware.md.

use glam::DVec2;

use crate::geometry::{Bounds, Obstacle};
use crate::params::{Params, Toggles};
use crate::perception::discs::DiscMap;
use crate::perception::occupancy::OccupancyGrid;
use crate::perception::tracking::Tracker;
use crate::planners::robust::RobustPolicy;
use crate::sim::vehicle::{judge_over_time, Drive, Vehicle};
use crate::sim::{simulate, Decision, Event, Outcome, PlanResult, Policy};
use crate::spatial::ObstacleSet;
use crate::world::Motion;

/// How far ahead (s) the velocity obstacles look.
pub const HORIZON: f64 = 3.0;
/// The longest time (s) between two decisions in a moving world.
pub const DECISION: f64 = 0.1;
/// The gap (m) the hard check keeps beyond the footprint (the judge counts a touch).
const HARD_GAP: f64 = 0.02;
/// The hard check of a vehicle whose turns take time (`max_turn_rate` > 0): its gap (m), and
/// how far ahead (s) at least it looks (ours, chosen on DynaBARN's training worlds).
const TURNING_GAP: f64 = 0.1;
const TURNING_LOOK: f64 = 0.5;
/// What turning from where such a vehicle faces costs, per unit of `1 - cos(angle)` (a turn
/// away from the proposal costs 1 per unit).
const FACING_WEIGHT: f64 = 2.0;
/// The most margin (m) the soft penalty keeps from a moving disc (the safety margin, capped).
const MOVING_MARGIN: f64 = 0.1;
/// How far ahead (s) a way out is judged when every motion comes close to a disc.
const FLEE: f64 = 0.5;
/// The slower speed tried (a fraction of `robot_speed`) and what choosing it costs, in units
/// of a turn back (2).
const SLOW: f64 = 0.5;
const SLOW_COST: f64 = 1.0;
/// Headings tried besides the proposed one.
const HEADINGS: usize = 32;
/// Weight of a contact inside the horizon against a turn (a turn costs 0 to 2).
const CONTACT_WEIGHT: f64 = 16.0;
/// A disc faster than the vehicle may turn (a keyframe, a bounce): within this many seconds
/// the vehicle also avoids heading into where it is now, grown by its excess speed times
/// this time, with a penalty of up to [`TURN_WEIGHT`].
const TURN_REACH: f64 = 1.0;
const TURN_WEIGHT: f64 = 8.0;
/// Crowding ([`crowding`], weighed by the `crowd_weight` parameter): how close a motion keeps
/// to the moving discs over [`HORIZON`], sampled at [`CROWD_SAMPLES`] instants; a disc at gap
/// `g` counts `exp(-(g / CROWD_SCALE)^2)`.
const CROWD_SAMPLES: usize = 8;
const CROWD_SCALE: f64 = 0.3;
/// A vehicle whose turns take time, told every disc, keeps a way out (ours, chosen on
/// DynaBARN's training worlds): after each motion some turn in place toward one of
/// [`ESCAPES`] headings and a run at full speed (or standing still) must keep this gap (m)
/// over the next [`ESCAPE`] seconds from every disc, whether it goes on, reverses or turns
/// square at its speed (a keyframe); a motion without one pays up to twice [`ESCAPE_WEIGHT`].
const ESCAPE: f64 = 1.5;
const ESCAPES: usize = 16;
const ESCAPE_GAP: f64 = 0.15;
const ESCAPE_WEIGHT: f64 = 16.0;
/// The instants (s apart) a way out is checked at.
const ESCAPE_TICK: f64 = 0.1;

/// The time (s) until a disc at relative position `p` with relative velocity `w` comes within
/// `r`: 0 when already within and closing, infinite when it never does.
#[must_use]
pub fn time_to_contact(p: DVec2, w: DVec2, r: f64) -> f64 {
    let c = p.length_squared() - r * r;
    let b = p.dot(w);
    if c <= 0.0 {
        return if b < 0.0 { 0.0 } else { f64::INFINITY };
    }
    let a = w.length_squared();
    if a == 0.0 || b >= 0.0 {
        return f64::INFINITY;
    }
    let disc = b * b - a * c;
    if disc < 0.0 {
        return f64::INFINITY;
    }
    (-b - disc.sqrt()) / a
}

/// The smallest distance within `[0, horizon]` s between the vehicle and a disc at relative
/// position `p` moving with relative velocity `w`.
#[must_use]
pub fn closest_approach(p: DVec2, w: DVec2, horizon: f64) -> f64 {
    let a = w.length_squared();
    let t = if a == 0.0 {
        0.0
    } else {
        (-p.dot(w) / a).clamp(0.0, horizon)
    };
    (p + w * t).length()
}

/// How close a disc at relative position `p` with relative velocity `w` (footprint `r`) comes
/// over the next [`HORIZON`] seconds: the mean over 8 instants of
/// `exp(-(gap / 0.3 m)^2)`, 1 when touching throughout, near 0 beyond a metre.
#[must_use]
pub fn crowding(p: DVec2, w: DVec2, r: f64) -> f64 {
    let mut sum = 0.0;
    for k in 1..=CROWD_SAMPLES {
        let t = HORIZON * k as f64 / CROWD_SAMPLES as f64;
        let gap = ((p + w * t).length() - r).max(0.0) / CROWD_SCALE;
        sum += (-gap * gap).exp();
    }
    sum / CROWD_SAMPLES as f64
}

/// A moving disc as the sensor reports it now.
#[derive(Debug, Clone, Copy)]
struct Track {
    center: DVec2,
    velocity: DVec2,
    radius: f64,
    /// How much faster than the vehicle the disc moves (m/s; 0 when not faster).
    excess: f64,
}

impl Track {
    /// How near (m, from its footprint) the disc may come to `x` at `s` seconds from now
    /// if, from `t1` on, it goes on, reverses or turns square at its speed.
    fn nearest(&self, x: DVec2, t1: f64, s: f64) -> f64 {
        let at = self.center + self.velocity * t1;
        let ahead = self.velocity * (s - t1);
        [ahead, -ahead, ahead.perp(), -ahead.perp()]
            .iter()
            .map(|d| (at + *d - x).length())
            .fold(f64::INFINITY, f64::min)
            - self.radius
    }
}

/// The time-aware policy: the extended loop's proposal, filtered by velocity obstacles.
struct TimeAware<'a> {
    inner: RobustPolicy<'a>,
    /// The moving discs at time 0 (true, not inflated) with their indices, and how they move.
    moving: Vec<(usize, Obstacle)>,
    motion: Motion<'a>,
    bounds: Bounds,
    params: &'a Params,
    imp: Toggles,
    goal: DVec2,
    margin: f64,
    /// The vehicle's clock (s), kept as [`Vehicle`] keeps it: a step takes its drive or its
    /// turn at `max_turn_rate`, whichever is longer.
    time: f64,
    /// Where the vehicle faces (radians), as [`Vehicle`] turns it.
    facing: f64,
    /// The drive time of the step just decided, counted once the vehicle has turned.
    pending: f64,
    waits: usize,
    /// With a LiDAR: what the scans have shown so far.
    perception: Perception,
}

/// What the vehicle knows of its surroundings besides the scene's still discs.
enum Perception {
    /// Every disc exactly (positions and velocities, as a tracking sensor would report them).
    Exact,
    /// A LiDAR in a static scene: the union map of the discs perceived ([`DiscMap`]).
    Map(DiscMap),
    /// A LiDAR among moving discs: still discs and tracks with velocities ([`Tracker`]).
    Tracks(Tracker),
    /// The physical laser in a static scene (`lidar_grid > 0`): an occupancy grid
    /// ([`OccupancyGrid`]) whose confirmed cells, grown by the footprint, are the world.
    Grid(OccupancyGrid),
}

impl Perception {
    /// What a run perceives with: exact without a laser; with one, the occupancy grid
    /// (`lidar_grid` > 0) or the disc map in a still scene, the tracker when things move.
    fn of(params: &Params, moving: bool, bounds: Bounds) -> Self {
        match (params.lidar_beams > 0, moving) {
            (false, _) => Self::Exact,
            (true, false) if params.lidar_grid > 0.0 => Self::Grid(OccupancyGrid::new(
                params.lidar_grid,
                params.lidar_noise,
                Some(bounds),
            )),
            (true, false) => Self::Map(DiscMap::new()),
            (true, true) => Self::Tracks(Tracker::new()),
        }
    }
}

impl TimeAware<'_> {
    /// The time (s) turning from where the vehicle faces to `d` takes (0 without a limit).
    fn turn_time(&self, d: DVec2) -> f64 {
        if self.params.max_turn_rate > 0.0 && d != DVec2::ZERO {
            let turn = (libm::atan2(d.y, d.x) - self.facing + std::f64::consts::PI)
                .rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            turn.abs() / self.params.max_turn_rate
        } else {
            0.0
        }
    }

    /// The moving discs the vehicle senses at `q` now.
    fn tracks(&self, q: DVec2) -> Vec<Track> {
        let range = if self.imp.sensing {
            self.params.sensing_radius
        } else {
            f64::INFINITY
        };
        if let Perception::Tracks(tracker) = &self.perception {
            return tracker
                .seen(self.time, self.params)
                .into_iter()
                .filter(|s| (s.center - q).length() - s.radius <= range)
                .map(|s| Track {
                    center: s.center,
                    velocity: s.velocity,
                    radius: s.radius,
                    // A disc seen once may move as fast as the vehicle, any way.
                    excess: if s.known {
                        (s.velocity.length() - self.params.robot_speed).max(0.0)
                    } else {
                        self.params.robot_speed
                    },
                })
                .collect();
        }
        self.moving
            .iter()
            .filter_map(|(i, o)| {
                let (center, velocity) = self.motion.state(*i, o, &self.bounds, self.time);
                ((center - q).length() - o.radius <= range).then_some(Track {
                    center,
                    velocity,
                    radius: o.radius + self.params.robot_radius,
                    excess: (velocity.length() - self.params.robot_speed).max(0.0),
                })
            })
            .collect()
    }

    /// The motion to take instead of `want` for a step of `delta`: a direction and a fraction
    /// of `robot_speed` (full or [`SLOW`]), or `None` to wait `dt`.
    fn choose(&self, q: DVec2, want: DVec2, delta: f64, dt: f64) -> Option<(DVec2, f64)> {
        let tracks = self.tracks(q);
        if tracks.is_empty() {
            return Some((want, 1.0));
        }
        // (cost, candidate) among the safe ones; (most room, candidate) among all.
        let mut best: Option<(f64, Choice)> = None;
        let mut flee: Option<(f64, Choice)> = None;
        let known = self.inner.known(q);
        // A vehicle whose turns take time cannot swerve within one decision: it keeps a wider
        // gap over a longer look, and pays for turning away from where it faces (without
        // that it dithers between headings and each dither slows it).
        let limited = self.params.max_turn_rate > 0.0;
        let (hard_gap, look, facing_weight) = if limited {
            (TURNING_GAP, TURNING_LOOK, FACING_WEIGHT)
        } else {
            (HARD_GAP, 0.0, 0.0)
        };
        let facing = DVec2::from_angle(self.facing);
        for c in candidates(want) {
            if let Some((d, f)) = c {
                if !self.inner.step_clear(q, d, delta * f, &known) {
                    continue;
                }
            }
            let a = self.assess(c, q, &tracks, dt, look);
            if flee.map_or(true, |(r, _)| a.room > r) {
                flee = Some((a.room, c));
            }
            if a.hard <= hard_gap {
                continue;
            }
            // Told every disc, a turning vehicle keeps a way out (through the laser the
            // tracks are not good enough for it: measured worse, docs/design/time-aware.md).
            let trapped = if limited && matches!(self.perception, Perception::Exact) {
                let room = self.escape(c, q, &tracks, dt, delta, &known);
                if room < ESCAPE_GAP {
                    ESCAPE_WEIGHT * (1.0 + (ESCAPE_GAP - room).min(1.0))
                } else {
                    0.0
                }
            } else {
                0.0
            };
            // Turning costs 0 to 2, going slow half a turn back, waiting as much as turning back.
            let turn = c.map_or(2.0, |(d, f)| {
                1.0 - d.dot(want) + (1.0 - f) * SLOW_COST + facing_weight * (1.0 - d.dot(facing))
            });
            let contact = if a.soft < HORIZON {
                CONTACT_WEIGHT * (HORIZON - a.soft) / HORIZON
            } else {
                0.0
            };
            let turning = if a.snap < TURN_REACH {
                TURN_WEIGHT * (TURN_REACH - a.snap) / TURN_REACH
            } else {
                0.0
            };
            let cost = turn + contact + turning + self.params.crowd_weight * a.crowd + trapped;
            if best.map_or(true, |(b, _)| cost < b) {
                best = Some((cost, c));
            }
        }
        match best.or(flee) {
            Some((_, c)) => c,
            None => Some((want, 1.0)),
        }
    }

    /// After motion `c` (a step of `delta` over `dt`, or its turn's time), the most room (m)
    /// a way out keeps from the discs over the next [`ESCAPE`] seconds, each disc going on,
    /// reversing or turning square at its speed ([`Track::nearest`]): a turn in place at
    /// `max_turn_rate` toward one of [`ESCAPES`] headings (the step it drives meanwhile, then
    /// full speed; clear of the still world) or standing still.
    fn escape(
        &self,
        c: Choice,
        q: DVec2,
        tracks: &[Track],
        dt: f64,
        delta: f64,
        known: &[usize],
    ) -> f64 {
        let speed = self.params.robot_speed;
        let (q1, t1, face) = match c {
            Some((d, f)) => (q + d * delta * f, dt.max(self.turn_time(d)), d),
            None => (q, dt, DVec2::from_angle(self.facing)),
        };
        // Only a disc that can come within the gap matters, and only whether some way out
        // keeps it: the search ends at the first that does.
        let reach = |t: &&Track| {
            (t.center - q1).length() - t.radius
                < ESCAPE_GAP + t.velocity.length() * (t1 + ESCAPE) + speed * ESCAPE
        };
        let tracks: Vec<&Track> = tracks.iter().filter(reach).collect();
        if tracks.is_empty() {
            return f64::INFINITY;
        }
        let step = speed * DECISION;
        let ticks = (ESCAPE / ESCAPE_TICK).round() as usize;
        let mut best = f64::NEG_INFINITY;
        for j in 0..=ESCAPES {
            // `j == ESCAPES`: standing still.
            let (e, tau) = if j < ESCAPES {
                let a = std::f64::consts::TAU * j as f64 / ESCAPES as f64;
                (
                    DVec2::from_angle(a).rotate(face),
                    a.min(std::f64::consts::TAU - a) / self.params.max_turn_rate,
                )
            } else {
                (DVec2::ZERO, 0.0)
            };
            // How far along `e` the vehicle is `u` seconds into the way out.
            let along = |u: f64| match (j < ESCAPES, tau > DECISION) {
                (false, _) => 0.0,
                (true, true) if u < tau => step * u / tau,
                (true, true) => step + speed * (u - tau),
                (true, false) => speed * u,
            };
            let mut room = f64::INFINITY;
            for i in 1..=ticks {
                let u = ESCAPE * i as f64 / ticks as f64;
                let x = q1 + e * along(u);
                for t in &tracks {
                    room = room.min(t.nearest(x, t1, t1 + u));
                }
                if room <= best {
                    break;
                }
            }
            // Checked last, being the dearer test.
            if room > best && (j == ESCAPES || self.inner.step_clear(q1, e, along(ESCAPE), known)) {
                best = room;
                if best >= ESCAPE_GAP {
                    break;
                }
            }
        }
        best
    }

    /// How close candidate `c` comes to the tracked discs (see [`Assessment`]).
    fn assess(&self, c: Choice, q: DVec2, tracks: &[Track], dt: f64, look: f64) -> Assessment {
        let speed = self.params.robot_speed;
        // A step that turns far takes its turn's time at `max_turn_rate`: over that time
        // the vehicle covers the step's distance (its velocity is that much lower).
        let (u, span) = c.map_or((DVec2::ZERO, dt), |(d, f)| {
            let span = dt.max(self.turn_time(d));
            (d * speed * f * dt / span, span)
        });
        let mut a = Assessment {
            hard: f64::INFINITY,
            soft: f64::INFINITY,
            room: f64::INFINITY,
            snap: f64::INFINITY,
            crowd: 0.0,
        };
        let crowded = self.params.crowd_weight > 0.0;
        for t in tracks {
            let (p, w) = (t.center - q, t.velocity - u);
            a.hard = a
                .hard
                .min(closest_approach(p, w, span.max(look)) - t.radius);
            a.room = a.room.min(closest_approach(p, w, FLEE) - t.radius);
            // A disc faster than the vehicle may turn at any moment and cannot be outrun
            // (nor can a tracked disc whose velocity is not known yet): also keep clear
            // of where it is now, grown by what it gains on the vehicle in TURN_REACH
            // seconds.
            if t.excess > 0.0 {
                a.snap = a
                    .snap
                    .min(time_to_contact(p, -u, t.radius + t.excess * TURN_REACH));
            }
            // A disc standing still (a human who has arrived) is kept clear like a still
            // disc, by the hard check alone: a margin around it could wall off a goal.
            if t.velocity != DVec2::ZERO {
                if crowded {
                    a.crowd += crowding(p, w, t.radius);
                }
                a.soft = a.soft.min(time_to_contact(
                    p,
                    w,
                    t.radius + self.margin.min(MOVING_MARGIN),
                ));
            }
        }
        a
    }
}

/// A motion: a direction and a fraction of `robot_speed`, or `None` to wait.
type Choice = Option<(DVec2, f64)>;

/// Every motion tried: the proposal and [`HEADINGS`] headings around it, at full speed and
/// at [`SLOW`], and waiting.
fn candidates(want: DVec2) -> Vec<Choice> {
    let mut cands: Vec<Choice> = Vec::with_capacity(2 * HEADINGS + 3);
    for f in [1.0, SLOW] {
        cands.push(Some((want, f)));
        for k in 0..HEADINGS {
            let a = std::f64::consts::TAU * k as f64 / HEADINGS as f64;
            cands.push(Some((DVec2::from_angle(a).rotate(want), f)));
        }
    }
    cands.push(None);
    cands
}

/// What one candidate motion comes to among the tracked discs (each at its current velocity).
struct Assessment {
    /// The closest approach (m) to a footprint before the next decision (or over the
    /// turning look).
    hard: f64,
    /// The time (s) to contact with a footprint grown by the moving margin.
    soft: f64,
    /// The closest approach (m) over the next [`FLEE`] seconds: what a way out is judged by.
    room: f64,
    /// The time (s) to reaching where a faster disc is now, grown by its reach.
    snap: f64,
    /// How crowded the motion's next [`HORIZON`] seconds are ([`crowding`], summed over the
    /// moving discs; 0 when `crowd_weight` is 0).
    crowd: f64,
}

impl Policy for TimeAware<'_> {
    fn decide(
        &mut self,
        q: DVec2,
        path: &[DVec2],
        seen: &ObstacleSet,
        events: &mut Vec<Event>,
    ) -> Decision {
        let hits = || seen.all().iter().map(|o| o.center).collect::<Vec<DVec2>>();
        let new = match &mut self.perception {
            Perception::Exact | Perception::Grid(_) => Vec::new(),
            Perception::Map(map) => map.update(q, &hits(), self.params),
            Perception::Tracks(tracker) => {
                tracker.update_facing(q, Some(self.facing), self.time, &hits(), self.params)
            }
        };
        if !new.is_empty() {
            self.inner.add_discs(q, &new);
        }
        let mut decision = self.inner.decide(q, path, seen, events);
        let stuck = matches!(
            decision,
            Decision::Stop(Outcome::Stalled | Outcome::Unreachable)
        );
        if !self.moving.is_empty() && stuck {
            // Stalled by dodging (no static boundary to follow, or none free), or a boundary
            // followed round in a loop (which proves nothing while things move): back to
            // the field, heading for the goal this step.
            self.inner.unstick(path.len() - 1);
            let to_goal = (self.goal - q).normalize_or(DVec2::X);
            decision = Decision::Move {
                dir: to_goal,
                delta: self.params.step_fixed.min(self.params.step_max),
            };
        }
        match decision {
            Decision::Move { dir, delta } => {
                if self.moving.is_empty() {
                    return Decision::Move { dir, delta };
                }
                let delta = delta.min(self.params.robot_speed * DECISION);
                let dt = delta / self.params.robot_speed;
                match self.choose(q, dir, delta, dt) {
                    Some((dir, f)) if f >= 1.0 => {
                        self.pending = dt;
                        Decision::Move { dir, delta }
                    }
                    Some((dir, f)) => {
                        self.pending = dt;
                        Decision::Drive {
                            dir,
                            delta: delta * f,
                            seconds: dt,
                        }
                    }
                    None => {
                        self.time += dt;
                        self.waits += 1;
                        Decision::Wait { seconds: dt }
                    }
                }
            }
            other => other,
        }
    }

    fn moved(&mut self, dir: DVec2) {
        if !self.moving.is_empty() {
            // The vehicle's own rule for the step's time (`Vehicle::wait`).
            self.time += std::mem::take(&mut self.pending).max(self.turn_time(dir));
        }
        if dir != DVec2::ZERO {
            self.facing = libm::atan2(dir.y, dir.x);
        }
        self.inner.moved(dir);
    }

    fn scanned(&mut self, q: DVec2, scan: &crate::world::Scan) {
        if let Perception::Grid(grid) = &mut self.perception {
            let up = grid.update(scan);
            // The footprint and one deviation of the range noise: a disc fitted to noisy hits
            // may sit that much inside the surface, and near a disc the margin gives way.
            let r = self.params.robot_radius + self.params.lidar_noise.max(0.0);
            let new: Vec<Obstacle> = up.new.iter().map(|o| o.grown(r)).collect();
            let changed: Vec<(usize, Obstacle)> =
                up.changed.iter().map(|(i, o)| (*i, o.grown(r))).collect();
            self.inner.perceived(q, &new, &changed);
        }
    }
}

/// Run `toggles` (ours) through the vehicle's world: `static_set` holds the discs that do not
/// move (inflated by the footprint), `guidance` the shortest path among them for `waypoints`.
pub(crate) fn plan_time_aware(
    drive: &Drive<'_>,
    static_set: &ObstacleSet,
    params: &Params,
    toggles: Toggles,
    guidance: Option<&[DVec2]>,
) -> PlanResult {
    let clock = web_time::Instant::now();
    let mut inner = RobustPolicy::new(
        drive.start,
        drive.goal,
        &drive.bounds,
        static_set,
        params,
        toggles,
        guidance,
    );
    if params.lidar_beams > 0 && params.lidar_grid > 0.0 && toggles.waypoints && guidance.is_none()
    {
        inner.plan_from_memory();
    }
    let margin = inner.margin();
    let motion = drive.motion();
    let moving = motion.moving_discs(drive.discs);
    let mut policy = TimeAware {
        inner,
        moving,
        motion,
        bounds: drive.bounds,
        params,
        imp: toggles,
        goal: drive.goal,
        margin,
        time: 0.0,
        facing: crate::world::initial_facing(drive.start_heading, drive.start, drive.goal),
        pending: 0.0,
        waits: 0,
        perception: Perception::of(params, motion.moving(), drive.bounds),
    };
    let mut world = Vehicle::new(
        drive.discs,
        drive.obstacles,
        drive.motion(),
        drive.bounds,
        drive.params,
        drive.start,
        drive.goal,
        drive.start_heading,
    );
    let run = simulate(
        drive.start,
        drive.goal,
        params.goal_tolerance,
        params.max_iterations,
        &mut policy,
        &mut world,
    );
    let mut r = run.finish(
        toggles,
        drive.goal,
        &drive.bounds,
        drive.obstacles,
        params,
        clock,
    );
    let times = world.take_times();
    if world.moving() {
        judge_over_time(&mut r.metrics, &r.path, &times, drive);
        r.times = times;
    } else if params.max_turn_rate > 0.0 {
        // Time is no longer length / speed: the turns take their own.
        r.times = times;
    }
    r
}
