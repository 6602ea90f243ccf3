//! [`IndexedScene`]: a validated scene, indexed once, that runs any planner of the registry and
//! keeps the shortest paths it computed (the yardstick, the guidance path) for the next run.
//! How it runs our extended loop (static, and time-aware with the vehicle) is `extended.rs`.

mod extended;

use std::cell::OnceCell;

use glam::DVec2;

use super::apf;
use super::guidance::guidance_path;
use super::registry::Planner;
use super::robust;
use super::rrt;
use super::shortest::{self, ShortestPath};
use super::spacetime;
use crate::error::Error;
use crate::geometry::{Bounds, Obstacle};
use crate::params::{Params, Toggles};
use crate::scenario::Scenario;
use crate::sim::vehicle::{active_with, replay_over_time, Drive};
use crate::sim::{Outcome, PlanResult};
use crate::spatial::ObstacleSet;
use crate::world::planning_obstacles;

/// Scenes with more obstacles than this get no automatic yardstick (`length_ratio` stays
/// `null`): the lazy search takes about 50 ms at 1000 discs of clutter and grows with the
/// square of the count. `--planner shortest` itself runs up to [`SHORTEST_MAX_OBSTACLES`].
pub const YARDSTICK_MAX_OBSTACLES: usize = 1000;
/// Largest scene `shortest` (and `guided`, which needs it) accepts.
pub const SHORTEST_MAX_OBSTACLES: usize = 3000;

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
pub struct IndexedScene {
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

/// The former name of [`IndexedScene`], kept so existing code still builds.
pub type Context = IndexedScene;

/// Ours: the computed shortest paths of a scene (the yardstick and the guidance
/// path, each when computed and reachable) with what they were computed for
/// ([`IndexedScene::take_shortest`]).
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

impl IndexedScene {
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

    /// Ours: take the computed shortest paths (the yardstick and the guidance
    /// path), with what they were computed for, so the next scene can keep them
    /// ([`IndexedScene::inherit_shortest`]); `None` when neither was computed and reachable.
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

    /// Ours: keep `before`'s shortest paths when they provably are this scene's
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

    /// [`IndexedScene::yardstick`] for scenes of at most `max` obstacles (and never beyond
    /// [`YARDSTICK_MAX_OBSTACLES`]).
    #[must_use]
    pub fn yardstick_up_to(&self, max: usize) -> Option<f64> {
        let max = max.min(YARDSTICK_MAX_OBSTACLES);
        if self.obstacles.all().len() > max {
            return None;
        }
        // Ours: a shape enters the search as its corners; at most 8 per obstacle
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

    /// [`IndexedScene::guidance`] with the safety margin the path keeps.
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
    pub fn run(&self, planner: Planner, toggles: Option<Toggles>, seed: u64) -> Result<Run, Error> {
        self.run_within(planner, toggles, seed, YARDSTICK_MAX_OBSTACLES)
    }

    /// [`IndexedScene::run`] with the yardstick computed only for scenes of at most
    /// `yardstick_max` obstacles (the page's live plans keep a drag within a frame). Every
    /// caller that runs a registry planner goes through here, so each result is judged the
    /// same way (over time among moving discs, the yardsticks).
    pub fn run_within(
        &self,
        planner: Planner,
        toggles: Option<Toggles>,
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
    pub fn run_toggles(&self, toggles: Toggles) -> Result<PlanResult, Error> {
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
}
