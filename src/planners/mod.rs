//! Every planner, in one folder, and the one list of them that the CLI, the wasm API, the
//! experiments and the page read.
//!
//! - [`PLANNERS`] / [`Planner`]: the registry (name, label, description, whether the toggles
//!   apply, the preset toggles, whether it is ours).
//! - [`IndexedScene`]: a validated scene, indexed once, that runs any planner and caches the
//!   shortest path (the yardstick) and the guidance path; [`Scene`]: a scene under edit with
//!   its context kept in step (the page's edits).
//! - [`run`]: validate a scenario and run one planner; [`plan`] (the paper's APF with any
//!   toggles) and [`rrt()`] are the same for one planner each (`apf::plan`, `apf::rrt`).
//! - [`apf`]: the paper's Algorithm 1 with its three toggles (traditional, improved and every
//!   combination); bit-for-bit the paper-faithful reference.
//! - [`rrt`](mod@rrt): the seeded RRT baseline.
//! - [`shortest`]: ours, the exact shortest path among discs (the yardstick).
//! - [`robust`]: ours, the extended loop behind `robust`, `guided` and the toggles, with
//!   its memory ([`memory`]) and its time-aware loop among moving discs ([`dynamic`]).
//! - [`spacetime`]: ours, the earliest arrival among moving discs (the moving yardstick).
//!
//! Adding a planner: one module here and one entry in [`PLANNERS`] and [`IndexedScene::run`].

pub mod apf;
pub mod robust;
pub mod rrt;
pub mod shortest;
pub mod spacetime;

// The parts of `robust` (its memory of what it saw, its time-aware loop) under their old paths.
pub use robust::{dynamic, memory};

// Sensing lives in its own layer ([`crate::perception`]); these names keep the old paths.
pub use crate::perception::discs as perception;
pub use crate::perception::{occupancy, tracking};

mod context;
mod guidance;
mod registry;
mod scene;

pub use self::context::{
    Context, IndexedScene, Run, ShortestBasis, SHORTEST_MAX_OBSTACLES, YARDSTICK_MAX_OBSTACLES,
};
pub use self::guidance::guidance_path;
pub use self::registry::{Planner, PlannerInfo, PLANNERS};
pub use self::scene::Scene;
use crate::error::Error;
use crate::params::Toggles;
use crate::scenario::Scenario;
use crate::sim::vehicle::active_with;
use crate::sim::PlanResult;
use crate::spatial::ObstacleSet;
pub use crate::world::planning_obstacles;

/// Validate `scenario` and run `planner` on it (see [`IndexedScene::run`]).
///
/// ```
/// use apf::planners::{run, Planner};
/// use apf::Scenario;
/// let s = Scenario::from_json(r#"{"bounds": [0,0,10,10], "start": [1,5], "goal": [9,5],
///     "obstacles": [{"center": [5,5], "radius": 1}]}"#).unwrap();
/// let r = run(&s, Planner::Robust, None, 0).unwrap().result;
/// assert!(r.metrics.strict_success);
/// assert!(r.metrics.length_ratio.unwrap() < 1.1);
/// ```
pub fn run(
    scenario: &Scenario,
    planner: Planner,
    toggles: Option<Toggles>,
    seed: u64,
) -> Result<Run, Error> {
    IndexedScene::new(scenario)?.run(planner, toggles, seed)
}

/// Validate `scenario` and run the paper's APF (Algorithm 1) with `improvements` and the
/// scenario's parameters; the toggles of ours, when on, run the extended loop.
///
/// Errors only for an invalid scenario; every planning failure is an
/// [`Outcome`](crate::sim::Outcome).
///
/// ```
/// use apf::{plan, Toggles, Scenario};
/// let s = Scenario::from_json(r#"{"bounds": [0,0,10,10], "start": [1,1], "goal": [9,9],
///     "obstacles": [{"center": [5,5.5], "radius": 0.5}]}"#).unwrap();
/// let r = plan(&s, Toggles::IMPROVED).unwrap();
/// assert_eq!(r.outcome, apf::Outcome::Reached);
/// ```
pub fn plan(scenario: &Scenario, improvements: Toggles) -> Result<PlanResult, Error> {
    // Ours: a footprint, a sensor, a turning limit or moving obstacles go through the vehicle.
    if scenario.params.robot_radius > 0.0
        || active_with(&scenario.params, crate::world::Motion::of(scenario))
    {
        return IndexedScene::new(scenario)?.run_toggles(improvements);
    }
    scenario.validate()?;
    let obstacles = ObstacleSet::new(&scenario.obstacles, scenario.params.rho0);
    Ok(apf::plan_in(
        scenario.start,
        scenario.goal,
        &scenario.bounds_rect(),
        &obstacles,
        &scenario.params,
        improvements,
    ))
}

/// Validate `scenario` and run RRT with its parameters and `seed`.
pub fn rrt(scenario: &Scenario, seed: u64) -> Result<rrt::RrtRun, Error> {
    scenario.validate()?;
    // Ours: with a footprint or moving obstacles, through the registry (inflated discs; the
    // static plan driven through the moving scene).
    if scenario.params.robot_radius > 0.0 || scenario.moving() {
        let run = run(scenario, Planner::Rrt, None, seed)?;
        return Ok(rrt::RrtRun {
            result: run.result,
            tree: run.tree,
        });
    }
    let obstacles = ObstacleSet::new(&scenario.obstacles, scenario.params.rho0);
    Ok(rrt::rrt_in(
        scenario.start,
        scenario.goal,
        &scenario.bounds_rect(),
        &obstacles,
        &scenario.params,
        seed,
    ))
}
