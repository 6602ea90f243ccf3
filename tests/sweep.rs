//! The sweep a trial at a time (what the page's Robustness panel runs in a worker) gives the
//! numbers of `apf robustness` for the same seeds.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::planners::Planner;
use apf::sweep::{Sweep, SweepKind};

#[test]
fn a_sweep_runs_trial_by_trial_and_summarises_every_planner() {
    let mut s = Sweep::new(SweepKind::Density(vec![0.02, 0.04]), 3, 5).unwrap();
    assert_eq!(s.total(), 6);
    s.step(4);
    assert_eq!(s.done(), 4);
    let partial = s.summary();
    assert_eq!(
        partial.len(),
        2 * Planner::ALL.len(),
        "rows per density and planner"
    );
    assert_eq!(partial[0].fields, 3, "first density complete");
    assert_eq!(
        partial[Planner::ALL.len()].fields,
        1,
        "second density has one scene so far"
    );
    s.step(100);
    assert_eq!(s.done(), 6, "stops at the total");
    for row in s.summary() {
        assert!(
            row.successes <= row.reachable && row.reachable <= row.fields,
            "{row:?}"
        );
        assert!(row.ratios.windows(2).all(|w| w[0] <= w[1]), "ratios sorted");
        assert!(
            row.ratios.iter().all(|r| *r >= 1.0 - 1e-9),
            "never shorter than the shortest path: {row:?}"
        );
    }
    for bad in [
        Sweep::new(SweepKind::Random, 0, 0),
        Sweep::new(SweepKind::Density(vec![]), 3, 0),
        Sweep::new(SweepKind::Density(vec![f64::NAN]), 3, 0),
        Sweep::new(SweepKind::Density(vec![2.0]), 3, 0),
    ] {
        assert!(bad.is_err(), "invalid sweeps are refused");
    }
}

#[cfg(not(target_family = "wasm"))]
#[test]
fn the_sweep_equals_apf_robustness_for_the_same_seeds() {
    use apf::experiments::{density, robustness, RunOptions};
    let opts = RunOptions {
        jobs: 1,
        progress: false,
    };
    let (_, summary) = robustness::random_fields(12, 7, opts);
    let mut s = Sweep::new(SweepKind::Random, 12, 7).unwrap();
    s.step(12);
    let rows = s.summary();
    // robustness::PLANNERS is traditional, improved, RRT: the registry's first three.
    for (p, want) in summary.successes.iter().enumerate() {
        assert_eq!(rows[p].planner, Planner::ALL[p]);
        assert_eq!(
            rows[p].paper_successes, *want,
            "random fields, {:?}",
            rows[p].planner
        );
    }
    let (_, cells) = density::run(&[0.03, 0.045], 4, 11, opts);
    let mut d = Sweep::new(SweepKind::Density(vec![0.03, 0.045]), 4, 11).unwrap();
    d.step(8);
    let rows = d.summary();
    assert_eq!(rows.len(), cells.len());
    for (a, b) in rows.iter().zip(&cells) {
        assert_eq!(a, b, "density sweep row");
    }
}
