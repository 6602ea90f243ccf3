//! Every scenario meets its `expect` block; all eight toggle combinations run on each; the
//! planner's path obeys its own invariants (finite, bounded, collision-free when reached).

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::planner::Event;
use apf::scenario::Expectation;
use apf::spatial::ObstacleSet;
use apf::{plan, rrt, Outcome, Scenario, Toggles};
use common::{scenario, SCENARIOS};

fn check_expectations(name: &str, s: &Scenario) {
    let cases = [
        ("traditional", s.expect.traditional, Toggles::TRADITIONAL),
        ("improved", s.expect.improved, Toggles::IMPROVED),
    ];
    for (label, want, toggles) in cases {
        let Some(want) = want else { continue };
        let r = plan(s, toggles).unwrap();
        let reached = r.outcome == Outcome::Reached;
        assert_eq!(
            reached,
            want == Expectation::Reach,
            "{name}: {label} APF expected to {want:?}, got outcome {:?} after {} steps",
            r.outcome,
            r.metrics.steps
        );
    }
    if let Some(want) = s.expect.rrt {
        let r = rrt(s, 0).unwrap().result;
        assert_eq!(
            r.outcome == Outcome::Reached,
            want == Expectation::Reach,
            "{name}: RRT (seed 0) expected to {want:?}, got {:?}",
            r.outcome
        );
    }
}

#[test]
fn every_bundled_scenario_meets_its_expectations() {
    for (name, _) in SCENARIOS {
        check_expectations(name, &scenario(name));
    }
}

/// Native only: also every `*.json` present in `scenarios/`, including ones added later.
#[cfg(not(target_family = "wasm"))]
#[test]
fn every_scenario_file_on_disk_loads_and_meets_its_expectations() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");
    let mut count = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let text = std::fs::read_to_string(&path).unwrap();
            let s = Scenario::from_json(&text)
                .unwrap_or_else(|e| panic!("{} must load: {e}", path.display()));
            check_expectations(&path.display().to_string(), &s);
            count += 1;
        }
    }
    assert!(
        count >= 6,
        "expected at least the six paper scenarios, found {count}"
    );
}

#[test]
fn paper_qualitative_result_holds() {
    // Table 2: traditional fails S2, S3, S6 and reaches S1, S4, S5; improved reaches all six.
    for (name, _) in SCENARIOS {
        let s = scenario(name);
        let trad = plan(&s, Toggles::TRADITIONAL).unwrap().outcome;
        let imp = plan(&s, Toggles::IMPROVED).unwrap().outcome;
        let trad_should_fail = matches!(name, "s2_gnron" | "s3_u_trap" | "s6_symmetric");
        assert_eq!(
            trad != Outcome::Reached,
            trad_should_fail,
            "{name}: traditional outcome {trad:?}"
        );
        assert_eq!(imp, Outcome::Reached, "{name}: improved outcome");
    }
}

#[test]
fn all_eight_toggle_combinations_run_and_keep_path_invariants() {
    for (name, _) in SCENARIOS {
        let s = scenario(name);
        let set = ObstacleSet::new(&s.obstacles, s.params.rho0);
        for toggles in Toggles::all_combinations() {
            let r = plan(&s, toggles).unwrap();
            let what = format!("{name} with {}", toggles.label());
            assert_eq!(r.improvements, toggles, "{what}: toggles echoed");
            assert_eq!(r.path[0], s.start, "{what}: path starts at the start");
            assert_eq!(r.steps.len() + 1, r.path.len(), "{what}: one step per move");
            assert!(
                r.metrics.steps <= s.params.max_iterations,
                "{what}: within budget"
            );
            assert!(
                r.path.iter().all(|p| p.is_finite()),
                "{what}: every path point finite"
            );
            for (i, d) in r.steps.iter().enumerate() {
                let lo = if toggles.adaptive {
                    s.params.step_min
                } else {
                    s.params.step_fixed
                };
                let hi = if toggles.adaptive {
                    s.params.step_max
                } else {
                    s.params.step_fixed
                };
                assert!(
                    *d >= lo - 1e-12 && *d <= hi + 1e-12,
                    "{what}: step {i} = {d} outside [{lo}, {hi}]"
                );
                let moved = (r.path[i + 1] - r.path[i]).length();
                assert!(
                    (moved - d).abs() < 1e-9,
                    "{what}: step {i} moved {moved}, reported {d}"
                );
            }
            if r.outcome == Outcome::Reached {
                let end = *r.path.last().unwrap();
                assert!(
                    (end - s.goal).length() <= s.params.goal_tolerance,
                    "{what}: ends at goal"
                );
                assert!(
                    r.path.iter().all(|&p| set.nearest_distance(p) > 0.0),
                    "{what}: a reached path never enters an obstacle"
                );
            }
            // Trap events exist with the sub-goal toggle off too, but only as diagnostics.
            for e in &r.events {
                match e {
                    Event::Trap { escape, .. } => assert_eq!(*escape, toggles.subgoal, "{what}"),
                    Event::Release { .. } => {
                        assert!(toggles.subgoal, "{what}: releases only with sub-goals on")
                    }
                    other => {
                        panic!("{what}: the paper's toggles never follow a boundary: {other:?}")
                    }
                }
            }
        }
    }
}

#[test]
fn trap_is_detected_as_a_diagnostic_when_subgoal_is_off() {
    let s = scenario("s3_u_trap");
    let r = plan(&s, Toggles::TRADITIONAL).unwrap();
    let traps: Vec<_> = r
        .events
        .iter()
        .filter(|e| matches!(e, Event::Trap { .. }))
        .collect();
    assert!(
        !traps.is_empty(),
        "the U-trap must show at least one trap event"
    );
    if let Event::Trap { point, .. } = traps[0] {
        // The traditional robot stalls inside the U (x between the walls, below its closed end).
        assert!(
            point.x > 7.5 && point.x < 12.5 && point.y < 14.0,
            "trap at {point}"
        );
    }
}

#[test]
fn improved_escape_records_subgoal_and_release() {
    let s = scenario("s6_symmetric");
    let r = plan(&s, Toggles::IMPROVED).unwrap();
    let trap = r.events.iter().find_map(|e| match e {
        Event::Trap {
            subgoal,
            point,
            escape: true,
            ..
        } => Some((*point, *subgoal)),
        _ => None,
    });
    let (point, subgoal) = trap.expect("S6 improved run must place a sub-goal");
    assert!(
        ((subgoal - point).length() - s.params.subgoal_distance).abs() < 1e-9,
        "sub-goal at d_sub = {} from the trap point",
        s.params.subgoal_distance
    );
    assert!(
        r.events.iter().any(|e| matches!(e, Event::Release { .. })),
        "the original goal must be restored"
    );
}

#[test]
fn scene_without_obstacles_goes_straight() {
    let s = Scenario::from_json(r#"{"bounds":[0,0,10,10],"start":[1,1],"goal":[9,1]}"#).unwrap();
    for toggles in Toggles::all_combinations() {
        let r = plan(&s, toggles).unwrap();
        assert_eq!(r.outcome, Outcome::Reached, "{}", toggles.label());
        assert!(r.metrics.smoothness < 1e-9, "straight path has no turns");
        assert_eq!(r.metrics.min_clearance, None, "no obstacles, no clearance");
    }
}
