//! The `apf` binary: output contracts and exit codes (native only).
#![cfg(not(target_family = "wasm"))]

use std::process::{Command, Output};

fn apf(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_apf"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("apf runs")
}

/// `apf args` exits 2 with an error that says `says`.
fn refused(args: &[&str], says: &str) {
    let out = apf(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?} is refused: {err}");
    assert!(
        err.contains(says),
        "{args:?}: the error says `{says}`: {err}"
    );
}

fn tmp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("apf-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn plan_prints_the_json_contract_and_exits_0_when_reached() {
    let out = apf(&["plan", "scenarios/s3_u_trap.json"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    for key in [
        "planner",
        "improvements",
        "outcome",
        "path",
        "steps",
        "events",
        "metrics",
    ] {
        assert!(v.get(key).is_some(), "missing key {key} in {v}");
    }
    for key in ["field", "subgoal", "adaptive"] {
        assert_eq!(v["improvements"][key], true, "improvements.{key}");
    }
    for key in [
        "success",
        "length",
        "smoothness",
        "min_clearance",
        "steps",
        "time_ms",
    ] {
        assert!(v["metrics"].get(key).is_some(), "missing metrics.{key}");
    }
    assert_eq!(v["planner"], "improved");
    assert_eq!(v["outcome"], "reached");
    assert_eq!(
        v["path"][0],
        serde_json::json!([10.0, 2.0]),
        "path starts at the start"
    );
    let trap = v["events"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["kind"] == "trap")
        .unwrap();
    assert!(
        trap["subgoal"].is_array() && trap["side"].is_string(),
        "trap event: {trap}"
    );
}

#[test]
fn plan_exits_1_when_the_goal_is_not_reached() {
    let out = apf(&[
        "plan",
        "scenarios/s3_u_trap.json",
        "--planner",
        "traditional",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["outcome"], "max_iterations");
    assert_eq!(v["metrics"]["success"], false);
}

#[test]
fn improvements_and_params_flags_apply() {
    let out = apf(&[
        "plan",
        "scenarios/s6_symmetric.json",
        "--improvements",
        "subgoal",
        "--param",
        "max_iterations=500",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let imp = v["improvements"].as_object().unwrap();
    for (name, on) in imp {
        assert_eq!(
            on.as_bool(),
            Some(name == "subgoal"),
            "only `subgoal` is on, got {name} = {on}"
        );
    }
    assert_eq!(imp.len(), 12, "the paper's 3 toggles and our 9: {imp:?}");
    assert_eq!(v["planner"], "subgoal");
    let none = apf(&[
        "plan",
        "scenarios/s6_symmetric.json",
        "--improvements",
        "none",
        "--param",
        "max_iterations=40",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&none.stdout).unwrap();
    assert_eq!(v["planner"], "traditional");
    assert_eq!(v["metrics"]["steps"], 40, "max_iterations=40 honoured");
}

#[test]
fn rrt_planner_is_seeded() {
    let a = apf(&[
        "plan",
        "scenarios/s5_complex.json",
        "--planner",
        "rrt",
        "--seed",
        "3",
    ]);
    let b = apf(&[
        "plan",
        "scenarios/s5_complex.json",
        "--planner",
        "rrt",
        "--seed",
        "3",
    ]);
    assert_eq!(a.status.code(), Some(0));
    let pa: serde_json::Value = serde_json::from_slice(&a.stdout).unwrap();
    let pb: serde_json::Value = serde_json::from_slice(&b.stdout).unwrap();
    assert_eq!(pa["path"], pb["path"]);
    assert_eq!(pa["planner"], "rrt");
}

#[test]
fn text_format_is_readable() {
    let out = apf(&["plan", "scenarios/s6_symmetric.json", "--format", "text"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("outcome     reached"), "{text}");
    assert!(text.contains("trap at"), "{text}");
}

#[test]
fn bad_input_exits_2_with_a_message_and_empty_stdout() {
    let broken = tmp_file("broken.json", "{\"bounds\": [0,0,10,10], ");
    let inside = tmp_file(
        "inside.json",
        r#"{"bounds":[0,0,10,10],"start":[5,5],"goal":[9,9],"obstacles":[{"center":[5,5],"radius":1}]}"#,
    );
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["plan", &broken], "invalid scenario JSON"),
        (
            vec!["plan", &inside],
            "start (5, 5) lies inside obstacles[0]",
        ),
        (vec!["plan", "no/such/file.json"], "cannot read"),
        (
            vec!["plan", "scenarios/s1_open.json", "--param", "k_att=-1"],
            "k_att = -1",
        ),
        (
            vec!["plan", "scenarios/s1_open.json", "--param", "nonsense=1"],
            "unknown parameter",
        ),
        (
            vec!["plan", "scenarios/s1_open.json", "--param", "k_att"],
            "NAME=VALUE",
        ),
        (
            vec!["plan", "scenarios/s1_open.json", "--improvements", "wings"],
            "unknown improvement",
        ),
        (
            vec!["plan", "scenarios/s1_open.json", "--planner", "astar"],
            "invalid value",
        ),
        (vec!["frobnicate"], "unrecognized subcommand"),
    ];
    for (args, needle) in cases {
        let out = apf(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?} should exit 2; stderr: {err}"
        );
        assert!(
            out.stdout.is_empty(),
            "{args:?} should print nothing on stdout"
        );
        assert!(
            err.contains(needle),
            "{args:?}: expected `{needle}` in stderr, got: {err}"
        );
    }
}

#[test]
fn check_reports_every_problem() {
    let bad = tmp_file(
        "bad.json",
        r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,9],"obstacles":[{"center":[5,5],"radius":-1}],"params":{"k_att":0}}"#,
    );
    let out = apf(&["check", "scenarios/s1_open.json", &bad]);
    assert_eq!(out.status.code(), Some(2));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stdout.contains("s1_open.json: ok"), "{stdout}");
    assert!(stderr.contains("radius must be >= 0"), "{stderr}");
    assert!(stderr.contains("k_att = 0"), "{stderr}");
    let all_ok = apf(&["check", "scenarios/s1_open.json", "scenarios/s2_gnron.json"]);
    assert_eq!(all_ok.status.code(), Some(0));
}

#[test]
fn every_registry_planner_runs_from_the_cli_with_the_yardstick() {
    for name in [
        "traditional",
        "improved",
        "rrt",
        "shortest",
        "robust",
        "guided",
    ] {
        let out = apf(&["plan", "scenarios/s5_complex.json", "--planner", name]);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
        let m = &v["metrics"];
        for key in [
            "inside_bounds",
            "points_outside",
            "segments_clear",
            "goal_gap",
            "strict_success",
            "shortest_length",
            "length_ratio",
        ] {
            assert!(m.get(key).is_some(), "{name}: metrics.{key} missing: {m}");
        }
        let reached = v["outcome"] == "reached";
        assert_eq!(
            out.status.code(),
            Some(if reached { 0 } else { 1 }),
            "{name}"
        );
        assert!(
            m["shortest_length"].as_f64().unwrap() > 38.0,
            "{name}: S5's yardstick"
        );
    }
    let out = apf(&["plan", "scenarios/s5_complex.json", "--planner", "robust"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["planner"], "robust");
    assert_eq!(v["improvements"]["tangent"], true);
    assert_eq!(v["metrics"]["strict_success"], true);
}

#[test]
fn an_unreachable_goal_exits_1_with_outcome_unreachable() {
    let mut obstacles = Vec::new();
    for k in 0..16 {
        let a = k as f64 / 16.0 * std::f64::consts::TAU;
        obstacles.push(format!(
            "{{\"center\": [{}, {}], \"radius\": 0.8}}",
            10.0 + 3.0 * a.cos(),
            10.0 + 3.0 * a.sin()
        ));
    }
    let f = tmp_file(
        "ring.json",
        &format!(
            "{{\"bounds\": [0, 0, 20, 20], \"start\": [2, 2], \"goal\": [10, 10], \"obstacles\": [{}]}}",
            obstacles.join(",")
        ),
    );
    let out = apf(&["plan", &f, "--planner", "shortest"]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "unreachable is a planning failure"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["outcome"], "unreachable");
    assert_eq!(v["metrics"]["length_ratio"], serde_json::Value::Null);
    let text = apf(&["plan", &f, "--planner", "robust", "--format", "text"]);
    let t = String::from_utf8_lossy(&text.stdout);
    assert!(t.contains("outcome     unreachable"), "{t}");
    assert!(t.contains("boundary following ended"), "{t}");
}

#[test]
fn planner_and_toggle_mistakes_exit_2_with_a_specific_message() {
    for (args, needle) in [
        (vec!["--planner", "astar"], "unknown planner `astar`"),
        (
            vec!["--planner", "rrt", "--improvements", "field"],
            "not rrt",
        ),
        (
            vec!["--planner", "shortest", "--improvements", "field"],
            "not shortest",
        ),
        (
            vec!["--improvements", "field,warp"],
            "unknown improvement `warp`",
        ),
        (vec!["--param", "safety_margin=-1"], "safety_margin"),
        (vec!["--param", "sensing_radius=0"], "sensing_radius"),
    ] {
        let mut all = vec!["plan", "scenarios/s1_open.json"];
        all.extend(args.iter());
        let out = apf(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{all:?}: {err}");
        assert!(
            err.contains(needle),
            "{all:?}: expected `{needle}` in {err}"
        );
    }
}

#[test]
fn field_prints_the_sampled_potential_as_json_or_csv_and_refuses_bad_options() {
    use apf::field::{potential, FieldKind};
    let out = apf(&[
        "field",
        "scenarios/s5_complex.json",
        "--nx",
        "7",
        "--ny",
        "5",
        "--field",
        "traditional",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    assert_eq!(v["nx"], 7);
    assert_eq!(v["ny"], 5);
    let pot = v["potential"].as_array().expect("potential array");
    assert_eq!(pot.len(), 35);
    assert_eq!(v["force"].as_array().map(Vec::len), Some(70));
    // Cell (3, 1) against the point-wise potential at its centre.
    let s =
        apf::Scenario::from_json(&std::fs::read_to_string("scenarios/s5_complex.json").unwrap())
            .unwrap();
    let set = apf::spatial::ObstacleSet::new(&s.obstacles, s.params.rho0);
    let q = glam::DVec2::new(30.0 * 3.5 / 7.0, 30.0 - 30.0 * 1.5 / 5.0);
    let want = potential(q, s.goal, &set, &s.params, FieldKind::Traditional);
    let got = pot[7 + 3].as_f64().unwrap();
    assert!(
        (got - want).abs() <= 1e-9 * (1.0 + want.abs()),
        "cell (3,1): {got} vs {want}"
    );

    let csv = apf(&[
        "field",
        "scenarios/s1_open.json",
        "--nx",
        "2",
        "--ny",
        "2",
        "--format",
        "csv",
        "--target=-1,2",
    ]);
    assert_eq!(
        csv.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&csv.stderr)
    );
    let text = String::from_utf8_lossy(&csv.stdout);
    assert!(text.starts_with("i,j,x,y,potential,fx,fy\n"), "{text}");
    assert_eq!(text.trim_end().lines().count(), 5, "header and 4 cells");

    for (args, pattern) in [
        (
            vec!["--field", "magnetic"],
            "invalid value 'magnetic' for '--field <FIELD>'",
        ),
        (vec!["--nx", "0"], "grid width must be between 1 and"),
        (
            vec!["--target", "1,2,3"],
            "--target must be two finite numbers",
        ),
        (
            vec!["--format", "xml"],
            "invalid value 'xml' for '--format <FORMAT>'",
        ),
        (vec!["--param", "rho0=-1"], "rho0"),
    ] {
        let mut all = vec!["field", "scenarios/s1_open.json"];
        all.extend(args.iter());
        let out = apf(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?} exits 2");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(pattern),
            "{args:?}: expected `{pattern}` in {err}"
        );
    }
}

/// The judge measures the vehicle against the discs where the scene puts them. The
/// CLI's `times`, with the discs' closed-form motion written out here, give the clearance.
#[test]
fn moving_clearance_comes_from_the_real_discs_whatever_the_vehicle() {
    // One disc of 0.3 m at (10, 5), 1 m/s to the right, in [0, 0, 12, 10]; its centre reflects
    // at x = 0.3 and x = 11.7. The vehicle (0.3 m) drives up through its lane.
    let file = tmp_file(
        "bouncer.json",
        r#"{"bounds": [0, 0, 12, 10], "start": [11, 1], "goal": [11, 9],
            "obstacles": [{"center": [10, 5], "radius": 0.3, "velocity": [1, 0]}],
            "params": {"robot_radius": 0.3}}"#,
    );
    let x_at = |t: f64| {
        let (lo, span) = (0.3, 11.4);
        let u = (10.0 - lo + t).rem_euclid(2.0 * span);
        lo + if u <= span { u } else { 2.0 * span - u }
    };
    for planner in ["traditional", "improved"] {
        let out = apf(&["plan", &file, "--planner", planner]);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
        let path = v["path"].as_array().unwrap();
        let times = v["times"].as_array().expect("a moving scene has times");
        assert_eq!(path.len(), times.len());
        let own = path
            .iter()
            .zip(times)
            .map(|(p, t)| {
                let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
                let cx = x_at(t.as_f64().unwrap());
                ((x - cx).hypot(y - 5.0) - 0.3) - 0.3
            })
            .fold(f64::INFINITY, f64::min);
        let got = v["metrics"]["min_clearance"].as_f64().unwrap();
        assert!(
            got <= own + 1e-9,
            "{planner}: reported clearance {got} m, but the real disc came within {own} m of the vehicle"
        );
        if v["metrics"]["strict_success"] == true {
            assert!(
                own > 0.0,
                "{planner}: strict success while overlapping by {} m",
                -own
            );
        }
    }
}

/// Ours: `apf import` turns an SDF world into a scenario `apf check` accepts, with
/// warnings on stderr; bad input exits 2 with a message.
#[test]
fn import_prints_a_valid_scenario_and_refuses_bad_worlds() {
    let world = tmp_file(
        "w.world",
        "<sdf version='1.6'><world name='w'><model name='c'><static>1</static><pose frame=>-1 6 0 0 0 0</pose><link name='l'><collision name='c'><geometry><cylinder><radius>0.075</radius></cylinder></geometry></collision></link></model><include><uri>model://chair</uri></include></world></sdf>",
    );
    let out = apf(&["import", &world, "--convention", "barn"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("model://chair"),
        "the skipped include is named"
    );
    let scene = tmp_file("w.json", &String::from_utf8_lossy(&out.stdout));
    assert_eq!(
        apf(&["check", &scene]).status.code(),
        Some(0),
        "the scenario validates"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["start"], serde_json::json!([-2.25, 3.0]));
    assert_eq!(v["obstacles"][0]["center"], serde_json::json!([-1.0, 6.0]));
    for (args, want) in [
        (
            vec!["import", &world, "--convention", "dynabarn"],
            "unknown --convention",
        ),
        (
            vec!["import", &world, "--start=1,2,3", "--goal=0,0"],
            "--start must be two",
        ),
        (vec!["import", &world], "give the start and the goal"),
        (
            vec!["import", "no/such.world", "--convention", "barn"],
            "cannot read",
        ),
    ] {
        let out = apf(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(want), "{args:?}: expected `{want}` in {err}");
    }
}

/// Ours: the BARN worlds (public data in `../shared/benchmarks`, not in the project)
/// all load and `apf barn` reports every planner.
#[test]
fn the_barn_worlds_are_complete_and_apf_barn_reports_them() {
    let dir = apf::experiments::barn::default_dir();
    if !apf::experiments::barn::present(&dir) {
        eprintln!(
            "SKIPPED: the BARN worlds are not at {} (set APF_BENCHMARKS)",
            dir.display()
        );
        return;
    }
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    let worlds = index["worlds"].as_array().unwrap();
    assert_eq!(worlds.len(), 300, "all 300 BARN worlds");
    assert_eq!(
        worlds.iter().filter(|w| w["test"] == true).count(),
        50,
        "the test set is 50 worlds"
    );
    for w in worlds {
        let i = w["world"].as_u64().unwrap();
        assert_eq!(
            w["test"],
            i % 6 == 0,
            "world {i}: test iff the index is divisible by 6"
        );
        let text = std::fs::read_to_string(dir.join(w["file"].as_str().unwrap())).unwrap();
        let s = apf::Scenario::from_json(&text).unwrap_or_else(|e| panic!("world {i}: {e}"));
        assert_eq!(s.params.robot_radius, 0.27);
        assert!(s.obstacles.len() >= 150, "world {i} has its cylinders");
    }
    let out = apf(&["barn", "--worlds", "12", "--format", "csv"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8_lossy(&out.stdout);
    for p in [
        "Traditional APF",
        "Improved APF (paper)",
        "RRT",
        "Robust APF (ours)",
        "Guided APF (ours)",
        "DWA",
    ] {
        assert!(csv.contains(p), "a row for {p}:\n{csv}");
    }
    // Guided and RRT reach these worlds; the verdicts of every row of ours add up to 100 %.
    for line in csv.lines().skip(1).filter(|l| !l.contains("DWA")) {
        let c: Vec<f64> = line
            .split(',')
            .skip(3)
            .take(4)
            .map(|x| x.parse().unwrap())
            .collect();
        assert!(
            (c.iter().sum::<f64>() - 100.0).abs() < 1e-9,
            "verdicts add up: {line}"
        );
        if line.contains("Guided") || line.contains(",RRT,") {
            assert_eq!(c[0], 100.0, "{line}");
        }
    }
}

/// Ours: `apf barn --vehicle jackal` runs the planners through the Jackal's laser
/// (both forms of the score, the vehicle's own time) and refuses what does not go with it.
#[test]
fn apf_barn_through_the_jackals_laser() {
    for (args, says) in [
        (
            vec!["barn", "--vehicle", "roomba"],
            "unknown vehicle `roomba`",
        ),
        (
            vec!["barn", "--vehicle", "jackal", "--robot-speed", "1"],
            "--robot-speed does not go with --vehicle",
        ),
        (
            vec!["barn", "--vehicle", "jackal", "--seeds", "0"],
            "--seeds must be at least 1",
        ),
        (vec!["barn", "--planners", "robust"], "go with --vehicle"),
        (
            vec!["barn", "--vehicle", "jackal", "--param", "lidar_fov=400"],
            "lidar_fov",
        ),
        (
            vec!["barn", "--vehicle", "jackal", "--planners", "dwa"],
            "unknown planner",
        ),
    ] {
        refused(&args, says);
    }
    // Told, there is no laser noise to seed: --seeds is accepted (as it always was) and said to
    // have no effect, not ignored in silence.
    let told = apf(&["barn", "--seeds", "3", "--worlds", "1"]);
    assert!(
        String::from_utf8_lossy(&told.stderr).contains("--seeds has no effect without --vehicle"),
        "expected a warning for --seeds without --vehicle, got: {}",
        String::from_utf8_lossy(&told.stderr)
    );
    let dir = apf::experiments::barn::default_dir();
    if !apf::experiments::barn::present(&dir) {
        eprintln!("SKIPPED: the BARN worlds are not at {}", dir.display());
        return;
    }
    assert!(
        told.status.success(),
        "apf barn --seeds 3 (told) still runs, exit 0"
    );
    let out = apf(&[
        "barn",
        "--vehicle",
        "jackal",
        "--worlds",
        "2",
        "--seeds",
        "1",
        "--planners",
        "robust,guided",
        "--format",
        "csv",
    ]);
    let csv = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let header = csv.lines().next().unwrap_or("");
    assert!(
        header.contains("score") && header.contains("score_2022"),
        "both forms of the score: {header}"
    );
    for p in ["Robust APF (ours)", "Guided APF (ours)"] {
        let row = csv
            .lines()
            .find(|l| l.starts_with("all,") && l.contains(p))
            .unwrap_or_else(|| panic!("an `all` row for {p}:\n{csv}"));
        let c: Vec<f64> = row
            .split(',')
            .skip(2)
            .map(|x| x.parse().unwrap_or(f64::NAN))
            .collect();
        assert_eq!(c[0], 2.0, "two runs: {row}");
        assert_eq!(
            c[1], 100.0,
            "{p} reaches worlds 0 and 1 through the laser: {row}"
        );
        assert!(
            c[5] > 0.25 && c[5] <= 0.5,
            "score since 2024 within (0.25, 0.5]: {row}"
        );
        assert!(
            c[6] > 0.0 && c[6] <= 0.25,
            "the 2022-23 score at most 0.25: {row}"
        );
    }
}

/// Ours: `apf dynabarn` reports told and laser rows, and refuses bad input.
#[test]
fn apf_dynabarn_reports_told_and_laser_rows_and_refuses_bad_input() {
    for (args, says) in [
        (
            vec!["dynabarn", "--vehicle", "roomba"],
            "unknown vehicle `roomba`",
        ),
        (
            vec!["dynabarn", "--seeds", "0"],
            "--seeds must be at least 1",
        ),
        (vec!["dynabarn", "--planners", "dwa"], "unknown planner"),
        (vec!["dynabarn", "--param", "lidar_fov=400"], "lidar_fov"),
        (
            vec!["dynabarn", "--file", "no/such/file.json"],
            "DynaBARN worlds are the BARN challenge's data",
        ),
    ] {
        refused(&args, says);
    }
    let file = apf::experiments::dynabarn::default_file();
    if !file.is_file() {
        eprintln!("SKIPPED: the DynaBARN worlds are not at {}", file.display());
        return;
    }
    let out = apf(&[
        "dynabarn",
        "--worlds",
        "1",
        "--seeds",
        "1",
        "--planners",
        "robust",
        "--format",
        "csv",
    ]);
    let csv = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let header = csv.lines().next().unwrap_or("");
    for key in ["sensing", "score_official", "score_straight", "wall"] {
        assert!(header.contains(key), "column {key}: {header}");
    }
    for sensing in ["told", "laser"] {
        let row = csv
            .lines()
            .find(|l| l.starts_with("all,") && l.contains(&format!(",{sensing},")))
            .unwrap_or_else(|| panic!("an `all` row {sensing}:\n{csv}"));
        let c: Vec<f64> = row
            .split(',')
            .skip(3)
            .map(|x| x.parse().unwrap_or(f64::NAN))
            .collect();
        assert_eq!(c[0], 1.0, "one run: {row}");
        let official = c[6];
        assert!(
            official == 0.0 || official == 0.125,
            "run.py's score is 0 or 0.125: {row}"
        );
    }
}

/// Ours: `apf crowd` reports every planner per crowd size, and refuses bad sizes.
#[test]
fn apf_crowd_reports_the_circle_crossing_and_refuses_bad_sizes() {
    let out = apf(&["crowd", "--cases", "8", "--humans", "5", "--format", "csv"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8_lossy(&out.stdout);
    let robust = csv
        .lines()
        .find(|l| l.contains("Robust APF (ours)"))
        .unwrap_or_else(|| panic!("a robust row:\n{csv}"));
    let cells: Vec<&str> = robust.split(',').collect();
    assert_eq!(
        cells[3].parse::<f64>().ok(),
        Some(100.0),
        "robust crosses 5 humans every time: {robust}"
    );
    assert_eq!(
        cells[5].parse::<f64>().ok(),
        Some(0.0),
        "and never touches one: {robust}"
    );
    let bad = apf(&["crowd", "--humans", "0"]);
    assert_eq!(bad.status.code(), Some(2), "a crowd of 0 is a usage error");
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--humans must be"));
}

/// Ours: `apf looping` reports the yardstick and robust, and refuses bad counts.
#[test]
fn apf_looping_reports_every_planner_and_refuses_bad_counts() {
    let out = apf(&["looping", "--cases", "4", "--discs", "5", "--format", "csv"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8_lossy(&out.stdout);
    let yard = csv
        .lines()
        .find(|l| l.contains("Space-time (yardstick)"))
        .unwrap_or_else(|| panic!("a yardstick row:\n{csv}"));
    let cells: Vec<&str> = yard.split(',').collect();
    assert_eq!(
        cells[3].parse::<f64>().ok(),
        Some(100.0),
        "the yardstick crosses every case: {yard}"
    );
    assert!(csv.contains("Robust APF (ours)"));
    let bad = apf(&["looping", "--discs", "1000"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--discs must be"));
}

/// Ours: `apf import` says what it made of a file, refuses one whose models
/// yield nothing (exit 2, with why), draws the world before a start and a goal are chosen, and
/// checks its new options.
#[test]
fn apf_import_summarises_refuses_an_empty_result_and_draws_the_world() {
    let empty = tmp_file(
        "inc-only.world",
        "<sdf version='1.6'><world name='w'><include><uri>model://sun</uri></include><model name='arena'><include><uri>model://turtlebot3_square</uri></include></model></world></sdf>",
    );
    let out = apf(&["import", &empty, "--start=0,0", "--goal=1,1"]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "an import that yields nothing fails"
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no obstacle imported") && err.contains("model://turtlebot3_square"),
        "{err}"
    );
    let world = tmp_file(
        "two.world",
        "<sdf version='1.6'><world name='w'><model name='a'><static>1</static><pose>3 1 0.5 0 0 0</pose><link name='l'><collision name='c'><geometry><box><size>2 0.5 1</size></box></geometry></collision></link></model><model name='slab'><static>1</static><link name='l'><collision name='c'><pose>0 0 -0.05 0 0 0</pose><geometry><box><size>30 30 0.1</size></box></geometry></collision></link></model></world></sdf>",
    );
    let svg = std::env::temp_dir().join(format!("apf-import-{}.svg", std::process::id()));
    let out = apf(&["import", &world, "--svg", svg.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("imported 2 models") && err.contains("dropped 1 below"),
        "the summary line: {err}"
    );
    assert!(
        out.stdout.is_empty(),
        "no start and goal: no scenario on stdout"
    );
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(
        picture.starts_with("<svg") && picture.contains("polygon"),
        "an SVG of the world"
    );
    std::fs::remove_file(&svg).ok();
    // With a start and a goal the scenario follows on stdout; the slab is not an obstacle.
    let out = apf(&["import", &world, "--start=0,0", "--goal=6,0"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        s["obstacles"].as_array().unwrap().len(),
        1,
        "the 2 x 0.5 box as one box; no slab"
    );
    let refused = |args: &[&str], want: &str| {
        let out = apf(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.code() == Some(2) && err.contains(want),
            "{args:?}: expected exit 2 and `{want}` in {err}"
        );
    };
    let p = ["import", world.as_str(), "--start=0,0", "--goal=6,0"];
    refused(
        &[&p[..], &["--height", "2..1"]].concat(),
        "--height: MIN must be below MAX",
    );
    refused(
        &[&p[..], &["--height", "low"]].concat(),
        "--height expects MIN..MAX",
    );
    refused(
        &[&p[..], &["--models", "/no/such/dir"]].concat(),
        "--models /no/such/dir: not a folder",
    );
    refused(
        &[&p[..], &["--skip", "a", "--skip", "slab"]].concat(),
        "no obstacle imported",
    );
    // --convention barn says when a world does not look like BARN.
    let out = apf(&[
        "import",
        &world,
        "--convention",
        "barn",
        "--bounds=-10,-10,10,15",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("does not look like a BARN world"), "{err}");
}

#[test]
fn apf_import_reads_a_moving_ai_map_and_apf_movingai_compares_with_its_optimum() {
    // A 4 x 3 map with a wall of two cells; row 0 is y 0.
    let map = tmp_file(
        "grid.map",
        "type octile\nheight 3\nwidth 4\nmap\n.@..\n.@..\n....\n",
    );
    let scen = tmp_file(
        "grid.map.scen",
        "version 1\n0\tgrid.map\t4\t3\t0\t0\t3\t0\t5.82843\n",
    );
    let out = apf(&["import", &map, "--start=0.5,0.5", "--goal=3.5,0.5"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(s["bounds"], serde_json::json!([0.0, 0.0, 4.0, 3.0]));
    assert_eq!(
        s["obstacles"][0]["polygon"].as_array().map(Vec::len),
        Some(4),
        "the two cells are one rectangle: {}",
        s["obstacles"]
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("2 blocked cells as 1 polygons"), "{err}");
    // No start: a clear message and exit 2.
    let out = apf(&["import", &map]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--start"));
    // Over the wall's top corners (1, 2) and (2, 2): |(0.5, 1.5)| + 1 + |(1.5, 1.5)| = 4.702.
    let out = apf(&[
        "movingai",
        &map,
        &scen,
        "--planners",
        "shortest",
        "--format",
        "json",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let len = r["cases"][0]["shortest"].as_f64().unwrap();
    let want = (0.5f64 * 0.5 + 1.5 * 1.5).sqrt() + 1.0 + (1.5f64 * 1.5 + 1.5 * 1.5).sqrt();
    assert!((len - want).abs() < 1e-6, "shortest {len}, expected {want}");
    assert_eq!(r["shortest_never_longer"], serde_json::json!(true));
    // A claimed optimum shorter than possible: exit 1, said in the table.
    let scen = tmp_file(
        "low.scen",
        "version 1\n0\tgrid.map\t4\t3\t0\t0\t3\t0\t4.0\n",
    );
    let out = apf(&["movingai", &map, &scen, "--planners", "shortest"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("LONGER THAN OPTIMAL"));
}

/// Ours: `apf crowdnav` reports every planner told and through the laser
/// per crowd size, writes its episodes as scenario files, and refuses bad input.
#[test]
fn apf_crowdnav_reports_told_and_laser_rows_exports_and_refuses_bad_input() {
    for (args, says) in [
        (
            vec!["crowdnav", "--episodes", "0"],
            "invalid value '0' for '--episodes <EPISODES>': must be between 1 and 100000",
        ),
        (
            vec!["crowdnav", "--humans", "0"],
            "--humans must be 1 to 20 crowd sizes",
        ),
        (
            vec!["crowdnav", "--noise", "-1"],
            "--noise must be a range noise",
        ),
        (
            vec!["crowdnav", "--noise", "NaN"],
            "--noise must be a range noise",
        ),
        (
            vec!["crowdnav", "--seen", "rrt"],
            "cannot run through the laser",
        ),
        (vec!["crowdnav", "--told", "dwa"], "unknown planner"),
    ] {
        refused(&args, says);
    }
    let out = apf(&[
        "crowdnav",
        "--episodes",
        "2",
        "--humans",
        "5",
        "--told",
        "robust,spacetime",
        "--seen",
        "robust",
        "--format",
        "csv",
        "--jobs",
        "1",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8_lossy(&out.stdout);
    let header = csv.lines().next().unwrap_or("");
    for key in [
        "humans",
        "sensing",
        "success",
        "collision",
        "time_median",
        "ms_per_decision",
    ] {
        assert!(header.contains(key), "column {key}: {header}");
    }
    for (planner, sensing) in [
        ("Robust APF (ours)", "told"),
        ("Space-time (yardstick)", "told"),
        ("Robust APF (ours)", "laser"),
    ] {
        assert!(
            csv.lines()
                .any(|l| l.contains(planner) && l.contains(&format!(",{sensing},"))),
            "a row for {planner} {sensing}:\n{csv}"
        );
    }
    let dir = std::env::temp_dir().join(format!("apf-crowdnav-export-{}", std::process::id()));
    let out = apf(&[
        "crowdnav",
        "--episodes",
        "2",
        "--humans",
        "5,10",
        "--seed",
        "40",
        "--export",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in [
        "crowdnav_5_40.json",
        "crowdnav_5_41.json",
        "crowdnav_10_40.json",
        "crowdnav_10_41.json",
    ] {
        let path = dir.join(name);
        let plan = apf(&["plan", path.to_str().unwrap(), "--planner", "robust"]);
        assert!(
            matches!(plan.status.code(), Some(0 | 1)),
            "an exported episode {name} plans (exit 0 reached or 1 not): {}",
            String::from_utf8_lossy(&plan.stderr)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
