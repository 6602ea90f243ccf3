//! Ours: obstacles on keyframed trajectories — the file format, the motion they
//! describe, their validation, and the time-aware planners among them.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::distance_point_circle;
use apf::planners::{run, Planner};
use apf::world::Motion;
use apf::Scenario;
use glam::DVec2;

const PATROL: &str = r#"{"name": "patrol", "bounds": [0, 0, 20, 20], "start": [2, 10], "goal": [18, 10],
  "params": {"robot_radius": 0.3, "robot_speed": 1.0},
  "obstacles": [
    {"center": [10, 4], "radius": 0.8,
     "trajectory": {"keyframes": [[0, 10, 4], [4, 10, 16], [8, 10, 4]], "loop": true}},
    {"center": [14, 16], "radius": 0.5,
     "trajectory": {"keyframes": [[0, 14, 16], [6, 14, 4]]}},
    {"center": [6, 13], "radius": 0.6}
  ]}"#;

fn scene(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap_or_else(|e| panic!("scene must load: {e}"))
}

#[test]
fn keyframes_are_linear_between_loop_with_their_period_and_otherwise_stop_at_the_end() {
    let s = scene(PATROL);
    let m = Motion::of(&s);
    let b = s.bounds_rect();
    let at = |i: usize, t: f64| m.state(i, &s.obstacles[i], &b, t);
    assert_eq!(
        at(0, 0.0).0,
        DVec2::new(10.0, 4.0),
        "the first keyframe at t = 0"
    );
    assert_eq!(
        at(0, 2.0).0,
        DVec2::new(10.0, 10.0),
        "halfway between keyframes"
    );
    assert_eq!(
        at(0, 2.0).1,
        DVec2::new(0.0, 3.0),
        "velocity of the segment: 12 m in 4 s"
    );
    assert_eq!(at(0, 6.0).0, DVec2::new(10.0, 10.0), "on the way back");
    assert_eq!(at(0, 10.0).0, at(0, 2.0).0, "looped: period 8 s");
    // Not looped: stays at the last keyframe, at rest.
    assert_eq!(at(1, 3.0).0, DVec2::new(14.0, 10.0));
    assert_eq!(at(1, 60.0).0, DVec2::new(14.0, 4.0));
    assert_eq!(at(1, 60.0).1, DVec2::ZERO);
    // A disc without trajectory stands still.
    assert_eq!(at(2, 5.0), (DVec2::new(6.0, 13.0), DVec2::ZERO));
    assert!(s.moving());
}

#[test]
fn the_file_format_round_trips_trajectories() {
    let s = scene(PATROL);
    let again = scene(&s.to_json());
    assert_eq!(s, again, "written and read back, the scene is the same");
    assert!(s.to_json().contains("\"loop\":true") || s.to_json().contains("\"loop\": true"));
}

#[test]
fn bad_trajectories_get_specific_errors() {
    let cases = [
        (r#"{"keyframes": []}"#, "keyframes: empty"),
        (
            r#"{"keyframes": [[1, 5, 5], [2, 6, 6]]}"#,
            "first keyframe's time must be 0",
        ),
        (
            r#"{"keyframes": [[0, 4, 5], [2, 6, 6]]}"#,
            "must be the obstacle's center",
        ),
        (
            r#"{"keyframes": [[0, 5, 5], [2, 6, 6], [2, 7, 7]]}"#,
            "times must ascend",
        ),
        (
            r#"{"keyframes": [[0, 5, 5]], "loop": true}"#,
            "looped trajectory needs a last keyframe",
        ),
        (
            r#"{"keyframes": [[0, 5, 5], [1e-9, 1e9, 5]]}"#,
            "exceeds the limit",
        ),
        (
            r#"{"keyframes": [[0, 5, 5], [2, 6, 6]], "repeat": true}"#,
            "unknown field",
        ),
    ];
    for (traj, expected) in cases {
        let json = format!(
            r#"{{"bounds": [0, 0, 10, 10], "start": [1, 1], "goal": [9, 9],
                "obstacles": [{{"center": [5, 5], "radius": 1, "trajectory": {traj}}}]}}"#
        );
        let err = Scenario::from_json(&json)
            .and_then(|s| s.validate().map(|()| s))
            .expect_err(&format!("{traj} must be refused"))
            .to_string();
        assert!(
            err.contains(expected),
            "{traj}: expected '{expected}' in: {err}"
        );
    }
    let both = r#"{"bounds": [0, 0, 10, 10], "start": [1, 1], "goal": [9, 9],
        "obstacles": [{"center": [5, 5], "radius": 1, "velocity": [1, 0],
                       "trajectory": {"keyframes": [[0, 5, 5], [2, 6, 6]]}}]}"#;
    let err = Scenario::from_json(both)
        .and_then(|s| s.validate().map(|()| s))
        .unwrap_err()
        .to_string();
    assert!(err.contains("either a velocity or a trajectory"), "{err}");
}

#[test]
fn robust_and_guided_cross_a_patrol_without_touching_it() {
    let s = scene(PATROL);
    let m = Motion::of(&s);
    let b = s.bounds_rect();
    for p in [Planner::Robust, Planner::Guided, Planner::Traditional] {
        let r = run(&s, p, None, 0).unwrap().result;
        assert_eq!(
            r.times.len(),
            r.path.len(),
            "{}: one time per point",
            p.name()
        );
        if p == Planner::Traditional && !r.metrics.strict_success {
            continue;
        }
        assert!(
            r.metrics.strict_success,
            "{}: strict success expected, got {:?}",
            p.name(),
            r.outcome
        );
        for k in 1..r.path.len() {
            for j in 0..10 {
                let f = j as f64 / 10.0;
                let t = r.times[k - 1] + (r.times[k] - r.times[k - 1]) * f;
                let q = r.path[k - 1].lerp(r.path[k], f);
                for o in m.discs_at(&s.obstacles, &b, t) {
                    assert!(
                        distance_point_circle(q, &o) > s.params.robot_radius,
                        "{}: touched the disc at {} at t = {t}",
                        p.name(),
                        o.center
                    );
                }
            }
        }
    }
}
