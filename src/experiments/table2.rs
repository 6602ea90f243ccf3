//! Table 2: traditional APF, improved APF and RRT on every scenario, `trials` runs each, plus
//! the planners of ours (shortest path, robust, guided) and the length-ratio column (ours).
//!
//! APF is deterministic, so its repeated runs differ only in planning time (as in the paper,
//! "APF paths are deterministic; their path-related standard deviations are zero"); RRT uses
//! seeds `0..trials`. Path metrics are averaged over the successful runs; "—" when none.

use glam::DVec2;

use super::{col, mean_std_cell, run_all, short_name, time_col, Cell, RunOptions, Table};
use crate::metrics::Metrics;
use crate::planners::Planner;
use crate::scenario::Scenario;

/// The methods of Table 2 (the paper's three, then ours), as registry planners.
pub const METHODS: [Planner; 6] = [
    Planner::Traditional,
    Planner::Improved,
    Planner::Rrt,
    Planner::Shortest,
    Planner::Robust,
    Planner::Guided,
];

fn method_label(p: Planner) -> &'static str {
    match p {
        Planner::Traditional => "Traditional APF",
        Planner::Improved => "Improved APF",
        Planner::Rrt => "RRT",
        other => other.info().label,
    }
}

/// Paths of one scenario for the comparison figure (Figs. 6-9).
#[derive(Debug, Clone)]
pub struct ScenarioPaths {
    /// Scenario file stem.
    pub name: String,
    /// The scene.
    pub scenario: Scenario,
    /// `(method, path, reached)` for traditional, improved and RRT seed 0.
    pub paths: Vec<(&'static str, Vec<DVec2>, bool)>,
}

fn run_one(s: &Scenario, method: usize, trial: usize) -> (Metrics, Vec<DVec2>) {
    let r = crate::planners::run(s, METHODS[method], None, trial as u64).map(|r| r.result);
    match r {
        Ok(r) => (r.metrics, r.path),
        // Scenarios are validated when loaded; keep the impossible case a failure, not a panic.
        Err(_) => (
            Metrics::of_path(
                &[s.start],
                &crate::spatial::ObstacleSet::new(&[], 1.0),
                &s.bounds_rect(),
                s.goal,
                false,
                0.0,
            ),
            vec![s.start],
        ),
    }
}

/// What the successful runs did that a plain "success" hides: leaving the map, cutting a
/// disc between two points, or more than twice the shortest length.
fn flags(ok: &[&Metrics]) -> String {
    let mut out = Vec::new();
    if ok.iter().any(|m| !m.inside_bounds) {
        out.push("left the map");
    }
    if ok.iter().any(|m| !m.segments_clear) {
        out.push("cuts a disc");
    }
    if ok.iter().any(|m| m.length_ratio.is_some_and(|r| r > 2.0)) {
        out.push("> 2x shortest");
    }
    if out.is_empty() {
        "—".into()
    } else {
        out.join(", ")
    }
}

/// Run Table 2 on `scenarios` with `trials` runs per method.
pub fn run(
    scenarios: &[(String, Scenario)],
    trials: usize,
    opts: RunOptions,
) -> (Table, Vec<ScenarioPaths>) {
    let trials = trials.max(1);
    let mut jobs = Vec::new();
    for (si, _) in scenarios.iter().enumerate() {
        for (m, method) in METHODS.iter().enumerate() {
            // Only RRT differs between trials; the others are deterministic (times aside).
            let runs = if *method == Planner::Rrt || m < 2 {
                trials
            } else {
                1
            };
            for t in 0..runs {
                jobs.push((si, m, t));
            }
        }
    }
    let results = run_all("table 2", &jobs, opts, |&(si, m, t)| {
        run_one(&scenarios[si].1, m, t)
    });
    let mut rows = Vec::new();
    let mut figures = Vec::new();
    for (si, (name, s)) in scenarios.iter().enumerate() {
        let mut paths = Vec::new();
        for (m, method) in METHODS.iter().map(|p| method_label(*p)).enumerate() {
            let runs: Vec<&(Metrics, Vec<DVec2>)> = jobs
                .iter()
                .zip(&results)
                .filter(|((a, b, _), _)| *a == si && *b == m)
                .map(|(_, r)| r)
                .collect();
            let ok: Vec<&Metrics> = runs.iter().map(|r| &r.0).filter(|m| m.success).collect();
            let pick = |f: fn(&Metrics) -> f64| ok.iter().map(|m| f(m)).collect::<Vec<f64>>();
            rows.push(vec![
                Cell::text(format!("{} ({})", s.name, short_name(name))),
                Cell::text(method),
                Cell::Num(100.0 * ok.len() as f64 / runs.len() as f64, 0),
                mean_std_cell(&pick(|m| m.length), 2),
                mean_std_cell(&pick(|m| m.time_ms), 3),
                mean_std_cell(&pick(|m| m.smoothness), 2),
                mean_std_cell(&pick(|m| m.min_clearance.unwrap_or(f64::NAN)), 2),
                mean_std_cell(&pick(|m| m.length_ratio.unwrap_or(f64::NAN)), 3),
                Cell::text(flags(&ok)),
            ]);
            let first = runs[0];
            paths.push((method, first.1.clone(), first.0.success));
        }
        figures.push(ScenarioPaths {
            name: name.clone(),
            scenario: s.clone(),
            paths,
        });
    }
    let table = Table {
        name: "table2".into(),
        title: format!(
            "Table 2: comprehensive comparison ({trials} trials per method; RRT seeds 0..{trials}; shortest, robust and guided are ours, deterministic, one run each)"
        ),
        columns: vec![
            col("scenario", "Scenario"),
            col("method", "Method"),
            col("success_rate", "Success rate (%)"),
            col("length", "Path length (m)"),
            time_col("time_ms", "Planning time (ms)"),
            col("smoothness", "Smoothness (rad)"),
            col("min_clearance", "Min. safety distance (m)"),
            col("length_ratio", "Length ratio (ours)"),
            col("flags", "Flags (ours)"),
        ],
        rows,
    };
    (table, figures)
}
