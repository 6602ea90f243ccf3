//! Robustness (section 4.7): seeded random obstacle fields, and Gaussian noise on a scenario's
//! obstacle positions.
//!
//! Random fields come from [`crate::random_field`] with its default spec (20 x 20 m, 8-15
//! obstacles of radius 0.4-1.2 m, 1.5 m clear around start (1, 1) and goal (19, 19)); field `i`
//! uses seed `seed + i`, RRT on it seed `i`. Noise: every obstacle centre moves by N(0, sigma^2)
//! per axis; a draw that covers start or goal is redrawn (up to 100 times, then skipped).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::{col, run_all, Cell, RunOptions, Table};
use crate::params::Toggles;
use crate::planners::plan;
use crate::planners::rrt;
use crate::random_field::{random_scenario, FieldSpec};
use crate::scenario::Scenario;

/// Planner labels in table order.
pub const PLANNERS: [&str; 3] = ["Traditional APF", "Improved APF", "RRT"];

/// Per-planner success on the random fields.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomSummary {
    /// Fields tried.
    pub fields: usize,
    /// Successes per planner, in [`PLANNERS`] order.
    pub successes: [usize; 3],
}

fn reached(s: &Scenario, planner: usize, seed: u64) -> (bool, f64) {
    let r = match planner {
        0 => plan(s, Toggles::TRADITIONAL),
        1 => plan(s, Toggles::IMPROVED),
        _ => rrt(s, seed).map(|r| r.result),
    };
    r.map_or((false, f64::NAN), |r| (r.metrics.success, r.metrics.length))
}

/// Success rates of the three planners on `fields` random fields starting at `seed`.
pub fn random_fields(fields: usize, seed: u64, opts: RunOptions) -> (Table, RandomSummary) {
    let spec = FieldSpec::default();
    let jobs: Vec<(usize, usize)> = (0..fields)
        .flat_map(|i| (0..3).map(move |p| (i, p)))
        .collect();
    let results = run_all("random fields", &jobs, opts, |&(i, p)| {
        let s = random_scenario(&spec, seed + i as u64);
        reached(&s, p, i as u64).0
    });
    let mut successes = [0usize; 3];
    for ((_, p), ok) in jobs.iter().zip(&results) {
        if *ok {
            successes[*p] += 1;
        }
    }
    let rows = PLANNERS
        .iter()
        .enumerate()
        .map(|(p, name)| {
            vec![
                Cell::text(*name),
                Cell::Num(fields as f64, 0),
                Cell::Num(successes[p] as f64, 0),
                Cell::Num(100.0 * successes[p] as f64 / fields.max(1) as f64, 1),
            ]
        })
        .collect();
    let table = Table {
        name: "robustness_random".into(),
        title: format!(
            "Random obstacle fields: {fields} fields, seeds {seed}..{} (20 x 20 m, 8-15 obstacles, r 0.4-1.2 m)",
            seed + fields as u64
        ),
        columns: vec![
            col("planner", "Planner"),
            col("fields", "Fields"),
            col("reached", "Reached"),
            col("success_rate", "Success rate (%)"),
        ],
        rows,
    };
    (table, RandomSummary { fields, successes })
}

/// `base` with every obstacle centre moved by N(0, sigma^2) noise, redrawn while invalid.
#[must_use]
pub fn noisy(base: &Scenario, sigma: f64, seed: u64) -> Option<Scenario> {
    let normal = Normal::new(0.0, sigma.max(0.0)).ok()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..100 {
        let mut s = base.clone();
        for o in &mut s.obstacles {
            o.center.x += normal.sample(&mut rng);
            o.center.y += normal.sample(&mut rng);
        }
        if s.validate().is_ok() {
            return Some(s);
        }
    }
    None
}

/// Gaussian noise on `base` (named `name`): success and path-length range per APF planner.
pub fn noise(
    name: &str,
    base: &Scenario,
    sigma: f64,
    trials: usize,
    seed: u64,
    opts: RunOptions,
) -> Table {
    let jobs: Vec<(usize, usize)> = (0..trials)
        .flat_map(|t| (0..2).map(move |p| (t, p)))
        .collect();
    let results = run_all("noise", &jobs, opts, |&(t, p)| {
        noisy(base, sigma, seed + t as u64).map(|s| reached(&s, p, t as u64))
    });
    let mut rows = Vec::new();
    for (p, planner) in PLANNERS.iter().take(2).enumerate() {
        let mine: Vec<(bool, f64)> = jobs
            .iter()
            .zip(&results)
            .filter(|((_, q), _)| *q == p)
            .filter_map(|(_, r)| *r)
            .collect();
        let lengths: Vec<f64> = mine.iter().filter(|r| r.0).map(|r| r.1).collect();
        let ok = lengths.len();
        let range = |f: fn(f64, f64) -> f64| {
            lengths
                .iter()
                .copied()
                .reduce(f)
                .map_or(Cell::Missing, |v| Cell::Num(v, 2))
        };
        rows.push(vec![
            Cell::text(*planner),
            Cell::Num(sigma, 2),
            Cell::Num(mine.len() as f64, 0),
            Cell::Num(100.0 * ok as f64 / mine.len().max(1) as f64, 1),
            range(f64::min),
            range(f64::max),
        ]);
    }
    Table {
        name: "robustness_noise".into(),
        title: format!(
            "Gaussian noise on {name}'s obstacle positions (sigma {sigma} m, {trials} draws, seeds {seed}..{})",
            seed + trials as u64
        ),
        columns: vec![
            col("planner", "Planner"),
            col("sigma", "sigma (m)"),
            col("trials", "Valid draws"),
            col("success_rate", "Success rate (%)"),
            col("length_min", "Shortest path (m)"),
            col("length_max", "Longest path (m)"),
        ],
        rows,
    }
}
