//! Finding what a world refers to: included models (`model://NAME`), mesh files, and reading
//! STL and OBJ meshes.

use std::path::{Path, PathBuf};

use glam::DVec3;

/// The model file of an include's `uri`: `model://NAME[/...]` in the first folder that has
/// `NAME/model.sdf` (or the SDF file its `model.config` names); a plain or `file://` path as is.
pub(super) fn resolve_model(uri: &str, dirs: &[PathBuf]) -> Option<PathBuf> {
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

pub(super) fn model_file(dir: &Path) -> Option<PathBuf> {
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
pub(super) fn resolve_file(uri: &str, dirs: &[PathBuf], here: Option<&Path>) -> Option<PathBuf> {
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
pub(super) fn read_mesh(path: &Path) -> Result<Vec<DVec3>, String> {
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
