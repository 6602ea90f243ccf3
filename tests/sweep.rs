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
        2 * Planner::STATIC.len(),
        "rows per density and planner"
    );
    assert_eq!(partial[0].fields, 3, "first density complete");
    assert_eq!(
        partial[Planner::STATIC.len()].fields,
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
        assert_eq!(rows[p].planner, Planner::STATIC[p]);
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

#[test]
fn random_fields_and_their_sweep_are_the_same_on_every_target() {
    use apf::random_field::{random_scenario, FieldSpec};
    // Values of the native build: wasm32 must draw the very same scenes (a usize range once
    // sampled 32-bit words there and gave the page other scenes than `apf`).
    for (seed, count, x, y, r) in [
        (
            0u64,
            8usize,
            17.582214359172372,
            10.99062537578893,
            1.0631875808191995,
        ),
        (
            4,
            15,
            15.230342116718486,
            3.788222178306211,
            1.0905689939972434,
        ),
        (
            9,
            14,
            6.884577837616828,
            3.4709091001583037,
            0.8687334198243518,
        ),
    ] {
        let s = random_scenario(&FieldSpec::default(), seed);
        assert_eq!(s.obstacles.len(), count, "seed {seed}: obstacle count");
        let o = s.obstacles[0].clone();
        assert_eq!(
            (o.center.x, o.center.y, o.radius),
            (x, y, r),
            "seed {seed}: first obstacle"
        );
    }
    let mut s = Sweep::new(SweepKind::Random, 6, 4).unwrap();
    s.step(6);
    let paper: Vec<usize> = s.summary().iter().map(|c| c.paper_successes).collect();
    assert_eq!(
        paper,
        vec![5, 4, 6, 6, 6, 6],
        "random fields 4..10: goal reached per planner"
    );
}

#[test]
fn a_quantile_ranks_values_given_in_any_order() {
    // Nearest rank: the median of five is the third smallest, p90 the largest.
    let v = [9.0, 1.0, 7.0, 3.0, 5.0];
    assert_eq!(
        apf::sweep::quantile(&v, 0.5),
        Some(5.0),
        "median of unsorted values"
    );
    assert_eq!(apf::sweep::quantile(&v, 0.9), Some(9.0), "p90");
    assert_eq!(apf::sweep::quantile(&v, 0.0), Some(1.0), "lowest rank");
    assert_eq!(apf::sweep::quantile(&[], 0.5), None, "no values, no median");
}

/// Ours: trials run apart (out of order, as a pool of workers returns them), passed
/// as numbers and put back in order give the rows of one sweep run trial by trial.
#[test]
fn trials_run_apart_and_put_back_in_order_give_the_same_rows() {
    use apf::sweep::Trial;
    let kind = SweepKind::Density(vec![0.03, 0.05]);
    let mut one = Sweep::new(kind.clone(), 4, 11).unwrap();
    one.step(100);
    let source = Sweep::new(kind.clone(), 4, 11).unwrap();
    // Chunks of three computed last to first, each as numbers.
    let chunks: Vec<(usize, Vec<f64>)> = (0..source.total())
        .step_by(3)
        .rev()
        .map(|from| {
            let mut flat = Vec::new();
            for k in from..(from + 3).min(source.total()) {
                Trial::to_flat(source.trial_at(k).as_ref(), &mut flat);
            }
            (from, flat)
        })
        .collect();
    let mut pooled = Sweep::new(kind, 4, 11).unwrap();
    for (_, flat) in chunks.iter().rev() {
        assert_eq!(flat.len() % Trial::flat_len(), 0, "whole trials");
        for t in flat.chunks(Trial::flat_len()) {
            pooled.push(Trial::from_flat(t));
        }
    }
    assert_eq!(pooled.done(), one.done());
    assert_eq!(pooled.summary(), one.summary(), "the same rows, to the bit");
    // A trial survives the numbers exactly; a missing scene stays missing.
    let t = source.trial_at(0);
    let mut flat = Vec::new();
    Trial::to_flat(t.as_ref(), &mut flat);
    assert_eq!(Trial::from_flat(&flat), t);
    flat.clear();
    Trial::to_flat(None, &mut flat);
    assert_eq!(flat.len(), Trial::flat_len());
    assert_eq!(Trial::from_flat(&flat), None);
}
