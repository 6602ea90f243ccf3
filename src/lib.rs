//! Improved Artificial Potential Field (APF) local path planner, after "An Improved Artificial
//! Potential Field Method for Local Obstacle-Avoidance Path Planning of Intelligent Vehicles".
//!
//! - [`geometry`]: circle obstacles, surface distance, segment tests.
//! - [`field`]: attractive, traditional and improved repulsive potentials and forces
//!   (Eqs. 1-8), force breakdowns and grid sampling.
//! - [`planners`]: every planner and the one registry; [`planner`] (= `planners::apf`) is
//!   Algorithm 1 with the three toggles ([`Toggles`]): improved field, virtual sub-goal
//!   (Eqs. 9-10), adaptive step (Eq. 11); [`rrt`](mod@rrt) the seeded RRT baseline.
//! - [`sim`]: the simulation loop under every local planner (sense, decide, move, judge) and
//!   the result types.
//! - [`world`]: the world model: discs now and at time t, the footprint, what a sensor returns.
//! - [`random_field`]: seeded random obstacle fields.
//! - [`metrics`]: path length, smoothness, minimum safety distance.
//! - [`heatmap`]: log-scaled colours and contours for drawing the field.
//! - [`raster`]: the field on a pixel grid, per-obstacle influence discs, reusable buffers.
//! - [`scenario`]: the JSON scenario format and its validation.
//! - [`import`]: ours, Gazebo/SDF world files (the BARN benchmark) as scenarios.
//! - [`params`]: Table 1 parameters and limits.
//! - [`spatial`]: the uniform-grid obstacle index.
//! - [`sweep`]: seed sweeps a scene at a time (`apf robustness` and the page's panel).
//! - [`vehicle`]: ours, the vehicle (footprint, turning limit, sensing, LiDAR, moving
//!   obstacles): one path to what [`world`] and [`sim::vehicle`] hold.
//! - [`error`]: the one error type.
//!
//! The core is pure Rust over `f64`; the WebAssembly boundary lives in `wasm` (wasm32 only),
//! the command line in `cli` and the paper's experiments in `experiments` (native only).
#![warn(missing_docs)]

pub mod display;
pub mod error;
pub mod field;
pub mod geometry;
pub mod heatmap;
pub mod import;
pub mod maps;
pub mod metrics;
pub mod orca;
pub mod params;
pub mod perception;
pub mod planners;
pub mod random_field;
pub mod raster;
pub mod scenario;
pub mod shape;
pub mod sim;
pub mod spatial;
pub mod sweep;
pub mod vehicle;
pub mod world;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
#[cfg(not(target_arch = "wasm32"))]
pub mod experiments;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::Error;
pub use field::FieldKind;
pub use geometry::Obstacle;
pub use params::{Improvements, Params, Toggles};
// The planners' old paths stay valid: `apf::planner` is the paper's APF, `apf::rrt` the RRT.
pub use planners::apf as planner;
pub use planners::{plan, rrt};
pub use scenario::Scenario;
pub use sim::{Outcome, PlanResult};
