//! Ours: the map the vehicle builds from what its laser sees, an occupancy grid in log-odds
//! (the navigation stacks' standard).
//!
//! - [`OccupancyGrid`]: the grid, in chunks of 32 x 32 cells created where a beam passes; one
//!   update per scan, the confirmed cells as discs for the planners ([`GridUpdate`]).
//! - [`replay`], [`facings`]: the grid a vehicle built along a finished run (the page's layer),
//!   and where its laser faced at each point.
//! - [`L_HIT`], [`L_MISS`], [`L_MIN`], [`L_MAX`], [`L_OCCUPIED`], [`L_FREE`], [`REFINE`],
//!   [`REACH_CELLS`]: the log-odds and the limits.
//!
//! How and why (the update, what the planners meet): docs/design/occupancy.md.

use std::collections::HashMap;

use glam::DVec2;

use crate::geometry::{Bounds, Obstacle};
use crate::world::Scan;

/// Log-odds gained by the cell of a hit (p = 0.7).
pub const L_HIT: f32 = 0.847_298;
/// Log-odds gained by a cell a beam passes through (p = 0.4).
pub const L_MISS: f32 = -0.405_465;
/// The lowest log-odds a cell keeps (p = 0.12).
pub const L_MIN: f32 = -2.0;
/// The highest log-odds a cell keeps (p = 0.97).
pub const L_MAX: f32 = 3.5;
/// At or above: occupied (p = 0.82: two hits with no miss between).
pub const L_OCCUPIED: f32 = 1.5;
/// At or below: free (p = 0.31: two misses).
pub const L_FREE: f32 = -0.8;
/// Most cells one beam clears.
pub const REACH_CELLS: usize = 4096;
/// How far (m) a confirmed cell's centre must move, or its radius shrink, for its disc to be
/// replaced.
pub const REFINE: f64 = 0.002;
/// Added to every cell's disc (m).
const EXTRA: f64 = 0.001;

const CHUNK: i64 = 32;

/// What the grid knows of one cell.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Cell {
    /// Log-odds of being occupied (0 = unknown).
    pub logodds: f32,
    /// Hits gathered.
    pub hits: u32,
    /// Sum of the hits' offsets from the cell's centre (m).
    sum: DVec2,
    /// The scan that last updated it (each scan updates a cell once).
    stamp: u32,
    /// Hit by the current scan.
    hit_now: bool,
    /// The planner's index of its disc, plus one (0: none yet).
    emitted: u32,
}

/// The state of a cell, as the page draws it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// Log-odds at or above [`L_OCCUPIED`].
    Occupied,
    /// Log-odds at or below [`L_FREE`].
    Free,
    /// Anything between.
    Unknown,
}

impl Cell {
    /// Occupied, free or unknown.
    #[must_use]
    pub fn state(&self) -> State {
        if self.logodds >= L_OCCUPIED {
            State::Occupied
        } else if self.logodds <= L_FREE {
            State::Free
        } else {
            State::Unknown
        }
    }
}

/// The discs one scan added to the planner's world, and those it refined.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct GridUpdate {
    /// New discs, in the order of their indices (appended after every earlier one).
    pub new: Vec<Obstacle>,
    /// Discs replaced: (index, the refined disc).
    pub changed: Vec<(usize, Obstacle)>,
}

/// The occupancy grid.
#[derive(Debug, Clone)]
pub struct OccupancyGrid {
    cell: f64,
    noise: f64,
    bounds: Option<Bounds>,
    /// Where each chunk's cells are in `cells`.
    chunks: HashMap<(i64, i64), usize>,
    /// The cells, chunk after chunk (`CHUNK * CHUNK` each).
    store: Vec<Cell>,
    /// The last chunk looked up and its offset in `store` (beams walk chunk by chunk).
    last: Option<((i64, i64), usize)>,
    /// A beam's cells (reused).
    scratch: Vec<(i64, i64)>,
    scans: u32,
    /// The cell of each disc given to the planner, and the disc.
    emitted: Vec<((i64, i64), Obstacle)>,
}

impl OccupancyGrid {
    /// An empty grid of square cells of side `cell` (m) for a laser of range noise `noise`
    /// (m, one deviation); beams clear cells only inside `bounds` when given.
    #[must_use]
    pub fn new(cell: f64, noise: f64, bounds: Option<Bounds>) -> Self {
        Self {
            cell,
            noise,
            bounds,
            chunks: HashMap::new(),
            store: Vec::new(),
            last: None,
            scratch: Vec::new(),
            scans: 0,
            emitted: Vec::new(),
        }
    }

    /// The cell side (m).
    #[must_use]
    pub fn cell_size(&self) -> f64 {
        self.cell
    }

    /// The cell holding point `p`.
    #[must_use]
    pub fn key(&self, p: DVec2) -> (i64, i64) {
        (
            (p.x / self.cell).floor() as i64,
            (p.y / self.cell).floor() as i64,
        )
    }

    /// The centre of cell `k`.
    #[must_use]
    pub fn centre(&self, k: (i64, i64)) -> DVec2 {
        DVec2::new(
            (k.0 as f64 + 0.5) * self.cell,
            (k.1 as f64 + 0.5) * self.cell,
        )
    }

    /// What the grid knows of cell `k` (a default, unknown cell when never touched).
    #[must_use]
    pub fn get(&self, k: (i64, i64)) -> Cell {
        let (c, i) = split(k);
        self.chunks
            .get(&c)
            .map_or_else(Cell::default, |&at| self.store[at + i])
    }

    fn get_mut(&mut self, k: (i64, i64)) -> &mut Cell {
        let (c, i) = split(k);
        let at = match self.last {
            Some((lc, at)) if lc == c => at,
            _ => {
                let next = self.store.len();
                let at = *self.chunks.entry(c).or_insert(next);
                if at == next {
                    self.store
                        .resize(next + (CHUNK * CHUNK) as usize, Cell::default());
                }
                self.last = Some((c, at));
                at
            }
        };
        &mut self.store[at + i]
    }

    /// Every cell touched so far, with its key.
    pub fn cells(&self) -> impl Iterator<Item = ((i64, i64), Cell)> + '_ {
        let n = (CHUNK * CHUNK) as usize;
        self.chunks.iter().flat_map(move |(&(cx, cy), &at)| {
            self.store[at..at + n]
                .iter()
                .enumerate()
                .filter_map(move |(i, c)| {
                    (c.stamp != 0).then_some((
                        (cx * CHUNK + i as i64 % CHUNK, cy * CHUNK + i as i64 / CHUNK),
                        *c,
                    ))
                })
        })
    }

    /// The discs given to the planner so far (index order).
    #[must_use]
    pub fn discs(&self) -> Vec<Obstacle> {
        self.emitted.iter().map(|(_, o)| o.clone()).collect()
    }

    /// The part of the beam from `a` to `b` inside the bounds, as parameters `[t0, t1]` of
    /// `a + t (b - a)`, or `None` when it misses them.
    fn clip(&self, a: DVec2, b: DVec2) -> Option<(f64, f64)> {
        let Some(bd) = self.bounds else {
            return Some((0.0, 1.0));
        };
        let d = b - a;
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for (p, dp, lo, hi) in [
            (a.x, d.x, bd.min.x, bd.max.x),
            (a.y, d.y, bd.min.y, bd.max.y),
        ] {
            if dp == 0.0 {
                if p < lo || p > hi {
                    return None;
                }
                continue;
            }
            let (mut u, mut v) = ((lo - p) / dp, (hi - p) / dp);
            if u > v {
                std::mem::swap(&mut u, &mut v);
            }
            t0 = t0.max(u);
            t1 = t1.min(v);
        }
        (t0 <= t1).then_some((t0, t1))
    }

    /// The cells the beam from `a` along unit `dir` crosses before distance `until` (m), each
    /// with the distance at which it enters (Amanatides & Woo 1987), limited to
    /// [`REACH_CELLS`] cells and to the bounds.
    pub fn crossed(&self, a: DVec2, dir: DVec2, until: f64) -> Vec<((i64, i64), f64)> {
        let mut out = Vec::new();
        self.walk(a, dir, until, |k, s| out.push((k, s)));
        out
    }

    /// [`Self::crossed`], calling `visit(cell, entry distance)` for each cell in order.
    fn walk(&self, a: DVec2, dir: DVec2, until: f64, mut visit: impl FnMut((i64, i64), f64)) {
        if until <= 0.0 {
            return;
        }
        let Some((t0, t1)) = self.clip(a, a + dir * until) else {
            return;
        };
        let (s0, s1) = (t0 * until, t1 * until);
        let start = a + dir * s0;
        let mut k = self.key(start);
        let c = self.cell;
        let step = |d: f64| if d > 0.0 { 1 } else { -1 };
        let (sx, sy) = (step(dir.x), step(dir.y));
        let next_edge = |i: i64, s: i64| {
            if s > 0 {
                (i + 1) as f64 * c
            } else {
                i as f64 * c
            }
        };
        let along = |p: f64, e: f64, d: f64| if d == 0.0 { f64::INFINITY } else { (e - p) / d };
        let mut tx = s0 + along(start.x, next_edge(k.0, sx), dir.x);
        let mut ty = s0 + along(start.y, next_edge(k.1, sy), dir.y);
        let dx = if dir.x == 0.0 {
            f64::INFINITY
        } else {
            c / dir.x.abs()
        };
        let dy = if dir.y == 0.0 {
            f64::INFINITY
        } else {
            c / dir.y.abs()
        };
        let mut enter = s0;
        let mut count = 0;
        while enter < s1 && count < REACH_CELLS {
            visit(k, enter);
            count += 1;
            if tx < ty {
                enter = tx;
                tx += dx;
                k.0 += sx;
            } else {
                enter = ty;
                ty += dy;
                k.1 += sy;
            }
        }
    }

    /// Update the grid with one scan; returns the discs the planner gains or sees refined.
    #[inline(never)]
    pub fn update(&mut self, scan: &Scan) -> GridUpdate {
        self.scans += 1;
        let stamp = self.scans;
        let o = scan.origin;
        // Occupied first: every hit cell of this scan, once, and each hit's offset.
        let mut hit_cells: Vec<(i64, i64)> = Vec::new();
        for b in scan.beams.iter().filter(|b| b.hit) {
            let p = b.end(o);
            if let Some(bd) = &self.bounds {
                if p.x < bd.min.x || p.x > bd.max.x || p.y < bd.min.y || p.y > bd.max.y {
                    continue;
                }
            }
            let k = self.key(p);
            let centre = self.centre(k);
            let cell = self.get_mut(k);
            cell.hits += 1;
            cell.sum += p - centre;
            if !cell.hit_now {
                cell.hit_now = true;
                cell.stamp = stamp;
                cell.logodds = (cell.logodds + L_HIT).min(L_MAX);
                hit_cells.push(k);
            }
        }
        // Free along every beam, up to one cell before its hit (to its reach without one).
        for b in &scan.beams {
            let until = if b.hit { b.range - self.cell } else { b.range };
            let mut keys = std::mem::take(&mut self.scratch);
            keys.clear();
            self.walk(o, b.dir, until, |k, _| keys.push(k));
            for &k in &keys {
                let cell = self.get_mut(k);
                if cell.hit_now || cell.stamp == stamp {
                    continue;
                }
                cell.stamp = stamp;
                cell.logodds = (cell.logodds + L_MISS).max(L_MIN);
            }
            self.scratch = keys;
        }
        // What the planner gains.
        let mut up = GridUpdate::default();
        for k in hit_cells {
            let centre = self.centre(k);
            let noise = self.noise;
            let next = self.emitted.len() as u32 + 1;
            let cell = self.get_mut(k);
            cell.hit_now = false;
            if cell.logodds < L_OCCUPIED {
                continue;
            }
            let mean = centre + cell.sum / f64::from(cell.hits);
            let radius = 3.0 * noise / f64::from(cell.hits).sqrt() + EXTRA;
            let disc = Obstacle::disc(mean, radius);
            if cell.emitted == 0 {
                cell.emitted = next;
                self.emitted.push((k, disc.clone()));
                up.new.push(disc);
            } else {
                let i = (cell.emitted - 1) as usize;
                let old = &self.emitted[i].1;
                if (old.center - mean).length() > REFINE || old.radius - radius > REFINE {
                    self.emitted[i].1 = disc.clone();
                    up.changed.push((i, disc));
                }
            }
        }
        up
    }
}

/// The chunk of cell `k` and the cell's place in it.
fn split(k: (i64, i64)) -> ((i64, i64), usize) {
    let c = (k.0.div_euclid(CHUNK), k.1.div_euclid(CHUNK));
    let i = k.1.rem_euclid(CHUNK) * CHUNK + k.0.rem_euclid(CHUNK);
    (c, i as usize)
}

/// Where the vehicle faces at each point of `path` (radians): `start_heading`, else toward
/// `goal`, then the direction of the last step that moved (a wait keeps it) — the laser's
/// frame for the scan at that point.
#[must_use]
pub fn facings(path: &[DVec2], start_heading: Option<f64>, goal: DVec2) -> Vec<f64> {
    let mut out = Vec::with_capacity(path.len());
    let Some(&start) = path.first() else {
        return out;
    };
    let mut f = crate::world::initial_facing(start_heading, start, goal);
    out.push(f);
    for w in path.windows(2) {
        let d = w[1] - w[0];
        if d != DVec2::ZERO {
            f = libm::atan2(d.y, d.x);
        }
        out.push(f);
    }
    out
}

/// The grid a vehicle with the physical laser builds along `path` in scenario `s` (point `k`
/// at `times[k]` when given, else everything stands still): scan `k` from `path[k]` facing as
/// [`facings`] says, with noise stream `k`, as the planner's own loop takes them. For showing
/// what the robot saw after a run (the page's layer); the planner keeps its own grid.
#[must_use]
pub fn replay(s: &crate::scenario::Scenario, path: &[DVec2], times: &[f64]) -> OccupancyGrid {
    let p = &s.params;
    let bounds = s.bounds_rect();
    let mut grid = OccupancyGrid::new(p.lidar_grid.max(0.05), p.lidar_noise, Some(bounds));
    if p.lidar_beams == 0 {
        return grid;
    }
    let motion = crate::world::Motion::of(s);
    let heads = facings(path, s.start_heading, s.goal);
    for (k, (&q, &f)) in path.iter().zip(&heads).enumerate() {
        let t = times.get(k).copied().unwrap_or(0.0);
        let now = motion.discs_at(&s.obstacles, &bounds, t);
        grid.update(&crate::world::laser_scan(q, f, &now, p, k as u64));
    }
    grid
}
