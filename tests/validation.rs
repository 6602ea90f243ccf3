//! Every validation error, with its message checked.

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::{Error, Params, Scenario};

const BASE: &str = r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],
    "obstacles":[{"center":[5,5],"radius":1}]}"#;

fn with(edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v: serde_json::Value = serde_json::from_str(BASE).unwrap();
    edit(&mut v);
    v.to_string()
}

#[track_caller]
fn rejects(text: &str, needle: &str) -> Error {
    let err = Scenario::from_json(text).expect_err("scenario must be rejected");
    let msg = err.to_string();
    assert!(
        msg.contains(needle),
        "expected the message to mention `{needle}`, got: {msg}"
    );
    err
}

#[test]
fn base_scenario_is_valid() {
    Scenario::from_json(BASE).expect("base scenario is valid");
}

#[test]
fn malformed_and_empty_json_are_rejected() {
    rejects("", "empty");
    rejects("{not json", "invalid scenario JSON");
    rejects("[1, 2]", "invalid scenario JSON");
    rejects(
        r#"{"bounds":[0,0,10,10],"start":[1,1]}"#,
        "missing field `goal`",
    );
    rejects(
        r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":"x"}"#,
        "invalid type",
    );
}

#[test]
fn unknown_keys_are_rejected_with_their_name() {
    rejects(
        &with(|v| v["colour"] = "red".into()),
        "unknown field `colour`",
    );
    rejects(
        &with(|v| v["params"] = serde_json::json!({"k_rpe": 3})),
        "unknown field `k_rpe`",
    );
    rejects(
        &with(|v| v["obstacles"][0]["r"] = 2.into()),
        "unknown field `r`",
    );
}

#[test]
fn non_finite_numbers_are_rejected_with_field_and_value() {
    // JSON has no NaN literal; such text is a parse error naming the position.
    rejects(
        r#"{"bounds":[0,0,10,10],"start":[NaN,1],"goal":[9,9]}"#,
        "invalid scenario JSON",
    );
    rejects(
        r#"{"bounds":[0,0,10,10],"start":[1e999,1],"goal":[9,9]}"#,
        "invalid scenario JSON",
    );
    // Through the typed API (as the wasm edge sees a JS NaN) the field is named.
    let mut s = Scenario::from_json(BASE).unwrap();
    s.start.x = f64::NAN;
    let msg = s.validate().unwrap_err().to_string();
    assert!(
        msg.contains("start[0] must be a finite number, got NaN"),
        "{msg}"
    );
    let mut s = Scenario::from_json(BASE).unwrap();
    s.obstacles[0].radius = f64::INFINITY;
    let msg = s.validate().unwrap_err().to_string();
    assert!(
        msg.contains("obstacles[0].radius must be a finite number, got inf"),
        "{msg}"
    );
}

#[test]
fn huge_coordinates_hit_the_documented_limit() {
    rejects(
        &with(|v| v["start"][0] = 1e300.into()),
        "start[0] = 1e300 is beyond the supported magnitude",
    );
}

#[test]
fn negative_radius_is_rejected() {
    rejects(
        &with(|v| v["obstacles"][0]["radius"] = (-0.5).into()),
        "obstacles[0].radius must be >= 0, got -0.5",
    );
}

#[test]
fn start_or_goal_outside_bounds_is_rejected() {
    rejects(
        &with(|v| v["start"][0] = (-1.0).into()),
        "start (-1, 1) lies outside the bounds [0, 0, 10, 10]",
    );
    rejects(
        &with(|v| v["goal"][1] = 11.into()),
        "goal (9, 11) lies outside the bounds",
    );
}

#[test]
fn start_or_goal_inside_an_obstacle_is_rejected() {
    rejects(
        &with(|v| v["start"] = serde_json::json!([5.5, 5])),
        "start (5.5, 5) lies inside obstacles[0] (centre (5, 5), radius 1)",
    );
    rejects(
        &with(|v| v["goal"] = serde_json::json!([4.2, 5])),
        "goal (4.2, 5) lies inside obstacles[0]",
    );
}

#[test]
fn goal_at_an_obstacle_centre_is_rejected() {
    rejects(
        &with(|v| v["obstacles"] = serde_json::json!([{"center": [9, 9], "radius": 0}])),
        "coincides with the centre of obstacles[0]",
    );
}

#[test]
fn degenerate_bounds_are_rejected() {
    rejects(
        &with(|v| v["bounds"] = serde_json::json!([0, 0, 0, 10])),
        "bounds must be [xmin, ymin, xmax, ymax]",
    );
    rejects(
        &with(|v| v["bounds"] = serde_json::json!([0, 0, 10])),
        "invalid scenario JSON",
    );
}

#[test]
fn bad_parameters_are_rejected_with_name_and_value() {
    let cases = [
        (
            serde_json::json!({"step_min": 0.6}),
            "step_min (0.6) must not exceed step_max (0.5)",
        ),
        (
            serde_json::json!({"k_att": 0}),
            "parameter k_att = 0: must be > 0",
        ),
        (
            serde_json::json!({"k_rep": -3}),
            "parameter k_rep = -3: must be > 0",
        ),
        (serde_json::json!({"rho0": 0}), "parameter rho0 = 0"),
        (
            serde_json::json!({"trap_window": 0}),
            "parameter trap_window = 0: must be between 1",
        ),
        (
            serde_json::json!({"max_iterations": 0}),
            "parameter max_iterations = 0",
        ),
        (serde_json::json!({"n": 0.5}), "parameter n = 0.5"),
        (
            serde_json::json!({"rrt_goal_bias": 1.5}),
            "parameter rrt_goal_bias = 1.5",
        ),
        (
            serde_json::json!({"goal_tolerance": -1}),
            "parameter goal_tolerance = -1",
        ),
        (
            serde_json::json!({"max_iterations": 1e12}),
            "invalid scenario JSON",
        ),
        (
            serde_json::json!({"max_iterations": 100000000}),
            "parameter max_iterations = 100000000",
        ),
    ];
    for (params, needle) in cases {
        rejects(&with(|v| v["params"] = params.clone()), needle);
    }
}

#[test]
fn every_problem_is_reported_at_once() {
    let text = with(|v| {
        v["obstacles"][0]["radius"] = (-1.0).into();
        v["params"] = serde_json::json!({"k_att": 0, "rho0": -1});
    });
    let err = rejects(&text, "radius must be >= 0");
    assert_eq!(err.problems().len(), 3, "three problems, got: {err}");
}

#[test]
fn setting_a_parameter_by_name_validates_and_keeps_old_values_on_error() {
    let mut p = Params::default();
    p.set("k_rep", 100.0).unwrap();
    assert_eq!(p.k_rep, 100.0);
    let before = p;
    assert!(p
        .set("k_att", f64::NAN)
        .unwrap_err()
        .to_string()
        .contains("k_att"));
    assert!(p
        .set("bogus", 1.0)
        .unwrap_err()
        .to_string()
        .contains("unknown parameter `bogus`"));
    assert!(p
        .set("trap_window", 2.5)
        .unwrap_err()
        .to_string()
        .contains("whole number"));
    assert!(p
        .set("step_min", 0.9)
        .unwrap_err()
        .to_string()
        .contains("must not exceed"));
    assert_eq!(p, before, "a rejected edit leaves the parameters unchanged");
}

#[test]
fn scenario_json_round_trips_with_only_overrides_written() {
    let text = with(|v| v["params"] = serde_json::json!({"k_rep": 100, "trap_window": 12}));
    let s = Scenario::from_json(&text).unwrap();
    let out = s.to_json();
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["params"],
        serde_json::json!({"k_rep": 100.0, "trap_window": 12})
    );
    assert_eq!(Scenario::from_json(&out).unwrap(), s, "round trip");
}

#[test]
fn a_scenario_file_round_trips_to_the_same_json() {
    for (name, text) in common::SCENARIOS {
        let s = Scenario::from_json(text).unwrap();
        let a = as_floats(serde_json::from_str(text).unwrap());
        let b = as_floats(serde_json::from_str(&s.to_json()).unwrap());
        assert_eq!(
            a, b,
            "{name}: writing a loaded scenario gives back the file's content"
        );
    }
}

/// Numbers as f64 (JSON makes no difference between 10 and 10.0; serde_json::Value does).
fn as_floats(v: serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match v {
        Value::Number(n) => serde_json::json!(n.as_f64().unwrap()),
        Value::Array(a) => Value::Array(a.into_iter().map(as_floats).collect()),
        Value::Object(m) => Value::Object(m.into_iter().map(|(k, v)| (k, as_floats(v))).collect()),
        other => other,
    }
}

#[test]
fn a_malformed_value_says_where_it_sits() {
    rejects(
        r#"{"bounds":[0,0,10],"start":[1,1],"goal":[9,9],"obstacles":[]}"#,
        "bounds: invalid length 3, expected an array of length 4",
    );
    rejects(
        &with(|v| v["obstacles"][0]["center"] = serde_json::json!([1, 2, 3])),
        "obstacles[0].center: expected a point [x, y] of 2 numbers",
    );
    rejects(
        &with(|v| v["params"] = serde_json::json!({"k_rep": "strong"})),
        "params.k_rep: invalid type: string \"strong\"",
    );
    rejects(
        r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[]} trailing"#,
        "trailing characters",
    );
}

#[test]
fn each_parameter_is_declared_once_and_its_table_agrees_with_the_scenario_format() {
    use apf::params::{Kind, PARAM_INFO, PARAM_NAMES};
    let json = serde_json::to_value(Params::default()).unwrap();
    let keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    let names: Vec<&str> = PARAM_INFO.iter().map(|p| p.name).collect();
    assert_eq!(names, PARAM_NAMES, "PARAM_INFO lists PARAM_NAMES in order");
    let mut sorted = names.clone();
    sorted.sort_unstable();
    let mut json_keys = keys.clone();
    json_keys.sort_unstable();
    assert_eq!(sorted, json_keys, "every JSON key of Params has one entry");
    let d = Params::default();
    for p in PARAM_INFO {
        let v = d.get(p.name).unwrap();
        let [lo, hi, step] = p.slider;
        assert!(
            lo < hi && step > 0.0,
            "{}: a slider from {lo} to {hi} by {step}",
            p.name
        );
        assert!(
            (lo..=hi).contains(&v) || (p.unlimited && v.is_infinite()),
            "{}: the default {v} is on its slider ({lo} to {hi})",
            p.name
        );
        assert!(
            !p.label.is_empty() && !p.group.is_empty() && !p.unit.is_empty(),
            "{}",
            p.name
        );
        if p.kind != Kind::Real {
            let mut e = d;
            let err = e.set(p.name, v + 0.5).unwrap_err().to_string();
            assert!(
                err.contains("whole number"),
                "{}: {v} + 0.5 is refused as not whole: {err}",
                p.name
            );
        }
        if let Kind::Count { max } | Kind::Whole { max, .. } = p.kind {
            let mut e = d;
            let err = e.set(p.name, max as f64 + 1.0).unwrap_err().to_string();
            assert!(
                err.contains(&format!("and {max}")),
                "{}: above {max} is refused: {err}",
                p.name
            );
        }
    }
}

#[test]
fn every_toggle_of_the_registry_is_a_field_of_the_toggles_and_nothing_else_is() {
    use apf::params::{Toggles, OUR_TOGGLES, PAPER_TOGGLES, TOGGLE_INFO};
    let json = serde_json::to_value(Toggles::TRADITIONAL).unwrap();
    let mut keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    keys.sort_unstable();
    let mut names: Vec<&str> = TOGGLE_INFO.iter().map(|t| t.name).collect();
    names.sort_unstable();
    assert_eq!(
        names, keys,
        "TOGGLE_INFO has one entry per JSON key of Toggles"
    );
    let ours: Vec<&str> = TOGGLE_INFO
        .iter()
        .filter(|t| t.ours)
        .map(|t| t.name)
        .collect();
    let paper: Vec<&str> = TOGGLE_INFO
        .iter()
        .filter(|t| !t.ours)
        .map(|t| t.name)
        .collect();
    assert_eq!(
        ours, OUR_TOGGLES,
        "OUR_TOGGLES lists the registry's own, in its order"
    );
    assert_eq!(
        paper, PAPER_TOGGLES,
        "PAPER_TOGGLES lists the paper's three, in its order"
    );
    for t in &TOGGLE_INFO {
        let mut on = Toggles::TRADITIONAL;
        on.set(t.name, true).unwrap();
        assert_eq!(on.get(t.name), Some(true), "{} reads back as set", t.name);
        let json = serde_json::to_value(on).unwrap();
        assert_eq!(json[t.name], true, "{} sets its own JSON key", t.name);
        let others_on = json
            .as_object()
            .unwrap()
            .values()
            .filter(|v| **v == true)
            .count();
        assert_eq!(others_on, 1, "{} sets no other toggle", t.name);
    }
    assert!(Toggles::TRADITIONAL.get("nonsense").is_none());
    let mut none = Toggles::TRADITIONAL;
    let msg = none.set("nonsense", true).unwrap_err().to_string();
    assert!(
        msg.contains("unknown improvement `nonsense`") && msg.contains("waypoints"),
        "{msg}"
    );
}
