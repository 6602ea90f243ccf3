//! Which obstacles can act on a point: a uniform-grid index over the influence discs.
//!
//! - [`ObstacleSet`]: the scene's obstacles plus an optional grid; [`ObstacleSet::candidates`]
//!   lists, in ascending index order, every obstacle whose influence disc (radius `r + rho0`)
//!   may contain the query point.
//! - [`ObstacleSet::nearest_distance`]: the exact smallest surface distance to any obstacle
//!   (an R*-tree answers it beyond the influence radius).
//! - [`ObstacleSet::segment_free`]: whether a segment touches no obstacle (RRT edges).
//!
//! Because candidates come in index order and non-contributing obstacles add nothing, a plan
//! through the grid is bit-for-bit the plan of the linear scan (tested in `tests/spatial.rs`).

use glam::DVec2;
use rstar::{PointDistance, RTree, RTreeObject, AABB};

use crate::geometry::{distance_point_circle, min_num, shape_beyond, Obstacle};

/// An obstacle in the R*-tree: its bounding box, distance = to the surface.
#[derive(Debug, Clone)]
struct Item(Obstacle);

impl RTreeObject for Item {
    type Envelope = AABB<[f64; 2]>;
    fn envelope(&self) -> Self::Envelope {
        let (lo, hi) = self.0.bbox();
        AABB::from_corners([lo.x, lo.y], [hi.x, hi.y])
    }
}

impl PointDistance for Item {
    /// Squared distance from `p` to the obstacle (0 inside).
    fn distance_2(&self, p: &[f64; 2]) -> f64 {
        let d = distance_point_circle(DVec2::new(p[0], p[1]), &self.0).max(0.0);
        d * d
    }
}

/// Scenes with more obstacles than this use the grid automatically.
pub const AUTO_INDEX_THRESHOLD: usize = 48;
/// Upper bound on grid cells, so a sparse scene spread far apart cannot exhaust memory.
const MAX_CELLS: usize = 1 << 22;
/// Upper bound on stored (cell, obstacle) entries; beyond it the set falls back to scanning.
const MAX_ENTRIES: usize = 1 << 24;

#[derive(Debug, Clone)]
struct Grid {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    /// `starts[k]..starts[k + 1]` indexes `items` for cell `k` (compressed rows).
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    fn build(obstacles: &[Obstacle], reach: f64) -> Option<Self> {
        if obstacles.is_empty() {
            return None;
        }
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        for o in obstacles {
            let (a, b) = o.bbox();
            lo = lo.min(a - DVec2::splat(reach));
            hi = hi.max(b + DVec2::splat(reach));
        }
        let span = hi - lo;
        // A cell about the size of the influence radius, coarsened if the extent is huge.
        let mut cell = reach.max(1e-9);
        let min_cell = ((span.x * span.y) / MAX_CELLS as f64).sqrt();
        if min_cell.is_finite() && cell < min_cell {
            cell = min_cell;
        }
        let nx = ((span.x / cell).floor() as usize + 1).max(1);
        let ny = ((span.y / cell).floor() as usize + 1).max(1);
        if nx.checked_mul(ny)? > MAX_CELLS * 2 {
            return None;
        }
        let cell_range = |o: &Obstacle| {
            let (a, b) = o.bbox();
            let a = ((a - DVec2::splat(reach) - lo) / cell).floor();
            let b = ((b + DVec2::splat(reach) - lo) / cell).floor();
            let clamp = |v: f64, n: usize| (v.max(0.0) as usize).min(n - 1);
            (
                clamp(a.x, nx),
                clamp(b.x, nx),
                clamp(a.y, ny),
                clamp(b.y, ny),
            )
        };
        let mut counts = vec![0u32; nx * ny + 1];
        let mut total = 0usize;
        for o in obstacles {
            let (x0, x1, y0, y1) = cell_range(o);
            total += (x1 - x0 + 1) * (y1 - y0 + 1);
            if total > MAX_ENTRIES {
                return None;
            }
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
        let mut items = vec![0u32; total];
        // Obstacles are visited in index order, so every cell's list is ascending.
        for (i, o) in obstacles.iter().enumerate() {
            let (x0, x1, y0, y1) = cell_range(o);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let k = y * nx + x;
                    items[fill[k] as usize] = i as u32;
                    fill[k] += 1;
                }
            }
        }
        Some(Self {
            origin: lo,
            cell,
            nx,
            ny,
            starts,
            items,
        })
    }

    fn cell_items(&self, q: DVec2) -> &[u32] {
        let p = (q - self.origin) / self.cell;
        if !(p.x >= 0.0 && p.y >= 0.0) {
            return &[];
        }
        let (x, y) = (p.x as usize, p.y as usize);
        if x >= self.nx || y >= self.ny {
            return &[];
        }
        let k = y * self.nx + x;
        &self.items[self.starts[k] as usize..self.starts[k + 1] as usize]
    }
}

/// The scene's obstacles, queried by position.
#[derive(Debug, Clone)]
pub struct ObstacleSet {
    obstacles: Vec<Obstacle>,
    reach: f64,
    grid: Option<Grid>,
    /// The R*-tree for nearest distances beyond the reach, built on first use (most sets —
    /// a LiDAR's view rebuilt every step — never need it).
    tree: std::sync::OnceLock<Option<RTree<Item>>>,
}

/// Candidate obstacles for one query point, in ascending index order.
pub enum Candidates<'a> {
    /// Every obstacle (no index).
    All(std::slice::Iter<'a, Obstacle>),
    /// The grid cell's list.
    Cell(&'a [Obstacle], std::slice::Iter<'a, u32>),
}

impl<'a> Iterator for Candidates<'a> {
    type Item = &'a Obstacle;
    #[inline]
    fn next(&mut self) -> Option<&'a Obstacle> {
        match self {
            Candidates::All(it) => it.next(),
            Candidates::Cell(all, it) => it.next().map(|&i| &all[i as usize]),
        }
    }
}

impl ObstacleSet {
    /// Index `obstacles` for queries within `reach` (the influence radius rho0) of their surface.
    /// The grid is built when there are more than [`AUTO_INDEX_THRESHOLD`] obstacles.
    #[must_use]
    pub fn new(obstacles: &[Obstacle], reach: f64) -> Self {
        Self::with_index(obstacles, reach, obstacles.len() > AUTO_INDEX_THRESHOLD)
    }

    /// As [`ObstacleSet::new`], choosing explicitly whether to build the grid.
    #[must_use]
    pub fn with_index(obstacles: &[Obstacle], reach: f64, index: bool) -> Self {
        let grid = if index {
            Grid::build(obstacles, reach)
        } else {
            None
        };
        Self {
            obstacles: obstacles.to_vec(),
            reach,
            grid,
            tree: std::sync::OnceLock::new(),
        }
    }

    /// All obstacles, in scene order.
    #[must_use]
    pub fn all(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Whether queries go through the grid.
    #[must_use]
    pub fn is_indexed(&self) -> bool {
        self.grid.is_some()
    }

    /// Every obstacle whose surface may be within `reach` of `q` (a superset, index order).
    #[must_use]
    pub fn candidates(&self, q: DVec2) -> Candidates<'_> {
        match &self.grid {
            None => Candidates::All(self.obstacles.iter()),
            Some(g) => Candidates::Cell(&self.obstacles, g.cell_items(q).iter()),
        }
    }

    /// Indices of [`ObstacleSet::candidates`], ascending.
    pub fn candidate_indices(&self, q: DVec2) -> Box<dyn Iterator<Item = usize> + '_> {
        match &self.grid {
            None => Box::new(0..self.obstacles.len()),
            Some(g) => Box::new(g.cell_items(q).iter().map(|&i| i as usize)),
        }
    }

    /// Smallest surface distance from `q` to an obstacle, exact when it is `<= reach`;
    /// otherwise some value `> reach` (possibly infinite). Enough for Eq. (11) and collisions.
    #[must_use]
    pub fn nearest_distance_capped(&self, q: DVec2) -> f64 {
        // A shape whose bounding box is farther than the nearest so far cannot be nearer
        // (ours): the same minimum without its distance.
        self.candidates(q).fold(f64::INFINITY, |best, o| {
            if shape_beyond(q, o, best) {
                best
            } else {
                min_num(best, distance_point_circle(q, o))
            }
        })
    }

    /// Whether `q` lies on or inside an obstacle's disc: `nearest_distance_capped(q) <= 0`,
    /// decided the same way for every `q`, but without a square root unless `q` is within a
    /// relative 1e-12 of a circle (the per-step collision judge of every run).
    #[must_use]
    pub fn touches(&self, q: DVec2) -> bool {
        self.candidates(q).any(|o| {
            if !o.is_disc() {
                return !shape_beyond(q, o, 0.0) && distance_point_circle(q, o) <= 0.0;
            }
            let s = (q - o.center).length_squared();
            let r2 = o.radius * o.radius;
            if s < r2 * (1.0 - 1e-12) {
                true
            } else if s > r2 * (1.0 + 1e-12) {
                false
            } else {
                distance_point_circle(q, o) <= 0.0
            }
        })
    }

    /// Exact smallest surface distance from `q` to any obstacle (`inf` with no obstacles).
    #[must_use]
    pub fn nearest_distance(&self, q: DVec2) -> f64 {
        let near = self.nearest_distance_capped(q);
        if near <= self.reach {
            return near;
        }
        let tree = self.tree.get_or_init(|| {
            self.grid
                .as_ref()
                .map(|_| RTree::bulk_load(self.obstacles.iter().cloned().map(Item).collect()))
        });
        if let Some(tree) = tree {
            // Outside every influence disc: the tree finds the nearest surface exactly.
            return tree
                .nearest_neighbor(&[q.x, q.y])
                .map_or(f64::INFINITY, |d| distance_point_circle(q, &d.0));
        }
        self.obstacles
            .iter()
            .map(|o| distance_point_circle(q, o))
            .fold(f64::INFINITY, min_num)
    }

    /// True when the segment `a`-`b` touches no obstacle disc. Exact: with the grid, a segment
    /// no longer than `reach` can only touch obstacles that are candidates of `a`.
    #[must_use]
    pub fn segment_free(&self, a: DVec2, b: DVec2) -> bool {
        use crate::geometry::segment_intersects_circle;
        let mut free = true;
        self.for_each_near_segment(a, b, |o| {
            if free && segment_intersects_circle(a, b, o) {
                free = false;
            }
        });
        free
    }

    /// Whether `pred` holds for some obstacle that can touch the segment `a`-`b`, stopping at
    /// the first (same candidates as [`ObstacleSet::for_each_near_segment`]).
    pub fn any_near_segment(
        &self,
        a: DVec2,
        b: DVec2,
        mut pred: impl FnMut(&Obstacle) -> bool,
    ) -> bool {
        let len = (b - a).length();
        let samples = (len / self.reach).ceil();
        if self.grid.is_none() || samples.is_nan() || samples >= 1e5 {
            return self.obstacles.iter().any(pred);
        }
        let n = samples as usize;
        (0..=n).any(|k| {
            let t = if n == 0 { 0.0 } else { k as f64 / n as f64 };
            self.candidates(a + (b - a) * t).any(&mut pred)
        })
    }

    /// Call `f` for every obstacle that can touch the segment `a`-`b` (some more than once):
    /// all obstacles without the grid, else the candidates of points spaced `reach` apart along
    /// the segment. Exact: a point where an obstacle touches the segment lies within
    /// `reach / 2` of a sample, so that obstacle is a candidate of the sample.
    pub fn for_each_near_segment(&self, a: DVec2, b: DVec2, mut f: impl FnMut(&Obstacle)) {
        let len = (b - a).length();
        let samples = (len / self.reach).ceil();
        if self.grid.is_none() || samples.is_nan() || samples >= 1e5 {
            self.obstacles.iter().for_each(f);
            return;
        }
        let n = samples as usize;
        for k in 0..=n {
            let t = if n == 0 { 0.0 } else { k as f64 / n as f64 };
            for o in self.candidates(a + (b - a) * t) {
                f(o);
            }
        }
    }
}
