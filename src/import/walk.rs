//! The walk over a world's models, includes, links and collision shapes, each shape's
//! footprint cut by the height slice.

use std::path::Path;

use glam::{DVec2, DVec3};

use super::files::{read_mesh, resolve_file, resolve_model};
use super::footprint::{covering_rect, z_range, Footprint};
use super::options::{ImportOptions, Summary};
use super::sdf::{child, numbers, pose_of, repair, text_of, Pose};
use crate::error::Error;
use crate::geometry::Obstacle;
use crate::shape::{Shape, Spec};

/// How deep `<include>`s may nest (a model that includes itself stops here, with a warning).
const MAX_DEPTH: usize = 16;

pub(super) struct Walk<'o> {
    pub(super) opts: &'o ImportOptions,
    pub(super) height: (f64, f64),
    pub(super) state_pose: std::collections::HashMap<String, Pose>,
    pub(super) out: Vec<Obstacle>,
    pub(super) warnings: Vec<String>,
    pub(super) summary: Summary,
    pub(super) depth: usize,
    /// The file has a model or an include other than the ground and the sun.
    pub(super) seen_any: bool,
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
    pub(super) fn model(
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
        self.warn_skipped(&full, reasons);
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
    pub(super) fn include(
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
            let why = self.not_found(&uri, scope);
            self.warn(why);
            return Ok(());
        };
        let fixed = read_model(&uri, &file)?;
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

    /// One warning per reason a model's shapes were left out, with an example and a count.
    fn warn_skipped(
        &mut self,
        full: &str,
        reasons: std::collections::BTreeMap<String, (usize, String)>,
    ) {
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
    }

    /// The warning for an `<include>` of `uri` whose model is in no model folder.
    fn not_found(&self, uri: &str, scope: Option<&str>) -> String {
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
        format!(
            "<include> of `{uri}`{} skipped: its geometry is not in the file and {where_}",
            scope.map_or(String::new(), |s| format!(" in model {s}"))
        )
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
        let (foot, zlo, zhi) = match tag {
            "plane" => return Ok(None),
            "sphere" => {
                let r = first_number(g, model, "radius")?;
                (Footprint::Disc(pose.p.truncate(), r), pose.p.z - r, pose.p.z + r)
            }
            "cylinder" => cylinder(g, pose, model)?,
            "box" => solid_box(g, pose, model)?,
            "mesh" => match self.mesh(g, pose, model, dir)? {
                Ok(extent) => extent,
                Err(skipped) => return Ok(Some(skipped)),
            },
            other => {
                return Ok(Some((
                    format!("a <{other}> collision skipped (cylinders, spheres, boxes and STL/OBJ meshes are imported)"),
                    String::new(),
                )))
            }
        };
        self.keep(foot, zlo, zhi, model, tag)?;
        Ok(None)
    }

    /// A `<mesh>`'s covering rectangle and height range, or why it is skipped (and its uri).
    fn mesh(
        &self,
        g: roxmltree::Node<'_, '_>,
        pose: Pose,
        model: &str,
        dir: Option<&Path>,
    ) -> Result<Result<Extent, (String, String)>, Error> {
        let uri = text_of(g, "uri").unwrap_or_default();
        let scale = text_of(g, "scale")
            .map(|t| numbers(&t, &format!("model {model} mesh scale")))
            .transpose()?
            .filter(|v| v.len() == 3)
            .map_or(DVec3::ONE, |v| DVec3::new(v[0], v[1], v[2]));
        let Some(path) = resolve_file(&uri, &self.opts.models, dir) else {
            return Ok(Err((
                "a <mesh> skipped: its file is not found (give --models DIR)".into(),
                uri,
            )));
        };
        let verts = match read_mesh(&path) {
            Ok(v) if !v.is_empty() => v,
            Ok(_) => return Ok(Err(("a <mesh> skipped: it has no vertices".into(), uri))),
            Err(why) => return Ok(Err((format!("a <mesh> skipped: {why}"), uri))),
        };
        let pts: Vec<DVec3> = verts.iter().map(|v| pose.at(*v * scale)).collect();
        let (zlo, zhi) = z_range(&pts);
        Ok(Ok((covering_rect(&pts), zlo, zhi)))
    }

    /// Keep a footprint that reaches into the height slice as an obstacle (counted in the
    /// summary); one wholly below or above it is counted and dropped.
    fn keep(
        &mut self,
        foot: Footprint,
        zlo: f64,
        zhi: f64,
        model: &str,
        tag: &str,
    ) -> Result<(), Error> {
        if zhi <= self.height.0 {
            self.summary.below += 1;
            return Ok(());
        }
        if zlo >= self.height.1 {
            self.summary.above += 1;
            return Ok(());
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
        Ok(())
    }
}

/// A footprint and the height range (m) it spans.
type Extent = (Footprint, f64, f64);

/// The first number of child `<key>` of shape `g` of `model`.
fn first_number(g: roxmltree::Node<'_, '_>, model: &str, key: &str) -> Result<f64, Error> {
    let tag = g.tag_name().name();
    let t = text_of(g, key)
        .ok_or_else(|| Error::Invalid(format!("model {model}: a <{tag}> without <{key}>")))?;
    numbers(&t, &format!("model {model} {tag} {key}"))?
        .first()
        .copied()
        .ok_or_else(|| Error::Invalid(format!("model {model}: empty <{key}>")))
}

/// A `<cylinder>`: a disc standing up (or of unknown length), else the rectangle a tilted or
/// lying one covers.
fn cylinder(g: roxmltree::Node<'_, '_>, pose: Pose, model: &str) -> Result<Extent, Error> {
    let r = first_number(g, model, "radius")?;
    let len = text_of(g, "length")
        .map(|t| numbers(&t, &format!("model {model} cylinder length")))
        .transpose()?
        .and_then(|v| v.first().copied());
    let axis = pose.r * DVec3::Z;
    let flat = axis.truncate();
    Ok(match len {
        // No length: a standing disc of unknown height (kept).
        None => (
            Footprint::Disc(pose.p.truncate(), r),
            f64::NEG_INFINITY,
            f64::INFINITY,
        ),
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
    })
}

/// A `<box>`: its own rectangle standing, else the rectangle its corners cover.
fn solid_box(g: roxmltree::Node<'_, '_>, pose: Pose, model: &str) -> Result<Extent, Error> {
    let size = text_of(g, "size")
        .ok_or_else(|| Error::Invalid(format!("model {model}: a <box> without <size>")))?;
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
    Ok((foot, zlo, zhi))
}

/// The text of an included model's file, repaired as a world file is ([`repair`]).
fn read_model(uri: &str, file: &Path) -> Result<String, Error> {
    let text = std::fs::read_to_string(file).map_err(|e| {
        Error::Invalid(format!(
            "<include> of `{uri}`: cannot read {}: {e}",
            file.display()
        ))
    })?;
    Ok(repair(&text))
}
