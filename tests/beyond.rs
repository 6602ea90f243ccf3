//! The planners beyond the paper (ours): the shortest path as the yardstick, `robust` and
//! `guided`, their toggles and honest flags, over random and hand-made scenes (native only).
#![cfg(not(target_family = "wasm"))]

mod common;

use apf::planners::shortest::shortest_in;
use apf::planners::{run, IndexedScene, Planner, PLANNERS};
use apf::random_field::{clutter_scenario, ClutterSpec};
use apf::spatial::ObstacleSet;
use apf::{Obstacle, Outcome, Params, Scenario, Toggles};
use common::{assert_close, scenario, SCENARIOS};
use glam::DVec2;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

fn scene(
    bounds: [f64; 4],
    start: [f64; 2],
    goal: [f64; 2],
    obstacles: &[(f64, f64, f64)],
) -> Scenario {
    Scenario {
        name: "test".into(),
        description: String::new(),
        bounds,
        start: DVec2::from(start),
        goal: DVec2::from(goal),
        obstacles: obstacles
            .iter()
            .map(|&(x, y, r)| Obstacle::new(x, y, r))
            .collect(),
        params: Params::default(),
        velocities: Vec::new(),
        trajectories: Vec::new(),
        start_heading: None,
        expect: Default::default(),
    }
}

#[test]
fn shortest_path_around_one_disc_has_the_closed_form_length() {
    // Start and goal 4 m either side of a unit disc: two tangents of length sqrt(15) and the
    // arc between the tangent points, of angle pi - 2 acos(1/4).
    let s = scene(
        [-10.0, -10.0, 10.0, 10.0],
        [-4.0, 0.0],
        [4.0, 0.0],
        &[(0.0, 0.0, 1.0)],
    );
    let r = run(&s, Planner::Shortest, None, 0).unwrap().result;
    let exact = 2.0 * 15f64.sqrt() + (std::f64::consts::PI - 2.0 * (0.25f64).acos());
    assert_eq!(r.outcome, Outcome::Reached);
    assert_close(
        r.metrics.shortest_length.unwrap(),
        exact,
        1e-5,
        "exact length (tangents + arc; discs grown by a hair of 2e-6 m)",
    );
    assert!(
        r.metrics.length >= r.metrics.shortest_length.unwrap() - 1e-9
            && r.metrics.length <= exact * (1.0 + 3e-5),
        "the drawn polygon is within 3e-5 of the exact length: {} vs {exact}",
        r.metrics.length
    );
    assert!(
        r.metrics.segments_clear,
        "the polygon never enters the disc"
    );
}

#[test]
fn shortest_path_goes_straight_when_nothing_is_in_the_way() {
    let s = scenario("s1_open");
    let r = run(&s, Planner::Shortest, None, 0).unwrap().result;
    assert_eq!(r.path, vec![s.start, s.goal]);
    assert_close(
        r.metrics.length,
        (s.goal - s.start).length(),
        1e-12,
        "straight line",
    );
}

#[test]
fn touching_discs_leave_no_gap_for_the_shortest_path() {
    // S3's U is built of touching discs: the path must go round it, not through a contact.
    let s = scenario("s3_u_trap");
    let r = run(&s, Planner::Shortest, None, 0).unwrap().result;
    assert!(
        r.metrics.length > (s.goal - s.start).length() + 1.0,
        "S3's shortest path ({}) must detour around the closed U",
        r.metrics.length
    );
}

#[test]
fn an_enclosed_goal_is_unreachable_for_the_exact_and_the_complete_planners() {
    // A ring of 16 overlapping discs around the goal.
    let ring: Vec<(f64, f64, f64)> = (0..16)
        .map(|k| {
            let a = k as f64 / 16.0 * std::f64::consts::TAU;
            (10.0 + 3.0 * a.cos(), 10.0 + 3.0 * a.sin(), 0.8)
        })
        .collect();
    let s = scene([0.0, 0.0, 20.0, 20.0], [2.0, 2.0], [10.0, 10.0], &ring);
    let r = run(&s, Planner::Shortest, None, 0).unwrap().result;
    assert_eq!(
        r.outcome,
        Outcome::Unreachable,
        "no path into a closed ring"
    );
    assert!(r.metrics.length_ratio.is_none() && r.metrics.shortest_length.is_none());
    for p in [Planner::Robust, Planner::Guided] {
        let r = run(&s, p, None, 0).unwrap().result;
        assert!(
            matches!(r.outcome, Outcome::Unreachable | Outcome::MaxIterations),
            "{}: an enclosed goal ends as unreachable (or the budget), got {:?}",
            p.name(),
            r.outcome
        );
        assert!(r.metrics.segments_clear && r.metrics.inside_bounds);
    }
    let r = run(&s, Planner::Robust, None, 0).unwrap().result;
    assert_eq!(
        r.outcome,
        Outcome::Unreachable,
        "robust closes its boundary-following loop around the ring and says so"
    );
}

#[test]
fn robust_and_guided_reach_every_paper_scenario_with_the_margin() {
    for (name, _) in SCENARIOS {
        let s = scenario(name);
        for p in [Planner::Robust, Planner::Guided] {
            let m = run(&s, p, None, 0).unwrap().result.metrics;
            assert!(
                m.strict_success,
                "{name} {}: strict success expected, got {m:?}",
                p.name()
            );
            assert!(
                m.min_clearance.unwrap() >= s.params.safety_margin - 1e-9,
                "{name} {}: clearance {:?} below the 0.25 m margin",
                p.name(),
                m.min_clearance
            );
            assert!(
                m.length_ratio.unwrap() < 1.2,
                "{name} {}: length ratio {:?} should be within 20 % of the shortest",
                p.name(),
                m.length_ratio
            );
        }
    }
}

#[test]
fn the_registry_is_the_one_list_and_names_round_trip() {
    assert_eq!(PLANNERS.len(), Planner::ALL.len());
    for p in Planner::ALL {
        assert_eq!(Planner::from_name(p.name()).unwrap(), p);
    }
    let err = Planner::from_name("astar").unwrap_err().to_string();
    assert!(err.contains("shortest") && err.contains("robust"), "{err}");
    assert_eq!(Toggles::ROBUST.label(), "robust");
    assert_eq!(Toggles::GUIDED.label(), "guided");
    assert_eq!(Toggles::parse_list("robust").unwrap(), Toggles::ROBUST);
    let t = Toggles::parse_list("field,tangent,follow").unwrap();
    assert!(t.field && t.tangent && t.follow && !t.subgoal);
    assert_eq!(t.label(), "field+tangent+follow");
    assert!(Toggles::parse_list("field,teleport").is_err());
    assert!(!Toggles::IMPROVED.beyond_paper());
    assert!(Toggles::ROBUST.beyond_paper());
}

#[test]
fn the_bounded_factor_keeps_theorem_1_and_never_amplifies_repulsion() {
    let p = Params::default();
    let o = Obstacle::new(0.0, 0.0, 1.0);
    let goal = DVec2::new(2.0, 0.0);
    let (r1, r2) = apf::field::repulsive_force_bounded(goal, &o, goal, &p);
    assert_eq!(
        r1 + r2,
        DVec2::ZERO,
        "zero repulsion at the goal (Theorem 1)"
    );
    for q in [
        DVec2::new(1.5, 0.5),
        DVec2::new(-1.5, 0.3),
        DVec2::new(0.2, -1.9),
    ] {
        let far = DVec2::new(40.0, 0.0);
        let (a, _) = apf::field::repulsive_force_bounded(q, &o, far, &p);
        let classic = apf::field::repulsive_force_traditional(q, &o, p.k_rep, p.rho0);
        assert!(
            a.length() <= classic.length() * (1.0 + 1e-12),
            "at {q}: bounded away-part {} exceeds the classic {}",
            a.length(),
            classic.length()
        );
        let (i1, _) = apf::field::repulsive_force_improved(q, &o, far, p.k_rep, p.rho0, p.n);
        assert!(
            i1.length() > 100.0 * a.length(),
            "the printed factor amplifies, ours does not"
        );
    }
}

#[test]
fn toggles_of_ours_off_run_the_paper_loop_bit_for_bit() {
    for (name, _) in SCENARIOS {
        let s = scenario(name);
        let ctx = IndexedScene::new(&s).unwrap();
        for t in Toggles::all_combinations() {
            let via_registry = ctx.run_toggles(t).unwrap();
            let direct = apf::plan(&s, t).unwrap();
            assert_eq!(via_registry.path, direct.path, "{name} {}", t.label());
            assert_eq!(via_registry.outcome, direct.outcome);
        }
    }
}

#[test]
fn the_shortest_path_is_refused_beyond_its_size_limit() {
    let obstacles: Vec<(f64, f64, f64)> = (0..3001)
        .map(|k| {
            (
                (k % 100) as f64 * 2.0 + 5.0,
                (k / 100) as f64 * 2.0 + 5.0,
                0.2,
            )
        })
        .collect();
    let s = scene(
        [0.0, 0.0, 300.0, 300.0],
        [1.0, 1.0],
        [299.0, 299.0],
        &obstacles,
    );
    let err = run(&s, Planner::Shortest, None, 0).unwrap_err().to_string();
    assert!(err.contains("at most 3000 obstacles"), "{err}");
    // Other planners still run and simply carry no yardstick.
    let r = run(&s, Planner::Traditional, None, 0).unwrap().result;
    assert!(r.metrics.length_ratio.is_none());
}

fn clutter() -> impl Strategy<Value = Scenario> {
    (0u64..10_000, prop::sample::select(vec![0.015, 0.03, 0.045])).prop_map(|(seed, density)| {
        clutter_scenario(
            &ClutterSpec {
                density,
                ..ClutterSpec::default()
            },
            seed,
        )
    })
}

/// The property tests below draw 60 scenes each from a fixed RNG seed, so a CI run is
/// reproducible; `PROPTEST_RNG_SEED=N cargo test --test beyond` explores other draws.
fn pinned() -> ProptestConfig {
    let base = ProptestConfig::default();
    let rng_seed = match base.rng_seed {
        RngSeed::Random => RngSeed::Fixed(20_261_213),
        fixed => fixed,
    };
    ProptestConfig {
        cases: 60,
        rng_seed,
        ..base
    }
}

/// Seed 3180 at 0.045 /m2 once made `robust` slide around a disc beside it for 3000 steps: its
/// tangent point a step away looked cheaper than any way around the disc that blocked the goal.
#[test]
fn robust_takes_the_way_around_the_blocking_disc_not_the_disc_beside_it() {
    let s = clutter_scenario(
        &ClutterSpec {
            density: 0.045,
            ..ClutterSpec::default()
        },
        3180,
    );
    let ctx = IndexedScene::new(&s).unwrap();
    let m = ctx.run(Planner::Robust, None, 0).unwrap().result.metrics;
    assert!(m.strict_success, "expected a strict success, got {m:?}");
    assert!(
        m.length_ratio.unwrap() < 1.1,
        "expected a near-shortest path, got ratio {:?}",
        m.length_ratio
    );
}

proptest! {
    #![proptest_config(pinned())]

    #[test]
    fn shortest_is_never_beaten_and_never_enters_a_disc(s in clutter()) {
        let ctx = IndexedScene::new(&s).unwrap();
        let best = ctx.run(Planner::Shortest, None, 0).unwrap().result;
        prop_assume!(best.outcome == Outcome::Reached);
        prop_assert!(best.metrics.segments_clear, "the shortest path enters a disc");
        prop_assert!(best.metrics.inside_bounds, "the shortest path leaves the bounds");
        let exact = best.metrics.shortest_length.unwrap();
        for p in Planner::ALL {
            let m = ctx.run(p, None, 7).unwrap().result.metrics;
            if m.strict_success {
                prop_assert!(
                    m.length + m.goal_gap >= exact - 1e-6,
                    "{}: {} + gap {} beats the exact shortest {exact}",
                    p.name(), m.length, m.goal_gap
                );
            }
        }
    }

    #[test]
    fn robust_and_guided_stay_inside_keep_the_margin_and_reach_reachable_goals(s in clutter()) {
        let ctx = IndexedScene::new(&s).unwrap();
        let reachable = ctx.guidance().unwrap().is_some();
        for p in [Planner::Robust, Planner::Guided] {
            let m = ctx.run(p, None, 0).unwrap().result.metrics;
            prop_assert!(m.inside_bounds, "{} left the bounds", p.name());
            prop_assert!(m.segments_clear, "{} cut a disc", p.name());
            prop_assert!(
                m.min_clearance.unwrap_or(f64::INFINITY) >= s.params.safety_margin - 1e-9,
                "{}: clearance {:?} below the margin", p.name(), m.min_clearance
            );
            if reachable {
                prop_assert!(m.strict_success, "{} failed a reachable goal", p.name());
            }
        }
    }

    #[test]
    fn shortest_is_never_below_the_straight_line_and_its_polygon_is_clear(seed in 0u64..500) {
        let s = clutter_scenario(&ClutterSpec { density: 0.02, ..ClutterSpec::default() }, seed);
        let set = ObstacleSet::new(&s.obstacles, 1.0);
        let sp = shortest_in(s.start, s.goal, &s.bounds_rect(), &s.obstacles);
        prop_assume!(sp.is_some());
        let sp = sp.unwrap();
        prop_assert!(sp.length >= (s.goal - s.start).length() - 1e-9, "never below the straight line");
        prop_assert!(apf::metrics::segments_clear(&sp.path, &set));
    }
}
