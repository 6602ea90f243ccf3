//! Ours: edges bucketed on a grid, so a shape with many vertices (a map's walls) answers
//! distance and segment queries from the cells near the query.

use glam::DVec2;

/// Bucketed edges for shapes with many vertices (a map's walls).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct EdgeGrid {
    origin: DVec2,
    cell: f64,
    pub(crate) nx: usize,
    pub(crate) ny: usize,
    /// `starts[k]..starts[k+1]` indexes `items` for cell `k`.
    pub(crate) starts: Vec<u32>,
    pub(crate) items: Vec<u32>,
}

/// Shapes with more edges than this get an [`EdgeGrid`].
const GRID_EDGES: usize = 32;

impl EdgeGrid {
    /// A grid of about one cell per edge over the box `lo..hi`, or `None` for few edges.
    pub(crate) fn build(edges: &[(DVec2, DVec2)], lo: DVec2, hi: DVec2) -> Option<Self> {
        if edges.len() <= GRID_EDGES || !lo.is_finite() || !hi.is_finite() {
            return None;
        }
        let span = (hi - lo).max(DVec2::splat(1e-12));
        let cell = ((span.x * span.y) / edges.len() as f64)
            .sqrt()
            .max(span.max_element() / 2048.0);
        let nx = ((span.x / cell) as usize + 1).min(2048);
        let ny = ((span.y / cell) as usize + 1).min(2048);
        let grid = Self {
            origin: lo,
            cell,
            nx,
            ny,
            starts: Vec::new(),
            items: Vec::new(),
        };
        let mut counts = vec![0u32; nx * ny + 1];
        for (a, b) in edges {
            let (x0, x1, y0, y1) = grid.range(a.min(*b), a.max(*b));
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
        let mut items = vec![0u32; starts[nx * ny] as usize];
        for (i, (a, b)) in edges.iter().enumerate() {
            let (x0, x1, y0, y1) = grid.range(a.min(*b), a.max(*b));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let k = y * nx + x;
                    items[fill[k] as usize] = i as u32;
                    fill[k] += 1;
                }
            }
        }
        Some(Self {
            starts,
            items,
            ..grid
        })
    }

    /// The cells `(x0, x1, y0, y1)` that the box `l..h` covers, clamped to the grid.
    pub(crate) fn range(&self, l: DVec2, h: DVec2) -> (usize, usize, usize, usize) {
        let c = |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n - 1);
        let (l, h) = (l - self.origin, h - self.origin);
        (
            c(l.x, self.nx),
            c(h.x, self.nx),
            c(l.y, self.ny),
            c(h.y, self.ny),
        )
    }

    /// The edges of every cell within `r` (plus a cell) of the segment `a`-`b`, sorted, once
    /// each: the segment clipped to the grid's box grown by that margin, sampled every half
    /// cell, each sample's cells and their neighbours within the margin.
    pub(crate) fn near_segment(&self, a: DVec2, b: DVec2, r: f64) -> Vec<u32> {
        let margin = r + self.cell;
        let lo = self.origin - DVec2::splat(margin);
        let hi = self.origin
            + DVec2::new(self.nx as f64, self.ny as f64) * self.cell
            + DVec2::splat(margin);
        // Liang-Barsky clip of a-b to [lo, hi].
        let d = b - a;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (p, dv, l, h) in [(a.x, d.x, lo.x, hi.x), (a.y, d.y, lo.y, hi.y)] {
            if dv == 0.0 {
                if p < l || p > h {
                    return Vec::new();
                }
            } else {
                let (u, v) = ((l - p) / dv, (h - p) / dv);
                t0 = t0.max(u.min(v));
                t1 = t1.min(u.max(v));
            }
        }
        if t0 > t1 || t0.is_nan() || t1.is_nan() {
            return Vec::new();
        }
        let (p0, p1) = (a + d * t0, a + d * t1);
        let steps = (((p1 - p0).length() / (0.5 * self.cell)).ceil() as usize).max(1);
        let k = (r / self.cell).ceil() as usize + 1;
        let mut cells: Vec<usize> = Vec::new();
        for i in 0..=steps {
            let p = p0.lerp(p1, i as f64 / steps as f64);
            let (cx, _, cy, _) = self.range(p, p);
            for y in cy.saturating_sub(k)..=(cy + k).min(self.ny - 1) {
                for x in cx.saturating_sub(k)..=(cx + k).min(self.nx - 1) {
                    cells.push(y * self.nx + x);
                }
            }
        }
        cells.sort_unstable();
        cells.dedup();
        let mut out = Vec::new();
        for c in cells {
            out.extend_from_slice(
                &self.items[self.starts[c] as usize..self.starts[c + 1] as usize],
            );
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    pub(crate) fn cell_items(&self, x: usize, y: usize) -> &[u32] {
        let k = y * self.nx + x;
        &self.items[self.starts[k] as usize..self.starts[k + 1] as usize]
    }

    /// Visit the edges in square rings of cells around `p`'s cell until none closer than the
    /// best found so far can remain (`best` reads it); `p` must lie in the grid's box.
    pub(crate) fn nearest(&self, p: DVec2, best: impl Fn() -> f64, visit: &mut impl FnMut(usize)) {
        let (cx, _, cy, _) = self.range(p, p);
        let reach = self.nx.max(self.ny);
        for k in 0..=reach {
            let (x0, x1) = (cx.saturating_sub(k), (cx + k).min(self.nx - 1));
            let (y0, y1) = (cy.saturating_sub(k), (cy + k).min(self.ny - 1));
            for y in y0..=y1 {
                let row = y == cy.wrapping_sub(k) || y == cy + k;
                for x in x0..=x1 {
                    if row || x == cx.wrapping_sub(k) || x == cx + k {
                        self.cell_items(x, y)
                            .iter()
                            .for_each(|&i| visit(i as usize));
                    }
                }
            }
            // Every point within k cells of p's cell has been seen.
            if best() <= k as f64 * self.cell {
                return;
            }
        }
    }
}
