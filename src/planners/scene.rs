//! Ours: a scene under edit with its planning context kept in step (the page's `World`
//! delegates every edit here, so what it does is tested natively).
//!
//! - [`Scene::edit`]: any change, validated as a whole; a rejected one leaves the scene as it
//!   was. The obstacle index is rebuilt only when the obstacles, `rho0` or the footprint
//!   changed (a start or goal drag reuses it); the shortest paths are kept when they provably
//!   survive the edit ([`IndexedScene::inherit_shortest`](crate::planners::IndexedScene::inherit_shortest)).
//! - [`Scene::add_obstacle`], [`Scene::replace_obstacle`], [`Scene::remove_obstacle`]: the
//!   edits that must keep an obstacle's motion with it (velocities and keyframes by index).

use crate::error::Error;
use crate::geometry::Obstacle;
use crate::params::limits;
use crate::planners::context::IndexedScene;
use crate::scenario::Scenario;
use crate::world::planning_obstacles;

/// A validated scene and its context (indexed obstacles, cached shortest paths).
#[derive(Debug)]
pub struct Scene {
    scenario: Scenario,
    ctx: IndexedScene,
}

impl Scene {
    /// Validate and index `scenario`.
    ///
    /// # Errors
    /// Every problem of an invalid scenario.
    pub fn new(scenario: Scenario) -> Result<Self, Error> {
        let ctx = IndexedScene::new(&scenario)?;
        Ok(Self { scenario, ctx })
    }

    /// The scene as it stands.
    #[must_use]
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// Its planning context (every planner runs from it).
    #[must_use]
    pub fn context(&self) -> &IndexedScene {
        &self.ctx
    }

    /// Apply `edit` to a copy of the scene; keep it only if the result validates.
    ///
    /// # Errors
    /// `edit`'s own error, or every problem of the edited scene (the scene is then unchanged).
    pub fn edit(
        &mut self,
        edit: impl FnOnce(&mut Scenario) -> Result<(), Error>,
    ) -> Result<(), Error> {
        let mut next = self.scenario.clone();
        edit(&mut next)?;
        next.validate()?;
        let reindex = next.obstacles != self.scenario.obstacles
            || next.params.rho0 != self.scenario.params.rho0
            || next.params.robot_radius != self.scenario.params.robot_radius;
        self.scenario = next;
        let s = &self.scenario;
        let shortest = self.ctx.take_shortest();
        if reindex {
            self.ctx = IndexedScene::from_parts(
                s.start,
                s.goal,
                s.bounds_rect(),
                planning_obstacles(s),
                s.params,
            );
        } else {
            self.ctx.reset(s.start, s.goal, s.bounds_rect(), s.params);
        }
        self.ctx.discs.clone_from(&s.obstacles);
        self.ctx.velocities.clone_from(&s.velocities);
        self.ctx.trajectories.clone_from(&s.trajectories);
        self.ctx.start_heading = s.start_heading;
        if let Some(b) = shortest {
            self.ctx.inherit_shortest(b);
        }
        Ok(())
    }

    /// Obstacle `index`, or [`Error::IndexOutOfRange`].
    ///
    /// # Errors
    /// When there is no obstacle `index`.
    pub fn obstacle(&self, index: usize) -> Result<&Obstacle, Error> {
        let len = self.scenario.obstacles.len();
        self.scenario
            .obstacles
            .get(index)
            .ok_or(Error::IndexOutOfRange { index, len })
    }

    /// Add `o` at the end (standing still in a moving scene); returns its index.
    ///
    /// # Errors
    /// Past [`limits::MAX_OBSTACLES`], or when the scene with it is invalid.
    pub fn add_obstacle(&mut self, o: Obstacle) -> Result<usize, Error> {
        self.edit(|s| {
            if s.obstacles.len() >= limits::MAX_OBSTACLES {
                return Err(Error::Limit {
                    what: "obstacles",
                    count: s.obstacles.len() + 1,
                    limit: limits::MAX_OBSTACLES,
                });
            }
            s.obstacles.push(o);
            if !s.velocities.is_empty() {
                s.velocities.push(glam::DVec2::ZERO);
            }
            if !s.trajectories.is_empty() {
                s.trajectories.push(None);
            }
            Ok(())
        })?;
        Ok(self.scenario.obstacles.len() - 1)
    }

    /// Put obstacle `index` at `o` (same or another shape); its velocity stays and a keyframed
    /// trajectory moves with its anchor.
    ///
    /// # Errors
    /// When there is no obstacle `index`, or the scene with `o` is invalid.
    pub fn replace_obstacle(&mut self, index: usize, o: Obstacle) -> Result<(), Error> {
        self.obstacle(index)?;
        self.edit(|s| {
            let offset = o.center - s.obstacles[index].center;
            s.obstacles[index] = o;
            if let Some(Some(t)) = s.trajectories.get_mut(index) {
                for k in &mut t.keyframes {
                    k.1 += offset;
                }
            }
            Ok(())
        })
    }

    /// Remove obstacle `index` with its motion (later indices shift down by one).
    ///
    /// # Errors
    /// When there is no obstacle `index`.
    pub fn remove_obstacle(&mut self, index: usize) -> Result<(), Error> {
        self.obstacle(index)?;
        self.edit(|s| {
            s.obstacles.remove(index);
            if index < s.velocities.len() {
                s.velocities.remove(index);
            }
            if index < s.trajectories.len() {
                s.trajectories.remove(index);
            }
            if s.trajectories.iter().all(Option::is_none) {
                s.trajectories.clear();
            }
            Ok(())
        })
    }
}
