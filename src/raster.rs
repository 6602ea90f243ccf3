//! The field on a pixel grid, fast enough for every frame (ours; the paper has no pictures to
//! draw live).
//!
//! - [`Raster`]: buffers kept between frames; [`Raster::sample`] sums each obstacle only over
//!   the cells of its influence disc (and, during a drag, only the cells of the discs that moved);
//!   [`Raster::colorize`] / [`Raster::colorize_on`] turn the potential into RGBA bytes.
//! - [`sample_field`] / [`sample_potential`]: one-off grids as a [`FieldGrid`] (the CLI's
//!   `apf field`, the wasm `sampleField`).
//!
//! How and why (the split sums, Eqs. 3-8, the equality with the point-wise field): docs/design/raster.md.

use glam::DVec2;

use crate::error::Error;
use crate::field::{attractive_force, attractive_potential, factor_and_gradient, FieldKind};
use crate::geometry::{distance_point_circle, gradient_point_circle, Bounds, Obstacle};
use crate::heatmap::{self, FieldGrid, Scale};
use crate::params::{limits, Params};
use crate::spatial::ObstacleSet;

/// Entries of the colour lookup table (finer than 8-bit colour steps).
const LUT: usize = 2048;

/// Mantissa bits that index [`ln_table`].
const LN_BITS: u32 = 11;

/// `ln m` at `m = 1 + j / 2048` and the chord's slope to the next entry, for [`fast_ln_1p_with`].
fn ln_table() -> &'static [[f64; 3]; 1 << LN_BITS] {
    static TABLE: std::sync::OnceLock<Box<[[f64; 3]; 1 << LN_BITS]>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let n = (1 << LN_BITS) as f64;
        let mut t = Box::new([[0.0; 3]; 1 << LN_BITS]);
        for (j, e) in t.iter_mut().enumerate() {
            let (a, b) = (1.0 + j as f64 / n, 1.0 + (j + 1) as f64 / n);
            *e = [a, a.ln(), (b.ln() - a.ln()) * n];
        }
        t
    })
}

/// [`fast_ln_1p_with`] on the shared table (the unit test's entry point).
#[cfg(test)]
fn fast_ln_1p(x: f64) -> f64 {
    fast_ln_1p_with(ln_table(), x)
}

/// `ln(1 + x)` for `x >= 0` to about 1e-7 (absolute), several times faster than
/// `f64::ln_1p` (which has no instruction on wasm32 either): the exponent from the bits and
/// the mantissa's logarithm by linear interpolation in a 2048-entry table (no division, no
/// series: colouring was most of a drag frame's heat map). Plenty for choosing one
/// of [`LUT`] colours; infinities stay infinite.
#[inline]
fn fast_ln_1p_with(table: &[[f64; 3]; 1 << LN_BITS], x: f64) -> f64 {
    let y = 1.0 + x;
    if !y.is_finite() {
        return y;
    }
    let bits = y.to_bits();
    let e = ((bits >> 52) & 0x7ff) as f64 - 1023.0;
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let [m0, ln0, slope] = table[((bits >> (52 - LN_BITS)) & ((1 << LN_BITS) - 1)) as usize];
    e * std::f64::consts::LN_2 + ln0 + (m - m0) * slope
}

/// Reusable buffers for sampling and painting the field.
#[derive(Debug, Clone, Default)]
pub struct Raster {
    /// Cells per row.
    pub nx: usize,
    /// Rows (row 0 at the top, largest y).
    pub ny: usize,
    /// The sampled rectangle.
    pub bounds: Option<Bounds>,
    xs: Vec<f64>,
    ys: Vec<f64>,
    sum_t2: Vec<f64>,
    sum_grad: Vec<DVec2>,
    /// `nx * ny` potentials, row-major from the top row.
    pub potential: Vec<f64>,
    /// `2 * nx * ny` force components (`fx, fy`), only after `sample(.., true)`.
    pub force: Vec<f64>,
    scratch: Vec<f64>,
    /// `4 * nx * ny` bytes after [`Raster::colorize`].
    pub rgba: Vec<u8>,
    lut: Option<Box<[[u8; 4]; LUT]>>,
    memo: Option<Memo>,
}

/// What the running sums of the last potential-only sample were built from.
#[derive(Debug, Clone)]
struct Memo {
    bounds: Bounds,
    nx: usize,
    ny: usize,
    rho0: f64,
    obstacles: Vec<Obstacle>,
}

/// At most this many obstacles may change for an incremental update of the sums.
const MAX_CHANGED: usize = 4;

fn check_grid(nx: usize, ny: usize) -> Result<(), Error> {
    for (what, v) in [("grid width", nx), ("grid height", ny)] {
        if v == 0 || v > limits::MAX_GRID {
            return Err(Error::Invalid(format!(
                "{what} must be between 1 and {}, got {v}",
                limits::MAX_GRID
            )));
        }
    }
    Ok(())
}

/// The first and last cell index whose centre `c0 + (k + 0.5) step` lies in `[lo, hi]`,
/// widened by one cell against rounding and clamped to `0..n`; `None` when outside.
fn cell_range(lo: f64, hi: f64, c0: f64, step: f64, n: usize) -> Option<(usize, usize)> {
    let a = ((lo - c0) / step - 0.5).floor() - 1.0;
    let b = ((hi - c0) / step - 0.5).ceil() + 1.0;
    if !(a.is_finite() && b.is_finite()) || b < 0.0 || a > (n - 1) as f64 {
        return None;
    }
    Some((a.max(0.0) as usize, (b.min((n - 1) as f64)) as usize))
}

impl Raster {
    /// Empty buffers.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Sample the potential (and, with `with_force`, the resultant force) of the field `kind`
    /// toward `target` at the centres of an `nx` x `ny` grid over `bounds`.
    ///
    /// Errors when a side is 0 or above [`limits::MAX_GRID`].
    #[allow(clippy::too_many_arguments)]
    pub fn sample(
        &mut self,
        bounds: &Bounds,
        nx: usize,
        ny: usize,
        target: DVec2,
        obstacles: &[Obstacle],
        params: &Params,
        kind: FieldKind,
        with_force: bool,
    ) -> Result<(), Error> {
        check_grid(nx, ny)?;
        let incremental =
            !with_force && self.only_few_changed(bounds, nx, ny, params.rho0, obstacles);
        self.nx = nx;
        self.ny = ny;
        self.bounds = Some(*bounds);
        if incremental {
            self.resum_changed(obstacles, params.rho0);
        } else {
            self.sum_all(bounds, obstacles, params.rho0, with_force);
        }
        self.combine(target, params, kind, with_force);
        Ok(())
    }

    /// A drag moves one obstacle: whether the last potential-only sample was of the same grid
    /// and at most [`MAX_CHANGED`] obstacles differ, so only their cells need summing again.
    fn only_few_changed(
        &self,
        bounds: &Bounds,
        nx: usize,
        ny: usize,
        rho0: f64,
        obstacles: &[Obstacle],
    ) -> bool {
        self.memo.as_ref().is_some_and(|m| {
            m.bounds == *bounds
                && m.nx == nx
                && m.ny == ny
                && m.rho0.to_bits() == rho0.to_bits()
                && m.obstacles.len() == obstacles.len()
                && m.obstacles
                    .iter()
                    .zip(obstacles)
                    .filter(|(a, b)| a != b)
                    .take(MAX_CHANGED + 1)
                    .count()
                    <= MAX_CHANGED
        })
    }

    /// The sums again over the cells of the changed obstacles' old and new discs.
    fn resum_changed(&mut self, obstacles: &[Obstacle], rho0: f64) {
        let nx = self.nx;
        let mut memo = self.memo.take().expect("only_few_changed found a memo");
        let mut boxes = Vec::new();
        for (k, o) in obstacles.iter().enumerate() {
            if memo.obstacles[k] != *o {
                boxes.extend(self.disc_box(&memo.obstacles[k], rho0));
                boxes.extend(self.disc_box(o, rho0));
                memo.obstacles[k] = o.clone();
            }
        }
        // Each dirty box is summed again from every obstacle reaching into it, in index
        // order as the full pass adds them: the sums are bit for bit the full pass's.
        for clip in boxes {
            for j in clip.2..=clip.3 {
                self.sum_t2[j * nx + clip.0..=j * nx + clip.1].fill(0.0);
            }
            for o in obstacles {
                if let Some(b) = self.disc_box(o, rho0) {
                    if b.0 <= clip.1 && clip.0 <= b.1 && b.2 <= clip.3 && clip.2 <= b.3 {
                        self.splat(o, rho0, false, clip);
                    }
                }
            }
        }
        self.memo = Some(memo);
    }

    /// The cell centres and the sums of every obstacle's terms, from nothing.
    fn sum_all(&mut self, bounds: &Bounds, obstacles: &[Obstacle], rho0: f64, with_force: bool) {
        let (nx, ny) = (self.nx, self.ny);
        let cells = nx * ny;
        let size = bounds.size();
        // The cell centres, computed exactly as `heatmap::FieldGrid::point` does.
        self.xs.clear();
        self.xs
            .extend((0..nx).map(|i| bounds.min.x + (i as f64 + 0.5) * size.x / nx as f64));
        self.ys.clear();
        self.ys
            .extend((0..ny).map(|j| bounds.max.y - (j as f64 + 0.5) * size.y / ny as f64));
        self.sum_t2.clear();
        self.sum_t2.resize(cells, 0.0);
        self.sum_grad.clear();
        if with_force {
            self.sum_grad.resize(cells, DVec2::ZERO);
        }
        let all = (0, nx - 1, 0, ny - 1);
        for o in obstacles {
            self.splat(o, rho0, with_force, all);
        }
        self.memo = (!with_force).then(|| Memo {
            bounds: *bounds,
            nx,
            ny,
            rho0,
            obstacles: obstacles.to_vec(),
        });
    }

    /// Each cell's potential (and force) from the sums, the attraction and the goal factor.
    fn combine(&mut self, target: DVec2, params: &Params, kind: FieldKind, with_force: bool) {
        let (nx, ny) = (self.nx, self.ny);
        let cells = nx * ny;
        self.potential.clear();
        self.potential.reserve(cells);
        self.force.clear();
        if with_force {
            self.force.reserve(2 * cells);
        }
        let k = params.k_rep;
        for j in 0..ny {
            for i in 0..nx {
                let cell = j * nx + i;
                let q = DVec2::new(self.xs[i], self.ys[j]);
                let s = self.sum_t2[cell];
                let mut u = attractive_potential(q, target, params.k_att);
                let mut f = if with_force {
                    attractive_force(q, target, params.k_att)
                } else {
                    DVec2::ZERO
                };
                if s > 0.0 {
                    let (factor, grad) = factor_and_gradient(q, target, params, kind);
                    u += 0.5 * k * s * factor;
                    if with_force {
                        let a = self.sum_grad[cell];
                        f += match kind {
                            FieldKind::Traditional => a * k,
                            FieldKind::Improved => {
                                a * (k * factor) + grad * (-0.5 * params.n * k * s)
                            }
                            FieldKind::Bounded => a * (k * factor) + grad * (-0.5 * k * s),
                        };
                    }
                }
                self.potential.push(u);
                if with_force {
                    self.force.push(f.x);
                    self.force.push(f.y);
                }
            }
        }
    }

    /// The cell box `(i0, i1, j0, j1)` that can hold one obstacle's influence disc.
    fn disc_box(&self, o: &Obstacle, rho0: f64) -> Option<(usize, usize, usize, usize)> {
        let bounds = self.bounds?;
        let size = bounds.size();
        let (dx, dy) = (size.x / self.nx as f64, size.y / self.ny as f64);
        let (lo, hi) = o.bbox();
        let (lo, hi) = (lo - DVec2::splat(rho0), hi + DVec2::splat(rho0));
        let (j0, j1) = cell_range(bounds.max.y - hi.y, bounds.max.y - lo.y, 0.0, dy, self.ny)?;
        let (i0, i1) = cell_range(lo.x, hi.x, bounds.min.x, dx, self.nx)?;
        Some((i0, i1, j0, j1))
    }

    /// Add one obstacle's terms to the running sums over the cells of its influence disc that
    /// lie in `clip` (`(i0, i1, j0, j1)`, inclusive).
    fn splat(
        &mut self,
        o: &Obstacle,
        rho0: f64,
        with_force: bool,
        clip: (usize, usize, usize, usize),
    ) {
        let Some(bounds) = self.bounds else { return };
        let (nx, ny) = (self.nx, self.ny);
        let size = bounds.size();
        let (dx, dy) = (size.x / nx as f64, size.y / ny as f64);
        let inv_rho0 = 1.0 / rho0;
        if !o.is_disc() {
            // A shape: every cell of its grown box, by the general distance and gradient.
            let Some((i0, i1, j0, j1)) = self.disc_box(o, rho0) else {
                return;
            };
            for j in j0.max(clip.2)..=j1.min(clip.3) {
                let row = j * nx;
                for i in i0.max(clip.0)..=i1.min(clip.1) {
                    let q = DVec2::new(self.xs[i], self.ys[j]);
                    let rho = distance_point_circle(q, o);
                    if rho > 0.0 && rho <= rho0 {
                        let inv_rho = 1.0 / rho;
                        let t = inv_rho - inv_rho0;
                        self.sum_t2[row + i] += t * t;
                        if with_force {
                            self.sum_grad[row + i] +=
                                gradient_point_circle(q, o) * (t * inv_rho * inv_rho);
                        }
                    }
                }
            }
            return;
        }
        let reach = o.radius + rho0;
        let c = o.center;
        let Some((j0, j1)) = cell_range(
            bounds.max.y - (c.y + reach),
            bounds.max.y - (c.y - reach),
            0.0,
            dy,
            ny,
        ) else {
            return;
        };
        let reach2 = reach * reach;
        for j in j0.max(clip.2)..=j1.min(clip.3) {
            let qy = self.ys[j] - c.y;
            let half2 = reach2 - qy * qy;
            if half2 < 0.0 {
                continue;
            }
            let half = half2.sqrt();
            let Some((i0, i1)) = cell_range(c.x - half, c.x + half, bounds.min.x, dx, nx) else {
                continue;
            };
            let row = j * nx;
            for i in i0.max(clip.0)..=i1.min(clip.1) {
                let qx = self.xs[i] - c.x;
                // The same expression as geometry::distance_point_circle.
                let len = DVec2::new(qx, qy).length();
                let rho = len - o.radius;
                if rho > 0.0 && rho <= rho0 {
                    let inv_rho = 1.0 / rho;
                    let t = inv_rho - inv_rho0;
                    self.sum_t2[row + i] += t * t;
                    if with_force {
                        // t / rho^2 along the unit direction (q - c) / len; len > rho > 0.
                        let w = t * inv_rho * inv_rho / len;
                        self.sum_grad[row + i] += DVec2::new(qx * w, qy * w);
                    }
                }
            }
        }
    }

    /// The colour scale of the last sample: the minimum and the 98th percentile of the finite
    /// potentials, the same values as [`heatmap::scale_of`] (a selection instead of a sort).
    #[must_use]
    pub fn scale(&mut self) -> Scale {
        self.scratch.clear();
        self.scratch
            .extend(self.potential.iter().copied().filter(|v| v.is_finite()));
        if self.scratch.is_empty() {
            return Scale { min: 0.0, max: 1.0 };
        }
        let min = self.scratch.iter().copied().fold(f64::INFINITY, f64::min);
        let k = ((self.scratch.len() - 1) as f64 * 0.98) as usize;
        let (_, hi, _) = self.scratch.select_nth_unstable_by(k, f64::total_cmp);
        let hi = *hi;
        Scale {
            min,
            max: if hi > min { hi } else { min + 1.0 },
        }
    }

    /// Paint the last sample into [`Raster::rgba`] on the log scale of [`heatmap::log_scale`],
    /// through a lookup table of the colour ramp; returns the scale for the legend.
    pub fn colorize(&mut self) -> Scale {
        self.colorize_on(None)
    }

    /// [`Raster::colorize`] on a given scale (`fixed`, e.g. one shared by several fields; values
    /// outside it saturate) or, with `None`, on the sample's own.
    pub fn colorize_on(&mut self, fixed: Option<Scale>) -> Scale {
        let scale = match fixed {
            Some(s) if s.min.is_finite() && s.max.is_finite() && s.max > s.min => s,
            _ => self.scale(),
        };
        let lut = self.lut.get_or_insert_with(|| {
            let mut t = Box::new([[0u8, 0, 0, 255]; LUT]);
            for (i, slot) in t.iter_mut().enumerate() {
                let [r, g, b] = heatmap::color_at(i as f64 / (LUT - 1) as f64);
                *slot = [r, g, b, 255];
            }
            t
        });
        let top = (scale.max - scale.min).ln_1p();
        let to_index = (LUT - 1) as f64 / top;
        let min = scale.min;
        let table = ln_table();
        self.rgba.clear();
        self.rgba.resize(self.potential.len() * 4, 255);
        for (px, &v) in self.rgba.chunks_exact_mut(4).zip(&self.potential) {
            let x = v - min;
            // NaN (and anything below the minimum) maps to colour 0, like heatmap::color_at;
            // `+ 0.5` then truncation rounds (f64::round is a library call on baseline x86-64
            // and on wasm32); the float-to-int cast saturates, so +inf lands on the top colour.
            let idx = if x > 0.0 {
                ((fast_ln_1p_with(table, x) * to_index + 0.5) as usize).min(LUT - 1)
            } else {
                0
            };
            px.copy_from_slice(&lut[idx]);
        }
        scale
    }
}

/// Only the potential over `bounds` on an `nx` x `ny` grid (the heat map), same layout as
/// [`sample_field`], at about half its cost. Each obstacle visits only the cells within its
/// influence disc ([`Raster`]).
pub fn sample_potential(
    bounds: &Bounds,
    nx: usize,
    ny: usize,
    target: DVec2,
    obstacles: &ObstacleSet,
    params: &Params,
    kind: FieldKind,
) -> Result<FieldGrid, Error> {
    sample_grid(bounds, nx, ny, target, obstacles, params, kind, false)
}

#[allow(clippy::too_many_arguments)]
fn sample_grid(
    bounds: &Bounds,
    nx: usize,
    ny: usize,
    target: DVec2,
    obstacles: &ObstacleSet,
    params: &Params,
    kind: FieldKind,
    with_force: bool,
) -> Result<FieldGrid, Error> {
    let mut r = Raster::new();
    r.sample(
        bounds,
        nx,
        ny,
        target,
        obstacles.all(),
        params,
        kind,
        with_force,
    )?;
    Ok(FieldGrid {
        nx,
        ny,
        bounds: *bounds,
        potential: r.potential,
        force: r.force,
    })
}

/// Sample the field (potential and resultant force) over `bounds` on an `nx` x `ny` grid.
///
/// Errors when a side is 0 or above [`crate::params::limits::MAX_GRID`].
pub fn sample_field(
    bounds: &Bounds,
    nx: usize,
    ny: usize,
    target: DVec2,
    obstacles: &ObstacleSet,
    params: &Params,
    kind: FieldKind,
) -> Result<FieldGrid, Error> {
    sample_grid(bounds, nx, ny, target, obstacles, params, kind, true)
}

#[cfg(test)]
mod tests {
    use super::fast_ln_1p;

    #[test]
    fn fast_ln_1p_tracks_the_library_function() {
        let mut x = 1e-12;
        while x < 1e300 {
            let (got, want) = (fast_ln_1p(x), x.ln_1p());
            assert!(
                (got - want).abs() <= 1e-7 + 1e-9 * want,
                "ln_1p({x}): fast {got}, library {want}"
            );
            x *= 1.37;
        }
        assert_eq!(fast_ln_1p(0.0), 0.0);
        assert_eq!(fast_ln_1p(f64::INFINITY), f64::INFINITY);
    }
}
