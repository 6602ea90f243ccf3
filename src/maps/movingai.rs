//! Moving AI's `.map` and `.scen` files, and the any-angle problems' grid.

use glam::DVec2;

use super::grid::{bad, Case, Grid, MAX_CELLS};
use crate::error::Error;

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
