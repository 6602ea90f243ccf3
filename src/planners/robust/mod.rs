//! Ours: the extended local planning loop behind the `robust` and `guided` planners and every
//! combination of the toggles beyond the paper (`bounded`, `sliding`, `walls`, `damping`,
//! `inflate`, `sensing`, `tangent`, `follow`, `waypoints`).
//!
//! - [`plan_extended`]: one run (with every toggle of ours off the caller runs the paper's
//!   `apf::plan_in` instead, so the faithful planners never pass through here).
//! - [`effective_margin`], [`inflated`]: the safety margin really kept, and the discs grown by it.
//! - `decide.rs`: one decision as named steps; `surroundings.rs`: what is sensed and the
//!   geometry it steers by; [`memory`]: the grid of what was seen, searched when a minimum
//!   recurs; [`dynamic`]: the time-aware loop among moving discs.
//!
//! How and why (one step of the loop, what it builds on): docs/design/robust.md.

mod decide;
pub mod dynamic;
pub mod memory;
mod surroundings;

use glam::DVec2;

use self::memory::{cell_size, Grid};
use self::surroundings::Surroundings;
use crate::field::FieldKind;
use crate::geometry::{distance_point_circle, segment_circle_entry, Bounds, Obstacle};
use crate::params::{Params, Toggles};
use crate::sim::{simulate, Decision, Event, Hand, Outcome, PlanResult, Side, Static};
use crate::spatial::ObstacleSet;

/// Largest turn (radians) between consecutive headings before `damping` averages them.
const DAMPING_ANGLE: f64 = std::f64::consts::FRAC_PI_3;

/// The margin the `inflate` toggle keeps: `safety_margin`, reduced to 90 % of the start's
/// and the goal's own clearance when they stand closer to a disc than that (else the vehicle
/// would start inside an inflated disc).
#[must_use]
pub fn effective_margin(
    start: DVec2,
    goal: DVec2,
    obstacles: &ObstacleSet,
    params: &Params,
) -> f64 {
    let room = obstacles
        .nearest_distance(start)
        .min(obstacles.nearest_distance(goal));
    params.safety_margin.min(0.9 * room).max(0.0)
}

/// The discs inflated by `margin` ([`crate::world::inflate`]).
#[must_use]
pub fn inflated(obstacles: &[Obstacle], margin: f64) -> Vec<Obstacle> {
    crate::world::inflate(obstacles, margin)
}

#[derive(Clone, Copy)]
enum Mode {
    /// Field-driven motion toward the target.
    Field,
    /// Boundary following.
    Follow {
        disc: Option<usize>,
        /// `None` while following a disc; `Some(outward normal)` along a wall.
        wall: Option<DVec2>,
        hand: Hand,
        d_followed: f64,
        entry: DVec2,
        entry_heading: DVec2,
        travelled: f64,
        since: usize,
    },
}

/// Run the extended loop from `start` to `goal`. `obstacles` are the scene's true discs
/// (indexed with reach rho0); `guidance` is the polyline the `waypoints` toggle follows
/// (the shortest path among the inflated discs), ignored when that toggle is off.
#[must_use]
pub fn plan_extended(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    params: &Params,
    imp: Toggles,
    guidance: Option<&[DVec2]>,
) -> PlanResult {
    let clock = web_time::Instant::now();
    let mut policy = RobustPolicy::new(start, goal, bounds, obstacles, params, imp, guidance);
    let run = simulate(
        start,
        goal,
        params.goal_tolerance,
        params.max_iterations,
        &mut policy,
        &mut Static(obstacles),
    );
    run.finish(imp, goal, bounds, obstacles, params, clock)
}

/// The decision rule of the extended loop (see the module's documentation): perception of the
/// inflated discs, the target (goal, waypoint, tangent point or sub-goal), field-driven motion
/// or boundary following, damping and the safe step.
pub(crate) struct RobustPolicy<'a> {
    goal: DVec2,
    bounds: Bounds,
    params: &'a Params,
    imp: Toggles,
    w: Surroundings<'a>,
    guidance: Option<&'a [DVec2]>,
    mode: Mode,
    prev_dir: Option<DVec2>,
    next_wp: usize,
    /// Progress of the TangentBug heuristic, for the local-minimum test of `follow`.
    best_h: f64,
    since_best: usize,
    window_origin: usize,
    /// The paper's sub-goal escape, when `subgoal` is on and `follow` is off.
    escape: Option<(DVec2, DVec2, usize)>,
    traps: Vec<(DVec2, Side)>,
    /// Every disc sensed so far, and the grid of them once a minimum recurred.
    remembered: Vec<bool>,
    remembered_count: usize,
    grid: Option<Grid>,
    /// Where boundary following started (the recurrence test).
    follow_points: Vec<DVec2>,
    /// The way planned over the memory, when following one.
    memory: Option<MemoryWay>,
    /// Set when the memory found no way (a gap finer than its grid): plain `follow` again.
    memory_off: bool,
    replans: usize,
    margin: f64,
    /// Ours: plan over the memory from the first step (`guided` without a map: its
    /// waypoints come from what it has seen).
    memory_first: bool,
}

/// A way to the goal planned over the remembered discs.
struct MemoryWay {
    path: Vec<DVec2>,
    /// The vertex headed for.
    next: usize,
    /// The farthest vertex headed for so far, the closest the vehicle came to it, and the
    /// step of the last progress (either).
    best: usize,
    best_d: f64,
    since: usize,
}

/// Replans of the memory way allowed in one run before it gives up (each one follows new
/// discs being sensed or a stall).
const MAX_REPLANS: usize = 200;

impl<'a> RobustPolicy<'a> {
    /// The policy for one run (see [`plan_extended`] for the arguments).
    pub(crate) fn new(
        start: DVec2,
        goal: DVec2,
        bounds: &Bounds,
        obstacles: &ObstacleSet,
        params: &'a Params,
        imp: Toggles,
        guidance: Option<&'a [DVec2]>,
    ) -> Self {
        let margin = if imp.inflate {
            effective_margin(start, goal, obstacles, params)
        } else {
            0.0
        };
        let discs = inflated(obstacles.all(), margin);
        let field = ObstacleSet::new(&discs, params.rho0);
        let sense = imp
            .sensing
            .then(|| ObstacleSet::with_index(&discs, params.sensing_radius, true));
        let kind = if imp.bounded {
            FieldKind::Bounded
        } else {
            FieldKind::from_toggle(imp.field)
        };
        let w = Surroundings {
            goal,
            bounds: *bounds,
            params,
            imp,
            discs,
            field,
            sense,
            kind,
        };
        Self {
            goal,
            bounds: *bounds,
            params,
            imp,
            w,
            guidance: if imp.waypoints { guidance } else { None },
            mode: Mode::Field,
            prev_dir: None,
            next_wp: 0,
            best_h: f64::INFINITY,
            since_best: 0,
            window_origin: 0,
            escape: None,
            traps: Vec::new(),
            remembered: vec![false; obstacles.all().len()],
            remembered_count: 0,
            grid: None,
            follow_points: Vec::new(),
            memory: None,
            memory_off: false,
            replans: 0,
            margin,
            memory_first: false,
        }
    }

    /// Plan over the memory from the first step, and again whenever no way is being followed
    /// (`guided` through the laser has no map to take waypoints from, so it plans
    /// them over the discs it has seen, everything unseen assumed free).
    pub(crate) fn plan_from_memory(&mut self) {
        self.memory_first = true;
    }

    /// Whether a step of `delta` from `q` along `dir` stays clear of the (inflated) discs known
    /// at `q` and, with `walls`, inside the bounds: the time-aware planner's static check.
    pub(crate) fn step_clear(&self, q: DVec2, dir: DVec2, delta: f64, known: &[usize]) -> bool {
        self.w.segment_ok(q, q + dir * delta, known)
    }

    /// The discs known at `q` (for [`Self::step_clear`]).
    pub(crate) fn known(&self, q: DVec2) -> Vec<usize> {
        self.w.sensed(q)
    }

    /// Back to field-driven motion with a fresh local-minimum test: after the leave rule, and
    /// in the time-aware layer (a detour or a wait around a moving disc is no local minimum of
    /// the static world).
    pub(crate) fn unstick(&mut self, step_no: usize) {
        self.mode = Mode::Field;
        self.best_h = f64::INFINITY;
        self.since_best = 0;
        self.window_origin = step_no;
        self.prev_dir = None;
    }

    /// Append discs perceived at `q` (true size plus the footprint, as the LiDAR sees them),
    /// grown by the margin as far as that leaves `q` and the goal outside: indices of the
    /// discs known before stay as they are ([`crate::perception::discs`]).
    pub(crate) fn add_discs(&mut self, q: DVec2, new: &[Obstacle]) {
        if new.is_empty() {
            return;
        }
        for o in new {
            let grown = self.grown_perceived(q, o);
            self.w.discs.push(grown);
        }
        self.reindex();
    }

    /// Append `new` perceived discs and replace `changed` ones by refined discs (the occupancy
    /// grid's), all grown as [`Self::add_discs`] grows them, with one re-index;
    /// indices stay. A memory grid that holds a replaced disc is dropped (the next replan
    /// rebuilds it from the remembered discs).
    pub(crate) fn perceived(&mut self, q: DVec2, new: &[Obstacle], changed: &[(usize, Obstacle)]) {
        if new.is_empty() && changed.is_empty() {
            return;
        }
        for o in new {
            let grown = self.grown_perceived(q, o);
            self.w.discs.push(grown);
        }
        for (i, o) in changed {
            let grown = self.grown_perceived(q, o);
            if let Some(d) = self.w.discs.get_mut(*i) {
                *d = grown;
                if self.remembered.get(*i).copied().unwrap_or(false) {
                    self.grid = None;
                }
            }
        }
        self.reindex();
    }

    /// A perceived disc grown by the margin as far as that leaves `q` and the goal outside.
    fn grown_perceived(&self, q: DVec2, o: &Obstacle) -> Obstacle {
        let room = distance_point_circle(q, o).min(distance_point_circle(self.goal, o));
        let m = self.margin.min(0.9 * room).max(0.0);
        o.grown(m)
    }

    /// Index the discs again after some were appended or replaced.
    fn reindex(&mut self) {
        self.w.field = ObstacleSet::new(&self.w.discs, self.params.rho0);
        if self.imp.sensing {
            self.w.sense = Some(ObstacleSet::with_index(
                &self.w.discs,
                self.params.sensing_radius,
                true,
            ));
        }
        self.remembered.resize(self.w.discs.len(), false);
    }

    /// The margin kept from the discs (0 without `inflate`).
    pub(crate) fn margin(&self) -> f64 {
        self.margin
    }

    /// Remember the discs sensed now; `true` when one of them blocks the memory way ahead.
    fn remember(&mut self, known: &[usize]) -> bool {
        let mut blocks = false;
        for &i in known {
            if self.remembered[i] {
                continue;
            }
            self.remembered[i] = true;
            self.remembered_count += 1;
            let o = self.w.discs[i].clone();
            if let Some(g) = &mut self.grid {
                g.add(&o);
            }
            if let Some(way) = &self.memory {
                blocks |= way.path[way.next..]
                    .windows(2)
                    .any(|s| segment_circle_entry(s[0], s[1], &o).is_some());
            }
        }
        blocks
    }

    /// Plan a way from `q` to the goal over the remembered discs; `false` (and the memory
    /// switched off) when the grid finds none.
    fn replan(&mut self, q: DVec2, step_no: usize, events: &mut Vec<Event>) -> bool {
        self.replans += 1;
        if self.replans > MAX_REPLANS {
            self.memory = None;
            self.memory_off = true;
            return false;
        }
        if self.grid.is_none() {
            let mut g = Grid::new(&self.bounds, cell_size(&self.bounds, self.params.step_max));
            for (i, &r) in self.remembered.iter().enumerate() {
                if r {
                    g.add(&self.w.discs[i]);
                }
            }
            self.grid = Some(g);
        }
        let found = self.grid.as_ref().and_then(|g| g.search(q, self.goal));
        match found {
            Some(path) => {
                let length = path.windows(2).map(|s| (s[1] - s[0]).length()).sum();
                events.push(Event::Replan {
                    step: step_no,
                    point: q,
                    remembered: self.remembered_count,
                    length,
                });
                self.memory = Some(MemoryWay {
                    path,
                    next: 1,
                    best: 1,
                    best_d: f64::INFINITY,
                    since: step_no,
                });
                true
            }
            None => {
                self.memory = None;
                self.memory_off = true;
                false
            }
        }
    }

    /// The `damping` toggle: a heading that turns by more than [`DAMPING_ANGLE`] from the
    /// last one is averaged with it.
    pub(super) fn damp(&self, d: DVec2) -> DVec2 {
        match self.prev_dir {
            Some(p) if self.imp.damping && d.dot(p) < DAMPING_ANGLE.cos() => {
                (d + p).normalize_or(d)
            }
            _ => d,
        }
    }

    /// One step along the memory way: the farthest visible vertex within sensing range is the
    /// target of the usual field and safe step. `None` when the memory gave up.
    fn memory_step(
        &mut self,
        q: DVec2,
        step_no: usize,
        delta: f64,
        known: &[usize],
        events: &mut Vec<Event>,
    ) -> Option<Decision> {
        let reach = if self.imp.sensing {
            self.params.sensing_radius
        } else {
            f64::INFINITY
        };
        for _ in 0..3 {
            let way = self.memory.as_mut()?;
            let wp = &way.path;
            while way.next + 1 < wp.len() && (wp[way.next] - q).length() <= self.params.step_min {
                way.next += 1;
            }
            let mut j = way.next;
            while j + 1 < wp.len()
                && j < way.next + 512
                && (wp[j + 1] - q).length() <= reach
                && self.w.segment_ok(q, wp[j + 1], known)
            {
                j += 1;
            }
            let visible = j > way.next || self.w.segment_ok(q, wp[j], known);
            way.next = j;
            let d_target = (wp[j] - q).length();
            if j > way.best {
                way.best = j;
                way.best_d = d_target;
                way.since = step_no;
            } else if j == way.best && d_target < way.best_d - 1e-9 {
                way.best_d = d_target;
                way.since = step_no;
            }
            let stalled = step_no > way.since + 4 * self.params.trap_window;
            if visible && !stalled {
                // Straight for the vertex: the segment is clear of the inflated discs, so the
                // field's repulsion would only fight a way already known to be free.
                let target = wp[j];
                let d = self.damp((target - q).normalize_or(DVec2::X));
                return Some(match self.w.safe_direction(q, d, delta, known) {
                    Some(dir) => Decision::Move { dir, delta },
                    None => Decision::Stop(Outcome::Stalled),
                });
            }
            if !self.replan(q, step_no, events) {
                return None;
            }
        }
        None
    }
}
