//! Ours: the extended local planning loop behind the `robust` and `guided` planners and every
//! combination of the ingredients beyond the paper ([`Improvements`] `bounded`, `walls`,
//! `damping`, `inflate`, `sensing`, `tangent`, `follow`, `waypoints`).
//!
//! - [`plan_extended`]: one run; with every ingredient of ours off the caller runs the paper's
//!   [`apf::plan_in`](crate::planners::apf::plan_in) instead, so the faithful planners never
//!   pass through here.
//! - [`effective_margin`]: the safety margin actually kept (never more than start and goal
//!   allow).
//!
//! One step (DESIGN.md's simulation loop): the vehicle senses the discs within
//! `sensing_radius` (`sensing`), inflated by the margin (`inflate`); the policy picks a target
//! (goal; the farthest visible waypoint of the global shortest path, `waypoints`; the best
//! tangent point when a sensed disc blocks the way, `tangent`), the field gives a direction
//! (Eq. 2 toward the target plus repulsion of the paper's or the bounded form, plus walls), the
//! direction is damped (`damping`) and made safe (`inflate`: a step that would enter an inflated
//! disc or leave the bounds turns along the nearest free tangent), and the step is Eq. (11) or
//! fixed. A local minimum (no progress of the TangentBug heuristic for `trap_window` steps, or
//! Eq. 9) starts boundary following (`follow`) or a sub-goal (`subgoal`).
//!
//! What it builds on: TangentBug (Kamon, Rivlin & Rimon 1998) for the tangent heading and the
//! leave rule, Bug2 (Lumelsky & Stepanov 1987) for completeness by boundary following, Ge & Cui
//! (2000) for the goal-distance factor, the paper's section 5.1-5.2 for inflation and global
//! guidance.

use glam::DVec2;

use crate::field::FieldKind;
use crate::geometry::{
    distance_point_circle, gradient_point_circle, segment_circle_entry, segment_enters, Bounds,
    Obstacle,
};
use crate::params::{Improvements, Params};
use crate::planners::apf::{place_subgoal, unit_direction};
use crate::planners::memory::{cell_size, Grid};
use crate::sim::{
    simulate, Decision, Event, FollowEndReason, Hand, Outcome, PlanResult, Policy, ReleaseReason,
    Side, Static,
};
use crate::spatial::ObstacleSet;

/// Largest turn (radians) between consecutive headings before `damping` averages them.
const DAMPING_ANGLE: f64 = std::f64::consts::FRAC_PI_3;
/// A step may end this far (m) inside an inflated disc's surface: rounding, not an entry.
const SURFACE_TOL: f64 = 1e-9;

/// The margin the `inflate` ingredient keeps: `safety_margin`, reduced to 90 % of the start's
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

struct World<'a> {
    goal: DVec2,
    bounds: Bounds,
    params: &'a Params,
    imp: Improvements,
    discs: Vec<Obstacle>,
    /// The inflated discs indexed for the field (reach rho0).
    field: ObstacleSet,
    /// The inflated discs indexed for sensing (reach sensing_radius).
    sense: Option<ObstacleSet>,
    kind: FieldKind,
}

impl World<'_> {
    /// Indices of the discs known at `q`.
    fn sensed(&self, q: DVec2) -> Vec<usize> {
        match &self.sense {
            Some(set) => {
                let r = self.params.sensing_radius;
                // A grid cell lists each disc once, in ascending order.
                set.candidate_indices(q)
                    .filter(|&i| distance_point_circle(q, &self.discs[i]) <= r)
                    .collect()
            }
            None => (0..self.discs.len()).collect(),
        }
    }

    /// First entry (distance along the segment, disc) of `a`-`b` into a known disc.
    fn first_hit(&self, a: DVec2, b: DVec2, known: &[usize]) -> Option<(f64, usize)> {
        let mut best: Option<(f64, usize)> = None;
        for &i in known {
            let o = &self.discs[i];
            let hit = if o.is_disc() {
                // A point obstacle can only be touched, never entered.
                if o.radius == 0.0 {
                    continue;
                }
                let shrunk = o.grown((o.radius - SURFACE_TOL).max(0.0) - o.radius);
                segment_circle_entry(a, b, &shrunk)
            } else {
                // A shape (ours, issue 34): touching is allowed, entering is a hit.
                segment_enters(a, b, o, SURFACE_TOL)
                    .then(|| segment_circle_entry(a, b, o).unwrap_or(0.0))
            };
            if let Some(s) = hit {
                if best.map_or(true, |(t, _)| s < t) {
                    best = Some((s, i));
                }
            }
        }
        best
    }

    fn segment_ok(&self, a: DVec2, b: DVec2, known: &[usize]) -> bool {
        (!self.imp.walls || self.bounds.contains(b)) && self.first_hit(a, b, known).is_none()
    }

    /// Surface distance to the nearest known disc.
    fn nearest(&self, q: DVec2, known: &[usize]) -> f64 {
        known
            .iter()
            .map(|&i| distance_point_circle(q, &self.discs[i]))
            .fold(f64::INFINITY, f64::min)
    }

    /// The resultant force toward `target`: Eq. (2) (scaled by the distance to the *goal* when
    /// the target is an intermediate point, so attraction does not fade before the goal), the
    /// repulsion of the known discs within rho0, and the walls.
    fn force(&self, q: DVec2, target: DVec2, known: &[usize]) -> DVec2 {
        let p = self.params;
        let to_target = target - q;
        let attraction = if target == self.goal {
            to_target * p.k_att
        } else {
            to_target.normalize_or_zero() * (p.k_att * (self.goal - q).length())
        };
        let mut f = attraction;
        let mut repulsion = DVec2::ZERO;
        let sliding = self.imp.sliding;
        // Sliding: with a clear line of sight to the target there is nothing to avoid (the
        // inflated discs already hold the margin), so the field is the attraction alone.
        if sliding && self.segment_ok(q, target, known) {
            return f;
        }
        let within =
            |o: &Obstacle| !self.imp.sensing || distance_point_circle(q, o) <= p.sensing_radius;
        for o in self.field.candidates(q) {
            if !within(o) {
                continue;
            }
            let push = match self.kind {
                FieldKind::Traditional => {
                    crate::field::repulsive_force_traditional(q, o, p.k_rep, p.rho0)
                }
                FieldKind::Improved => {
                    let (a, b) = crate::field::repulsive_force_improved(
                        q, o, self.goal, p.k_rep, p.rho0, p.n,
                    );
                    a + b
                }
                FieldKind::Bounded => {
                    let (a, b) = crate::field::repulsive_force_bounded(q, o, self.goal, p);
                    a + b
                }
            };
            repulsion += push;
        }
        if sliding {
            // The summed push may cancel at most the part of the attraction that heads into it
            // (pushes from both sides of a gap cancel first, so a free gap stays passable).
            let push = repulsion.length();
            if push > 0.0 {
                let n = repulsion / push;
                let approach = -f.dot(n);
                if approach > 0.0 {
                    f += n * push.min(approach);
                }
            }
        } else {
            f += repulsion;
        }
        f
    }

    /// Unit directions from `q` along the two tangents of disc `i`: `(disc on the right, disc
    /// on the left)`, with the tangent lengths. On or inside the surface: the two directions
    /// along it.
    fn tangent_dirs(&self, q: DVec2, i: usize) -> [(DVec2, f64); 2] {
        let o = &self.discs[i];
        if !o.is_disc() {
            return shape_tangents(q, o);
        }
        let v = o.center - q;
        let d = v.length();
        if d == 0.0 {
            return [(DVec2::X, 0.0), (-DVec2::X, 0.0)];
        }
        let u = v / d;
        if d <= o.radius {
            let perp = DVec2::new(-u.y, u.x);
            return [(perp, 0.0), (-perp, 0.0)];
        }
        // u rotated by +-beta with sin(beta) = r / d, without trigonometry.
        let (sin, cos) = (o.radius / d, (1.0 - (o.radius / d).powi(2)).max(0.0).sqrt());
        let perp = DVec2::new(-u.y, u.x);
        let len = (d * d - o.radius * o.radius).max(0.0).sqrt();
        [(u * cos + perp * sin, len), (u * cos - perp * sin, len)]
    }

    /// TangentBug's motion-to-goal target: the goal when the way to it is free within sensing
    /// range, else the visible tangent point with the least `|q - T| + |T - goal|`, with the
    /// disc and the hand it keeps the disc on.
    fn tangent_target(
        &self,
        q: DVec2,
        target: DVec2,
        known: &[usize],
    ) -> (DVec2, Option<(usize, Hand)>) {
        let reach = if self.imp.sensing {
            self.params.sensing_radius
        } else {
            f64::INFINITY
        };
        let to = target - q;
        let dist = to.length();
        let probe = if dist > reach {
            q + to / dist * reach
        } else {
            target
        };
        let Some((_, blocker)) = self.first_hit(q, probe, known) else {
            return (target, None);
        };
        // First the silhouette of the blob that blocks the way (a disc beside the vehicle
        // offers a tangent point a step away that looks cheapest and leads nowhere); any
        // known disc only when no end of that blob is usable.
        let blob = self.blobs(known);
        let blocking = known.iter().position(|&x| x == blocker).map(|p| blob[p]);
        let found = self.best_tangent(q, target, known, &blob, blocking, reach);
        if found.is_some() || blocking.is_none() {
            return found.unwrap_or((target, None));
        }
        self.best_tangent(q, target, known, &blob, None, reach)
            .unwrap_or((target, None))
    }

    /// The best usable tangent point (by the TangentBug heuristic) among the known discs, or
    /// only those of blob `only` when given.
    fn best_tangent(
        &self,
        q: DVec2,
        target: DVec2,
        known: &[usize],
        blob: &[usize],
        only: Option<usize>,
        reach: f64,
    ) -> Option<(DVec2, Option<(usize, Hand)>)> {
        // Candidates by heuristic first; the first that passes the (costlier) visibility and
        // pocket tests is the best one, so most candidates are never tested.
        let mut cands: Vec<(f64, usize, usize, DVec2, f64)> = Vec::with_capacity(2 * known.len());
        for (bi, &i) in known.iter().enumerate() {
            let point = self.discs[i].is_disc() && self.discs[i].radius == 0.0;
            if point || only.is_some_and(|b| blob[bi] != b) {
                continue;
            }
            for (k, (dir, len)) in self.tangent_dirs(q, i).into_iter().enumerate() {
                let t = q + dir * len.max(self.params.step_min);
                cands.push((len + (target - t).length(), bi, k, dir, len));
            }
        }
        cands.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, bi, k, dir, len) in cands {
            let i = known[bi];
            let t = q + dir * len.max(self.params.step_min);
            if !self.bounds.contains(t) {
                continue;
            }
            if self
                .first_hit(q, t, known)
                .is_some_and(|(s, j)| j != i || s < len - 1e-6)
            {
                continue;
            }
            // Only an end of a blob's silhouette is a way around: when the ray past T runs
            // into a disc of the same blob (overlapping discs), T is the mouth of a pocket.
            let beyond = t + dir * (2.0 * reach.min(1e3).max(self.params.rho0));
            if let Some((_, j)) = self.first_hit(t + dir * 1e-9, beyond, known) {
                let bj = known.iter().position(|&x| x == j).map(|p| blob[p]);
                if bj == Some(blob[bi]) {
                    continue;
                }
            }
            let hand = if k == 0 { Hand::Right } else { Hand::Left };
            return Some((t, Some((i, hand))));
        }
        None
    }

    /// Connected groups of overlapping known discs: `blob[k]` labels `known[k]`.
    fn blobs(&self, known: &[usize]) -> Vec<usize> {
        let mut label: Vec<usize> = (0..known.len()).collect();
        fn root(label: &mut [usize], mut a: usize) -> usize {
            while label[a] != a {
                label[a] = label[label[a]];
                a = label[a];
            }
            a
        }
        for a in 0..known.len() {
            for b in a + 1..known.len() {
                let (p, r) = (&self.discs[known[a]], &self.discs[known[b]]);
                if overlapping(p, r) {
                    let (ra, rb) = (root(&mut label, a), root(&mut label, b));
                    label[ra.max(rb)] = ra.min(rb);
                }
            }
        }
        (0..known.len()).map(|a| root(&mut label, a)).collect()
    }

    /// A free direction near `want` for a step of `delta`: `want` itself, else the tangents of
    /// the discs close by and the directions along the walls, the one closest to `want`.
    fn safe_direction(&self, q: DVec2, want: DVec2, delta: f64, known: &[usize]) -> Option<DVec2> {
        if self.segment_ok(q, q + want * delta, known) {
            return Some(want);
        }
        let mut options: Vec<DVec2> = Vec::new();
        for &i in known {
            if distance_point_circle(q, &self.discs[i]) <= 2.0 * delta {
                for (d, _) in self.tangent_dirs(q, i) {
                    options.push(d);
                }
            }
        }
        for n in wall_normals(q, &self.bounds, delta) {
            options.push(DVec2::new(-n.y, n.x));
            options.push(DVec2::new(n.y, -n.x));
        }
        options.sort_by(|a, b| b.dot(want).total_cmp(&a.dot(want)));
        options
            .into_iter()
            .filter(|d| d.dot(want) > -0.999)
            .find(|&d| self.segment_ok(q, q + d * delta, known))
    }

    /// The boundary-following direction keeping the obstacle on `hand`, switching to whatever
    /// disc or wall blocks the way; returns the direction and what is followed now.
    fn follow_direction(
        &self,
        q: DVec2,
        mut disc: Option<usize>,
        mut wall: Option<DVec2>,
        hand: Hand,
        delta: f64,
        known: &[usize],
    ) -> Option<(DVec2, Option<usize>, Option<DVec2>)> {
        for _ in 0..8 {
            let dir = if let Some(n) = wall {
                along_wall(n, hand)
            } else if let Some(i) = disc.filter(|&i| !self.discs[i].is_disc()) {
                // Along a shape's outline (ours, issue 34): the level set's direction, turned
                // away from the outline until the step is free (a concave corner ahead).
                let (dir, free) = self.along_shape(q, i, hand, delta, known);
                if free {
                    return Some((dir, disc, wall));
                }
                dir
            } else if let Some(i) = disc {
                let [right, left] = self.tangent_dirs(q, i);
                match hand {
                    Hand::Right => right.0,
                    Hand::Left => left.0,
                }
            } else {
                // Nothing to follow but the bounds (a local minimum against a wall).
                wall = Some(wall_normals(q, &self.bounds, delta).into_iter().next()?);
                continue;
            };
            let b = q + dir * delta;
            if let Some((_, j)) = self.first_hit(q, b, known) {
                if disc == Some(j) {
                    // Rounding at the followed surface: a slightly shorter step is free.
                    return Some((dir, disc, wall));
                }
                disc = Some(j);
                wall = None;
                continue;
            }
            if self.imp.walls && !self.bounds.contains(b) {
                let n = wall_normals(b, &self.bounds, 0.0)
                    .into_iter()
                    .find(|n| Some(*n) != wall);
                match n {
                    Some(n) => {
                        wall = Some(n);
                        continue;
                    }
                    None => return None,
                }
            }
            // Back from a wall to the disc the wall ran into, when the disc is near again.
            if wall.is_some() {
                if let Some(i) = disc {
                    if distance_point_circle(q, &self.discs[i]) > 2.0 * delta {
                        disc = None;
                    }
                }
            }
            return Some((dir, disc, wall));
        }
        None
    }

    /// The direction along shape `i`'s outline at `q` keeping it on `hand` (the level set of its
    /// distance), turned outward by up to 90 degrees until a step of `delta` is free of it;
    /// whether that step is free of every known obstacle.
    fn along_shape(
        &self,
        q: DVec2,
        i: usize,
        hand: Hand,
        delta: f64,
        known: &[usize],
    ) -> (DVec2, bool) {
        let o = &self.discs[i];
        let mut g = gradient_point_circle(q, o);
        if g == DVec2::ZERO {
            g = (q - o.nearest_point(q)).normalize_or(DVec2::X);
        }
        let along = match hand {
            Hand::Right => DVec2::new(g.y, -g.x),
            Hand::Left => DVec2::new(-g.y, g.x),
        };
        for k in 0..=8 {
            let a = f64::from(k) * std::f64::consts::FRAC_PI_2 / 8.0;
            let dir = along * a.cos() + g * a.sin();
            let b = q + dir * delta;
            if !segment_enters(q, b, o, SURFACE_TOL) {
                return (dir, self.first_hit(q, b, known).is_none());
            }
        }
        (g, false)
    }

    /// How close to the goal a free ray from `q` gets (TangentBug's `d_reach`).
    fn d_reach(&self, q: DVec2, known: &[usize]) -> f64 {
        let to = self.goal - q;
        let dist = to.length();
        let mut free = dist;
        if self.imp.sensing {
            free = free.min(self.params.sensing_radius);
        }
        if dist > 0.0 {
            let end = q + to / dist * free;
            if let Some((s, _)) = self.first_hit(q, end, known) {
                free = free.min(s);
            }
        }
        dist - free
    }
}

/// Whether two obstacles overlap (a blob): for discs, centres closer than the radii's sum.
fn overlapping(p: &Obstacle, r: &Obstacle) -> bool {
    if p.is_disc() && r.is_disc() {
        return (p.center - r.center).length() < p.radius + r.radius;
    }
    let ((plo, phi), (rlo, rhi)) = (p.bbox(), r.bbox());
    if plo.x > rhi.x || plo.y > rhi.y || rlo.x > phi.x || rlo.y > phi.y {
        return false;
    }
    let (shape, other) = if p.is_disc() { (r, p) } else { (p, r) };
    let Some(s) = shape.shape.as_deref() else {
        return false;
    };
    match &other.shape {
        None => distance_point_circle(other.center, shape) < other.radius,
        Some(t) => {
            t.edges().iter().any(|(a, b)| {
                let (a, b) = (
                    other.center + *a - shape.center,
                    other.center + *b - shape.center,
                );
                s.segment_distance(a, b) < shape.radius + other.radius
            }) || t
                .edges()
                .first()
                .is_some_and(|e| s.contains(other.center + e.0 - shape.center))
        }
    }
}

/// The two tangent directions from `q` to a shape grown by its radius `(shape on the right,
/// shape on the left)` with the distances to the tangent points: the extreme directions of
/// its corners (each widened by the radius) seen from `q`. When the shape surrounds `q` by
/// half a turn or more (a pocket, a room around it) or `q` is on it, the two directions
/// along its outline.
fn shape_tangents(q: DVec2, o: &Obstacle) -> [(DVec2, f64); 2] {
    let along = || {
        let g = gradient_point_circle(q, o);
        let g = if g == DVec2::ZERO { DVec2::X } else { g };
        [(DVec2::new(g.y, -g.x), 0.0), (DVec2::new(-g.y, g.x), 0.0)]
    };
    let Some(s) = &o.shape else {
        return along();
    };
    if distance_point_circle(q, o) <= 0.0 {
        return along();
    }
    let u = (o.nearest_point(q) - q).normalize_or(DVec2::X);
    let perp = DVec2::new(-u.y, u.x);
    // (angle from u, distance to the tangent point) of the most counter-clockwise and the
    // most clockwise corner.
    let (mut ccw, mut cw) = ((f64::NEG_INFINITY, 0.0), (f64::INFINITY, 0.0));
    for (a, _) in s.edges() {
        let v = o.center + *a - q;
        let d = v.length();
        if d <= o.radius {
            return along();
        }
        let angle = v.dot(perp).atan2(v.dot(u));
        let widen = (o.radius / d).asin();
        let len = (d * d - o.radius * o.radius).sqrt();
        if angle + widen > ccw.0 {
            ccw = (angle + widen, len);
        }
        if angle - widen < cw.0 {
            cw = (angle - widen, len);
        }
    }
    if ccw.0 - cw.0 >= std::f64::consts::PI
        || ccw.0.abs().max(cw.0.abs()) >= 0.95 * std::f64::consts::PI
    {
        return along();
    }
    let turn = |a: f64| u * a.cos() + perp * a.sin();
    [(turn(ccw.0), ccw.1), (turn(cw.0), cw.1)]
}

/// Outward normals of the bounds' sides within `reach` of `q` (or beyond them).
fn wall_normals(q: DVec2, b: &Bounds, reach: f64) -> Vec<DVec2> {
    let mut out = Vec::new();
    if q.x - b.min.x <= reach {
        out.push(-DVec2::X);
    }
    if b.max.x - q.x <= reach {
        out.push(DVec2::X);
    }
    if q.y - b.min.y <= reach {
        out.push(-DVec2::Y);
    }
    if b.max.y - q.y <= reach {
        out.push(DVec2::Y);
    }
    out
}

/// The direction along a wall with outward normal `n` that keeps the wall on `hand`.
fn along_wall(n: DVec2, hand: Hand) -> DVec2 {
    match hand {
        Hand::Right => DVec2::new(-n.y, n.x),
        Hand::Left => DVec2::new(n.y, -n.x),
    }
}

/// Run the extended loop from `start` to `goal`. `obstacles` are the scene's true discs
/// (indexed with reach rho0); `guidance` is the polyline the `waypoints` ingredient follows
/// (the shortest path among the inflated discs), ignored when that ingredient is off.
#[must_use]
pub fn plan_extended(
    start: DVec2,
    goal: DVec2,
    bounds: &Bounds,
    obstacles: &ObstacleSet,
    params: &Params,
    imp: Improvements,
    guidance: Option<&[DVec2]>,
) -> PlanResult {
    let clock = web_time::Instant::now();
    let mut policy = Extended::new(start, goal, bounds, obstacles, params, imp, guidance);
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
pub(crate) struct Extended<'a> {
    goal: DVec2,
    bounds: Bounds,
    params: &'a Params,
    imp: Improvements,
    w: World<'a>,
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
    /// Ours (issue 31): plan over the memory from the first step (`guided` without a map: its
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

impl<'a> Extended<'a> {
    /// The policy for one run (see [`plan_extended`] for the arguments).
    pub(crate) fn new(
        start: DVec2,
        goal: DVec2,
        bounds: &Bounds,
        obstacles: &ObstacleSet,
        params: &'a Params,
        imp: Improvements,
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
        let w = World {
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
    /// (issue 31: `guided` through the laser has no map to take waypoints from, so it plans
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

    /// Back to field-driven motion with a fresh local-minimum test (the time-aware layer: a
    /// detour or a wait around a moving disc is no local minimum of the static world).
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
    /// grid's, issue 31), all grown as [`Self::add_discs`] grows them, with one re-index;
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
                let mut d = (target - q).normalize_or(DVec2::X);
                if self.imp.damping {
                    if let Some(p) = self.prev_dir {
                        if d.dot(p) < DAMPING_ANGLE.cos() {
                            d = (d + p).normalize_or(d);
                        }
                    }
                }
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

impl Policy for Extended<'_> {
    fn decide(
        &mut self,
        q: DVec2,
        path: &[DVec2],
        _seen: &ObstacleSet,
        events: &mut Vec<Event>,
    ) -> Decision {
        let (goal, params, imp) = (self.goal, self.params, self.imp);
        let bounds = self.bounds;
        let bounds = &bounds;
        let step_no = path.len() - 1;
        let known = self.w.sensed(q);
        let delta = if imp.adaptive {
            let rho_min = self.w.nearest(q, &known).max(0.0);
            params.step_min + (params.step_max - params.step_min) * (rho_min / params.rho0).min(1.0)
        } else {
            params.step_fixed
        };
        if imp.follow && self.remember(&known) && !self.replan(q, step_no, events) {
            self.mode = Mode::Field;
        }
        if self.memory_first && self.memory.is_none() && !self.memory_off {
            // Without a way yet (or after one ended): plan one over what has been seen.
            let _ = self.replan(q, step_no, events);
        }
        if self.memory.is_some() {
            if let Some(decision) = self.memory_step(q, step_no, delta, &known, events) {
                return decision;
            }
            // The memory found no way (a gap finer than its grid): plain boundary following.
            self.best_h = f64::INFINITY;
            self.since_best = 0;
            self.window_origin = step_no;
        }

        // The target: goal, waypoint or the sub-goal of an self.escape.
        let mut target = goal;
        if let Some(wp) = self.guidance {
            while self.next_wp + 1 < wp.len() && (wp[self.next_wp] - q).length() <= params.step_min
            {
                self.next_wp += 1;
            }
            let mut j = self.next_wp;
            while j + 1 < wp.len()
                && j < self.next_wp + 256
                && self.w.first_hit(q, wp[j + 1], &known).is_none()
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

        let mut follow_start: Option<(Option<usize>, Hand)> = None;
        let dir = match self.mode {
            Mode::Field => {
                let (t, tangent_of) = if imp.tangent {
                    self.w.tangent_target(q, target, &known)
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
                    follow_start = Some(match tangent_of {
                        Some((i, hand)) => (Some(i), hand),
                        None => self.w.choose_follow(q, &known),
                    });
                    None
                } else {
                    if imp.subgoal && !imp.follow && stuck_eq9 {
                        let f = self.w.force(q, target, &known);
                        let (sub, side, blocked) =
                            place_subgoal(q, f, target, bounds, &self.w.field, params, &self.traps);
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
                    let f = self.w.force(q, target_now, &known);
                    match unit_direction(f) {
                        Some(mut d) => {
                            if imp.damping {
                                if let Some(p) = self.prev_dir {
                                    if d.dot(p) < DAMPING_ANGLE.cos() {
                                        d = (d + p).normalize_or(d);
                                    }
                                }
                            }
                            Some(d)
                        }
                        None => {
                            return Decision::Stop(Outcome::Stalled);
                        }
                    }
                }
            }
            Mode::Follow { .. } => None,
        };
        if follow_start.is_some() && !self.memory_off {
            // A minimum near an earlier one: boundary following alone would circle here.
            let recurs = self
                .follow_points
                .iter()
                .any(|p| (*p - q).length() < params.subgoal_distance);
            self.follow_points.push(q);
            if recurs && self.replan(q, step_no, events) {
                if let Some(decision) = self.memory_step(q, step_no, delta, &known, events) {
                    return decision;
                }
            }
        }
        if let Some((disc, hand)) = follow_start {
            let d0 = (q - goal).length();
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
        }

        // A follow longer than the way it stands for (the straight line from its entry to the
        // goal) is circling, say round a disc that almost touches a wall: ask the memory.
        if let (
            None,
            Mode::Follow {
                entry, travelled, ..
            },
        ) = (dir, self.mode)
        {
            let at = events.len();
            if !self.memory_off
                && imp.follow
                && travelled > (entry - goal).length().max(20.0 * params.step_max)
                && self.replan(q, step_no, events)
            {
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
                if let Some(decision) = self.memory_step(q, step_no, delta, &known, events) {
                    return decision;
                }
                return Decision::Again;
            }
        }
        let dir = match (dir, &mut self.mode) {
            (Some(d), _) => {
                if imp.inflate || imp.walls {
                    match self.w.safe_direction(q, d, delta, &known) {
                        Some(d) => d,
                        None => {
                            return Decision::Stop(Outcome::Stalled);
                        }
                    }
                } else {
                    d
                }
            }
            (
                None,
                Mode::Follow {
                    disc,
                    wall,
                    hand,
                    d_followed,
                    entry,
                    entry_heading,
                    travelled,
                    since,
                },
            ) => {
                // d_followed: the closest any point of the followed boundary came to the goal
                // (the vehicle's own distance, and the nearest point of the followed disc).
                let mut here = (q - goal).length();
                if let Some(i) = *disc {
                    let o = &self.w.discs[i];
                    here = here.min(distance_point_circle(goal, o).max(0.0));
                }
                *d_followed = d_followed.min(here);
                // Leave rule (TangentBug): a free ray gets closer than the boundary did.
                if step_no >= *since + params.trap_window
                    && self.w.d_reach(q, &known) < *d_followed - params.step_min
                {
                    events.push(Event::FollowEnd {
                        step: step_no,
                        point: q,
                        reason: FollowEndReason::Left,
                    });
                    self.mode = Mode::Field;
                    self.best_h = f64::INFINITY;
                    self.since_best = 0;
                    self.window_origin = step_no;
                    self.prev_dir = None;
                    return Decision::Again;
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
                    return Decision::Stop(Outcome::Unreachable);
                }
                match self
                    .w
                    .follow_direction(q, *disc, *wall, *hand, delta, &known)
                {
                    Some((d, nd, nw)) => {
                        *disc = nd;
                        *wall = nw;
                        *travelled += delta;
                        if *entry_heading == DVec2::ZERO {
                            *entry_heading = d;
                        }
                        match self.w.safe_direction(q, d, delta, &known) {
                            Some(d) => d,
                            None => {
                                return Decision::Stop(Outcome::Stalled);
                            }
                        }
                    }
                    None => {
                        return Decision::Stop(Outcome::Stalled);
                    }
                }
            }
            (None, Mode::Field) => {
                return Decision::Stop(Outcome::Stalled);
            }
        };

        Decision::Move { dir, delta }
    }

    #[inline]
    fn moved(&mut self, dir: DVec2) {
        self.prev_dir = Some(dir);
    }
}

impl World<'_> {
    /// Which disc and hand to follow at a local minimum without a tangent target: the nearest
    /// known disc, on the hand whose tangent points closer to the goal.
    fn choose_follow(&self, q: DVec2, known: &[usize]) -> (Option<usize>, Hand) {
        let nearest = known.iter().copied().min_by(|&a, &b| {
            distance_point_circle(q, &self.discs[a])
                .total_cmp(&distance_point_circle(q, &self.discs[b]))
        });
        let Some(i) = nearest else {
            return (None, Hand::Right);
        };
        let to_goal = (self.goal - q).normalize_or_zero();
        let [right, left] = self.tangent_dirs(q, i);
        let hand = if left.0.dot(to_goal) > right.0.dot(to_goal) {
            Hand::Left
        } else {
            Hand::Right
        };
        (Some(i), hand)
    }
}
