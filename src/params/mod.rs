//! Planner parameters (paper Table 1) and the toggles (the paper's three improvements and ours).
//!
//! - [`Params`]: every tunable number, with Table 1 defaults and the JSON names of the scenario
//!   format; [`Params::set`] changes one by name, [`Params::validate`] checks ranges
//!   (`checks.rs`).
//! - [`Toggles`]: the paper's three switches (`field`, `subgoal`, `adaptive`) and
//!   ours, with their registry [`TOGGLE_INFO`] (`toggles.rs`); [`Improvements`] is its former
//!   name, kept as an alias.
//! - [`limits`]: the documented hard limits enforced on every input.

use serde::{Deserialize, Serialize};

use crate::error::Error;

mod checks;
mod table;
mod toggles;
pub(crate) use self::table::bad;
use self::table::declare_params;
pub use self::table::{Kind, ParamInfo};
pub use self::toggles::{
    Improvements, ToggleInfo, Toggles, OUR_TOGGLES, PAPER_TOGGLES, TOGGLE_INFO,
};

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

declare_params! {
    /// Attractive gain, Eq. (1)-(2).
    k_att: f64 = 5.0, Kind::Real,
        "Field (Table 1)", "Attraction gain k_att", "—", [0.1, 20.0, 0.1];
    /// Repulsive gain, Eq. (3)-(8).
    k_rep: f64 = 80.0, Kind::Real,
        "Field (Table 1)", "Repulsion gain k_rep", "—", [1.0, 500.0, 1.0];
    /// Obstacle influence radius rho0 (m), measured from the obstacle surface.
    rho0: f64 = 3.0, Kind::Real,
        "Field (Table 1)", "Influence radius rho0", "m", [0.5, 8.0, 0.1];
    /// Distance-factor exponent n of the improved field, Eq. (5)-(8).
    n: f64 = 2.0, Kind::Real,
        "Field (Table 1)", "Distance-factor exponent n", "—", [1.0, 5.0, 0.5];
    /// Smallest adaptive step delta_min (m), Eq. (11).
    step_min: f64 = 0.1, Kind::Real,
        "Steps (Table 1)", "Smallest step δmin (Eq. 11)", "m", [0.01, 1.0, 0.01];
    /// Largest adaptive step delta_max (m), Eq. (11).
    step_max: f64 = 0.5, Kind::Real,
        "Steps (Table 1)", "Largest step δmax (Eq. 11)", "m", [0.05, 2.0, 0.01];
    /// Step used when the adaptive step is off (m).
    step_fixed: f64 = 0.1, Kind::Real,
        "Steps (Table 1)", "Fixed step (when Eq. 11 is off)", "m", [0.01, 1.0, 0.01];
    /// Iteration budget N_max of Algorithm 1.
    max_iterations: usize = 3000, Kind::Count { max: limits::MAX_ITERATIONS },
        "Run (Table 1)", "Maximum iterations N_max", "it", [100.0, 10000.0, 100.0];
    /// Goal-reaching threshold d_goal (m).
    goal_tolerance: f64 = 0.5, Kind::Real,
        "Run (Table 1)", "Goal-reaching threshold d_goal", "m", [0.05, 2.0, 0.05];
    /// Trap-detection window K (steps), Eq. (9).
    trap_window: usize = 10, Kind::Count { max: limits::MAX_WINDOW },
        "Traps (Table 1)", "Trap-detection window K", "steps", [2.0, 50.0, 1.0];
    /// Trap-detection threshold epsilon_trap (m), Eq. (9).
    trap_threshold: f64 = 0.5, Kind::Real,
        "Traps (Table 1)", "Trap-detection threshold ε_trap", "m", [0.05, 3.0, 0.05];
    /// Sub-goal distance d_sub (m), Eq. (10); Table 1 gives 1.5 rho0 = 4.5.
    subgoal_distance: f64 = 4.5, Kind::Real,
        "Traps (Table 1)", "Escape-target distance d_sub", "m", [0.5, 15.0, 0.1];
    /// Escape-step budget N_esc before the original goal is restored.
    max_escape_steps: usize = 200, Kind::Count { max: limits::MAX_WINDOW },
        "Traps (Table 1)", "Maximum escape steps N_esc", "steps", [10.0, 1000.0, 10.0];
    /// RRT extend step (m).
    rrt_step: f64 = 0.5, Kind::Real,
        "RRT baseline", "RRT extend step", "m", [0.1, 3.0, 0.1];
    /// RRT probability of sampling the goal instead of a uniform point.
    rrt_goal_bias: f64 = 0.1, Kind::Real,
        "RRT baseline", "RRT goal bias", "p", [0.0, 1.0, 0.01];
    /// RRT sample budget.
    rrt_max_samples: usize = 20_000, Kind::Count { max: limits::MAX_RRT_SAMPLES },
        "RRT baseline", "RRT sample budget", "n", [100.0, 50000.0, 100.0];
    /// Ours: the clearance (m) the `inflate` toggle keeps from every disc (discs are
    /// inflated by it, paper section 5.1).
    safety_margin: f64 = 0.25, Kind::Real,
        "Beyond the paper (ours)", "Safety margin (inflate)", "m", [0.0, 2.0, 0.05];
    /// Ours: how far (m, from the vehicle to a disc's surface) the `sensing` toggle sees.
    sensing_radius: f64 = 8.0, Kind::Real,
        "Beyond the paper (ours)", "Sensing radius (sensing)", "m", [0.5, 30.0, 0.5];
    /// Ours: the distance d (m) of the `bounded` goal-distance factor
    /// `rho_g^n / (d^n + rho_g^n)`: about half strength at d from the goal.
    factor_distance: f64 = 3.0, Kind::Real,
        "Beyond the paper (ours)", "Bounded-factor distance d (bounded)", "m", [0.2, 20.0, 0.1];
    /// Ours (the vehicle, section 5.1): radius (m) of the vehicle's disc; every planner works
    /// on the obstacles inflated by it. 0 = a point.
    robot_radius: f64 = 0.0, Kind::Real,
        "The vehicle (ours)", "Vehicle radius (footprint)", "m", [0.0, 2.0, 0.05];
    /// Ours: smallest turning radius (m); the heading may turn by at most
    /// `step / min_turn_radius` per step. 0 = turns on the spot.
    min_turn_radius: f64 = 0.0, Kind::Real,
        "The vehicle (ours)", "Smallest turning radius (0: turns on the spot)", "m", [0.0, 5.0, 0.1];
    /// Ours: how far (m, to an obstacle's surface) the local planners see; JSON `null` or
    /// absent = everything (stored as infinity).
    #[serde(serialize_with = "serialize_range", deserialize_with = "deserialize_range")]
    sensor_range: f64 = f64::INFINITY, Kind::Real,
        "The vehicle (ours)", "Sensor range (top of the slider or empty: unlimited)", "m", [0.5, 30.5, 0.5] unlimited;
    /// Ours: LiDAR beams over 360 degrees within `sensor_range`; the planner then sees the hit
    /// points as point obstacles. 0 = no LiDAR (the sensed discs themselves).
    lidar_beams: usize = 0, Kind::Whole { min: 0, max: limits::MAX_BEAMS },
        "The vehicle (ours)", "LiDAR beams (0: off; needs a sensor range)", "n", [0.0, 720.0, 1.0];
    /// Ours: standard deviation (m) of the Gaussian noise on each LiDAR range.
    lidar_noise: f64 = 0.0, Kind::Real,
        "The vehicle (ours)", "LiDAR range noise (std. dev.)", "m", [0.0, 0.5, 0.01];
    /// Ours: seed of the LiDAR noise (a run replays exactly).
    lidar_seed: u64 = 0, Kind::Whole { min: 0, max: u32::MAX as usize },
        "The vehicle (ours)", "LiDAR noise seed", "#", [0.0, 100.0, 1.0];
    /// Ours: the LiDAR's field of view (degrees, centred on the vehicle's heading); 360 = all
    /// round (beam 0 along +x, as always). Below 360 the beams spread evenly from
    /// `-fov/2` to `+fov/2` about the heading (the direction of the last step). Like
    /// `lidar_min_range` and `lidar_offset` it shapes the beams of either LiDAR (the
    /// physical laser of `lidar_grid` > 0, or the fitted-disc LiDAR's on grown discs).
    lidar_fov: f64 = 360.0, Kind::Real,
        "The vehicle (ours)", "LiDAR field of view, about the heading (360: all round)", "°", [10.0, 360.0, 5.0];
    /// Ours: the shortest range (m) the LiDAR reports; a return closer than this is dropped.
    lidar_min_range: f64 = 0.0, Kind::Real,
        "The vehicle (ours)", "LiDAR shortest range (closer returns are dropped)", "m", [0.0, 2.0, 0.05];
    /// Ours: where the LiDAR sits (m along the heading from the vehicle's centre; negative =
    /// behind).
    lidar_offset: f64 = 0.0, Kind::Real,
        "The vehicle (ours)", "LiDAR mount, ahead of the centre (negative: behind)", "m", [-1.0, 1.0, 0.005];
    /// Ours: cell size (m) of the occupancy grid that `robust` and `guided` build from the
    /// scans (log-odds per beam, [`crate::perception::occupancy`]); the LiDAR then sees the
    /// obstacles' true surfaces and the planners grow what the grid holds by the footprint.
    /// 0 = no grid (perceived discs are fitted to the hits, and the LiDAR sees the
    /// footprint-grown discs).
    lidar_grid: f64 = 0.0, Kind::Real,
        "The vehicle (ours)", "Occupancy grid cell (0: fit discs to the hits; > 0: the laser sees true surfaces and robust/guided map them)", "m", [0.0, 0.5, 0.005];
    /// Ours: the vehicle's largest turn rate (rad/s); a step that turns by `a` takes at least
    /// `a / max_turn_rate` seconds (a differential drive turns on the spot, then drives).
    /// 0 = turning takes no time.
    max_turn_rate: f64 = 0.0, Kind::Real,
        "The vehicle (ours)", "Largest turn rate (0: turning takes no time)", "rad/s", [0.0, 10.0, 0.1];
    /// Ours: the vehicle's speed (m/s): a step of length d takes d / robot_speed seconds, while
    /// moving obstacles travel `velocity * d / robot_speed`.
    robot_speed: f64 = 1.0, Kind::Real,
        "The vehicle (ours)", "Vehicle speed (sets how far obstacles move per step)", "m/s", [0.1, 5.0, 0.1];
    /// Ours: among moving discs, what `robust` and `guided` pay for a motion that keeps close
    /// to them over the next seconds even when no contact is foreseen (in units of a turn
    /// back, which costs 2; [`crate::planners::robust::dynamic::crowding`]). 0 = off.
    crowd_weight: f64 = 0.0, Kind::Real,
        "Beyond the paper (ours)", "Crowding weight among moving discs (0: off)", "—", [0.0, 10.0, 0.5];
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

impl Params {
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
