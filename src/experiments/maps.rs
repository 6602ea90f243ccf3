//! Ours: the public maps and worlds in `../shared/benchmarks` (RESULTS.md, "Maps
//! and imported worlds"): every planner on Moving AI maps beside the files' optimal
//! 8-connected lengths, the any-angle problems' published optimal lengths beside `shortest`'s,
//! and what the Gazebo importer makes of other projects' worlds.

use std::path::{Path, PathBuf};

use super::{col, Cell, Table};
use crate::maps::{read_anyangle, read_movingai, read_scen, scenario};
use crate::planners::{IndexedScene, Planner};

/// Tables and SVG figures `(file name, svg)`, as the report takes them.
pub type Tables = (Vec<Table>, Vec<(String, String)>);

/// The Moving AI maps of the table with how many of their cases (from the first).
pub const MOVINGAI: &[(&str, usize)] = &[("arena", 160), ("Berlin_0_256", 20)];

const PLANNERS: [Planner; 5] = [
    Planner::Traditional,
    Planner::Improved,
    Planner::Rrt,
    Planner::Robust,
    Planner::Guided,
];

/// `APF_BENCHMARKS`, else `../shared/benchmarks` (from here or beside the project), when it
/// holds the Moving AI maps.
#[must_use]
pub fn default_dir() -> Option<PathBuf> {
    let candidates = match std::env::var_os("APF_BENCHMARKS") {
        Some(root) => vec![PathBuf::from(root)],
        None => vec![
            PathBuf::from("../shared/benchmarks"),
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/benchmarks"),
        ],
    };
    candidates
        .into_iter()
        .find(|d| d.join("movingai/arena.map").is_file())
}

fn read(p: &Path) -> Result<String, String> {
    std::fs::read_to_string(p).map_err(|e| format!("{}: cannot read: {e}", p.display()))
}

/// The three tables.
///
/// # Errors
/// A benchmark file that cannot be read or parsed.
pub fn output(dir: &Path) -> Result<Tables, String> {
    Ok((
        vec![movingai(dir)?, anyangle(dir)?, gazebo(dir)?],
        Vec::new(),
    ))
}

fn movingai(dir: &Path) -> Result<Table, String> {
    let mut columns = vec![
        col("map", "Map"),
        col("cases", "Cases"),
        col("never_longer", "shortest ≤ optimum"),
        col("ratio_mean", "shortest / optimum, mean"),
        col("ratio_min", "min"),
    ];
    for p in PLANNERS {
        columns.push(col(p.name(), p.info().label));
    }
    let mut rows = Vec::new();
    for (name, first) in MOVINGAI {
        let map = dir.join(format!("movingai/{name}.map"));
        let scen = dir.join(format!("movingai/{name}.map.scen"));
        let grid =
            read_movingai(&read(&map)?, &map.display().to_string()).map_err(|e| e.to_string())?;
        let cases =
            read_scen(&read(&scen)?, &scen.display().to_string()).map_err(|e| e.to_string())?;
        let (mut n, mut never, mut ratios) = (0usize, 0usize, Vec::new());
        let mut wins = [0usize; PLANNERS.len()];
        for c in cases.iter().take(*first).filter(|c| c.start != c.goal) {
            let s = scenario(&grid, name, c.start, c.goal, None).map_err(|e| e.to_string())?;
            let ctx = IndexedScene::new(&s).map_err(|e| e.to_string())?;
            let short = ctx.shortest().map_err(|e| e.to_string())?.map(|p| p.length);
            n += 1;
            if let Some(l) = short {
                if l <= c.optimal * (1.0 + 1e-5) + 1e-5 {
                    never += 1;
                }
                ratios.push(l / c.optimal);
            }
            for (k, p) in PLANNERS.iter().enumerate() {
                let r = ctx.run(*p, None, 0).map_err(|e| e.to_string())?.result;
                wins[k] += usize::from(r.metrics.strict_success);
            }
        }
        let mean = ratios.iter().sum::<f64>() / ratios.len().max(1) as f64;
        let min = ratios.iter().copied().fold(f64::INFINITY, f64::min);
        let mut row = vec![
            Cell::text(format!("{name} ({} x {})", grid.width, grid.height)),
            Cell::Num(n as f64, 0),
            Cell::text(format!("{never} of {n}")),
            Cell::Num(mean, 3),
            Cell::Num(min, 3),
        ];
        for w in wins {
            row.push(Cell::Num(100.0 * w as f64 / n.max(1) as f64, 1));
        }
        rows.push(row);
    }
    Ok(Table {
        name: "maps_movingai".into(),
        title: "Ours: Moving AI maps (cells of 1 m; the cases of the .scen files from the first), `shortest`'s exact any-angle length against the file's optimal 8-connected length, and each planner's strict success (%)".into(),
        columns,
        rows,
    })
}

fn anyangle(dir: &Path) -> Result<Table, String> {
    let a = dir.join("anyangle/def_i0EREKID_iED_iED_iP");
    let grid = read_anyangle(&read(&a.join("maze.txt"))?, "maze.txt").map_err(|e| e.to_string())?;
    let obstacles = grid.obstacles();
    let bounds = grid.rect();
    let mut files: Vec<PathBuf> = std::fs::read_dir(&a)
        .map_err(|e| format!("{}: {e}", a.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "problem"))
        .collect();
    files.sort();
    let mut rows = Vec::new();
    for p in files {
        let t = read(&p)?;
        let get = |k: &str| -> Result<f64, String> {
            t.lines()
                .find(|l| l.starts_with(k))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| format!("{}: no {k}", p.display()))
        };
        let (s, g) = (
            glam::DVec2::new(get("sx:")?, get("sy:")?),
            glam::DVec2::new(get("ex:")?, get("ey:")?),
        );
        let want = get("shortestPathLength:")?;
        let got =
            crate::planners::shortest::shortest_in(s, g, &bounds, &obstacles).map(|p| p.length);
        rows.push(vec![
            Cell::text(p.file_stem().unwrap_or_default().to_string_lossy()),
            Cell::text(format!("({}, {}) → ({}, {})", s.x, s.y, g.x, g.y)),
            Cell::Num(want, 6),
            got.map_or(Cell::Missing, |v| Cell::Num(v, 6)),
            got.map_or(Cell::Missing, |v| Cell::Num((v - want).abs() * 1e6, 1)),
        ]);
    }
    Ok(Table {
        name: "maps_anyangle".into(),
        title: "Ours: the any-angle problems (a 100 x 100 grid of 0/1 cells; start and end on grid vertices), the published optimal length against `shortest`'s".into(),
        columns: vec![
            col("problem", "Problem"),
            col("from_to", "From → to (vertices)"),
            col("published", "Published optimum"),
            col("shortest", "`shortest`"),
            col("difference_micro", "Difference (1e-6)"),
        ],
        rows,
    })
}

fn gazebo(dir: &Path) -> Result<Table, String> {
    use crate::import::{import_geometry, ImportOptions};
    let g = dir.join("gazebo");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&g)
        .map_err(|e| format!("{}: {e}", g.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "world"))
        .collect();
    files.sort();
    let opts = ImportOptions {
        models: vec![g.join("models")],
        ..ImportOptions::default()
    };
    let mut rows = Vec::new();
    for f in files {
        let geo = import_geometry(&read(&f)?, &opts, f.parent())
            .map_err(|e| format!("{}: {e}", f.display()))?;
        let s = &geo.summary;
        let area: f64 = geo
            .obstacles
            .iter()
            .map(|o| match &o.shape {
                None => std::f64::consts::PI * o.radius * o.radius,
                Some(sh) => sh.area(),
            })
            .sum();
        rows.push(vec![
            Cell::text(f.file_name().unwrap_or_default().to_string_lossy()),
            Cell::Num(s.models as f64, 0),
            Cell::Num(s.includes as f64, 0),
            Cell::Num(s.discs as f64, 0),
            Cell::Num(s.rows as f64, 0),
            Cell::text(format!("{} / {}", s.below, s.above)),
            Cell::Num(s.skipped as f64, 0),
            Cell::Num(area, 2),
        ]);
    }
    Ok(Table {
        name: "gazebo_imports".into(),
        title: "Ours: other projects' Gazebo worlds through `apf import --models gazebo/models` (height slice 0.05..1.5 m): what became what, and the footprint area imported (m²; every shape exact, nothing covered by extra discs)".into(),
        columns: vec![
            col("world", "World"),
            col("models", "Models"),
            col("includes", "Includes resolved"),
            col("discs", "Discs"),
            col("boxes_polygons", "Boxes / polygons"),
            col("dropped", "Dropped below / above"),
            col("skipped", "Skipped"),
            col("area", "Footprint (m²)"),
        ],
        rows,
    })
}
