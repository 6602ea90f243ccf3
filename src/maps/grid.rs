//! The grid of blocked and free cells, and its blocked cells merged into exact polygons.

use glam::DVec2;

use crate::error::Error;
use crate::geometry::Obstacle;
use crate::shape::{ring_area, Shape, Spec};

/// A grid of blocked and free cells.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Cells along x.
    pub width: usize,
    /// Cells along y.
    pub height: usize,
    /// `blocked[y * width + x]`.
    pub blocked: Vec<bool>,
    /// Metres per cell.
    pub resolution: f64,
    /// Scene position of the grid's corner `(0, 0)`.
    pub origin: DVec2,
}

/// One case of a `.scen` file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// Start cell centre (scene coordinates).
    pub start: DVec2,
    /// Goal cell centre.
    pub goal: DVec2,
    /// The file's optimal 8-connected length (cells).
    pub optimal: f64,
}

/// The largest grid read: 4096 x 4096 cells.
pub const MAX_CELLS: usize = 4096 * 4096;

impl Grid {
    /// A grid of 1 m cells with its corner at the origin (Moving AI, any-angle).
    #[must_use]
    pub fn unit(width: usize, height: usize, blocked: Vec<bool>) -> Self {
        Self {
            width,
            height,
            blocked,
            resolution: 1.0,
            origin: DVec2::ZERO,
        }
    }

    /// [`Grid::bounds`] as a rectangle.
    #[must_use]
    pub fn rect(&self) -> crate::geometry::Bounds {
        let b = self.bounds();
        crate::geometry::Bounds {
            min: DVec2::new(b[0], b[1]),
            max: DVec2::new(b[2], b[3]),
        }
    }

    fn at(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && (x as usize) < self.width
            && (y as usize) < self.height
            && self.blocked[y as usize * self.width + x as usize]
    }

    /// The scene rectangle `[xmin, ymin, xmax, ymax]` the grid covers.
    #[must_use]
    pub fn bounds(&self) -> [f64; 4] {
        let o = self.origin;
        let r = self.resolution;
        [
            o.x,
            o.y,
            o.x + self.width as f64 * r,
            o.y + self.height as f64 * r,
        ]
    }

    /// Whether the cell holding scene point `p` is free (and inside the grid).
    #[must_use]
    pub fn free_at(&self, p: DVec2) -> bool {
        let q = (p - self.origin) / self.resolution;
        let (x, y) = (q.x.floor(), q.y.floor());
        x >= 0.0
            && y >= 0.0
            && (x as usize) < self.width
            && (y as usize) < self.height
            && !self.at(x as i64, y as i64)
    }

    /// The blocked cells as polygons with holes, in scene coordinates: `(outer, holes)`.
    ///
    /// Every blocked cell side that faces a free cell (or the grid's edge) is an edge, directed
    /// with the blocked cell on its left; the edges are joined into loops (at a corner shared by
    /// two diagonal blocked cells, the loop turns left, so the cells stay apart), collinear
    /// runs are merged, counter-clockwise loops are outlines and clockwise ones holes, and each
    /// hole goes to the smallest outline that holds it.
    #[must_use]
    pub fn polygons(&self) -> Vec<(Vec<DVec2>, Vec<Vec<DVec2>>)> {
        let (out, count) = self.boundary_edges();
        let loops = trace_loops(out);
        debug_assert!(count >= loops.iter().map(Vec::len).sum::<usize>());
        let (outers, holes) = self.rings(loops);
        self.nest(&outers, holes)
    }

    /// The directed unit edges between blocked and free cells (blocked on the left), by
    /// start vertex, and how many.
    fn boundary_edges(&self) -> (Edges, usize) {
        let (w, h) = (self.width as i64, self.height as i64);
        let mut out = Edges::new();
        let mut count = 0usize;
        for y in 0..h {
            for x in 0..w {
                if !self.at(x, y) {
                    continue;
                }
                let mut add = |a: (i64, i64), b: (i64, i64)| {
                    out.entry(a).or_default().push(b);
                    count += 1;
                };
                if !self.at(x, y - 1) {
                    add((x, y), (x + 1, y));
                }
                if !self.at(x + 1, y) {
                    add((x + 1, y), (x + 1, y + 1));
                }
                if !self.at(x, y + 1) {
                    add((x + 1, y + 1), (x, y + 1));
                }
                if !self.at(x - 1, y) {
                    add((x, y + 1), (x, y));
                }
            }
        }
        (out, count)
    }

    /// Each loop's corners (collinear runs merged) in scene coordinates: the outlines
    /// (counter-clockwise) with their areas, and the holes (clockwise).
    fn rings(&self, loops: Vec<Vec<(i64, i64)>>) -> (Vec<Outline>, Vec<Vec<DVec2>>) {
        let scene =
            |v: (i64, i64)| self.origin + DVec2::new(v.0 as f64, v.1 as f64) * self.resolution;
        let mut outers: Vec<Outline> = Vec::new();
        let mut holes: Vec<Vec<DVec2>> = Vec::new();
        for ring in loops {
            let n = ring.len();
            let corners: Vec<(i64, i64)> = (0..n)
                .filter(|&i| {
                    let (p, v, q) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
                    (v.0 - p.0) * (q.1 - v.1) - (v.1 - p.1) * (q.0 - v.0) != 0
                })
                .map(|i| ring[i])
                .collect();
            let pts: Vec<DVec2> = corners.into_iter().map(scene).collect();
            let area = ring_area(&pts);
            if area > 0.0 {
                outers.push((pts, area));
            } else if area < 0.0 {
                holes.push(pts);
            }
        }
        (outers, holes)
    }

    /// Each hole given to the smallest outline that holds it.
    fn nest(
        &self,
        outers: &[Outline],
        holes: Vec<Vec<DVec2>>,
    ) -> Vec<(Vec<DVec2>, Vec<Vec<DVec2>>)> {
        let mut result: Vec<(Vec<DVec2>, Vec<Vec<DVec2>>)> = outers
            .iter()
            .map(|(p, _)| (p.clone(), Vec::new()))
            .collect();
        let shapes: Vec<Shape> = outers
            .iter()
            .map(|(p, _)| {
                Shape::new(Spec::Polygon {
                    rings: vec![p.clone()],
                })
            })
            .collect();
        for hole in holes {
            // A point inside the hole: a quarter cell to the right of its first edge's middle
            // (a hole runs clockwise, its free inside on the right).
            let (a, b) = (hole[0], hole[1]);
            let d = (b - a).normalize_or_zero();
            let probe = (a + b) / 2.0 + DVec2::new(d.y, -d.x) * (0.25 * self.resolution);
            let owner = (0..outers.len())
                .filter(|&k| shapes[k].contains(probe))
                .min_by(|&i, &j| outers[i].1.total_cmp(&outers[j].1));
            if let Some(k) = owner {
                result[k].1.push(hole);
            }
        }
        result
    }

    /// The polygons as obstacles (anchor: each outline's first vertex).
    #[must_use]
    pub fn obstacles(&self) -> Vec<Obstacle> {
        self.polygons()
            .into_iter()
            .map(|(outer, holes)| {
                let anchor = outer[0];
                let mut rings = vec![outer.iter().map(|p| *p - anchor).collect::<Vec<_>>()];
                rings.extend(
                    holes
                        .iter()
                        .map(|h| h.iter().map(|p| *p - anchor).collect::<Vec<_>>()),
                );
                let mut written = vec![outer];
                written.extend(holes);
                Obstacle::shaped(
                    anchor,
                    Shape::new(Spec::Polygon { rings }).with_source(anchor, written),
                )
            })
            .collect()
    }
}

/// An outline's corners and its area.
type Outline = (Vec<DVec2>, f64);

/// Directed unit edges by start vertex.
type Edges = std::collections::HashMap<(i64, i64), Vec<(i64, i64)>>;

/// The edges walked into closed loops, turning left where a vertex offers a choice (then
/// straight on, then right), each loop split where it visits a vertex twice.
fn trace_loops(mut out: Edges) -> Vec<Vec<(i64, i64)>> {
    let mut loops: Vec<Vec<(i64, i64)>> = Vec::new();
    let mut starts: Vec<(i64, i64)> = out.keys().copied().collect();
    starts.sort_unstable();
    for s in starts {
        while let Some(next) = out.get_mut(&s).and_then(Vec::pop) {
            let mut ring = vec![s];
            let (mut prev, mut at) = (s, next);
            while at != s {
                ring.push(at);
                let d = (at.0 - prev.0, at.1 - prev.1);
                let options = out.get_mut(&at).expect("every edge's end starts another");
                // Prefer a left turn, then straight on, then right.
                let left = (at.0 - d.1, at.1 + d.0);
                let straight = (at.0 + d.0, at.1 + d.1);
                let k = options
                    .iter()
                    .position(|v| *v == left)
                    .or_else(|| options.iter().position(|v| *v == straight))
                    .unwrap_or(0);
                let n = options.swap_remove(k);
                prev = at;
                at = n;
            }
            split_at_repeats(ring, &mut loops);
        }
    }
    loops
}

/// Cut a loop that passes a vertex twice (two blocked cells of one region touching at a
/// corner) into loops that pass each vertex once: the pieces between the two visits.
fn split_at_repeats(ring: Vec<(i64, i64)>, out: &mut Vec<Vec<(i64, i64)>>) {
    use std::collections::HashMap;
    let mut stack: Vec<(i64, i64)> = Vec::with_capacity(ring.len());
    let mut at: HashMap<(i64, i64), usize> = HashMap::new();
    for v in ring {
        if let Some(&p) = at.get(&v) {
            let piece: Vec<(i64, i64)> = stack.drain(p..).collect();
            for u in &piece {
                at.remove(u);
            }
            out.push(piece);
        }
        at.insert(v, stack.len());
        stack.push(v);
    }
    if stack.len() >= 3 {
        out.push(stack);
    }
}

pub(super) fn bad(what: &str, why: String) -> Error {
    Error::Invalid(format!("{what}: {why}"))
}
