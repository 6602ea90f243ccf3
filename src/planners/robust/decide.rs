//! One decision of the extended loop, as named steps: the step size (Eq. 11), the memory's
//! way, the target, field-driven motion (the tangent heading, the local-minimum test, the
//! paper's sub-goal), starting and ending boundary following, one step along a boundary, and
//! the safe step.

use glam::DVec2;

use super::{Mode, RobustPolicy};
use crate::geometry::distance_point_circle;
use crate::planners::apf::{place_subgoal, unit_direction};
use crate::sim::{Decision, Event, FollowEndReason, Hand, Outcome, Policy, ReleaseReason};
use crate::spatial::ObstacleSet;

/// What field-driven motion decided at one step.
enum FieldStep {
    /// Head this way (a unit vector, damped).
    Go(DVec2),
    /// A local minimum: follow this disc's boundary (or the nearest wall's) on this hand.
    Follow(Option<usize>, Hand),
    /// The field vanished.
    Stalled,
}

/// The steps of one decision, in the order [`Policy::decide`] takes them.
impl RobustPolicy<'_> {
    /// Eq. 11 over the sensed discs (or the fixed step when `adaptive` is off).
    fn step_size(&self, q: DVec2, known: &[usize]) -> f64 {
        let params = self.params;
        if self.imp.adaptive {
            let rho_min = self.w.nearest(q, known).max(0.0);
            params.step_min + (params.step_max - params.step_min) * (rho_min / params.rho0).min(1.0)
        } else {
            params.step_fixed
        }
    }

    /// The memory first: new discs sensed since the last plan over it replan the way, and a
    /// way being followed decides the step. `None`: no way (or none found), go on locally.
    fn memory_decision(
        &mut self,
        q: DVec2,
        step_no: usize,
        delta: f64,
        known: &[usize],
        events: &mut Vec<Event>,
    ) -> Option<Decision> {
        if self.imp.follow && self.remember(known) && !self.replan(q, step_no, events) {
            self.mode = Mode::Field;
        }
        if self.memory_first && self.memory.is_none() && !self.memory_off {
            // Without a way yet (or after one ended): plan one over what has been seen.
            let _ = self.replan(q, step_no, events);
        }
        if self.memory.is_some() {
            if let Some(decision) = self.memory_step(q, step_no, delta, known, events) {
                return Some(decision);
            }
            // The memory found no way (a gap finer than its grid): plain boundary following.
            self.best_h = f64::INFINITY;
            self.since_best = 0;
            self.window_origin = step_no;
        }
        None
    }

    /// The target: the goal, the farthest visible waypoint of the guidance, or the sub-goal of
    /// an escape (released here once reached, left behind or timed out).
    fn target(
        &mut self,
        q: DVec2,
        step_no: usize,
        known: &[usize],
        events: &mut Vec<Event>,
    ) -> DVec2 {
        let params = self.params;
        let mut target = self.goal;
        if let Some(wp) = self.guidance {
            while self.next_wp + 1 < wp.len() && (wp[self.next_wp] - q).length() <= params.step_min
            {
                self.next_wp += 1;
            }
            let mut j = self.next_wp;
            while j + 1 < wp.len()
                && j < self.next_wp + 256
                && self.w.first_hit(q, wp[j + 1], known).is_none()
            {
                j += 1;
            }
            self.next_wp = j;
            target = wp[j];
        }
        if let Some((sub, trap_point, since)) = self.escape {
            let reason = if (q - sub).length() <= params.goal_tolerance {
                Some(ReleaseReason::SubgoalReached)
            } else if (q - trap_point).length() >= params.subgoal_distance {
                Some(ReleaseReason::LeftTrapRegion)
            } else if step_no - since >= params.max_escape_steps {
                Some(ReleaseReason::EscapeTimeout)
            } else {
                None
            };
            match reason {
                Some(reason) => {
                    events.push(Event::Release {
                        step: step_no,
                        point: q,
                        reason,
                    });
                    self.escape = None;
                    self.window_origin = step_no;
                }
                None => target = sub,
            }
        }
        target
    }

    /// Field-driven motion toward `target`: the tangent heading, the local-minimum test (which
    /// starts boundary following when `follow` is on) or the paper's trap rule and sub-goal
    /// (Eq. 9-10), then the field's direction.
    fn field_direction(
        &mut self,
        q: DVec2,
        path: &[DVec2],
        target: DVec2,
        known: &[usize],
        events: &mut Vec<Event>,
    ) -> FieldStep {
        let (goal, params, imp) = (self.goal, self.params, self.imp);
        let step_no = path.len() - 1;
        let (t, tangent_of) = if imp.tangent {
            self.w.tangent_target(q, target, known)
        } else {
            (target, None)
        };
        let h = (t - q).length() + (goal - t).length();
        if h < self.best_h - 1e-9 {
            self.best_h = h;
            self.since_best = 0;
        } else {
            self.since_best += 1;
        }
        let k = params.trap_window;
        let stuck_eq9 = step_no >= self.window_origin + k
            && (q - path[step_no - k]).length() < params.trap_threshold;
        if imp.follow && (self.since_best >= k || stuck_eq9) {
            let (disc, hand) = match tangent_of {
                Some((i, hand)) => (Some(i), hand),
                None => self.w.choose_follow(q, known),
            };
            return FieldStep::Follow(disc, hand);
        }
        if imp.subgoal && !imp.follow && stuck_eq9 {
            let f = self.w.force(q, target, known);
            let bounds = self.bounds;
            let (sub, side, blocked) =
                place_subgoal(q, f, target, &bounds, &self.w.field, params, &self.traps);
            self.traps.push((q, side));
            if self.escape.is_some() {
                events.push(Event::Release {
                    step: step_no,
                    point: q,
                    reason: ReleaseReason::Retrapped,
                });
            }
            self.escape = Some((sub, q, step_no));
            events.push(Event::Trap {
                step: step_no,
                point: q,
                subgoal: sub,
                side,
                blocked,
                escape: true,
            });
            self.window_origin = step_no;
        }
        let target_now = self.escape.map_or(t, |(sub, ..)| sub);
        match unit_direction(self.w.force(q, target_now, known)) {
            Some(d) => FieldStep::Go(self.damp(d)),
            None => FieldStep::Stalled,
        }
    }

    /// A local minimum: near an earlier one the memory plans a way (boundary following alone
    /// would circle here); otherwise boundary following starts. `Some`: the memory's step.
    #[allow(clippy::too_many_arguments)]
    fn start_following(
        &mut self,
        q: DVec2,
        step_no: usize,
        delta: f64,
        (disc, hand): (Option<usize>, Hand),
        known: &[usize],
        events: &mut Vec<Event>,
    ) -> Option<Decision> {
        if !self.memory_off {
            let recurs = self
                .follow_points
                .iter()
                .any(|p| (*p - q).length() < self.params.subgoal_distance);
            self.follow_points.push(q);
            if recurs && self.replan(q, step_no, events) {
                if let Some(decision) = self.memory_step(q, step_no, delta, known, events) {
                    return Some(decision);
                }
            }
        }
        let d0 = (q - self.goal).length();
        events.push(Event::FollowStart {
            step: step_no,
            point: q,
            side: hand,
            goal_distance: d0,
        });
        self.mode = Mode::Follow {
            disc,
            wall: None,
            hand,
            d_followed: d0,
            entry: q,
            entry_heading: self.prev_dir.unwrap_or(DVec2::ZERO),
            travelled: 0.0,
            since: step_no,
        };
        None
    }

    /// A follow longer than the way it stands for (the straight line from its entry to the
    /// goal) is circling, say round a disc that almost touches a wall: the memory plans a way.
    /// `Some`: the decision once it has one.
    fn end_long_follow(
        &mut self,
        q: DVec2,
        step_no: usize,
        delta: f64,
        known: &[usize],
        events: &mut Vec<Event>,
    ) -> Option<Decision> {
        let Mode::Follow {
            entry, travelled, ..
        } = self.mode
        else {
            return None;
        };
        let at = events.len();
        if self.memory_off
            || !self.imp.follow
            || travelled
                <= (entry - self.goal)
                    .length()
                    .max(20.0 * self.params.step_max)
            || !self.replan(q, step_no, events)
        {
            return None;
        }
        events.insert(
            at,
            Event::FollowEnd {
                step: step_no,
                point: q,
                reason: FollowEndReason::Replanned,
            },
        );
        self.mode = Mode::Field;
        self.prev_dir = None;
        Some(
            self.memory_step(q, step_no, delta, known, events)
                .unwrap_or(Decision::Again),
        )
    }

    /// One step of boundary following: the leave rule (TangentBug), the closed loop (the goal
    /// cannot be reached), else the direction along the boundary, made safe. `Err`: the
    /// decision instead of a step.
    fn follow_step(
        &mut self,
        q: DVec2,
        step_no: usize,
        delta: f64,
        known: &[usize],
        events: &mut Vec<Event>,
    ) -> Result<DVec2, Decision> {
        let (goal, params) = (self.goal, self.params);
        let Mode::Follow {
            disc,
            wall,
            hand,
            d_followed,
            entry,
            entry_heading,
            travelled,
            since,
        } = &mut self.mode
        else {
            return Err(Decision::Stop(Outcome::Stalled));
        };
        // d_followed: the closest any point of the followed boundary came to the goal (the
        // vehicle's own distance, and the nearest point of the followed disc).
        let mut here = (q - goal).length();
        if let Some(i) = *disc {
            let o = &self.w.discs[i];
            here = here.min(distance_point_circle(goal, o).max(0.0));
        }
        *d_followed = d_followed.min(here);
        // Leave rule (TangentBug): a free ray gets closer than the boundary did.
        if step_no >= *since + params.trap_window
            && self.w.d_reach(q, known) < *d_followed - params.step_min
        {
            events.push(Event::FollowEnd {
                step: step_no,
                point: q,
                reason: FollowEndReason::Left,
            });
            self.unstick(step_no);
            return Err(Decision::Again);
        }
        // A closed loop: back at the entry, heading the same way.
        if *travelled > 20.0 * params.step_max
            && (q - *entry).length() < params.step_max
            && self.prev_dir.is_some_and(|p| p.dot(*entry_heading) > 0.5)
        {
            events.push(Event::FollowEnd {
                step: step_no,
                point: q,
                reason: FollowEndReason::Loop,
            });
            return Err(Decision::Stop(Outcome::Unreachable));
        }
        let (d, nd, nw) = self
            .w
            .follow_direction(q, *disc, *wall, *hand, delta, known)
            .ok_or(Decision::Stop(Outcome::Stalled))?;
        *disc = nd;
        *wall = nw;
        *travelled += delta;
        if *entry_heading == DVec2::ZERO {
            *entry_heading = d;
        }
        self.w
            .safe_direction(q, d, delta, known)
            .ok_or(Decision::Stop(Outcome::Stalled))
    }
}

impl Policy for RobustPolicy<'_> {
    fn decide(
        &mut self,
        q: DVec2,
        path: &[DVec2],
        _seen: &ObstacleSet,
        events: &mut Vec<Event>,
    ) -> Decision {
        let step_no = path.len() - 1;
        let known = self.w.sensed(q);
        let delta = self.step_size(q, &known);
        if let Some(decision) = self.memory_decision(q, step_no, delta, &known, events) {
            return decision;
        }
        let target = self.target(q, step_no, &known, events);
        let dir = match self.mode {
            Mode::Field => match self.field_direction(q, path, target, &known, events) {
                FieldStep::Go(d) => Some(d),
                FieldStep::Stalled => return Decision::Stop(Outcome::Stalled),
                FieldStep::Follow(disc, hand) => {
                    let start = (disc, hand);
                    if let Some(d) = self.start_following(q, step_no, delta, start, &known, events)
                    {
                        return d;
                    }
                    None
                }
            },
            Mode::Follow { .. } => None,
        };
        let dir = match dir {
            Some(d) if self.imp.inflate || self.imp.walls => {
                match self.w.safe_direction(q, d, delta, &known) {
                    Some(d) => d,
                    None => return Decision::Stop(Outcome::Stalled),
                }
            }
            Some(d) => d,
            None => {
                if let Some(decision) = self.end_long_follow(q, step_no, delta, &known, events) {
                    return decision;
                }
                match self.follow_step(q, step_no, delta, &known, events) {
                    Ok(d) => d,
                    Err(decision) => return decision,
                }
            }
        };
        Decision::Move { dir, delta }
    }

    #[inline]
    fn moved(&mut self, dir: DVec2) {
        self.prev_dir = Some(dir);
    }
}
