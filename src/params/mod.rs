//! Planner parameters (paper Table 1) and the three improvement toggles.
//!
//! - [`Params`]: every tunable number, with Table 1 defaults and the JSON names of the scenario
//!   format; [`Params::set`] changes one by name, [`Params::validate`] checks ranges
//!   (`checks.rs`).
//! - [`Improvements`]: the paper's three switches (`field`, `subgoal`, `adaptive`) and the
//!   ingredients of ours, with their registry [`TOGGLE_INFO`] (`toggles.rs`).
//! - [`limits`]: the documented hard limits enforced on every input.

use serde::{Deserialize, Serialize};

use crate::error::Error;

mod checks;
mod toggles;
pub use self::toggles::{Improvements, ToggleInfo, OUR_TOGGLES, PAPER_TOGGLES, TOGGLE_INFO};

/// Hard limits: anything beyond them is rejected with [`Error::Limit`] or [`Error::Param`].
pub mod limits {
    /// Largest absolute value of a coordinate, radius or length in a scene.
    pub const MAX_COORD: f64 = 1e7;
    /// Most obstacles a scene may hold.
    pub const MAX_OBSTACLES: usize = 200_000;
    /// Most vertices of all shaped obstacles together (a 512 x 512 map's walls fit).
    pub const MAX_VERTICES: usize = 2_000_000;
    /// Largest `max_iterations`.
    pub const MAX_ITERATIONS: usize = 1_000_000;
    /// Largest `rrt_max_samples`.
    pub const MAX_RRT_SAMPLES: usize = 200_000;
    /// Largest field-sampling grid side (cells per axis).
    pub const MAX_GRID: usize = 2048;
    /// Largest gain (`k_att`, `k_rep`).
    pub const MAX_GAIN: f64 = 1e6;
    /// Largest distance-factor exponent `n`.
    pub const MAX_N: f64 = 10.0;
    /// Largest trap window `K` and escape-step budget.
    pub const MAX_WINDOW: usize = 100_000;
    /// Largest obstacle speed and `robot_speed` (m/s).
    pub const MAX_SPEED: f64 = 1e4;
    /// Most LiDAR beams.
    pub const MAX_BEAMS: usize = 4096;
    /// Smallest cell (m) of the LiDAR's occupancy grid (`lidar_grid`).
    pub const MIN_GRID_CELL: f64 = 0.005;
}

/// All planner parameters. Field names are the scenario format's JSON names.
///
/// Defaults are paper Table 1; RRT's own three have no Table 1 value and are ours.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// Attractive gain, Eq. (1)-(2).
    pub k_att: f64,
    /// Repulsive gain, Eq. (3)-(8).
    pub k_rep: f64,
    /// Obstacle influence radius rho0 (m), measured from the obstacle surface.
    pub rho0: f64,
    /// Distance-factor exponent n of the improved field, Eq. (5)-(8).
    pub n: f64,
    /// Smallest adaptive step delta_min (m), Eq. (11).
    pub step_min: f64,
    /// Largest adaptive step delta_max (m), Eq. (11).
    pub step_max: f64,
    /// Step used when the adaptive step is off (m).
    pub step_fixed: f64,
    /// Iteration budget N_max of Algorithm 1.
    pub max_iterations: usize,
    /// Goal-reaching threshold d_goal (m).
    pub goal_tolerance: f64,
    /// Trap-detection window K (steps), Eq. (9).
    pub trap_window: usize,
    /// Trap-detection threshold epsilon_trap (m), Eq. (9).
    pub trap_threshold: f64,
    /// Sub-goal distance d_sub (m), Eq. (10); Table 1 gives 1.5 rho0 = 4.5.
    pub subgoal_distance: f64,
    /// Escape-step budget N_esc before the original goal is restored.
    pub max_escape_steps: usize,
    /// RRT extend step (m).
    pub rrt_step: f64,
    /// RRT probability of sampling the goal instead of a uniform point.
    pub rrt_goal_bias: f64,
    /// RRT sample budget.
    pub rrt_max_samples: usize,
    /// Ours: the clearance (m) the `inflate` ingredient keeps from every disc (discs are
    /// inflated by it, paper section 5.1).
    pub safety_margin: f64,
    /// Ours: how far (m, from the vehicle to a disc's surface) the `sensing` ingredient sees.
    pub sensing_radius: f64,
    /// Ours: the distance d (m) of the `bounded` goal-distance factor
    /// `rho_g^n / (d^n + rho_g^n)`: about half strength at d from the goal.
    pub factor_distance: f64,
    /// Ours (the vehicle, section 5.1): radius (m) of the vehicle's disc; every planner works
    /// on the obstacles inflated by it. 0 = a point.
    pub robot_radius: f64,
    /// Ours: smallest turning radius (m); the heading may turn by at most
    /// `step / min_turn_radius` per step. 0 = turns on the spot.
    pub min_turn_radius: f64,
    /// Ours: how far (m, to an obstacle's surface) the local planners see; JSON `null` or
    /// absent = everything (stored as infinity).
    #[serde(
        serialize_with = "serialize_range",
        deserialize_with = "deserialize_range"
    )]
    pub sensor_range: f64,
    /// Ours: LiDAR beams over 360 degrees within `sensor_range`; the planner then sees the hit
    /// points as point obstacles. 0 = no LiDAR (the sensed discs themselves).
    pub lidar_beams: usize,
    /// Ours: standard deviation (m) of the Gaussian noise on each LiDAR range.
    pub lidar_noise: f64,
    /// Ours: seed of the LiDAR noise (a run replays exactly).
    pub lidar_seed: u64,
    /// Ours: the LiDAR's field of view (degrees, centred on the vehicle's heading); 360 = all
    /// round (beam 0 along +x, as always). Below 360 the beams spread evenly from
    /// `-fov/2` to `+fov/2` about the heading (the direction of the last step). Like
    /// `lidar_min_range` and `lidar_offset` it shapes the beams of either LiDAR (the
    /// physical laser of `lidar_grid` > 0, or the fitted-disc LiDAR's on grown discs).
    pub lidar_fov: f64,
    /// Ours: the shortest range (m) the LiDAR reports; a return closer than this is dropped.
    pub lidar_min_range: f64,
    /// Ours: where the LiDAR sits (m along the heading from the vehicle's centre; negative =
    /// behind).
    pub lidar_offset: f64,
    /// Ours: cell size (m) of the occupancy grid that `robust` and `guided` build from the
    /// scans (log-odds per beam, [`crate::perception::occupancy`]); the LiDAR then sees the
    /// obstacles' true surfaces and the planners grow what the grid holds by the footprint.
    /// 0 = no grid (perceived discs are fitted to the hits, and the LiDAR sees the
    /// footprint-grown discs).
    pub lidar_grid: f64,
    /// Ours: the vehicle's largest turn rate (rad/s); a step that turns by `a` takes at least
    /// `a / max_turn_rate` seconds (a differential drive turns on the spot, then drives).
    /// 0 = turning takes no time.
    pub max_turn_rate: f64,
    /// Ours: the vehicle's speed (m/s): a step of length d takes d / robot_speed seconds, while
    /// moving obstacles travel `velocity * d / robot_speed`.
    pub robot_speed: f64,
}

fn serialize_range<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_some(v)
    } else {
        s.serialize_none()
    }
}

fn deserialize_range<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
}

impl Default for Params {
    fn default() -> Self {
        Self {
            k_att: 5.0,
            k_rep: 80.0,
            rho0: 3.0,
            n: 2.0,
            step_min: 0.1,
            step_max: 0.5,
            step_fixed: 0.1,
            max_iterations: 3000,
            goal_tolerance: 0.5,
            trap_window: 10,
            trap_threshold: 0.5,
            subgoal_distance: 4.5,
            max_escape_steps: 200,
            rrt_step: 0.5,
            rrt_goal_bias: 0.1,
            rrt_max_samples: 20_000,
            safety_margin: 0.25,
            sensing_radius: 8.0,
            factor_distance: 3.0,
            robot_radius: 0.0,
            min_turn_radius: 0.0,
            sensor_range: f64::INFINITY,
            lidar_beams: 0,
            lidar_noise: 0.0,
            lidar_seed: 0,
            lidar_fov: 360.0,
            lidar_min_range: 0.0,
            lidar_offset: 0.0,
            lidar_grid: 0.0,
            max_turn_rate: 0.0,
            robot_speed: 1.0,
        }
    }
}

/// Every parameter name, in documentation order.
pub const PARAM_NAMES: [&str; 31] = [
    "k_att",
    "k_rep",
    "rho0",
    "n",
    "step_min",
    "step_max",
    "step_fixed",
    "max_iterations",
    "goal_tolerance",
    "trap_window",
    "trap_threshold",
    "subgoal_distance",
    "max_escape_steps",
    "rrt_step",
    "rrt_goal_bias",
    "rrt_max_samples",
    "safety_margin",
    "sensing_radius",
    "factor_distance",
    "robot_radius",
    "min_turn_radius",
    "sensor_range",
    "lidar_beams",
    "lidar_noise",
    "lidar_seed",
    "lidar_fov",
    "lidar_min_range",
    "lidar_offset",
    "lidar_grid",
    "max_turn_rate",
    "robot_speed",
];

pub(crate) fn bad(name: &str, value: f64, reason: impl Into<String>) -> Error {
    Error::Param {
        name: name.to_string(),
        value,
        reason: reason.into(),
    }
}

fn to_whole(name: &str, value: f64, min: usize, max: usize) -> Result<usize, Error> {
    if !value.is_finite() || value.fract() != 0.0 {
        return Err(bad(name, value, "must be a whole number"));
    }
    if value < min as f64 || value > max as f64 {
        return Err(bad(name, value, format!("must be between {min} and {max}")));
    }
    Ok(value as usize)
}

fn to_count(name: &str, value: f64, max: usize) -> Result<usize, Error> {
    if !value.is_finite() {
        return Err(bad(name, value, "must be a finite whole number"));
    }
    if value.fract() != 0.0 {
        return Err(bad(name, value, "must be a whole number"));
    }
    if value < 1.0 || value > max as f64 {
        return Err(bad(name, value, format!("must be between 1 and {max}")));
    }
    Ok(value as usize)
}

impl Params {
    /// The value of parameter `name`, or [`Error::UnknownParam`] (listing [`PARAM_NAMES`]).
    pub fn get(&self, name: &str) -> Result<f64, Error> {
        Ok(match name {
            "k_att" => self.k_att,
            "k_rep" => self.k_rep,
            "rho0" => self.rho0,
            "n" => self.n,
            "step_min" => self.step_min,
            "step_max" => self.step_max,
            "step_fixed" => self.step_fixed,
            "max_iterations" => self.max_iterations as f64,
            "goal_tolerance" => self.goal_tolerance,
            "trap_window" => self.trap_window as f64,
            "trap_threshold" => self.trap_threshold,
            "subgoal_distance" => self.subgoal_distance,
            "max_escape_steps" => self.max_escape_steps as f64,
            "rrt_step" => self.rrt_step,
            "rrt_goal_bias" => self.rrt_goal_bias,
            "rrt_max_samples" => self.rrt_max_samples as f64,
            "safety_margin" => self.safety_margin,
            "sensing_radius" => self.sensing_radius,
            "factor_distance" => self.factor_distance,
            "robot_radius" => self.robot_radius,
            "min_turn_radius" => self.min_turn_radius,
            "sensor_range" => self.sensor_range,
            "lidar_beams" => self.lidar_beams as f64,
            "lidar_noise" => self.lidar_noise,
            "lidar_seed" => self.lidar_seed as f64,
            "lidar_fov" => self.lidar_fov,
            "lidar_min_range" => self.lidar_min_range,
            "lidar_offset" => self.lidar_offset,
            "lidar_grid" => self.lidar_grid,
            "max_turn_rate" => self.max_turn_rate,
            "robot_speed" => self.robot_speed,
            other => return Err(Error::unknown_param(other)),
        })
    }

    /// Set parameter `name` to `value`, then validate the whole set.
    ///
    /// On error `self` is left unchanged, so a rejected edit never loses the last good values.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), Error> {
        self.set_many(&[(name, value)])
    }

    /// Set several parameters at once, then validate the whole set once (so the order does
    /// not matter: `lidar_beams` before `sensor_range` is as good as after). On error `self`
    /// is left unchanged.
    pub fn set_many(&mut self, values: &[(&str, f64)]) -> Result<(), Error> {
        let mut next = *self;
        for &(name, value) in values {
            next.assign(name, value)?;
        }
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Set one parameter without validating the set (the whole-number checks apply).
    fn assign(&mut self, name: &str, value: f64) -> Result<(), Error> {
        let next = self;
        match name {
            "k_att" => next.k_att = value,
            "k_rep" => next.k_rep = value,
            "rho0" => next.rho0 = value,
            "n" => next.n = value,
            "step_min" => next.step_min = value,
            "step_max" => next.step_max = value,
            "step_fixed" => next.step_fixed = value,
            "max_iterations" => {
                next.max_iterations = to_count(name, value, limits::MAX_ITERATIONS)?
            }
            "goal_tolerance" => next.goal_tolerance = value,
            "trap_window" => next.trap_window = to_count(name, value, limits::MAX_WINDOW)?,
            "trap_threshold" => next.trap_threshold = value,
            "subgoal_distance" => next.subgoal_distance = value,
            "max_escape_steps" => {
                next.max_escape_steps = to_count(name, value, limits::MAX_WINDOW)?
            }
            "rrt_step" => next.rrt_step = value,
            "rrt_goal_bias" => next.rrt_goal_bias = value,
            "rrt_max_samples" => {
                next.rrt_max_samples = to_count(name, value, limits::MAX_RRT_SAMPLES)?
            }
            "safety_margin" => next.safety_margin = value,
            "sensing_radius" => next.sensing_radius = value,
            "factor_distance" => next.factor_distance = value,
            "robot_radius" => next.robot_radius = value,
            "min_turn_radius" => next.min_turn_radius = value,
            "sensor_range" => next.sensor_range = value,
            "lidar_beams" => next.lidar_beams = to_whole(name, value, 0, limits::MAX_BEAMS)?,
            "lidar_noise" => next.lidar_noise = value,
            "lidar_seed" => {
                next.lidar_seed = to_whole(name, value, 0, u32::MAX as usize)? as u64;
            }
            "lidar_fov" => next.lidar_fov = value,
            "lidar_min_range" => next.lidar_min_range = value,
            "lidar_offset" => next.lidar_offset = value,
            "lidar_grid" => next.lidar_grid = value,
            "max_turn_rate" => next.max_turn_rate = value,
            "robot_speed" => next.robot_speed = value,
            other => return Err(Error::unknown_param(other)),
        }
        Ok(())
    }

    /// Whether the LiDAR's beams are shaped (a view under 360 degrees, a mount off the
    /// centre or a shortest range), so the laser's scan replaces the all-round one.
    #[must_use]
    pub fn lidar_shaped(&self) -> bool {
        self.lidar_fov < 360.0 || self.lidar_offset != 0.0 || self.lidar_min_range > 0.0
    }

    /// `Ok` when every parameter is in range, else the problem(s).
    pub fn validate(&self) -> Result<(), Error> {
        Error::from_list(self.problems())
    }
}

impl Error {
    /// [`Error::UnknownParam`] for `name`, with the names of [`PARAM_NAMES`].
    #[must_use]
    pub fn unknown_param(name: &str) -> Self {
        Error::UnknownParam {
            name: name.to_string(),
            known: PARAM_NAMES.join(", "),
        }
    }
}
