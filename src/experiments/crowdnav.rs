//! Ours: crowds that avoid each other (ORCA among themselves, blind to the robot), in the style
//! of CrowdNav++'s circle crossing.
//!
//! - [`episode`]: one seeded episode as a scenario of keyframed humans.
//! - [`trial`], [`Trial`]: one planner on one episode, judged over continuous time.
//! - [`run`], [`Setup`]: every planner told, and the APF planners through the laser, at 5, 10
//!   and 20 humans ([`HUMANS`]).
//!
//! The episode as CrowdNav++'s configuration sets it, where ours differs, and the seeds:
//! `docs/design/benchmarks.md`.

use std::f64::consts::{SQRT_2, TAU};

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{col, run_all, Cell, RunOptions, Table};
use crate::geometry::Obstacle;
use crate::orca::{toward, Agent, Crowd, Settings};
use crate::planners::{IndexedScene, Planner};
use crate::scenario::{Scenario, Trajectory};
use crate::sweep::{quantile, wilson};

/// Crowd sizes of the run.
pub const HUMANS: [usize; 3] = [5, 10, 20];
/// CrowdNav++'s time limit (s).
pub const TIME_LIMIT: f64 = 50.0;
/// Half the side of the robot's arena (m).
pub const ARENA: f64 = 6.0;
/// The radius of the humans' circle (m).
pub const CIRCLE: f64 = 6.0 * SQRT_2;
/// The robot's sensing range (m).
pub const SENSOR: f64 = 5.0;
/// The simulation step of the humans (s).
pub const DT: f64 = 0.25;
/// The planners run told.
pub const TOLD: [Planner; 6] = [
    Planner::Traditional,
    Planner::Improved,
    Planner::Rrt,
    Planner::Spacetime,
    Planner::Robust,
    Planner::Guided,
];
/// The planners run through the laser (the others plan over a known world).
pub const SEEN: [Planner; 4] = super::barn::VEHICLE_PLANNERS;
const HUMAN_RADIUS: f64 = 0.3;
const HUMAN_SPEED: f64 = 1.0;
const ROBOT_RADIUS: f64 = 0.3;
const DISCOMFORT: f64 = 0.25;
const SAFETY: f64 = 0.15 + 0.01;
const MIN_TRIP: f64 = 8.0;
const GOAL_CHANGE_EVERY: usize = 20; // steps of DT: 5 s
const GOAL_CHANGE_CHANCE: f64 = 0.5;

/// A point on the humans' circle with CrowdNav's noise (up to +-0.5 m per axis at 1 m/s).
fn circle_point(rng: &mut ChaCha8Rng) -> DVec2 {
    let a = rng.gen::<f64>() * TAU;
    let noise = DVec2::new(rng.gen::<f64>() - 0.5, rng.gen::<f64>() - 0.5) * HUMAN_SPEED;
    DVec2::from_angle(a) * CIRCLE + noise
}

/// Episode `seed` with `n` humans: the robot's start and goal and the humans' motion over
/// the 50 s, as a scenario for every planner.
#[must_use]
pub fn episode(n: usize, seed: u64) -> Scenario {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1000 + n as u64);
    let (start, goal) = trip(&mut rng);
    let placed = place_humans(&mut rng, n, start, goal);
    let frames = walk(&mut rng, &placed, start, goal);
    let obstacles = placed
        .iter()
        .map(|(p, _)| Obstacle::disc(*p, HUMAN_RADIUS))
        .collect::<Vec<_>>();
    let trajectories = frames
        .into_iter()
        .map(|keyframes| {
            Some(Trajectory {
                keyframes,
                looped: false,
            })
        })
        .collect();
    let reach = CIRCLE + 1.5;
    Scenario {
        name: format!("ORCA circle crossing, {n} humans, episode {seed}"),
        description: format!(
            "Ours, in the style of CrowdNav++'s circle crossing: {} humans of 0.3 m avoid each other with ORCA (not the robot) on a circle of 8.49 m, changing goals; the robot (0.3 m, 1 m/s, 5 m sensor) crosses the 12 m arena within 50 s.",
            obstacles.len()
        ),
        trajectories,
        params: robot_params(),
        ..Scenario::still([-reach, -reach, reach, reach], start, goal, obstacles)
    }
}

/// The robot's start and goal: two points of the arena at least [`MIN_TRIP`] apart.
fn trip(rng: &mut ChaCha8Rng) -> (DVec2, DVec2) {
    loop {
        let mut draw = || DVec2::new(rng.gen_range(-ARENA..ARENA), rng.gen_range(-ARENA..ARENA));
        let (s, g) = (draw(), draw());
        if (g - s).length() >= MIN_TRIP {
            return (s, g);
        }
    }
}

/// Up to `n` humans on the circle, each bound for the opposite point, clear of the robot's
/// start and goal and of the others and their goals: (position, goal) of each.
fn place_humans(rng: &mut ChaCha8Rng, n: usize, start: DVec2, goal: DVec2) -> Vec<(DVec2, DVec2)> {
    let apart = HUMAN_RADIUS + ROBOT_RADIUS + DISCOMFORT;
    let between = 2.0 * HUMAN_RADIUS + DISCOMFORT;
    let mut placed: Vec<(DVec2, DVec2)> = Vec::new();
    for _ in 0..n {
        for _try in 0..10_000 {
            let p = circle_point(rng);
            let g = -p;
            let clear = [p, g].iter().all(|x| {
                (*x - start).length() >= apart
                    && (*x - goal).length() >= apart
                    && placed.iter().all(|(hp, hg)| {
                        (*x - *hp).length() >= between && (*x - *hg).length() >= between
                    })
            });
            if clear {
                placed.push((p, g));
                break;
            }
        }
    }
    placed
}

/// The humans walking under ORCA for the whole time limit, their goals changing as
/// CrowdNav++'s do: each human's keyframes `(t, position)`, every [`DT`].
fn walk(
    rng: &mut ChaCha8Rng,
    placed: &[(DVec2, DVec2)],
    start: DVec2,
    goal: DVec2,
) -> Vec<Vec<(f64, DVec2)>> {
    let mut goals: Vec<DVec2> = placed.iter().map(|(_, g)| *g).collect();
    let mut crowd = Crowd {
        agents: placed
            .iter()
            .map(|(p, _)| Agent {
                position: *p,
                velocity: DVec2::ZERO,
                radius: HUMAN_RADIUS + SAFETY,
            })
            .collect(),
        max_speeds: vec![HUMAN_SPEED; placed.len()],
        settings: Settings {
            time_step: DT,
            ..Settings::default()
        },
    };
    let steps = (TIME_LIMIT / DT).round() as usize;
    let mut frames: Vec<Vec<(f64, DVec2)>> = placed.iter().map(|(p, _)| vec![(0.0, *p)]).collect();
    for k in 1..=steps {
        let preferred: Vec<DVec2> = crowd
            .agents
            .iter()
            .zip(&goals)
            .map(|(a, g)| toward(a.position, *g, HUMAN_SPEED))
            .collect();
        crowd.step(&preferred);
        let t = k as f64 * DT;
        for (f, a) in frames.iter_mut().zip(&crowd.agents) {
            f.push((t, a.position));
        }
        // CrowdNav++'s goal changes: every 5 s with chance 0.5, and always on arrival.
        for i in 0..goals.len() {
            let midway = k % GOAL_CHANGE_EVERY == 0 && rng.gen::<f64>() <= GOAL_CHANGE_CHANCE;
            let arrived = (goals[i] - crowd.agents[i].position).length() < HUMAN_RADIUS;
            if midway || arrived {
                goals[i] = new_goal(rng, i, &goals, &crowd.agents, start, goal);
            }
        }
    }
    frames
}

/// The crowding weight `robust` and `guided` run with here (the `crowd_weight` parameter; ours,
/// chosen on the training seeds 1000-2999; the other experiments leave it at 0).
pub const CROWD_WEIGHT: f64 = 3.0;

/// The robot's settings in an episode (CrowdNav++'s robot: 0.3 m, 1 m/s, a 5 m sensor).
fn robot_params() -> crate::params::Params {
    let mut params = crate::params::Params {
        crowd_weight: CROWD_WEIGHT,
        robot_radius: ROBOT_RADIUS,
        robot_speed: 1.0,
        goal_tolerance: ROBOT_RADIUS,
        rho0: 1.0,
        step_min: 0.05,
        step_max: 0.1,
        step_fixed: 0.1,
        max_iterations: 6000,
        sensor_range: SENSOR,
        ..Default::default()
    };
    params.subgoal_distance = 1.5;
    params
}

/// A new goal for human `i` on the circle, away (two radii and the discomfort distance) from
/// every other human and its goal, and from the robot's start and goal.
fn new_goal(
    rng: &mut ChaCha8Rng,
    i: usize,
    goals: &[DVec2],
    agents: &[Agent],
    start: DVec2,
    goal: DVec2,
) -> DVec2 {
    let apart = HUMAN_RADIUS + ROBOT_RADIUS + DISCOMFORT;
    let between = 2.0 * HUMAN_RADIUS + DISCOMFORT;
    let mut g = circle_point(rng);
    for _try in 0..100 {
        let clear = (g - start).length() >= apart
            && (g - goal).length() >= apart
            && (0..goals.len()).filter(|&j| j != i).all(|j| {
                (g - agents[j].position).length() >= between && (g - goals[j]).length() >= between
            });
        if clear {
            break;
        }
        g = circle_point(rng);
    }
    g
}

/// One run's verdict (a strict success, a touch of a human at any instant, anything else), as
/// in the crowd sweep.
pub use super::crowd::Verdict;

/// One trial.
#[derive(Debug, Clone, Copy)]
pub struct Trial {
    /// The verdict.
    pub verdict: Verdict,
    /// Navigation time (s) of a success.
    pub time: Option<f64>,
    /// Planning time per decision (ms): the run's planning time over its steps.
    pub ms_per_decision: f64,
}

/// Judge one run of `planner` in `ctx` (seed for RRT).
///
/// # Errors
/// If the planner cannot run on the scene.
pub fn trial(ctx: &IndexedScene, planner: Planner, seed: u64) -> Result<Trial, String> {
    let run = ctx.run(planner, None, seed).map_err(|e| e.to_string())?;
    let r = run.result;
    let m = &r.metrics;
    let arrival = match r.times.last() {
        Some(&t) if r.times.len() == r.path.len() => Some(t),
        _ => None,
    };
    let verdict = super::crowd::verdict_of(&r, arrival, TIME_LIMIT);
    Ok(Trial {
        verdict,
        time: (verdict == Verdict::Success).then_some(arrival).flatten(),
        ms_per_decision: m.time_ms / r.path.len().saturating_sub(1).max(1) as f64,
    })
}

/// How the run is set up (`apf crowdnav`).
#[derive(Debug, Clone)]
pub struct Setup {
    /// Crowd sizes.
    pub humans: Vec<usize>,
    /// Episodes per size.
    pub episodes: usize,
    /// First seed (episode `i` uses `seed + i`).
    pub seed: u64,
    /// The laser's range noise (m, one standard deviation).
    pub noise: f64,
    /// Planners told.
    pub told: Vec<Planner>,
    /// Planners through the laser.
    pub seen: Vec<Planner>,
}

impl Default for Setup {
    fn default() -> Self {
        Self {
            humans: HUMANS.to_vec(),
            episodes: 500,
            seed: 0,
            noise: 0.01,
            told: TOLD.to_vec(),
            seen: SEEN.to_vec(),
        }
    }
}

/// The laser's view of `s`: 360 beams within the 5 m sensor, `noise`, seeded by the episode.
fn through_laser(s: &Scenario, noise: f64, seed: u64) -> Result<Scenario, String> {
    let mut seen = s.clone();
    seen.params
        .set_many(&[
            ("lidar_beams", 360.0),
            ("lidar_noise", noise),
            ("lidar_seed", seed as f64),
        ])
        .map_err(|e| e.to_string())?;
    Ok(seen)
}

/// The experiment: table `crowdnav` (per crowd size, planner and sensing) and every trial
/// (`[job][told..., seen...]`, jobs size-major).
///
/// # Errors
/// If the setup names no size, no planner, or an invalid noise, or a scene cannot be planned.
pub fn run(setup: &Setup, opts: RunOptions) -> Result<(Table, Vec<Vec<Trial>>), String> {
    if setup.humans.is_empty() || setup.episodes == 0 {
        return Err("crowdnav: at least one crowd size and one episode".into());
    }
    if setup.told.is_empty() && setup.seen.is_empty() {
        return Err("crowdnav: no planner to run".into());
    }
    if !(setup.noise.is_finite() && (0.0..=1.0).contains(&setup.noise)) {
        return Err(format!(
            "--noise must be a range noise between 0 and 1 m, got {}",
            setup.noise
        ));
    }
    let jobs: Vec<(usize, u64)> = setup
        .humans
        .iter()
        .flat_map(|&n| (0..setup.episodes as u64).map(move |i| (n, setup.seed + i)))
        .collect();
    let results = run_all("crowdnav", &jobs, opts, |&(n, seed)| {
        let s = episode(n, seed);
        let mut out = Vec::new();
        let told = IndexedScene::new(&s).map_err(|e| e.to_string())?;
        for &p in &setup.told {
            out.push(trial(&told, p, seed)?);
        }
        let seen =
            IndexedScene::new(&through_laser(&s, setup.noise, seed)?).map_err(|e| e.to_string())?;
        for &p in &setup.seen {
            out.push(trial(&seen, p, seed)?);
        }
        Ok::<_, String>(out)
    });
    let results: Vec<Vec<Trial>> = results.into_iter().collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    let columns: Vec<(Planner, &str)> = setup
        .told
        .iter()
        .map(|&p| (p, "told"))
        .chain(setup.seen.iter().map(|&p| (p, "laser")))
        .collect();
    for &n in &setup.humans {
        for (k, (p, sensing)) in columns.iter().enumerate() {
            let mine: Vec<Trial> = jobs
                .iter()
                .zip(&results)
                .filter(|((jn, _), _)| *jn == n)
                .map(|(_, r)| r[k])
                .collect();
            rows.push(row(n, *p, sensing, &mine));
        }
    }
    let table = Table {
        name: "crowdnav".into(),
        title: format!(
            "Ours: crowds that avoid each other (ORCA), in the style of CrowdNav++'s circle crossing (humans of 0.3 m at up to 1 m/s who do not see the robot, 12 m arena, 5 m sensor, 50 s), {} episodes per size (seeds {}..{}); laser: 360 beams, {} m noise; strict success = reached, never touching a human at any instant",
            setup.episodes,
            setup.seed,
            setup.seed + setup.episodes as u64,
            setup.noise
        ),
        columns: vec![
            col("humans", "Humans"),
            col("planner", "Planner"),
            col("sensing", "Sensing"),
            col("episodes", "Episodes"),
            col("success", "Success"),
            col("success_ci", "95 % CI"),
            col("collision", "Collision"),
            col("timeout", "Timeout"),
            col("time_median", "Navigation time of successes, median (s)"),
            col("ms_per_decision", "Planning per decision, median (ms)"),
        ],
        rows,
    };
    Ok((table, results))
}

/// The table row of `mine`, the trials of one crowd size, planner and sensing.
fn row(n: usize, p: Planner, sensing: &str, mine: &[Trial]) -> Vec<Cell> {
    let count = |v: Verdict| mine.iter().filter(|t| t.verdict == v).count();
    let total = mine.len().max(1);
    let ok = count(Verdict::Success);
    let (lo, hi) = wilson(ok, total);
    let times: Vec<f64> = mine.iter().filter_map(|t| t.time).collect();
    let ms: Vec<f64> = mine.iter().map(|t| t.ms_per_decision).collect();
    let rate = |k: usize| k as f64 / total as f64;
    vec![
        Cell::Num(n as f64, 0),
        Cell::text(p.info().label),
        Cell::text(sensing),
        Cell::Num(mine.len() as f64, 0),
        Cell::Num(rate(ok), 3),
        Cell::text(format!("{:.3}-{:.3}", lo / 100.0, hi / 100.0)),
        Cell::Num(rate(count(Verdict::Collision)), 3),
        Cell::Num(rate(count(Verdict::Timeout)), 3),
        quantile(&times, 0.5).map_or(Cell::Missing, |v| Cell::Num(v, 2)),
        quantile(&ms, 0.5).map_or(Cell::Missing, |v| Cell::Num(v, 3)),
    ]
}
