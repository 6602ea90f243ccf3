//! Every planner, in one folder, and the one list of them that the CLI, the wasm API, the
//! experiments and the page read.
//!
//! - [`PLANNERS`] / [`Planner`]: the registry (name, label, description, whether the toggles
//!   apply, the preset toggles, whether it is ours).
//! - [`Context`]: a validated scene, indexed once, that runs any planner and caches the
//!   shortest path (the yardstick) and the guidance path.
//! - [`run`]: validate a scenario and run one planner; [`plan`] (the paper's APF with any
//!   toggles) and [`rrt()`] are the same for one planner each (`apf::plan`, `apf::rrt`).
//! - [`apf`]: the paper's Algorithm 1 with its three toggles (traditional, improved and every
//!   combination); bit-for-bit the paper-faithful reference.
//! - [`rrt`](mod@rrt): the seeded RRT baseline.
//! - [`shortest`]: ours, the exact shortest path among discs (the yardstick).
//! - [`robust`]: ours, the extended loop behind `robust`, `guided` and the ingredients, with
//!   its memory ([`memory`]) and its time-aware loop among moving discs ([`dynamic`]).
//! - [`spacetime`]: ours, the earliest arrival among moving discs (the moving yardstick).
//!
//! Adding a planner: one module here and one entry in [`PLANNERS`] and [`Context::run`].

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

use std::cell::OnceCell;

use glam::DVec2;
use serde::Serialize;

use crate::error::Error;
use crate::geometry::{Bounds, Obstacle};
use crate::metrics::Metrics;
use crate::params::{Improvements, Params};
use crate::scenario::Scenario;
use crate::sim::vehicle::{active_with, replay_over_time, Drive};
use crate::sim::{Outcome, PlanResult};
use crate::spatial::ObstacleSet;
pub use crate::world::planning_obstacles;
use shortest::ShortestPath;

/// Scenes with more obstacles than this get no automatic yardstick (`length_ratio` stays
/// `null`): the lazy search takes about 50 ms at 1000 discs of clutter and grows with the
/// square of the count. `--planner shortest` itself runs up to [`SHORTEST_MAX_OBSTACLES`].
pub const YARDSTICK_MAX_OBSTACLES: usize = 1000;
/// Largest scene `shortest` (and `guided`, which needs it) accepts.
pub const SHORTEST_MAX_OBSTACLES: usize = 3000;

/// The planners, in the order every list shows them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Planner {
    /// Classic APF (all toggles off).
    Traditional,
    /// The paper's method (its three toggles on).
    Improved,
    /// The RRT baseline.
    Rrt,
    /// Ours: the exact shortest path, the yardstick.
    Shortest,
    /// Ours: the earliest arrival through a moving scene, the space-time yardstick.
    Spacetime,
    /// Ours: the local planner that never gets stuck.
    Robust,
    /// Ours: the shortest path's waypoints followed by the APF.
    Guided,
}

/// One registry entry.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PlannerInfo {
    /// The planner.
    pub planner: Planner,
    /// Its name on the command line, in the wasm API and in results.
    pub name: &'static str,
    /// A short human label.
    pub label: &'static str,
    /// One sentence for a learner.
    pub description: &'static str,
    /// Whether the toggles (`--improvements`) apply.
    pub toggles: bool,
    /// The toggles it uses by default (its preset).
    pub preset: Improvements,
    /// Beyond the paper (ours) rather than the paper's or its baseline.
    pub ours: bool,
}

/// The registry.
pub const PLANNERS: [PlannerInfo; 7] = [
    PlannerInfo {
        planner: Planner::Traditional,
        name: "traditional",
        label: "Traditional APF",
        description: "Classic artificial potential field: Eq. 2 attraction plus Eq. 4 repulsion, fixed step.",
        toggles: true,
        preset: Improvements::TRADITIONAL,
        ours: false,
    },
    PlannerInfo {
        planner: Planner::Improved,
        name: "improved",
        label: "Improved APF (paper)",
        description: "The paper's method: goal-weighted repulsion (Eq. 5-8), virtual sub-goal (Eq. 9-10), adaptive step (Eq. 11).",
        toggles: true,
        preset: Improvements::IMPROVED,
        ours: false,
    },
    PlannerInfo {
        planner: Planner::Rrt,
        name: "rrt",
        label: "RRT",
        description: "The paper's sampling baseline: a seeded rapidly-exploring random tree.",
        toggles: false,
        preset: Improvements::TRADITIONAL,
        ours: false,
    },
    PlannerInfo {
        planner: Planner::Shortest,
        name: "shortest",
        label: "Shortest path (yardstick)",
        description: "Ours: the exact shortest collision-free path for a point (tangent visibility graph), the limit no planner can beat.",
        toggles: false,
        preset: Improvements::TRADITIONAL,
        ours: true,
    },
    PlannerInfo {
        planner: Planner::Spacetime,
        name: "spacetime",
        label: "Space-time (yardstick)",
        description: "Ours: the earliest arrival possible at robot_speed, knowing where every moving disc will be (a time-expanded grid search that may wait), the limit for moving scenes.",
        toggles: false,
        preset: Improvements::TRADITIONAL,
        ours: true,
    },
    PlannerInfo {
        planner: Planner::Robust,
        name: "robust",
        label: "Robust APF (ours)",
        description: "Ours, local: bounded goal-distance factor, walls, damping, safety margin, limited sensing, TangentBug heading and boundary-following escape.",
        toggles: true,
        preset: Improvements::ROBUST,
        ours: true,
    },
    PlannerInfo {
        planner: Planner::Guided,
        name: "guided",
        label: "Guided APF (ours)",
        description: "Ours, global + local: the APF follows the waypoints of the shortest path among the inflated discs while repulsion keeps clearance.",
        toggles: true,
        preset: Improvements::GUIDED,
        ours: true,
    },
];

impl Planner {
    /// Every planner, in registry order.
    pub const ALL: [Planner; 7] = [
        Planner::Traditional,
        Planner::Improved,
        Planner::Rrt,
        Planner::Shortest,
        Planner::Spacetime,
        Planner::Robust,
        Planner::Guided,
    ];

    /// The planners of the static sweeps (`apf robustness`, the page's Robustness panel):
    /// every one but `spacetime`, the yardstick of moving scenes.
    pub const STATIC: [Planner; 6] = [
        Planner::Traditional,
        Planner::Improved,
        Planner::Rrt,
        Planner::Shortest,
        Planner::Robust,
        Planner::Guided,
    ];

    /// Its registry entry.
    #[must_use]
    pub fn info(self) -> &'static PlannerInfo {
        PLANNERS
            .iter()
            .find(|p| p.planner == self)
            .unwrap_or(&PLANNERS[0])
    }

    /// Its name (`traditional`, ...).
    #[must_use]
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// The planner with this name, or an error listing the names.
    pub fn from_name(name: &str) -> Result<Self, Error> {
        PLANNERS
            .iter()
            .find(|p| p.name == name.trim())
            .map(|p| p.planner)
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "unknown planner `{name}`; use one of {}",
                    PLANNERS.map(|p| p.name).join(", ")
                ))
            })
    }
}

/// One planning run: the common result, plus RRT's tree (empty for the others).
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The result in the CLI's JSON shape.
    pub result: PlanResult,
    /// RRT's edges `(parent, child)`.
    pub tree: Vec<(DVec2, DVec2)>,
}

/// A validated scene, indexed once, ready to run any planner.
#[derive(Debug)]
pub struct Context {
    /// Start.
    pub start: DVec2,
    /// Goal.
    pub goal: DVec2,
    /// Bounds.
    pub bounds: Bounds,
    /// The obstacles, indexed with reach rho0.
    pub obstacles: ObstacleSet,
    /// Parameters.
    pub params: Params,
    /// The scene's true discs at time 0 (not inflated): moving discs' positions come from these.
    pub discs: Vec<Obstacle>,
    /// Ours: one velocity (m/s) per obstacle, or empty when nothing moves.
    pub velocities: Vec<DVec2>,
    /// Ours: one keyframed trajectory per obstacle, or empty.
    pub trajectories: Vec<Option<crate::scenario::Trajectory>>,
    /// Ours: the start heading (radians) for `min_turn_radius`; `None`: toward the goal.
    pub start_heading: Option<f64>,
    yardstick: OnceCell<Option<ShortestPath>>,
    /// The guidance path with the margin it keeps ([`guidance_path`]).
    guidance: OnceCell<Option<(ShortestPath, f64)>>,
    earliest: OnceCell<Option<f64>>,
}

/// Ours (issue 19): the computed shortest paths of a scene (the yardstick and the guidance
/// path, each when computed and reachable) with what they were computed for
/// ([`Context::take_shortest`]).
#[derive(Debug, Clone)]
pub struct ShortestBasis {
    start: DVec2,
    goal: DVec2,
    bounds: Bounds,
    discs: Vec<Obstacle>,
    yardstick: Option<ShortestPath>,
    /// The guidance path with its margin (the discs it was searched among are `discs`
    /// inflated by it).
    guidance: Option<(ShortestPath, f64)>,
}

/// Whether the discs `now` differ from `old` only by discs `far` says no path as short as
/// the kept one can touch (at the same places of the lists, or one inserted or removed).
fn differ_only_far(now: &[Obstacle], old: &[Obstacle], far: impl Fn(&Obstacle) -> bool) -> bool {
    match now.len() as isize - old.len() as isize {
        0 => now
            .iter()
            .zip(old)
            .all(|(a, b)| a == b || (far(a) && far(b))),
        d @ (1 | -1) => {
            let (long, short) = if d == 1 { (now, old) } else { (old, now) };
            let i = long
                .iter()
                .zip(short)
                .position(|(a, b)| a != b)
                .unwrap_or(short.len());
            far(&long[i]) && long[i + 1..] == short[i..]
        }
        _ => false,
    }
}

impl Context {
    /// Validate and index `scenario`.
    pub fn new(scenario: &Scenario) -> Result<Self, Error> {
        scenario.validate()?;
        let mut ctx = Self::from_parts(
            scenario.start,
            scenario.goal,
            scenario.bounds_rect(),
            planning_obstacles(scenario),
            scenario.params,
        );
        ctx.discs.clone_from(&scenario.obstacles);
        ctx.velocities.clone_from(&scenario.velocities);
        ctx.trajectories.clone_from(&scenario.trajectories);
        ctx.start_heading = scenario.start_heading;
        Ok(ctx)
    }

    /// From already validated parts (the wasm handle keeps its own index).
    #[must_use]
    pub fn from_parts(
        start: DVec2,
        goal: DVec2,
        bounds: Bounds,
        obstacles: ObstacleSet,
        params: Params,
    ) -> Self {
        Self {
            start,
            goal,
            bounds,
            obstacles,
            params,
            discs: Vec::new(),
            velocities: Vec::new(),
            trajectories: Vec::new(),
            start_heading: None,
            yardstick: OnceCell::new(),
            guidance: OnceCell::new(),
            earliest: OnceCell::new(),
        }
    }

    /// The same obstacles (and their index) with new start, goal, bounds and parameters; the
    /// cached shortest and guidance paths are dropped. `params.rho0` must be the index's.
    pub fn reset(&mut self, start: DVec2, goal: DVec2, bounds: Bounds, params: Params) {
        self.start = start;
        self.goal = goal;
        self.bounds = bounds;
        self.params = params;
        self.yardstick = OnceCell::new();
        self.guidance = OnceCell::new();
        self.earliest = OnceCell::new();
    }

    /// Ours (issue 19): take the computed shortest paths (the yardstick and the guidance
    /// path), with what they were computed for, so the next scene can keep them
    /// ([`Context::inherit_shortest`]); `None` when neither was computed and reachable.
    pub fn take_shortest(&mut self) -> Option<ShortestBasis> {
        let yardstick = self.yardstick.take().flatten();
        // A guidance path whose margin was narrowed to a passage is not kept: another
        // scene may allow a wider one.
        let nominal =
            robust::effective_margin(self.start, self.goal, &self.obstacles, &self.params);
        let guidance = self
            .guidance
            .take()
            .flatten()
            .filter(|(_, m)| m.to_bits() == nominal.to_bits());
        if yardstick.is_none() && guidance.is_none() {
            return None;
        }
        Some(ShortestBasis {
            start: self.start,
            goal: self.goal,
            bounds: self.bounds,
            discs: self.obstacles.all().to_vec(),
            yardstick,
            guidance,
        })
    }

    /// Ours (issue 19): keep `before`'s shortest paths when they provably are this scene's
    /// too: the same start, goal and bounds, and discs that differ from `before`'s only by
    /// discs beyond the path's reach ([`ShortestPath::beyond_reach`]), at the same places of
    /// the list or one inserted or removed; the guidance path also needs the same effective
    /// margin (its discs are inflated by it). Returns whether the yardstick was kept (a drag
    /// of a disc far from the start-goal corridor, or a parameter edit, then skips the exact
    /// search).
    pub fn inherit_shortest(&mut self, before: ShortestBasis) -> bool {
        if before.start != self.start || before.goal != self.goal || before.bounds != self.bounds {
            return false;
        }
        let (s, g, b) = (self.start, self.goal, self.bounds);
        let now = self.obstacles.all();
        let mut kept = false;
        if let Some(path) = before.yardstick {
            if differ_only_far(now, &before.discs, |o| path.beyond_reach(s, g, &b, o)) {
                let _ = self.yardstick.set(Some(path));
                kept = true;
            }
        }
        if let Some((path, m)) = before.guidance {
            let m_now = robust::effective_margin(s, g, &self.obstacles, &self.params);
            let grown = |o: &Obstacle| o.grown(m);
            let far = |o: &Obstacle| path.beyond_reach(s, g, &b, &grown(o));
            if m_now.to_bits() == m.to_bits() && differ_only_far(now, &before.discs, far) {
                let _ = self.guidance.set(Some((path, m)));
            }
        }
        kept
    }

    fn too_many_for_shortest(&self) -> Result<(), Error> {
        let n = self.obstacles.all().len();
        if n > SHORTEST_MAX_OBSTACLES {
            return Err(Error::Invalid(format!(
                "the exact shortest path handles at most {SHORTEST_MAX_OBSTACLES} obstacles (its cost grows with the square of the count); this scene has {n}"
            )));
        }
        Ok(())
    }

    /// The exact shortest path among the true discs (`None`: unreachable), computed once.
    pub fn shortest(&self) -> Result<Option<&ShortestPath>, Error> {
        self.too_many_for_shortest()?;
        Ok(self
            .yardstick
            .get_or_init(|| {
                shortest::shortest_in(self.start, self.goal, &self.bounds, self.obstacles.all())
            })
            .as_ref())
    }

    /// The shortest length for the yardstick, when the scene is small enough to compute it
    /// ([`YARDSTICK_MAX_OBSTACLES`]) and the goal is reachable.
    #[must_use]
    pub fn yardstick(&self) -> Option<f64> {
        self.yardstick_up_to(YARDSTICK_MAX_OBSTACLES)
    }

    /// [`Context::yardstick`] for scenes of at most `max` obstacles (and never beyond
    /// [`YARDSTICK_MAX_OBSTACLES`]).
    #[must_use]
    pub fn yardstick_up_to(&self, max: usize) -> Option<f64> {
        let max = max.min(YARDSTICK_MAX_OBSTACLES);
        if self.obstacles.all().len() > max {
            return None;
        }
        // Ours (issue 34): a shape enters the search as its corners; at most 8 per obstacle
        // allowed on average (a disc is one; a 500-wall house has 2000, a city map thousands).
        let corners: usize = self
            .obstacles
            .all()
            .iter()
            .map(|o| o.shape.as_ref().map_or(1, |s| s.edges().len()))
            .sum();
        if corners > 8 * max {
            return None;
        }
        self.shortest().ok().flatten().map(|p| p.length)
    }

    /// Ours: the space-time yardstick's arrival (s) in a moving scene (`None`: unreachable
    /// within its horizon, or nothing moves), computed once.
    #[must_use]
    pub fn earliest_arrival(&self) -> Option<f64> {
        *self.earliest.get_or_init(|| {
            let r = spacetime::plan_spacetime(&self.drive());
            (r.outcome == Outcome::Reached)
                .then(|| r.times.last().copied())
                .flatten()
        })
    }

    /// The guidance path of `waypoints` ([`guidance_path`]), computed once; `None` when no
    /// way reaches the goal.
    pub fn guidance(&self) -> Result<Option<&ShortestPath>, Error> {
        Ok(self.guidance_kept()?.map(|(p, _)| p))
    }

    /// [`Context::guidance`] with the safety margin the path keeps.
    pub fn guidance_kept(&self) -> Result<Option<&(ShortestPath, f64)>, Error> {
        self.too_many_for_shortest()?;
        Ok(self
            .guidance
            .get_or_init(|| {
                guidance_path(
                    self.start,
                    self.goal,
                    &self.bounds,
                    &self.obstacles,
                    &self.params,
                )
            })
            .as_ref())
    }

    /// Run `planner`; `toggles` overrides its preset (APF planners only), `seed` drives RRT.
    /// Every result carries the yardstick when the scene is small enough
    /// ([`YARDSTICK_MAX_OBSTACLES`]).
    pub fn run(
        &self,
        planner: Planner,
        toggles: Option<Improvements>,
        seed: u64,
    ) -> Result<Run, Error> {
        self.run_within(planner, toggles, seed, YARDSTICK_MAX_OBSTACLES)
    }

    /// [`Context::run`] with the yardstick computed only for scenes of at most
    /// `yardstick_max` obstacles (the page's live plans keep a drag within a frame). Every
    /// caller that runs a registry planner goes through here, so each result is judged the
    /// same way (over time among moving discs, the yardsticks).
    pub fn run_within(
        &self,
        planner: Planner,
        toggles: Option<Improvements>,
        seed: u64,
        yardstick_max: usize,
    ) -> Result<Run, Error> {
        let info = planner.info();
        if toggles.is_some() && !info.toggles {
            return Err(Error::Invalid(format!(
                "the toggles (--improvements) apply to the APF planners, not {}",
                info.name
            )));
        }
        let mut run = match planner {
            Planner::Rrt => {
                let r = rrt::rrt_in(
                    self.start,
                    self.goal,
                    &self.bounds,
                    &self.obstacles,
                    &self.params,
                    seed,
                );
                Run {
                    result: r.result,
                    tree: r.tree,
                }
            }
            Planner::Shortest => {
                let clock = web_time::Instant::now();
                let sp = self.shortest()?;
                let mut result = shortest::plan_shortest(
                    self.start,
                    self.goal,
                    &self.bounds,
                    &self.obstacles,
                    sp,
                );
                if sp.is_none() {
                    // The search that proved the goal unreachable.
                    result.metrics.time_ms = clock.elapsed().as_secs_f64() * 1e3;
                }
                Run {
                    result,
                    tree: Vec::new(),
                }
            }
            Planner::Spacetime => Run {
                result: spacetime::plan_spacetime(&self.drive()),
                tree: Vec::new(),
            },
            _ => Run {
                result: self.run_toggles(toggles.unwrap_or(info.preset))?,
                tree: Vec::new(),
            },
        };
        if matches!(planner, Planner::Rrt | Planner::Shortest) {
            replay_over_time(&mut run.result, &self.drive());
        }
        run.result
            .metrics
            .set_yardstick(self.yardstick_up_to(yardstick_max));
        if self.drive().motion().moving() {
            let arrival = (run.result.outcome == Outcome::Reached)
                .then(|| run.result.times.last().copied())
                .flatten();
            run.result
                .metrics
                .set_time_yardstick(arrival, self.earliest_arrival());
        }
        Ok(run)
    }

    /// An APF run with `toggles`: the paper's Algorithm 1 when only its three are on, the
    /// extended loop of ours otherwise.
    pub fn run_toggles(&self, toggles: Improvements) -> Result<PlanResult, Error> {
        let vehicle = active_with(&self.params, self.drive().motion());
        if vehicle && !toggles.beyond_paper() {
            return Ok(apf::plan_vehicle(&self.drive(), toggles));
        }
        if vehicle {
            return self.run_extended_vehicle(toggles);
        }
        if !toggles.beyond_paper() {
            return Ok(apf::plan_in(
                self.start,
                self.goal,
                &self.bounds,
                &self.obstacles,
                &self.params,
                toggles,
            ));
        }
        self.run_extended(toggles, &self.params)
    }

    /// Our extended loop with `toggles` and `params` (the context's, or narrowed by a sensor).
    /// With `waypoints` the guidance search counts in `time_ms`, and the margin is the one the
    /// guidance path keeps ([`guidance_path`]).
    fn run_extended(&self, toggles: Improvements, params: &Params) -> Result<PlanResult, Error> {
        let clock = web_time::Instant::now();
        let mut kept = *params;
        let guidance = if toggles.waypoints {
            match self.guidance_kept()? {
                Some((p, m)) => {
                    kept.safety_margin = *m;
                    Some(p.path.as_slice())
                }
                None => return Ok(self.unreachable(toggles, clock)),
            }
        } else {
            None
        };
        let plan = |params: &Params| {
            robust::plan_extended(
                self.start,
                self.goal,
                &self.bounds,
                &self.obstacles,
                params,
                toggles,
                guidance,
            )
        };
        let mut result = plan(&kept);
        let retry = self.retry_margin(&result, toggles, &self.obstacles, &kept);
        if let Some(m) = retry {
            kept.safety_margin = m;
            result = plan(&kept);
        }
        if toggles.waypoints || retry.is_some() {
            result.metrics.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        }
        if toggles.inflate {
            result.metrics.margin_kept = Some(robust::effective_margin(
                self.start,
                self.goal,
                &self.obstacles,
                &kept,
            ));
        }
        Ok(result)
    }

    /// Ours: the narrowed margin to run a failed `inflate` run again with, when the discs
    /// grown by its margin close every way that the discs themselves leave open (a
    /// [`guidance_path`] narrower than the run's); `None` otherwise (the run reached, the
    /// planner senses its discs by LiDAR, the scene is beyond the exact search, or the margin
    /// closed nothing). `guided` is narrowed before it runs; `robust`, which needs no global
    /// path, only after a run that did not reach.
    fn retry_margin(
        &self,
        result: &PlanResult,
        toggles: Improvements,
        among: &ObstacleSet,
        params: &Params,
    ) -> Option<f64> {
        if !toggles.inflate
            || toggles.waypoints
            || result.outcome == Outcome::Reached
            || params.lidar_beams > 0
            || among.all().len() > SHORTEST_MAX_OBSTACLES
        {
            return None;
        }
        let nominal = robust::effective_margin(self.start, self.goal, among, params);
        let (_, m) = guidance_path(self.start, self.goal, &self.bounds, among, params)?;
        (m < nominal).then_some(m)
    }

    /// The scene as the vehicle drives it.
    fn drive(&self) -> Drive<'_> {
        Drive {
            start: self.start,
            goal: self.goal,
            bounds: self.bounds,
            discs: &self.discs,
            obstacles: &self.obstacles,
            velocities: &self.velocities,
            trajectories: &self.trajectories,
            start_heading: self.start_heading,
            params: &self.params,
        }
    }

    /// Our extended loop with the vehicle, time-aware ([`dynamic`]): the static discs are its
    /// world, the moving ones are avoided by velocity obstacles (waiting when every way is
    /// worse), the turning limit steers it, a sensor range narrows its own `sensing`; with a
    /// LiDAR the discs are perceived ([`perception`]) and, among moving ones, tracked
    /// ([`tracking`]).
    fn run_extended_vehicle(&self, toggles: Improvements) -> Result<PlanResult, Error> {
        let clock = web_time::Instant::now();
        let p = &self.params;
        let motion = self.drive().motion();
        if p.lidar_beams > 0 && p.lidar_grid > 0.0 && motion.moving() {
            // The grid maps a world that stands still; among moving obstacles the scans feed
            // the tracker, which reads the footprint-grown discs of `lidar_grid` 0.
            return Err(Error::Invalid(
                "robust and guided build an occupancy grid (lidar_grid > 0) only in a scene \
                 that stands still; with moving obstacles set lidar_grid to 0 (the LiDAR then \
                 feeds the tracker)"
                    .into(),
            ));
        }
        let mut narrowed = *p;
        if toggles.sensing {
            narrowed.sensing_radius = p.sensing_radius.min(p.sensor_range);
        }
        let still: Vec<Obstacle> = self
            .discs
            .iter()
            .enumerate()
            .filter(|(i, _)| !motion.moves(*i))
            .map(|(_, o)| o.clone())
            .collect();
        let still = ObstacleSet::new(&crate::world::inflate(&still, p.robot_radius), p.rho0);
        // With a LiDAR the planner's world starts empty and grows from the scans
        // ([`perception`]); `guided`'s waypoints still come from the map of the still discs.
        let known = if p.lidar_beams > 0 {
            ObstacleSet::new(&[], p.rho0)
        } else {
            still.clone()
        };
        // Through the physical laser (`lidar_grid`, issue 31) nothing comes from the map:
        // `guided` plans its waypoints over what it has seen ([`robust`]'s memory).
        let seen_only = p.lidar_beams > 0 && p.lidar_grid > 0.0;
        let guidance = if toggles.waypoints && !seen_only {
            if still.all().len() > SHORTEST_MAX_OBSTACLES {
                self.too_many_for_shortest()?;
            }
            match guidance_path(self.start, self.goal, &self.bounds, &still, p) {
                Some((path, m)) => {
                    narrowed.safety_margin = m;
                    Some(path.path)
                }
                None => return Ok(self.unreachable(toggles, clock)),
            }
        } else {
            None
        };
        let plan = |params: &Params| {
            dynamic::plan_time_aware(&self.drive(), &known, params, toggles, guidance.as_deref())
        };
        let mut result = plan(&narrowed);
        let retry = self.retry_margin(&result, toggles, &still, &narrowed);
        if let Some(m) = retry {
            narrowed.safety_margin = m;
            result = plan(&narrowed);
        }
        if toggles.waypoints || retry.is_some() {
            result.metrics.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        }
        if toggles.inflate {
            let m = robust::effective_margin(self.start, self.goal, &still, &narrowed);
            result.metrics.margin_kept = Some(m);
        }
        Ok(result)
    }

    /// The result of a run whose goal no path reaches, `time_ms` measured from `clock` (the
    /// search that proved it).
    fn unreachable(&self, toggles: Improvements, clock: web_time::Instant) -> PlanResult {
        let path = vec![self.start];
        let time_ms = clock.elapsed().as_secs_f64() * 1e3;
        PlanResult {
            planner: toggles.label(),
            improvements: toggles,
            outcome: Outcome::Unreachable,
            metrics: Metrics::of_path(
                &path,
                &self.obstacles,
                &self.bounds,
                self.goal,
                false,
                time_ms,
            ),
            path,
            steps: Vec::new(),
            events: Vec::new(),
            times: Vec::new(),
        }
    }
}

/// Bisection steps of [`guidance_path`]'s narrowed margin (to 1/128 of the effective one).
const MARGIN_BISECTIONS: usize = 7;

/// Ours: the guidance path of `waypoints` among `obstacles` and the safety margin it keeps.
/// The effective margin ([`robust::effective_margin`]) when the discs grown by it leave a way
/// from start to goal; otherwise, when the discs themselves leave one (a doorway narrower
/// than the vehicle plus twice the margin), half the largest margin that still does (found by
/// bisection), so the passage is taken with equal room on both sides. `None` only when no way
/// reaches the goal at all.
#[must_use]
pub fn guidance_path(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    params: &Params,
) -> Option<(ShortestPath, f64)> {
    let among = |margin: f64| {
        let discs = crate::world::inflate(obstacles.all(), margin);
        shortest::shortest_in(start, goal, bounds, &discs)
    };
    let m = robust::effective_margin(start, goal, obstacles, params);
    if let Some(path) = among(m) {
        return Some((path, m));
    }
    if m <= 0.0 {
        return None;
    }
    let (mut open, mut closed) = (0.0, m);
    among(0.0)?;
    for _ in 0..MARGIN_BISECTIONS {
        let mid = 0.5 * (open + closed);
        if among(mid).is_some() {
            open = mid;
        } else {
            closed = mid;
        }
    }
    let kept = 0.5 * open;
    among(kept).map(|path| (path, kept))
}

/// Validate `scenario` and run `planner` on it (see [`Context::run`]).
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
    toggles: Option<Improvements>,
    seed: u64,
) -> Result<Run, Error> {
    Context::new(scenario)?.run(planner, toggles, seed)
}

/// Validate `scenario` and run the paper's APF (Algorithm 1) with `improvements` and the
/// scenario's parameters; the ingredients of ours, when on, run the extended loop.
///
/// Errors only for an invalid scenario; every planning failure is an [`Outcome`].
///
/// ```
/// use apf::{plan, Improvements, Scenario};
/// let s = Scenario::from_json(r#"{"bounds": [0,0,10,10], "start": [1,1], "goal": [9,9],
///     "obstacles": [{"center": [5,5.5], "radius": 0.5}]}"#).unwrap();
/// let r = plan(&s, Improvements::IMPROVED).unwrap();
/// assert_eq!(r.outcome, apf::Outcome::Reached);
/// ```
pub fn plan(scenario: &Scenario, improvements: Improvements) -> Result<PlanResult, Error> {
    // Ours: a footprint, a sensor, a turning limit or moving obstacles go through the vehicle.
    if scenario.params.robot_radius > 0.0
        || active_with(&scenario.params, crate::world::Motion::of(scenario))
    {
        return Context::new(scenario)?.run_toggles(improvements);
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
