//! The world model, below every planner: where the discs are at any time, and what a sensor
//! returns from them. It knows nothing about planners or the loop that runs them.
//!
//! - [`position_at`] / [`obstacles_at`]: a disc's position at time `t` (static, or a straight
//!   line reflected at the bounds, in closed form); [`velocity_at`] its velocity then.
//! - [`inflate`] / [`footprint_at`]: the discs as the vehicle's footprint meets them: each disc
//!   where the scene puts it, then grown by `robot_radius` (never the other way round).
//! - [`planning_obstacles`]: the discs every planner works on at time 0, indexed.
//! - [`in_range`] / [`lidar_scan`]: what a sensor at `q` returns: the discs within
//!   `sensor_range`, or the hit points of a seeded, noisy LiDAR.
//! - [`moving`]: whether anything moves.

use glam::DVec2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::geometry::{distance_point_circle, Bounds, Obstacle};
use crate::params::Params;
use crate::scenario::{Scenario, Trajectory};
use crate::spatial::ObstacleSet;

/// The discs grown by `r` (the vehicle's radius, or a safety margin): planning a point among
/// them is planning a disc of radius `r` among the originals.
#[must_use]
pub fn inflate(obstacles: &[Obstacle], r: f64) -> Vec<Obstacle> {
    obstacles.iter().map(|o| o.grown(r)).collect()
}

/// Where a disc that starts at `o.center` with velocity `v` is at time `t`: a straight line,
/// reflected at the bounds (the disc's edge bounces off each side). On an axis where the disc
/// does not fit between the sides, or starts beyond them, it moves on unreflected.
#[must_use]
pub fn position_at(o: &Obstacle, v: DVec2, bounds: &Bounds, t: f64) -> DVec2 {
    let (below, above) = extents(o);
    let axis = |c: f64, v: f64, min: f64, max: f64, k: usize| -> f64 {
        if v == 0.0 || t == 0.0 {
            return c;
        }
        let (lo, hi) = (min + below[k], max - above[k]);
        let span = hi - lo;
        if span.is_nan() || span <= 0.0 || c < lo || c > hi {
            return c + v * t;
        }
        let u = (c - lo + v * t).rem_euclid(2.0 * span);
        lo + if u <= span { u } else { 2.0 * span - u }
    };
    DVec2::new(
        axis(o.center.x, v.x, bounds.min.x, bounds.max.x, 0),
        axis(o.center.y, v.y, bounds.min.y, bounds.max.y, 1),
    )
}

/// The velocity of that disc at time `t` (its `v` with each component reversed by the
/// bounces so far): what a tracking sensor would estimate.
#[must_use]
pub fn velocity_at(o: &Obstacle, v: DVec2, bounds: &Bounds, t: f64) -> DVec2 {
    let (below, above) = extents(o);
    let axis = |c: f64, v: f64, min: f64, max: f64, k: usize| -> f64 {
        if v == 0.0 {
            return 0.0;
        }
        let (lo, hi) = (min + below[k], max - above[k]);
        let span = hi - lo;
        if span.is_nan() || span <= 0.0 || c < lo || c > hi {
            return v;
        }
        let u = (c - lo + v * t).rem_euclid(2.0 * span);
        if u <= span {
            v
        } else {
            -v
        }
    };
    DVec2::new(
        axis(o.center.x, v.x, bounds.min.x, bounds.max.x, 0),
        axis(o.center.y, v.y, bounds.min.y, bounds.max.y, 1),
    )
}

/// How far the obstacle reaches below and above its anchor on each axis (`[x, y]`): a disc's
/// radius both ways; a shape's grown bounding box (it bounces when that box meets a side).
fn extents(o: &Obstacle) -> ([f64; 2], [f64; 2]) {
    if o.is_disc() {
        return ([o.radius; 2], [o.radius; 2]);
    }
    let (lo, hi) = o.bbox();
    let (b, a) = (o.center - lo, hi - o.center);
    ([b.x, b.y], [a.x, a.y])
}

/// How the discs move: one velocity per disc (or none), and one keyframed trajectory per disc
/// (or none), which wins over the velocity.
#[derive(Debug, Clone, Copy, Default)]
pub struct Motion<'a> {
    /// Velocities (m/s), one per disc, or empty.
    pub velocities: &'a [DVec2],
    /// Trajectories, one per disc, or empty.
    pub trajectories: &'a [Option<Trajectory>],
}

impl<'a> Motion<'a> {
    /// The motion a scenario gives its discs.
    #[must_use]
    pub fn of(s: &'a Scenario) -> Self {
        Self {
            velocities: &s.velocities,
            trajectories: &s.trajectories,
        }
    }

    /// Whether anything moves.
    #[must_use]
    pub fn moving(&self) -> bool {
        moving(self.velocities) || self.trajectories.iter().any(Option::is_some)
    }

    /// Disc `i` (`o` at time 0): its position and velocity at time `t`.
    #[must_use]
    pub fn state(&self, i: usize, o: &Obstacle, bounds: &Bounds, t: f64) -> (DVec2, DVec2) {
        if let Some(Some(tr)) = self.trajectories.get(i) {
            return (tr.position(t), tr.velocity(t));
        }
        match self.velocities.get(i) {
            Some(v) if *v != DVec2::ZERO => {
                (position_at(o, *v, bounds, t), velocity_at(o, *v, bounds, t))
            }
            _ => (o.center, DVec2::ZERO),
        }
    }

    /// Where disc `i` jumps in `(t0, t1]` ([`Trajectory::jump`]): a looped keyframe trajectory
    /// that does not close teleports back to its start, as Gazebo's animations do.
    #[must_use]
    pub fn jump(&self, i: usize, t0: f64, t1: f64) -> Option<(f64, DVec2, DVec2)> {
        match self.trajectories.get(i) {
            Some(Some(tr)) => tr.jump(t0, t1),
            _ => None,
        }
    }

    /// Whether disc `i` ever moves.
    #[must_use]
    pub fn moves(&self, i: usize) -> bool {
        self.trajectories.get(i).is_some_and(Option::is_some)
            || self.velocities.get(i).is_some_and(|v| *v != DVec2::ZERO)
    }

    /// The discs that ever move, with their indices.
    #[must_use]
    pub fn moving_discs(&self, discs: &[Obstacle]) -> Vec<(usize, Obstacle)> {
        discs
            .iter()
            .enumerate()
            .filter(|(i, _)| self.moves(*i))
            .map(|(i, o)| (i, o.clone()))
            .collect()
    }

    /// The largest speed disc `i` ever has (its velocity, or its fastest keyframe segment).
    #[must_use]
    pub fn top_speed(&self, i: usize) -> f64 {
        match self.trajectories.get(i) {
            Some(Some(t)) => t
                .keyframes
                .windows(2)
                .map(|w| (w[1].1 - w[0].1).length() / (w[1].0 - w[0].0))
                .fold(0.0, f64::max),
            _ => self.velocities.get(i).map_or(0.0, |v| v.length()),
        }
    }

    /// Every disc at time `t`.
    #[must_use]
    pub fn discs_at(&self, discs: &[Obstacle], bounds: &Bounds, t: f64) -> Vec<Obstacle> {
        if !self.moving() {
            return discs.to_vec();
        }
        discs
            .iter()
            .enumerate()
            .map(|(i, o)| o.at(self.state(i, o, bounds, t).0))
            .collect()
    }

    /// The discs at time `t` grown by `robot_radius` ([`footprint_at`] with trajectories).
    #[must_use]
    pub fn footprint_at(
        &self,
        discs: &[Obstacle],
        bounds: &Bounds,
        t: f64,
        params: &Params,
    ) -> Vec<Obstacle> {
        let now = self.discs_at(discs, bounds, t);
        let r = params.robot_radius;
        if r > 0.0 {
            inflate(&now, r)
        } else {
            now
        }
    }
}

/// Every disc at time `t` (`velocities` empty: nothing moves).
#[must_use]
pub fn obstacles_at(
    obstacles: &[Obstacle],
    velocities: &[DVec2],
    bounds: &Bounds,
    t: f64,
) -> Vec<Obstacle> {
    if velocities.is_empty() {
        return obstacles.to_vec();
    }
    obstacles
        .iter()
        .zip(velocities)
        .map(|(o, v)| o.at(position_at(o, *v, bounds, t)))
        .collect()
}

/// The discs at time `t` as the vehicle's footprint meets them: each disc where the scene puts
/// it ([`obstacles_at`], from its own radius), then grown by `robot_radius`.
#[must_use]
pub fn footprint_at(
    discs: &[Obstacle],
    velocities: &[DVec2],
    bounds: &Bounds,
    t: f64,
    params: &Params,
) -> Vec<Obstacle> {
    let now = obstacles_at(discs, velocities, bounds, t);
    let r = params.robot_radius;
    if r > 0.0 {
        inflate(&now, r)
    } else {
        now
    }
}

/// The discs every planner works on at time 0: the scene's, inflated by `robot_radius` when
/// the vehicle has a footprint (ours), indexed with reach rho0.
#[must_use]
pub fn planning_obstacles(scenario: &Scenario) -> ObstacleSet {
    let r = scenario.params.robot_radius;
    if r > 0.0 {
        ObstacleSet::new(&inflate(&scenario.obstacles, r), scenario.params.rho0)
    } else {
        ObstacleSet::new(&scenario.obstacles, scenario.params.rho0)
    }
}

/// Whether any of these velocities is not zero.
#[must_use]
pub fn moving(velocities: &[DVec2]) -> bool {
    velocities.iter().any(|v| *v != DVec2::ZERO)
}

/// The discs of `discs` whose surface is within `range` of `q` (a range sensor's view).
#[must_use]
pub fn in_range(q: DVec2, discs: &[Obstacle], range: f64) -> Vec<Obstacle> {
    discs
        .iter()
        .filter(|o| distance_point_circle(q, o) <= range)
        .cloned()
        .collect()
}

/// One LiDAR scan from `q` over `discs`: `params.lidar_beams` beams evenly over 360 degrees
/// (beam 0 along +x), each reaching `sensor_range`; a beam that hits a disc returns the hit
/// distance plus Gaussian noise of `lidar_noise` (clamped to the range). Returns the hit points.
/// The noise of scan `step` comes from its own stream of the `lidar_seed` generator, so a run
/// (and any single scan of it) replays exactly.
#[must_use]
pub fn lidar_scan(q: DVec2, discs: &[Obstacle], params: &Params, step: u64) -> Vec<DVec2> {
    let range = params.sensor_range;
    let near: Vec<&Obstacle> = discs
        .iter()
        .filter(|o| distance_point_circle(q, o) <= range)
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(params.lidar_seed);
    rng.set_stream(step);
    let noise = Normal::new(0.0, params.lidar_noise).ok();
    let n = params.lidar_beams;
    let mut hits = Vec::with_capacity(n);
    for b in 0..n {
        let a = std::f64::consts::TAU * b as f64 / n as f64;
        // libm, not the platform's maths: the same beams natively and in the browser.
        let dir = DVec2::new(libm::cos(a), libm::sin(a));
        let mut best = f64::INFINITY;
        for o in &near {
            let hit = if o.is_disc() {
                ray_circle(q, dir, o)
            } else {
                // A segment as long as the range, or past the whole shape when it is longer.
                let far = (o.center - q).length() + o.bounding_radius() + 1.0;
                crate::geometry::segment_circle_entry(q, q + dir * range.min(far), o)
            };
            if let Some(s) = hit {
                best = best.min(s);
            }
        }
        if best <= range {
            let e = match noise {
                Some(d) if params.lidar_noise > 0.0 => d.sample(&mut rng),
                _ => 0.0,
            };
            hits.push(q + dir * (best + e).clamp(0.0, range));
        }
    }
    hits
}

/// Distance along the unit ray `q + s dir` (s >= 0) to the circle `o` (0 from inside).
fn ray_circle(q: DVec2, dir: DVec2, o: &Obstacle) -> Option<f64> {
    let f = q - o.center;
    let c = f.length_squared() - o.radius * o.radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = f.dot(dir);
    let disc = b * b - c;
    if b > 0.0 || disc < 0.0 {
        return None;
    }
    Some(-b - disc.sqrt())
}

/// One beam of a [`Scan`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Beam {
    /// Unit direction of the beam (world frame).
    pub dir: DVec2,
    /// The range it reports (m): to the hit, or the sensor's reach when nothing returned.
    pub range: f64,
    /// Whether something returned (a hit at `range`), or the beam reached `sensor_range`.
    pub hit: bool,
}

impl Beam {
    /// Where the beam ends, from `origin`.
    #[must_use]
    pub fn end(&self, origin: DVec2) -> DVec2 {
        origin + self.dir * self.range
    }
}

/// What one turn of the vehicle's laser reports (ours): where the laser was and each
/// beam's range. Beams whose return fell below `lidar_min_range` are left out (no information).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scan {
    /// The laser's position.
    pub origin: DVec2,
    /// Every beam that reported (a hit, or nothing within range).
    pub beams: Vec<Beam>,
}

impl Scan {
    /// The hit points.
    #[must_use]
    pub fn hits(&self) -> Vec<DVec2> {
        self.beams
            .iter()
            .filter(|b| b.hit)
            .map(|b| b.end(self.origin))
            .collect()
    }
}

/// Where a vehicle faces at the start (radians): `start_heading`, else toward the goal (0 when
/// the goal is the start) — the laser's frame for the first scan.
#[must_use]
pub fn initial_facing(start_heading: Option<f64>, start: DVec2, goal: DVec2) -> f64 {
    start_heading.unwrap_or_else(|| {
        let d = goal - start;
        if d == DVec2::ZERO {
            0.0
        } else {
            libm::atan2(d.y, d.x)
        }
    })
}

/// The direction of beam `b` of `n`: over 360 degrees beam 0 points along +x whatever the
/// heading (as [`lidar_scan`]); over a narrower `lidar_fov` the beams spread evenly from
/// `-fov/2` to `+fov/2` about `heading` (radians).
#[must_use]
pub fn beam_angle(b: usize, n: usize, heading: f64, params: &Params) -> f64 {
    if params.lidar_fov >= 360.0 {
        std::f64::consts::TAU * b as f64 / n as f64
    } else {
        let fov = params.lidar_fov.to_radians();
        let spacing = if n > 1 { fov / (n - 1) as f64 } else { 0.0 };
        heading - 0.5 * fov + spacing * b as f64
    }
}

/// One scan of the physical laser (ours): from the vehicle at `q` facing `heading`
/// (radians), the laser sits `lidar_offset` ahead of the centre; `lidar_beams` beams over
/// `lidar_fov` ([`beam_angle`]) reach `sensor_range`, see the obstacles' true surfaces
/// (`obstacles` as the scene gives them, not grown by the footprint), and carry Gaussian noise
/// of `lidar_noise` (stream `step` of the `lidar_seed` generator, one draw per hit in beam order,
/// as [`lidar_scan`]); a return shorter than `lidar_min_range` is dropped. Each obstacle is
/// tested only against the beams inside its angular extent (its bounding circle as seen from
/// the laser), so a scan costs about the obstacles in range plus the beams that meet them.
#[must_use]
#[inline(never)]
pub fn laser_scan(
    q: DVec2,
    heading: f64,
    obstacles: &[Obstacle],
    params: &Params,
    step: u64,
) -> Scan {
    use std::f64::consts::TAU;
    let n = params.lidar_beams;
    let range = params.sensor_range;
    let origin = q + DVec2::new(libm::cos(heading), libm::sin(heading)) * params.lidar_offset;
    let dirs: Vec<DVec2> = (0..n)
        .map(|b| {
            let a = beam_angle(b, n, heading, params);
            DVec2::new(libm::cos(a), libm::sin(a))
        })
        .collect();
    // Beam angles relative to the first beam's, increasing by `spacing`, over `span`.
    let full = params.lidar_fov >= 360.0;
    let first = beam_angle(0, n, heading, params);
    let spacing = if full {
        TAU / n.max(1) as f64
    } else if n > 1 {
        params.lidar_fov.to_radians() / (n - 1) as f64
    } else {
        0.0
    };
    let fan = Fan {
        origin,
        dirs: &dirs,
        first,
        spacing,
        full,
        range,
    };
    let best = fan.nearest_hits(obstacles);
    let beams = measured(&best, &dirs, params, step);
    Scan { origin, beams }
}

/// The beams of one scan, as [`laser_scan`] lays them out.
struct Fan<'a> {
    origin: DVec2,
    dirs: &'a [DVec2],
    /// The first beam's angle, and the angle between two beams (0 with one beam).
    first: f64,
    spacing: f64,
    /// Round the full circle (the indices wrap).
    full: bool,
    range: f64,
}

impl Fan<'_> {
    /// The true distance along each beam to the first surface it meets (infinite: none);
    /// each obstacle is tested only against the beams inside its bounding circle's extent.
    fn nearest_hits(&self, obstacles: &[Obstacle]) -> Vec<f64> {
        use std::f64::consts::TAU;
        let (origin, n) = (self.origin, self.dirs.len());
        let mut best = vec![f64::INFINITY; n];
        let mut test = |b: usize, o: &Obstacle| {
            let dir = self.dirs[b];
            let hit = if o.is_disc() {
                ray_circle(origin, dir, o)
            } else {
                let far = (o.center - origin).length() + o.bounding_radius() + 1.0;
                crate::geometry::segment_circle_entry(origin, origin + dir * self.range.min(far), o)
            };
            if let Some(s) = hit {
                if s < best[b] {
                    best[b] = s;
                }
            }
        };
        for o in obstacles {
            let to = o.center - origin;
            let d = to.length();
            let r = o.bounding_radius();
            if d - r > self.range {
                continue;
            }
            if d <= r || self.spacing == 0.0 {
                for b in 0..n {
                    test(b, o);
                }
                continue;
            }
            // The bounding circle's angular extent, relative to the first beam, in [0, TAU).
            let half = (r / d).clamp(-1.0, 1.0).asin() + 1e-9;
            let centre = libm::atan2(to.y, to.x) - self.first;
            let lo = (centre - half).rem_euclid(TAU);
            let width = 2.0 * half;
            // Beams k with lo <= k * spacing <= lo + width, modulo TAU: round the full circle
            // the indices wrap; over a narrower view the extent may also sit one turn lower.
            if self.full {
                let k0 = (lo / self.spacing).ceil() as i64;
                let k1 = ((lo + width) / self.spacing).floor() as i64;
                for k in k0..=k1 {
                    test(k.rem_euclid(n as i64) as usize, o);
                }
            } else {
                for shift in [0.0, TAU] {
                    let k0 = ((lo - shift) / self.spacing).ceil().max(0.0);
                    let k1 = ((lo + width - shift) / self.spacing)
                        .floor()
                        .min((n - 1) as f64);
                    if k0 <= k1 {
                        for k in k0 as usize..=k1 as usize {
                            test(k, o);
                        }
                    }
                }
            }
        }
        best
    }
}

/// What the laser reports of the true distances `best`: each hit within range with its
/// Gaussian noise (seeded by `lidar_seed`, stream `step`), dropped below `lidar_min_range`;
/// a beam with no hit reads the full range.
fn measured(best: &[f64], dirs: &[DVec2], params: &Params, step: u64) -> Vec<Beam> {
    let range = params.sensor_range;
    let mut rng = ChaCha8Rng::seed_from_u64(params.lidar_seed);
    rng.set_stream(step);
    let noise = Normal::new(0.0, params.lidar_noise).ok();
    let mut beams = Vec::with_capacity(best.len());
    for (b, &s) in best.iter().enumerate() {
        if s <= range {
            let e = match noise {
                Some(d) if params.lidar_noise > 0.0 => d.sample(&mut rng),
                _ => 0.0,
            };
            let measured = (s + e).clamp(0.0, range);
            if measured < params.lidar_min_range {
                continue;
            }
            beams.push(Beam {
                dir: dirs[b],
                range: measured,
                hit: true,
            });
        } else {
            beams.push(Beam {
                dir: dirs[b],
                range,
                hit: false,
            });
        }
    }
    beams
}
