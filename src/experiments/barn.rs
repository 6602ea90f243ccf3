//! Ours: the BARN benchmark (300 real worlds, read from a folder of imported scenarios; the
//! challenge's data is not carried, see [`default_dir`]), judged and scored as the challenge does.
//!
//! - [`load`], [`BarnWorld`]: the worlds and their reference lengths.
//! - [`judge`], [`Verdict`], [`score`], [`score_2022`]: success, collision, left the map,
//!   timeout, and the challenge's two score forms.
//! - [`run`]: every planner told every cylinder; [`run_vehicle`]: the vehicle through its laser
//!   with noise seeds; the test set (index divisible by 6) reported apart.
//!
//! The setting, our reading of the rules and of the score:
//! `docs/design/benchmarks.md`.

use std::path::Path;

use serde::Deserialize;

use super::{col, run_all, Cell, RunOptions, Table};
use crate::planners::rrt::rrt_in;
use crate::planners::{IndexedScene, Planner};
use crate::scenario::Scenario;
use crate::sim::{Outcome, PlanResult};

/// The default travel speed (m/s): the top speed of the challenge's DWA configuration.
pub const ROBOT_SPEED: f64 = 0.5;
/// The challenge's time limit (s).
pub const TIME_LIMIT: f64 = 100.0;
/// Planners of the experiment.
pub const PLANNERS: [Planner; 5] = [
    Planner::Traditional,
    Planner::Improved,
    Planner::Rrt,
    Planner::Robust,
    Planner::Guided,
];

/// Where the BARN worlds are looked for when no folder is named: `$APF_BENCHMARKS/barn/scenarios`
/// when `APF_BENCHMARKS` is set; else `../shared/benchmarks/barn/scenarios` from the working
/// directory, then from the crate's own folder; else that relative path (so the error of
/// [`load`] names where they were expected).
pub fn default_dir() -> std::path::PathBuf {
    if let Some(root) = std::env::var_os("APF_BENCHMARKS") {
        return std::path::PathBuf::from(root).join("barn/scenarios");
    }
    let rel = std::path::PathBuf::from("../shared/benchmarks/barn/scenarios");
    let beside = Path::new(env!("CARGO_MANIFEST_DIR")).join(&rel);
    if rel.join("index.json").is_file() {
        rel
    } else if beside.join("index.json").is_file() {
        beside
    } else {
        rel
    }
}

/// Whether `dir` holds the BARN worlds (its `index.json`).
pub fn present(dir: &Path) -> bool {
    dir.join("index.json").is_file()
}

/// One entry of the BARN folder's `index.json`.
#[derive(Debug, Clone, Deserialize)]
pub struct WorldEntry {
    /// The world's index (0-299).
    pub world: usize,
    /// Its scenario file, relative to the index.
    pub file: String,
    /// The challenge's reference path length (m).
    pub reference_length: f64,
    /// In the test set (index divisible by 6).
    pub test: bool,
}

#[derive(Debug, Deserialize)]
struct Index {
    worlds: Vec<WorldEntry>,
}

#[derive(Debug, Deserialize)]
struct DwaRun {
    world: usize,
    success: bool,
    collision: bool,
    timeout: bool,
    time: f64,
}

#[derive(Debug, Deserialize)]
struct Dwa {
    runs: Vec<DwaRun>,
}

/// A loaded BARN world.
#[derive(Debug, Clone)]
pub struct BarnWorld {
    /// Its index entry.
    pub entry: WorldEntry,
    /// The scenario.
    pub scenario: Scenario,
}

/// The former name of [`BarnWorld`], kept so existing code still builds.
pub type World = BarnWorld;

/// Load `dir/index.json` and every world it lists (at most `limit` when given).
pub fn load(dir: &Path, limit: Option<usize>) -> Result<Vec<BarnWorld>, String> {
    let text = std::fs::read_to_string(dir.join("index.json")).map_err(|e| {
        format!(
            "{}: cannot read index.json ({e}). The BARN worlds are the BARN challenge's data, not \
             part of this project: point --dir at a folder of them (../shared/benchmarks/barn/scenarios \
             in this workspace, or set APF_BENCHMARKS), or import them from a checkout of \
             Daffan/the-barn-challenge with scripts/import-barn.py",
            dir.display()
        )
    })?;
    let index: Index =
        serde_json::from_str(&text).map_err(|e| format!("{}/index.json: {e}", dir.display()))?;
    index
        .worlds
        .into_iter()
        .take(limit.unwrap_or(usize::MAX))
        .map(|entry| {
            let p = dir.join(&entry.file);
            let text = std::fs::read_to_string(&p)
                .map_err(|e| format!("{}: cannot read: {e}", p.display()))?;
            let scenario =
                Scenario::from_json(&text).map_err(|e| format!("{}: {e}", p.display()))?;
            Ok(BarnWorld { entry, scenario })
        })
        .collect()
}

/// How one run ended, as the challenge counts it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Reached, strictly, within the time limit.
    Success,
    /// Hit a cylinder.
    Collision,
    /// Left the bounds.
    LeftMap,
    /// Anything else (budget, stall, over the time limit).
    Timeout,
}

/// One planner on one world.
#[derive(Debug, Clone, Copy)]
pub struct Trial {
    /// The verdict.
    pub verdict: Verdict,
    /// Travel time at `robot_speed` (s), or the vehicle's own time when the run has one.
    pub travel: f64,
    /// The challenge's score (the form since 2024).
    pub score: f64,
    /// The 2022-23 form of the score.
    pub score_2022: f64,
    /// Planning time (ms).
    pub ms: f64,
}

/// The verdict and score of `r` on a world with this reference length.
#[must_use]
pub fn judge(r: &PlanResult, reference_length: f64, robot_speed: f64) -> Trial {
    let m = &r.metrics;
    // The vehicle's own clock when it kept one (turns take time at `max_turn_rate`).
    let travel = match r.times.last() {
        Some(&t) if r.times.len() == r.path.len() => t,
        _ => m.length / robot_speed,
    };
    let verdict = if m.strict_success && travel <= TIME_LIMIT {
        Verdict::Success
    } else if r.outcome == Outcome::Collision || !m.segments_clear {
        Verdict::Collision
    } else if !m.inside_bounds {
        Verdict::LeftMap
    } else {
        Verdict::Timeout
    };
    let success = verdict == Verdict::Success;
    Trial {
        verdict,
        travel,
        score: score(success, travel, reference_length),
        score_2022: score_2022(success, travel, reference_length),
        ms: m.time_ms,
    }
}

/// The score of the challenge's 2022 and 2023 editions: `success * opt / clip(t, 4 opt,
/// 8 opt)` with `opt = reference_length / 2 m/s` (ceiling 0.25; since 2024 the lower clip is
/// `2 opt`, [`score`]).
#[must_use]
pub fn score_2022(success: bool, travel: f64, reference_length: f64) -> f64 {
    let opt = reference_length / 2.0;
    if success {
        opt / travel.clamp(4.0 * opt, 8.0 * opt)
    } else {
        0.0
    }
}

/// The challenge's score of one run: `success * opt / clip(t, 2 opt, 8 opt)` with
/// `opt = reference_length / 2 m/s`.
#[must_use]
pub fn score(success: bool, travel: f64, reference_length: f64) -> f64 {
    let opt = reference_length / 2.0;
    if success {
        opt / travel.clamp(2.0 * opt, 8.0 * opt)
    } else {
        0.0
    }
}

/// Run `planner` on world `w`.
pub fn trial(w: &BarnWorld, planner: Planner, robot_speed: f64) -> Result<Trial, String> {
    let ctx = IndexedScene::new(&w.scenario).map_err(|e| e.to_string())?;
    // Straight to the planner: the automatic yardstick (O(n^2) for 200-400 cylinders) is not
    // needed for the challenge's measures.
    let r = match planner {
        Planner::Rrt => {
            rrt_in(
                ctx.start,
                ctx.goal,
                &ctx.bounds,
                &ctx.obstacles,
                &ctx.params,
                w.entry.world as u64,
            )
            .result
        }
        p => ctx
            .run_toggles(p.info().preset)
            .map_err(|e| e.to_string())?,
    };
    Ok(judge(&r, w.entry.reference_length, robot_speed))
}

/// The experiment: table `barn` (per split and planner, and the challenge's DWA on the test
/// set from `dir/dwa.json`) and every trial (`[world][planner]`).
pub fn run(
    worlds: &[BarnWorld],
    dir: &Path,
    robot_speed: f64,
    opts: RunOptions,
) -> Result<(Table, Vec<Vec<Trial>>), String> {
    let trials: Vec<Result<Vec<Trial>, String>> = run_all("barn", worlds, opts, |w| {
        PLANNERS.iter().map(|&p| trial(w, p, robot_speed)).collect()
    });
    let trials: Vec<Vec<Trial>> = trials.into_iter().collect::<Result<_, _>>()?;
    let labels: Vec<&str> = PLANNERS.iter().map(|p| p.info().label).collect();
    let rows = split_rows(
        worlds,
        &labels,
        |w, p| vec![&trials[w][p]],
        false,
        dwa_row(dir, worlds, false)?,
    );
    let table = Table {
        name: "barn".into(),
        title: format!(
            "Ours: the BARN benchmark ({} worlds), strict success as the challenge counts it; travel at {robot_speed} m/s in a kinematic simulation; DWA: the challenge's published Gazebo runs (10 per test world)",
            worlds.len()
        ),
        columns: vec![
            col("split", "Worlds"),
            col("planner", "Planner"),
            col("runs", "Runs"),
            col("success", "Success (%)"),
            col("collision", "Collision (%)"),
            col("left_map", "Left the map (%)"),
            col("timeout", "Timeout (%)"),
            col("score", "Score (mean)"),
            col("travel", "Travel of successes, median (s)"),
            super::time_col("plan_ms", "Planning time per world (ms)"),
        ],
        rows,
    };
    Ok((table, trials))
}

/// Which worlds a row of the table covers.
type Split = fn(&WorldEntry) -> bool;

/// The challenge's DWA baseline on the test worlds (`dir/dwa.json`), scored like ours: the
/// mean over worlds of each world's mean score (the challenge's `report_test.py`).
fn dwa_row(dir: &Path, worlds: &[BarnWorld], with_2022: bool) -> Result<Option<Vec<Cell>>, String> {
    let Ok(text) = std::fs::read_to_string(dir.join("dwa.json")) else {
        return Ok(None);
    };
    let dwa: Dwa =
        serde_json::from_str(&text).map_err(|e| format!("{}/dwa.json: {e}", dir.display()))?;
    let reference = |w: usize| {
        worlds
            .iter()
            .find(|x| x.entry.world == w)
            .map(|x| x.entry.reference_length)
    };
    let runs: Vec<&DwaRun> = dwa
        .runs
        .iter()
        .filter(|r| reference(r.world).is_some())
        .collect();
    if runs.is_empty() {
        return Ok(None);
    }
    let n = runs.len() as f64;
    let pct = |f: &dyn Fn(&DwaRun) -> bool| 100.0 * runs.iter().filter(|r| f(r)).count() as f64 / n;
    // The mean over worlds of each world's mean score (the challenge's `report_test.py`).
    let mean_score = |form: fn(bool, f64, f64) -> f64| {
        let mut per_world: std::collections::BTreeMap<usize, Vec<f64>> = Default::default();
        for r in &runs {
            let s = form(r.success, r.time, reference(r.world).unwrap_or(1.0));
            per_world.entry(r.world).or_default().push(s);
        }
        per_world
            .values()
            .map(|v| v.iter().sum::<f64>() / v.len() as f64)
            .sum::<f64>()
            / per_world.len() as f64
    };
    let mut travel: Vec<f64> = runs.iter().filter(|r| r.success).map(|r| r.time).collect();
    travel.sort_by(f64::total_cmp);
    let mut row = vec![
        Cell::text("test (index % 6 = 0)"),
        Cell::text("DWA (the challenge's baseline, Gazebo; published)"),
        Cell::Num(n, 0),
        Cell::Num(pct(&|r| r.success), 1),
        Cell::Num(pct(&|r| r.collision), 1),
        Cell::Missing,
        Cell::Num(pct(&|r| r.timeout), 1),
        Cell::Num(mean_score(score), 4),
    ];
    if with_2022 {
        row.push(Cell::Num(mean_score(score_2022), 4));
    }
    row.push(crate::sweep::quantile(&travel, 0.5).map_or(Cell::Missing, |v| Cell::Num(v, 1)));
    row.push(Cell::Missing);
    Ok(Some(row))
}

/// Planners of the run through the laser (`apf barn --vehicle`): RRT and `shortest` are
/// global planners that are told the map, so they have no place here.
pub const VEHICLE_PLANNERS: [Planner; 4] = [
    Planner::Traditional,
    Planner::Improved,
    Planner::Robust,
    Planner::Guided,
];

/// How the run through the laser is set up (`apf barn --vehicle`).
#[derive(Debug, Clone)]
pub struct VehicleRun {
    /// The vehicle preset ([`crate::vehicle::apply_preset`]).
    pub vehicle: String,
    /// Laser noise seeds per world and planner: 0 to `seeds - 1`.
    pub seeds: u64,
    /// The planners (default [`VEHICLE_PLANNERS`]).
    pub planners: Vec<Planner>,
    /// Parameters set after the preset (e.g. `lidar_noise`), all together.
    pub overrides: Vec<(String, f64)>,
}

impl VehicleRun {
    /// The preset's run: every planner of [`VEHICLE_PLANNERS`], `seeds` seeds, no overrides.
    #[must_use]
    pub fn new(vehicle: &str, seeds: u64) -> Self {
        Self {
            vehicle: vehicle.to_string(),
            seeds,
            planners: VEHICLE_PLANNERS.to_vec(),
            overrides: Vec::new(),
        }
    }

    /// " with NAME = VALUE, ..." for a table's title (empty without overrides).
    #[must_use]
    pub fn described(&self) -> String {
        if self.overrides.is_empty() {
            return String::new();
        }
        let set: Vec<String> = self
            .overrides
            .iter()
            .map(|(n, v)| format!("{n} = {v}"))
            .collect();
        format!(" with {}", set.join(", "))
    }

    /// The parameters of world `w` for this run and `seed`.
    pub fn params(&self, w: &BarnWorld, seed: u64) -> Result<crate::params::Params, String> {
        let mut p = w.scenario.params;
        crate::vehicle::apply_preset(&self.vehicle, &mut p)?;
        let set: Vec<(&str, f64)> = self
            .overrides
            .iter()
            .map(|(n, v)| (n.as_str(), *v))
            .chain(std::iter::once(("lidar_seed", seed as f64)))
            .collect();
        p.set_many(&set).map_err(|e| e.to_string())?;
        Ok(p)
    }
}

/// Run `planner` on world `w` as `run` says, with laser noise seed `seed`: the planner sees
/// the world only through the preset's laser, and travel is the vehicle's own time.
pub fn vehicle_trial(
    w: &BarnWorld,
    run: &VehicleRun,
    planner: Planner,
    seed: u64,
) -> Result<Trial, String> {
    let mut s = w.scenario.clone();
    s.params = run.params(w, seed)?;
    let ctx = IndexedScene::new(&s).map_err(|e| e.to_string())?;
    let r = ctx
        .run_toggles(planner.info().preset)
        .map_err(|e| e.to_string())?;
    Ok(judge(&r, w.entry.reference_length, s.params.robot_speed))
}

/// Every trial of the run through the laser: `[world][planner][seed]`.
pub type VehicleTrials = Vec<Vec<Vec<Trial>>>;

/// The experiment through the laser: table `barn_<vehicle>` (per split and planner over the
/// run's seeds per world, beside the challenge's DWA on the test set) and every trial.
pub fn run_vehicle(
    worlds: &[BarnWorld],
    dir: &Path,
    run: &VehicleRun,
    opts: RunOptions,
) -> Result<(Table, VehicleTrials), String> {
    if run.seeds == 0 {
        return Err("--seeds must be at least 1".into());
    }
    if run.planners.is_empty() {
        return Err("--planners names no planner".into());
    }
    // Fail on a bad preset or override before any work.
    if let Some(w) = worlds.first() {
        run.params(w, 0)?;
    }
    let trials: Vec<Result<Vec<Vec<Trial>>, String>> = run_all("barn", worlds, opts, |w| {
        run.planners
            .iter()
            .map(|&p| {
                (0..run.seeds)
                    .map(|s| vehicle_trial(w, run, p, s))
                    .collect()
            })
            .collect()
    });
    let trials: VehicleTrials = trials.into_iter().collect::<Result<_, _>>()?;
    let labels: Vec<&str> = run.planners.iter().map(|p| p.info().label).collect();
    let rows = split_rows(
        worlds,
        &labels,
        |w, p| trials[w][p].iter().collect(),
        true,
        dwa_row(dir, worlds, true)?,
    );
    let changed = run.described();
    let table = Table {
        name: format!("barn_{}", run.vehicle),
        title: format!(
            "Ours: the BARN benchmark through the robot's own laser ({} worlds x {} noise seeds), the {} preset{changed}; strict success as the challenge counts it, travel at the vehicle's own speed and turn rate in a kinematic simulation; DWA: the challenge's published Gazebo runs (10 per test world)",
            worlds.len(),
            run.seeds,
            run.vehicle
        ),
        columns: vec![
            col("split", "Worlds"),
            col("planner", "Planner"),
            col("runs", "Runs"),
            col("success", "Success (%)"),
            col("collision", "Collision (%)"),
            col("left_map", "Left the map (%)"),
            col("timeout", "Timeout (%)"),
            col("score", "Score since 2024 (mean)"),
            col("score_2022", "Score 2022-23 (mean)"),
            col("travel", "Travel of successes, median (s)"),
            super::time_col("plan_ms", "Planning time per run (ms)"),
        ],
        rows,
    };
    Ok((table, trials))
}

/// The rows of a BARN table: for the test set, the training set and all worlds, one row per
/// planner (`labels[p]`) over its trials (`trials_of(world, planner)`), and after the test
/// rows the challenge's DWA row when there is one. `with_2022` adds the 2022-23 score.
fn split_rows<'a>(
    worlds: &[BarnWorld],
    labels: &[&str],
    trials_of: impl Fn(usize, usize) -> Vec<&'a Trial>,
    with_2022: bool,
    dwa: Option<Vec<Cell>>,
) -> Vec<Vec<Cell>> {
    let mut rows = Vec::new();
    let splits: [(&str, Split); 3] = [
        ("test (index % 6 = 0)", |e| e.test),
        ("training", |e| !e.test),
        ("all", |_| true),
    ];
    for (split, keep) in splits {
        let mine: Vec<usize> = (0..worlds.len())
            .filter(|&i| keep(&worlds[i].entry))
            .collect();
        if mine.is_empty() {
            continue;
        }
        for (pi, label) in labels.iter().enumerate() {
            let ts: Vec<&Trial> = mine.iter().flat_map(|&i| trials_of(i, pi)).collect();
            rows.push(summary_row(split, label, &ts, with_2022));
        }
        if split.starts_with("test") {
            if let Some(row) = &dwa {
                rows.push(row.clone());
            }
        }
    }
    rows
}

/// One row of a BARN table: the split, the planner, the verdicts of its trials, the score
/// (and its 2022-23 form with `with_2022`), the median travel and the planning time.
fn summary_row(split: &str, label: &str, ts: &[&Trial], with_2022: bool) -> Vec<Cell> {
    let n = ts.len() as f64;
    let pct = |v: Verdict| 100.0 * ts.iter().filter(|t| t.verdict == v).count() as f64 / n;
    let mut travel: Vec<f64> = ts
        .iter()
        .filter(|t| t.verdict == Verdict::Success)
        .map(|t| t.travel)
        .collect();
    travel.sort_by(f64::total_cmp);
    let mut row = vec![
        Cell::text(split),
        Cell::text(label),
        Cell::Num(n, 0),
        Cell::Num(pct(Verdict::Success), 1),
        Cell::Num(pct(Verdict::Collision), 1),
        Cell::Num(pct(Verdict::LeftMap), 1),
        Cell::Num(pct(Verdict::Timeout), 1),
        Cell::Num(ts.iter().map(|t| t.score).sum::<f64>() / n, 4),
    ];
    if with_2022 {
        row.push(Cell::Num(
            ts.iter().map(|t| t.score_2022).sum::<f64>() / n,
            4,
        ));
    }
    row.push(crate::sweep::quantile(&travel, 0.5).map_or(Cell::Missing, |v| Cell::Num(v, 1)));
    row.push(Cell::Num(ts.iter().map(|t| t.ms).sum::<f64>() / n, 1));
    row
}
