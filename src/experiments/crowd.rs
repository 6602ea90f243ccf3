//! Ours: a crowd sweep in the style of CrowdNav's circle crossing (Chen et al. 2019). `N`
//! humans (discs of 0.3 m) stand on a circle of 4 m radius, each with a little positional noise,
//! and walk straight at 1 m/s to the opposite point, where they stop (a keyframed trajectory
//! without loop); they do not react to the vehicle. The vehicle (0.3 m, 1 m/s) crosses from
//! (0, -4) to (0, 4) within 25 s. As in CrowdNav, no human starts or ends within 0.8 m (two
//! radii and a 0.2 m comfort distance) of another's start or end, or of the vehicle's; a case
//! whose humans do not fit in 10 000 draws has fewer (never at N <= 20).
//!
//! Per `N` and planner: strict success (reached within 0.3 m of the goal, never touching a
//! human at any instant, inside the map, within 25 s) with its Wilson interval, collisions,
//! timeouts (everything else), and the median arrival time of the successes.
//!
//! Planner parameters at this scale (ours, the same for every planner): `rho0` 1 m, steps of
//! 0.05-0.1 m, goal tolerance 0.3 m (CrowdNav's: the robot's radius), a 2000-step budget.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{col, run_all, Cell, RunOptions, Table};
use crate::geometry::Obstacle;
use crate::planners::{IndexedScene, Planner};
use crate::scenario::{Scenario, Trajectory};
use crate::sweep::{quantile, wilson};
use crate::Outcome;

/// Crowd sizes of the sweep.
pub const HUMANS: [usize; 3] = [5, 10, 20];
/// The planners of the sweep.
pub const PLANNERS: [Planner; 6] = [
    Planner::Traditional,
    Planner::Improved,
    Planner::Rrt,
    Planner::Spacetime,
    Planner::Robust,
    Planner::Guided,
];
/// CrowdNav's time limit (s).
pub const TIME_LIMIT: f64 = 25.0;
const CIRCLE: f64 = 4.0;
const HUMAN_RADIUS: f64 = 0.3;
const HUMAN_SPEED: f64 = 1.0;
const COMFORT: f64 = 0.2;

/// Case `seed` of the circle crossing with `n` humans.
#[must_use]
pub fn crowd_scenario(n: usize, seed: u64) -> Scenario {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(n as u64);
    let start = DVec2::new(0.0, -CIRCLE);
    let goal = DVec2::new(0.0, CIRCLE);
    let min = 2.0 * HUMAN_RADIUS + COMFORT;
    // Everything already placed: (start, end) pairs, the vehicle's first.
    let mut placed: Vec<(DVec2, DVec2)> = vec![(start, goal)];
    let mut obstacles = Vec::new();
    let mut trajectories = Vec::new();
    for _ in 0..n {
        for _try in 0..10_000 {
            let a = rng.gen::<f64>() * std::f64::consts::TAU;
            let noise = DVec2::new(rng.gen::<f64>() - 0.5, rng.gen::<f64>() - 0.5) * HUMAN_SPEED;
            let p = DVec2::from_angle(a) * CIRCLE + noise;
            let g = -p;
            if placed.iter().any(|(s, e)| {
                [p, g]
                    .iter()
                    .any(|x| (*x - *s).length() < min || (*x - *e).length() < min)
            }) {
                continue;
            }
            placed.push((p, g));
            obstacles.push(Obstacle::disc(p, HUMAN_RADIUS));
            trajectories.push(Some(Trajectory {
                keyframes: vec![(0.0, p), ((g - p).length() / HUMAN_SPEED, g)],
                looped: false,
            }));
            break;
        }
    }
    let mut params = crate::params::Params {
        robot_radius: 0.3,
        robot_speed: 1.0,
        goal_tolerance: 0.3,
        rho0: 1.0,
        step_min: 0.05,
        step_max: 0.1,
        step_fixed: 0.1,
        max_iterations: 2000,
        ..Default::default()
    };
    params.subgoal_distance = 1.5;
    Scenario {
        name: format!("circle crossing, {n} humans, case {seed}"),
        description: format!(
            "Ours, in the style of CrowdNav's circle crossing (Chen et al. 2019): {} humans of 0.3 m walk straight at 1 m/s across a 4 m circle and stop; the vehicle crosses from (0, -4) to (0, 4).",
            obstacles.len()
        ),
        trajectories,
        params,
        ..Scenario::still([-8.0, -8.0, 8.0, 8.0], start, goal, obstacles)
    }
}

/// A figure's line: a planner's label and its `(humans, success %)` points.
pub type Series = (String, Vec<(f64, f64)>);

/// One run's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Reached strictly within the time limit.
    Success,
    /// Touched a human (or ended in a collision).
    Collision,
    /// Anything else (the budget or the time limit ran out, a stall).
    Timeout,
}

/// One trial: the verdict and the arrival time (s) of a success.
#[derive(Debug, Clone, Copy)]
pub struct Trial {
    /// The verdict.
    pub verdict: Verdict,
    /// Arrival time (s), for a success.
    pub arrival: Option<f64>,
    /// Arrival over the space-time yardstick's, for a success.
    pub time_ratio: Option<f64>,
}

/// Run `planner` on `s` (a crowd case: the 25 s limit).
///
/// # Errors
/// If the scene is invalid or the planner cannot run on it (said, never counted as a timeout).
pub fn trial(s: &Scenario, planner: Planner, seed: u64) -> Result<Trial, String> {
    let ctx = IndexedScene::new(s).map_err(|e| format!("{}: {e}", s.name))?;
    trial_in(&ctx, planner, seed, TIME_LIMIT)
}

/// Run `planner` in an already built context (its yardsticks shared between planners); a
/// success must arrive within `limit` seconds.
///
/// # Errors
/// If the planner cannot run on the scene (said, never counted as a timeout).
pub fn trial_in(
    ctx: &IndexedScene,
    planner: Planner,
    seed: u64,
    limit: f64,
) -> Result<Trial, String> {
    let r = ctx
        .run(planner, None, seed)
        .map_err(|e| format!("{}: {e}", planner.info().name))?
        .result;
    let m = &r.metrics;
    let arrival = r.times.last().copied();
    let verdict = verdict_of(&r, arrival, limit);
    let ok = verdict == Verdict::Success;
    Ok(Trial {
        verdict,
        arrival: ok.then_some(arrival).flatten(),
        time_ratio: ok.then_some(m.time_ratio).flatten(),
    })
}

/// The verdict on a run among moving humans that arrived at `arrival` (s): a strict success
/// within `limit`, a collision (a touch at any instant), or a timeout (anything else).
#[must_use]
pub fn verdict_of(r: &crate::PlanResult, arrival: Option<f64>, limit: f64) -> Verdict {
    let m = &r.metrics;
    if m.strict_success && arrival.is_some_and(|t| t <= limit) {
        Verdict::Success
    } else if r.outcome == Outcome::Collision
        || !m.segments_clear
        || m.min_clearance.is_some_and(|c| c <= 0.0)
    {
        Verdict::Collision
    } else {
        Verdict::Timeout
    }
}

/// The sweep: table `crowd` (per crowd size and planner) and the success rates per planner
/// for a figure (`(label, [(n, success %)])`).
///
/// # Errors
/// If a case cannot be planned (a bug: the cases are valid by construction).
pub fn run(
    cases: usize,
    seed: u64,
    humans: &[usize],
    opts: RunOptions,
) -> Result<(Table, Vec<Series>), String> {
    let (rows, series) = sweep_cases(
        "crowd",
        humans,
        cases,
        seed,
        TIME_LIMIT,
        opts,
        crowd_scenario,
    )?;
    let table = Table {
        name: "crowd".into(),
        title: format!(
            "Ours: circle crossing in the style of CrowdNav (N humans of 0.3 m at 1 m/s across a 4 m circle, non-reactive; vehicle 0.3 m at 1 m/s, 25 s limit), {cases} seeded cases per N (seeds {seed}..{}); strict success = reached, never touching a human at any instant; a straight crossing takes 8 s",
            seed + cases as u64
        ),
        columns: case_columns(("humans", "Humans")),
        rows,
    };
    Ok((table, series))
}

/// The columns of a [`sweep_cases`] table, the first naming what the size counts.
#[must_use]
pub fn case_columns(size: (&'static str, &'static str)) -> Vec<super::Column> {
    vec![
        col(size.0, size.1),
        col("planner", "Planner"),
        col("cases", "Cases"),
        col("success_rate", "Strict success (%)"),
        col("success_ci", "95 % CI (%)"),
        col("collision_rate", "Collision (%)"),
        col("timeout_rate", "Timeout (%)"),
        col("arrival_median", "Arrival of successes, median (s)"),
        col("time_ratio_median", "Time ratio median"),
    ]
}

/// Every planner of [`PLANNERS`] on `cases` seeded scenes per size: the rows (size, planner,
/// cases, success, its Wilson interval, collision, timeout, median arrival, median time ratio)
/// and the success rates per planner for a figure.
///
/// # Errors
/// If a scene is invalid or a planner cannot run on it: the first such message (a scene that
/// cannot be planned is never counted as a timeout).
pub fn sweep_cases(
    label: &str,
    sizes: &[usize],
    cases: usize,
    seed: u64,
    limit: f64,
    opts: RunOptions,
    scene: impl Fn(usize, u64) -> Scenario + Sync,
) -> Result<(Vec<Vec<Cell>>, Vec<Series>), String> {
    let jobs: Vec<(usize, u64)> = sizes
        .iter()
        .flat_map(|&n| (0..cases as u64).map(move |i| (n, seed + i)))
        .collect();
    let results = run_all(label, &jobs, opts, |&(n, case)| {
        let s = scene(n, case);
        let ctx = IndexedScene::new(&s).map_err(|e| format!("{}: {e}", s.name))?;
        PLANNERS
            .iter()
            .map(|&p| trial_in(&ctx, p, case, limit))
            .collect::<Result<Vec<_>, String>>()
    });
    let results: Vec<Vec<Trial>> = results.into_iter().collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    let mut series: Vec<Series> = PLANNERS
        .iter()
        .map(|p| (p.info().label.to_string(), Vec::new()))
        .collect();
    for &n in sizes {
        for (pi, p) in PLANNERS.iter().enumerate() {
            let mine: Vec<Trial> = jobs
                .iter()
                .zip(&results)
                .filter(|((jn, _), _)| *jn == n)
                .map(|(_, r)| r[pi])
                .collect();
            let count = |v: Verdict| mine.iter().filter(|t| t.verdict == v).count();
            let total = mine.len().max(1);
            let ok = count(Verdict::Success);
            let (lo, hi) = wilson(ok, total);
            let arrivals: Vec<f64> = mine.iter().filter_map(|t| t.arrival).collect();
            let time_ratios: Vec<f64> = mine.iter().filter_map(|t| t.time_ratio).collect();
            let pct = |k: usize| 100.0 * k as f64 / total as f64;
            series[pi].1.push((n as f64, pct(ok)));
            rows.push(vec![
                Cell::Num(n as f64, 0),
                Cell::text(p.info().label),
                Cell::Num(mine.len() as f64, 0),
                Cell::Num(pct(ok), 1),
                Cell::text(format!("{lo:.1}-{hi:.1}")),
                Cell::Num(pct(count(Verdict::Collision)), 1),
                Cell::Num(pct(count(Verdict::Timeout)), 1),
                quantile(&arrivals, 0.5).map_or(Cell::Missing, |v| Cell::Num(v, 2)),
                quantile(&time_ratios, 0.5).map_or(Cell::Missing, |v| Cell::Num(v, 3)),
            ]);
        }
    }
    Ok((rows, series))
}
