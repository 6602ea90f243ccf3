//! The potential field: attractive, traditional repulsive and improved repulsive terms.
//!
//! - [`attractive_force`] / [`attractive_potential`]: Eq. (2) / Eq. (1).
//! - [`repulsive_force_traditional`] / [`repulsive_potential_traditional`]: Eq. (4) / Eq. (3).
//! - [`repulsive_force_improved`] / [`repulsive_potential_improved`]: Eqs. (7)-(8) / Eq. (5).
//! - [`repulsive_force_bounded`] / [`repulsive_potential_bounded`]: ours, the same with the
//!   bounded factor `rho_g^n / (d^n + rho_g^n)`.
//! - [`force_breakdown`]: every term at one point, summed over obstacles (the page's readout).
//! - [`potential`]: the total potential U at one point (the page's heat map).
//! - Grids of the field (the heat map) are sampled in [`crate::raster`] (`sample_field`).
//!
//! Reading (DESIGN.md section 2): an obstacle acts only while its surface distance rho
//! satisfies `0 < rho <= rho0`; `target` (goal or sub-goal) replaces `q_goal` in the attractive
//! term and in the distance factor rho_g^n.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::geometry::{
    distance_point_circle, gradient_point_circle, shape_distance_gradient, Obstacle,
};
use crate::params::Params;
use crate::spatial::ObstacleSet;

/// Which repulsive field is in use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FieldKind {
    /// Eq. (3)-(4).
    Traditional,
    /// Eq. (5)-(8), goal-distance weighted.
    Improved,
    /// Ours: Eq. (5)-(8) with the bounded factor `rho_g^n / (d^n + rho_g^n)`, d = `factor_distance`.
    Bounded,
}

impl FieldKind {
    /// The field selected by the `field` improvement toggle.
    #[must_use]
    pub fn from_toggle(improved: bool) -> Self {
        if improved {
            Self::Improved
        } else {
            Self::Traditional
        }
    }
}

/// `x^p`, exact repeated multiplication for whole `p` so native and wasm agree to the bit
/// (libm `powf` implementations differ in the last place).
#[must_use]
#[inline]
fn pow(x: f64, p: f64) -> f64 {
    if p.fract() == 0.0 && (0.0..=64.0).contains(&p) {
        let mut acc = 1.0;
        for _ in 0..p as u32 {
            acc *= x;
        }
        acc
    } else {
        x.powf(p)
    }
}

/// Attractive force, Eq. (2): `-k_att (q - target)`.
#[must_use]
#[inline]
pub fn attractive_force(q: DVec2, target: DVec2, k_att: f64) -> DVec2 {
    -k_att * (q - target)
}

/// Attractive potential, Eq. (1): `k_att |q - target|^2 / 2`.
#[must_use]
#[inline]
pub fn attractive_potential(q: DVec2, target: DVec2, k_att: f64) -> f64 {
    0.5 * k_att * (q - target).length_squared()
}

/// `(1/rho - 1/rho0)` when the obstacle acts (`0 < rho <= rho0`), else `None`.
#[inline]
fn active_term(rho: f64, rho0: f64) -> Option<f64> {
    (rho > 0.0 && rho <= rho0).then(|| 1.0 / rho - 1.0 / rho0)
}

/// Traditional repulsive force of one obstacle, Eq. (4):
/// `k_rep (1/rho - 1/rho0) (1/rho^2) grad rho`; zero outside `0 < rho <= rho0`.
#[must_use]
pub fn repulsive_force_traditional(q: DVec2, obs: &Obstacle, k_rep: f64, rho0: f64) -> DVec2 {
    if beyond_influence(q, obs, rho0) {
        return DVec2::ZERO;
    }
    let (rho, grad) = rho_of(q, obs);
    match active_term(rho, rho0) {
        Some(t) => {
            grad.unwrap_or_else(|| gradient_point_circle(q, obs)) * (k_rep * t / (rho * rho))
        }
        None => DVec2::ZERO,
    }
}

/// Ours: whether `obs` is provably farther than `rho0` from `q`: a shape whose
/// bounding box is (with a margin of a few ulps over the distance's rounding). Its repulsive
/// terms are then zero exactly as computed, so they are returned without the distance. Never
/// for a disc, whose distance costs no more than the test.
#[inline]
fn beyond_influence(q: DVec2, obs: &Obstacle, rho0: f64) -> bool {
    crate::geometry::shape_beyond(q, obs, rho0)
}

/// rho at `q` and, for a shape, its gradient from the same search (a disc's gradient is
/// computed only where the force needs it, as before: the same bits).
#[inline]
fn rho_of(q: DVec2, obs: &Obstacle) -> (f64, Option<DVec2>) {
    match shape_distance_gradient(q, obs) {
        Some((rho, g)) => (rho, Some(g)),
        None => (distance_point_circle(q, obs), None),
    }
}

/// Traditional repulsive potential of one obstacle, Eq. (3): `k_rep (1/rho - 1/rho0)^2 / 2`.
#[must_use]
pub fn repulsive_potential_traditional(q: DVec2, obs: &Obstacle, k_rep: f64, rho0: f64) -> f64 {
    if beyond_influence(q, obs, rho0) {
        return 0.0;
    }
    let rho = distance_point_circle(q, obs);
    active_term(rho, rho0).map_or(0.0, |t| 0.5 * k_rep * t * t)
}

/// `rho_g^n` and `rho_g^(n-1) grad rho_g` for the distance factor, without dividing by zero.
///
/// For n = 2 these are `|d|^2` and `d` (DESIGN.md: no division at the goal); at the target
/// itself the vector term is zero for every n >= 1 by the limit argument of Theorem 1.
#[inline]
fn distance_factor(q: DVec2, target: DVec2, n: f64) -> (f64, DVec2) {
    let d = q - target;
    if n == 2.0 {
        return (d.length_squared(), d);
    }
    let rho_g = d.length();
    if rho_g == 0.0 {
        return (0.0, DVec2::ZERO);
    }
    (pow(rho_g, n), d * pow(rho_g, n - 2.0))
}

/// Improved repulsive force of one obstacle, split as the paper does: `(F_rep1, F_rep2)`.
///
/// - `F_rep1`, Eq. (7): `k_rep (1/rho - 1/rho0) rho_g^n / rho^2 grad rho` (away from the obstacle);
/// - `F_rep2`, Eq. (8): `-(n/2) k_rep (1/rho - 1/rho0)^2 rho_g^(n-1) grad rho_g` (toward target).
///
/// Both are zero outside `0 < rho <= rho0`, and both are exactly zero at `q = target`
/// (Theorem 1).
#[must_use]
pub fn repulsive_force_improved(
    q: DVec2,
    obs: &Obstacle,
    target: DVec2,
    k_rep: f64,
    rho0: f64,
    n: f64,
) -> (DVec2, DVec2) {
    if beyond_influence(q, obs, rho0) {
        return (DVec2::ZERO, DVec2::ZERO);
    }
    let (rho, grad) = rho_of(q, obs);
    match active_term(rho, rho0) {
        Some(t) => {
            let (factor, toward) = distance_factor(q, target, n);
            let g = grad.unwrap_or_else(|| gradient_point_circle(q, obs));
            let rep1 = g * (k_rep * t * factor / (rho * rho));
            let rep2 = toward * (-0.5 * n * k_rep * t * t);
            (rep1, rep2)
        }
        None => (DVec2::ZERO, DVec2::ZERO),
    }
}

/// Improved repulsive potential of one obstacle, Eq. (5):
/// `k_rep (1/rho - 1/rho0)^2 rho_g^n / 2`.
#[must_use]
pub fn repulsive_potential_improved(
    q: DVec2,
    obs: &Obstacle,
    target: DVec2,
    k_rep: f64,
    rho0: f64,
    n: f64,
) -> f64 {
    if beyond_influence(q, obs, rho0) {
        return 0.0;
    }
    let rho = distance_point_circle(q, obs);
    active_term(rho, rho0).map_or(0.0, |t| {
        0.5 * k_rep * t * t * distance_factor(q, target, n).0
    })
}

/// Ours: the bounded distance factor `phi = rho_g^n / (d^n + rho_g^n)` and its gradient.
///
/// `phi` is 0 at the target, 1/2 at `rho_g = d` and tends to 1 (the classic field) far away, so
/// Theorem 1 holds while repulsion is never amplified. The gradient is
/// `n rho_g^(n-2) d^n / (d^n + rho_g^n)^2 (q - target)`, zero at the target for n >= 2.
#[inline]
fn bounded_factor(q: DVec2, target: DVec2, n: f64, d: f64) -> (f64, DVec2) {
    let (rn, _) = distance_factor(q, target, n);
    let dn = pow(d, n);
    let denom = dn + rn;
    if denom == 0.0 || !denom.is_finite() {
        return (if rn.is_infinite() { 1.0 } else { 0.0 }, DVec2::ZERO);
    }
    let phi = rn / denom;
    let v = q - target;
    let rho_g = v.length();
    let grad_scale = if n == 2.0 {
        2.0 * dn / (denom * denom)
    } else if rho_g == 0.0 {
        0.0
    } else {
        n * pow(rho_g, n - 2.0) * dn / (denom * denom)
    };
    (phi, v * grad_scale)
}

/// Ours: the repulsive force of one obstacle with the bounded factor, split like
/// [`repulsive_force_improved`] into the part away from the obstacle and the part toward the
/// target: `k_rep t phi / rho^2 grad rho` and `-k_rep t^2 grad phi / 2`, t = 1/rho - 1/rho0.
#[must_use]
pub fn repulsive_force_bounded(
    q: DVec2,
    obs: &Obstacle,
    target: DVec2,
    params: &Params,
) -> (DVec2, DVec2) {
    if beyond_influence(q, obs, params.rho0) {
        return (DVec2::ZERO, DVec2::ZERO);
    }
    let (rho, grad) = rho_of(q, obs);
    match active_term(rho, params.rho0) {
        Some(t) => {
            let (phi, grad_phi) = bounded_factor(q, target, params.n, params.factor_distance);
            let g = grad.unwrap_or_else(|| gradient_point_circle(q, obs));
            let rep1 = g * (params.k_rep * t * phi / (rho * rho));
            let rep2 = grad_phi * (-0.5 * params.k_rep * t * t);
            (rep1, rep2)
        }
        None => (DVec2::ZERO, DVec2::ZERO),
    }
}

/// Ours: the repulsive potential of one obstacle with the bounded factor.
#[must_use]
pub fn repulsive_potential_bounded(
    q: DVec2,
    obs: &Obstacle,
    target: DVec2,
    params: &Params,
) -> f64 {
    if beyond_influence(q, obs, params.rho0) {
        return 0.0;
    }
    let rho = distance_point_circle(q, obs);
    active_term(rho, params.rho0).map_or(0.0, |t| {
        0.5 * params.k_rep * t * t * bounded_factor(q, target, params.n, params.factor_distance).0
    })
}

/// The per-point factor that multiplies `(1/rho - 1/rho0)^2 / 2` in the repulsive potential of
/// `kind`, and the vector its Eq. (8)-like term is built from: `(1, 0)` for the traditional
/// field, `(rho_g^n, rho_g^(n-2) (q - target))` for the improved one, `(phi, grad phi)` for the
/// bounded one (ours). Used by [`crate::raster`] to evaluate it once per cell.
#[must_use]
#[inline]
pub(crate) fn factor_and_gradient(
    q: DVec2,
    target: DVec2,
    params: &Params,
    kind: FieldKind,
) -> (f64, DVec2) {
    match kind {
        FieldKind::Traditional => (1.0, DVec2::ZERO),
        FieldKind::Improved => distance_factor(q, target, params.n),
        FieldKind::Bounded => bounded_factor(q, target, params.n, params.factor_distance),
    }
}

/// Every force term at one point, summed over all obstacles.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct ForceBreakdown {
    /// Eq. (2).
    pub attractive: DVec2,
    /// Sum of the repulsive forces of the field in use (Eq. 4, or Eq. 6 = rep1 + rep2).
    pub repulsive: DVec2,
    /// Improved (and bounded) field only: the sum of Eq. (7) terms (zero for the traditional
    /// field).
    pub rep1: DVec2,
    /// Improved (and bounded) field only: the sum of Eq. (8) terms (zero for the traditional
    /// field).
    pub rep2: DVec2,
    /// `attractive + repulsive`: the resultant the planner follows.
    pub total: DVec2,
}

/// All force terms at `q` toward `target`, over the obstacles that can act there.
#[must_use]
pub fn force_breakdown(
    q: DVec2,
    target: DVec2,
    obstacles: &ObstacleSet,
    params: &Params,
    kind: FieldKind,
) -> ForceBreakdown {
    let attractive = attractive_force(q, target, params.k_att);
    let mut out = ForceBreakdown {
        attractive,
        ..ForceBreakdown::default()
    };
    match kind {
        FieldKind::Traditional => {
            for o in obstacles.candidates(q) {
                out.repulsive += repulsive_force_traditional(q, o, params.k_rep, params.rho0);
            }
        }
        FieldKind::Improved => {
            for o in obstacles.candidates(q) {
                let (r1, r2) =
                    repulsive_force_improved(q, o, target, params.k_rep, params.rho0, params.n);
                out.rep1 += r1;
                out.rep2 += r2;
                out.repulsive += r1 + r2;
            }
        }
        FieldKind::Bounded => {
            for o in obstacles.candidates(q) {
                let (r1, r2) = repulsive_force_bounded(q, o, target, params);
                out.rep1 += r1;
                out.rep2 += r2;
                out.repulsive += r1 + r2;
            }
        }
    }
    out.total = out.attractive + out.repulsive;
    out
}

/// The resultant force `F = F_att + sum F_rep` at `q` (what Algorithm 1 follows).
#[must_use]
#[inline]
pub fn resultant_force(
    q: DVec2,
    target: DVec2,
    obstacles: &ObstacleSet,
    params: &Params,
    kind: FieldKind,
) -> DVec2 {
    force_breakdown(q, target, obstacles, params, kind).total
}

/// Ours, for the page's charts: the potential and the magnitude of the resultant force at each
/// point of `path`, each toward its own target (`targets[i]`, the goal or the active
/// sub-goal); `[U_0, |F|_0, U_1, |F|_1, ...]`. `targets` shorter than `path` repeats its last
/// entry (an empty one is an error of the caller and yields an empty profile).
#[must_use]
pub fn profile(
    path: &[DVec2],
    targets: &[DVec2],
    obstacles: &ObstacleSet,
    params: &Params,
    kind: FieldKind,
) -> Vec<f64> {
    let Some(&last) = targets.last() else {
        return Vec::new();
    };
    let mut out = Vec::with_capacity(2 * path.len());
    for (i, &q) in path.iter().enumerate() {
        let t = targets.get(i).copied().unwrap_or(last);
        out.push(potential(q, t, obstacles, params, kind));
        out.push(resultant_force(q, t, obstacles, params, kind).length());
    }
    out
}

/// The total potential `U = U_att + sum U_rep` at `q`.
#[must_use]
pub fn potential(
    q: DVec2,
    target: DVec2,
    obstacles: &ObstacleSet,
    params: &Params,
    kind: FieldKind,
) -> f64 {
    let mut u = attractive_potential(q, target, params.k_att);
    for o in obstacles.candidates(q) {
        u += match kind {
            FieldKind::Traditional => {
                repulsive_potential_traditional(q, o, params.k_rep, params.rho0)
            }
            FieldKind::Improved => {
                repulsive_potential_improved(q, o, target, params.k_rep, params.rho0, params.n)
            }
            FieldKind::Bounded => repulsive_potential_bounded(q, o, target, params),
        };
    }
    u
}
