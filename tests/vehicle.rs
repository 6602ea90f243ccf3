//! Ours: footprint, turning limit, sensing range, LiDAR and moving obstacles.
//! All defaults off: the paper's results are untouched (the golden suite checks the paths).

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::{distance_point_circle, Bounds};
use apf::planners::{run, IndexedScene, Planner};
use apf::random_field::{random_scenario, FieldSpec};
use apf::vehicle::{inflate, lidar_scan, obstacles_at, position_at};
use apf::{plan, Obstacle, Outcome, Params, Scenario, Toggles};
use common::scenario;
use glam::DVec2;

fn scene(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap_or_else(|e| panic!("scene must load: {e}"))
}

#[test]
fn vehicle_parameters_at_their_defaults_change_nothing() {
    let s = scenario("s3_u_trap");
    let mut explicit = s.clone();
    for (name, v) in [
        ("robot_radius", 0.0),
        ("min_turn_radius", 0.0),
        ("sensor_range", f64::INFINITY),
        ("lidar_beams", 0.0),
        ("lidar_noise", 0.0),
        ("robot_speed", 1.0),
    ] {
        explicit.params.set(name, v).unwrap();
    }
    assert_eq!(
        explicit.params,
        Params::default(),
        "the defaults are the defaults"
    );
    for imp in [Toggles::TRADITIONAL, Toggles::IMPROVED] {
        let a = plan(&s, imp).unwrap();
        let b = IndexedScene::new(&explicit)
            .unwrap()
            .run_toggles(imp)
            .unwrap();
        assert_eq!(a.path, b.path, "bit for bit the paper's path");
        assert!(a.times.is_empty(), "no times without motion");
    }
}

#[test]
fn the_turning_limit_bounds_curvature_on_random_scenes() {
    for seed in 0..24u64 {
        let mut s = random_scenario(&FieldSpec::default(), seed);
        let r = 0.5 + (seed % 5) as f64 * 0.5;
        s.params.min_turn_radius = r;
        s.start_heading = Some(seed as f64 * 0.7);
        for imp in [Toggles::TRADITIONAL, Toggles::IMPROVED] {
            let res = plan(&s, imp).unwrap();
            assert!(
                res.metrics.max_curvature <= 1.0 / r + 1e-9,
                "seed {seed}, R {r}: curvature {} above 1/R = {}",
                res.metrics.max_curvature,
                1.0 / r
            );
            // The first step already respects the start heading.
            if res.path.len() > 1 {
                let d = res.path[1] - res.path[0];
                let h = DVec2::from_angle(seed as f64 * 0.7);
                let turn = h.perp_dot(d).atan2(h.dot(d)).abs();
                assert!(
                    turn <= d.length() / r + 1e-9,
                    "seed {seed}: first turn {turn}"
                );
            }
        }
    }
    // Without the limit the paper's S3 path turns much harder.
    let free = plan(&scenario("s3_u_trap"), Toggles::IMPROVED).unwrap();
    assert!(
        free.metrics.max_curvature > 2.0,
        "{}",
        free.metrics.max_curvature
    );
}

#[test]
fn with_a_footprint_no_path_point_comes_within_the_radius_of_a_disc() {
    for seed in 0..24u64 {
        let mut s = random_scenario(&FieldSpec::default(), seed);
        s.params.robot_radius = 0.3;
        if s.validate().is_err() {
            continue; // start or goal too close to a disc for this vehicle
        }
        for p in [
            Planner::Traditional,
            Planner::Improved,
            Planner::Robust,
            Planner::Rrt,
        ] {
            let r = run(&s, p, None, 0).unwrap().result;
            let upto = if r.outcome == Outcome::Collision {
                r.path.len() - 1
            } else {
                r.path.len()
            };
            for q in &r.path[..upto] {
                for o in &s.obstacles {
                    assert!(
                        distance_point_circle(*q, o) >= 0.3 - 1e-9,
                        "seed {seed} {}: a point {q} comes within {} of a disc",
                        p.name(),
                        distance_point_circle(*q, o)
                    );
                }
            }
            if r.outcome != Outcome::Collision {
                let raw = r.path.iter().flat_map(|q| {
                    s.obstacles
                        .iter()
                        .map(move |o| distance_point_circle(*q, o))
                });
                let raw = raw.fold(f64::INFINITY, f64::min);
                let reported = r.metrics.min_clearance.unwrap();
                assert!(
                    (reported - (raw - 0.3)).abs() < 1e-9,
                    "clearance is the vehicle disc's: {reported} vs {}",
                    raw - 0.3
                );
            }
        }
    }
}

#[test]
fn a_start_too_close_for_the_footprint_is_a_specific_error() {
    let mut s = scenario("s1_open");
    s.params.robot_radius = 100.0;
    let err = s.validate().unwrap_err().to_string();
    assert!(
        err.contains("the vehicle (robot_radius 100 m) at the start"),
        "{err}"
    );
}

const MOVING: [&str; 3] = [
    include_str!("../scenarios/s7_crossing.json"),
    include_str!("../scenarios/s8_oncoming.json"),
    include_str!("../scenarios/s9_overtaking.json"),
];

#[test]
fn with_moving_obstacles_a_reached_run_never_touched_one() {
    let mut scenes: Vec<Scenario> = MOVING.iter().map(|t| scene(t)).collect();
    // And random fields whose discs all move.
    for seed in 0..12u64 {
        let mut s = random_scenario(&FieldSpec::default(), seed);
        s.velocities = (0..s.obstacles.len())
            .map(|i| DVec2::from_angle(i as f64 * 2.1 + seed as f64) * 0.6)
            .collect();
        scenes.push(s);
    }
    let mut reached = 0;
    for s in &scenes {
        for imp in [Toggles::TRADITIONAL, Toggles::IMPROVED] {
            let r = plan(s, imp).unwrap();
            assert_eq!(
                r.times.len(),
                r.path.len(),
                "{}: one time per point",
                s.name
            );
            for (k, w) in r.steps.iter().enumerate() {
                let dt = r.times[k + 1] - r.times[k];
                assert!(
                    (dt - w / s.params.robot_speed).abs() < 1e-12,
                    "a step takes its length / robot_speed"
                );
            }
            if r.outcome != Outcome::Reached {
                continue;
            }
            reached += 1;
            for (q, t) in r.path.iter().zip(&r.times) {
                for o in obstacles_at(&s.obstacles, &s.velocities, &s.bounds_rect(), *t) {
                    assert!(
                        distance_point_circle(*q, &o) > 0.0,
                        "{}: the vehicle at {q} touched a disc at t = {t}",
                        s.name
                    );
                }
            }
            assert!(r.metrics.min_clearance.unwrap() > 0.0);
        }
    }
    assert!(reached >= 6, "most moving scenes are reached ({reached})");
    // Ours: robust and guided are time-aware; in every one of these scenes they
    // reach the goal strictly, never touch a disc at any instant, and a wait is time passing
    // without distance.
    for s in &scenes {
        for p in [Planner::Robust, Planner::Guided] {
            let r = run(s, p, None, 0).unwrap().result;
            assert!(
                r.metrics.strict_success,
                "{} with {}: strict success expected, got {:?}",
                s.name,
                p.name(),
                r.outcome
            );
            assert_eq!(r.times.len(), r.path.len(), "one time per point");
            for (k, w) in r.steps.iter().enumerate() {
                let dt = r.times[k + 1] - r.times[k];
                if *w == 0.0 {
                    assert!(dt > 0.0, "a wait takes time");
                    assert_eq!(r.path[k], r.path[k + 1], "a wait goes nowhere");
                } else {
                    assert!((dt - w / s.params.robot_speed).abs() < 1e-12);
                }
            }
            // Against the true discs at 20 instants per step, not only at the path points.
            for k in 1..r.path.len() {
                for j in 0..20 {
                    let f = j as f64 / 20.0;
                    let t = r.times[k - 1] + (r.times[k] - r.times[k - 1]) * f;
                    let q = r.path[k - 1].lerp(r.path[k], f);
                    for o in obstacles_at(&s.obstacles, &s.velocities, &s.bounds_rect(), t) {
                        assert!(
                            distance_point_circle(q, &o) > s.params.robot_radius,
                            "{} with {}: touched a disc at t = {t}",
                            s.name,
                            p.name()
                        );
                    }
                }
            }
        }
    }
    // Among moving discs our planners take the LiDAR too: they track the discs from the scans
    // (`tests/tracking.rs`) and still never touch one.
    let mut lidar = scenes[0].clone();
    lidar.params.lidar_beams = 360;
    lidar.params.sensor_range = 5.0;
    for p in [Planner::Robust, Planner::Guided] {
        let r = run(&lidar, p, None, 0)
            .expect("a LiDAR among moving discs runs with ours")
            .result;
        assert!(
            r.metrics.min_clearance.is_some_and(|c| c > 0.0) && r.metrics.segments_clear,
            "{} on a LiDAR among moving discs keeps clear of every disc over time (clearance {:?})",
            p.name(),
            r.metrics.min_clearance
        );
    }
}

#[test]
fn a_static_global_plan_is_judged_against_the_moving_scene() {
    let s = scene(MOVING[1]); // the oncoming disc
    let r = run(&s, Planner::Rrt, None, 0).unwrap().result;
    assert_eq!(r.times.len(), r.path.len());
    assert!(
        !r.metrics.strict_success,
        "RRT plans at t = 0 and drives into the oncoming disc"
    );
    assert!(r.metrics.min_clearance.unwrap() < 0.0);
}

#[test]
fn discs_bounce_off_the_bounds_and_replay_in_closed_form() {
    let b = Bounds::from_array([0.0, 0.0, 10.0, 10.0]);
    let o = Obstacle::disc(DVec2::new(5.0, 5.0), 1.0);
    let v = DVec2::new(1.0, 0.5);
    assert_eq!(position_at(&o, v, &b, 0.0), o.center);
    for k in 0..200 {
        let p = position_at(&o, v, &b, k as f64 * 0.37);
        assert!(
            p.x >= 1.0 - 1e-9 && p.x <= 9.0 + 1e-9 && p.y >= 1.0 - 1e-9 && p.y <= 9.0 + 1e-9,
            "inside at step {k}: {p}"
        );
    }
    // Period: 2 * (10 - 2) / |v| on each axis; x after 16 s, y after 32 s.
    assert!((position_at(&o, v, &b, 32.0) - o.center).length() < 1e-9);
    assert!(
        (position_at(&o, v, &b, 4.0) - DVec2::new(9.0, 7.0)).length() < 1e-9,
        "at the wall"
    );
    assert!(
        (position_at(&o, v, &b, 5.0) - DVec2::new(8.0, 7.5)).length() < 1e-9,
        "bounced back"
    );
}

#[test]
fn a_sensing_range_never_uses_an_obstacle_it_could_not_see() {
    // A disc 2 m off the straight path: within rho0 (3 m), so an all-seeing planner bends
    // away from it; a 1.5 m sensor never sees it.
    let with = scene(
        r#"{"bounds": [0,0,20,10], "start": [1,5], "goal": [19,5],
        "obstacles": [{"center": [10, 7.5], "radius": 0.5}]}"#,
    );
    let without = scene(r#"{"bounds": [0,0,20,10], "start": [1,5], "goal": [19,5]}"#);
    let mut blind = with.clone();
    blind.params.sensor_range = 1.5;
    for imp in [Toggles::TRADITIONAL, Toggles::IMPROVED] {
        let seeing = plan(&with, imp).unwrap();
        let sensed = plan(&blind, imp).unwrap();
        let empty = plan(&without, imp).unwrap();
        assert_ne!(
            seeing.path, empty.path,
            "the far disc changes the all-seeing path"
        );
        assert_eq!(sensed.path, empty.path, "unseen, it changes nothing");
    }
    // Robust narrows its own sensing to the sensor range.
    let mut r = with.clone();
    r.params.sensor_range = 1.5;
    let a = run(&r, Planner::Robust, None, 0).unwrap().result;
    let b = run(&without, Planner::Robust, None, 0).unwrap().result;
    assert_eq!(
        a.path, b.path,
        "robust with a 1.5 m sensor ignores the disc too"
    );
}

#[test]
fn lidar_replays_exactly_and_its_noise_follows_the_seed() {
    let mut s = scenario("s5_complex");
    s.params.sensor_range = 5.0;
    s.params.lidar_beams = 120;
    s.params.lidar_noise = 0.05;
    s.params.lidar_seed = 7;
    let a = plan(&s, Toggles::IMPROVED).unwrap();
    let b = plan(&s, Toggles::IMPROVED).unwrap();
    assert_eq!(a.path, b.path, "same seed, same run");
    s.params.lidar_seed = 8;
    let c = plan(&s, Toggles::IMPROVED).unwrap();
    assert_ne!(a.path, c.path, "another seed, other noise");
    // A scan sees only within range, hits lie on (noisy) disc surfaces, and replays per step.
    let p = s.params;
    let o = s.obstacles[0].clone();
    let q = o.center + DVec2::new(0.0, o.radius + 1.0);
    let discs = inflate(&s.obstacles, 0.0);
    let hits = lidar_scan(q, &discs, &p, 3);
    assert_eq!(hits, lidar_scan(q, &discs, &p, 3));
    assert_ne!(
        hits,
        lidar_scan(q, &discs, &p, 4),
        "each scan has its own noise"
    );
    assert!(!hits.is_empty());
    for h in &hits {
        assert!((*h - q).length() <= 5.0 + 1e-9);
        let surface = discs
            .iter()
            .map(|o| distance_point_circle(*h, o).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(surface < 0.5, "a hit near a surface: {surface}");
    }
    let mut noiseless = p;
    noiseless.lidar_noise = 0.0;
    for h in lidar_scan(q, &discs, &noiseless, 0) {
        let surface = discs
            .iter()
            .map(|o| distance_point_circle(h, o).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            surface < 1e-9,
            "without noise a hit is on a surface ({surface})"
        );
    }
}

#[test]
fn bad_vehicle_inputs_get_specific_errors() {
    let base = r#"{"bounds": [0,0,20,20], "start": [1,1], "goal": [19,19],
        "obstacles": [{"center": [10,10], "radius": 1, "velocity": VEL}], "params": PARAMS}"#;
    let try_scene = |vel: &str, params: &str| {
        Scenario::from_json(&base.replace("VEL", vel).replace("PARAMS", params))
            .map(|_| ())
            .map_err(|e| e.to_string())
    };
    assert!(try_scene("[0.5, 0]", "{}").is_ok());
    for (vel, params, want) in [
        (
            "[0, 0]",
            r#"{"robot_radius": -1}"#,
            "parameter robot_radius = -1",
        ),
        (
            "[0, 0]",
            r#"{"robot_speed": 0}"#,
            "parameter robot_speed = 0",
        ),
        (
            "[0, 0]",
            r#"{"robot_speed": -2}"#,
            "parameter robot_speed = -2",
        ),
        (
            "[0, 0]",
            r#"{"min_turn_radius": 15}"#,
            "min_turn_radius 15 m: a turn of the vehicle needs a circle 30 m across",
        ),
        (
            "[0, 0]",
            r#"{"lidar_beams": 64}"#,
            "a LiDAR needs a finite sensor_range",
        ),
        (
            "[0, 0]",
            r#"{"sensor_range": 0}"#,
            "parameter sensor_range = 0",
        ),
        (
            "[0, 0]",
            r#"{"lidar_noise": -0.1}"#,
            "parameter lidar_noise = -0.1",
        ),
        (
            "[1e9, 0]",
            "{}",
            "obstacles[0].velocity: speed 1000000000 m/s exceeds the limit",
        ),
        ("[1, 2, 3]", "{}", "invalid scenario JSON"),
        ("\"fast\"", "{}", "invalid scenario JSON"),
    ] {
        let err = try_scene(vel, params).unwrap_err();
        assert!(
            err.contains(want),
            "{vel} {params}: expected `{want}`, got `{err}`"
        );
    }
    // Non-finite numbers cannot be written in JSON; through the API they are refused too.
    let mut s = scene(&base.replace("VEL", "[0.5, 0]").replace("PARAMS", "{}"));
    s.velocities[0] = DVec2::new(f64::NAN, 0.0);
    assert!(s
        .validate()
        .unwrap_err()
        .to_string()
        .contains("obstacles[0].velocity[0] must be a finite number"));
    s.velocities[0] = DVec2::new(0.5, 0.0);
    s.start_heading = Some(f64::INFINITY);
    assert!(s
        .validate()
        .unwrap_err()
        .to_string()
        .contains("start_heading must be a finite number"));
    let mut p = Params::default();
    assert!(p
        .set("lidar_beams", 2.5)
        .unwrap_err()
        .to_string()
        .contains("whole number"));
    assert!(
        p.set("sensor_range", f64::INFINITY).is_ok(),
        "infinity clears the range"
    );
}

#[test]
fn the_file_format_round_trips_velocities_and_the_heading() {
    let s = scene(MOVING[0]);
    assert!(s.moving());
    let back = Scenario::from_json(&s.to_json()).unwrap();
    assert_eq!(back, s);
    assert!(s.to_json().contains("\"velocity\""));
    let mut h = scenario("s1_open");
    assert!(
        !h.to_json().contains("velocity") && !h.to_json().contains("start_heading"),
        "a static scene's JSON is unchanged"
    );
    h.start_heading = Some(1.25);
    assert_eq!(
        Scenario::from_json(&h.to_json()).unwrap().start_heading,
        Some(1.25)
    );
}

/// A disc that bounces off the wall behind it: one disc of radius 0.3 m at (10, 5) moving at (1, 0) m/s in
/// [0, 0, 12, 10], the vehicle driving up the left of the map.
const BOUNCER: &str = r#"{"bounds": [0, 0, 12, 10], "start": [1, 1], "goal": [1, 9],
    "obstacles": [{"center": [10, 5], "radius": 0.3, "velocity": [1, 0]}]}"#;

#[test]
fn moving_discs_bounce_where_the_scene_says_whatever_the_vehicle() {
    let s = scene(BOUNCER);
    let b = s.bounds_rect();
    let o = s.obstacles[0].clone();
    let v = s.velocities[0];
    // The disc's centre turns at x = 12 - 0.3 = 11.7 (t = 1.7 s) and is back at 11.4 at 2 s.
    let at = |t: f64| position_at(&o, v, &b, t);
    assert!(
        (at(1.7).x - 11.7).abs() < 1e-9,
        "at the wall at 1.7 s: {}",
        at(1.7)
    );
    assert!(
        (at(2.0).x - 11.4).abs() < 1e-9,
        "back to 11.4 at 2 s: {}",
        at(2.0)
    );
    // The footprint grows the disc where it is, it does not move it.
    for r in [0.0, 0.3, 1.0] {
        let mut p = s.params;
        p.robot_radius = r;
        for t in [0.0, 1.4, 1.7, 2.0, 7.3] {
            let now = apf::vehicle::footprint_at(&s.obstacles, &s.velocities, &b, t, &p);
            assert!(
                (now[0].center - at(t)).length() == 0.0,
                "robot_radius {r}, t = {t}: the disc is at {} where the scene puts it at {}",
                now[0].center,
                at(t)
            );
            assert_eq!(now[0].radius, 0.3 + r, "grown by the footprint");
        }
    }
}

#[test]
fn the_judge_measures_the_vehicle_against_the_real_discs_over_time() {
    let mut s = scene(BOUNCER);
    // Send the vehicle across the disc's lane so the clearance is decided near the bounce.
    s.start = DVec2::new(11.0, 1.0);
    s.goal = DVec2::new(11.0, 9.0);
    for r in [0.0, 0.3] {
        s.params.robot_radius = r;
        for imp in [Toggles::TRADITIONAL, Toggles::IMPROVED] {
            let res = plan(&s, imp).unwrap();
            assert_eq!(res.times.len(), res.path.len());
            let own = res
                .path
                .iter()
                .zip(&res.times)
                .flat_map(|(q, t)| {
                    obstacles_at(&s.obstacles, &s.velocities, &s.bounds_rect(), *t)
                        .into_iter()
                        .map(move |o| distance_point_circle(*q, &o) - r)
                })
                .fold(f64::INFINITY, f64::min);
            let got = res.metrics.min_clearance.unwrap();
            assert!(
                got <= own + 1e-9,
                "robot_radius {r}, {}: reported clearance {got} m, but the real disc comes within {own} m of the vehicle's disc",
                imp.label()
            );
            if res.metrics.strict_success {
                assert!(
                    own > 0.0,
                    "robot_radius {r}: a strict success overlapped the real disc by {} m",
                    -own
                );
            }
        }
    }
}

#[test]
fn crowding_counts_one_when_touching_and_fades_with_the_gap() {
    use apf::planners::robust::dynamic::crowding;
    let r = 0.6;
    let touching = crowding(DVec2::new(r, 0.0), DVec2::ZERO, r);
    assert!(
        (touching - 1.0).abs() < 1e-12,
        "a disc touching throughout counts 1, got {touching}"
    );
    let at_scale = crowding(DVec2::new(r + 0.3, 0.0), DVec2::ZERO, r);
    assert!(
        (at_scale - (-1.0f64).exp()).abs() < 1e-12,
        "at a gap of 0.3 m throughout it counts 1/e, got {at_scale}"
    );
    let far = crowding(DVec2::new(r + 2.0, 0.0), DVec2::ZERO, r);
    assert!(far < 1e-15, "two metres off it counts nothing, got {far}");
    // Passing by: more than far away, less than alongside throughout.
    let passing = crowding(DVec2::new(1.5, r + 0.1), DVec2::new(-1.0, 0.0), r);
    let alongside = crowding(DVec2::new(0.0, r + 0.1), DVec2::ZERO, r);
    assert!(
        far < passing && passing < alongside,
        "a disc passing by counts between none and one alongside ({passing} against {alongside})"
    );
}

#[test]
fn robust_keeps_its_distance_from_a_person_passing_on_the_next_lane() {
    // A person of 0.3 m walks toward the vehicle on a lane whose straight pass leaves 12 cm
    // between the two bodies: no contact is foreseen, but the crowding cost (`crowd_weight`)
    // makes the vehicle give way; without it (the default) it keeps its line: 0.12 m.
    let s = scene(
        r#"{"name": "next lane", "bounds": [0, 0, 20, 20], "start": [2, 10], "goal": [18, 10],
            "obstacles": [{"center": [14, 10.72], "radius": 0.3, "velocity": [-1, 0]}],
            "params": {"robot_radius": 0.3, "robot_speed": 1.0, "crowd_weight": 3}}"#,
    );
    let mut off = s.clone();
    off.params.crowd_weight = 0.0;
    let straight = run(&off, Planner::Robust, None, 0).unwrap().result;
    let kept = straight.metrics.min_clearance.unwrap();
    assert!(
        (kept - 0.12).abs() < 0.01,
        "without the crowding cost the vehicle keeps its line, 0.12 m off: kept {kept:.3} m"
    );
    for planner in [Planner::Robust, Planner::Guided] {
        let r = run(&s, planner, None, 0).unwrap().result;
        assert_eq!(r.outcome, Outcome::Reached, "{planner:?} reaches the goal");
        let gap = r.metrics.min_clearance.unwrap();
        assert!(
            gap >= 0.3,
            "{planner:?} keeps at least 0.3 m between the bodies, kept {gap:.3} m"
        );
    }
}
