//! Ours: Gazebo/SDF world files as scenarios, for real benchmarks such as BARN (Perille et al.
//! 2020, the BARN challenge at ICRA 2022-2024; its worlds are SDF files of static cylinders).
//!
//! - [`import_sdf`]: the collision geometry of a world's models as discs, with the warnings of
//!   everything that could not be expressed.
//! - [`ImportOptions`] / [`Convention`]: start, goal, bounds and vehicle, or a benchmark's task
//!   convention ([`Convention::Barn`]: start (-2.25, 3), goal (-2.25, 13), success within 1 m,
//!   the Jackal's 0.27 m footprint).
//!
//! What becomes what: a `<cylinder>` or `<sphere>` collision becomes a disc of its radius at
//! its pose (model, link and collision poses composed in the plane; roll and pitch are
//! ignored). A `<box>` becomes a row of overlapping discs that covers it: the box is cut into
//! `ceil(L / W)` equal cells along its long side and each cell's circumscribed disc is kept,
//! so the discs are a (conservative) superset of the box. Planes (the ground) are skipped;
//! meshes, heightmaps and `<include>`d models have no geometry in the file and are skipped
//! with a warning. A model that is not static, or that has a plugin (which may move it), is
//! imported where it stands at t = 0, with a warning. A `<state>` block's model poses take
//! precedence over the models' own, as in Gazebo.

use glam::DVec2;

use crate::error::Error;
use crate::geometry::Obstacle;
use crate::params::Params;
use crate::scenario::Scenario;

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
}

/// An imported world.
#[derive(Debug, Clone)]
pub struct Imported {
    /// The scenario (validated).
    pub scenario: Scenario,
    /// Cylinders and spheres imported as discs.
    pub discs: usize,
    /// Boxes imported as rows of discs.
    pub boxes: usize,
    /// Everything that could not be expressed, for a person to read.
    pub warnings: Vec<String>,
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

/// A 2-D pose: position and heading (yaw).
#[derive(Debug, Clone, Copy, Default)]
struct Pose {
    p: DVec2,
    yaw: f64,
}

impl Pose {
    /// This pose followed by `child` (expressed in this pose's frame).
    fn then(self, child: Pose) -> Pose {
        Pose {
            p: self.p + DVec2::from_angle(self.yaw).rotate(child.p),
            yaw: self.yaw + child.yaw,
        }
    }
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
    let yaw = if v.len() == 6 { v[5] } else { 0.0 };
    if !v.iter().all(|x| x.is_finite()) {
        return Err(Error::Invalid(format!("{what} <pose>: not finite")));
    }
    Ok(Pose {
        p: DVec2::new(v[0], v[1]),
        yaw,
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
/// Errors for text that is not an SDF world, for numbers that do not parse, and for a
/// scenario that does not validate (a start inside a cylinder, say).
pub fn import_sdf(text: &str, opts: &ImportOptions) -> Result<Imported, Error> {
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
    let mut obstacles = Vec::new();
    let mut warnings = Vec::new();
    let (mut discs, mut boxes) = (0, 0);
    for inc in world.children().filter(|c| c.has_tag_name("include")) {
        let uri = text_of(inc, "uri").unwrap_or_default();
        if !(uri.ends_with("ground_plane") || uri.ends_with("sun")) {
            warnings.push(format!(
                "<include> of `{uri}` skipped: its geometry is not in the file"
            ));
        }
    }
    for m in world.children().filter(|c| c.has_tag_name("model")) {
        model(
            m,
            Pose::default(),
            &state_pose,
            &mut obstacles,
            &mut warnings,
            &mut discs,
            &mut boxes,
        )?;
    }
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
    let bounds = opts.bounds.or(default_bounds).unwrap_or_else(|| {
        let mut lo = start.min(goal);
        let mut hi = start.max(goal);
        for o in &obstacles {
            lo = lo.min(o.center - DVec2::splat(o.radius));
            hi = hi.max(o.center + DVec2::splat(o.radius));
        }
        [lo.x - 1.0, lo.y - 1.0, hi.x + 1.0, hi.y + 1.0]
    });
    let name = opts
        .name
        .clone()
        .unwrap_or_else(|| world.attribute("name").unwrap_or("world").to_string());
    let scenario = Scenario {
        name,
        description: format!(
            "Imported from an SDF world: {discs} cylinders/spheres as discs, {boxes} boxes as rows of discs."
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
    })
}

#[allow(clippy::too_many_arguments)]
fn model(
    m: roxmltree::Node<'_, '_>,
    parent: Pose,
    state_pose: &std::collections::HashMap<String, Pose>,
    out: &mut Vec<Obstacle>,
    warnings: &mut Vec<String>,
    discs: &mut usize,
    boxes: &mut usize,
) -> Result<(), Error> {
    let name = m.attribute("name").unwrap_or("?").to_string();
    let own = match state_pose.get(&name) {
        Some(p) => *p,
        None => pose_of(m, &format!("model {name}"))?,
    };
    let pose = parent.then(own);
    let is_static = text_of(m, "static").is_some_and(|s| s == "1" || s == "true");
    let has_plugin = m.children().any(|c| c.has_tag_name("plugin"));
    let before = out.len();
    for link in m.children().filter(|c| c.has_tag_name("link")) {
        let lp = pose.then(pose_of(link, &format!("model {name} link"))?);
        for col in link.children().filter(|c| c.has_tag_name("collision")) {
            let cp = lp.then(pose_of(col, &format!("model {name} collision"))?);
            let Some(geom) = child(col, "geometry") else {
                continue;
            };
            for g in geom.children().filter(|c| c.is_element()) {
                match g.tag_name().name() {
                    "cylinder" | "sphere" => {
                        let r = text_of(g, "radius").ok_or_else(|| {
                            Error::Invalid(format!("model {name}: a <{}> without <radius>", g.tag_name().name()))
                        })?;
                        let r = numbers(&r, &format!("model {name} radius"))?;
                        let r = *r.first().ok_or_else(|| Error::Invalid(format!("model {name}: empty <radius>")))?;
                        out.push(Obstacle {
                            center: cp.p,
                            radius: r,
                        });
                        *discs += 1;
                    }
                    "box" => {
                        let size = text_of(g, "size").ok_or_else(|| {
                            Error::Invalid(format!("model {name}: a <box> without <size>"))
                        })?;
                        let s = numbers(&size, &format!("model {name} box size"))?;
                        if s.len() < 2 || s[0] <= 0.0 || s[1] <= 0.0 {
                            return Err(Error::Invalid(format!(
                                "model {name}: box <size> must give two positive sides, got `{size}`"
                            )));
                        }
                        out.extend(box_discs(cp, s[0], s[1]));
                        *boxes += 1;
                    }
                    "plane" => {}
                    other => warnings.push(format!(
                        "model {name}: a <{other}> collision skipped (only cylinders, spheres and boxes become discs)"
                    )),
                }
            }
        }
    }
    for sub in m.children().filter(|c| c.has_tag_name("model")) {
        model(sub, pose, state_pose, out, warnings, discs, boxes)?;
    }
    if out.len() > before && (!is_static || has_plugin) {
        warnings.push(format!(
            "model {name} {}: imported where it stands at t = 0",
            if has_plugin {
                "has a plugin that may move it"
            } else {
                "is not static"
            }
        ));
    }
    Ok(())
}

/// A box of sides `sx` x `sy` at `pose` as the circumscribed discs of `ceil(L / W)` equal
/// cells along its long side: a superset of the box.
fn box_discs(pose: Pose, sx: f64, sy: f64) -> Vec<Obstacle> {
    let (long, short, axis) = if sx >= sy {
        (sx, sy, DVec2::X)
    } else {
        (sy, sx, DVec2::Y)
    };
    let k = (long / short).ceil().max(1.0) as usize;
    let cell = long / k as f64;
    let r = 0.5 * cell.hypot(short);
    let dir = DVec2::from_angle(pose.yaw).rotate(axis);
    (0..k)
        .map(|i| Obstacle {
            center: pose.p + dir * (-0.5 * long + (i as f64 + 0.5) * cell),
            radius: r,
        })
        .collect()
}
