//! An obstacle's file form (a disc, a box, a wall or a polygon, with an optional velocity or
//! trajectory), and where a deserialisation error happened.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::geometry::Obstacle;
use crate::shape::{Shape, Spec};

/// A trajectory as written in the file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TrajectoryFile {
    pub(super) keyframes: Vec<[f64; 3]>,
    #[serde(default, rename = "loop", skip_serializing_if = "std::ops::Not::not")]
    pub(super) looped: bool,
}

/// An obstacle as written in the file: a disc (`center`, `radius`) or ours a `box`,
/// a `polygon` (with optional `holes`) or a `wall`; moving when it has a velocity or a
/// trajectory.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ObstacleFile {
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        with = "crate::geometry::opt_point"
    )]
    pub(super) center: Option<DVec2>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) radius: Option<f64>,
    #[serde(default, rename = "box", skip_serializing_if = "Option::is_none")]
    pub(super) rect: Option<BoxFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) polygon: Option<Vec<[f64; 2]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) holes: Option<Vec<Vec<[f64; 2]>>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) wall: Option<WallFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) velocity: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) trajectory: Option<TrajectoryFile>,
}

/// `{"center": [x, y], "size": [w, h], "yaw": a}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BoxFile {
    #[serde(with = "crate::geometry::point")]
    center: DVec2,
    #[serde(with = "crate::geometry::point")]
    size: DVec2,
    #[serde(default, skip_serializing_if = "is_zero")]
    yaw: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// `{"from": [x, y], "to": [x, y], "thickness": t}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct WallFile {
    #[serde(with = "crate::geometry::point")]
    from: DVec2,
    #[serde(with = "crate::geometry::point")]
    to: DVec2,
    thickness: f64,
}

impl ObstacleFile {
    /// The obstacle this entry describes, or why it describes none (`i`: its index).
    pub(super) fn obstacle(&self, i: usize) -> Result<Obstacle, String> {
        let kinds = [
            self.center.is_some() || self.radius.is_some(),
            self.rect.is_some(),
            self.polygon.is_some(),
            self.wall.is_some(),
        ];
        let n = kinds.iter().filter(|k| **k).count();
        if n != 1 {
            return Err(format!(
                "obstacles[{i}]: give exactly one of a disc (\"center\" and \"radius\"), \"box\", \"polygon\" or \"wall\"; {}",
                if n == 0 { "it has none".to_string() } else { "it mixes them".to_string() }
            ));
        }
        if self.holes.is_some() && self.polygon.is_none() {
            return Err(format!("obstacles[{i}]: \"holes\" belong to a \"polygon\""));
        }
        if kinds[0] {
            return match (self.center, self.radius) {
                (Some(c), Some(r)) => Ok(Obstacle::disc(c, r)),
                (None, _) => Err(format!("obstacles[{i}]: a disc needs \"center\" [x, y]")),
                (_, None) => Err(format!("obstacles[{i}]: a disc needs \"radius\"")),
            };
        }
        if let Some(b) = &self.rect {
            return Ok(Obstacle::shaped(
                b.center,
                Shape::new(Spec::Box {
                    size: b.size,
                    yaw: b.yaw,
                }),
            ));
        }
        if let Some(w) = &self.wall {
            let mid = (w.from + w.to) / 2.0;
            return Ok(Obstacle::shaped(
                mid,
                Shape::new(Spec::Wall {
                    half: w.to - mid,
                    thickness: w.thickness,
                })
                .with_source(mid, vec![vec![w.from, w.to]]),
            ));
        }
        let outer = self.polygon.as_deref().unwrap_or_default();
        let anchor = outer.first().map_or(DVec2::ZERO, |p| DVec2::from(*p));
        let ring =
            |r: &[[f64; 2]]| -> Vec<DVec2> { r.iter().map(|p| DVec2::from(*p) - anchor).collect() };
        let mut rings = vec![ring(outer)];
        rings.extend(self.holes.iter().flatten().map(|h| ring(h)));
        let abs = |r: &[[f64; 2]]| -> Vec<DVec2> { r.iter().map(|p| DVec2::from(*p)).collect() };
        let mut written = vec![abs(outer)];
        written.extend(self.holes.iter().flatten().map(|h| abs(h)));
        Ok(Obstacle::shaped(
            anchor,
            Shape::new(Spec::Polygon { rings }).with_source(anchor, written),
        ))
    }

    /// The file entry of `o` (without motion).
    pub(super) fn of(o: &Obstacle) -> Self {
        let Some(shape) = &o.shape else {
            return Self {
                center: Some(o.center),
                radius: Some(o.radius),
                ..Self::default()
            };
        };
        let c = o.center;
        // Unmoved: the file's own numbers (anchor-relative ones would round differently).
        let source = shape.source().filter(|(at, _)| *at == c).map(|s| &s.1);
        match &shape.spec {
            Spec::Box { size, yaw } => Self {
                rect: Some(BoxFile {
                    center: c,
                    size: *size,
                    yaw: *yaw,
                }),
                ..Self::default()
            },
            Spec::Wall { half, thickness } => {
                let (from, to) = match source.and_then(|s| s.first()) {
                    Some(ends) if ends.len() == 2 => (ends[0], ends[1]),
                    _ => (c - *half, c + *half),
                };
                Self {
                    wall: Some(WallFile {
                        from,
                        to,
                        thickness: *thickness,
                    }),
                    ..Self::default()
                }
            }
            Spec::Polygon { rings } => {
                let written: Vec<Vec<[f64; 2]>> = match source {
                    Some(s) => s
                        .iter()
                        .map(|r| r.iter().map(|p| p.to_array()).collect())
                        .collect(),
                    None => rings
                        .iter()
                        .map(|r| r.iter().map(|p| (*p + c).to_array()).collect())
                        .collect(),
                };
                Self {
                    polygon: written.first().cloned(),
                    holes: (written.len() > 1).then(|| written[1..].to_vec()),
                    ..Self::default()
                }
            }
        }
    }
}

/// Ours: one obstacle entry in the file's format (a disc, `box`, `wall` or
/// `polygon`, without `velocity` or `trajectory`) from JSON text, for an edit that adds or
/// reshapes obstacle `index` (the page's drawing tools). The values are checked when the
/// edited scene is validated as a whole.
///
/// # Errors
/// [`Error::Json`] for text that is not such an entry, naming `obstacles[index]`.
pub fn parse_obstacle(text: &str, index: usize) -> Result<Obstacle, Error> {
    let mut de = serde_json::Deserializer::from_str(text);
    let o = obstacle_from(&mut de, index)?;
    de.end()
        .map_err(|e| Error::Json(format!("obstacles[{index}]: {e}")))?;
    Ok(o)
}

/// [`parse_obstacle`] from any serde deserializer (the wasm edge reads a JS object).
///
/// # Errors
/// [`Error::Json`] for a value that is not an obstacle entry, naming `obstacles[index]`.
pub fn obstacle_from<'de, D: serde::Deserializer<'de>>(
    d: D,
    index: usize,
) -> Result<Obstacle, Error>
where
    D::Error: std::fmt::Display,
{
    let f = ObstacleFile::deserialize(d)
        .map_err(|e| Error::Json(format!("obstacles[{index}]: {e}")))?;
    if f.velocity.is_some() || f.trajectory.is_some() {
        return Err(Error::Json(format!(
            "obstacles[{index}]: a drawn or reshaped obstacle is given without \"velocity\" or \"trajectory\" (an obstacle keeps its own motion)"
        )));
    }
    f.obstacle(index).map_err(Error::Json)
}

/// A deserialisation error with where it happened: `obstacles[2].center: expected ...`
/// (nothing before the message when the document itself is at fault). A JavaScript error's
/// `Error: ` prefix (serde-wasm-bindgen's) is dropped.
pub(crate) fn located<E: std::fmt::Display>(e: &serde_path_to_error::Error<E>) -> String {
    let inner = e.inner().to_string();
    let inner = inner.strip_prefix("Error: ").unwrap_or(&inner).to_string();
    let path = e.path().to_string();
    if path.is_empty() || path == "." {
        inner
    } else {
        format!("{path}: {inner}")
    }
}
