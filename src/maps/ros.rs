//! ROS `map_server` maps: the YAML and its PGM or PNG image.

use std::path::Path;

use glam::DVec2;

use super::grid::{bad, Grid, MAX_CELLS};
use crate::error::Error;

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
    if bytes.starts_with(b"\x89PNG") {
        return decode_png(bytes, what);
    }
    decode_pgm(bytes, what)
}

/// An 8-bit PNG as grey levels (colour channels averaged).
fn decode_png(bytes: &[u8], what: &str) -> Result<(usize, usize, Vec<u8>), Error> {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder
        .read_info()
        .map_err(|e| bad(what, format!("not a readable PNG: {e}")))?;
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut buf)
        .map_err(|e| bad(what, format!("not a readable PNG: {e}")))?;
    let (w, h) = (info.width as usize, info.height as usize);
    if w * h > MAX_CELLS {
        return Err(bad(
            what,
            format!("a {w} x {h} image is larger than {MAX_CELLS} cells"),
        ));
    }
    let channels = info.color_type.samples();
    if info.bit_depth != png::BitDepth::Eight {
        return Err(bad(what, "only 8-bit PNG maps are read".into()));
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
    Ok((w, h, gray))
}

/// A PGM (P5 or P2) as grey levels scaled to 0-255.
fn decode_pgm(bytes: &[u8], what: &str) -> Result<(usize, usize, Vec<u8>), Error> {
    // PGM: magic, width, height, maxval (comments start with #), then the pixels.
    let binary = bytes.starts_with(b"P5");
    if !binary && !bytes.starts_with(b"P2") {
        return Err(bad(
            what,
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
            .ok_or_else(|| bad(what, "a PGM header needs width, height and maxval".into()))?;
        fields.push(v);
    }
    let (w, h, max) = (fields[0], fields[1], fields[2]);
    if w == 0 || h == 0 || w.saturating_mul(h) > MAX_CELLS || max == 0 || max > 255 {
        return Err(bad(
            what,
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
                what,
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
            .map_err(|_| bad(what, "a P2 PGM must be text".into()))?;
        let v: Vec<u8> = text
            .split_whitespace()
            .map(|t| t.parse::<usize>().map(scale))
            .collect::<Result<_, _>>()
            .map_err(|_| bad(what, "a P2 PGM pixel is not a number".into()))?;
        if v.len() < w * h {
            return Err(bad(
                what,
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
