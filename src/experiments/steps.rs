//! Step-size study (section 3.3): adaptive step (Eq. 11) against fixed 0.1 m and fixed 0.5 m,
//! with the other two improvements on, on every scenario. The paper claims -23.5% path length
//! and -28.6% turning for adaptive versus fixed 0.1 m in S5, and failure at fixed 0.5 m.

use super::{col, run_all, short_name, Cell, RunOptions, Table};
use crate::params::Toggles;
use crate::planners::plan;
use crate::scenario::Scenario;
use crate::sim::PlanResult;

/// The three strategies: label, adaptive on?, fixed step.
pub const STRATEGIES: [(&str, bool, f64); 3] = [
    ("adaptive 0.1-0.5 m", true, 0.1),
    ("fixed 0.1 m", false, 0.1),
    ("fixed 0.5 m", false, 0.5),
];

/// Run the three strategies on every scenario; results in scenario-major order.
pub fn run(
    scenarios: &[(String, Scenario)],
    opts: RunOptions,
) -> (Table, Vec<(String, &'static str, PlanResult)>) {
    let mut jobs = Vec::new();
    for (si, _) in scenarios.iter().enumerate() {
        for k in 0..STRATEGIES.len() {
            jobs.push((si, k));
        }
    }
    let results = run_all("steps", &jobs, opts, |&(si, k)| {
        let (_, adaptive, fixed) = STRATEGIES[k];
        let mut s = scenarios[si].1.clone();
        s.params.step_fixed = fixed;
        plan(
            &s,
            Toggles {
                adaptive,
                ..Toggles::IMPROVED
            },
        )
    });
    let mut rows = Vec::new();
    let mut runs = Vec::new();
    for (si, (name, s)) in scenarios.iter().enumerate() {
        let of = |k: usize| results[si * STRATEGIES.len() + k].as_ref().ok();
        let base = of(1).filter(|r| r.metrics.success);
        for (k, (label, _, _)) in STRATEGIES.iter().enumerate() {
            let Some(r) = of(k) else { continue };
            let ok = r.metrics.success;
            let rel = |v: f64, b: f64| {
                if ok && b > 0.0 {
                    Cell::Num(100.0 * (v - b) / b, 1)
                } else {
                    Cell::Missing
                }
            };
            rows.push(vec![
                Cell::text(format!("{} ({})", s.name, short_name(name))),
                Cell::text(*label),
                Cell::text(r.outcome.as_str()),
                if ok {
                    Cell::Num(r.metrics.length, 2)
                } else {
                    Cell::Missing
                },
                if ok {
                    Cell::Num(r.metrics.smoothness, 2)
                } else {
                    Cell::Missing
                },
                Cell::Num(r.metrics.steps as f64, 0),
                base.map_or(Cell::Missing, |b| rel(r.metrics.length, b.metrics.length)),
                base.map_or(Cell::Missing, |b| {
                    rel(r.metrics.smoothness, b.metrics.smoothness)
                }),
            ]);
            runs.push((name.clone(), *label, r.clone()));
        }
    }
    let table = Table {
        name: "steps".into(),
        title: "Step-size study: adaptive vs fixed steps (field and sub-goal on)".into(),
        columns: vec![
            col("scenario", "Scenario"),
            col("strategy", "Step strategy"),
            col("outcome", "Outcome"),
            col("length", "Length (m)"),
            col("smoothness", "Smoothness (rad)"),
            col("steps", "Steps"),
            col("length_vs_fixed_0_1", "Length vs fixed 0.1 (%)"),
            col("smoothness_vs_fixed_0_1", "Turning vs fixed 0.1 (%)"),
        ],
        rows,
    };
    (table, runs)
}
