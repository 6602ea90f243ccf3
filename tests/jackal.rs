//! The Jackal preset and BARN as the challenge runs it: the score's two forms on
//! worked examples, time at the vehicle's own speed and turn rate, the preset's values and
//! errors, and `robust` / `guided` through the laser across a BARN gap.

#![cfg(not(target_family = "wasm"))]
use apf::experiments::barn::{score, score_2022};
use apf::geometry::Obstacle;
use apf::params::Params;
use apf::planners::{IndexedScene, Planner};
use apf::scenario::Scenario;
use apf::vehicle::apply_preset;
use glam::DVec2;

#[test]
fn the_score_is_the_challenges_in_both_forms() {
    // Reference path 10 m: opt = 10 / 2 m/s = 5 s.
    let cases = [
        // (travel s, since 2024, 2022-23)
        (8.0, 0.5, 0.25), // faster than 2 opt: both clipped at their ceilings
        (15.0, 5.0 / 15.0, 0.25), // between 2 opt and 4 opt
        (30.0, 5.0 / 30.0, 5.0 / 30.0),
        (50.0, 0.125, 0.125), // slower than 8 opt: the floor
    ];
    for (t, s24, s22) in cases {
        assert!(
            (score(true, t, 10.0) - s24).abs() < 1e-12,
            "t = {t}: expected {s24}, got {}",
            score(true, t, 10.0)
        );
        assert!(
            (score_2022(true, t, 10.0) - s22).abs() < 1e-12,
            "t = {t}: expected {s22}, got {}",
            score_2022(true, t, 10.0)
        );
    }
    assert_eq!(score(false, 8.0, 10.0), 0.0, "a failure scores 0");
    assert_eq!(score_2022(false, 8.0, 10.0), 0.0, "a failure scores 0");
}

#[test]
fn the_jackal_preset_is_the_challenges_robot() {
    let mut p = Params::default();
    apply_preset("jackal", &mut p).expect("the preset is valid");
    assert_eq!(p.robot_radius, 0.27);
    assert_eq!((p.lidar_beams, p.lidar_fov), (720, 270.0));
    assert_eq!((p.lidar_min_range, p.sensor_range), (0.1, 30.0));
    assert_eq!((p.lidar_noise, p.lidar_offset), (0.001, -0.065));
    assert_eq!(p.robot_speed, 2.0);
    assert!((p.max_turn_rate - std::f64::consts::PI).abs() < 1e-15);
    assert!(p.lidar_grid > 0.0, "the planners of ours build a grid");
    let err = apply_preset("roomba", &mut p).unwrap_err();
    assert!(
        err.contains("unknown vehicle `roomba`") && err.contains("jackal"),
        "the error names the preset and the choices: {err}"
    );
}

#[test]
fn params_set_together_do_not_depend_on_their_order() {
    let mut p = Params::default();
    // A LiDAR needs a finite range: set one by one in this order it fails...
    assert!(p.set("lidar_beams", 720.0).is_err());
    // ...set together it does not.
    p.set_many(&[("lidar_beams", 720.0), ("sensor_range", 30.0)])
        .expect("valid together");
    assert_eq!((p.lidar_beams, p.sensor_range), (720, 30.0));
    let before = p;
    let err = p
        .set_many(&[("lidar_fov", 400.0), ("lidar_grid", 0.05)])
        .unwrap_err()
        .to_string();
    assert!(err.contains("lidar_fov"), "names the bad one: {err}");
    assert_eq!(p, before, "a rejected batch changes nothing");
    for (name, v) in [
        ("lidar_grid", -1.0),
        ("lidar_grid", 0.001),
        ("max_turn_rate", f64::NAN),
        ("lidar_min_range", 31.0),
        ("lidar_offset", f64::INFINITY),
    ] {
        let e = p.set(name, v).unwrap_err().to_string();
        assert!(e.contains(name), "{name} = {v}: the error names it: {e}");
    }
}

fn open_scene(start_heading: Option<f64>) -> Scenario {
    let mut s = Scenario::from_json(
        r#"{"bounds":[0,0,10,10],"start":[2,5],"goal":[8,5],"obstacles":[{"center":[5,8.5],"radius":0.3}]}"#,
    )
    .unwrap();
    s.start_heading = start_heading;
    s
}

#[test]
fn turning_takes_time_at_the_turn_rate() {
    // Facing away from the goal (heading pi), the first step turns by pi: at pi rad/s that is
    // one second, far more than the step's drive.
    let mut s = open_scene(Some(std::f64::consts::PI));
    s.params.max_turn_rate = std::f64::consts::PI;
    s.params.robot_speed = 2.0;
    let ctx = IndexedScene::new(&s).unwrap();
    let r = ctx.run(Planner::Improved, None, 0).unwrap().result;
    assert_eq!(
        r.times.len(),
        r.path.len(),
        "a turn rate gives every point a time"
    );
    assert!(
        (r.times[1] - 1.0).abs() < 1e-9,
        "the first step's half-turn takes 1 s, took {}",
        r.times[1]
    );
    // Afterwards the path is straight: each step takes its length over the speed.
    for k in 2..r.path.len() {
        let dt = r.times[k] - r.times[k - 1];
        let want = (r.path[k] - r.path[k - 1]).length() / 2.0;
        assert!(
            dt >= want - 1e-12,
            "step {k}: {dt} s, the drive alone is {want} s"
        );
    }
    // Without the limit no time is kept for a static scene (the paper's runs are untouched).
    let plain = IndexedScene::new(&open_scene(Some(std::f64::consts::PI)))
        .unwrap()
        .run(Planner::Improved, None, 0)
        .unwrap()
        .result;
    assert!(plain.times.is_empty());
}

/// A wall of BARN cylinders (0.075 m, touching) across the map with one gap of 0.6 m, the
/// start below and the goal above: the Jackal must find the gap through its own laser.
fn gap_wall() -> Scenario {
    let r = 0.075;
    let mut obstacles = Vec::new();
    let gap = (1.7, 2.3);
    let mut x = r;
    while x < 4.5 {
        if x + r <= gap.0 || x - r >= gap.1 {
            obstacles.push(Obstacle::disc(DVec2::new(x, 5.0), r));
        }
        x += 2.0 * r;
    }
    let mut s = Scenario::from_json(
        r#"{"bounds":[0,0,4.5,10],"start":[3.5,2],"goal":[3.5,8],"obstacles":[]}"#,
    )
    .unwrap();
    s.obstacles = obstacles;
    s.params.goal_tolerance = 1.0;
    s.params.step_min = 0.02;
    s.params.step_max = 0.1;
    s.params.step_fixed = 0.05;
    s.params.rho0 = 0.6;
    s.params.max_iterations = 5000;
    s.params.sensing_radius = 3.0;
    s
}

#[test]
fn robust_and_guided_find_a_barn_gap_through_the_laser() {
    let base = gap_wall();
    // Held-out noise seeds (nothing was tuned on 7000-7004).
    for planner in [Planner::Robust, Planner::Guided] {
        for seed in 7000..7005 {
            let mut s = base.clone();
            apply_preset("jackal", &mut s.params).unwrap();
            s.params.lidar_seed = seed;
            let ctx = IndexedScene::new(&s).unwrap();
            let r = ctx.run(planner, None, 0).unwrap().result;
            assert!(
                r.metrics.strict_success,
                "{planner:?} seed {seed}: expected to pass the 0.6 m gap without contact, got {} \
                 (clearance {:?})",
                r.outcome.as_str(),
                r.metrics.min_clearance
            );
            let t = *r.times.last().expect("the vehicle keeps time");
            assert!(
                t < 100.0,
                "{planner:?} seed {seed}: within the challenge's limit, took {t} s"
            );
        }
    }
}

#[test]
fn the_grid_is_refused_among_moving_obstacles_and_the_view_shapes_either_lidar() {
    let mut s = open_scene(None);
    s.velocities = vec![DVec2::new(0.3, 0.0)];
    apply_preset("jackal", &mut s.params).unwrap();
    let ctx = IndexedScene::new(&s).unwrap();
    let err = ctx.run(Planner::Robust, None, 0).unwrap_err().to_string();
    assert!(
        err.contains("lidar_grid") && err.contains("stands still"),
        "the error says the grid needs a still scene and what to do: {err}"
    );
    // The fitted-disc LiDAR (lidar_grid 0) with a narrower view: a disc right behind the start
    // pushes the paper's planner when seen all round, not when the laser faces the goal.
    let mut behind = open_scene(None);
    behind.obstacles = vec![Obstacle::disc(DVec2::new(1.2, 5.6), 0.3)];
    behind.params.sensor_range = 4.0;
    behind.params.lidar_beams = 360;
    let first = |s: &Scenario| {
        let r = IndexedScene::new(s)
            .unwrap()
            .run(Planner::Traditional, None, 0)
            .unwrap()
            .result;
        r.path[1]
    };
    let all_round = first(&behind);
    behind.params.lidar_fov = 180.0;
    let ahead = first(&behind);
    assert!(
        (all_round - ahead).length() > 1e-6,
        "a 180-degree view must not see the disc behind: first steps {all_round} and {ahead}"
    );
}

#[test]
fn through_the_laser_robust_keeps_the_range_noise_off_a_cylinder() {
    // BARN world 171 with noise seed 5 (a training world): after a long search `robust`
    // came 0.4 mm inside a cylinder whose disc, fitted to noisy hits, sat that much inside
    // its surface while the margin near it gave way. The grid's discs are now grown by one
    // deviation of the range noise besides the footprint.
    let dir = apf::experiments::barn::default_dir();
    if !apf::experiments::barn::present(&dir) {
        eprintln!("SKIPPED: the BARN worlds are not at {}", dir.display());
        return;
    }
    let worlds = apf::experiments::barn::load(&dir, None).expect("the BARN worlds load");
    let w = worlds
        .iter()
        .find(|w| w.entry.world == 171)
        .expect("world 171");
    assert!(!w.entry.test, "world 171 is a training world");
    let run = apf::experiments::barn::VehicleRun::new("jackal", 10);
    let t = apf::experiments::barn::vehicle_trial(w, &run, Planner::Robust, 5).expect("runs");
    assert_eq!(
        t.verdict,
        apf::experiments::barn::Verdict::Success,
        "robust on BARN world 171, noise seed 5: expected to arrive untouched, got {:?}",
        t.verdict
    );
}
