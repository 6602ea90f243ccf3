//! Discs by grid cell for segment tests (ours): the collision index of the exact shortest
//! path's tangent graph ([`shortest`](super)), which tests O(n^2) candidate segments; a
//! segment walks only the cells it crosses and stops at the first blocking disc.

use glam::DVec2;

use crate::geometry::Obstacle;

/// Discs by grid cell, for the O(n^2) segment tests: a segment visits only the cells it
/// crosses (a DDA walk, Amanatides & Woo 1987) and stops at the first blocking disc, so a
/// test costs about its length in cells instead of a scan of every disc.
pub(crate) struct DiscGrid {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    /// `starts[k]..starts[k + 1]` indexes `items` for cell `k`.
    starts: Vec<usize>,
    items: Vec<usize>,
}

impl DiscGrid {
    /// Cells of about a disc's diameter, at most 256 per side; each lists the discs whose
    /// bounding box (grown by a hair) overlaps it.
    pub(crate) fn new(discs: &[Obstacle]) -> Self {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for d in discs {
            lo = lo.min(d.center - DVec2::splat(d.radius));
            hi = hi.max(d.center + DVec2::splat(d.radius));
        }
        if discs.is_empty() || !(lo.is_finite() && hi.is_finite()) {
            return Self {
                origin: DVec2::ZERO,
                cell: 1.0,
                nx: 1,
                ny: 1,
                starts: vec![0, 0],
                items: Vec::new(),
            };
        }
        let span = (hi - lo).max(DVec2::splat(1e-9));
        let mean_r = discs.iter().map(|d| d.radius).sum::<f64>() / discs.len() as f64;
        let cell = (2.0 * mean_r).max(span.max_element() / 256.0).max(1e-9);
        let nx = ((span.x / cell).ceil() as usize).clamp(1, 256);
        let ny = ((span.y / cell).ceil() as usize).clamp(1, 256);
        let range = |d: &Obstacle| {
            let pad = 1e-9 * (1.0 + d.radius);
            let a = ((d.center - DVec2::splat(d.radius + pad) - lo) / cell).floor();
            let b = ((d.center + DVec2::splat(d.radius + pad) - lo) / cell).floor();
            let c = |v: f64, n: usize| (v.max(0.0) as usize).min(n - 1);
            (c(a.x, nx), c(b.x, nx), c(a.y, ny), c(b.y, ny))
        };
        let mut counts = vec![0usize; nx * ny + 1];
        for d in discs {
            let (x0, x1, y0, y1) = range(d);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    counts[y * nx + x + 1] += 1;
                }
            }
        }
        for k in 1..counts.len() {
            counts[k] += counts[k - 1];
        }
        let starts = counts.clone();
        let mut fill = counts;
        let mut items = vec![0usize; *starts.last().unwrap_or(&0)];
        for (i, d) in discs.iter().enumerate() {
            let (x0, x1, y0, y1) = range(d);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let k = y * nx + x;
                    items[fill[k]] = i;
                    fill[k] += 1;
                }
            }
        }
        Self {
            origin: lo,
            cell,
            nx,
            ny,
            starts,
            items,
        }
    }

    /// Whether `pred` holds for a disc listed in the cell of point `p` (every disc holding `p`
    /// is listed there): [`Self::any_on_segment`] for a segment of length 0, without the walk.
    pub(crate) fn any_at(
        &self,
        discs: &[Obstacle],
        p: DVec2,
        mut pred: impl FnMut(&Obstacle) -> bool,
    ) -> bool {
        let q = (p - self.origin) / self.cell;
        let (w, h) = (self.nx as f64, self.ny as f64);
        if !(q.x >= 0.0 && q.y >= 0.0 && q.x <= w && q.y <= h) {
            return false;
        }
        let x = (q.x.floor() as usize).min(self.nx - 1);
        let y = (q.y.floor() as usize).min(self.ny - 1);
        let k = y * self.nx + x;
        self.items[self.starts[k]..self.starts[k + 1]]
            .iter()
            .any(|&i| pred(&discs[i]))
    }

    /// Segment `a`-`b` in cell units clipped to the grid's rectangle: its start, direction
    /// and the parameter range `t0..=t1` inside; `None` when it misses the grid.
    fn clip(&self, a: DVec2, b: DVec2) -> Option<(DVec2, DVec2, f64, f64)> {
        let size = DVec2::new(self.nx as f64, self.ny as f64) * self.cell;
        let (pa, pb) = ((a - self.origin) / self.cell, (b - self.origin) / self.cell);
        let d = pb - pa;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let hi = size / self.cell;
        for (p, dv, h) in [(pa.x, d.x, hi.x), (pa.y, d.y, hi.y)] {
            if dv == 0.0 {
                if p < 0.0 || p > h {
                    return None;
                }
            } else {
                let (u, v) = ((0.0 - p) / dv, (h - p) / dv);
                t0 = t0.max(u.min(v));
                t1 = t1.min(u.max(v));
            }
        }
        if t0 > t1 {
            return None;
        }
        Some((pa, d, t0, t1))
    }

    /// Whether `pred` holds for a disc in a cell the segment `a`-`b` crosses (every disc the
    /// segment can touch lies in such a cell); stops at the first.
    pub(crate) fn any_on_segment(
        &self,
        discs: &[Obstacle],
        a: DVec2,
        b: DVec2,
        mut pred: impl FnMut(&Obstacle) -> bool,
    ) -> bool {
        let mut test_cell = |x: usize, y: usize| {
            let k = y * self.nx + x;
            self.items[self.starts[k]..self.starts[k + 1]]
                .iter()
                .any(|&i| pred(&discs[i]))
        };
        // Clip the segment to the grid's rectangle; outside it there are no discs.
        let Some((pa, d, t0, t1)) = self.clip(a, b) else {
            return false;
        };
        let start = pa + d * t0;
        let clamp = |v: f64, n: usize| (v.floor().max(0.0) as usize).min(n - 1);
        let (mut x, mut y) = (clamp(start.x, self.nx), clamp(start.y, self.ny));
        let end = pa + d * t1;
        let (ex, ey) = (clamp(end.x, self.nx), clamp(end.y, self.ny));
        let step_x: isize = if d.x > 0.0 { 1 } else { -1 };
        let step_y: isize = if d.y > 0.0 { 1 } else { -1 };
        let next = |c: usize, s: isize| if s > 0 { c as f64 + 1.0 } else { c as f64 };
        // The parameter of the next cell boundary on each axis, and between two boundaries.
        let along = |num: f64, dv: f64| if dv != 0.0 { num / dv } else { f64::INFINITY };
        let mut tmax_x = along(next(x, step_x) - pa.x, d.x);
        let mut tmax_y = along(next(y, step_y) - pa.y, d.y);
        let (tdx, tdy) = (along(1.0, d.x).abs(), along(1.0, d.y).abs());
        // Every visited cell and, at a corner crossing, both neighbours (a conservative walk).
        for _ in 0..(self.nx + self.ny + 4) {
            if test_cell(x, y) {
                return true;
            }
            if x == ex && y == ey {
                return false;
            }
            let corner = (tmax_x - tmax_y).abs() < 1e-12;
            if corner {
                let nx_ = x as isize + step_x;
                let ny_ = y as isize + step_y;
                if nx_ >= 0 && (nx_ as usize) < self.nx && test_cell(nx_ as usize, y) {
                    return true;
                }
                if ny_ >= 0 && (ny_ as usize) < self.ny && test_cell(x, ny_ as usize) {
                    return true;
                }
            }
            if tmax_x < tmax_y {
                tmax_x += tdx;
                let nx_ = x as isize + step_x;
                if nx_ < 0 || nx_ as usize >= self.nx {
                    return false;
                }
                x = nx_ as usize;
            } else {
                tmax_y += tdy;
                let ny_ = y as isize + step_y;
                if ny_ < 0 || ny_ as usize >= self.ny {
                    return false;
                }
                y = ny_ as usize;
            }
        }
        // Rounding left the walk short of the end cell: fall back to every disc.
        discs.iter().any(pred)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::segment_distance;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn the_grid_walk_finds_exactly_the_discs_a_scan_finds() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for round in 0..20 {
            let n = 1 + round * 7;
            let discs: Vec<Obstacle> = (0..n)
                .map(|_| {
                    Obstacle::new(
                        rng.gen::<f64>() * 30.0,
                        rng.gen::<f64>() * 30.0,
                        rng.gen::<f64>() * 1.5,
                    )
                })
                .collect();
            let grid = DiscGrid::new(&discs);
            for _ in 0..400 {
                let mut p =
                    || DVec2::new(rng.gen::<f64>() * 40.0 - 5.0, rng.gen::<f64>() * 40.0 - 5.0);
                let (a, b) = (p(), p());
                // Any segment, a point, and axis-parallel ones (the DDA's special cases).
                for (a, b) in [
                    (a, b),
                    (a, a),
                    (a, DVec2::new(b.x, a.y)),
                    (a, DVec2::new(a.x, b.y)),
                ] {
                    let hits = |o: &Obstacle| segment_distance(a, b, o.center) < o.radius;
                    assert_eq!(
                        grid.any_on_segment(&discs, a, b, hits),
                        discs.iter().any(hits),
                        "segment {a} - {b} among {n} discs: the grid walk and the scan disagree"
                    );
                }
            }
        }
    }
}
