//! Ours: DynaBARN (the BARN challenge's worlds 300-359: walls and discs on looping keyframes)
//! through the robot's own laser; the challenge's data is not carried, see [`default_file`].
//!
//! - [`load`], [`DynaWorld`]: the worlds, their discs' keyframes recovered from Gazebo.
//! - [`judge`], [`official_score`], [`straight_score`]: a run's verdict and both scores.
//! - [`run`]: the vehicle preset through its laser with noise seeds, beside the same planners
//!   told every disc; held-out worlds reported apart.
//!
//! The setting, the held-out split and why the official scorer gives every success the same
//! score: `docs/design/benchmarks.md`.

use std::path::{Path, PathBuf};

use glam::DVec2;
use serde::Deserialize;

use super::barn::Verdict;
use super::{col, run_all, Cell, RunOptions, Table};
use crate::geometry::Obstacle;
use crate::planners::{IndexedScene, Planner};
use crate::scenario::{Scenario, Trajectory};
use crate::shape::{Shape, Spec};
use crate::sim::{Outcome, PlanResult};

/// The challenge's time limit (s).
pub const TIME_LIMIT: f64 = 100.0;
/// The straight distance from start to goal (m), the reference of [`straight_score`].
pub const STRAIGHT: f64 = 20.0;
/// The planners of the run (RRT and `shortest` plan over a still map; `spacetime` is told
/// the future, so it has no place through a laser).
pub const PLANNERS: [Planner; 4] = super::barn::VEHICLE_PLANNERS;

/// Where the DynaBARN worlds are looked for when no file is named:
/// `$APF_BENCHMARKS/dynabarn/dynabarn_60_worlds.json`, else
/// `../shared/benchmarks/dynabarn/dynabarn_60_worlds.json` from the working directory, then
/// from the crate's folder; else that relative path (so the error of [`load`] names it).
#[must_use]
pub fn default_file() -> PathBuf {
    let name = "dynabarn/dynabarn_60_worlds.json";
    if let Some(root) = std::env::var_os("APF_BENCHMARKS") {
        return PathBuf::from(root).join(name);
    }
    let rel = Path::new("../shared/benchmarks").join(name);
    let beside = Path::new(env!("CARGO_MANIFEST_DIR")).join(&rel);
    if !rel.is_file() && beside.is_file() {
        beside
    } else {
        rel
    }
}

#[derive(Debug, Deserialize)]
struct File {
    robot_start: [f64; 3],
    goal: [f64; 2],
    success_radius_m: f64,
    time_limit_s: f64,
    worlds: Vec<RawWorld>,
}

#[derive(Debug, Deserialize)]
struct RawWorld {
    world_idx: usize,
    walls: Vec<RawWall>,
    moving_discs: Vec<RawDisc>,
}

#[derive(Debug, Deserialize)]
struct RawWall {
    name: String,
    /// x, y, z of the box's centre.
    pose: Vec<f64>,
    /// Its x, y, z extents.
    size: [f64; 3],
}

#[derive(Debug, Deserialize)]
struct RawDisc {
    radius: f64,
    keyframes_t_x_y: Vec<[f64; 3]>,
}

/// One DynaBARN world.
#[derive(Debug, Clone)]
pub struct DynaWorld {
    /// The challenge's index (300-359).
    pub index: usize,
    /// Held out (index divisible by 6).
    pub test: bool,
    /// The scenario: walls as boxes, the discs on their looping keyframes.
    pub scenario: Scenario,
}

/// The former name of [`DynaWorld`], kept so existing code still builds.
pub type World = DynaWorld;

/// The planner settings of a DynaBARN world before the vehicle preset (ours: BARN's, with the
/// challenge's 1 m success radius and a step budget the 100 s limit binds first).
#[must_use]
pub fn base_params() -> crate::params::Params {
    crate::params::Params {
        goal_tolerance: 1.0,
        max_iterations: 20_000,
        ..crate::import::barn_params()
    }
}

/// Load the worlds of `file` (at most `limit`); every error names the file and the world.
pub fn load(file: &Path, limit: Option<usize>) -> Result<Vec<DynaWorld>, String> {
    let text = std::fs::read_to_string(file).map_err(|e| {
        format!(
            "{}: cannot read ({e}). The DynaBARN worlds are the BARN challenge's data, not part \
             of this project: point --file at dynabarn_60_worlds.json (in \
             ../shared/benchmarks/dynabarn in this workspace, or set APF_BENCHMARKS)",
            file.display()
        )
    })?;
    let f: File = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", file.display()))?;
    if !(f.success_radius_m > 0.0 && f.time_limit_s > 0.0) {
        return Err(format!(
            "{}: success_radius_m and time_limit_s must be > 0",
            file.display()
        ));
    }
    f.worlds
        .iter()
        .take(limit.unwrap_or(usize::MAX))
        .map(|w| {
            world(&f, w).map_err(|e| format!("{}: world {}: {e}", file.display(), w.world_idx))
        })
        .collect()
}

fn world(f: &File, w: &RawWorld) -> Result<DynaWorld, String> {
    let start = DVec2::new(f.robot_start[0], f.robot_start[1]);
    let goal = DVec2::new(f.goal[0], f.goal[1]);
    let mut obstacles = Vec::new();
    let mut trajectories = Vec::new();
    for wall in &w.walls {
        let [x, y] = match wall.pose[..] {
            [x, y, ..] => [x, y],
            _ => return Err(format!("wall {}: pose needs x and y", wall.name)),
        };
        let size = DVec2::new(wall.size[0], wall.size[1]);
        obstacles.push(Obstacle::shaped(
            DVec2::new(x, y),
            Shape::new(Spec::Box { size, yaw: 0.0 }),
        ));
        trajectories.push(None);
    }
    for (k, d) in w.moving_discs.iter().enumerate() {
        let keyframes: Vec<(f64, DVec2)> = d
            .keyframes_t_x_y
            .iter()
            .map(|[t, x, y]| (*t, DVec2::new(*x, *y)))
            .collect();
        let first = keyframes
            .first()
            .ok_or_else(|| format!("disc {k}: no keyframes"))?
            .1;
        obstacles.push(Obstacle::disc(first, d.radius));
        trajectories.push(Some(Trajectory {
            keyframes,
            looped: true,
        }));
    }
    // The arena's walls and the open side the robot comes from.
    let mut lo = start.min(goal) - DVec2::splat(2.0);
    let mut hi = start.max(goal) + DVec2::splat(2.0);
    for o in &obstacles {
        let (a, b) = o.bbox();
        lo = lo.min(a);
        hi = hi.max(b);
    }
    let params = crate::params::Params {
        goal_tolerance: f.success_radius_m,
        ..base_params()
    };
    let scenario = Scenario {
        name: format!("DynaBARN world {}", w.world_idx),
        description: format!(
            "DynaBARN world {} (Nair et al. 2022; the BARN challenge's data): {} discs of 0.5 m on looping keyframes between three walls.",
            w.world_idx,
            w.moving_discs.len()
        ),
        bounds: [lo.x, lo.y, hi.x, hi.y],
        start,
        goal,
        velocities: Vec::new(),
        trajectories,
        obstacles,
        start_heading: Some(f.robot_start[2]),
        params,
        expect: Default::default(),
    };
    scenario.validate().map_err(|e| e.to_string())?;
    Ok(DynaWorld {
        index: w.world_idx,
        test: w.world_idx % 6 == 0,
        scenario,
    })
}

/// The challenge's DynaBARN score as its `run.py` computes it: 0.125 for every success (see
/// the module's note), 0 otherwise.
#[must_use]
pub fn official_score(success: bool, travel: f64) -> f64 {
    // path_length = GOAL_POSITION[0] - INIT_POSITION[0] = -20 - 11.
    let path_length: f64 = -20.0 - 11.0;
    let opt = path_length / 2.0;
    // numpy's clip(t, lo, hi) is min(max(t, lo), hi), also when lo > hi.
    let clip = |t: f64, lo: f64, hi: f64| t.max(lo).min(hi);
    if success {
        opt / clip(travel, 2.0 * opt, 8.0 * opt)
    } else {
        0.0
    }
}

/// The score as intended, with the straight 20 m as the reference path:
/// `success * opt / clip(t, 2 opt, 8 opt)`, `opt = 20 m / 2 m/s` (ceiling 0.5).
#[must_use]
pub fn straight_score(success: bool, travel: f64) -> f64 {
    super::barn::score(success, travel, STRAIGHT)
}

/// One planner on one world, told or through the laser.
#[derive(Debug, Clone, Copy)]
pub struct Trial {
    /// The verdict.
    pub verdict: Verdict,
    /// The vehicle's own travel time (s).
    pub travel: f64,
    /// Planning time (ms) over the run.
    pub ms: f64,
    /// The vehicle touched a wall (of a collision: the wall, not a disc, ended it).
    pub wall: bool,
}

/// The verdict of `r` in `s`: success (strict, within the limit), collision (any contact with a
/// wall or a disc at any instant), left the map, or timeout; and whether a wall was touched.
#[must_use]
pub fn judge(r: &PlanResult, s: &Scenario) -> Trial {
    let reach = s.params.robot_radius;
    let walls: Vec<Obstacle> = s
        .obstacles
        .iter()
        .zip(s.trajectories.iter().chain(std::iter::repeat(&None)))
        .filter(|(_, t)| t.is_none())
        .map(|(o, _)| o.grown(reach))
        .collect();
    let wall = r.path.windows(2).any(|w| {
        walls
            .iter()
            .any(|o| crate::geometry::closest_obstacle_distance(w[0], w[1], o) <= 0.0)
    });
    let m = &r.metrics;
    let travel = match r.times.last() {
        Some(&t) if r.times.len() == r.path.len() => t,
        _ => f64::INFINITY,
    };
    let verdict = if m.strict_success && travel <= TIME_LIMIT {
        Verdict::Success
    } else if r.outcome == Outcome::Collision
        || !m.segments_clear
        || m.min_clearance.is_some_and(|c| c <= 0.0)
    {
        Verdict::Collision
    } else if !m.inside_bounds {
        Verdict::LeftMap
    } else {
        Verdict::Timeout
    };
    Trial {
        verdict,
        travel,
        ms: m.time_ms,
        wall,
    }
}

/// How the run is set up (`apf dynabarn`): the vehicle, the seeds, the planners (default
/// [`PLANNERS`]) and the overrides, as for BARN through the laser.
pub type Run = super::barn::VehicleRun;

/// The parameters of `w` for `run`: the preset, the tracker (`lidar_grid` 0), the overrides;
/// through the laser with noise seed `seed`, or told (`None`: no laser, every disc known).
pub fn params(
    run: &Run,
    w: &DynaWorld,
    seed: Option<u64>,
) -> Result<crate::params::Params, String> {
    let mut p = w.scenario.params;
    crate::vehicle::apply_preset(&run.vehicle, &mut p)?;
    let mut set: Vec<(&str, f64)> = vec![("lidar_grid", 0.0)];
    set.extend(run.overrides.iter().map(|(n, v)| (n.as_str(), *v)));
    match seed {
        Some(s) => set.push(("lidar_seed", s as f64)),
        None => set.push(("lidar_beams", 0.0)),
    }
    p.set_many(&set).map_err(|e| e.to_string())?;
    Ok(p)
}

/// Run `planner` on `w` through the laser (`seed`) or told (`None`).
pub fn trial(
    w: &DynaWorld,
    run: &Run,
    planner: Planner,
    seed: Option<u64>,
) -> Result<Trial, String> {
    let mut s = w.scenario.clone();
    s.params = params(run, w, seed)?;
    let ctx = IndexedScene::new(&s).map_err(|e| e.to_string())?;
    let r = ctx
        .run_toggles(planner.info().preset)
        .map_err(|e| e.to_string())?;
    Ok(judge(&r, &s))
}

/// One planner on one world: told, and through the laser per seed.
pub type Pair = (Trial, Vec<Trial>);
/// Every trial: `[world][planner]`.
pub type Trials = Vec<Vec<Pair>>;
/// Which worlds a split keeps.
type Keep = fn(&DynaWorld) -> bool;

/// The experiment: table `dynabarn_<vehicle>` and every trial.
pub fn run(worlds: &[DynaWorld], run: &Run, opts: RunOptions) -> Result<(Table, Trials), String> {
    if run.seeds == 0 {
        return Err("--seeds must be at least 1".into());
    }
    if run.planners.is_empty() {
        return Err("--planners names no planner".into());
    }
    if let Some(w) = worlds.first() {
        params(run, w, Some(0))?;
    }
    let trials: Vec<Result<Vec<Pair>, String>> = run_all("dynabarn", worlds, opts, |w| {
        run.planners
            .iter()
            .map(|&p| {
                let told = trial(w, run, p, None)?;
                let seen = (0..run.seeds)
                    .map(|s| trial(w, run, p, Some(s)))
                    .collect::<Result<Vec<_>, _>>()?;
                Ok((told, seen))
            })
            .collect()
    });
    let trials: Trials = trials.into_iter().collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    let splits: [(&str, Keep); 3] = [
        ("test (index % 6 = 0)", |w| w.test),
        ("training", |w| !w.test),
        ("all", |_| true),
    ];
    for (split, keep) in splits {
        let mine: Vec<usize> = (0..worlds.len()).filter(|&i| keep(&worlds[i])).collect();
        if mine.is_empty() {
            continue;
        }
        for (pi, p) in run.planners.iter().enumerate() {
            for told in [true, false] {
                let ts: Vec<&Trial> = mine
                    .iter()
                    .flat_map(|&i| {
                        let (t, s) = &trials[i][pi];
                        if told {
                            vec![t]
                        } else {
                            s.iter().collect()
                        }
                    })
                    .collect();
                rows.push(row(split, p.info().label, told, &ts));
            }
        }
    }
    let changed = run.described();
    let table = Table {
        name: format!("dynabarn_{}", run.vehicle),
        title: format!(
            "Ours: DynaBARN ({} worlds; the challenge's data) with the {} preset{changed}: told every disc and its velocity (1 run per world), or through the laser and the tracker ({} noise seeds per world); any contact ends a run, 100 s limit, travel at the vehicle's own speed and turn rate in a kinematic simulation",
            worlds.len(),
            run.vehicle,
            run.seeds
        ),
        columns: vec![
            col("split", "Worlds"),
            col("planner", "Planner"),
            col("sensing", "Sensing"),
            col("runs", "Runs"),
            col("success", "Success (%)"),
            col("collision", "Collision (%)"),
            col("wall", "of which a wall (%)"),
            col("left_map", "Left the map (%)"),
            col("timeout", "Timeout (%)"),
            col("score_official", "Score, challenge's run.py (mean)"),
            col("score_straight", "Score, straight 20 m reference (mean)"),
            col("travel", "Travel of successes, median (s)"),
            super::time_col("plan_ms", "Planning time per run (ms)"),
        ],
        rows,
    };
    Ok((table, trials))
}

fn row(split: &str, label: &str, told: bool, ts: &[&Trial]) -> Vec<Cell> {
    let n = ts.len() as f64;
    let pct = |v: Verdict| 100.0 * ts.iter().filter(|t| t.verdict == v).count() as f64 / n;
    let ok = |t: &Trial| t.verdict == Verdict::Success;
    let mut travel: Vec<f64> = ts.iter().filter(|t| ok(t)).map(|t| t.travel).collect();
    travel.sort_by(f64::total_cmp);
    vec![
        Cell::text(split),
        Cell::text(label),
        Cell::text(if told { "told" } else { "laser" }),
        Cell::Num(n, 0),
        Cell::Num(pct(Verdict::Success), 1),
        Cell::Num(pct(Verdict::Collision), 1),
        Cell::Num(
            100.0
                * ts.iter()
                    .filter(|t| t.verdict == Verdict::Collision && t.wall)
                    .count() as f64
                / n,
            1,
        ),
        Cell::Num(pct(Verdict::LeftMap), 1),
        Cell::Num(pct(Verdict::Timeout), 1),
        Cell::Num(
            ts.iter()
                .map(|t| official_score(ok(t), t.travel))
                .sum::<f64>()
                / n,
            4,
        ),
        Cell::Num(
            ts.iter()
                .map(|t| straight_score(ok(t), t.travel))
                .sum::<f64>()
                / n,
            4,
        ),
        crate::sweep::quantile(&travel, 0.5).map_or(Cell::Missing, |v| Cell::Num(v, 1)),
        Cell::Num(ts.iter().map(|t| t.ms).sum::<f64>() / n, 1),
    ]
}
