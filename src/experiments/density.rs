//! Ours: the clutter-density sweep. Seeded cluttered scenes
//! ([`crate::random_field::clutter_scenario`]) at several densities, every planner of the
//! registry on each, with the strict success of the experiments beyond the paper (goal reached,
//! every point inside the bounds, no segment entering a disc).
//!
//! Per density and planner: strict success over the fields whose goal a point can reach
//! (the shortest path exists) with a 95 % Wilson confidence interval, the length ratio's median
//! and 90th percentile over the successes, and the smallest clearance of a successful path.
//! Field `i` of density `d` uses seed `seed + i` (the same scenes for every planner); RRT on
//! it seed `i`.

use super::{col, run_all, Cell, RunOptions, Table};
use crate::sweep::{aggregate, density_trial};
pub use crate::sweep::{quantile, wilson, Cellwise};

/// The densities of the sweep (discs per square metre).
pub const DENSITIES: [f64; 3] = crate::sweep::DEFAULT_DENSITIES;

/// Run the sweep: `fields` scenes per density from `seed`.
pub fn run(
    densities: &[f64],
    fields: usize,
    seed: u64,
    opts: RunOptions,
) -> (Table, Vec<Cellwise>) {
    let jobs: Vec<(usize, usize)> = (0..densities.len())
        .flat_map(|d| (0..fields).map(move |i| (d, i)))
        .collect();
    // Each job: one scene, every planner (the context shares the index and the shortest path);
    // the same trial the page's Robustness panel runs (crate::sweep).
    let results = run_all("density", &jobs, opts, |&(d, i)| {
        density_trial(densities[d], seed, i)
    });
    let mut cells = Vec::new();
    for (d, &density) in densities.iter().enumerate() {
        let mine: Vec<_> = jobs
            .iter()
            .zip(&results)
            .filter(|((jd, _), _)| *jd == d)
            .map(|(_, r)| r.clone())
            .collect();
        cells.extend(aggregate(Some(density), &mine));
    }
    let rows = cells
        .iter()
        .map(|c| {
            let rate = 100.0 * c.successes as f64 / c.reachable.max(1) as f64;
            let (lo, hi) = wilson(c.successes, c.reachable);
            let num = |v: Option<f64>, d| v.map_or(Cell::Missing, |v| Cell::Num(v, d));
            vec![
                Cell::Num(c.density, 3),
                Cell::text(c.planner.info().label),
                Cell::Num(c.fields as f64, 0),
                Cell::Num(c.reachable as f64, 0),
                Cell::Num(c.reachable_margin as f64, 0),
                Cell::Num(c.successes as f64, 0),
                Cell::Num(rate, 1),
                Cell::text(format!("{lo:.1}-{hi:.1}")),
                num(quantile(&c.ratios, 0.5), 3),
                num(quantile(&c.ratios, 0.9), 3),
                num(c.min_clearance, 3),
            ]
        })
        .collect();
    let table = Table {
        name: "robustness_density".into(),
        title: format!(
            "Ours: clutter-density sweep, {fields} seeded 30 x 30 m scenes per density (discs r 0.3-1.5 m, overlaps allowed, seeds {seed}..{}); strict success = reached, inside the bounds, no segment in a disc",
            seed + fields as u64
        ),
        columns: vec![
            col("density", "Density (1/m²)"),
            col("planner", "Planner"),
            col("fields", "Fields"),
            col("reachable", "Reachable"),
            col("reachable_margin", "Reachable with margin"),
            col("successes", "Strict successes"),
            col("success_rate", "Success (% of reachable)"),
            col("ci95", "95 % CI (%)"),
            col("ratio_median", "Length ratio median"),
            col("ratio_p90", "Length ratio p90"),
            col("min_clearance", "Min. clearance (m)"),
        ],
        rows,
    };
    (table, cells)
}
