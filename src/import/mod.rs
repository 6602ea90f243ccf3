//! Ours: Gazebo/SDF world files as scenarios, for real benchmarks such as BARN.
//!
//! - [`import_sdf`] / [`import_sdf_in`]: a world's collision geometry as obstacles, with a
//!   warning for everything that could not be expressed and a [`Summary`] of what became what.
//! - [`ImportOptions`] / [`Convention`]: start, goal, bounds and vehicle, or a benchmark's
//!   convention ([`Convention::Barn`]); the model folders, the height slice ([`DEFAULT_HEIGHT`]),
//!   the models to skip. [`barn_params`]: BARN's planner settings.
//! - [`import_geometry`], [`Geometry`], [`extent`]: the shapes found, and the box around them.
//! - `sdf.rs` (reading SDF), `walk.rs` (models, includes, poses), `footprint.rs` (a shape's
//!   footprint at the slice), `files.rs` (meshes and model folders), `options.rs`.
//!
//! What becomes what (poses, the slice, each shape, includes, moving models): docs/design/import.md.

mod files;
mod footprint;
mod options;
mod sdf;
mod walk;

use std::path::Path;

use glam::DVec2;

pub use options::{Convention, ImportOptions, Summary, DEFAULT_HEIGHT};

use crate::error::Error;
use crate::geometry::Obstacle;
use crate::params::Params;
use crate::scenario::Scenario;
use sdf::{child, pose_of, repair, Pose};
use walk::Walk;

/// An imported world.
#[derive(Debug, Clone)]
pub struct Imported {
    /// The scenario (validated).
    pub scenario: Scenario,
    /// Cylinders and spheres imported as discs.
    pub discs: usize,
    /// Boxes, tilted shapes and meshes imported as boxes or convex polygons.
    pub boxes: usize,
    /// Everything that could not be expressed, for a person to read (each said once).
    pub warnings: Vec<String>,
    /// What became what.
    pub summary: Summary,
}

/// The parameters of the BARN convention (ours, documented in docs/real-worlds.md): the Jackal's disc
/// (0.27 m), the challenge's 1 m success radius, steps of at most 0.1 m (0.02 m next to a
/// cylinder), an influence radius of 0.6 m (the sub-goal distance 1.5 rho0 = 0.9 m, the trap
/// threshold 0.1 m), a 0.03 m safety margin and a 3 m sensor for `robust`, the bounded
/// factor's distance 1 m, and 5000 iterations.
#[must_use]
pub fn barn_params() -> Params {
    Params {
        robot_radius: 0.27,
        goal_tolerance: 1.0,
        rho0: 0.6,
        step_min: 0.02,
        step_max: 0.1,
        step_fixed: 0.05,
        subgoal_distance: 0.9,
        trap_threshold: 0.1,
        safety_margin: 0.03,
        sensing_radius: 3.0,
        factor_distance: 1.0,
        max_iterations: 5000,
        rrt_step: 0.2,
        rrt_max_samples: 50_000,
        ..Params::default()
    }
}

/// Import the collision geometry of an SDF world (see the module documentation for what
/// becomes what) as a scenario with `opts`' start, goal and bounds.
///
/// Errors for text that is not an SDF world, for numbers that do not parse, for a file whose
/// models yield no obstacle (saying why), and for a scenario that does not validate (a start
/// inside a cylinder, say).
pub fn import_sdf(text: &str, opts: &ImportOptions) -> Result<Imported, Error> {
    import_sdf_in(text, opts, None)
}

/// [`import_sdf`] for a file in folder `dir`, so meshes given by a relative path are found
/// there (without it such meshes are skipped with a warning).
pub fn import_sdf_in(
    text: &str,
    opts: &ImportOptions,
    dir: Option<&Path>,
) -> Result<Imported, Error> {
    let geometry = import_geometry(text, opts, dir)?;
    let obstacles = geometry.obstacles;
    let (start, goal, default_bounds, params) = match opts.convention {
        Convention::Barn => (
            DVec2::new(-2.25, 3.0),
            DVec2::new(-2.25, 13.0),
            Some([-4.5, 0.0, 0.0, 14.0]),
            barn_params(),
        ),
        Convention::None => (
            opts.start.unwrap_or(DVec2::ZERO),
            opts.goal.unwrap_or(DVec2::ZERO),
            None,
            Params::default(),
        ),
    };
    if opts.convention == Convention::None && (opts.start.is_none() || opts.goal.is_none()) {
        return Err(Error::Invalid(
            "give the start and the goal (--start x,y --goal x,y) or a convention (--convention barn)".into(),
        ));
    }
    let start = opts.start.unwrap_or(start);
    let goal = opts.goal.unwrap_or(goal);
    let bounds = opts
        .bounds
        .or(default_bounds)
        .unwrap_or_else(|| extent(&obstacles, &[start, goal]));
    let mut warnings = geometry.warnings;
    if opts.convention == Convention::Barn {
        if let Some(why) = not_barn_like(&obstacles, &geometry.summary) {
            warnings.push(format!("--convention barn: this world does not look like a BARN world ({why}); the BARN start, goal and bounds may not fit it"));
        }
    }
    let (discs, boxes) = (geometry.summary.discs, geometry.summary.rows);
    let scenario = Scenario {
        name: opts.name.clone().unwrap_or(geometry.name),
        description: format!(
            "Imported from an SDF world: {discs} cylinders/spheres as discs, {boxes} boxes, tilted shapes and meshes as boxes or convex polygons."
        ),
        params,
        ..Scenario::still(bounds, start, goal, obstacles)
    };
    scenario.validate()?;
    Ok(Imported {
        scenario,
        discs,
        boxes,
        warnings,
        summary: geometry.summary,
    })
}

/// The world's geometry without a planning problem (for `apf import --svg` before a start and
/// a goal are chosen): its name, obstacles, warnings and summary. `dir`: the folder of the
/// world file, for meshes given by a relative path.
pub fn import_geometry(
    text: &str,
    opts: &ImportOptions,
    dir: Option<&Path>,
) -> Result<Geometry, Error> {
    let fixed = repair(text);
    let doc = roxmltree::Document::parse(&fixed)
        .map_err(|e| Error::Invalid(format!("the file is not well-formed XML: {e}")))?;
    let root = doc.root_element();
    let world = if root.has_tag_name("world") {
        root
    } else {
        child(root, "world").ok_or_else(|| {
            Error::Invalid(format!(
                "no <world> in the file (its root element is <{}>): expected a Gazebo/SDF world",
                root.tag_name().name()
            ))
        })?
    };
    let height = opts.height.unwrap_or(DEFAULT_HEIGHT);
    if !(height.0.is_finite() && height.1.is_finite() && height.0 < height.1) {
        return Err(Error::Invalid(format!(
            "the height slice must be MIN..MAX with MIN < MAX, got {}..{}",
            height.0, height.1
        )));
    }
    // Poses of a <state> block, by model name.
    let mut state_pose = std::collections::HashMap::new();
    if let Some(state) = child(world, "state") {
        for m in state.children().filter(|c| c.has_tag_name("model")) {
            if let Some(name) = m.attribute("name") {
                state_pose.insert(
                    name.to_string(),
                    pose_of(m, &format!("state of model {name}"))?,
                );
            }
        }
    }
    let mut walk = Walk {
        opts,
        height,
        state_pose,
        out: Vec::new(),
        warnings: Vec::new(),
        summary: Summary::default(),
        depth: 0,
        seen_any: false,
    };
    for c in world.children().filter(|c| c.is_element()) {
        match c.tag_name().name() {
            "model" => walk.model(c, Pose::default(), None, dir, None)?,
            "include" => walk.include(c, Pose::default(), None)?,
            _ => {}
        }
    }
    if walk.out.is_empty() && walk.seen_any {
        let mut why = Vec::new();
        if walk.summary.below + walk.summary.above > 0 {
            why.push(format!(
                "{} shape(s) below and {} above the {}..{} m height slice (--height)",
                walk.summary.below, walk.summary.above, height.0, height.1
            ));
        }
        why.extend(walk.warnings.iter().take(4).cloned());
        if why.is_empty() {
            why.push("its models have no collision shapes".into());
        }
        return Err(Error::Invalid(format!(
            "no obstacle imported from a file that has models: {}",
            why.join("; ")
        )));
    }
    Ok(Geometry {
        name: world.attribute("name").unwrap_or("world").to_string(),
        obstacles: walk.out,
        warnings: walk.warnings,
        summary: walk.summary,
    })
}

/// A world's geometry (see [`import_geometry`]).
#[derive(Debug, Clone)]
pub struct Geometry {
    /// The world's name.
    pub name: String,
    /// The obstacles.
    pub obstacles: Vec<Obstacle>,
    /// What could not be expressed (each said once).
    pub warnings: Vec<String>,
    /// What became what.
    pub summary: Summary,
}

/// The obstacles' and `points`' extent plus 1 m.
#[must_use]
pub fn extent(obstacles: &[Obstacle], points: &[DVec2]) -> [f64; 4] {
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    for o in obstacles {
        let (a, b) = o.bbox();
        lo = lo.min(a);
        hi = hi.max(b);
    }
    if !lo.is_finite() {
        return [-1.0, -1.0, 1.0, 1.0];
    }
    [lo.x - 1.0, lo.y - 1.0, hi.x + 1.0, hi.y + 1.0]
}

/// Why a world is not BARN-like (BARN: only cylinders of 0.075 m inside about [-5, 1] x [-1, 15]).
fn not_barn_like(obstacles: &[Obstacle], summary: &Summary) -> Option<String> {
    if summary.rows > 0 {
        return Some(format!(
            "{} box/tilted/mesh shapes; BARN has only cylinders",
            summary.rows
        ));
    }
    if let Some(o) = obstacles.iter().find(|o| (o.radius - 0.075).abs() > 0.01) {
        return Some(format!(
            "a disc of radius {} m; BARN's cylinders are 0.075 m",
            o.radius
        ));
    }
    if let Some(o) = obstacles
        .iter()
        .find(|o| !(-5.0..=1.0).contains(&o.center.x) || !(-1.0..=15.0).contains(&o.center.y))
    {
        return Some(format!(
            "a cylinder at ({}, {}), outside BARN's [-4.5, 0] x [0, 14] field",
            o.center.x, o.center.y
        ));
    }
    None
}
