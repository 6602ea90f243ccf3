//! Ours (issue 34, part 4): occupancy-grid maps as worlds of polygons.
//!
//! - [`Grid`]: blocked cells of a `width` x `height` grid; cell `(x, y)` is the square
//!   `[x, x+1] x [y, y+1]` times `resolution`, shifted by `origin`.
//! - [`Grid::polygons`]: the blocked cells merged into exact polygons along cell edges (no
//!   dilation): one polygon per region, with its holes; two regions that touch only at a corner
//!   stay two polygons that share the corner point (a path cannot squeeze between them).
//! - [`read_movingai`]: a Moving AI `.map` (octile; `.`, `G`, `S` passable; `@`, `O`, `T`, `W`
//!   blocked); cell `(x, y)` is `[x, x+1] x [y, y+1]` with y counted as in the file (row 0 is
//!   y 0).
//! - [`read_scen`]: a Moving AI `.scen`: cases with start, goal (cell centres) and the optimal
//!   8-connected length.
//! - [`read_ros`]: a ROS `map_server` map (YAML + PGM or PNG): `resolution`, `origin`,
//!   `occupied_thresh`, `free_thresh`, `negate`, trinary mode; unknown cells blocked or free.
//! - [`read_anyangle`]: the grid of the any-angle problems (0/1 cells, start and end on grid
//!   vertices).

use std::path::Path;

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
        use std::collections::HashMap;
        let (w, h) = (self.width as i64, self.height as i64);
        // Directed unit edges by start vertex.
        let mut out: HashMap<(i64, i64), Vec<(i64, i64)>> = HashMap::new();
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
        debug_assert!(count >= loops.iter().map(Vec::len).sum::<usize>());
        // Merge collinear runs, to scene coordinates.
        let scene =
            |v: (i64, i64)| self.origin + DVec2::new(v.0 as f64, v.1 as f64) * self.resolution;
        let mut outers: Vec<(Vec<DVec2>, f64)> = Vec::new();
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

fn bad(what: &str, why: String) -> Error {
    Error::Invalid(format!("{what}: {why}"))
}

fn header_number(lines: &mut std::str::Lines<'_>, key: &str, what: &str) -> Result<usize, Error> {
    let line = lines
        .next()
        .ok_or_else(|| bad(what, format!("ends before its `{key}` line")))?;
    let mut it = line.split_whitespace();
    match (it.next(), it.next().map(str::parse::<usize>)) {
        (Some(k), Some(Ok(v))) if k == key => Ok(v),
        _ => Err(bad(what, format!("expected `{key} N`, got `{line}`"))),
    }
}

/// A Moving AI `.map` (`type octile`, `height`, `width`, `map`, then the rows).
///
/// # Errors
/// A header that is not Moving AI's, a size above [`MAX_CELLS`], rows of the wrong length or
/// number, or a character the format does not define, each named with its line.
pub fn read_movingai(text: &str, what: &str) -> Result<Grid, Error> {
    let mut lines = text.lines();
    let first = lines.next().unwrap_or_default().trim();
    if !first.starts_with("type") {
        return Err(bad(
            what,
            format!("not a Moving AI map: expected `type octile` first, got `{first}`"),
        ));
    }
    let height = header_number(&mut lines, "height", what)?;
    let width = header_number(&mut lines, "width", what)?;
    if width == 0 || height == 0 || width.saturating_mul(height) > MAX_CELLS {
        return Err(bad(what, format!("a {width} x {height} grid: each side must be at least 1 and the grid at most {MAX_CELLS} cells")));
    }
    if lines.next().map(str::trim) != Some("map") {
        return Err(bad(what, "expected the line `map` after the header".into()));
    }
    let mut blocked = Vec::with_capacity(width * height);
    for y in 0..height {
        let row = lines
            .next()
            .ok_or_else(|| bad(what, format!("has {y} rows, its header says {height}")))?
            .trim_end_matches('\r');
        if row.chars().count() != width {
            return Err(bad(
                what,
                format!(
                    "row {y} has {} cells, the header says {width}",
                    row.chars().count()
                ),
            ));
        }
        for (x, c) in row.chars().enumerate() {
            blocked.push(match c {
                '.' | 'G' | 'S' => false,
                '@' | 'O' | 'T' | 'W' => true,
                other => {
                    return Err(bad(what, format!("row {y}, column {x}: `{other}` is not a Moving AI terrain (. G S passable, @ O T W blocked)")))
                }
            });
        }
    }
    Ok(Grid::unit(width, height, blocked))
}

/// The cases of a Moving AI `.scen` (`version 1`, then `bucket map width height sx sy gx gy
/// optimal` per line); points are cell centres.
///
/// # Errors
/// A line that does not have nine fields or whose numbers do not parse, named by its line.
pub fn read_scen(text: &str, what: &str) -> Result<Vec<Case>, Error> {
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with("version") {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        let f: Vec<&str> = if f.len() == 9 {
            f
        } else {
            line.split_whitespace().collect()
        };
        if f.len() < 9 {
            return Err(bad(what, format!("line {}: expected 9 fields (bucket, map, width, height, start x, y, goal x, y, optimal length), got {}", k + 1, f.len())));
        }
        let n = |i: usize| -> Result<f64, Error> {
            f[i].parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    bad(
                        what,
                        format!(
                            "line {}: field {} is not a number: `{}`",
                            k + 1,
                            i + 1,
                            f[i]
                        ),
                    )
                })
        };
        let l = f.len();
        out.push(Case {
            start: DVec2::new(n(l - 5)? + 0.5, n(l - 4)? + 0.5),
            goal: DVec2::new(n(l - 3)? + 0.5, n(l - 2)? + 0.5),
            optimal: n(l - 1)?,
        });
    }
    Ok(out)
}

/// The any-angle problems' grid file: `W H` then `H` rows of `W` 0/1 values (1 blocked); row
/// `y` of the file is cell row `y`.
///
/// # Errors
/// A size that is missing or too large, or a row of the wrong length.
pub fn read_anyangle(text: &str, what: &str) -> Result<Grid, Error> {
    let mut nums = text.split_whitespace().map(str::parse::<i64>);
    let mut next = |name: &str| -> Result<i64, Error> {
        match nums.next() {
            Some(Ok(v)) => Ok(v),
            _ => Err(bad(what, format!("expected the grid's {name}"))),
        }
    };
    let (width, height) = (next("width")?, next("height")?);
    if width <= 0 || height <= 0 || (width * height) as usize > MAX_CELLS {
        return Err(bad(
            what,
            format!("a {width} x {height} grid is out of range"),
        ));
    }
    let (width, height) = (width as usize, height as usize);
    let mut blocked = Vec::with_capacity(width * height);
    for k in 0..width * height {
        blocked.push(match next("cells")? {
            0 => false,
            1 => true,
            v => return Err(bad(what, format!("cell {k}: {v} is not 0 or 1"))),
        });
    }
    Ok(Grid::unit(width, height, blocked))
}

/// What to do with a ROS map's unknown cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Unknown {
    /// Unknown cells are obstacles (the safe choice, and the default).
    #[default]
    Blocked,
    /// Unknown cells are free.
    Free,
}

/// A ROS `map_server` map: the YAML file and the image it names (PGM, binary or text, or PNG),
/// with `resolution`, `origin` (its yaw must be 0), `occupied_thresh`, `free_thresh`, `negate`
/// and the trinary mode (`mode: scale` or `raw` are refused). A cell is blocked when its
/// occupancy `p = (255 - v) / 255` (`v / 255` when negated) is above `occupied_thresh`, free
/// below `free_thresh`, and unknown between.
///
/// # Errors
/// A missing or malformed key, an unreadable image, an unsupported mode, each named.
pub fn read_ros(yaml_path: &Path, unknown: Unknown) -> Result<Grid, Error> {
    let what = yaml_path.display().to_string();
    let text =
        std::fs::read_to_string(yaml_path).map_err(|e| bad(&what, format!("cannot read: {e}")))?;
    let meta = ros_yaml(&text, &what)?;
    let path = yaml_path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&meta.image);
    let pwhat = path.display().to_string();
    let bytes =
        std::fs::read(&path).map_err(|e| bad(&pwhat, format!("cannot read the map image: {e}")))?;
    ros_grid(&meta, &bytes, &pwhat, unknown)
}

/// What a ROS map's YAML says.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMeta {
    /// The image file, relative to the YAML.
    pub image: String,
    /// Metres per cell.
    pub resolution: f64,
    /// The lower-left corner in the scene.
    pub origin: DVec2,
    /// Occupancy above which a cell is blocked.
    pub occupied_thresh: f64,
    /// Occupancy below which a cell is free.
    pub free_thresh: f64,
    /// Whether black means free.
    pub negate: bool,
}

/// Parse a ROS map's YAML (flat `key: value` lines, as `map_server` writes them).
///
/// # Errors
/// A missing or malformed key, an unsupported mode or origin yaw, named with `what`.
pub fn ros_yaml(text: &str, what: &str) -> Result<RosMeta, Error> {
    let what = what.to_string();
    let mut image = None;
    let (mut resolution, mut origin) = (None, None);
    let (mut occupied, mut free, mut negate) = (0.65, 0.196, false);
    for (k, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or_default().trim();
        if line.is_empty() {
            continue;
        }
        let Some((key, value)) = line.split_once(':') else {
            return Err(bad(
                &what,
                format!("line {}: expected `key: value`, got `{line}`", k + 1),
            ));
        };
        let value = value.trim().trim_matches(|c| c == '"' || c == '\'');
        let num = |v: &str| -> Result<f64, Error> {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    bad(
                        &what,
                        format!("line {}: `{key}` must be a number, got `{v}`", k + 1),
                    )
                })
        };
        match key.trim() {
            "image" => image = Some(value.to_string()),
            "resolution" => resolution = Some(num(value)?),
            "origin" => {
                let v: Vec<f64> = value
                    .trim_matches(|c| c == '[' || c == ']')
                    .split(',')
                    .map(num)
                    .collect::<Result<_, _>>()?;
                if v.len() != 3 {
                    return Err(bad(
                        &what,
                        format!("line {}: origin must be [x, y, yaw], got `{value}`", k + 1),
                    ));
                }
                if v[2] != 0.0 {
                    return Err(bad(&what, format!("origin yaw {} is not supported (map_server itself ignores it in most versions); give 0", v[2])));
                }
                origin = Some(DVec2::new(v[0], v[1]));
            }
            "occupied_thresh" => occupied = num(value)?,
            "free_thresh" => free = num(value)?,
            "negate" => negate = num(value)? != 0.0,
            "mode" if value != "trinary" => {
                return Err(bad(
                    &what,
                    format!("mode `{value}` is not supported (only trinary, the default)"),
                ));
            }
            _ => {}
        }
    }
    let image = image.ok_or_else(|| bad(&what, "has no `image:`".into()))?;
    let resolution = resolution
        .filter(|r| *r > 0.0)
        .ok_or_else(|| bad(&what, "needs a positive `resolution:`".into()))?;
    let origin = origin.ok_or_else(|| bad(&what, "has no `origin:`".into()))?;
    Ok(RosMeta {
        image,
        resolution,
        origin,
        occupied_thresh: occupied,
        free_thresh: free,
        negate,
    })
}

/// The grid of a ROS map from its YAML's `meta` and its image's bytes (PGM or PNG).
///
/// # Errors
/// An image that is not an 8-bit PGM or PNG, or is too large, named with `what`.
pub fn ros_grid(meta: &RosMeta, bytes: &[u8], what: &str, unknown: Unknown) -> Result<Grid, Error> {
    let (occupied, free, negate) = (meta.occupied_thresh, meta.free_thresh, meta.negate);
    let (width, height, pixels) = decode_image(bytes, what)?;
    let mut blocked = Vec::with_capacity(width * height);
    // Image row 0 is the top; grid row 0 the bottom (map_server's origin is the lower left).
    for y in 0..height {
        for x in 0..width {
            let v = f64::from(pixels[(height - 1 - y) * width + x]);
            let p = if negate {
                v / 255.0
            } else {
                (255.0 - v) / 255.0
            };
            blocked.push(if p > occupied {
                true
            } else if p < free {
                false
            } else {
                unknown == Unknown::Blocked
            });
        }
    }
    Ok(Grid {
        width,
        height,
        blocked,
        resolution: meta.resolution,
        origin: meta.origin,
    })
}

/// A greyscale image: PGM (P5 binary or P2 text, 8-bit) or PNG (through the `png` crate).
fn decode_image(bytes: &[u8], what: &str) -> Result<(usize, usize, Vec<u8>), Error> {
    let what = what.to_string();
    if bytes.starts_with(b"\x89PNG") {
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder
            .read_info()
            .map_err(|e| bad(&what, format!("not a readable PNG: {e}")))?;
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader
            .next_frame(&mut buf)
            .map_err(|e| bad(&what, format!("not a readable PNG: {e}")))?;
        let (w, h) = (info.width as usize, info.height as usize);
        if w * h > MAX_CELLS {
            return Err(bad(
                &what,
                format!("a {w} x {h} image is larger than {MAX_CELLS} cells"),
            ));
        }
        let channels = info.color_type.samples();
        if info.bit_depth != png::BitDepth::Eight {
            return Err(bad(&what, "only 8-bit PNG maps are read".into()));
        }
        let gray = (0..w * h)
            .map(|i| {
                let px = &buf[i * channels..i * channels + channels];
                if channels >= 3 {
                    ((u16::from(px[0]) + u16::from(px[1]) + u16::from(px[2])) / 3) as u8
                } else {
                    px[0]
                }
            })
            .collect();
        return Ok((w, h, gray));
    }
    // PGM: magic, width, height, maxval (comments start with #), then the pixels.
    let binary = bytes.starts_with(b"P5");
    if !binary && !bytes.starts_with(b"P2") {
        return Err(bad(
            &what,
            "the map image must be PGM (P5 or P2) or PNG".into(),
        ));
    }
    let mut pos = 2;
    let mut fields = Vec::new();
    while fields.len() < 3 {
        while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        if pos < bytes.len() && bytes[pos] == b'#' {
            while pos < bytes.len() && bytes[pos] != b'\n' {
                pos += 1;
            }
            continue;
        }
        let start = pos;
        while pos < bytes.len() && bytes[pos].is_ascii_digit() {
            pos += 1;
        }
        let v: usize = std::str::from_utf8(&bytes[start..pos])
            .ok()
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| bad(&what, "a PGM header needs width, height and maxval".into()))?;
        fields.push(v);
    }
    let (w, h, max) = (fields[0], fields[1], fields[2]);
    if w == 0 || h == 0 || w.saturating_mul(h) > MAX_CELLS || max == 0 || max > 255 {
        return Err(bad(
            &what,
            format!(
                "a {w} x {h} PGM with maxval {max}: 8-bit images up to {MAX_CELLS} cells are read"
            ),
        ));
    }
    let scale = |v: usize| ((v * 255) / max) as u8;
    let pixels: Vec<u8> = if binary {
        let data = bytes.get(pos + 1..).unwrap_or_default();
        if data.len() < w * h {
            return Err(bad(
                &what,
                format!(
                    "the PGM holds {} pixels, its header says {}",
                    data.len(),
                    w * h
                ),
            ));
        }
        data[..w * h]
            .iter()
            .map(|&v| scale(usize::from(v)))
            .collect()
    } else {
        let text = std::str::from_utf8(&bytes[pos..])
            .map_err(|_| bad(&what, "a P2 PGM must be text".into()))?;
        let v: Vec<u8> = text
            .split_whitespace()
            .map(|t| t.parse::<usize>().map(scale))
            .collect::<Result<_, _>>()
            .map_err(|_| bad(&what, "a P2 PGM pixel is not a number".into()))?;
        if v.len() < w * h {
            return Err(bad(
                &what,
                format!(
                    "the PGM holds {} pixels, its header says {}",
                    v.len(),
                    w * h
                ),
            ));
        }
        v
    };
    Ok((w, h, pixels))
}

/// A planning problem on `grid`: its polygons inside its bounds (or `bounds`), from `start` to
/// `goal`, with the default parameters; validated (a start or goal in a blocked cell, or on a
/// blocked cell's edge, is an error that says so).
///
/// # Errors
/// As [`crate::Scenario::validate`].
pub fn scenario(
    grid: &Grid,
    name: &str,
    start: DVec2,
    goal: DVec2,
    bounds: Option<[f64; 4]>,
) -> Result<crate::Scenario, Error> {
    let obstacles = grid.obstacles();
    let blocked = grid.blocked.iter().filter(|b| **b).count();
    let s = crate::Scenario {
        name: name.to_string(),
        description: format!(
            "A {} x {} grid map ({} m cells, {blocked} blocked) as {} exact polygons along cell edges.",
            grid.width,
            grid.height,
            grid.resolution,
            obstacles.len()
        ),
        bounds: bounds.unwrap_or_else(|| grid.bounds()),
        start,
        goal,
        obstacles,
        velocities: Vec::new(),
        trajectories: Vec::new(),
        start_heading: None,
        params: crate::Params::default(),
        expect: Default::default(),
    };
    s.validate()?;
    Ok(s)
}

/// Read a map file by its extension: `.map` (Moving AI) or `.yaml` / `.yml` (ROS
/// `map_server`); `None` for any other file.
///
/// # Errors
/// The file cannot be read or is malformed (named).
pub fn read_file(path: &Path, unknown: Unknown) -> Option<Result<Grid, Error>> {
    let ext = path.extension()?.to_string_lossy().to_lowercase();
    let what = path.display().to_string();
    match ext.as_str() {
        "map" => Some(
            std::fs::read_to_string(path)
                .map_err(|e| bad(&what, format!("cannot read: {e}")))
                .and_then(|t| read_movingai(&t, &what)),
        ),
        "yaml" | "yml" => Some(read_ros(path, unknown)),
        _ => None,
    }
}

/// A start and a goal for a map opened without them: the centre of the first free cell from
/// the lower left, and of the last one toward the upper right (the user drags them after).
///
/// # Errors
/// A map with fewer than two free cells.
pub fn default_ends(grid: &Grid) -> Result<(DVec2, DVec2), Error> {
    let free: Vec<usize> = (0..grid.blocked.len())
        .filter(|k| !grid.blocked[*k])
        .collect();
    if free.len() < 2 {
        return Err(Error::Invalid(format!(
            "a {} x {} map with {} free cell(s) leaves no room for a start and a goal",
            grid.width,
            grid.height,
            free.len()
        )));
    }
    let centre = |k: usize| {
        grid.origin
            + DVec2::new((k % grid.width) as f64 + 0.5, (k / grid.width) as f64 + 0.5)
                * grid.resolution
    };
    Ok((centre(free[0]), centre(free[free.len() - 1])))
}

/// A map opened in the page: a Moving AI `.map` (its text), or a ROS `.yaml` with the image
/// it names (`image` and its bytes, which must be the file the YAML names), as a scenario with
/// [`default_ends`].
///
/// # Errors
/// A file of another kind, a YAML without its image, or any reader's error.
pub fn open_map(
    name: &str,
    bytes: &[u8],
    image_name: &str,
    image: &[u8],
    unknown: Unknown,
) -> Result<crate::Scenario, Error> {
    let lower = name.to_lowercase();
    let text = || std::str::from_utf8(bytes).map_err(|_| bad(name, "is not a text file".into()));
    let grid = if lower.ends_with(".map") {
        read_movingai(text()?, name)?
    } else if lower.ends_with(".yaml") || lower.ends_with(".yml") {
        let meta = ros_yaml(text()?, name)?;
        let wanted = meta.image.rsplit(['/', '\\']).next().unwrap_or(&meta.image);
        if image.is_empty() || image_name != wanted {
            return Err(bad(
                name,
                format!("names the image `{}`: open it together with the YAML (pick both files, or drop both)", meta.image),
            ));
        }
        ros_grid(&meta, image, image_name, unknown)?
    } else {
        return Err(bad(
            name,
            "is not a map: open a Moving AI .map, or a ROS .yaml with its image".into(),
        ));
    };
    let (start, goal) = default_ends(&grid)?;
    let stem = name.rsplit_once('.').map_or(name, |(a, _)| a);
    scenario(&grid, stem, start, goal, None)
}
