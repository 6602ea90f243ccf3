//! Hostile input at the CLI edge: every case gets a specific error (exit 2) or a documented
//! limit, never a panic or a hang.
#![cfg(not(target_family = "wasm"))]

use std::process::Command;
use std::time::Duration;

fn run_file(name: &str, text: &str, extra: &[&str]) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!("apf-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let mut args = vec!["plan", path.to_str().unwrap()];
    args.extend_from_slice(extra);
    let out = Command::new(env!("CARGO_BIN_EXE_apf"))
        .args(&args)
        .output()
        .expect("apf runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn obstacles_json(n: usize, at: (f64, f64)) -> String {
    let one = format!("{{\"center\":[{},{}],\"radius\":0.1}}", at.0, at.1);
    let list = vec![one; n].join(",");
    format!("{{\"bounds\":[0,0,10,10],\"start\":[1,1],\"goal\":[9,9],\"obstacles\":[{list}]}}")
}

#[test]
fn hostile_files_get_specific_errors() {
    let cases: Vec<(&str, String, &str)> = vec![
        ("empty.json", String::new(), "the input is empty"),
        ("spaces.json", "  \n ".into(), "the input is empty"),
        (
            "types.json",
            r#"{"bounds":"big","start":[1,1],"goal":[9,9]}"#.into(),
            "invalid type: string \"big\"",
        ),
        (
            "types2.json",
            r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":{"a":1}}"#.into(),
            "invalid type: map",
        ),
        (
            "point3.json",
            r#"{"bounds":[0,0,10,10],"start":[1,1,1],"goal":[9,9]}"#.into(),
            "expected a point [x, y] of 2 numbers, got 3 numbers",
        ),
        (
            "huge.json",
            r#"{"bounds":[0,0,1e300,10],"start":[1,1],"goal":[9,9]}"#.into(),
            "bounds[2] = 1e300 is beyond the supported magnitude",
        ),
        (
            "nan.json",
            r#"{"bounds":[0,0,10,10],"start":[NaN,1],"goal":[9,9]}"#.into(),
            "invalid scenario JSON",
        ),
        (
            "inf.json",
            r#"{"bounds":[0,0,10,10],"start":[Infinity,1],"goal":[9,9]}"#.into(),
            "invalid scenario JSON",
        ),
        (
            "overflow.json",
            r#"{"bounds":[0,0,10,10],"start":[1e400,1],"goal":[9,9]}"#.into(),
            "number out of range",
        ),
        (
            "zero.json",
            r#"{"bounds":[0,0,0,0],"start":[0,0],"goal":[0,0]}"#.into(),
            "bounds must be [xmin, ymin, xmax, ymax]",
        ),
        (
            "params.json",
            r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"params":{"max_iterations":-1}}"#
                .into(),
            "invalid value: integer `-1`",
        ),
        (
            "array.json",
            format!("{}{}", "[".repeat(5000), "]".repeat(5000)),
            "expected a JSON object",
        ),
        (
            "deep.json",
            format!("{{\"bounds\":{}{}}}", "[".repeat(5000), "]".repeat(5000)),
            "invalid type: sequence, expected f64",
        ),
        (
            "million.json",
            obstacles_json(1_000_000, (5.0, 5.0)),
            "obstacles: 1000000 exceeds the limit of 200000",
        ),
    ];
    for (name, text, needle) in cases {
        let (code, out, err) = run_file(name, &text, &[]);
        assert_eq!(code, 2, "{name}: exit 2 expected, stderr: {err}");
        assert!(out.is_empty(), "{name}: stdout must stay empty");
        assert!(
            err.contains(needle),
            "{name}: expected `{needle}` in: {err}"
        );
        assert!(!err.contains("panicked"), "{name}: panic: {err}");
    }
}

#[test]
fn duplicate_obstacles_are_allowed_and_plan_normally() {
    let (code, out, err) = run_file(
        "dups.json",
        &obstacles_json(50, (5.0, 5.6)),
        &["--format", "json"],
    );
    assert!(code == 0 || code == 1, "plans: {err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["path"]
        .as_array()
        .unwrap()
        .iter()
        .all(|p| p[0].as_f64().unwrap().is_finite()));
}

#[test]
fn extreme_but_valid_parameters_finish_within_their_budget() {
    // The largest iteration budget on a scene where the robot stalls in a trap: bounded work.
    let text = r#"{"bounds":[0,0,20,22],"start":[10,2],"goal":[10,20],
        "obstacles":[{"center":[10,12],"radius":0.7},{"center":[8.4,11.6],"radius":0.7},{"center":[11.6,11.6],"radius":0.7}],
        "params":{"max_iterations":1000000,"k_rep":1000000,"k_att":0.001}}"#;
    let start = std::time::Instant::now();
    let (code, out, err) = run_file("extreme.json", text, &["--planner", "traditional"]);
    assert_eq!(code, 1, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["metrics"]["steps"].as_u64().unwrap() <= 1_000_000);
    // Not a timing assertion on speed, a guard against a hang: a million cheap steps.
    assert!(
        start.elapsed() < Duration::from_secs(120),
        "took {:?}",
        start.elapsed()
    );
    let (code, _, err) = run_file(
        "over.json",
        text.replace("1000000,\"k_rep\"", "1000001,\"k_rep\"")
            .as_str(),
        &[],
    );
    assert_eq!(code, 2);
    assert!(
        err.contains("max_iterations = 1000001: must be between 1 and 1000000"),
        "{err}"
    );
}
