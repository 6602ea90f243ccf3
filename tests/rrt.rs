//! The RRT baseline: reproducible, collision-free edges, reaches every paper scenario.

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::segment_intersects_circle;
use apf::{rrt, Outcome};
use common::{scenario, SCENARIOS};

#[test]
fn same_seed_gives_the_same_path() {
    let s = scenario("s5_complex");
    let a = rrt(&s, 7).unwrap();
    let b = rrt(&s, 7).unwrap();
    assert_eq!(a.result.path, b.result.path, "seed 7 twice");
    assert_eq!(a.tree, b.tree, "same tree");
    let c = rrt(&s, 8).unwrap();
    assert_ne!(a.result.path, c.result.path, "seeds 7 and 8 should differ");
}

#[test]
fn edges_never_cross_an_obstacle_and_every_scenario_is_reached() {
    for (name, _) in SCENARIOS {
        let s = scenario(name);
        for seed in 0..3 {
            let run = rrt(&s, seed).unwrap();
            assert_eq!(run.result.outcome, Outcome::Reached, "{name} seed {seed}");
            for (a, b) in &run.tree {
                for (i, o) in s.obstacles.iter().enumerate() {
                    assert!(
                        !segment_intersects_circle(*a, *b, o),
                        "{name} seed {seed}: edge {a}-{b} crosses obstacle {i}"
                    );
                }
            }
            let path = &run.result.path;
            assert_eq!(path[0], s.start, "{name}: starts at the start");
            assert_eq!(*path.last().unwrap(), s.goal, "{name}: ends at the goal");
            for w in path.windows(2) {
                assert!(
                    (w[1] - w[0]).length() <= s.params.rrt_step.max(s.params.goal_tolerance) + 1e-9,
                    "{name}: path segment longer than the extend step"
                );
            }
        }
    }
}

#[test]
fn exhausted_budget_is_reported_not_hidden() {
    let mut s = scenario("s3_u_trap");
    s.params.rrt_max_samples = 3;
    let run = rrt(&s, 0).unwrap();
    assert_eq!(run.result.outcome, Outcome::MaxIterations);
    assert!(!run.result.metrics.success);
    assert_eq!(
        run.result.path,
        vec![s.start],
        "a failed RRT returns only the start"
    );
}
