//! Seed sweeps, one scene at a time: the trials behind `apf robustness` (random fields of
//! section 4.7 and our clutter-density sweep) and the page's Robustness panel, which runs the
//! same trials in a worker. Both sides call [`random_trial`] / [`density_trial`] and
//! [`aggregate`], so the browser's numbers are the command line's for the same seeds.
//!
//! A trial runs every registry planner ([`Planner::STATIC`]) on one seeded scene through one
//! [`IndexedScene`] (the index and the shortest path are shared). Scene `i` of a sweep uses seed
//! `seed + i`, RRT on it seed `i`.

use serde::Serialize;

use crate::metrics::Metrics;
use crate::planners::{IndexedScene, Planner};
use crate::random_field::{clutter_scenario, random_scenario, ClutterSpec, FieldSpec};
use crate::scenario::Scenario;

/// Every planner on one scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Trial {
    /// A point can reach the goal (the shortest path exists).
    pub reachable: bool,
    /// The goal is reachable with the safety margin (what robust/guided need).
    pub margin: bool,
    /// Per planner in [`Planner::STATIC`] order; `None` when the planner reported an error.
    pub runs: Vec<Option<RunNumbers>>,
}

/// What a sweep keeps of one planner's run: the metrics its rows are made of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunNumbers {
    /// Reached the goal (the paper's success).
    pub success: bool,
    /// Reached, inside the bounds, no segment through an obstacle.
    pub strict_success: bool,
    /// Length over the shortest possible (`None`: no yardstick).
    pub length_ratio: Option<f64>,
    /// Smallest distance to an obstacle along the path (`None`: no obstacles).
    pub min_clearance: Option<f64>,
}

impl From<Metrics> for RunNumbers {
    fn from(m: Metrics) -> Self {
        Self {
            success: m.success,
            strict_success: m.strict_success,
            length_ratio: m.length_ratio,
            min_clearance: m.min_clearance,
        }
    }
}

/// Numbers per planner run in [`Trial::to_flat`]: present, success, strict, has ratio, ratio,
/// has clearance, clearance.
const FLAT_RUN: usize = 7;

impl Trial {
    /// Ours: the trial (`None`: the scene could not be built) as numbers, so the
    /// page's pool of workers can hand its trials to the page exactly (a `Float64Array` keeps
    /// every bit): `[present, reachable, margin, then FLAT_RUN per planner]`.
    pub fn to_flat(t: Option<&Trial>, out: &mut Vec<f64>) {
        let b = |x: bool| f64::from(u8::from(x));
        let Some(t) = t else {
            out.push(0.0);
            out.resize(out.len() + 2 + FLAT_RUN * Planner::STATIC.len(), 0.0);
            return;
        };
        out.extend([1.0, b(t.reachable), b(t.margin)]);
        for r in &t.runs {
            match r {
                None => out.extend([0.0; FLAT_RUN]),
                Some(r) => out.extend([
                    1.0,
                    b(r.success),
                    b(r.strict_success),
                    b(r.length_ratio.is_some()),
                    r.length_ratio.unwrap_or(0.0),
                    b(r.min_clearance.is_some()),
                    r.min_clearance.unwrap_or(0.0),
                ]),
            }
        }
    }

    /// How many numbers [`Trial::to_flat`] writes per trial.
    #[must_use]
    pub const fn flat_len() -> usize {
        3 + FLAT_RUN * Planner::STATIC.len()
    }

    /// The trial back from [`Trial::to_flat`]'s numbers (`v` of [`Trial::flat_len`]).
    #[must_use]
    pub fn from_flat(v: &[f64]) -> Option<Trial> {
        if v.len() != Self::flat_len() || v[0] == 0.0 {
            return None;
        }
        let runs = v[3..]
            .chunks(FLAT_RUN)
            .map(|r| {
                (r[0] != 0.0).then(|| RunNumbers {
                    success: r[1] != 0.0,
                    strict_success: r[2] != 0.0,
                    length_ratio: (r[3] != 0.0).then_some(r[4]),
                    min_clearance: (r[5] != 0.0).then_some(r[6]),
                })
            })
            .collect();
        Some(Trial {
            reachable: v[1] != 0.0,
            margin: v[2] != 0.0,
            runs,
        })
    }
}

fn trial(s: &Scenario, i: usize) -> Option<Trial> {
    let ctx = IndexedScene::new(s).ok()?;
    let reachable = ctx.shortest().ok().flatten().is_some();
    let margin = ctx.guidance().ok().flatten().is_some();
    let runs = Planner::STATIC
        .iter()
        .map(|&p| {
            ctx.run(p, None, i as u64)
                .ok()
                .map(|r| r.result.metrics.into())
        })
        .collect();
    Some(Trial {
        reachable,
        margin,
        runs,
    })
}

/// Random field `i` of a sweep from `seed` (the paper's section 4.7 scenes).
#[must_use]
pub fn random_trial(seed: u64, i: usize) -> Option<Trial> {
    trial(&sweep_scene(None, seed, i), i)
}

/// Cluttered scene `i` at `density` discs per m^2 of a sweep from `seed` (ours).
#[must_use]
pub fn density_trial(density: f64, seed: u64, i: usize) -> Option<Trial> {
    trial(&sweep_scene(Some(density), seed, i), i)
}

/// One planner over the scenes of one density (or of the random fields).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cellwise {
    /// Discs per square metre (`NaN`-free: 0 for the random fields, see [`Cellwise::random`]).
    pub density: f64,
    /// True for the paper's random fields (no density).
    pub random: bool,
    /// The planner.
    #[serde(serialize_with = "planner_name")]
    pub planner: Planner,
    /// Scenes tried (that could be generated).
    pub fields: usize,
    /// Scenes whose goal a point can reach.
    pub reachable: usize,
    /// Scenes whose goal is reachable with the safety margin.
    pub reachable_margin: usize,
    /// Strict successes (reached, inside the bounds, no segment in a disc) among the reachable.
    pub successes: usize,
    /// The paper's success (the goal reached) over every scene.
    pub paper_successes: usize,
    /// Length ratios of the strict successes, sorted.
    pub ratios: Vec<f64>,
    /// Smallest clearance of a strictly successful path (m).
    pub min_clearance: Option<f64>,
    /// Ours: the scenes (index within its density, from 0) whose goal is
    /// reachable but where this planner did not succeed strictly, in order; not in the
    /// command line's output.
    #[serde(skip)]
    pub failures: Vec<usize>,
}

fn planner_name<S: serde::Serializer>(p: &Planner, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(p.name())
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

/// The `q`-quantile (nearest rank) of `v`, in any order (a sorted copy is ranked).
#[must_use]
pub fn quantile(v: &[f64], q: f64) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mut sorted = v.to_vec();
    sorted.sort_by(f64::total_cmp);
    let k = ((sorted.len() as f64 * q).ceil() as usize).clamp(1, sorted.len()) - 1;
    Some(sorted[k])
}

/// Per planner (in [`Planner::STATIC`] order) over `trials`, the scenes of one density
/// (`density = None`: the random fields).
#[must_use]
pub fn aggregate(density: Option<f64>, trials: &[Option<Trial>]) -> Vec<Cellwise> {
    Planner::STATIC
        .iter()
        .enumerate()
        .map(|(pi, &planner)| {
            let mut c = Cellwise {
                density: density.unwrap_or(0.0),
                random: density.is_none(),
                planner,
                fields: 0,
                reachable: 0,
                reachable_margin: 0,
                successes: 0,
                paper_successes: 0,
                ratios: Vec::new(),
                min_clearance: None,
                failures: Vec::new(),
            };
            for (i, t) in trials.iter().enumerate() {
                let Some(t) = t else { continue };
                c.fields += 1;
                c.reachable_margin += usize::from(t.margin);
                if t.runs[pi].is_some_and(|m| m.success) {
                    c.paper_successes += 1;
                }
                if !t.reachable {
                    continue;
                }
                c.reachable += 1;
                if !t.runs[pi].is_some_and(|m| m.strict_success) {
                    c.failures.push(i);
                }
                if let Some(m) = t.runs[pi].filter(|m| m.strict_success) {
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
            c
        })
        .collect()
}

impl Cellwise {
    /// Strict successes in percent of the reachable scenes.
    #[must_use]
    pub fn success_rate(&self) -> f64 {
        100.0 * self.successes as f64 / self.reachable.max(1) as f64
    }
}

/// Scene `i` of a sweep from `seed`: a random field (`density = None`) or a cluttered scene
/// at `density` (ours: a row of the page's sweep opens the scene behind it).
#[must_use]
pub fn sweep_scene(density: Option<f64>, seed: u64, i: usize) -> Scenario {
    let mut s = match density {
        None => random_scenario(&FieldSpec::default(), seed + i as u64),
        Some(density) => clutter_scenario(
            &ClutterSpec {
                density,
                ..ClutterSpec::default()
            },
            seed + i as u64,
        ),
    };
    s.name = match density {
        None => format!(
            "Robustness sweep: random field {} (seed {})",
            i + 1,
            seed + i as u64
        ),
        Some(d) => format!(
            "Robustness sweep: {d} discs/m², scene {} (seed {})",
            i + 1,
            seed + i as u64
        ),
    };
    s
}

/// Which scenes a [`Sweep`] draws.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepKind {
    /// The paper's random fields (section 4.7).
    Random,
    /// Ours: cluttered scenes at each of these densities.
    Density(Vec<f64>),
}

/// A sweep run a trial at a time (so a caller can report progress and stop between trials).
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The scenes.
    pub kind: SweepKind,
    /// Scenes per density (or random fields).
    pub fields: usize,
    /// First seed.
    pub seed: u64,
    trials: Vec<Option<Trial>>,
}

/// The densities of `apf robustness`'s sweep (discs per square metre).
pub const DEFAULT_DENSITIES: [f64; 3] = [0.015, 0.03, 0.045];

/// Scenes per density (or random fields) a sweep accepts, as `apf robustness` does.
pub const MAX_SWEEP_FIELDS: usize = 100_000;

impl Sweep {
    /// A sweep of `fields` scenes (per density) from `seed`; the limits of `apf robustness`.
    pub fn new(kind: SweepKind, fields: usize, seed: u64) -> Result<Self, crate::Error> {
        if fields == 0 || fields > MAX_SWEEP_FIELDS {
            return Err(crate::Error::Invalid(format!(
                "the number of scenes must be between 1 and {MAX_SWEEP_FIELDS}, got {fields}"
            )));
        }
        if let SweepKind::Density(d) = &kind {
            if d.is_empty()
                || d.len() > 50
                || d.iter().any(|d| !(d.is_finite() && *d > 0.0 && *d <= 1.0))
            {
                return Err(crate::Error::Invalid(format!(
                    "densities must be 1 to 50 numbers in (0, 1] discs per square metre, got {d:?}"
                )));
            }
        }
        Ok(Self {
            kind,
            fields,
            seed,
            trials: Vec::new(),
        })
    }

    /// Trials in the whole sweep.
    #[must_use]
    pub fn total(&self) -> usize {
        match &self.kind {
            SweepKind::Random => self.fields,
            SweepKind::Density(d) => d.len() * self.fields,
        }
    }

    /// Trials run so far.
    #[must_use]
    pub fn done(&self) -> usize {
        self.trials.len()
    }

    /// Run up to `n` more trials (density-major, as the command line orders them).
    pub fn step(&mut self, n: usize) {
        for _ in 0..n {
            let k = self.trials.len();
            if k >= self.total() {
                return;
            }
            let t = self.trial_at(k);
            self.trials.push(t);
        }
    }

    /// Ours: trial `k` of the sweep (density-major), whatever has run before.
    #[must_use]
    pub fn trial_at(&self, k: usize) -> Option<Trial> {
        match &self.kind {
            SweepKind::Random => random_trial(self.seed, k),
            SweepKind::Density(d) => density_trial(d[k / self.fields], self.seed, k % self.fields),
        }
    }

    /// Ours: append a trial run elsewhere (the next one in order, as [`Sweep::step`]
    /// would have run it), so a pool of workers gives the rows of one.
    pub fn push(&mut self, t: Option<Trial>) {
        if self.trials.len() < self.total() {
            self.trials.push(t);
        }
    }

    /// The rows over the trials run so far: per density (in order), per planner.
    #[must_use]
    pub fn summary(&self) -> Vec<Cellwise> {
        match &self.kind {
            SweepKind::Random => aggregate(None, &self.trials),
            SweepKind::Density(d) => d
                .iter()
                .enumerate()
                .flat_map(|(j, &density)| {
                    let from = (j * self.fields).min(self.trials.len());
                    let to = ((j + 1) * self.fields).min(self.trials.len());
                    aggregate(Some(density), &self.trials[from..to])
                })
                .collect(),
        }
    }
}
