//! Reading SDF: poses (composed in 3-D), numbers, child elements, and the repair of an
//! attribute Gazebo accepts and XML does not.

use glam::{DMat3, DVec3};

use crate::error::Error;

/// A 3-D pose: position and orientation (SDF's `x y z roll pitch yaw`).
#[derive(Debug, Clone, Copy)]
pub(super) struct Pose {
    pub(super) p: DVec3,
    pub(super) r: DMat3,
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
    pub(super) fn then(self, child: Pose) -> Pose {
        Pose {
            p: self.p + self.r * child.p,
            r: self.r * child.r,
        }
    }

    /// The point at local `v` in the world.
    pub(super) fn at(self, v: DVec3) -> DVec3 {
        self.p + self.r * v
    }
}

/// SDF's rotation: roll about X, then pitch about Y, then yaw about Z (extrinsic), so
/// `R = Rz(yaw) Ry(pitch) Rx(roll)`. A pure yaw is the plane's rotation, exactly.
pub(super) fn rotation(roll: f64, pitch: f64, yaw: f64) -> DMat3 {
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

pub(super) fn numbers(text: &str, what: &str) -> Result<Vec<f64>, Error> {
    text.split_whitespace()
        .map(|t| {
            t.parse::<f64>()
                .map_err(|_| Error::Invalid(format!("{what}: `{t}` is not a number")))
        })
        .collect()
}

pub(super) fn pose_of(node: roxmltree::Node<'_, '_>, what: &str) -> Result<Pose, Error> {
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

pub(super) fn child<'a, 'i>(
    node: roxmltree::Node<'a, 'i>,
    tag: &str,
) -> Option<roxmltree::Node<'a, 'i>> {
    node.children().find(|c| c.has_tag_name(tag))
}

pub(super) fn text_of(node: roxmltree::Node<'_, '_>, tag: &str) -> Option<String> {
    child(node, tag)
        .and_then(|c| c.text())
        .map(|t| t.trim().to_string())
}

/// SDF files in the wild carry an empty unquoted attribute (`<pose frame=>`, in the DynaBARN
/// worlds) that Gazebo's parser accepts and XML does not: read it as `frame=''`.
pub(super) fn repair(text: &str) -> String {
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
