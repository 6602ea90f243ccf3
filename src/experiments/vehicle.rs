//! Ours: the vehicle experiments. Seeded random fields of the paper's section 4.7
//! (20 x 20 m, 8-15 discs), field `i` from seed `seed + i`:
//!
//! - **Obstacle speed**: every disc moves at the given speed in a direction drawn from the
//!   field's seed (the same directions at every speed); the vehicle drives at `robot_speed` 1
//!   m/s. Traditional and improved APF replan every step; RRT (seed `i`) plans once at time 0
//!   and its path is driven through the moving scene. `robust` and `guided` (ours) are
//!   time-aware: velocity obstacles against the discs' current velocities, waiting when every
//!   way is worse ([`crate::planners::dynamic`]). `spacetime` (ours) is the yardstick: the
//!   earliest arrival knowing every disc's future; every success in a moving field gets its
//!   time ratio (arrival over the yardstick's).
//! - **Sensing range**: static fields, `sensor_range` from 1 m to unlimited, for the local
//!   planners (traditional, improved, robust).
//!
//! Per cell: strict success (reached, inside the bounds, no step through a disc at its time),
//! collisions, the median smallest clearance over time and the median length ratio of the
//! successes.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{col, run_all, Cell, RunOptions, Table};
use crate::planners::{IndexedScene, Planner};
use crate::random_field::{random_scenario, FieldSpec};
use crate::scenario::Scenario;
use crate::sweep::quantile;
use crate::Outcome;

/// Obstacle speeds of the sweep (m/s).
pub const SPEEDS: [f64; 5] = [0.0, 0.25, 0.5, 1.0, 1.5];
/// Sensing ranges of the sweep (m; infinity = unlimited).
pub const RANGES: [f64; 5] = [1.0, 2.0, 4.0, 8.0, f64::INFINITY];
/// Planners of the speed sweep.
pub const SPEED_PLANNERS: [Planner; 6] = [
    Planner::Traditional,
    Planner::Improved,
    Planner::Rrt,
    Planner::Spacetime,
    Planner::Robust,
    Planner::Guided,
];
/// Planners of the sensing sweep (the local ones).
pub const RANGE_PLANNERS: [Planner; 3] = [Planner::Traditional, Planner::Improved, Planner::Robust];

/// One cell of a sweep: a planner at one speed or range.
#[derive(Debug, Clone)]
pub struct Cellwise {
    /// The speed (m/s) or range (m).
    pub x: f64,
    /// The planner.
    pub planner: Planner,
    /// Fields run.
    pub fields: usize,
    /// Strict successes.
    pub successes: usize,
    /// Runs that ended in a collision.
    pub collisions: usize,
    /// Smallest clearance of each run (m).
    pub clearances: Vec<f64>,
    /// Length ratios of the successes.
    pub ratios: Vec<f64>,
    /// Time ratios (arrival over the space-time yardstick's) of the successes in moving scenes.
    pub time_ratios: Vec<f64>,
}

/// Field `i` of the sweep with every disc moving at `speed`.
#[must_use]
pub fn moving_field(seed: u64, i: usize, speed: f64) -> Scenario {
    let mut s = random_scenario(&FieldSpec::default(), seed + i as u64);
    let mut rng = ChaCha8Rng::seed_from_u64(seed + i as u64);
    rng.set_stream(11);
    let dirs: Vec<f64> = (0..s.obstacles.len())
        .map(|_| rng.gen_range(0.0..std::f64::consts::TAU))
        .collect();
    if speed > 0.0 {
        s.velocities = dirs.iter().map(|a| DVec2::from_angle(*a) * speed).collect();
    }
    s.name = format!("{} moving at {speed} m/s", s.name);
    s
}

struct Trial {
    strict: bool,
    collision: bool,
    clearance: Option<f64>,
    ratio: Option<f64>,
    time_ratio: Option<f64>,
}

fn trial(ctx: Option<&IndexedScene>, p: Planner, seed: u64) -> Trial {
    match ctx
        .ok_or_else(|| crate::Error::Invalid("invalid scene".into()))
        .and_then(|c| c.run(p, None, seed))
    {
        Ok(r) => {
            let m = r.result.metrics;
            Trial {
                strict: m.strict_success,
                // A collision ends a replanning run; a static plan driven through moving discs
                // runs on, so touching a disc (clearance <= 0 at some point) counts too.
                collision: r.result.outcome == Outcome::Collision
                    || m.min_clearance.is_some_and(|c| c <= 0.0),
                clearance: m.min_clearance,
                ratio: m.strict_success.then_some(m.length_ratio).flatten(),
                time_ratio: m.strict_success.then_some(m.time_ratio).flatten(),
            }
        }
        Err(_) => Trial {
            strict: false,
            collision: false,
            clearance: None,
            ratio: None,
            time_ratio: None,
        },
    }
}

fn sweep(
    label: &str,
    xs: &[f64],
    planners: &[Planner],
    fields: usize,
    opts: RunOptions,
    scene: impl Fn(f64, usize) -> Scenario + Sync,
) -> Vec<Cellwise> {
    let jobs: Vec<(usize, usize)> = (0..xs.len())
        .flat_map(|x| (0..fields).map(move |i| (x, i)))
        .collect();
    let results = run_all(label, &jobs, opts, |&(x, i)| {
        let s = scene(xs[x], i);
        // One context per scene: its yardsticks are computed once for every planner.
        let ctx = IndexedScene::new(&s).ok();
        planners
            .iter()
            .map(|&p| trial(ctx.as_ref(), p, i as u64))
            .collect::<Vec<_>>()
    });
    let mut cells = Vec::new();
    for (xi, &x) in xs.iter().enumerate() {
        for (pi, &p) in planners.iter().enumerate() {
            let mine: Vec<&Trial> = jobs
                .iter()
                .zip(&results)
                .filter(|((jx, _), _)| *jx == xi)
                .map(|(_, r)| &r[pi])
                .collect();
            cells.push(Cellwise {
                x,
                planner: p,
                fields: mine.len(),
                successes: mine.iter().filter(|t| t.strict).count(),
                collisions: mine.iter().filter(|t| t.collision).count(),
                clearances: mine.iter().filter_map(|t| t.clearance).collect(),
                ratios: mine.iter().filter_map(|t| t.ratio).collect(),
                time_ratios: mine.iter().filter_map(|t| t.time_ratio).collect(),
            });
        }
    }
    cells
}

fn table(
    name: &str,
    title: String,
    x_col: (&'static str, &'static str),
    cells: &[Cellwise],
    x_digits: usize,
) -> Table {
    let rows = cells
        .iter()
        .map(|c| {
            let num = |v: Option<f64>, d| v.map_or(Cell::Missing, |v| Cell::Num(v, d));
            vec![
                if c.x.is_finite() {
                    Cell::Num(c.x, x_digits)
                } else {
                    Cell::text("unlimited")
                },
                Cell::text(c.planner.info().label),
                Cell::Num(c.fields as f64, 0),
                Cell::Num(100.0 * c.successes as f64 / c.fields.max(1) as f64, 1),
                Cell::Num(100.0 * c.collisions as f64 / c.fields.max(1) as f64, 1),
                num(quantile(&c.clearances, 0.5), 3),
                num(quantile(&c.ratios, 0.5), 3),
                num(quantile(&c.time_ratios, 0.5), 3),
            ]
        })
        .collect();
    Table {
        name: name.into(),
        title,
        columns: vec![
            col(x_col.0, x_col.1),
            col("planner", "Planner"),
            col("fields", "Fields"),
            col("success_rate", "Strict success (%)"),
            col("collision_rate", "Touched a disc (%)"),
            col("clearance_median", "Min. clearance median (m)"),
            col("ratio_median", "Length ratio median"),
            col("time_ratio_median", "Time ratio median (moving)"),
        ],
        rows,
    }
}

/// The speed sweep: table `vehicle_speed` and its cells.
pub fn speed(fields: usize, seed: u64, speeds: &[f64], opts: RunOptions) -> (Table, Vec<Cellwise>) {
    let cells = sweep("speed", speeds, &SPEED_PLANNERS, fields, opts, |v, i| {
        moving_field(seed, i, v)
    });
    let t = table(
        "vehicle_speed",
        format!(
            "Ours: success against obstacle speed, {fields} random fields (paper section 4.7 scenes, seeds {seed}..{}), every disc moving at the speed in a seeded direction, bouncing off the bounds; vehicle 1 m/s; RRT plans at t = 0 and drives its path",
            seed + fields as u64
        ),
        ("speed", "Obstacle speed (m/s)"),
        &cells,
        2,
    );
    (t, cells)
}

/// The sensing sweep: table `vehicle_sensing` and its cells.
pub fn sensing(
    fields: usize,
    seed: u64,
    ranges: &[f64],
    opts: RunOptions,
) -> (Table, Vec<Cellwise>) {
    let cells = sweep("sensing", ranges, &RANGE_PLANNERS, fields, opts, |r, i| {
        let mut s = random_scenario(&FieldSpec::default(), seed + i as u64);
        s.params.sensor_range = r;
        s
    });
    let t = table(
        "vehicle_sensing",
        format!(
            "Ours: success against sensing range, {fields} static random fields (seeds {seed}..{}); the local planners see only the discs whose surface is within range",
            seed + fields as u64
        ),
        ("range", "Sensor range (m)"),
        &cells,
        1,
    );
    (t, cells)
}
