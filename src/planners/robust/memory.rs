//! Ours: planning over what the vehicle has sensed so far, for `robust` and `guided` when a
//! local minimum recurs (so a dense field cannot keep it circling).
//!
//! - [`Grid`]: an occupancy grid over the bounds, a cell blocked when its centre lies in a
//!   remembered (inflated) disc; [`Grid::search`]: A* on its 8 neighbours (no diagonal squeezes),
//!   everything unseen assumed free.
//! - [`cell_size`]: the grid's resolution for a scene.
//!
//! How and why (the loop it breaks, the free-space assumption): docs/design/memory.md.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use glam::DVec2;

use crate::geometry::{Bounds, Obstacle};

/// The eight moves of the grid search: the four sides, then the four diagonals.
const MOVES: [(i64, i64); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

/// Largest number of cells a grid may have.
const MAX_CELLS: f64 = 250_000.0;

/// The resolution (m) of the memory grid for `bounds` and a largest step of `step_max`.
#[must_use]
pub fn cell_size(bounds: &Bounds, step_max: f64) -> f64 {
    let size = bounds.max - bounds.min;
    let fine = (0.5 * step_max).max(1e-6);
    fine.max((size.x * size.y / MAX_CELLS).sqrt())
}

/// An occupancy grid over the bounds.
#[derive(Debug, Clone)]
pub struct Grid {
    origin: DVec2,
    h: f64,
    nx: usize,
    ny: usize,
    blocked: Vec<bool>,
}

#[derive(Clone, Copy, PartialEq)]
struct Open {
    f: f64,
    cell: usize,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        other.f.total_cmp(&self.f).then(other.cell.cmp(&self.cell))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Grid {
    /// An empty grid of cells of `h` metres over `bounds`.
    #[must_use]
    pub fn new(bounds: &Bounds, h: f64) -> Self {
        let size = bounds.max - bounds.min;
        let nx = ((size.x / h).ceil() as usize).max(1);
        let ny = ((size.y / h).ceil() as usize).max(1);
        Self {
            origin: bounds.min,
            h,
            nx,
            ny,
            blocked: vec![false; nx * ny],
        }
    }

    /// The centre of cell `c`.
    #[must_use]
    pub fn centre(&self, c: usize) -> DVec2 {
        let (i, j) = (c % self.nx, c / self.nx);
        self.origin + DVec2::new((i as f64 + 0.5) * self.h, (j as f64 + 0.5) * self.h)
    }

    /// The cell holding `p` (clamped to the grid).
    #[must_use]
    pub fn cell_of(&self, p: DVec2) -> usize {
        let v = (p - self.origin) / self.h;
        let i = (v.x.floor().max(0.0) as usize).min(self.nx - 1);
        let j = (v.y.floor().max(0.0) as usize).min(self.ny - 1);
        j * self.nx + i
    }

    /// Block every cell whose centre lies strictly inside `o`.
    pub fn add(&mut self, o: &Obstacle) {
        if o.radius <= 0.0 {
            return;
        }
        let lo = ((o.center - self.origin) / self.h - o.radius / self.h - 0.5).floor();
        let hi = ((o.center - self.origin) / self.h + o.radius / self.h - 0.5).ceil();
        let (i0, j0) = (lo.x.max(0.0) as usize, lo.y.max(0.0) as usize);
        let i1 = (hi.x.max(0.0) as usize).min(self.nx - 1);
        let j1 = (hi.y.max(0.0) as usize).min(self.ny - 1);
        let r2 = o.radius * o.radius;
        for j in j0..=j1 {
            for i in i0..=i1 {
                let c = j * self.nx + i;
                if (self.centre(c) - o.center).length_squared() < r2 {
                    self.blocked[c] = true;
                }
            }
        }
    }

    /// Whether cell `c` is blocked.
    #[must_use]
    pub fn is_blocked(&self, c: usize) -> bool {
        self.blocked[c]
    }

    /// A shortest 8-connected path of free cells from `from` to `to` (their own cells count as
    /// free), as points: `from`, the centres of the cells between, `to`. `None` when the
    /// blocked cells separate them.
    #[must_use]
    pub fn search(&self, from: DVec2, to: DVec2) -> Option<Vec<DVec2>> {
        let (s, g) = (self.cell_of(from), self.cell_of(to));
        let n = self.nx * self.ny;
        let free = |c: usize| c == s || c == g || !self.blocked[c];
        let octile = |c: usize| {
            let (dx, dy) = (
                (c % self.nx).abs_diff(g % self.nx) as f64,
                (c / self.nx).abs_diff(g / self.nx) as f64,
            );
            (dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)) * self.h
        };
        let mut cost = vec![f64::INFINITY; n];
        let mut parent = vec![usize::MAX; n];
        let mut heap = BinaryHeap::new();
        cost[s] = 0.0;
        heap.push(Open {
            f: octile(s),
            cell: s,
        });
        let diag = std::f64::consts::SQRT_2 * self.h;
        while let Some(Open { f, cell }) = heap.pop() {
            if cell == g {
                break;
            }
            if f > cost[cell] + octile(cell) + 1e-12 {
                continue;
            }
            let (i, j) = ((cell % self.nx) as i64, (cell / self.nx) as i64);
            for (di, dj) in MOVES {
                let (a, b) = (i + di, j + dj);
                if a < 0 || b < 0 || a >= self.nx as i64 || b >= self.ny as i64 {
                    continue;
                }
                let next = b as usize * self.nx + a as usize;
                if !free(next) {
                    continue;
                }
                let step = if di != 0 && dj != 0 {
                    // No squeezing diagonally between two blocked cells.
                    let side1 = j as usize * self.nx + a as usize;
                    let side2 = b as usize * self.nx + i as usize;
                    if !free(side1) || !free(side2) {
                        continue;
                    }
                    diag
                } else {
                    self.h
                };
                let c = cost[cell] + step;
                if c < cost[next] {
                    cost[next] = c;
                    parent[next] = cell;
                    heap.push(Open {
                        f: c + octile(next),
                        cell: next,
                    });
                }
            }
        }
        if !cost[g].is_finite() {
            return None;
        }
        Some(self.read_back(&parent, s, g, from, to))
    }

    /// The path from `from` to `to` through the centres of the cells between start cell `s`
    /// and goal cell `g`, read back along `parent`.
    fn read_back(
        &self,
        parent: &[usize],
        s: usize,
        g: usize,
        from: DVec2,
        to: DVec2,
    ) -> Vec<DVec2> {
        let mut cells = vec![g];
        while let Some(&c) = cells.last() {
            if c == s {
                break;
            }
            cells.push(parent[c]);
        }
        cells.reverse();
        let mut out = Vec::with_capacity(cells.len() + 2);
        out.push(from);
        out.extend(
            cells
                .iter()
                .skip(1)
                .take(cells.len().saturating_sub(2))
                .map(|&c| self.centre(c)),
        );
        out.push(to);
        out
    }
}
