//! Scenario files: the JSON format of `scenarios/*.json`, parsing and validation.
//!
//! - [`Scenario`]: bounds, start, goal, obstacles, optional parameter overrides and expectations.
//! - [`Scenario::from_json`]: parse + [`Scenario::validate`]; every problem is reported.
//! - [`Expect`]: the optional `expect` block the test suite checks against the planner.

use glam::DVec2;
use serde::{Deserialize, Serialize, Serializer};

use crate::error::{Error, Pt};
use crate::geometry::{distance_point_circle, Bounds, Obstacle};
use crate::params::{limits, Params, PARAM_NAMES};
use crate::shape::{Shape, Spec};

/// What a planner is expected to do on a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Expectation {
    /// Outcome `reached`.
    Reach,
    /// Any other outcome.
    Fail,
}

/// The optional `expect` block.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expect {
    /// Classic APF (all improvements off).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub traditional: Option<Expectation>,
    /// The paper's method (all improvements on).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub improved: Option<Expectation>,
    /// The RRT baseline with seed 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rrt: Option<Expectation>,
}

impl Expect {
    fn is_empty(&self) -> bool {
        *self == Self::default()
    }
}

/// One planning problem, as stored in `scenarios/*.json`.
///
/// In the file an obstacle may carry `velocity: [vx, vy]` (ours, moving obstacles); here the
/// velocities sit beside the discs in [`Scenario::velocities`], so the planners' disc type
/// stays two numbers and a point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ScenarioFile", into = "ScenarioFile")]
pub struct Scenario {
    /// Short title.
    pub name: String,
    /// What the scene is and what it tests.
    pub description: String,
    /// `[xmin, ymin, xmax, ymax]` in metres.
    pub bounds: [f64; 4],
    /// Start `[x, y]`.
    pub start: DVec2,
    /// Goal `[x, y]`.
    pub goal: DVec2,
    /// Circle obstacles (their positions at time 0).
    pub obstacles: Vec<Obstacle>,
    /// Ours: the obstacles' velocities (m/s), one per obstacle, or empty when nothing moves.
    pub velocities: Vec<DVec2>,
    /// Ours: the obstacles' keyframed trajectories, one per obstacle (`None`: the velocity, if
    /// any, moves it), or empty when no obstacle has one.
    pub trajectories: Vec<Option<Trajectory>>,
    /// Ours: the vehicle's heading at the start (radians from +x, counter-clockwise); `None`:
    /// toward the goal. Used by `min_turn_radius`.
    pub start_heading: Option<f64>,
    /// Overrides of the Table 1 defaults.
    pub params: Params,
    /// Expected outcomes, checked by the test suite.
    pub expect: Expect,
}

/// Ours: an obstacle's motion along keyframes `(t, position)`, linear between them. Times
/// ascend from 0 and the first keyframe is the obstacle's `center`; with `looped` the motion
/// repeats with the period of the last keyframe's time (jumping back to the first keyframe),
/// without it the disc stays at its last keyframe. Keyframed discs do not bounce.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// `(t, position)`, times ascending from 0.
    pub keyframes: Vec<(f64, DVec2)>,
    /// Repeat with the period of the last keyframe's time.
    pub looped: bool,
}

impl Trajectory {
    /// The last keyframe's time (the period when looped).
    #[must_use]
    pub fn period(&self) -> f64 {
        self.keyframes.last().map_or(0.0, |k| k.0)
    }

    /// The segment `(k, fraction)` at time `t`: between keyframes `k` and `k + 1`; `None` once
    /// a trajectory without `looped` has ended (or has one keyframe).
    fn segment(&self, t: f64) -> Option<(usize, f64)> {
        let period = self.period();
        let u = if self.looped && period > 0.0 {
            t.rem_euclid(period)
        } else {
            t.max(0.0)
        };
        let k = self.keyframes.partition_point(|f| f.0 <= u);
        if k == 0 || k >= self.keyframes.len() {
            return None;
        }
        let (a, b) = (self.keyframes[k - 1], self.keyframes[k]);
        let span = b.0 - a.0;
        Some((k - 1, if span > 0.0 { (u - a.0) / span } else { 0.0 }))
    }

    /// The first jump of a looped trajectory in `(t0, t1]`: the time it wraps, where it was
    /// just before (the last keyframe) and where it goes (the first). `None` when it does not
    /// loop, when its loop closes (last keyframe at the first), or when no wrap falls inside.
    #[must_use]
    pub fn jump(&self, t0: f64, t1: f64) -> Option<(f64, DVec2, DVec2)> {
        let period = self.period();
        let (first, last) = (self.keyframes.first()?.1, self.keyframes.last()?.1);
        if !self.looped || period <= 0.0 || first == last || t1 <= t0 {
            return None;
        }
        let at = ((t0 / period).floor() + 1.0) * period;
        (at <= t1).then_some((at, last, first))
    }

    /// The position at time `t`.
    #[must_use]
    pub fn position(&self, t: f64) -> DVec2 {
        match self.segment(t) {
            Some((k, f)) => self.keyframes[k].1.lerp(self.keyframes[k + 1].1, f),
            None => self.keyframes.last().map_or(DVec2::ZERO, |k| k.1),
        }
    }

    /// The velocity at time `t` (zero once it has ended).
    #[must_use]
    pub fn velocity(&self, t: f64) -> DVec2 {
        match self.segment(t) {
            Some((k, _)) => {
                let (a, b) = (self.keyframes[k], self.keyframes[k + 1]);
                (b.1 - a.1) / (b.0 - a.0)
            }
            None => DVec2::ZERO,
        }
    }
}

/// A trajectory as written in the file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrajectoryFile {
    keyframes: Vec<[f64; 3]>,
    #[serde(default, rename = "loop", skip_serializing_if = "std::ops::Not::not")]
    looped: bool,
}

/// An obstacle as written in the file: a disc (`center`, `radius`) or ours (issue 34) a `box`,
/// a `polygon` (with optional `holes`) or a `wall`; moving when it has a velocity or a
/// trajectory.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ObstacleFile {
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        with = "crate::geometry::opt_point"
    )]
    center: Option<DVec2>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    radius: Option<f64>,
    #[serde(default, rename = "box", skip_serializing_if = "Option::is_none")]
    rect: Option<BoxFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    polygon: Option<Vec<[f64; 2]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    holes: Option<Vec<Vec<[f64; 2]>>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    wall: Option<WallFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    velocity: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    trajectory: Option<TrajectoryFile>,
}

/// `{"center": [x, y], "size": [w, h], "yaw": a}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxFile {
    #[serde(with = "crate::geometry::point")]
    center: DVec2,
    #[serde(with = "crate::geometry::point")]
    size: DVec2,
    #[serde(default, skip_serializing_if = "is_zero")]
    yaw: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// `{"from": [x, y], "to": [x, y], "thickness": t}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct WallFile {
    #[serde(with = "crate::geometry::point")]
    from: DVec2,
    #[serde(with = "crate::geometry::point")]
    to: DVec2,
    thickness: f64,
}

impl ObstacleFile {
    /// The obstacle this entry describes, or why it describes none (`i`: its index).
    fn obstacle(&self, i: usize) -> Result<Obstacle, String> {
        let kinds = [
            self.center.is_some() || self.radius.is_some(),
            self.rect.is_some(),
            self.polygon.is_some(),
            self.wall.is_some(),
        ];
        let n = kinds.iter().filter(|k| **k).count();
        if n != 1 {
            return Err(format!(
                "obstacles[{i}]: give exactly one of a disc (\"center\" and \"radius\"), \"box\", \"polygon\" or \"wall\"; {}",
                if n == 0 { "it has none".to_string() } else { "it mixes them".to_string() }
            ));
        }
        if self.holes.is_some() && self.polygon.is_none() {
            return Err(format!("obstacles[{i}]: \"holes\" belong to a \"polygon\""));
        }
        if kinds[0] {
            return match (self.center, self.radius) {
                (Some(c), Some(r)) => Ok(Obstacle::disc(c, r)),
                (None, _) => Err(format!("obstacles[{i}]: a disc needs \"center\" [x, y]")),
                (_, None) => Err(format!("obstacles[{i}]: a disc needs \"radius\"")),
            };
        }
        if let Some(b) = &self.rect {
            return Ok(Obstacle::shaped(
                b.center,
                Shape::new(Spec::Box {
                    size: b.size,
                    yaw: b.yaw,
                }),
            ));
        }
        if let Some(w) = &self.wall {
            let mid = (w.from + w.to) / 2.0;
            return Ok(Obstacle::shaped(
                mid,
                Shape::new(Spec::Wall {
                    half: w.to - mid,
                    thickness: w.thickness,
                })
                .with_source(mid, vec![vec![w.from, w.to]]),
            ));
        }
        let outer = self.polygon.as_deref().unwrap_or_default();
        let anchor = outer.first().map_or(DVec2::ZERO, |p| DVec2::from(*p));
        let ring =
            |r: &[[f64; 2]]| -> Vec<DVec2> { r.iter().map(|p| DVec2::from(*p) - anchor).collect() };
        let mut rings = vec![ring(outer)];
        rings.extend(self.holes.iter().flatten().map(|h| ring(h)));
        let abs = |r: &[[f64; 2]]| -> Vec<DVec2> { r.iter().map(|p| DVec2::from(*p)).collect() };
        let mut written = vec![abs(outer)];
        written.extend(self.holes.iter().flatten().map(|h| abs(h)));
        Ok(Obstacle::shaped(
            anchor,
            Shape::new(Spec::Polygon { rings }).with_source(anchor, written),
        ))
    }

    /// The file entry of `o` (without motion).
    fn of(o: &Obstacle) -> Self {
        let Some(shape) = &o.shape else {
            return Self {
                center: Some(o.center),
                radius: Some(o.radius),
                ..Self::default()
            };
        };
        let c = o.center;
        // Unmoved: the file's own numbers (anchor-relative ones would round differently).
        let source = shape.source().filter(|(at, _)| *at == c).map(|s| &s.1);
        match &shape.spec {
            Spec::Box { size, yaw } => Self {
                rect: Some(BoxFile {
                    center: c,
                    size: *size,
                    yaw: *yaw,
                }),
                ..Self::default()
            },
            Spec::Wall { half, thickness } => {
                let (from, to) = match source.and_then(|s| s.first()) {
                    Some(ends) if ends.len() == 2 => (ends[0], ends[1]),
                    _ => (c - *half, c + *half),
                };
                Self {
                    wall: Some(WallFile {
                        from,
                        to,
                        thickness: *thickness,
                    }),
                    ..Self::default()
                }
            }
            Spec::Polygon { rings } => {
                let written: Vec<Vec<[f64; 2]>> = match source {
                    Some(s) => s
                        .iter()
                        .map(|r| r.iter().map(|p| p.to_array()).collect())
                        .collect(),
                    None => rings
                        .iter()
                        .map(|r| r.iter().map(|p| (*p + c).to_array()).collect())
                        .collect(),
                };
                Self {
                    polygon: written.first().cloned(),
                    holes: (written.len() > 1).then(|| written[1..].to_vec()),
                    ..Self::default()
                }
            }
        }
    }
}

/// Ours (issue 34): one obstacle entry in the file's format (a disc, `box`, `wall` or
/// `polygon`, without `velocity` or `trajectory`) from JSON text, for an edit that adds or
/// reshapes obstacle `index` (the page's drawing tools). The values are checked when the
/// edited scene is validated as a whole.
///
/// # Errors
/// [`Error::Json`] for text that is not such an entry, naming `obstacles[index]`.
pub fn parse_obstacle(text: &str, index: usize) -> Result<Obstacle, Error> {
    let mut de = serde_json::Deserializer::from_str(text);
    let o = obstacle_from(&mut de, index)?;
    de.end()
        .map_err(|e| Error::Json(format!("obstacles[{index}]: {e}")))?;
    Ok(o)
}

/// [`parse_obstacle`] from any serde deserializer (the wasm edge reads a JS object).
///
/// # Errors
/// [`Error::Json`] for a value that is not an obstacle entry, naming `obstacles[index]`.
pub fn obstacle_from<'de, D: serde::Deserializer<'de>>(
    d: D,
    index: usize,
) -> Result<Obstacle, Error>
where
    D::Error: std::fmt::Display,
{
    let f = ObstacleFile::deserialize(d)
        .map_err(|e| Error::Json(format!("obstacles[{index}]: {e}")))?;
    if f.velocity.is_some() || f.trajectory.is_some() {
        return Err(Error::Json(format!(
            "obstacles[{index}]: a drawn or reshaped obstacle is given without \"velocity\" or \"trajectory\" (an obstacle keeps its own motion)"
        )));
    }
    f.obstacle(index).map_err(Error::Json)
}

impl TryFrom<ScenarioFile> for Scenario {
    type Error = String;
    fn try_from(f: ScenarioFile) -> Result<Self, String> {
        let obstacles = f
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| o.obstacle(i))
            .collect::<Result<Vec<_>, _>>()?;
        let moving = f.obstacles.iter().any(|o| o.velocity.is_some());
        let keyframed = f.obstacles.iter().any(|o| o.trajectory.is_some());
        Ok(Self {
            trajectories: if keyframed {
                f.obstacles
                    .iter()
                    .map(|o| {
                        o.trajectory.as_ref().map(|t| Trajectory {
                            keyframes: t
                                .keyframes
                                .iter()
                                .map(|k| (k[0], DVec2::new(k[1], k[2])))
                                .collect(),
                            looped: t.looped,
                        })
                    })
                    .collect()
            } else {
                Vec::new()
            },
            name: f.name,
            description: f.description,
            bounds: f.bounds,
            start: f.start,
            goal: f.goal,
            velocities: if moving {
                f.obstacles
                    .iter()
                    .map(|o| o.velocity.map_or(DVec2::ZERO, DVec2::from))
                    .collect()
            } else {
                Vec::new()
            },
            obstacles,
            start_heading: f.start_heading,
            params: f.params,
            expect: f.expect,
        })
    }
}

impl From<Scenario> for ScenarioFile {
    fn from(s: Scenario) -> Self {
        Self {
            obstacles: s
                .obstacles
                .iter()
                .enumerate()
                .map(|(i, o)| ObstacleFile {
                    velocity: s
                        .velocities
                        .get(i)
                        .filter(|v| **v != DVec2::ZERO)
                        .map(|v| v.to_array()),
                    trajectory: s
                        .trajectories
                        .get(i)
                        .cloned()
                        .flatten()
                        .map(|t| TrajectoryFile {
                            keyframes: t.keyframes.iter().map(|(t, p)| [*t, p.x, p.y]).collect(),
                            looped: t.looped,
                        }),
                    ..ObstacleFile::of(o)
                })
                .collect(),
            name: s.name,
            description: s.description,
            bounds: s.bounds,
            start: s.start,
            goal: s.goal,
            start_heading: s.start_heading,
            params: s.params,
            expect: s.expect,
        }
    }
}

/// The file format of [`Scenario`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    /// Short title.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub name: String,
    /// What the scene is and what it tests.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// `[xmin, ymin, xmax, ymax]` in metres.
    pub bounds: [f64; 4],
    /// Start `[x, y]`.
    #[serde(with = "crate::geometry::point")]
    pub start: DVec2,
    /// Goal `[x, y]`.
    #[serde(with = "crate::geometry::point")]
    pub goal: DVec2,
    /// Circle obstacles, each optionally with `velocity`.
    #[serde(default)]
    obstacles: Vec<ObstacleFile>,
    /// Ours: the start heading (radians).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    start_heading: Option<f64>,
    /// Overrides of the Table 1 defaults; written back as only the values that differ.
    #[serde(
        default,
        serialize_with = "serialize_overrides",
        skip_serializing_if = "is_default_params"
    )]
    pub params: Params,
    /// Expected outcomes, checked by the test suite.
    #[serde(default, skip_serializing_if = "Expect::is_empty")]
    pub expect: Expect,
}

fn is_default_params(p: &Params) -> bool {
    *p == Params::default()
}

fn serialize_overrides<S: Serializer>(params: &Params, s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap;
    let defaults = Params::default();
    let mut map = s.serialize_map(None)?;
    for name in PARAM_NAMES {
        let (v, d) = (
            params.get(name).unwrap_or(f64::NAN),
            defaults.get(name).unwrap_or(f64::NAN),
        );
        if v != d {
            if v.fract() == 0.0 && v.abs() < 1e15 && is_count(name) {
                map.serialize_entry(name, &(v as u64))?;
            } else {
                map.serialize_entry(name, &v)?;
            }
        }
    }
    map.end()
}

fn is_count(name: &str) -> bool {
    matches!(
        name,
        "max_iterations"
            | "trap_window"
            | "max_escape_steps"
            | "rrt_max_samples"
            | "lidar_beams"
            | "lidar_seed"
    )
}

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
    /// Parse JSON text and validate it. The error lists every problem found.
    pub fn from_json(text: &str) -> Result<Self, Error> {
        let s = Self::parse(text)?;
        s.validate()?;
        Ok(s)
    }

    /// Parse JSON text without validating the values (only the shape is checked).
    pub fn parse(text: &str) -> Result<Self, Error> {
        let trimmed = text.trim_start();
        if trimmed.is_empty() {
            return Err(Error::Json("the input is empty".into()));
        }
        if !trimmed.starts_with('{') {
            let head: String = trimmed.chars().take(20).collect();
            return Err(Error::Json(format!(
                "expected a JSON object {{...}} at the top level, got `{head}`"
            )));
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let s = serde_path_to_error::deserialize(&mut de).map_err(|e| Error::Json(located(&e)))?;
        de.end().map_err(|e| Error::Json(e.to_string()))?;
        Ok(s)
    }

    /// The scenario as pretty JSON in the file format.
    #[must_use]
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }

    /// The bounds as a rectangle.
    #[must_use]
    pub fn bounds_rect(&self) -> Bounds {
        Bounds::from_array(self.bounds)
    }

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
        let names = ["bounds[0]", "bounds[1]", "bounds[2]", "bounds[3]"];
        for (name, v) in names.iter().zip(self.bounds) {
            finite_check(&mut errors, (*name).into(), v);
        }
        for (what, p) in [("start", self.start), ("goal", self.goal)] {
            finite_check(&mut errors, format!("{what}[0]"), p.x);
            finite_check(&mut errors, format!("{what}[1]"), p.y);
        }
        let mut vertices = 0usize;
        for (i, o) in self.obstacles.iter().enumerate() {
            if let Some(shape) = &o.shape {
                finite_check(&mut errors, format!("obstacles[{i}] anchor x"), o.center.x);
                finite_check(&mut errors, format!("obstacles[{i}] anchor y"), o.center.y);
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
            finite_check(&mut errors, format!("obstacles[{i}].center[0]"), o.center.x);
            finite_check(&mut errors, format!("obstacles[{i}].center[1]"), o.center.y);
            finite_check(&mut errors, format!("obstacles[{i}].radius"), o.radius);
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
            trajectory_problems(&mut errors, i, t, self);
        }
        if let Some(h) = self.start_heading {
            if !h.is_finite() {
                errors.push(Error::NonFinite {
                    field: "start_heading".into(),
                    value: h,
                });
            }
        }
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
        let r = self.params.min_turn_radius;
        if 2.0 * r > (x1 - x0).min(y1 - y0) {
            errors.push(Error::Invalid(format!(
                "min_turn_radius {r} m: a turn of the vehicle needs a circle {} m across, more than the map's smaller side ({} m), so no path can start",
                2.0 * r,
                (x1 - x0).min(y1 - y0)
            )));
        }
        errors
    }

    /// Ours: whether any obstacle moves.
    #[must_use]
    pub fn moving(&self) -> bool {
        self.velocities.iter().any(|v| *v != DVec2::ZERO)
            || self.trajectories.iter().any(Option::is_some)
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

/// "disc", "box", "wall" or "polygon".
#[must_use]
pub fn kind_name(o: &Obstacle) -> &'static str {
    match o.shape.as_deref().map(|s| &s.spec) {
        None => "disc",
        Some(Spec::Box { .. }) => "box",
        Some(Spec::Wall { .. }) => "wall",
        Some(Spec::Polygon { .. }) => "polygon",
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

/// A deserialisation error with where it happened: `obstacles[2].center: expected ...`
/// (nothing before the message when the document itself is at fault). A JavaScript error's
/// `Error: ` prefix (serde-wasm-bindgen's) is dropped.
pub(crate) fn located<E: std::fmt::Display>(e: &serde_path_to_error::Error<E>) -> String {
    let inner = e.inner().to_string();
    let inner = inner.strip_prefix("Error: ").unwrap_or(&inner).to_string();
    let path = e.path().to_string();
    if path.is_empty() || path == "." {
        inner
    } else {
        format!("{path}: {inner}")
    }
}
