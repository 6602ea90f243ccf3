//! The exported JavaScript API, exercised under `wasm-pack test --node`.
#![cfg(target_family = "wasm")]

mod common;

use apf::wasm::{validate_scenario, World};
use common::{assert_matches_golden, scenario, GOLDEN, SCENARIOS};
use glam::DVec2;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test as test;

fn json(v: &JsValue) -> serde_json::Value {
    let text: String = js_sys::JSON::stringify(v).unwrap().into();
    serde_json::from_str(&text).unwrap()
}

fn point(v: &serde_json::Value) -> (f64, f64) {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

fn message(e: wasm_bindgen::JsError) -> String {
    let v: JsValue = e.into();
    js_sys::Error::from(v).message().into()
}

type Edit = Box<dyn Fn(&mut World) -> Result<(), wasm_bindgen::JsError>>;

fn world(name: &str) -> World {
    let text = SCENARIOS.iter().find(|(n, _)| *n == name).unwrap().1;
    World::new(JsValue::from_str(text)).unwrap()
}

#[test]
fn world_accepts_objects_and_json_text() {
    let text = SCENARIOS[0].1;
    let obj = js_sys::JSON::parse(text).unwrap();
    let a = World::new(obj).unwrap();
    let b = World::new(JsValue::from_str(text)).unwrap();
    assert_eq!(a.scenario_json(), b.scenario_json());
    assert_eq!(a.obstacle_count(), 5);
}

#[test]
fn every_scenario_matches_the_native_golden_results() {
    for (name, _) in GOLDEN {
        let mut w = world(name);
        w.set_improvements(false, false, false);
        assert_matches_golden(name, "traditional", &json(&w.plan().unwrap()));
        w.set_improvements(true, true, true);
        let improved = json(&w.plan().unwrap());
        assert_matches_golden(name, "improved", &improved);
        let flat = w.path_array().to_vec();
        let path = improved["path"].as_array().unwrap();
        assert_eq!(
            flat.len(),
            2 * path.len(),
            "{name}: Float64Array has x,y per point"
        );
        assert_eq!(flat[0], path[0][0].as_f64().unwrap());
        let rrt = json(&w.plan_rrt(0.0, None).unwrap());
        assert_matches_golden(name, "rrt_seed0", &rrt["result"]);
    }
}

#[test]
fn plan_has_the_cli_json_shape() {
    let mut w = world("s3_u_trap");
    let r = json(&w.plan().unwrap());
    for key in [
        "planner",
        "improvements",
        "outcome",
        "path",
        "steps",
        "events",
        "metrics",
    ] {
        assert!(r.get(key).is_some(), "missing {key}");
    }
    assert_eq!(r["planner"], "improved");
    assert!(r["metrics"]["min_clearance"].is_number());
    let empty = World::new(JsValue::from_str(
        r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9]}"#,
    ))
    .unwrap()
    .plan()
    .unwrap();
    assert!(
        json(&empty)["metrics"]["min_clearance"].is_null(),
        "None is null, not undefined"
    );
}

#[test]
fn packed_results_carry_the_same_plan_as_typed_arrays() {
    for (name, _) in SCENARIOS {
        let mut w = world(name);
        for on in [false, true] {
            w.set_improvements(on, on, on);
            let full = json(&w.plan().unwrap());
            let p = w.plan_packed().unwrap();
            let path =
                js_sys::Float64Array::from(js_sys::Reflect::get(&p, &"path".into()).unwrap());
            let steps =
                js_sys::Float64Array::from(js_sys::Reflect::get(&p, &"steps".into()).unwrap());
            // Bit for bit the plan's own arrays (the JSON text of `full` rounds the last digit).
            assert_eq!(
                path.to_vec(),
                w.path_array().to_vec(),
                "{name} on={on}: packed path"
            );
            assert_eq!(
                steps.to_vec(),
                w.steps_array().to_vec(),
                "{name} on={on}: packed steps"
            );
            assert_eq!(
                path.length() as usize,
                2 * full["path"].as_array().unwrap().len()
            );
            // Everything else is the same structured value (path and steps aside).
            let mut head = json(&p);
            let mut full = full;
            // Each call replans, so only the wall-clock time may differ.
            head["metrics"]["time_ms"] = 0.into();
            full["metrics"]["time_ms"] = 0.into();
            for key in ["planner", "improvements", "outcome", "events", "metrics"] {
                assert_eq!(head[key], full[key], "{name} on={on}: key {key}");
            }
        }
        let a = json(&w.plan_with("robust".into(), None).unwrap());
        let b = w.plan_with_packed("robust".into(), None).unwrap();
        assert_eq!(json(&b)["outcome"], a["outcome"], "{name}: planWithPacked");
        let rrt = w.plan_rrt(3.0, Some(true)).unwrap();
        let result = js_sys::Reflect::get(&rrt, &"result".into()).unwrap();
        assert!(
            js_sys::Reflect::get(&result, &"path".into())
                .unwrap()
                .is_instance_of::<js_sys::Float64Array>(),
            "{name}: planRrt(seed, true) packs its path"
        );
    }
}

#[test]
fn field_image_potentials_equal_the_point_wise_field() {
    use apf::field::{potential, FieldKind};
    use apf::spatial::ObstacleSet;
    let mut w = world("s5_complex");
    let s = scenario("s5_complex");
    let set = ObstacleSet::new(&s.obstacles, s.params.rho0);
    let b = s.bounds_rect();
    for (field, kind) in [
        ("traditional", FieldKind::Traditional),
        ("improved", FieldKind::Improved),
        ("bounded", FieldKind::Bounded),
    ] {
        let (nx, ny) = (97, 64);
        let img = w.field_image(nx, ny, field.into(), 0, None, None).unwrap();
        assert_eq!(img.rgba().length() as usize, nx * ny * 4);
        let u = w.field_potential().to_vec();
        assert_eq!(u.len(), nx * ny);
        for (cell, &got) in u.iter().enumerate().step_by(37) {
            let (i, j) = (cell % nx, cell / nx);
            let q = DVec2::new(
                b.min.x + (i as f64 + 0.5) * b.size().x / nx as f64,
                b.max.y - (j as f64 + 0.5) * b.size().y / ny as f64,
            );
            let want = potential(q, s.goal, &set, &s.params, kind);
            assert!(
                (got - want).abs() <= 1e-11 * (1.0 + want.abs()),
                "{field} cell ({i}, {j}): wasm raster {got}, point-wise {want}"
            );
        }
    }
    assert!(
        w.contours(40, 40, "improved".into(), 8, None, None)
            .unwrap()
            .length()
            > 0
    );
    assert!(message(
        w.contours(40, 40, "improved".into(), 65, None, None)
            .unwrap_err()
    )
    .contains("at most 64"));
    assert!(message(
        w.field_image(0, 40, "improved".into(), 0, None, None)
            .err()
            .expect("0 columns")
    )
    .contains("between 1 and"));
}

#[test]
fn toggling_an_improvement_changes_the_next_plan() {
    let mut w = world("s6_symmetric");
    w.set_improvements(false, false, false);
    assert_eq!(json(&w.plan().unwrap())["outcome"], "max_iterations");
    w.set_improvements(false, true, false);
    assert_eq!(json(&w.plan().unwrap())["outcome"], "reached");
}

#[test]
fn moving_an_obstacle_changes_the_next_plan() {
    let mut w = world("s6_symmetric");
    w.set_improvements(false, false, false);
    let before = json(&w.plan().unwrap());
    // Pull the central obstacle off the axis: the symmetric trap is gone.
    w.move_obstacle(0, 14.0, 12.0).unwrap();
    let after = json(&w.plan().unwrap());
    assert_ne!(before["path"], after["path"]);
    let scene = json(&w.scenario().unwrap());
    assert_eq!(point(&scene["obstacles"][0]["center"]), (14.0, 12.0));
    w.set_goal(10.0, 18.0).unwrap();
    assert_eq!(point(&json(&w.scenario().unwrap())["goal"]), (10.0, 18.0));
    let i = w.add_obstacle(3.0, 3.0, 0.5).unwrap();
    assert_eq!(i, 5);
    w.resize_obstacle(5, 0.8).unwrap();
    w.remove_obstacle(5).unwrap();
    assert_eq!(w.obstacle_count(), 5);
}

#[test]
fn invalid_edits_throw_and_leave_the_scene_unchanged() {
    let mut w = world("s2_gnron");
    let before = w.scenario_json();
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|w| w.move_obstacle(0, f64::NAN, 1.0)),
            "obstacle centre.x must be a finite number",
        ),
        (
            Box::new(|w| w.resize_obstacle(1, -1.0)),
            "obstacles[1].radius must be >= 0",
        ),
        (
            Box::new(|w| w.move_obstacle(99, 1.0, 1.0)),
            "obstacle index 99 is out of range",
        ),
        (
            Box::new(|w| w.remove_obstacle(4)),
            "obstacle index 4 is out of range",
        ),
        (
            Box::new(|w| w.move_obstacle(0, 15.0, 15.2)),
            "goal (15, 15) lies inside obstacles[0]",
        ),
        (Box::new(|w| w.set_start(-3.0, 1.0)), "outside the bounds"),
        (
            Box::new(|w| w.set_param("k_att".into(), -1.0)),
            "parameter k_att = -1",
        ),
        (
            Box::new(|w| w.set_param("warp".into(), 1.0)),
            "unknown parameter `warp`",
        ),
        (
            Box::new(|w| w.add_obstacle(2.0, 2.0, 1.0).map(|_| ())),
            "start (2, 2) lies inside",
        ),
    ];
    for (edit, needle) in cases {
        let msg = message(edit(&mut w).expect_err(needle));
        assert!(msg.contains(needle), "expected `{needle}` in `{msg}`");
        assert_eq!(
            w.scenario_json(),
            before,
            "scene unchanged after `{needle}`"
        );
    }
}

#[test]
fn bad_scenarios_throw_with_the_cli_messages() {
    let msg = |v: JsValue| {
        let shown = format!("{v:?}");
        message(
            World::new(v)
                .err()
                .unwrap_or_else(|| panic!("{shown} must throw")),
        )
    };
    assert!(msg(JsValue::from_str("{oops")).contains("invalid scenario JSON"));
    assert!(msg(JsValue::UNDEFINED).contains("expected a scenario"));
    let nan = js_sys::JSON::parse(r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9]}"#).unwrap();
    js_sys::Reflect::set(
        &nan,
        &"start".into(),
        &js_sys::Array::of2(&f64::NAN.into(), &1.0.into()),
    )
    .unwrap();
    assert!(msg(nan).contains("start[0] must be a finite number, got NaN"));
    let extra =
        js_sys::JSON::parse(r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"x":1}"#).unwrap();
    assert!(msg(extra).contains("unknown field `x`"));
    let problems = validate_scenario(JsValue::from_str(
        r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[{"center":[5,5],"radius":-2}],"params":{"rho0":0}}"#,
    ));
    assert_eq!(problems.len(), 2, "{problems:?}");
    assert_eq!(problems[0], "obstacles[0].radius must be >= 0, got -2");
    assert!(validate_scenario(JsValue::from_str(SCENARIOS[2].1)).is_empty());
}

#[test]
fn field_sampling_covers_grid_sizes_and_matches_the_core_force() {
    let mut w = world("s5_complex");
    let s = scenario("s5_complex");
    let set = apf::spatial::ObstacleSet::new(&s.obstacles, s.params.rho0);
    for (nx, ny) in [(1, 1), (2, 3), (17, 9), (64, 64), (512, 512)] {
        for field in ["traditional", "improved"] {
            let f = w.sample_field(nx, ny, field.into(), None, None).unwrap();
            let pot = f.potential().to_vec();
            let force = f.force().to_vec();
            assert_eq!(pot.len(), nx * ny);
            assert_eq!(force.len(), 2 * nx * ny);
            assert!(
                pot.iter().chain(&force).all(|v| v.is_finite()),
                "{nx}x{ny} {field}: finite"
            );
            let kind = if field == "improved" {
                apf::FieldKind::Improved
            } else {
                apf::FieldKind::Traditional
            };
            let b = s.bounds_rect();
            for &(i, j) in &[(0usize, 0usize), (nx / 2, ny / 2), (nx - 1, ny - 1)] {
                let q = DVec2::new(
                    b.min.x + (i as f64 + 0.5) * 30.0 / nx as f64,
                    b.max.y - (j as f64 + 0.5) * 30.0 / ny as f64,
                );
                let core = apf::field::resultant_force(q, s.goal, &set, &s.params, kind);
                let k = j * nx + i;
                // The grid sums per obstacle in another order than the point-wise force.
                for (got, want) in [(force[2 * k], core.x), (force[2 * k + 1], core.y)] {
                    assert!(
                        (got - want).abs() <= 1e-11 * (1.0 + want.abs()),
                        "{field} at {q}: grid {got}, core {want}"
                    );
                }
            }
        }
    }
    assert!(w.sample_field(0, 5, "improved".into(), None, None).is_err());
    assert!(w.sample_field(5, 5, "magnetic".into(), None, None).is_err());
    let img = w
        .field_image(32, 16, "improved".into(), 6, Some(5.0), Some(5.0))
        .unwrap();
    assert_eq!(img.rgba().length(), 32 * 16 * 4);
    assert!(img.max() > img.min());
    assert!(img.contours().length() > 0);
}

#[test]
fn force_breakdown_has_both_improved_parts() {
    let w = world("s2_gnron");
    let b = json(
        &w.force_at(14.0, 14.5, "improved".into(), None, None)
            .unwrap(),
    );
    for key in ["attractive", "repulsive", "rep1", "rep2", "total"] {
        assert!(b[key].is_array(), "missing {key}: {b}");
    }
    let r = b["repulsive"][0].as_f64().unwrap();
    let sum = b["rep1"][0].as_f64().unwrap() + b["rep2"][0].as_f64().unwrap();
    assert!((r - sum).abs() < 1e-9, "rep1 + rep2 = repulsive");
    let at_goal = json(
        &w.force_at(15.0, 15.0, "improved".into(), None, None)
            .unwrap(),
    );
    assert_eq!(
        point(&at_goal["total"]),
        (0.0, 0.0),
        "Theorem 1 through the API"
    );
    assert!(w
        .force_at(f64::NAN, 1.0, "improved".into(), None, None)
        .is_err());
}

#[test]
fn the_chart_profile_follows_the_path_and_rejects_odd_input() {
    let w = world("s2_gnron");
    let path = [1.0, 1.0, 14.0, 14.5, 15.0, 15.0];
    let p = w.profile(&path, "improved".into(), &[]).unwrap().to_vec();
    assert_eq!(p.len(), 6, "U and |F| per point: {p:?}");
    let at = json(
        &w.force_at(14.0, 14.5, "improved".into(), None, None)
            .unwrap(),
    );
    let (fx, fy) = point(&at["total"]);
    assert!(
        (p[3] - fx.hypot(fy)).abs() < 1e-9,
        "|F| as forceAt gives it"
    );
    assert_eq!(p[5], 0.0, "no force at the goal (Theorem 1)");
    assert!(
        w.profile(&[1.0, 2.0, 3.0], "improved".into(), &[]).is_err(),
        "odd length"
    );
    assert!(
        w.profile(&[f64::NAN, 2.0], "improved".into(), &[]).is_err(),
        "NaN point"
    );
    assert!(
        w.profile(&path, "no-such-field".into(), &[]).is_err(),
        "unknown field"
    );
}

#[test]
fn rrt_returns_its_tree_and_rejects_bad_seeds() {
    let w = world("s1_open");
    let v = w.plan_rrt(5.0, None).unwrap();
    let tree = js_sys::Reflect::get(&v, &"tree".into()).unwrap();
    let tree = js_sys::Float64Array::from(tree).to_vec();
    assert!(
        !tree.is_empty() && tree.len() % 4 == 0,
        "edges as x0,y0,x1,y1"
    );
    assert!(w.plan_rrt(-1.0, None).is_err());
    assert!(w.plan_rrt(0.5, None).is_err());
}

#[test]
fn hostile_input_through_the_api_gets_specific_errors() {
    let msg = |text: String| {
        let m = World::new(JsValue::from_str(&text)).err().map(message);
        m.unwrap_or_else(|| panic!("must throw for {}", &text[..text.len().min(80)]))
    };
    assert!(msg(String::new()).contains("the input is empty"));
    assert!(msg(r#"{"bounds":"x","start":[1,1],"goal":[9,9]}"#.into()).contains("invalid type"));
    assert!(
        msg(r#"{"bounds":[0,0,1e300,10],"start":[1,1],"goal":[9,9]}"#.into())
            .contains("beyond the supported magnitude")
    );
    assert!(
        msg(r#"{"bounds":[0,0,10,10],"start":[NaN,1],"goal":[9,9]}"#.into())
            .contains("invalid scenario JSON")
    );
    assert!(
        msg(r#"{"bounds":[0,0,0,0],"start":[0,0],"goal":[0,0]}"#.into()).contains("bounds must be")
    );
    let one = r#"{"center":[5,5],"radius":0.1}"#;
    let many = format!(
        r#"{{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[{}]}}"#,
        vec![one; 1_000_000].join(",")
    );
    assert!(msg(many).contains("obstacles: 1000000 exceeds the limit of 200000"));
    // Duplicates are allowed.
    let dups = format!(
        r#"{{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[{}]}}"#,
        [r#"{"center":[5,5.5],"radius":0.3}"#; 20].join(",")
    );
    let mut w = World::new(JsValue::from_str(&dups)).unwrap();
    assert!(json(&w.plan().unwrap())["path"].is_array());
    // Parameters beyond their limits are refused and change nothing.
    let before = w.scenario_json();
    for (name, v) in [
        ("max_iterations", 2e6),
        ("k_rep", 1e300),
        ("n", 11.0),
        ("rho0", f64::INFINITY),
    ] {
        assert!(w.set_param(name.into(), v).is_err(), "{name} = {v}");
    }
    assert_eq!(w.scenario_json(), before);
    assert!(
        w.sample_field(4096, 4096, "improved".into(), None, None)
            .is_err(),
        "grid above the limit"
    );
}

#[test]
fn plan_with_runs_every_registry_planner_and_keeps_the_worlds_toggles() {
    let w = world("s5_complex");
    let list = json(&apf::wasm::planners().unwrap());
    let names: Vec<&str> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "traditional",
            "improved",
            "rrt",
            "shortest",
            "spacetime",
            "robust",
            "guided"
        ]
    );
    for name in names {
        let r = json(&w.plan_with(name.into(), None).unwrap());
        assert!(
            r["metrics"]["shortest_length"].as_f64().unwrap() > 38.0,
            "{name}: every result carries the yardstick"
        );
        if name == "robust" || name == "guided" || name == "shortest" {
            assert_eq!(r["outcome"], "reached", "{name} reaches S5");
            assert_eq!(r["metrics"]["strict_success"], true, "{name}");
        }
    }
    assert!(message(w.plan_with("astar".into(), None).unwrap_err()).contains("unknown planner"));
    assert!(message(w.plan_with("rrt".into(), Some(-1.0)).unwrap_err()).contains("seed"));
    let rrt = json(&w.plan_rrt(0.0, None).unwrap());
    assert!(
        rrt["result"]["metrics"]["length_ratio"].as_f64().unwrap() > 1.0,
        "planRrt carries the yardstick too"
    );
    let sp = json(&w.shortest_path().unwrap());
    assert!(sp["length"].as_f64().unwrap() > 38.0);
    assert_eq!(w.yardstick(), sp["length"].as_f64());
}

#[test]
fn toggles_of_ours_switch_by_name_and_by_preset() {
    let mut w = world("s6_symmetric");
    w.set_toggles(JsValue::from_str("robust")).unwrap();
    let t = json(&w.improvements().unwrap());
    assert_eq!(t["tangent"], true);
    assert_eq!(t["follow"], true);
    let r = json(&w.plan().unwrap());
    assert_eq!(r["planner"], "robust");
    assert_eq!(r["outcome"], "reached");
    w.set_toggle("damping".into(), false).unwrap();
    assert_eq!(json(&w.plan().unwrap())["improvements"]["damping"], false);
    assert!(message(w.set_toggle("warp".into(), true).unwrap_err()).contains("unknown improvement"));
    assert!(message(w.set_toggles(JsValue::from_str("rrt")).unwrap_err()).contains("not an APF"));
    // The old three-argument call still means the paper's toggles only.
    w.set_improvements(true, true, true);
    let r = json(&w.plan().unwrap());
    assert_eq!(r["planner"], "improved");
    assert_matches_golden("s6_symmetric", "improved", &r);
    let info = json(&apf::wasm::toggle_info().unwrap());
    assert_eq!(info.as_array().unwrap().len(), 12);
    assert_eq!(info[0]["name"], "field");
    assert_eq!(info[0]["ours"], false);
    assert_eq!(info[3]["ours"], true);
}

/// Where a moving disc is at time t is the scene's business, not the vehicle's:
/// `obstaclesAt` gives the same positions (and the scene's radii) whatever `robot_radius` is.
#[test]
fn obstacles_at_does_not_depend_on_the_vehicle() {
    let mut w = World::new(JsValue::from_str(
        r#"{"bounds": [0, 0, 12, 10], "start": [1, 1], "goal": [1, 9],
            "obstacles": [{"center": [10, 5], "radius": 0.3, "velocity": [1, 0]}]}"#,
    ))
    .unwrap();
    let times = [0.0, 1.4, 1.7, 2.0, 5.5];
    let before: Vec<Vec<f64>> = times
        .iter()
        .map(|&t| w.obstacles_at(t).unwrap().to_vec())
        .collect();
    assert!(
        (before[2][0] - 11.7).abs() < 1e-9,
        "bounces at x = 11.7: {:?}",
        before[2]
    );
    assert!(
        (before[3][0] - 11.4).abs() < 1e-9,
        "back at 11.4 at 2 s: {:?}",
        before[3]
    );
    w.set_param("robot_radius".into(), 0.3).unwrap();
    for (t, want) in times.iter().zip(&before) {
        let got = w.obstacles_at(*t).unwrap().to_vec();
        assert_eq!(&got, want, "t = {t}: robot_radius 0.3 moved the disc");
    }
}

/// The heat map of a moving scene can be drawn at any moment (`setFieldTime`), with
/// the discs where they are then; a keyframed disc is placed by its keyframes.
#[test]
fn the_field_follows_moving_discs_to_the_time_asked() {
    let mut w = World::new(JsValue::from_str(
        r#"{"bounds": [0, 0, 10, 10], "start": [1, 1], "goal": [9, 9],
            "obstacles": [{"center": [2, 5], "radius": 0.5,
                           "trajectory": {"keyframes": [[0, 2, 5], [4, 8, 5]]}}]}"#,
    ))
    .unwrap();
    let at = |w: &mut World, t: f64| {
        w.set_field_time(t).unwrap();
        w.field_image(40, 40, "traditional".into(), 0, None, None)
            .unwrap();
        w.field_potential().to_vec()
    };
    let start = at(&mut w, 0.0);
    let later = at(&mut w, 4.0);
    assert_ne!(start, later, "the disc moved from x = 2 to x = 8");
    // Row of y = 5 (from the top: row 19 or 20 of 40): the peak moved right.
    let row = |p: &[f64]| -> usize {
        let r = &p[20 * 40..21 * 40];
        (0..40).max_by(|&a, &b| r[a].total_cmp(&r[b])).unwrap()
    };
    assert!(
        row(&start) < 12 && row(&later) > 28,
        "peak columns {} then {}",
        row(&start),
        row(&later)
    );
    assert_eq!(at(&mut w, 0.0), start, "back at t = 0, the field as edited");
    assert!(message(w.set_field_time(-1.0).unwrap_err()).contains("finite number >= 0"));
}

/// The page's RRT layer (`planRrt`) judges a path among moving discs where the discs are at
/// every instant, exactly as `planWith('rrt', seed)` and `apf plan --planner rrt` do (it
/// used to judge at t = 0 only and call a colliding S7 path a strict success).
#[test]
fn plan_rrt_is_judged_over_time_among_moving_discs() {
    for (name, text) in [
        ("s7_crossing", include_str!("../scenarios/s7_crossing.json")),
        ("s8_oncoming", include_str!("../scenarios/s8_oncoming.json")),
    ] {
        let w = World::new(JsValue::from_str(text)).unwrap();
        for seed in [0.0, 1.0, 2.0] {
            let layer = json(&w.plan_rrt(seed, None).unwrap())["result"].clone();
            let with = json(&w.plan_with("rrt".into(), Some(seed)).unwrap());
            for key in [
                "strict_success",
                "min_clearance",
                "segments_clear",
                "length",
            ] {
                assert_eq!(
                    layer["metrics"][key], with["metrics"][key],
                    "{name} seed {seed}: planRrt's {key} must equal planWith('rrt')'s"
                );
            }
            assert_eq!(layer["times"], with["times"], "{name}: the path's times");
        }
    }
    let w = World::new(JsValue::from_str(include_str!(
        "../scenarios/s7_crossing.json"
    )))
    .unwrap();
    let m = json(&w.plan_rrt(0.0, None).unwrap())["result"]["metrics"].clone();
    assert_eq!(
        m["strict_success"], false,
        "S7 seed 0: the RRT path is crossed by a moving disc (the CLI reports -0.046 m): {m}"
    );
    assert!(m["min_clearance"].as_f64().unwrap() < 0.0, "{m}");
}

/// Ours: the drawing tools' edits, `addShape` and `setShape`, validated as the file.
#[test]
fn shapes_are_added_and_reshaped_as_the_file_reads_them() {
    let mut w = world("s1_open");
    let obj = js_sys::JSON::parse(r#"{"box": {"center": [10, 15], "size": [2, 1], "yaw": 0.5}}"#)
        .unwrap();
    assert_eq!(w.add_shape(obj).unwrap(), 5, "the box is obstacle 6");
    let text = JsValue::from_str(r#"{"wall": {"from": [6, 8], "to": [9, 8], "thickness": 0.2}}"#);
    assert_eq!(w.add_shape(text).unwrap(), 6, "JSON text works too");
    let s = json(&w.scenario().unwrap());
    assert_eq!(
        s["obstacles"][5]["box"]["yaw"], 0.5,
        "the box as given: {}",
        s["obstacles"][5]
    );
    assert_eq!(
        s["obstacles"][6]["wall"]["to"][0], 9.0,
        "the wall as given: {}",
        s["obstacles"][6]
    );
    // Refused with a reason naming the entry, the scene unchanged.
    let before = w.scenario_json();
    for (entry, why) in [
        (
            r#"{"polygon": [[12, 2], [15, 5], [15, 2], [12, 5]]}"#,
            "cross",
        ),
        (r#"{"box": {"center": [1, 1], "size": [1, 1]}}"#, "start"),
        (r#"{"box": {"center": [5, 5], "size": [-1, 1]}}"#, "size"),
        (
            r#"{"wall": {"from": [5, 5], "to": [6, 5], "thickness": 0.2, "colour": 1}}"#,
            "unknown field",
        ),
        (
            r#"{"box": {"center": [5, 5], "size": [1, 1]}, "velocity": [1, 0]}"#,
            "velocity",
        ),
        ("[1, 2]", "obstacles[7]"),
    ] {
        let e = message(w.add_shape(JsValue::from_str(entry)).unwrap_err());
        assert!(
            e.contains(why),
            "{entry}: expected an error about {why}, got {e}"
        );
    }
    let nan = js_sys::JSON::parse(r#"{"box": {"center": [5, 5], "size": [1, 1]}}"#).unwrap();
    let b = js_sys::Reflect::get(&nan, &"box".into()).unwrap();
    let size = js_sys::Array::of2(&JsValue::from_f64(f64::NAN), &JsValue::from_f64(1.0));
    js_sys::Reflect::set(&b, &"size".into(), &size).unwrap();
    let e = message(w.add_shape(nan).unwrap_err());
    assert!(
        e.contains("obstacles[7]") && e.to_lowercase().contains("nan"),
        "a NaN size is named: {e}"
    );
    assert_eq!(
        w.scenario_json(),
        before,
        "no refused edit changed the scene"
    );
    // setShape: the box turned; a moving obstacle keeps its velocity.
    w.set_velocity(5, 0.5, 0.0).unwrap();
    let turned = JsValue::from_str(r#"{"box": {"center": [10, 15], "size": [2, 1], "yaw": 1.2}}"#);
    w.set_shape(5, turned).unwrap();
    let s = json(&w.scenario().unwrap());
    assert_eq!(s["obstacles"][5]["box"]["yaw"], 1.2);
    assert_eq!(
        s["obstacles"][5]["velocity"][0], 0.5,
        "the velocity stays: {}",
        s["obstacles"][5]
    );
    let e = message(
        w.set_shape(9, JsValue::from_str(r#"{"center": [3, 3], "radius": 1}"#))
            .unwrap_err(),
    );
    assert!(
        e.contains('9') || e.contains("10"),
        "an index beyond the scene is named: {e}"
    );
    assert!(w.plan().is_ok(), "the scene with shapes plans");
}

#[test]
fn a_malformed_object_says_where_it_sits() {
    let obj = js_sys::JSON::parse(
        r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[{"center":[5,5],"radius":1},{"center":[1,2,3],"radius":1}]}"#,
    )
    .unwrap();
    let msgs = validate_scenario(obj);
    assert!(
        msgs.iter().any(|m| m
            .contains("obstacles[1].center: expected a point [x, y] of 2 numbers")
            && !m.contains("Error: ")),
        "the wasm API names the field as the CLI does: {msgs:?}"
    );
}
