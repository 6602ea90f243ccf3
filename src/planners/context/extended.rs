//! How a [`IndexedScene`] runs our extended loop: among still discs ([`robust::plan_extended`]) and,
//! with the vehicle, time-aware among moving ones ([`dynamic::plan_time_aware`]), with the
//! guidance path of `waypoints` and the narrowed margin of a retry.

use crate::error::Error;
use crate::geometry::Obstacle;
use crate::metrics::Metrics;
use crate::params::{Params, Toggles};
use crate::planners::context::{IndexedScene, SHORTEST_MAX_OBSTACLES};
use crate::planners::guidance::guidance_path;
use crate::planners::robust;
use crate::planners::robust::dynamic;
use crate::sim::{Outcome, PlanResult};
use crate::spatial::ObstacleSet;

impl IndexedScene {
    /// Our extended loop with `toggles` and `params` (the context's, or narrowed by a sensor).
    /// With `waypoints` the guidance search counts in `time_ms`, and the margin is the one the
    /// guidance path keeps ([`guidance_path`]).
    pub(super) fn run_extended(
        &self,
        toggles: Toggles,
        params: &Params,
    ) -> Result<PlanResult, Error> {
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
        Ok(self.with_retry(toggles, &self.obstacles, &mut kept, clock, plan))
    }

    /// Run `plan` with `params`, and once more with the narrowed margin of
    /// [`Self::retry_margin`] among `among` when it calls for it (`params` keeps the margin
    /// used); `time_ms` from `clock` when a search or a retry counts, the margin kept with
    /// `inflate`.
    fn with_retry(
        &self,
        toggles: Toggles,
        among: &ObstacleSet,
        params: &mut Params,
        clock: web_time::Instant,
        plan: impl Fn(&Params) -> PlanResult,
    ) -> PlanResult {
        let mut result = plan(params);
        let retry = self.retry_margin(&result, toggles, among, params);
        if let Some(m) = retry {
            params.safety_margin = m;
            result = plan(params);
        }
        if toggles.waypoints || retry.is_some() {
            result.metrics.time_ms = clock.elapsed().as_secs_f64() * 1e3;
        }
        if toggles.inflate {
            let m = robust::effective_margin(self.start, self.goal, among, params);
            result.metrics.margin_kept = Some(m);
        }
        result
    }

    /// Ours: the narrowed margin to run a failed `inflate` run again with, when the discs
    /// grown by its margin close every way that the discs themselves leave open (a
    /// [`guidance_path`] narrower than the run's); `None` otherwise (the run reached, the
    /// planner senses its discs by LiDAR, the scene is beyond the exact search, or the margin
    /// closed nothing). `guided` is narrowed before it runs; `robust`, which needs no global
    /// path, only after a run that did not reach.
    pub(super) fn retry_margin(
        &self,
        result: &PlanResult,
        toggles: Toggles,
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

    /// Our extended loop with the vehicle, time-aware ([`dynamic`]): the static discs are its
    /// world, the moving ones are avoided by velocity obstacles (waiting when every way is
    /// worse), the turning limit steers it, a sensor range narrows its own `sensing`; with a
    /// LiDAR the discs are perceived ([`perception`]) and, among moving ones, tracked
    /// ([`tracking`]).
    pub(super) fn run_extended_vehicle(&self, toggles: Toggles) -> Result<PlanResult, Error> {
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
        // Through the physical laser (`lidar_grid`) nothing comes from the map:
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
        Ok(self.with_retry(toggles, &still, &mut narrowed, clock, plan))
    }

    /// The result of a run whose goal no path reaches, `time_ms` measured from `clock` (the
    /// search that proved it).
    pub(super) fn unreachable(&self, toggles: Toggles, clock: web_time::Instant) -> PlanResult {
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
