//! Validation: every problem of a scenario, each with its field and a specific message.

use glam::DVec2;

use super::kind_name;
use super::Scenario;
use super::Trajectory;
use crate::error::{Error, Pt};
use crate::geometry::{distance_point_circle, Obstacle};
use crate::params::limits;

fn finite_check(errors: &mut Vec<Error>, field: String, v: f64) {
    if !v.is_finite() {
        errors.push(Error::NonFinite { field, value: v });
    } else if v.abs() > limits::MAX_COORD {
        errors.push(Error::TooLarge {
            field,
            value: v,
            limit: limits::MAX_COORD,
        });
    }
}

impl Scenario {
    /// Every problem with this scenario (empty when valid).
    #[must_use]
    pub fn problems(&self) -> Vec<Error> {
        let mut errors = Vec::new();
        if self.obstacles.len() > limits::MAX_OBSTACLES {
            errors.push(Error::Limit {
                what: "obstacles",
                count: self.obstacles.len(),
                limit: limits::MAX_OBSTACLES,
            });
            return errors;
        }
        self.number_problems(&mut errors);
        self.obstacle_problems(&mut errors);
        self.motion_problems(&mut errors);
        errors.extend(self.params.problems());
        if !errors.is_empty() {
            // Geometry checks below assume finite, sane numbers.
            return errors;
        }
        let [x0, y0, x1, y1] = self.bounds;
        if !(x0 < x1 && y0 < y1) {
            errors.push(Error::InvalidBounds(x0, y0, x1, y1));
            return errors;
        }
        self.placement_problems(&mut errors);
        self.turn_problems(&mut errors);
        errors
    }

    /// The bounds, start and goal: finite and within the coordinate limit.
    fn number_problems(&self, errors: &mut Vec<Error>) {
        let names = ["bounds[0]", "bounds[1]", "bounds[2]", "bounds[3]"];
        for (name, v) in names.iter().zip(self.bounds) {
            finite_check(errors, (*name).into(), v);
        }
        for (what, p) in [("start", self.start), ("goal", self.goal)] {
            finite_check(errors, format!("{what}[0]"), p.x);
            finite_check(errors, format!("{what}[1]"), p.y);
        }
    }

    /// Each obstacle: finite, within the limits, a shape that is well formed; all shapes'
    /// vertices together within their limit.
    fn obstacle_problems(&self, errors: &mut Vec<Error>) {
        let mut vertices = 0usize;
        for (i, o) in self.obstacles.iter().enumerate() {
            if let Some(shape) = &o.shape {
                finite_check(errors, format!("obstacles[{i}] anchor x"), o.center.x);
                finite_check(errors, format!("obstacles[{i}] anchor y"), o.center.y);
                vertices += shape.edges().len();
                let (lo, hi) = o.bbox();
                for (k, v) in [lo.x, lo.y, hi.x, hi.y].into_iter().enumerate() {
                    if v.is_finite() && v.abs() > limits::MAX_COORD {
                        errors.push(Error::TooLarge {
                            field: format!(
                                "obstacles[{i}] ({}) extent {}",
                                kind_name(o),
                                ["xmin", "ymin", "xmax", "ymax"][k]
                            ),
                            value: v,
                            limit: limits::MAX_COORD,
                        });
                        break;
                    }
                }
                for p in shape.problems() {
                    errors.push(Error::Invalid(format!("obstacles[{i}].{p}")));
                }
                continue;
            }
            finite_check(errors, format!("obstacles[{i}].center[0]"), o.center.x);
            finite_check(errors, format!("obstacles[{i}].center[1]"), o.center.y);
            finite_check(errors, format!("obstacles[{i}].radius"), o.radius);
            if o.radius < 0.0 {
                errors.push(Error::NegativeRadius {
                    index: i,
                    radius: o.radius,
                });
            }
        }
        if vertices > limits::MAX_VERTICES {
            errors.push(Error::Limit {
                what: "shape vertices (all boxes, walls and polygons together)",
                count: vertices,
                limit: limits::MAX_VERTICES,
            });
        }
    }

    /// Velocities and trajectories (one per obstacle, finite, within the speed limit) and the
    /// start heading.
    fn motion_problems(&self, errors: &mut Vec<Error>) {
        if !self.velocities.is_empty() && self.velocities.len() != self.obstacles.len() {
            errors.push(Error::Invalid(format!(
                "velocities: {} given for {} obstacles (one per obstacle, or none)",
                self.velocities.len(),
                self.obstacles.len()
            )));
        }
        for (i, v) in self.velocities.iter().enumerate() {
            for (c, x) in [v.x, v.y].into_iter().enumerate() {
                if !x.is_finite() {
                    errors.push(Error::NonFinite {
                        field: format!("obstacles[{i}].velocity[{c}]"),
                        value: x,
                    });
                }
            }
            if v.is_finite() && v.length() > limits::MAX_SPEED {
                errors.push(Error::Invalid(format!(
                    "obstacles[{i}].velocity: speed {} m/s exceeds the limit of {:e} m/s",
                    v.length(),
                    limits::MAX_SPEED
                )));
            }
        }
        if !self.trajectories.is_empty() && self.trajectories.len() != self.obstacles.len() {
            errors.push(Error::Invalid(format!(
                "trajectories: {} given for {} obstacles (one per obstacle, or none)",
                self.trajectories.len(),
                self.obstacles.len()
            )));
        }
        for (i, t) in self.trajectories.iter().enumerate() {
            let Some(t) = t else { continue };
            trajectory_problems(errors, i, t, self);
        }
        if let Some(h) = self.start_heading {
            if !h.is_finite() {
                errors.push(Error::NonFinite {
                    field: "start_heading".into(),
                    value: h,
                });
            }
        }
    }

    /// Start and goal inside the bounds, outside every obstacle and clear of it by the
    /// footprint (the bounds are valid here).
    fn placement_problems(&self, errors: &mut Vec<Error>) {
        let [x0, y0, x1, y1] = self.bounds;
        let b = self.bounds_rect();
        for (what, p) in [("start", self.start), ("goal", self.goal)] {
            if !b.contains(p) {
                errors.push(Error::OutsideBounds {
                    what,
                    point: Pt(p.x, p.y),
                    xmin: x0,
                    ymin: y0,
                    xmax: x1,
                    ymax: y1,
                });
            }
            for (i, o) in self.obstacles.iter().enumerate() {
                if !o.is_disc() {
                    let d = distance_point_circle(p, o);
                    if d <= 0.0 {
                        errors.push(Error::Invalid(format!(
                            "{what} {} lies inside obstacles[{i}] (a {})",
                            Pt(p.x, p.y),
                            kind_name(o)
                        )));
                    } else if d <= self.params.robot_radius {
                        errors.push(Error::Invalid(format!(
                            "the vehicle (robot_radius {} m) at the {what} {} would overlap obstacles[{i}] (a {}): its surface is only {d} m away",
                            self.params.robot_radius,
                            Pt(p.x, p.y),
                            kind_name(o)
                        )));
                    }
                    continue;
                }
                if what == "goal" && p == o.center {
                    errors.push(Error::GoalAtObstacleCentre {
                        point: Pt(p.x, p.y),
                        index: i,
                    });
                } else if distance_point_circle(p, o) <= 0.0 {
                    errors.push(Error::InsideObstacle {
                        what,
                        point: Pt(p.x, p.y),
                        index: i,
                        centre: Pt(o.center.x, o.center.y),
                        radius: o.radius,
                    });
                } else if distance_point_circle(p, o) <= self.params.robot_radius {
                    errors.push(Error::Invalid(format!(
                        "the vehicle (robot_radius {} m) at the {what} {} would overlap obstacles[{i}] (centre {}, radius {}): its surface is only {} m away",
                        self.params.robot_radius,
                        Pt(p.x, p.y),
                        Pt(o.center.x, o.center.y),
                        o.radius,
                        distance_point_circle(p, o)
                    )));
                }
            }
        }
    }

    /// A turning radius the map can hold.
    fn turn_problems(&self, errors: &mut Vec<Error>) {
        let [x0, y0, x1, y1] = self.bounds;
        let r = self.params.min_turn_radius;
        if 2.0 * r > (x1 - x0).min(y1 - y0) {
            errors.push(Error::Invalid(format!(
                "min_turn_radius {r} m: a turn of the vehicle needs a circle {} m across, more than the map's smaller side ({} m), so no path can start",
                2.0 * r,
                (x1 - x0).min(y1 - y0)
            )));
        }
    }

    /// `Ok` when the scenario is valid, else every problem (see [`Error::Many`]).
    pub fn validate(&self) -> Result<(), Error> {
        Error::from_list(self.problems())
    }
}

/// What a trajectory moves: a disc's or box's center, a wall's midpoint, a polygon's first vertex.
fn anchor_name(o: &Obstacle) -> &'static str {
    match kind_name(o) {
        "wall" => "midpoint (between from and to)",
        "polygon" => "first vertex",
        _ => "center",
    }
}

/// The problems of obstacle `i`'s trajectory `t` (specific messages, one per problem).
fn trajectory_problems(errors: &mut Vec<Error>, i: usize, t: &Trajectory, s: &Scenario) {
    let field = format!("obstacles[{i}].trajectory");
    if t.keyframes.is_empty() {
        errors.push(Error::Invalid(format!(
            "{field}.keyframes: empty; give at least the first keyframe [0, x, y] at the obstacle's center"
        )));
        return;
    }
    if s.velocities.get(i).is_some_and(|v| *v != DVec2::ZERO) {
        errors.push(Error::Invalid(format!(
            "obstacles[{i}]: give either a velocity or a trajectory, not both"
        )));
    }
    let mut finite = true;
    for (k, (time, p)) in t.keyframes.iter().enumerate() {
        for (c, x) in [*time, p.x, p.y].into_iter().enumerate() {
            if !x.is_finite() {
                finite = false;
                errors.push(Error::NonFinite {
                    field: format!("{field}.keyframes[{k}][{c}]"),
                    value: x,
                });
            }
        }
    }
    if !finite {
        return;
    }
    let (t0, p0) = t.keyframes[0];
    if t0 != 0.0 {
        errors.push(Error::Invalid(format!(
            "{field}.keyframes[0]: the first keyframe's time must be 0, not {t0}"
        )));
    }
    if let Some(o) = s.obstacles.get(i) {
        if (p0 - o.center).length() > 1e-9 * (1.0 + o.center.length()) {
            errors.push(Error::Invalid(format!(
                "{field}.keyframes[0]: the first keyframe ({}, {}) must be the obstacle's {} ({}, {})",
                p0.x, p0.y, anchor_name(o), o.center.x, o.center.y
            )));
        }
    }
    for (k, w) in t.keyframes.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        if b.0 <= a.0 {
            errors.push(Error::Invalid(format!(
                "{field}.keyframes[{}]: times must ascend, but {} follows {}",
                k + 1,
                b.0,
                a.0
            )));
            continue;
        }
        let speed = (b.1 - a.1).length() / (b.0 - a.0);
        if speed > limits::MAX_SPEED {
            errors.push(Error::Invalid(format!(
                "{field}.keyframes[{}]: a speed of {speed} m/s exceeds the limit of {:e} m/s",
                k + 1,
                limits::MAX_SPEED
            )));
        }
    }
    if t.looped && t.period() <= 0.0 {
        errors.push(Error::Invalid(format!(
            "{field}: a looped trajectory needs a last keyframe after time 0 (its period)"
        )));
    }
}
