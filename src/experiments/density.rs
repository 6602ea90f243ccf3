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
use crate::planners::{Context, Planner};
use crate::random_field::{clutter_scenario, ClutterSpec};

/// The densities of the sweep (discs per square metre).
pub const DENSITIES: [f64; 3] = [0.015, 0.03, 0.045];

/// One planner at one density.
#[derive(Debug, Clone, PartialEq)]
pub struct Cellwise {
    /// Discs per square metre.
    pub density: f64,
    /// The planner.
    pub planner: Planner,
    /// Fields tried.
    pub fields: usize,
    /// Fields whose goal a point can reach.
    pub reachable: usize,
    /// Fields whose goal is reachable with the safety margin (what robust/guided need).
    pub reachable_margin: usize,
    /// Strict successes among the reachable fields.
    pub successes: usize,
    /// Length ratios of the successes, sorted.
    pub ratios: Vec<f64>,
    /// Smallest clearance of a successful path (m).
    pub min_clearance: Option<f64>,
}

/// The 95 % Wilson score interval of `k` successes in `n` trials, in percent.
#[must_use]
pub fn wilson(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 100.0);
    }
    let (k, n, z) = (k as f64, n as f64, 1.959_963_984_540_054);
    let p = k / n;
    let denom = 1.0 + z * z / n;
    let centre = (p + z * z / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / denom;
    (
        100.0 * (centre - half).max(0.0),
        100.0 * (centre + half).min(1.0),
    )
}

/// The `q`-quantile (nearest rank) of sorted `v`.
#[must_use]
pub fn quantile(v: &[f64], q: f64) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let k = ((v.len() as f64 * q).ceil() as usize).clamp(1, v.len()) - 1;
    Some(v[k])
}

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
    // Each job: one scene, every planner (the context shares the index and the shortest path).
    let results = run_all("density", &jobs, opts, |&(d, i)| {
        let spec = ClutterSpec {
            density: densities[d],
            ..ClutterSpec::default()
        };
        let s = clutter_scenario(&spec, seed + i as u64);
        let Ok(ctx) = Context::new(&s) else {
            return None;
        };
        let reachable = ctx.shortest().ok().flatten().is_some();
        let margin = ctx.guidance().ok().flatten().is_some();
        let runs: Vec<_> = Planner::ALL
            .iter()
            .map(|&p| ctx.run(p, None, i as u64).ok().map(|r| r.result.metrics))
            .collect();
        Some((reachable, margin, runs))
    });
    let mut cells = Vec::new();
    for (d, &density) in densities.iter().enumerate() {
        for (pi, &planner) in Planner::ALL.iter().enumerate() {
            let mut c = Cellwise {
                density,
                planner,
                fields: 0,
                reachable: 0,
                reachable_margin: 0,
                successes: 0,
                ratios: Vec::new(),
                min_clearance: None,
            };
            for ((jd, _), r) in jobs.iter().zip(&results) {
                let Some((reachable, margin, runs)) = r else {
                    continue;
                };
                if *jd != d {
                    continue;
                }
                c.fields += 1;
                c.reachable_margin += usize::from(*margin);
                if !reachable {
                    continue;
                }
                c.reachable += 1;
                if let Some(m) = runs[pi].filter(|m| m.strict_success) {
                    c.successes += 1;
                    if let Some(ratio) = m.length_ratio {
                        c.ratios.push(ratio);
                    }
                    if let Some(cl) = m.min_clearance {
                        c.min_clearance = Some(c.min_clearance.map_or(cl, |x: f64| x.min(cl)));
                    }
                }
            }
            c.ratios.sort_by(f64::total_cmp);
            cells.push(c);
        }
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
