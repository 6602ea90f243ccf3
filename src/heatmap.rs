//! Turning sampled potentials into pictures: log-scaled colours and equipotential contours.
//!
//! - [`log_scale`]: map potentials to `[0, 1]` on a log scale robust to the huge values next
//!   to obstacles (the top is the 98th percentile, not the maximum).
//! - [`colorize`]: RGBA bytes for one `putImageData`, plus the [`Scale`] for the legend.
//! - [`color_at`]: the colour map itself (a viridis-like ramp), for legends.
//! - [`contours`]: marching-squares segments of equipotential lines.
//! - [`FieldGrid`]: a sampled field (potential and force on a grid of cell centres).

use glam::DVec2;

use crate::geometry::Bounds;

/// The value range a colour ramp spans.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Scale {
    /// Potential at colour 0.
    pub min: f64,
    /// Potential at colour 1 (values above it saturate).
    pub max: f64,
}

const STOPS: [[f64; 3]; 6] = [
    [68.0, 1.0, 84.0],
    [65.0, 68.0, 135.0],
    [42.0, 120.0, 142.0],
    [34.0, 168.0, 132.0],
    [122.0, 209.0, 81.0],
    [253.0, 231.0, 37.0],
];

/// RGB of the colour map at `t` in `[0, 1]` (clamped; NaN maps to 0).
#[must_use]
pub fn color_at(t: f64) -> [u8; 3] {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let mut out = [0u8; 3];
    for (c, slot) in out.iter_mut().enumerate() {
        *slot = (STOPS[i][c] + (STOPS[i + 1][c] - STOPS[i][c]) * f).round() as u8;
    }
    out
}

/// The scale for `values`: minimum and 98th percentile of the finite ones.
#[must_use]
pub fn scale_of(values: &[f64]) -> Scale {
    let mut finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if finite.is_empty() {
        return Scale { min: 0.0, max: 1.0 };
    }
    finite.sort_by(f64::total_cmp);
    let min = finite[0];
    let hi = finite[((finite.len() - 1) as f64 * 0.98) as usize];
    Scale {
        min,
        max: if hi > min { hi } else { min + 1.0 },
    }
}

/// `value` mapped to `[0, 1]` by `ln(1 + v - min) / ln(1 + max - min)`.
#[must_use]
#[inline]
pub fn log_scale(value: f64, scale: Scale) -> f64 {
    let top = (scale.max - scale.min).ln_1p();
    ((value - scale.min).max(0.0).ln_1p() / top).clamp(0.0, 1.0)
}

/// RGBA bytes (`4 * values.len()`) and the scale used.
#[must_use]
pub fn colorize(values: &[f64]) -> (Vec<u8>, Scale) {
    let scale = scale_of(values);
    let mut out = Vec::with_capacity(values.len() * 4);
    for &v in values {
        let [r, g, b] = color_at(log_scale(v, scale));
        out.extend_from_slice(&[r, g, b, 255]);
    }
    (out, scale)
}

/// Equipotential line segments `[x0, y0, x1, y1, ...]` in world coordinates for `levels`
/// evenly spaced on the log scale of the grid's potential.
#[must_use]
pub fn contours(grid: &FieldGrid, levels: usize) -> Vec<f64> {
    let scale = scale_of(&grid.potential);
    let t: Vec<f64> = grid
        .potential
        .iter()
        .map(|&v| log_scale(v, scale))
        .collect();
    let (nx, ny) = (grid.nx, grid.ny);
    let mut out = Vec::new();
    if nx < 2 || ny < 2 {
        return out;
    }
    for l in 1..=levels {
        let level = l as f64 / (levels + 1) as f64;
        for j in 0..ny - 1 {
            for i in 0..nx - 1 {
                // Corners: a (i, j), b (i+1, j), c (i+1, j+1), d (i, j+1).
                let idx = |i: usize, j: usize| j * nx + i;
                let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
                let v: Vec<f64> = corners.iter().map(|&(a, b)| t[idx(a, b)]).collect();
                let mut hits = Vec::with_capacity(4);
                for e in 0..4 {
                    let (p, q) = (e, (e + 1) % 4);
                    if (v[p] < level) != (v[q] < level) {
                        let f = (level - v[p]) / (v[q] - v[p]);
                        let a = grid.point(corners[p].0, corners[p].1);
                        let b = grid.point(corners[q].0, corners[q].1);
                        hits.push(a + (b - a) * f);
                    }
                }
                for pair in hits.chunks_exact(2) {
                    out.extend_from_slice(&[pair[0].x, pair[0].y, pair[1].x, pair[1].y]);
                }
            }
        }
    }
    out
}

/// Potential and force sampled on an `nx` x `ny` grid of cell centres over a rectangle.
///
/// Layout is row-major with row 0 at the *top* (largest y), as an image is stored, so the
/// potential can be painted with one `putImageData`.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldGrid {
    /// Cells per row.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// The sampled rectangle.
    pub bounds: Bounds,
    /// `nx * ny` potential values.
    pub potential: Vec<f64>,
    /// `2 * nx * ny` force components, `fx, fy` interleaved.
    pub force: Vec<f64>,
}

impl FieldGrid {
    /// World coordinates of cell `(i, j)` (column `i`, row `j` from the top).
    #[must_use]
    pub fn point(&self, i: usize, j: usize) -> DVec2 {
        grid_point(&self.bounds, self.nx, self.ny, i, j)
    }
}

pub(crate) fn grid_point(b: &Bounds, nx: usize, ny: usize, i: usize, j: usize) -> DVec2 {
    let s = b.size();
    DVec2::new(
        b.min.x + (i as f64 + 0.5) * s.x / nx as f64,
        b.max.y - (j as f64 + 0.5) * s.y / ny as f64,
    )
}
