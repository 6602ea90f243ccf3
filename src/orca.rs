//! Ours: Optimal Reciprocal Collision Avoidance (ORCA; van den Berg, Guy, Lin and Manocha,
//! "Reciprocal n-body collision avoidance", ISRR 2009) for discs, the rule CrowdNav's and
//! CrowdNav++'s simulated humans follow among themselves. It moves the humans
//! of [`crate::experiments::crowdnav`]; the robot is not one of its agents (the humans do not
//! yield to it).
//!
//! For each neighbour `B` of agent `A`, [`half_plane`] builds ORCA^tau_{A|B}: the half-plane of
//! velocities that keeps `A` and `B` apart for `tau` seconds if `B` takes the other half of the
//! avoidance (`u / 2` each, the reciprocity). [`velocity`] then picks the velocity closest to the
//! preferred one inside every half-plane and the disc of the agent's top speed (a 2-D linear
//! program solved incrementally); when the half-planes leave nothing, the velocity that
//! violates the worst of them least. [`Crowd`] steps a set of agents synchronously (every agent
//! chooses from the same snapshot, then all move), as RVO2's simulator does.
//!
//! Why not a crate: the ORCA crates on crates.io work in `f32` (a second `glam`) and one draws
//! from an unseeded global random generator when two agents coincide, which would break the
//! seeded reproducibility of every table; this is about two hundred lines of `f64`.

use glam::DVec2;

/// One disc among the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agent {
    /// Centre (m).
    pub position: DVec2,
    /// Current velocity (m/s).
    pub velocity: DVec2,
    /// Radius (m), including any safety margin it keeps.
    pub radius: f64,
}

/// A half-plane of velocities: those on the left of the line through `point` along the unit
/// vector `direction` (where `det(direction, v - point) >= 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfPlane {
    /// A point on the boundary line.
    pub point: DVec2,
    /// The boundary's unit direction; the allowed side is on its left.
    pub direction: DVec2,
}

impl HalfPlane {
    /// How far `v` lies outside the half-plane (negative or zero inside).
    #[must_use]
    pub fn violation(&self, v: DVec2) -> f64 {
        det(self.direction, self.point - v)
    }
}

const EPSILON: f64 = 1e-9;

fn det(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// ORCA^tau_{A|B}: the velocities of `a` that avoid `b` for `tau` seconds when `b` does its half
/// (`tau > 0`). Agents already overlapping are pushed apart within one `dt` instead.
#[must_use]
pub fn half_plane(a: &Agent, b: &Agent, tau: f64, dt: f64) -> HalfPlane {
    let rel_pos = b.position - a.position;
    let rel_vel = a.velocity - b.velocity;
    let dist_sq = rel_pos.length_squared();
    let r = a.radius + b.radius;
    let r_sq = r * r;
    let (direction, u);
    if dist_sq > r_sq {
        // The velocity obstacle: a cone truncated by the disc of radius r / tau around
        // rel_pos / tau. w points from that disc's centre to the relative velocity.
        let w = rel_vel - rel_pos / tau;
        let w_len_sq = w.length_squared();
        let dot = w.dot(rel_pos);
        if dot < 0.0 && dot * dot > r_sq * w_len_sq {
            // Closest to the truncating disc.
            let w_len = w_len_sq.sqrt();
            let unit = w / w_len;
            direction = DVec2::new(unit.y, -unit.x);
            u = (r / tau - w_len) * unit;
        } else {
            // Closest to one of the cone's legs.
            let leg = (dist_sq - r_sq).sqrt();
            direction = if det(rel_pos, w) > 0.0 {
                DVec2::new(
                    rel_pos.x * leg - rel_pos.y * r,
                    rel_pos.x * r + rel_pos.y * leg,
                ) / dist_sq
            } else {
                -DVec2::new(
                    rel_pos.x * leg + rel_pos.y * r,
                    -rel_pos.x * r + rel_pos.y * leg,
                ) / dist_sq
            };
            u = rel_vel.dot(direction) * direction - rel_vel;
        }
    } else {
        // Already overlapping: separate within one time step.
        let w = rel_vel - rel_pos / dt;
        let w_len = w.length();
        let unit = if w_len > EPSILON {
            w / w_len
        } else {
            // Coincident with equal velocities: any fixed direction (deterministic).
            DVec2::X
        };
        direction = DVec2::new(unit.y, -unit.x);
        u = (r / dt - w_len) * unit;
    }
    HalfPlane {
        point: a.velocity + 0.5 * u,
        direction,
    }
}

/// The velocity on line `no` closest to `preferred` (or furthest along it when `along`) that
/// satisfies lines `0..no` and the speed disc; `None` when there is none.
fn program_1(
    lines: &[HalfPlane],
    no: usize,
    speed: f64,
    preferred: DVec2,
    along: bool,
) -> Option<DVec2> {
    let line = lines[no];
    let dot = line.point.dot(line.direction);
    let disc = dot * dot + speed * speed - line.point.length_squared();
    if disc < 0.0 {
        return None;
    }
    let root = disc.sqrt();
    let (mut left, mut right) = (-dot - root, -dot + root);
    for other in &lines[..no] {
        let denominator = det(line.direction, other.direction);
        let numerator = det(other.direction, line.point - other.point);
        if denominator.abs() <= EPSILON {
            // Parallel lines.
            if numerator < 0.0 {
                return None;
            }
            continue;
        }
        let t = numerator / denominator;
        if denominator >= 0.0 {
            right = right.min(t);
        } else {
            left = left.max(t);
        }
        if left > right {
            return None;
        }
    }
    let t = if along {
        if preferred.dot(line.direction) > 0.0 {
            right
        } else {
            left
        }
    } else {
        line.direction
            .dot(preferred - line.point)
            .clamp(left, right)
    };
    Some(line.point + t * line.direction)
}

/// The velocity closest to `preferred` (or furthest along the unit `preferred` when `along`)
/// inside every line and the speed disc, and the index of the first line that could not be
/// satisfied (`lines.len()` when all are).
fn program_2(lines: &[HalfPlane], speed: f64, preferred: DVec2, along: bool) -> (DVec2, usize) {
    let mut result = if along {
        preferred * speed
    } else if preferred.length_squared() > speed * speed {
        preferred.normalize() * speed
    } else {
        preferred
    };
    for i in 0..lines.len() {
        if lines[i].violation(result) > 0.0 {
            match program_1(lines, i, speed, preferred, along) {
                Some(v) => result = v,
                None => return (result, i),
            }
        }
    }
    (result, lines.len())
}

/// When the lines leave nothing: the velocity in the speed disc that minimises the largest
/// violation, starting from line `begin` (the first that failed) and `result`.
fn program_3(lines: &[HalfPlane], begin: usize, speed: f64, mut result: DVec2) -> DVec2 {
    let mut distance = 0.0;
    for i in begin..lines.len() {
        if lines[i].violation(result) <= distance {
            continue;
        }
        // Project lines 0..i onto line i: the bisectors along which both violations match.
        let mut projected = Vec::with_capacity(i);
        for j in 0..i {
            let d = det(lines[i].direction, lines[j].direction);
            let point = if d.abs() <= EPSILON {
                if lines[i].direction.dot(lines[j].direction) > 0.0 {
                    // Same direction: line j adds nothing here.
                    continue;
                }
                0.5 * (lines[i].point + lines[j].point)
            } else {
                lines[i].point
                    + (det(lines[j].direction, lines[i].point - lines[j].point) / d)
                        * lines[i].direction
            };
            projected.push(HalfPlane {
                point,
                direction: (lines[j].direction - lines[i].direction).normalize(),
            });
        }
        let outward = DVec2::new(-lines[i].direction.y, lines[i].direction.x);
        let (v, failed) = program_2(&projected, speed, outward, true);
        // Failing here can only be rounding: keep the previous result.
        if failed == projected.len() {
            result = v;
        }
        distance = lines[i].violation(result);
    }
    result
}

/// The half-planes `a` must respect among `neighbours` (nearest first).
#[must_use]
pub fn half_planes(a: &Agent, neighbours: &[Agent], tau: f64, dt: f64) -> Vec<HalfPlane> {
    let mut near: Vec<&Agent> = neighbours.iter().collect();
    near.sort_by(|p, q| {
        (p.position - a.position)
            .length_squared()
            .total_cmp(&(q.position - a.position).length_squared())
    });
    near.iter().map(|b| half_plane(a, b, tau, dt)).collect()
}

/// ORCA's new velocity for `a`: the one closest to `preferred` within `max_speed` inside every
/// ORCA half-plane of `neighbours` (time horizon `tau`, time step `dt`); when they leave
/// nothing, the one that violates the worst half-plane least.
#[must_use]
pub fn velocity(
    a: &Agent,
    neighbours: &[Agent],
    preferred: DVec2,
    max_speed: f64,
    tau: f64,
    dt: f64,
) -> DVec2 {
    let lines = half_planes(a, neighbours, tau, dt);
    solve(&lines, preferred, max_speed)
}

/// The velocity closest to `preferred` within `max_speed` inside every half-plane of `lines`
/// (taken in order), or when none is, the one whose largest violation is least.
#[must_use]
pub fn solve(lines: &[HalfPlane], preferred: DVec2, max_speed: f64) -> DVec2 {
    let (v, failed) = program_2(lines, max_speed, preferred, false);
    if failed < lines.len() {
        program_3(lines, failed, max_speed, v)
    } else {
        v
    }
}

/// How a [`Crowd`] chooses (CrowdNav's ORCA settings by default: 10 m neighbourhood, 5 s
/// horizon).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Only agents whose centres are within this distance (m) are neighbours.
    pub neighbour_distance: f64,
    /// The time horizon `tau` (s).
    pub time_horizon: f64,
    /// The time step (s).
    pub time_step: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            neighbour_distance: 10.0,
            time_horizon: 5.0,
            time_step: 0.25,
        }
    }
}

/// Agents stepped together, each with its top speed.
#[derive(Debug, Clone)]
pub struct Crowd {
    /// The agents, now.
    pub agents: Vec<Agent>,
    /// Each agent's top speed (m/s).
    pub max_speeds: Vec<f64>,
    /// The rules.
    pub settings: Settings,
}

impl Crowd {
    /// One step: every agent chooses its velocity toward `preferred[i]` from the same snapshot,
    /// then all move for one time step.
    ///
    /// # Panics
    /// If `preferred` has not one velocity per agent.
    pub fn step(&mut self, preferred: &[DVec2]) {
        assert_eq!(
            preferred.len(),
            self.agents.len(),
            "one preferred velocity per agent"
        );
        let s = self.settings;
        let reach = s.neighbour_distance * s.neighbour_distance;
        let chosen: Vec<DVec2> = self
            .agents
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let near: Vec<Agent> = self
                    .agents
                    .iter()
                    .enumerate()
                    .filter(|(j, b)| *j != i && (b.position - a.position).length_squared() < reach)
                    .map(|(_, b)| *b)
                    .collect();
                velocity(
                    a,
                    &near,
                    preferred[i],
                    self.max_speeds[i],
                    s.time_horizon,
                    s.time_step,
                )
            })
            .collect();
        for (a, v) in self.agents.iter_mut().zip(chosen) {
            a.velocity = v;
            a.position += v * s.time_step;
        }
    }
}

/// The preferred velocity toward `goal` at `speed`: full speed when farther than one metre,
/// proportionally slower within it (CrowdNav's ORCA rule).
#[must_use]
pub fn toward(from: DVec2, goal: DVec2, speed: f64) -> DVec2 {
    let d = goal - from;
    let len = d.length();
    if len > 1.0 {
        d / len * speed
    } else {
        d * speed
    }
}
