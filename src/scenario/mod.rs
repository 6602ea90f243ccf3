//! Scenario files: the JSON format of `scenarios/*.json`, parsing and validation.
//!
//! - [`Scenario`]: bounds, start, goal, obstacles, optional parameter overrides and
//!   expectations; its file form and JSON here.
//! - [`Trajectory`] (`trajectory.rs`): an obstacle's keyframed motion.
//! - `obstacle_file.rs`: an obstacle's file form (disc, box, wall, polygon) and
//!   [`parse_obstacle`].
//! - `checks.rs`: [`Scenario::validate`], every problem reported with its field.
//! - [`Expect`]: the optional `expect` block the test suite checks against the planner.

mod checks;
mod obstacle_file;
mod trajectory;

use glam::DVec2;
use serde::{Deserialize, Serialize, Serializer};

use crate::error::Error;
use crate::geometry::{Bounds, Obstacle};
use crate::params::{Params, PARAM_NAMES};
use crate::shape::Spec;
pub(crate) use obstacle_file::located;
pub use obstacle_file::{obstacle_from, parse_obstacle};
use obstacle_file::{ObstacleFile, TrajectoryFile};
pub use trajectory::Trajectory;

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

    /// A scene of still obstacles from `start` to `goal` inside `bounds`: no name or
    /// description, the default parameters, nothing moving, no start heading, no
    /// expectations (set the rest with `Scenario { name, .., ..Scenario::still(..) }`).
    #[must_use]
    pub fn still(bounds: [f64; 4], start: DVec2, goal: DVec2, obstacles: Vec<Obstacle>) -> Self {
        Self {
            name: String::new(),
            description: String::new(),
            bounds,
            start,
            goal,
            obstacles,
            velocities: Vec::new(),
            trajectories: Vec::new(),
            start_heading: None,
            params: Params::default(),
            expect: Expect::default(),
        }
    }

    /// Ours: whether any obstacle moves.
    #[must_use]
    pub fn moving(&self) -> bool {
        self.velocities.iter().any(|v| *v != DVec2::ZERO)
            || self.trajectories.iter().any(Option::is_some)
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
