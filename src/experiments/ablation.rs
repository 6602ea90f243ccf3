//! All eight combinations of the three toggles on every scenario: which improvement fixes
//! which failure. (The paper has no such table.)

use super::{col, run_all, short_name, Cell, RunOptions, Table};
use crate::params::Toggles;
use crate::planners::plan;
use crate::scenario::Scenario;
use crate::sim::PlanResult;

/// One cell of the ablation: scenario stem, toggles, result.
pub type AblationRun = (String, Toggles, PlanResult);

/// Run every combination on every scenario.
pub fn run(scenarios: &[(String, Scenario)], opts: RunOptions) -> (Table, Vec<AblationRun>) {
    let mut jobs = Vec::new();
    for (si, _) in scenarios.iter().enumerate() {
        for t in Toggles::all_combinations() {
            jobs.push((si, t));
        }
    }
    let results = run_all("ablation", &jobs, opts, |&(si, t)| {
        plan(&scenarios[si].1, t)
    });
    let mut rows = Vec::new();
    let mut runs = Vec::new();
    for ((si, t), r) in jobs.iter().zip(results) {
        let Ok(r) = r else { continue };
        let (name, s) = &scenarios[*si];
        let on = |b: bool| Cell::text(if b { "on" } else { "off" });
        let ok = r.metrics.success;
        let m = &r.metrics;
        rows.push(vec![
            Cell::text(format!("{} ({})", s.name, short_name(name))),
            on(t.field),
            on(t.subgoal),
            on(t.adaptive),
            Cell::text(r.outcome.as_str()),
            if ok {
                Cell::Num(m.length, 2)
            } else {
                Cell::Missing
            },
            if ok {
                Cell::Num(m.smoothness, 2)
            } else {
                Cell::Missing
            },
            if ok {
                m.min_clearance.map_or(Cell::Missing, |c| Cell::Num(c, 2))
            } else {
                Cell::Missing
            },
            Cell::Num(m.steps as f64, 0),
            Cell::Num(
                r.events
                    .iter()
                    .filter(|e| matches!(e, crate::sim::Event::Trap { .. }))
                    .count() as f64,
                0,
            ),
        ]);
        runs.push((name.clone(), *t, r));
    }
    let table = Table {
        name: "ablation".into(),
        title: "Ablation: every combination of the three improvements".into(),
        columns: vec![
            col("scenario", "Scenario"),
            col("field", "Field (Eq. 5-8)"),
            col("subgoal", "Sub-goal (Eq. 9-10)"),
            col("adaptive", "Adaptive (Eq. 11)"),
            col("outcome", "Outcome"),
            col("length", "Length (m)"),
            col("smoothness", "Smoothness (rad)"),
            col("min_clearance", "Min. safety (m)"),
            col("steps", "Steps"),
            col("traps", "Traps"),
        ],
        rows,
    };
    (table, runs)
}
