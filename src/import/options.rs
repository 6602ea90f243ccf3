//! What an import is asked for ([`ImportOptions`], a benchmark's [`Convention`]) and what it
//! reports ([`Summary`]).

use std::path::PathBuf;

use glam::DVec2;

/// A benchmark's task convention.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Convention {
    /// Start, goal and bounds from the options (bounds default to the obstacles' extent).
    #[default]
    None,
    /// The BARN challenge: start (-2.25, 3), goal (-2.25, 13) (the challenge's `INIT_POSITION`
    /// plus `GOAL_POSITION`), success within 1 m, the Jackal's footprint (0.27 m, half the
    /// diagonal of its 0.42 x 0.33 m base), bounds [-4.5, 0, 0, 14] (the walls of cylinders
    /// and the open end up to the goal), and parameters for that scale ([`super::barn_params`]).
    Barn,
}

/// What to add to the geometry to make a planning problem.
#[derive(Debug, Clone, Default)]
pub struct ImportOptions {
    /// The convention whose start, goal, bounds and vehicle apply (the fields below override).
    pub convention: Convention,
    /// Start; required without a convention.
    pub start: Option<DVec2>,
    /// Goal; required without a convention.
    pub goal: Option<DVec2>,
    /// `[xmin, ymin, xmax, ymax]`; default the extent of the discs, start and goal plus 1 m.
    pub bounds: Option<[f64; 4]>,
    /// Scenario name (default: the world's name).
    pub name: Option<String>,
    /// Folders `<include>`d models are looked up in, in order (like `GAZEBO_MODEL_PATH`).
    pub models: Vec<PathBuf>,
    /// The height slice `(min, max)` in metres (default [`DEFAULT_HEIGHT`]): a shape whose
    /// vertical extent misses it is dropped.
    pub height: Option<(f64, f64)>,
    /// Models to leave out, by name or full scoped name (`outer::inner`).
    pub skip: Vec<String>,
}

/// The default height slice (m): from just above the floor (so a ground slab is not an
/// obstacle) to 1.5 m (so a door lintel does not close its doorway); what a ground robot meets.
pub const DEFAULT_HEIGHT: (f64, f64) = (0.05, 1.5);

/// What an import made of the file, for the summary line.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Summary {
    /// Models read (nested and included ones too).
    pub models: usize,
    /// `<include>`s resolved from the model folders.
    pub includes: usize,
    /// Shapes imported as one disc (standing cylinders, spheres).
    pub discs: usize,
    /// Shapes imported as boxes or convex polygons (boxes, lying or tilted shapes, meshes).
    pub rows: usize,
    /// Shapes dropped below / above the height slice.
    pub below: usize,
    /// See `below`.
    pub above: usize,
    /// Shapes or models skipped, with why (one entry per kind of reason and model).
    pub skipped: usize,
}

impl Summary {
    /// One line for a person: "models 12 (2 included), shapes: 8 discs, 26 boxes/polygons; dropped
    /// 1 below and 3 above the 0.05..1.5 m slice; 2 skipped (see the warnings)".
    #[must_use]
    pub fn line(&self, height: (f64, f64)) -> String {
        format!(
            "imported {} model{} ({} included): {} shape{} as discs, {} as boxes or polygons; dropped {} below and {} above the {}..{} m height slice; {} skipped (see the warnings)",
            self.models,
            if self.models == 1 { "" } else { "s" },
            self.includes,
            self.discs,
            if self.discs == 1 { "" } else { "s" },
            self.rows,
            self.below,
            self.above,
            height.0,
            height.1,
            self.skipped
        )
    }
}
