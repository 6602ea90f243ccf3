//! Property tests over random valid scenes and parameters (native only).
#![cfg(not(target_family = "wasm"))]

use apf::geometry::segment_intersects_circle;
use apf::metrics::{path_length, smoothness};
use apf::spatial::ObstacleSet;
use apf::{plan, rrt, Obstacle, Outcome, Params, Scenario, Toggles};
use glam::DVec2;
use proptest::prelude::*;

fn scene() -> impl Strategy<Value = Scenario> {
    (
        5.0f64..40.0,
        5.0f64..40.0,
        prop::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..2.0), 0..25),
        (0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0),
    )
        .prop_map(|(w, h, obs, (sx, sy, gx, gy))| Scenario {
            name: "prop".into(),
            description: String::new(),
            bounds: [0.0, 0.0, w, h],
            start: DVec2::new(sx * w, sy * h),
            goal: DVec2::new(gx * w, gy * h),
            obstacles: obs
                .into_iter()
                .map(|(x, y, r)| Obstacle::new(x * w, y * h, r))
                .collect(),
            params: Params::default(),
            velocities: Vec::new(),
            trajectories: Vec::new(),
            start_heading: None,
            expect: Default::default(),
        })
}

fn params() -> impl Strategy<Value = Params> {
    (
        (
            0.2f64..20.0,
            1.0f64..500.0,
            0.3f64..6.0,
            prop::sample::select(vec![1.0, 2.0, 2.5, 3.0]),
        ),
        (0.02f64..0.4, 0.0f64..1.0, 0.02f64..0.8),
        (
            10usize..1200,
            0.05f64..1.5,
            2usize..30,
            0.05f64..2.0,
            0.5f64..8.0,
            5usize..300,
        ),
        (0.1f64..2.0, 0.0f64..0.5, 50usize..1500),
    )
        .prop_map(
            |((k_att, k_rep, rho0, n), (step_min, extra, step_fixed), run, rrt)| Params {
                k_att,
                k_rep,
                rho0,
                n,
                step_min,
                step_max: step_min + extra,
                step_fixed,
                max_iterations: run.0,
                goal_tolerance: run.1,
                trap_window: run.2,
                trap_threshold: run.3,
                subgoal_distance: run.4,
                max_escape_steps: run.5,
                rrt_step: rrt.0,
                rrt_goal_bias: rrt.1,
                rrt_max_samples: rrt.2,
                ..Params::default()
            },
        )
}

fn toggles() -> impl Strategy<Value = Toggles> {
    (any::<bool>(), any::<bool>(), any::<bool>()).prop_map(|(field, subgoal, adaptive)| Toggles {
        field,
        subgoal,
        adaptive,
        ..Toggles::TRADITIONAL
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn apf_never_panics_and_keeps_its_invariants(mut s in scene(), p in params(), t in toggles()) {
        s.params = p;
        prop_assume!(s.validate().is_ok());
        let r = plan(&s, t).expect("valid scenario plans");
        prop_assert!(r.metrics.steps <= p.max_iterations, "{} steps > budget {}", r.metrics.steps, p.max_iterations);
        prop_assert_eq!(r.path.len(), r.steps.len() + 1);
        prop_assert!(r.path.iter().all(|q| q.is_finite()), "non-finite path point");
        prop_assert_eq!(r.path[0], s.start);
        let set = ObstacleSet::new(&s.obstacles, p.rho0);
        if r.outcome == Outcome::Reached {
            prop_assert!((r.path[r.path.len() - 1] - s.goal).length() <= p.goal_tolerance);
            prop_assert!(r.path.iter().all(|&q| set.nearest_distance(q) > 0.0), "reached path enters an obstacle");
        }
        if r.outcome == Outcome::Collision {
            prop_assert!(set.nearest_distance(r.path[r.path.len() - 1]) <= 0.0);
        }
        // Metrics agree with the path.
        prop_assert_eq!(r.metrics.success, r.outcome == Outcome::Reached);
        prop_assert!((r.metrics.length - path_length(&r.path)).abs() <= 1e-9 * (1.0 + r.metrics.length));
        prop_assert!((r.metrics.length - r.steps.iter().sum::<f64>()).abs() <= 1e-6 * (1.0 + r.metrics.length));
        prop_assert!((r.metrics.smoothness - smoothness(&r.path)).abs() <= 1e-9 * (1.0 + r.metrics.smoothness));
        prop_assert!(r.metrics.smoothness >= 0.0 && r.metrics.smoothness <= std::f64::consts::PI * r.path.len() as f64);
        if let Some(c) = r.metrics.min_clearance {
            let want = r.path.iter().map(|&q| set.nearest_distance(q)).fold(f64::INFINITY, f64::min);
            prop_assert_eq!(c, want);
        } else {
            prop_assert!(s.obstacles.is_empty());
        }
    }

    #[test]
    fn rrt_edges_never_cross_an_obstacle(mut s in scene(), p in params(), seed in 0u64..1000) {
        s.params = p;
        prop_assume!(s.validate().is_ok());
        let run = rrt(&s, seed).expect("valid scenario plans");
        for (a, b) in &run.tree {
            for o in &s.obstacles {
                prop_assert!(!segment_intersects_circle(*a, *b, o), "edge {}-{} crosses {:?}", a, b, o);
            }
        }
        prop_assert_eq!(run.result.path[0], s.start);
        if run.result.outcome == Outcome::Reached {
            prop_assert_eq!(run.result.path[run.result.path.len() - 1], s.goal);
        }
        prop_assert!((run.result.metrics.length - path_length(&run.result.path)).abs() < 1e-9 * (1.0 + run.result.metrics.length));
    }

    #[test]
    fn arbitrary_json_never_panics(text in "\\PC{0,200}") {
        let _ = Scenario::from_json(&text);
    }
}

/// Discs of 0.3 m wandering a 12 x 12 m map in straight lines (bouncing off its sides) while
/// the vehicle's disc (0.2-0.8 m) crosses it diagonally.
fn wanderers() -> impl Strategy<Value = Scenario> {
    (
        prop::collection::vec(
            (
                1.0f64..11.0,
                1.0f64..11.0,
                0.0f64..std::f64::consts::TAU,
                0.3f64..1.5,
            ),
            3..12,
        ),
        0.2f64..0.8,
    )
        .prop_filter_map("start and goal clear of the discs", |(discs, r)| {
            let mut s = Scenario::from_json(
                r#"{"bounds": [0, 0, 12, 12], "start": [1, 1], "goal": [11, 11]}"#,
            )
            .ok()?;
            s.params.robot_radius = r;
            s.params.max_iterations = 20_000;
            for (x, y, a, v) in discs {
                s.obstacles.push(Obstacle::new(x, y, 0.3));
                s.velocities.push(DVec2::from_angle(a) * v);
            }
            s.validate().ok().map(|_| s)
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    /// A reported strict success never has the vehicle's disc overlapping a real disc at the
    /// time of any path point (positions from the scene's discs, not their inflated copies).
    #[test]
    fn a_strict_success_among_moving_discs_never_overlaps_one(s in wanderers()) {
        let r = s.params.robot_radius;
        for imp in [Toggles::TRADITIONAL, Toggles::IMPROVED] {
            let res = plan(&s, imp).unwrap();
            if !res.metrics.strict_success {
                continue;
            }
            for (q, t) in res.path.iter().zip(&res.times) {
                for o in apf::vehicle::obstacles_at(&s.obstacles, &s.velocities, &s.bounds_rect(), *t) {
                    let gap = apf::geometry::distance_point_circle(*q, &o) - r;
                    prop_assert!(
                        gap >= -1e-9,
                        "{}: reported a strict success, yet at t = {} s the vehicle at {} overlaps the disc at {} by {} m",
                        imp.label(), t, q, o.center, -gap
                    );
                }
            }
        }
    }
}

proptest! {
    /// The hot folds' `min_num` / `max_num` give `f64::min` / `f64::max` for any first
    /// argument that is not NaN and any second one (NaN, infinities and signed zeros included;
    /// zeros of either sign compare equal, which is all the planners ask of them).
    #[test]
    fn min_num_and_max_num_are_f64_min_and_max(
        a in prop_oneof![any::<f64>().prop_filter("not NaN", |a| !a.is_nan()), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(0.0), Just(-0.0)],
        b in prop_oneof![any::<f64>(), Just(f64::NAN), Just(f64::INFINITY), Just(0.0), Just(-0.0)],
    ) {
        use apf::geometry::{max_num, min_num};
        prop_assert_eq!(min_num(a, b), a.min(b), "min_num({}, {})", a, b);
        prop_assert_eq!(max_num(a, b), a.max(b), "max_num({}, {})", a, b);
    }
}
