//! What the results and the help say is so (native only): failed plans, measured times, the
//! margin `guided` and `robust` keep through a narrow doorway, help lists from the registries.
#![cfg(not(target_family = "wasm"))]

use std::process::Command;

use apf::params::{PARAM_NAMES, TOGGLE_INFO};
use apf::planners::{run, Planner, PLANNERS};
use apf::{Outcome, Scenario};

/// A room wall of overlapping discs (r = 0.2 m) across the map at x = 5 with one doorway
/// whose surfaces are 0.45 m apart, and a TurtleBot3-sized vehicle (r = 0.105 m): after the
/// footprint the doorway is 0.24 m wide, so the default safety margin (0.25 m on each side)
/// closes it, while the vehicle fits with about 12 cm to spare.
fn doorway() -> Scenario {
    let mut obstacles = Vec::new();
    let mut y = -0.1;
    while y <= 7.5 {
        obstacles.push(format!(r#"{{"center": [5, {y:.3}], "radius": 0.2}}"#));
        y += 0.3;
    }
    let mut y = y - 0.3 + 0.85;
    while y <= 10.2 {
        obstacles.push(format!(r#"{{"center": [5, {y:.3}], "radius": 0.2}}"#));
        y += 0.3;
    }
    Scenario::from_json(&format!(
        r#"{{"bounds": [0, 0, 10, 10], "start": [2, 2], "goal": [8, 2],
            "obstacles": [{}], "params": {{"robot_radius": 0.105}}}}"#,
        obstacles.join(",")
    ))
    .unwrap()
}

/// The goal inside a closed ring of discs: no path reaches it.
fn enclosed_goal() -> Scenario {
    let discs: Vec<String> = (0..20)
        .map(|k| {
            let a = f64::from(k) / 20.0 * std::f64::consts::TAU;
            format!(
                r#"{{"center": [{}, {}], "radius": 0.3}}"#,
                8.0 + a.cos(),
                8.0 + a.sin()
            )
        })
        .collect();
    Scenario::from_json(&format!(
        r#"{{"bounds": [0, 0, 10, 10], "start": [2, 2], "goal": [8, 8], "obstacles": [{}]}}"#,
        discs.join(",")
    ))
    .unwrap()
}

#[test]
fn guided_and_robust_narrow_their_margin_to_the_doorway_and_reach() {
    let s = doorway();
    let shortest = run(&s, Planner::Shortest, None, 0).unwrap().result;
    assert_eq!(
        shortest.outcome,
        Outcome::Reached,
        "the doorway is open for the vehicle"
    );
    for planner in [Planner::Guided, Planner::Robust] {
        let r = run(&s, planner, None, 0).unwrap().result;
        let m = r.metrics;
        assert!(
            m.strict_success,
            "{planner:?} must pass the 0.24 m doorway that shortest takes ({} m), got {:?} after {:.1} m",
            shortest.metrics.length,
            r.outcome,
            m.length
        );
        let kept = m
            .margin_kept
            .expect("an inflate run says which margin it kept");
        assert!(
            kept > 0.0 && kept < s.params.safety_margin,
            "{planner:?}: the margin narrows below safety_margin {} but stays positive, kept {kept}",
            s.params.safety_margin
        );
        // The kept margin is kept: no point of the path comes closer to a footprint-grown
        // disc than it (up to one step's rounding).
        let clearance = m.min_clearance.unwrap();
        assert!(
            clearance >= kept - 1e-6,
            "{planner:?}: clearance {clearance} m must respect the kept margin {kept} m"
        );
        assert!(
            m.length_ratio.unwrap() < 1.1,
            "{planner:?}: through the doorway, not round a wall: ratio {:?}",
            m.length_ratio
        );
        // The JSON says it too.
        let v = serde_json::to_value(&r).unwrap();
        assert_eq!(v["metrics"]["margin_kept"].as_f64(), Some(kept));
    }
}

#[test]
fn a_margin_that_fits_is_kept_in_full_and_the_paper_runs_report_none() {
    let s = Scenario::from_json(
        r#"{"bounds": [0,0,10,10], "start": [1,5], "goal": [9,5],
            "obstacles": [{"center": [5,5], "radius": 1}]}"#,
    )
    .unwrap();
    let r = run(&s, Planner::Guided, None, 0).unwrap().result;
    assert_eq!(r.metrics.margin_kept, Some(s.params.safety_margin));
    let r = run(&s, Planner::Improved, None, 0).unwrap().result;
    assert_eq!(r.metrics.margin_kept, None);
    let v = serde_json::to_value(&r).unwrap();
    assert!(
        v["metrics"].get("margin_kept").is_none(),
        "the paper's runs keep their JSON shape: {}",
        v["metrics"]
    );
}

#[test]
fn unreachable_is_for_a_goal_no_path_reaches_and_is_timed_and_zero_long() {
    let s = enclosed_goal();
    for planner in [Planner::Guided, Planner::Shortest] {
        let r = run(&s, planner, None, 0).unwrap().result;
        assert_eq!(r.outcome, Outcome::Unreachable, "{planner:?}");
        let m = r.metrics;
        assert!(
            m.time_ms > 0.0,
            "{planner:?}: the search that proved the goal unreachable took time, reported {} ms",
            m.time_ms
        );
        assert!(
            m.length == 0.0 && m.length.is_sign_positive(),
            "{planner:?}: a path of one point is 0 m long, got {:?}",
            m.length
        );
        let text = serde_json::to_string(&r).unwrap();
        assert!(
            !text.contains("-0.0"),
            "{planner:?}: no negative zero in the JSON: {text}"
        );
        assert!(
            !apf::cli::result_text(&r).contains("-0.000"),
            "{planner:?}: nor in the text summary"
        );
    }
}

#[test]
fn failed_apf_plans_report_a_non_negative_length() {
    // A start on the goal tolerance's edge of a trap plans zero steps for some planners;
    // every failed outcome reports a length >= +0.
    let s = enclosed_goal();
    for planner in Planner::ALL {
        let r = run(&s, planner, None, 0).unwrap().result;
        assert!(
            r.metrics.length.is_sign_positive(),
            "{planner:?}: length {:?}",
            r.metrics.length
        );
    }
    assert!(apf::metrics::path_length(&[glam::DVec2::ONE]).is_sign_positive());
}

fn help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_apf"))
        .args(args)
        .output()
        .expect("apf runs");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn the_help_lists_every_planner_and_toggle_of_the_registries() {
    let text = help(&["plan", "--help"]);
    for p in &PLANNERS {
        assert!(
            text.contains(p.name),
            "`apf plan --help` must name the planner {}:\n{text}",
            p.name
        );
    }
    for t in &TOGGLE_INFO {
        assert!(
            text.contains(t.name),
            "`apf plan --help` must name the toggle {}:\n{text}",
            t.name
        );
    }
}

#[test]
fn an_unknown_parameter_lists_every_parameter() {
    let mut s = enclosed_goal().params;
    let msg = s.set("no_such_thing", 1.0).unwrap_err().to_string();
    for name in PARAM_NAMES {
        assert!(msg.contains(name), "the error must list {name}: {msg}");
    }
}

fn repo_file(name: &str) -> String {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{} must exist: {e}", p.display()))
}

#[test]
fn the_licence_files_match_cargo_toml_and_the_citation_matches_the_changelog() {
    let cargo = repo_file("Cargo.toml");
    assert!(
        cargo.contains(r#"license = "MIT OR Apache-2.0""#),
        "Cargo.toml's licence"
    );
    assert!(repo_file("LICENSE-MIT").starts_with("MIT License"));
    assert!(repo_file("LICENSE-APACHE").contains("Apache License"));
    assert!(repo_file("LICENSE-APACHE").contains("Version 2.0, January 2004"));
    let cff = repo_file("CITATION.cff");
    assert!(cff.contains(r#"license: "MIT OR Apache-2.0""#));
    let field = |key: &str| {
        cff.lines()
            .find_map(|l| l.strip_prefix(key))
            .unwrap_or_else(|| panic!("CITATION.cff has {key}"))
            .trim()
            .to_string()
    };
    let (version, date) = (field("version:"), field("date-released:"));
    let changelog = repo_file("CHANGELOG.md");
    let release = format!("## [{version}] - {date}");
    assert!(
        changelog.contains(&release),
        "CITATION.cff's version {version} of {date} must be a release of the CHANGELOG (`{release}`)"
    );
    assert!(
        cargo.contains(&format!("version = \"{version}\"")),
        "CITATION.cff's version {version} is Cargo.toml's"
    );
}
