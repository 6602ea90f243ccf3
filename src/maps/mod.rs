//! Ours: occupancy-grid maps as worlds of polygons.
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

mod grid;
mod movingai;
mod ros;

use std::path::Path;

use glam::DVec2;

use crate::error::Error;
use grid::bad;
pub use grid::{Case, Grid, MAX_CELLS};
pub use movingai::{read_anyangle, read_movingai, read_scen};
pub use ros::{read_ros, ros_grid, ros_yaml, RosMeta, Unknown};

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
        ..crate::Scenario::still(bounds.unwrap_or_else(|| grid.bounds()), start, goal, obstacles)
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
