//! Ours: what each toggle of `robust` and `guided` is worth. Each preset, then the preset
//! with one toggle switched off, on the paper's scenarios and on seeded cluttered scenes.

use super::{col, run_all, short_name, Cell, RunOptions, Table};
use crate::params::{Toggles, OUR_TOGGLES, PAPER_TOGGLES};
use crate::planners::IndexedScene;
use crate::random_field::{clutter_scenario, ClutterSpec};
use crate::scenario::Scenario;

/// The variants: `(label, toggles)` for each preset and each leave-one-out.
#[must_use]
pub fn variants() -> Vec<(String, Toggles)> {
    let mut out = Vec::new();
    for (name, preset) in [("robust", Toggles::ROBUST), ("guided", Toggles::GUIDED)] {
        out.push((name.to_string(), preset));
        for t in PAPER_TOGGLES.iter().chain(OUR_TOGGLES.iter()) {
            if preset.get(t) == Some(true) {
                let mut v = preset;
                let _ = v.set(t, false);
                out.push((format!("{name} without {t}"), v));
            }
        }
    }
    out
}

/// Run every variant on `scenarios` and on `clutter_fields` scenes of density 0.03.
pub fn run(scenarios: &[(String, Scenario)], clutter_fields: usize, opts: RunOptions) -> Table {
    let vars = variants();
    let spec = ClutterSpec::default();
    let mut scenes: Vec<Scenario> = scenarios.iter().map(|(_, s)| s.clone()).collect();
    scenes.extend((0..clutter_fields as u64).map(|i| clutter_scenario(&spec, i)));
    let jobs: Vec<usize> = (0..scenes.len()).collect();
    let results = run_all("ours ablation", &jobs, opts, |&k| {
        let Ok(ctx) = IndexedScene::new(&scenes[k]) else {
            return Vec::new();
        };
        vars.iter()
            .map(|(_, t)| {
                ctx.run_toggles(*t).ok().map(|mut r| {
                    r.metrics.set_yardstick(ctx.yardstick());
                    r.metrics
                })
            })
            .collect::<Vec<_>>()
    });
    let n_paper = scenarios.len();
    let names: Vec<String> = scenarios.iter().map(|(n, _)| short_name(n)).collect();
    let rows = vars
        .iter()
        .enumerate()
        .map(|(v, (label, _))| {
            let metric = |k: usize| results[k].get(v).copied().flatten();
            let failed: Vec<&str> = (0..n_paper)
                .filter(|&k| !metric(k).is_some_and(|m| m.strict_success))
                .map(|k| names[k].as_str())
                .collect();
            let mut ratios: Vec<f64> = (n_paper..scenes.len())
                .filter_map(metric)
                .filter(|m| m.strict_success)
                .filter_map(|m| m.length_ratio)
                .collect();
            ratios.sort_by(f64::total_cmp);
            let ok = (n_paper..scenes.len())
                .filter(|&k| metric(k).is_some_and(|m| m.strict_success))
                .count();
            let clear = (0..scenes.len())
                .filter_map(metric)
                .filter(|m| m.strict_success)
                .filter_map(|m| m.min_clearance)
                .fold(f64::INFINITY, f64::min);
            vec![
                Cell::text(label.clone()),
                Cell::text(if failed.is_empty() {
                    "all".to_string()
                } else {
                    format!("all but {}", failed.join(", "))
                }),
                Cell::Num(100.0 * ok as f64 / clutter_fields.max(1) as f64, 0),
                super::density::quantile(&ratios, 0.5).map_or(Cell::Missing, |r| Cell::Num(r, 3)),
                super::density::quantile(&ratios, 0.9).map_or(Cell::Missing, |r| Cell::Num(r, 3)),
                if clear.is_finite() {
                    Cell::Num(clear, 3)
                } else {
                    Cell::Missing
                },
            ]
        })
        .collect();
    Table {
        name: "ablation_ours".into(),
        title: format!(
            "Ours: each ingredient of robust and guided switched off in turn (paper scenarios, and {clutter_fields} cluttered scenes at 0.03 discs/m², seeds 0..{clutter_fields}); strict success"
        ),
        columns: vec![
            col("variant", "Variant"),
            col("scenarios", "Paper scenarios reached"),
            col("clutter_success", "Clutter success (%)"),
            col("ratio_median", "Length ratio median"),
            col("ratio_p90", "Length ratio p90"),
            col("min_clearance", "Min. clearance (m)"),
        ],
        rows,
    }
}
