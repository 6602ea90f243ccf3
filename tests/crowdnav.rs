//! Crowds that avoid each other (`apf::experiments::crowdnav`): an episode
//! is CrowdNav++'s circle crossing (the robot's trip, the humans' places, speeds and goal
//! changes), its humans never touch each other, it is reproducible from its seed, and the
//! table counts every run once (`apf crowdnav`: tests/cli.rs).

#![cfg(not(target_family = "wasm"))]
use apf::experiments::crowdnav::{self, episode, Setup, Verdict, ARENA, CIRCLE, DT, TIME_LIMIT};
use apf::experiments::{Cell, RunOptions};
use apf::planners::{IndexedScene, Planner};

#[test]
fn an_episode_is_the_circle_crossing_of_crowdnav_plus_plus() {
    for seed in 0..30 {
        for n in [5, 10, 20] {
            let s = episode(n, seed);
            assert_eq!(s.obstacles.len(), n, "seed {seed}: {n} humans placed");
            for p in [s.start, s.goal] {
                assert!(
                    p.x.abs() <= ARENA && p.y.abs() <= ARENA,
                    "seed {seed}: the robot's start and goal lie in the 12 m arena: {p}"
                );
            }
            assert!(
                (s.goal - s.start).length() >= 8.0,
                "seed {seed}: start and goal at least 8 m apart"
            );
            assert_eq!(s.params.sensor_range, 5.0, "a 5 m sensor");
            assert_eq!(s.params.robot_radius, 0.3);
            for (o, t) in s.obstacles.iter().zip(&s.trajectories) {
                let t = t.as_ref().expect("every human moves");
                assert_eq!(o.radius, 0.3, "humans of 0.3 m");
                assert_eq!(
                    t.keyframes.len(),
                    (TIME_LIMIT / DT) as usize + 1,
                    "one keyframe per 0.25 s over 50 s"
                );
                let r = t.keyframes[0].1.length();
                assert!(
                    (r - CIRCLE).abs() <= 0.75,
                    "seed {seed}: a human starts on the 8.49 m circle (noise at most 0.5 m per axis), at {r} m"
                );
                for w in t.keyframes.windows(2) {
                    let speed = (w[1].1 - w[0].1).length() / (w[1].0 - w[0].0);
                    assert!(
                        speed <= 1.0 + 1e-9,
                        "seed {seed}: a human walks at most 1 m/s, not {speed}"
                    );
                }
                assert!(
                    (o.center - s.start).length() >= 0.85 && (o.center - s.goal).length() >= 0.85,
                    "seed {seed}: no human starts within two radii and 0.25 m of the robot's start or goal"
                );
            }
        }
    }
}

#[test]
fn humans_never_touch_each_other() {
    for seed in 0..20 {
        let s = episode(20, seed);
        let tracks: Vec<_> = s.trajectories.iter().map(|t| t.as_ref().unwrap()).collect();
        // Between keyframes each human moves straight: the closest approach of every pair over
        // each 0.25 s step.
        let mut closest = f64::INFINITY;
        for k in 0..tracks[0].keyframes.len() - 1 {
            for i in 0..tracks.len() {
                for j in i + 1..tracks.len() {
                    let (a0, a1) = (tracks[i].keyframes[k].1, tracks[i].keyframes[k + 1].1);
                    let (b0, b1) = (tracks[j].keyframes[k].1, tracks[j].keyframes[k + 1].1);
                    let (p, v) = (b0 - a0, (b1 - b0) - (a1 - a0));
                    let u = if v.length_squared() > 0.0 {
                        (-p.dot(v) / v.length_squared()).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    closest = closest.min((p + v * u).length());
                }
            }
        }
        assert!(
            closest >= 0.6,
            "seed {seed}: ORCA with 0.16 m of safety space keeps humans of 0.3 m apart; closest centres {closest} m"
        );
    }
}

#[test]
fn an_episode_is_its_seed() {
    assert_eq!(episode(10, 7).to_json(), episode(10, 7).to_json());
    assert_ne!(episode(10, 7).to_json(), episode(10, 8).to_json());
    // A written episode reads back as the same scene (for `--export` and the page).
    let s = episode(5, 3);
    let back =
        apf::Scenario::from_json(&s.to_json()).expect("an exported episode is a valid scenario");
    assert_eq!(back.to_json(), s.to_json());
}

#[test]
fn robust_told_crosses_the_crowd_and_the_space_time_yardstick_too() {
    for seed in 1000..1005 {
        let s = episode(20, seed);
        let ctx = IndexedScene::new(&s).unwrap();
        for p in [Planner::Robust, Planner::Spacetime] {
            let t = crowdnav::trial(&ctx, p, seed).unwrap();
            assert_eq!(
                t.verdict,
                Verdict::Success,
                "seed {seed}: {} told reaches the goal",
                p.info().name
            );
            assert!(t.time.unwrap() <= TIME_LIMIT);
        }
    }
}

#[test]
fn the_table_counts_every_run_once() {
    let setup = Setup {
        humans: vec![5],
        episodes: 3,
        seed: 1000,
        noise: 0.01,
        told: vec![Planner::Robust, Planner::Traditional],
        seen: vec![Planner::Robust],
    };
    let (table, trials) = crowdnav::run(
        &setup,
        RunOptions {
            jobs: 1,
            progress: false,
        },
    )
    .unwrap();
    assert_eq!(trials.len(), 3, "one job per episode");
    assert!(
        trials.iter().all(|t| t.len() == 3),
        "two told runs and one through the laser per episode"
    );
    assert_eq!(table.rows.len(), 3, "one row per planner and sensing");
    let num = |c: &Cell| match c {
        Cell::Num(v, _) => *v,
        other => panic!("a number, not {other:?}"),
    };
    for row in &table.rows {
        assert_eq!(num(&row[3]), 3.0, "3 episodes per row");
        let total = num(&row[4]) + num(&row[6]) + num(&row[7]);
        assert!(
            (total - 1.0).abs() < 1e-9,
            "success, collision and timeout add up to 1: {row:?}"
        );
    }
    assert!(
        crowdnav::run(
            &Setup {
                noise: f64::NAN,
                ..setup.clone()
            },
            RunOptions::default()
        )
        .is_err(),
        "a NaN noise is refused"
    );
}
