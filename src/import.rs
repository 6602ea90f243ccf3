//! Ours: Gazebo/SDF world files as scenarios, for real benchmarks such as BARN (Perille et al.
//! 2020, the BARN challenge at ICRA 2022-2024; its worlds are SDF files of static cylinders).
//!
//! - [`import_sdf`]: the collision geometry of a world's models as discs, with the warnings of
//!   everything that could not be expressed and a [`Summary`] of what became what.
//! - [`ImportOptions`] / [`Convention`]: start, goal, bounds and vehicle, or a benchmark's task
//!   convention ([`Convention::Barn`]: start (-2.25, 3), goal (-2.25, 13), success within 1 m,
//!   the Jackal's 0.27 m footprint), the folders `<include>`d models are looked up in, the
//!   height slice and the models to skip.
//!
//! What becomes what. Poses compose in 3-D (model, nested model, `<include>`, link and
//! collision; `x y z roll pitch yaw`, Gazebo's extrinsic X-Y-Z). Each collision shape is cut by
//! the height slice ([`DEFAULT_HEIGHT`]: what a ground robot meets): a shape entirely below it
//! (a ground slab) or above it (a door lintel) is dropped and counted. What is left becomes its
//! footprint on the ground: a standing `<cylinder>` or a `<sphere>` a disc of its radius; a
//! standing `<box>` the same box (ours, issue 34: exact), a lying cylinder the box of its
//! footprint, a tilted box and an STL or OBJ mesh (read from its file) the convex polygon of
//! its projection. Planes (the
//! ground) are skipped; `<include>`s are resolved wherever they are (also inside a `<model>`)
//! from [`ImportOptions::models`] (`model://NAME` is `DIR/NAME/model.sdf`, or the file its
//! `model.config` names); COLLADA meshes, heightmaps and includes that cannot be found are
//! skipped with one warning per model, named by its full scoped name. A model that is not
//! static, or that has a plugin (which may move it), is imported where it stands at t = 0,
//! with a warning. A `<state>` block's model poses take precedence over the models' own, as in
//! Gazebo. A file whose models yield no obstacle at all is an error that says why.

use std::path::{Path, PathBuf};

use glam::{DMat3, DVec2, DVec3};

use crate::error::Error;
use crate::geometry::Obstacle;
use crate::params::Params;
use crate::scenario::Scenario;
use crate::shape::{ring_area, Shape, Spec};

/// A benchmark's task convention.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Convention {
    /// Start, goal and bounds from the options (bounds default to the obstacles' extent).
    #[default]
    None,
    /// The BARN challenge: start (-2.25, 3), goal (-2.25, 13) (the challenge's `INIT_POSITION`
    /// plus `GOAL_POSITION`), success within 1 m, the Jackal's footprint (0.27 m, half the
    /// diagonal of its 0.42 x 0.33 m base), bounds [-4.5, 0, 0, 14] (the walls of cylinders
    /// and the open end up to the goal), and parameters for that scale ([`barn_params`]).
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

/// The parameters of the BARN convention (ours, documented in the README): the Jackal's disc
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

/// A 3-D pose: position and orientation (SDF's `x y z roll pitch yaw`).
#[derive(Debug, Clone, Copy)]
struct Pose {
    p: DVec3,
    r: DMat3,
}

impl Default for Pose {
    fn default() -> Self {
        Pose {
            p: DVec3::ZERO,
            r: DMat3::IDENTITY,
        }
    }
}

impl Pose {
    /// This pose followed by `child` (expressed in this pose's frame).
    fn then(self, child: Pose) -> Pose {
        Pose {
            p: self.p + self.r * child.p,
            r: self.r * child.r,
        }
    }

    /// The point at local `v` in the world.
    fn at(self, v: DVec3) -> DVec3 {
        self.p + self.r * v
    }
}

/// SDF's rotation: roll about X, then pitch about Y, then yaw about Z (extrinsic), so
/// `R = Rz(yaw) Ry(pitch) Rx(roll)`. A pure yaw is the plane's rotation, exactly.
fn rotation(roll: f64, pitch: f64, yaw: f64) -> DMat3 {
    let mut r = DMat3::IDENTITY;
    if roll != 0.0 {
        r = DMat3::from_rotation_x(roll) * r;
    }
    if pitch != 0.0 {
        r = DMat3::from_rotation_y(pitch) * r;
    }
    if yaw != 0.0 {
        r = DMat3::from_rotation_z(yaw) * r;
    }
    r
}

fn numbers(text: &str, what: &str) -> Result<Vec<f64>, Error> {
    text.split_whitespace()
        .map(|t| {
            t.parse::<f64>()
                .map_err(|_| Error::Invalid(format!("{what}: `{t}` is not a number")))
        })
        .collect()
}

fn pose_of(node: roxmltree::Node<'_, '_>, what: &str) -> Result<Pose, Error> {
    let Some(p) = node.children().find(|c| c.has_tag_name("pose")) else {
        return Ok(Pose::default());
    };
    let v = numbers(p.text().unwrap_or(""), &format!("{what} <pose>"))?;
    if v.len() != 6 && v.len() != 3 {
        return Err(Error::Invalid(format!(
            "{what} <pose>: expected `x y z roll pitch yaw`, got {} numbers",
            v.len()
        )));
    }
    if !v.iter().all(|x| x.is_finite()) {
        return Err(Error::Invalid(format!("{what} <pose>: not finite")));
    }
    let r = if v.len() == 6 {
        rotation(v[3], v[4], v[5])
    } else {
        DMat3::IDENTITY
    };
    Ok(Pose {
        p: DVec3::new(v[0], v[1], v[2]),
        r,
    })
}

fn child<'a, 'i>(node: roxmltree::Node<'a, 'i>, tag: &str) -> Option<roxmltree::Node<'a, 'i>> {
    node.children().find(|c| c.has_tag_name(tag))
}

fn text_of(node: roxmltree::Node<'_, '_>, tag: &str) -> Option<String> {
    child(node, tag)
        .and_then(|c| c.text())
        .map(|t| t.trim().to_string())
}

/// SDF files in the wild carry an empty unquoted attribute (`<pose frame=>`, in the DynaBARN
/// worlds) that Gazebo's parser accepts and XML does not: read it as `frame=''`.
fn repair(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 16);
    let mut prev = ' ';
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '=' && chars.peek() == Some(&'>') && (prev.is_ascii_alphanumeric() || prev == '_') {
            out.push_str("=''");
        } else {
            out.push(c);
        }
        prev = c;
    }
    out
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
        bounds,
        start,
        goal,
        obstacles,
        velocities: Vec::new(),
        trajectories: Vec::new(),
        start_heading: None,
        params,
        expect: Default::default(),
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

/// How deep `<include>`s may nest (a model that includes itself stops here, with a warning).
const MAX_DEPTH: usize = 16;

struct Walk<'o> {
    opts: &'o ImportOptions,
    height: (f64, f64),
    state_pose: std::collections::HashMap<String, Pose>,
    out: Vec<Obstacle>,
    warnings: Vec<String>,
    summary: Summary,
    depth: usize,
    /// The file has a model or an include other than the ground and the sun.
    seen_any: bool,
}

/// A shape's footprint on the ground.
enum Footprint {
    Disc(DVec2, f64),
    /// A rectangle: centre, length along `yaw`, width across.
    Rect(DVec2, f64, f64, f64),
    /// A convex polygon (counter-clockwise, at least three corners).
    Hull(Vec<DVec2>),
}

impl Walk<'_> {
    fn warn(&mut self, w: String) {
        if !self.warnings.contains(&w) {
            self.warnings.push(w);
        }
    }

    fn skipped(&self, name: &str, full: &str) -> bool {
        self.opts.skip.iter().any(|s| s == name || s == full)
    }

    /// A `<model>` at `parent` (its own pose composed), named `name` in `scope`; `dir`: the
    /// folder of the file it came from; `rename`: an include's `<name>`.
    fn model(
        &mut self,
        m: roxmltree::Node<'_, '_>,
        parent: Pose,
        scope: Option<&str>,
        dir: Option<&Path>,
        rename: Option<&str>,
    ) -> Result<(), Error> {
        let name = rename
            .map(str::to_string)
            .unwrap_or_else(|| m.attribute("name").unwrap_or("?").to_string());
        let full = scope.map_or(name.clone(), |s| format!("{s}::{name}"));
        self.seen_any = true;
        if self.skipped(&name, &full) {
            self.summary.skipped += 1;
            self.warn(format!("model {full}: skipped (--skip)"));
            return Ok(());
        }
        self.summary.models += 1;
        let own = match (scope, self.state_pose.get(&name)) {
            (None, Some(p)) => *p,
            _ => pose_of(m, &format!("model {full}"))?,
        };
        // An include's pose replaces the model's own (as in Gazebo): the caller composed it.
        let pose = if rename.is_some() {
            parent
        } else {
            parent.then(own)
        };
        let is_static = text_of(m, "static").is_some_and(|s| s == "1" || s == "true");
        let has_plugin = m.children().any(|c| c.has_tag_name("plugin"));
        let before = self.out.len();
        let mut reasons: std::collections::BTreeMap<String, (usize, String)> = Default::default();
        for link in m.children().filter(|c| c.has_tag_name("link")) {
            let lp = pose.then(pose_of(link, &format!("model {full} link"))?);
            for col in link.children().filter(|c| c.has_tag_name("collision")) {
                let cp = lp.then(pose_of(col, &format!("model {full} collision"))?);
                let Some(geom) = child(col, "geometry") else {
                    continue;
                };
                for g in geom.children().filter(|c| c.is_element()) {
                    if let Some((why, example)) = self.shape(g, cp, &full, dir)? {
                        reasons.entry(why).or_insert((0, example)).0 += 1;
                    }
                }
            }
        }
        for (why, (n, example)) in reasons {
            self.summary.skipped += n;
            self.warn(format!(
                "model {full}: {why}{}{}",
                if example.is_empty() {
                    String::new()
                } else {
                    format!(", e.g. `{example}`")
                },
                if n > 1 {
                    format!(" ({n} shapes)")
                } else {
                    String::new()
                }
            ));
        }
        for c in m.children().filter(|c| c.is_element()) {
            match c.tag_name().name() {
                "model" => self.model(c, pose, Some(&full), dir, None)?,
                "include" => self.include(c, pose, Some(&full))?,
                _ => {}
            }
        }
        if self.out.len() > before && (!is_static || has_plugin) {
            self.warn(format!(
                "model {full} {}: imported where it stands at t = 0",
                if has_plugin {
                    "has a plugin that may move it"
                } else {
                    "is not static"
                }
            ));
        }
        Ok(())
    }

    /// An `<include>`: its model read from the model folders, at the include's pose.
    fn include(
        &mut self,
        inc: roxmltree::Node<'_, '_>,
        parent: Pose,
        scope: Option<&str>,
    ) -> Result<(), Error> {
        let uri = text_of(inc, "uri").unwrap_or_default();
        if uri.ends_with("ground_plane") || uri.ends_with("sun") {
            return Ok(());
        }
        self.seen_any = true;
        let rename = text_of(inc, "name");
        let label = rename.clone().unwrap_or_else(|| uri.clone());
        let full = scope.map_or(label.clone(), |s| format!("{s}::{label}"));
        if self.skipped(&label, &full) {
            self.summary.skipped += 1;
            self.warn(format!("model {full}: skipped (--skip)"));
            return Ok(());
        }
        if self.depth >= MAX_DEPTH {
            self.summary.skipped += 1;
            self.warn(format!("<include> of `{uri}` in {full}: includes nest deeper than {MAX_DEPTH}; skipped (a model that includes itself?)"));
            return Ok(());
        }
        let Some(file) = resolve_model(&uri, &self.opts.models) else {
            self.summary.skipped += 1;
            let where_ = if self.opts.models.is_empty() {
                "no --models folder given (like GAZEBO_MODEL_PATH)".to_string()
            } else {
                format!(
                    "not found in {}",
                    self.opts
                        .models
                        .iter()
                        .map(|d| d.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            };
            self.warn(format!(
                "<include> of `{uri}`{} skipped: its geometry is not in the file and {where_}",
                scope.map_or(String::new(), |s| format!(" in model {s}"))
            ));
            return Ok(());
        };
        let text = std::fs::read_to_string(&file).map_err(|e| {
            Error::Invalid(format!(
                "<include> of `{uri}`: cannot read {}: {e}",
                file.display()
            ))
        })?;
        let fixed = repair(&text);
        let doc = roxmltree::Document::parse(&fixed).map_err(|e| {
            Error::Invalid(format!(
                "<include> of `{uri}`: {} is not well-formed XML: {e}",
                file.display()
            ))
        })?;
        let root = doc.root_element();
        let model = if root.has_tag_name("model") {
            Some(root)
        } else {
            child(root, "model")
        };
        let Some(model) = model else {
            self.summary.skipped += 1;
            self.warn(format!(
                "<include> of `{uri}`: {} has no <model>; skipped",
                file.display()
            ));
            return Ok(());
        };
        self.summary.includes += 1;
        // The include's pose places the model (its own pose is its offset in the include); a
        // <state> pose of a world-level include wins, as for any model.
        let state = scope
            .is_none()
            .then(|| {
                rename
                    .as_ref()
                    .and_then(|n| self.state_pose.get(n))
                    .copied()
            })
            .flatten();
        let at = match state {
            Some(p) => p,
            None => parent.then(pose_of(inc, &format!("<include> of `{uri}`"))?),
        };
        let own = pose_of(model, &format!("model {uri}"))?;
        let name = rename.unwrap_or_else(|| model.attribute("name").unwrap_or("?").to_string());
        self.depth += 1;
        let dir = file.parent().map(Path::to_path_buf);
        let r = self.model(model, at.then(own), scope, dir.as_deref(), Some(&name));
        self.depth -= 1;
        r
    }

    /// One collision shape: its obstacles added, or why it was not (for the model's warning).
    fn shape(
        &mut self,
        g: roxmltree::Node<'_, '_>,
        pose: Pose,
        model: &str,
        dir: Option<&Path>,
    ) -> Result<Option<(String, String)>, Error> {
        let tag = g.tag_name().name();
        let number = |key: &str| -> Result<f64, Error> {
            let t = text_of(g, key).ok_or_else(|| {
                Error::Invalid(format!("model {model}: a <{tag}> without <{key}>"))
            })?;
            numbers(&t, &format!("model {model} {tag} {key}"))?
                .first()
                .copied()
                .ok_or_else(|| Error::Invalid(format!("model {model}: empty <{key}>")))
        };
        let (foot, zlo, zhi) = match tag {
            "plane" => return Ok(None),
            "sphere" => {
                let r = number("radius")?;
                (Footprint::Disc(pose.p.truncate(), r), pose.p.z - r, pose.p.z + r)
            }
            "cylinder" => {
                let r = number("radius")?;
                let len = text_of(g, "length")
                    .map(|t| numbers(&t, &format!("model {model} cylinder length")))
                    .transpose()?
                    .and_then(|v| v.first().copied());
                let axis = pose.r * DVec3::Z;
                let flat = axis.truncate();
                match len {
                    // No length: a standing disc of unknown height (kept).
                    None => (Footprint::Disc(pose.p.truncate(), r), f64::NEG_INFINITY, f64::INFINITY),
                    Some(l) if flat.length() * l <= 1e-9 * r.max(1e-9) => (
                        Footprint::Disc(pose.p.truncate(), r),
                        pose.p.z - 0.5 * l,
                        pose.p.z + 0.5 * l,
                    ),
                    Some(l) => {
                        let along = l * flat.length() + 2.0 * r * axis.z.abs();
                        let dz = 0.5 * l * axis.z.abs() + r * flat.length();
                        (
                            Footprint::Rect(pose.p.truncate(), along, 2.0 * r, flat.y.atan2(flat.x)),
                            pose.p.z - dz,
                            pose.p.z + dz,
                        )
                    }
                }
            }
            "box" => {
                let size = text_of(g, "size").ok_or_else(|| {
                    Error::Invalid(format!("model {model}: a <box> without <size>"))
                })?;
                let v = numbers(&size, &format!("model {model} box size"))?;
                if v.len() < 2 || v[0] <= 0.0 || v[1] <= 0.0 || v.get(2).is_some_and(|z| *z <= 0.0) {
                    return Err(Error::Invalid(format!(
                        "model {model}: box <size> must give two positive sides (and a positive height), got `{size}`"
                    )));
                }
                let h = 0.5 * DVec3::new(v[0], v[1], v.get(2).copied().unwrap_or(0.0));
                let corners: Vec<DVec3> = (0..8)
                    .map(|k| {
                        pose.at(DVec3::new(
                            if k & 1 == 0 { -h.x } else { h.x },
                            if k & 2 == 0 { -h.y } else { h.y },
                            if k & 4 == 0 { -h.z } else { h.z },
                        ))
                    })
                    .collect();
                let (zlo, zhi) = if v.len() < 3 {
                    (f64::NEG_INFINITY, f64::INFINITY)
                } else {
                    z_range(&corners)
                };
                let up = pose.r * DVec3::Z;
                let foot = if (up.z - 1.0).abs() <= 1e-12 {
                    // Standing: the box's own rectangle, its sides exact.
                    let x = pose.r * DVec3::X;
                    Footprint::Rect(pose.p.truncate(), v[0], v[1], x.y.atan2(x.x))
                } else {
                    covering_rect(&corners)
                };
                (foot, zlo, zhi)
            }
            "mesh" => {
                let uri = text_of(g, "uri").unwrap_or_default();
                let scale = text_of(g, "scale")
                    .map(|t| numbers(&t, &format!("model {model} mesh scale")))
                    .transpose()?
                    .filter(|v| v.len() == 3)
                    .map_or(DVec3::ONE, |v| DVec3::new(v[0], v[1], v[2]));
                let Some(path) = resolve_file(&uri, &self.opts.models, dir) else {
                    return Ok(Some(("a <mesh> skipped: its file is not found (give --models DIR)".into(), uri)));
                };
                let verts = match read_mesh(&path) {
                    Ok(v) if !v.is_empty() => v,
                    Ok(_) => return Ok(Some(("a <mesh> skipped: it has no vertices".into(), uri))),
                    Err(why) => return Ok(Some((format!("a <mesh> skipped: {why}"), uri))),
                };
                let pts: Vec<DVec3> = verts.iter().map(|v| pose.at(*v * scale)).collect();
                let (zlo, zhi) = z_range(&pts);
                (covering_rect(&pts), zlo, zhi)
            }
            other => {
                return Ok(Some((
                    format!("a <{other}> collision skipped (cylinders, spheres, boxes and STL/OBJ meshes are imported)"),
                    String::new(),
                )))
            }
        };
        if zhi <= self.height.0 {
            self.summary.below += 1;
            return Ok(None);
        }
        if zlo >= self.height.1 {
            self.summary.above += 1;
            return Ok(None);
        }
        match foot {
            Footprint::Disc(c, r) => {
                if !(r.is_finite() && r > 0.0) {
                    return Err(Error::Invalid(format!(
                        "model {model}: a <{tag}> radius must be > 0, got {r}"
                    )));
                }
                self.out.push(Obstacle::disc(c, r));
                self.summary.discs += 1;
            }
            Footprint::Rect(c, l, w, yaw) => {
                self.out.push(Obstacle::shaped(
                    c,
                    Shape::new(Spec::Box {
                        size: DVec2::new(l, w),
                        yaw,
                    }),
                ));
                self.summary.rows += 1;
            }
            Footprint::Hull(ring) => {
                let anchor = ring[0];
                self.out.push(Obstacle::shaped(
                    anchor,
                    Shape::new(Spec::Polygon {
                        rings: vec![ring.iter().map(|p| *p - anchor).collect()],
                    })
                    .with_source(anchor, vec![ring]),
                ));
                self.summary.rows += 1;
            }
        }
        Ok(None)
    }
}

fn z_range(points: &[DVec3]) -> (f64, f64) {
    points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.z), hi.max(p.z))
        })
}

/// The points' projection on the ground: its convex hull as a polygon (exact for a tilted
/// box or a mesh's convex footprint), or for a hull of fewer than three corners (a flat line)
/// the smallest rectangle that covers it.
fn covering_rect(points: &[DVec3]) -> Footprint {
    let hull = convex_hull(points.iter().map(|p| p.truncate()).collect());
    if hull.len() == 1 {
        return Footprint::Disc(hull[0], 1e-3);
    }
    if hull.len() >= 3 && ring_area(&hull) > 1e-12 {
        return Footprint::Hull(hull);
    }
    let mut best: Option<(f64, DVec2, f64, f64, f64)> = None;
    for i in 0..hull.len() {
        let e = hull[(i + 1) % hull.len()] - hull[i];
        if e.length() <= 1e-12 {
            continue;
        }
        let u = e.normalize();
        let v = u.perp();
        let (mut a0, mut a1, mut b0, mut b1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for p in &hull {
            let (a, b) = (p.dot(u), p.dot(v));
            a0 = a0.min(a);
            a1 = a1.max(a);
            b0 = b0.min(b);
            b1 = b1.max(b);
        }
        let area = (a1 - a0) * (b1 - b0);
        if best.map_or(true, |b| area < b.0) {
            let c = u * (0.5 * (a0 + a1)) + v * (0.5 * (b0 + b1));
            best = Some((
                area,
                c,
                (a1 - a0).max(1e-3),
                (b1 - b0).max(1e-3),
                u.y.atan2(u.x),
            ));
        }
    }
    let (_, c, l, w, yaw) = best.expect("a hull of two or more points has an edge");
    Footprint::Rect(c, l, w, yaw)
}

/// The convex hull of `pts` (Andrew's monotone chain), counter-clockwise.
fn convex_hull(mut pts: Vec<DVec2>) -> Vec<DVec2> {
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() <= 2 {
        return pts;
    }
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut lower: Vec<DVec2> = Vec::new();
    for p in &pts {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], *p) <= 0.0 {
            lower.pop();
        }
        lower.push(*p);
    }
    let mut upper: Vec<DVec2> = Vec::new();
    for p in pts.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], *p) <= 0.0 {
            upper.pop();
        }
        upper.push(*p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// The model file of an include's `uri`: `model://NAME[/...]` in the first folder that has
/// `NAME/model.sdf` (or the SDF file its `model.config` names); a plain or `file://` path as is.
fn resolve_model(uri: &str, dirs: &[PathBuf]) -> Option<PathBuf> {
    if let Some(rest) = uri.strip_prefix("model://") {
        for d in dirs {
            let m = d.join(rest);
            if let Some(f) = model_file(&m) {
                return Some(f);
            }
        }
        return None;
    }
    let p = PathBuf::from(uri.strip_prefix("file://").unwrap_or(uri));
    if p.is_file() {
        return Some(p);
    }
    model_file(&p)
}

fn model_file(dir: &Path) -> Option<PathBuf> {
    if let Ok(text) = std::fs::read_to_string(dir.join("model.config")) {
        if let Ok(doc) = roxmltree::Document::parse(&text) {
            if let Some(name) = doc
                .descendants()
                .find(|n| n.has_tag_name("sdf"))
                .and_then(|n| n.text())
            {
                let f = dir.join(name.trim());
                if f.is_file() {
                    return Some(f);
                }
            }
        }
    }
    let f = dir.join("model.sdf");
    f.is_file().then_some(f)
}

/// A mesh file of `uri`: `model://...` in the model folders, `file://` or a path (relative to
/// the world's or the model's folder).
fn resolve_file(uri: &str, dirs: &[PathBuf], here: Option<&Path>) -> Option<PathBuf> {
    if let Some(rest) = uri.strip_prefix("model://") {
        return dirs.iter().map(|d| d.join(rest)).find(|p| p.is_file());
    }
    let p = PathBuf::from(uri.strip_prefix("file://").unwrap_or(uri));
    if p.is_absolute() {
        return p.is_file().then_some(p);
    }
    here.map(|h| h.join(&p)).filter(|f| f.is_file())
}

/// The vertices of an STL (binary or ASCII) or OBJ mesh; COLLADA and others are refused with
/// why.
fn read_mesh(path: &Path) -> Result<Vec<DVec3>, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read it ({e})"))?;
    match ext.as_str() {
        "obj" => Ok(String::from_utf8_lossy(&bytes)
            .lines()
            .filter_map(|l| l.strip_prefix("v "))
            .filter_map(|l| {
                let v: Vec<f64> = l.split_whitespace().take(3).filter_map(|t| t.parse().ok()).collect();
                (v.len() == 3).then(|| DVec3::new(v[0], v[1], v[2]))
            })
            .collect()),
        "stl" => {
            let ascii = bytes.starts_with(b"solid") && String::from_utf8_lossy(&bytes).contains("vertex");
            if ascii {
                Ok(String::from_utf8_lossy(&bytes)
                    .lines()
                    .filter_map(|l| l.trim().strip_prefix("vertex"))
                    .filter_map(|l| {
                        let v: Vec<f64> = l.split_whitespace().filter_map(|t| t.parse().ok()).collect();
                        (v.len() == 3).then(|| DVec3::new(v[0], v[1], v[2]))
                    })
                    .collect())
            } else {
                if bytes.len() < 84 {
                    return Err("a binary STL shorter than its header".into());
                }
                let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
                if bytes.len() < 84 + 50 * n {
                    return Err(format!("a binary STL of {n} triangles is cut short"));
                }
                let f = |o: usize| f64::from(f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]));
                Ok((0..n)
                    .flat_map(|t| {
                        let base = 84 + 50 * t + 12;
                        (0..3).map(move |k| base + 12 * k)
                    })
                    .map(|o| DVec3::new(f(o), f(o + 4), f(o + 8)))
                    .collect())
            }
        }
        _ => Err("only STL and OBJ meshes are read (COLLADA and others are not); its footprint is unknown".into()),
    }
}
