//! Ours: looping keyframe worlds in the style of DynaBARN (Nair et al. 2022, dynamic obstacles
//! on repeating motion profiles). A 20 x 20 m arena; `N` discs of radius 0.5 m, each looping
//! through three to five seeded waypoints (the last keyframe back at its first, so the loop is
//! smooth) at its own speed of 0.5-2 m/s; the vehicle (0.27 m, 1 m/s, the Jackal of BARN)
//! crosses from (1.5, 10) to (18.5, 10) within 60 s. No disc starts within 2 m of the start or
//! the goal (later it may pass over either).
//!
//! Per `N` and planner the same columns as the crowd sweep ([`super::crowd::sweep_cases`]).
//! Planner parameters at this scale (ours): `rho0` 1 m, steps of 0.05-0.1 m, goal within 0.5 m,
//! a 4000-step budget.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::crowd::{case_columns, sweep_cases, Series};
use super::{RunOptions, Table};
use crate::geometry::Obstacle;
use crate::scenario::{Scenario, Trajectory};

/// Disc counts of the sweep.
pub const DISCS: [usize; 3] = [5, 10, 15];
/// The time limit (s).
pub const TIME_LIMIT: f64 = 60.0;
const SIZE: f64 = 20.0;
const RADIUS: f64 = 0.5;

/// Case `seed` of the looping worlds with `n` discs.
#[must_use]
pub fn looping_scenario(n: usize, seed: u64) -> Scenario {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1000 + n as u64);
    let start = DVec2::new(1.5, SIZE / 2.0);
    let goal = DVec2::new(SIZE - 1.5, SIZE / 2.0);
    let point = |rng: &mut ChaCha8Rng| {
        DVec2::new(
            rng.gen_range(2.0..SIZE - 2.0),
            rng.gen_range(2.0..SIZE - 2.0),
        )
    };
    let mut obstacles = Vec::new();
    let mut trajectories = Vec::new();
    for _ in 0..n {
        let mut first = point(&mut rng);
        while (first - start).length() < 2.0 + RADIUS || (first - goal).length() < 2.0 + RADIUS {
            first = point(&mut rng);
        }
        let speed = rng.gen_range(0.5..2.0);
        let stops = rng.gen_range(3..=5);
        let mut keyframes = vec![(0.0, first)];
        let mut at = first;
        let mut t = 0.0;
        for k in 0..stops {
            let next = if k + 1 == stops {
                first
            } else {
                point(&mut rng)
            };
            t += ((next - at).length() / speed).max(0.1);
            keyframes.push((t, next));
            at = next;
        }
        obstacles.push(Obstacle::disc(first, RADIUS));
        trajectories.push(Some(Trajectory {
            keyframes,
            looped: true,
        }));
    }
    let params = crate::params::Params {
        robot_radius: 0.27,
        robot_speed: 1.0,
        goal_tolerance: 0.5,
        rho0: 1.0,
        step_min: 0.05,
        step_max: 0.1,
        step_fixed: 0.1,
        subgoal_distance: 1.5,
        max_iterations: 4000,
        ..Default::default()
    };
    Scenario {
        name: format!("looping world, {n} discs, case {seed}"),
        description: format!(
            "Ours, in the style of DynaBARN (Nair et al. 2022): {n} discs of 0.5 m loop through seeded waypoints at 0.5-2 m/s in a 20 x 20 m arena; the vehicle (0.27 m, 1 m/s) crosses from (1.5, 10) to (18.5, 10)."
        ),
        trajectories,
        params,
        ..Scenario::still([0.0, 0.0, SIZE, SIZE], start, goal, obstacles)
    }
}

/// The sweep: table `looping` and the success rates per planner for a figure.
///
/// # Errors
/// If a case cannot be planned (a bug: the cases are valid by construction).
pub fn run(
    cases: usize,
    seed: u64,
    discs: &[usize],
    opts: RunOptions,
) -> Result<(Table, Vec<Series>), String> {
    let (rows, series) = sweep_cases(
        "looping",
        discs,
        cases,
        seed,
        TIME_LIMIT,
        opts,
        looping_scenario,
    )?;
    let table = Table {
        name: "looping".into(),
        title: format!(
            "Ours: looping keyframe worlds in the style of DynaBARN (N discs of 0.5 m looping at 0.5-2 m/s in a 20 x 20 m arena; vehicle 0.27 m at 1 m/s, 60 s limit), {cases} seeded cases per N (seeds {seed}..{}); strict success = reached, never touching a disc at any instant; a straight crossing takes 17 s",
            seed + cases as u64
        ),
        columns: case_columns(("discs", "Discs")),
        rows,
    };
    Ok((table, series))
}
