//! What `robust` knows around the vehicle and the geometry it steers by: the discs it senses,
//! the first disc a segment hits, the field it follows, the tangents of what blocks it, the
//! direction along a boundary or a wall, and the safe step.

use glam::DVec2;

use crate::field::FieldKind;
use crate::geometry::{
    distance_point_circle, gradient_point_circle, segment_circle_entry, segment_enters, Bounds,
    Obstacle,
};
use crate::params::{Params, Toggles};
use crate::sim::Hand;
use crate::spatial::ObstacleSet;

/// A step may end this far (m) inside an inflated disc's surface: rounding, not an entry.
const SURFACE_TOL: f64 = 1e-9;

pub(super) struct Surroundings<'a> {
    pub(super) goal: DVec2,
    pub(super) bounds: Bounds,
    pub(super) params: &'a Params,
    pub(super) imp: Toggles,
    pub(super) discs: Vec<Obstacle>,
    /// The inflated discs indexed for the field (reach rho0).
    pub(super) field: ObstacleSet,
    /// The inflated discs indexed for sensing (reach sensing_radius).
    pub(super) sense: Option<ObstacleSet>,
    pub(super) kind: FieldKind,
}

impl Surroundings<'_> {
    /// Indices of the discs known at `q`.
    pub(super) fn sensed(&self, q: DVec2) -> Vec<usize> {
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
    pub(super) fn first_hit(&self, a: DVec2, b: DVec2, known: &[usize]) -> Option<(f64, usize)> {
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
                // A shape (ours): touching is allowed, entering is a hit.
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

    pub(super) fn segment_ok(&self, a: DVec2, b: DVec2, known: &[usize]) -> bool {
        (!self.imp.walls || self.bounds.contains(b)) && self.first_hit(a, b, known).is_none()
    }

    /// Surface distance to the nearest known disc.
    pub(super) fn nearest(&self, q: DVec2, known: &[usize]) -> f64 {
        known
            .iter()
            .map(|&i| distance_point_circle(q, &self.discs[i]))
            .fold(f64::INFINITY, f64::min)
    }

    /// The resultant force toward `target`: Eq. (2) (scaled by the distance to the *goal* when
    /// the target is an intermediate point, so attraction does not fade before the goal), the
    /// repulsion of the known discs within rho0, and the walls.
    pub(super) fn force(&self, q: DVec2, target: DVec2, known: &[usize]) -> DVec2 {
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
    pub(super) fn tangent_dirs(&self, q: DVec2, i: usize) -> [(DVec2, f64); 2] {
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
    pub(super) fn tangent_target(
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
    pub(super) fn best_tangent(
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
    pub(super) fn blobs(&self, known: &[usize]) -> Vec<usize> {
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
    pub(super) fn safe_direction(
        &self,
        q: DVec2,
        want: DVec2,
        delta: f64,
        known: &[usize],
    ) -> Option<DVec2> {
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
    pub(super) fn follow_direction(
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
                // Along a shape's outline (ours): the level set's direction, turned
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
    pub(super) fn along_shape(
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
    pub(super) fn d_reach(&self, q: DVec2, known: &[usize]) -> f64 {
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

impl Surroundings<'_> {
    /// Which disc and hand to follow at a local minimum without a tangent target: the nearest
    /// known disc, on the hand whose tangent points closer to the goal.
    pub(super) fn choose_follow(&self, q: DVec2, known: &[usize]) -> (Option<usize>, Hand) {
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
