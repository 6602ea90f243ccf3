//! The experiment subcommands on reduced settings: their output parses, values are in range,
//! parallel equals serial, seeds replay, and RESULTS.md is what the code produces now.
#![cfg(not(target_family = "wasm"))]

use std::process::Command;

use apf::experiments::{report, robustness, table2, RunOptions};
use apf::random_field::{random_scenario, FieldSpec};

fn apf(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_apf"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("apf runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = apf(args);
    assert_eq!(code, 0, "{args:?} failed: {err}");
    serde_json::from_str(&out)
        .unwrap_or_else(|e| panic!("{args:?}: stdout is not JSON ({e}): {out}"))
}

fn rate_ok(v: &serde_json::Value) {
    let r = v.as_f64().expect("rate is a number");
    assert!((0.0..=100.0).contains(&r), "rate {r} outside [0, 100]");
}

#[test]
fn table_csv_has_its_header_and_sane_values() {
    let (code, out, err) = apf(&["table", "--trials", "3", "--format", "csv"]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "scenario,method,success_rate,length_mean,length_std,time_ms_mean,time_ms_std,smoothness_mean,smoothness_std,min_clearance_mean,min_clearance_std,length_ratio_mean,length_ratio_std,flags"
    );
    assert_eq!(
        lines.count(),
        36,
        "6 scenarios x 6 methods (the paper's 3, then shortest, robust, guided)"
    );
}

#[test]
fn table_json_lengths_are_at_least_the_straight_line() {
    let v = json(&["table", "--trials", "2", "--format", "json"]);
    let scenarios = apf::experiments::load_dir(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios"
    )))
    .unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 6 * scenarios.len());
    for (i, row) in rows.iter().enumerate() {
        rate_ok(&row["success_rate"]);
        let s = &scenarios[i / 6].1;
        if let Some(ratio) = row["length_ratio"]["mean"].as_f64() {
            // Nothing beats the exact shortest path (gap to the goal included).
            assert!(ratio >= 1.0 - 1e-9, "row {i}: length ratio {ratio} below 1");
        }
        // A run may stop within goal_tolerance of the goal.
        let straight = (s.goal - s.start).length() - s.params.goal_tolerance;
        if let Some(len) = row["length"]["mean"].as_f64() {
            assert!(
                len >= straight - 1e-9,
                "row {i}: length {len} below straight-line {straight}"
            );
        } else {
            assert_eq!(
                row["success_rate"], 0.0,
                "row {i}: no length only when nothing succeeded"
            );
        }
    }
}

#[test]
fn ablation_steps_sensitivity_and_robustness_parse() {
    let a = json(&["ablation", "--format", "json"]);
    let a = a
        .as_array()
        .expect("two tables: the paper's toggles and ours");
    assert_eq!(
        a[0]["rows"].as_array().unwrap().len(),
        6 * 8,
        "eight combinations per scenario"
    );
    let ours = a[1]["rows"].as_array().unwrap();
    assert_eq!(ours.len(), 21, "robust + 10 leave-one-out, guided + 9");
    assert_eq!(ours[0]["variant"], "robust");
    assert_eq!(
        ours[0]["scenarios"], "all",
        "robust reaches all six scenarios"
    );
    assert_eq!(ours[0]["clutter_success"], 100.0);
    let (code, out, _) = apf(&["steps", "--format", "csv"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("scenario,strategy,outcome,length,smoothness,steps,"));
    assert_eq!(out.lines().count(), 1 + 6 * 3);
    let s = json(&["sensitivity", "--format", "json"]);
    let tables = s.as_array().unwrap();
    assert_eq!(
        tables[0]["rows"].as_array().unwrap().len(),
        30,
        "6 x 5 gain grid"
    );
    assert_eq!(
        tables[1]["rows"].as_array().unwrap().len(),
        7,
        "rho0 2.0..5.0"
    );
    let r = json(&[
        "robustness",
        "--fields",
        "6",
        "--noise-trials",
        "3",
        "--clutter-fields",
        "5",
        "--densities",
        "0.02,0.04",
        "--format",
        "json",
    ]);
    let tables = r.as_array().unwrap();
    for t in tables {
        for row in t["rows"].as_array().unwrap() {
            rate_ok(&row["success_rate"]);
        }
    }
    let density = &tables[2]["rows"];
    assert_eq!(
        density.as_array().unwrap().len(),
        2 * 6,
        "two densities x six planners"
    );
    for row in density.as_array().unwrap() {
        if row["planner"] == "Shortest path (yardstick)" {
            assert_eq!(
                row["success_rate"], 100.0,
                "the yardstick reaches every reachable goal"
            );
            let ratio = row["ratio_median"].as_f64().unwrap();
            assert!(
                (ratio - 1.0).abs() < 1e-4,
                "the drawn shortest path is within 1e-4 of the exact length, got ratio {ratio}"
            );
        }
    }
    let (code, _, err) = apf(&["robustness", "--densities", "0,0.1"]);
    assert_eq!(code, 2, "a zero density is refused");
    assert!(err.contains("--densities"), "{err}");
    let (code, out, _) = apf(&["robustness", "--fields", "4", "--noise-trials", "2"]);
    assert_eq!(code, 0);
    assert!(out.contains("| Planner |"), "markdown by default: {out}");
}

#[test]
fn out_writes_tables_and_svg_figures() {
    let dir = std::env::temp_dir().join(format!("apf-exp-{}", std::process::id()));
    let d = dir.to_string_lossy().to_string();
    let (code, _, err) = apf(&["table", "--trials", "1", "--out", &d]);
    assert_eq!(code, 0, "{err}");
    for f in [
        "table2.md",
        "table2.csv",
        "table2.json",
        "paths_s3_u_trap.svg",
    ] {
        let text = std::fs::read_to_string(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(!text.is_empty(), "{f} is empty");
    }
    let svg = std::fs::read_to_string(dir.join("paths_s3_u_trap.svg")).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("Improved APF"),
        "an SVG with a legend"
    );
    let (code, _, _) = apf(&["sensitivity", "--out", &d]);
    assert_eq!(code, 0);
    assert!(dir.join("sensitivity_gains.svg").exists());
}

#[test]
fn bad_experiment_arguments_exit_2() {
    for args in [
        vec!["table", "--trials", "0"],
        vec!["table", "--scenarios", "no/such/dir"],
        vec!["robustness", "--sigma", "-1"],
        vec!["sensitivity", "--scenario", "missing.json"],
        vec!["ablation", "--jobs", "0"],
    ] {
        let (code, out, err) = apf(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            out.is_empty() && !err.is_empty(),
            "{args:?}: message on stderr only"
        );
    }
}

#[test]
fn parallel_and_serial_runs_give_identical_tables() {
    let scenarios = apf::experiments::load_dir(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios"
    )))
    .unwrap();
    let serial = RunOptions {
        jobs: 1,
        progress: false,
    };
    let parallel = RunOptions {
        jobs: 4,
        progress: false,
    };
    let (a, _) = table2::run(&scenarios, 3, serial);
    let (b, _) = table2::run(&scenarios, 3, parallel);
    assert_eq!(
        a.markdown(true),
        b.markdown(true),
        "Table 2, timings masked"
    );
    let (ra, _) = robustness::random_fields(12, 5, serial);
    let (rb, _) = robustness::random_fields(12, 5, parallel);
    assert_eq!(ra, rb, "random fields");
}

#[test]
fn the_same_seed_gives_the_same_random_field() {
    let spec = FieldSpec::default();
    assert_eq!(random_scenario(&spec, 9), random_scenario(&spec, 9));
    assert_ne!(
        random_scenario(&spec, 9).obstacles,
        random_scenario(&spec, 10).obstacles
    );
    for seed in 0..50 {
        let s = random_scenario(&spec, seed);
        s.validate()
            .unwrap_or_else(|e| panic!("seed {seed}: generated field invalid: {e}"));
        let n = s.obstacles.len();
        assert!(
            n <= spec.count.1,
            "seed {seed}: {n} obstacles, at most {} expected",
            spec.count.1
        );
    }
}

#[test]
fn results_md_matches_what_the_code_produces() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenarios = apf::experiments::load_dir(&root.join("scenarios")).unwrap();
    let focus = (
        "s5_complex".to_string(),
        scenarios
            .iter()
            .find(|(n, _)| n == "s5_complex")
            .unwrap()
            .1
            .clone(),
    );
    let outputs = report::all(
        &scenarios,
        &focus,
        &report::Settings::default(),
        RunOptions {
            progress: false,
            ..RunOptions::default()
        },
    )
    .unwrap();
    assert_eq!(report::check(&outputs, &root.join("RESULTS.md")), Ok(None));
}

#[test]
fn a_sweep_scene_that_cannot_be_planned_is_reported_not_counted_as_a_timeout() {
    use apf::experiments::crowd::{crowd_scenario, sweep_cases};
    let broken = |n: usize, seed: u64| {
        let mut s = crowd_scenario(n, seed);
        s.obstacles[0].radius = -1.0;
        s
    };
    let err = sweep_cases(
        "broken",
        &[5],
        2,
        0,
        25.0,
        RunOptions {
            jobs: 1,
            progress: false,
        },
        broken,
    )
    .expect_err("an invalid scene is an error of the sweep");
    assert!(
        err.contains("radius"),
        "the error says what is wrong with the scene: {err}"
    );
}
