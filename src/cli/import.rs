//! `apf import` and `apf movingai`: a Gazebo world, a ROS or Moving AI map as a scenario, and
//! Moving AI's scenario files run through the planners.

use std::path::Path;

use crate::planners::Planner;
use crate::scenario::Scenario;

use super::args::{parse_planner, ImportArgs};
use super::plan::point_arg;

pub(super) fn height_arg(text: Option<&str>) -> Result<Option<(f64, f64)>, String> {
    let Some(t) = text else { return Ok(None) };
    let bad = || format!("--height expects MIN..MAX in metres (e.g. 0.05..1.5), got `{t}`");
    let (a, b) = t.split_once("..").ok_or_else(bad)?;
    let (a, b): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(format!(
            "--height: MIN must be below MAX, both finite, got {a}..{b}"
        ));
    }
    Ok(Some((a, b)))
}

pub(super) fn run_import(file: &Path, args: ImportArgs) -> Result<(), String> {
    use crate::import::{import_sdf_in, Convention, ImportOptions, DEFAULT_HEIGHT};
    let ImportArgs {
        convention,
        start,
        goal,
        bounds,
        name,
        out,
        models,
        height,
        skip,
        svg,
        unknown,
    } = args;
    let out = out.as_deref();
    let unknown = match unknown.trim() {
        "blocked" => crate::maps::Unknown::Blocked,
        "free" => crate::maps::Unknown::Free,
        other => return Err(format!("unknown --unknown `{other}`; use blocked or free")),
    };
    let convention = match convention.trim() {
        "none" => Convention::None,
        "barn" => Convention::Barn,
        other => return Err(format!("unknown --convention `{other}`; use barn or none")),
    };
    let bounds = match bounds.as_deref() {
        None => None,
        Some([a, b, c, d]) => Some([*a, *b, *c, *d]),
        Some(other) => {
            return Err(format!(
                "--bounds must be four numbers xmin,ymin,xmax,ymax, got {other:?}"
            ))
        }
    };
    for d in &models {
        if !d.is_dir() {
            return Err(format!("--models {}: not a folder", d.display()));
        }
    }
    let height = height_arg(height.as_deref())?;
    let opts = ImportOptions {
        convention,
        start: point_arg("start", start)?,
        goal: point_arg("goal", goal)?,
        bounds,
        name,
        models,
        height,
        skip,
    };
    if let Some(grid) = crate::maps::read_file(file, unknown) {
        return import_map(
            file,
            &grid.map_err(|e| e.to_string())?,
            &opts,
            svg.as_deref(),
            out,
        );
    }
    let text = std::fs::read_to_string(file)
        .map_err(|e| format!("{}: cannot read: {e}", file.display()))?;
    let slice = height.unwrap_or(DEFAULT_HEIGHT);
    let problem_given =
        opts.convention != Convention::None || (opts.start.is_some() && opts.goal.is_some());
    if !problem_given {
        if let Some(svg) = &svg {
            return picture_only(file, &text, &opts, slice, svg);
        }
    }
    let imported = import_sdf_in(&text, &opts, file.parent())
        .map_err(|e| format!("{}: {e}", file.display()))?;
    for w in &imported.warnings {
        eprintln!("{}: warning: {w}", file.display());
    }
    eprintln!("{}: {}", file.display(), imported.summary.line(slice));
    write_imported(&imported.scenario, svg.as_deref(), out)
}

/// A world without a start and a goal: only its picture, to choose them from.
fn picture_only(
    file: &Path,
    text: &str,
    opts: &crate::import::ImportOptions,
    slice: (f64, f64),
    svg: &Path,
) -> Result<(), String> {
    let g = crate::import::import_geometry(text, opts, file.parent())
        .map_err(|e| format!("{}: {e}", file.display()))?;
    for w in &g.warnings {
        eprintln!("{}: warning: {w}", file.display());
    }
    eprintln!("{}: {}", file.display(), g.summary.line(slice));
    let bounds = opts
        .bounds
        .unwrap_or_else(|| crate::import::extent(&g.obstacles, &[]));
    let picture =
        crate::experiments::figures::world_svg(&g.name, bounds, &g.obstacles, None, None)?;
    std::fs::write(svg, picture).map_err(|e| format!("{}: cannot write: {e}", svg.display()))?;
    eprintln!(
        "{}: wrote {} (no --start/--goal given: no scenario written)",
        file.display(),
        svg.display()
    );
    Ok(())
}

/// An imported scenario: its picture to `svg` when asked, its JSON to `out` or stdout.
pub(super) fn write_imported(
    s: &Scenario,
    svg: Option<&Path>,
    out: Option<&Path>,
) -> Result<(), String> {
    if let Some(svg) = svg {
        let picture = crate::experiments::figures::world_svg(
            &s.name,
            s.bounds,
            &s.obstacles,
            Some(s.start),
            Some(s.goal),
        )?;
        std::fs::write(svg, picture)
            .map_err(|e| format!("{}: cannot write: {e}", svg.display()))?;
    }
    let json = s.to_json();
    match out {
        Some(p) => std::fs::write(p, json + "\n")
            .map_err(|e| format!("{}: cannot write: {e}", p.display()))?,
        None => println!("{json}"),
    }
    Ok(())
}

/// `apf import` of a grid map (Moving AI `.map`, ROS `.yaml`): its polygons as a scenario.
pub(super) fn import_map(
    file: &Path,
    grid: &crate::maps::Grid,
    opts: &crate::import::ImportOptions,
    svg: Option<&Path>,
    out: Option<&Path>,
) -> Result<(), String> {
    let name = opts.name.clone().unwrap_or_else(|| {
        file.file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string()
    });
    let blocked = grid.blocked.iter().filter(|b| **b).count();
    let (start, goal) = match (opts.start, opts.goal) {
        (Some(a), Some(b)) => (a, b),
        _ if svg.is_some() => {
            let obstacles = grid.obstacles();
            let bounds = opts.bounds.unwrap_or_else(|| grid.bounds());
            let picture =
                crate::experiments::figures::world_svg(&name, bounds, &obstacles, None, None)?;
            let svg = svg.expect("checked");
            std::fs::write(svg, picture)
                .map_err(|e| format!("{}: cannot write: {e}", svg.display()))?;
            eprintln!(
                "{}: a {} x {} map, {blocked} blocked cells as {} polygons; wrote {} (no --start/--goal given: no scenario written)",
                file.display(),
                grid.width,
                grid.height,
                obstacles.len(),
                svg.display()
            );
            return Ok(());
        }
        _ => {
            return Err(format!(
                "{}: a map needs --start=X,Y and --goal=X,Y (scene coordinates: a Moving AI cell (x, y) is [x, x+1] x [y, y+1], its centre x+0.5, y+0.5); add --svg FILE to see it first",
                file.display()
            ))
        }
    };
    let s = crate::maps::scenario(grid, &name, start, goal, opts.bounds)
        .map_err(|e| format!("{}: {e}", file.display()))?;
    eprintln!(
        "{}: a {} x {} map, {blocked} blocked cells as {} polygons",
        file.display(),
        grid.width,
        grid.height,
        s.obstacles.len()
    );
    write_imported(&s, svg, out)
}

/// `apf movingai`: the output and whether `shortest` was never longer than the optimum.
pub(super) fn run_movingai(
    map: &Path,
    scen: &Path,
    first: usize,
    planners: &[String],
    format: &str,
) -> Result<(String, bool), String> {
    use crate::maps::{read_movingai, read_scen};
    if format != "text" && format != "json" {
        return Err(format!("--format must be text or json, got `{format}`"));
    }
    if first == 0 || first > 100_000 {
        return Err(format!("--first must be between 1 and 100000, got {first}"));
    }
    let mut chosen: Vec<Planner> = Vec::new();
    for p in planners {
        let p = parse_planner(p.trim())?;
        if p != Planner::Shortest && !chosen.contains(&p) {
            chosen.push(p);
        }
    }
    let read = |p: &Path| {
        std::fs::read_to_string(p).map_err(|e| format!("{}: cannot read: {e}", p.display()))
    };
    let grid = read_movingai(&read(map)?, &map.display().to_string()).map_err(|e| e.to_string())?;
    let cases = read_scen(&read(scen)?, &scen.display().to_string()).map_err(|e| e.to_string())?;
    let name = map
        .file_stem()
        .unwrap_or_default()
        .to_string_lossy()
        .to_string();
    let mut rows = Vec::new();
    let mut ok = true;
    let mut lines = vec![format!(
        "{:>5} {:>10} {:>10} {:>6}  {}",
        "case",
        "optimal",
        "shortest",
        "ratio",
        chosen
            .iter()
            .map(|p| format!("{:>14}", p.name()))
            .collect::<Vec<_>>()
            .join(" ")
    )];
    for (k, c) in cases.iter().take(first).enumerate() {
        if c.start == c.goal {
            continue;
        }
        let (line, row, longer) = movingai_case(&grid, &name, scen, k, c, &chosen)?;
        ok &= !longer;
        lines.push(line);
        rows.push(row);
    }
    let text = if format == "json" {
        serde_json::to_string_pretty(&serde_json::json!({"map": name, "cases": rows,
            "shortest_never_longer": ok}))
        .map_err(|e| e.to_string())?
    } else {
        lines.push(format!(
            "shortest is {} longer than the 8-connected optimum, within the file's rounding (lengths in cells; a planner's length only when it succeeds strictly, and it stops within goal_tolerance of the goal)",
            if ok { "never" } else { "SOMETIMES" }
        ));
        lines.join("\n")
    };
    Ok((text, ok))
}

/// One case of a Moving AI scenario file: its text line, its JSON row, and whether `shortest`
/// came out longer than the file's optimum (beyond its rounding).
fn movingai_case(
    grid: &crate::maps::Grid,
    name: &str,
    scen: &Path,
    k: usize,
    c: &crate::maps::Case,
    chosen: &[Planner],
) -> Result<(String, serde_json::Value, bool), String> {
    use crate::maps::scenario;
    let s = scenario(grid, &format!("{name} case {k}"), c.start, c.goal, None)
        .map_err(|e| format!("{}: case {k}: {e}", scen.display()))?;
    let ctx = crate::planners::IndexedScene::new(&s).map_err(|e| e.to_string())?;
    let short = ctx.shortest().map_err(|e| e.to_string())?.map(|p| p.length);
    // The file rounds its lengths to about six digits (1.41421 for the square root of 2).
    let longer = short.map_or(true, |l| l > c.optimal * (1.0 + 1e-5) + 1e-5);
    let mut cells = Vec::new();
    let mut json = Vec::new();
    for p in chosen {
        let r = ctx.run(*p, None, 0).map_err(|e| e.to_string())?.result;
        let m = &r.metrics;
        cells.push(if m.strict_success {
            format!("{:>14}", format!("{:.3}", m.length))
        } else {
            format!("{:>14}", r.outcome.as_str())
        });
        json.push(
            serde_json::json!({"planner": p.name(), "outcome": r.outcome.as_str(),
            "strict_success": m.strict_success, "length": m.length}),
        );
    }
    let line = format!(
        "{k:>5} {:>10.5} {:>10} {:>6}  {}{}",
        c.optimal,
        short.map_or("-".into(), |l| format!("{l:.5}")),
        short.map_or("-".into(), |l| format!("{:.3}", l / c.optimal)),
        cells.join(" "),
        if longer { "  LONGER THAN OPTIMAL" } else { "" }
    );
    let row = serde_json::json!({"case": k, "start": [c.start.x, c.start.y],
        "goal": [c.goal.x, c.goal.y], "optimal_8_connected": c.optimal,
        "shortest": short, "planners": json});
    Ok((line, row, longer))
}
