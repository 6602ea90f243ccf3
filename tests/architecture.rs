//! The layers of `src/` (docs/architecture.md): no import loops, and no module that imports
//! one above it. Reads the sources: an edge `a -> b` is any `crate::b...` path (or, inside a
//! parent, a path through a child module; inside a child, `super::`) outside comments and
//! test modules.
#![cfg(not(target_family = "wasm"))]

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Every module from the bottom up; a module may use only modules listed before it.
const LAYERS: &[&str] = &[
    // Plain data and numbers.
    "error",
    "shape::edge_grid",
    "shape",
    "shape::checks",
    "geometry",
    "orca",
    "maps::grid",
    "maps::movingai",
    "maps::ros",
    "maps",
    "display",
    "params::toggles",
    "params::table",
    "params",
    "params::checks",
    "spatial",
    "scenario::trajectory",
    "scenario::obstacle_file",
    "scenario",
    "scenario::checks",
    "heatmap",
    // The potential field and what is measured on a path.
    "field",
    "metrics",
    "random_field",
    "import::options",
    "import::sdf",
    "import::footprint",
    "import::files",
    "import::walk",
    "import",
    "raster",
    // The world model (discs at time t, the footprint, sensors).
    "world",
    // Sensing: what the LiDAR makes of the world (discs, tracks, the occupancy grid).
    "perception::discs",
    "perception::occupancy",
    "perception::walls",
    "perception::tracking",
    "perception",
    // The simulation loop under every planner.
    "sim::result",
    "sim",
    "sim::vehicle",
    "vehicle",
    // The planners and their one registry.
    "planners::shortest::disc_grid",
    "planners::shortest::corners",
    "planners::shortest::graph",
    "planners::shortest::eager",
    "planners::shortest::lazy",
    "planners::shortest",
    "planners::spacetime",
    "planners::rrt",
    "planners::apf",
    "planners::robust::memory",
    "planners::robust::surroundings",
    "planners::robust",
    "planners::robust::decide",
    "planners::robust::dynamic",
    "planners::guidance",
    "planners::registry",
    "planners::context",
    "planners::context::extended",
    "planners::scene",
    "planners",
    // Built on the planners.
    "sweep",
    "experiments",
    "experiments::*",
    "cli::failure",
    "cli::args",
    "cli::plan",
    "cli::import",
    "cli::experiments",
    "cli",
    "wasm::*",
    "wasm",
    "lib",
    "main",
];

fn rank(module: &str) -> usize {
    if let Some(i) = LAYERS.iter().position(|l| *l == module) {
        return i;
    }
    let parent = module.split("::").next().unwrap_or(module);
    LAYERS
        .iter()
        .position(|l| *l == format!("{parent}::*"))
        .unwrap_or_else(|| {
            panic!("module {module} is not in tests/architecture.rs LAYERS: place it in a layer")
        })
}

/// `src/a/b.rs` -> `a::b`, `src/a/mod.rs` -> `a`, `src/lib.rs` -> `lib`.
fn module_of(path: &Path, src: &Path) -> String {
    let rel = path.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts.join("::")
}

fn sources(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The code of a file without comments and without its `#[cfg(test)]` module.
fn code(text: &str) -> String {
    let body = text.split("#[cfg(test)]").next().unwrap_or(text);
    body.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Identifier-path segments following each occurrence of `prefix` (e.g. `crate::`).
fn paths_after(code: &str, prefix: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find(prefix) {
        let before = rest[..i].chars().last();
        rest = &rest[i + prefix.len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let mut segs = Vec::new();
        let mut s = rest;
        loop {
            let end = s
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(s.len());
            if end == 0 {
                break;
            }
            segs.push(s[..end].to_string());
            s = &s[end..];
            if let Some(t) = s.strip_prefix("::") {
                s = t;
            } else {
                break;
            }
        }
        out.push(segs);
    }
    out
}

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let modules: BTreeSet<String> = files.iter().map(|f| module_of(f, &src)).collect();
    // The longest module that is a prefix of `segs`.
    let resolve = |segs: &[String]| -> Option<String> {
        (1..=segs.len())
            .rev()
            .map(|n| segs[..n].join("::"))
            .find(|m| modules.contains(m))
    };
    let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        let m = module_of(f, &src);
        let text = code(&std::fs::read_to_string(f).unwrap());
        let mut targets = BTreeSet::new();
        for segs in paths_after(&text, "crate::") {
            if let Some(t) = resolve(&segs) {
                targets.insert(t);
            }
        }
        // A parent using a child by its relative name; a child using `super::`.
        let here: Vec<String> = if m == "lib" {
            Vec::new()
        } else {
            m.split("::").map(String::from).collect()
        };
        for child in modules
            .iter()
            .filter(|c| c.split("::").count() == here.len() + 1 && c.starts_with(&format!("{m}::")))
        {
            let name = child.rsplit("::").next().unwrap();
            if !paths_after(&text, &format!("{name}::")).is_empty()
                || text.contains(&format!("use {name};"))
            {
                targets.insert(child.clone());
            }
        }
        if here.len() > 1 || (here.len() == 1 && f.file_name().is_some_and(|n| n != "mod.rs")) {
            let parent = here[..here.len() - 1].join("::");
            for segs in paths_after(&text, "super::") {
                let mut full: Vec<String> = if parent.is_empty() {
                    Vec::new()
                } else {
                    parent.split("::").map(String::from).collect()
                };
                full.extend(segs);
                if let Some(t) = resolve(&full) {
                    targets.insert(t);
                } else if !parent.is_empty() {
                    targets.insert(parent.clone());
                }
            }
        }
        targets.remove(&m);
        edges.insert(m, targets);
    }
    edges
}

#[test]
fn no_module_imports_one_above_it() {
    let mut wrong = Vec::new();
    for (from, tos) in graph() {
        for to in tos {
            // Siblings in one `folder::*` layer share a rank; the loop test covers them.
            if rank(&to) > rank(&from)
                || (rank(&to) == rank(&from) && !LAYERS[rank(&from)].ends_with("::*"))
            {
                wrong.push(format!("{from} -> {to}"));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "expected every import to point down the layers of tests/architecture.rs, but these point up: {wrong:?}"
    );
}

#[test]
fn there_are_no_import_loops() {
    let g = graph();
    // Depth-first search for a back edge.
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match state.get(n) {
            Some(2) => return None,
            Some(1) => {
                let at = stack.iter().position(|s| s == n).unwrap_or(0);
                let mut cycle = stack[at..].to_vec();
                cycle.push(n.to_string());
                return Some(cycle);
            }
            _ => {}
        }
        state.insert(n.to_string(), 1);
        stack.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, g, state, stack) {
                return Some(c);
            }
        }
        stack.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in g.keys() {
        let mut stack = Vec::new();
        if let Some(cycle) = visit(n, &g, &mut state, &mut stack) {
            panic!(
                "expected no import loop in src/, found {}",
                cycle.join(" -> ")
            );
        }
    }
}

#[test]
fn the_layers_name_every_module() {
    for m in graph().keys() {
        let _ = rank(m);
    }
}
