//! The grid index and the R*-tree give exactly the answers of the linear scan.

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::{distance_point_circle, Bounds};
use apf::planner::plan_in;
use apf::rrt::rrt_in;
use apf::spatial::ObstacleSet;
use apf::{Obstacle, Params, Toggles};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A LiDAR-like cloud of `n` point and small-disc obstacles in a `size` square, kept clear of
/// start (1, 1) and goal (size-1, size-1).
fn cloud(n: usize, size: f64, seed: u64) -> Vec<Obstacle> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (s, g) = (DVec2::splat(1.0), DVec2::splat(size - 1.0));
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let c = DVec2::new(rng.gen::<f64>() * size, rng.gen::<f64>() * size);
        let r = if rng.gen::<f64>() < 0.5 {
            0.0
        } else {
            rng.gen::<f64>() * 0.3
        };
        if (c - s).length() - r > 0.8 && (c - g).length() - r > 0.8 {
            out.push(Obstacle::disc(c, r));
        }
    }
    out
}

#[test]
fn indexed_queries_match_the_linear_scan() {
    let obstacles = cloud(600, 40.0, 1);
    let fast = ObstacleSet::with_index(&obstacles, 3.0, true);
    let slow = ObstacleSet::with_index(&obstacles, 3.0, false);
    assert!(fast.is_indexed() && !slow.is_indexed());
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for _ in 0..2000 {
        // Also outside the cloud, where only the R*-tree can answer.
        let q = DVec2::new(
            rng.gen::<f64>() * 80.0 - 20.0,
            rng.gen::<f64>() * 80.0 - 20.0,
        );
        let exact = obstacles
            .iter()
            .map(|o| distance_point_circle(q, o))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(fast.nearest_distance(q), exact, "nearest surface from {q}");
        assert_eq!(slow.nearest_distance(q), exact);
        let b = q + DVec2::new(rng.gen::<f64>() - 0.5, rng.gen::<f64>() - 0.5) * 4.0;
        assert_eq!(
            fast.segment_free(q, b),
            slow.segment_free(q, b),
            "segment {q}-{b}"
        );
    }
}

#[test]
fn plans_through_the_index_are_identical_to_linear_plans() {
    for (n, seed) in [(60, 3), (400, 4), (1500, 5)] {
        let size = 30.0;
        let obstacles = cloud(n, size, seed);
        let bounds = Bounds::from_array([0.0, 0.0, size, size]);
        let (s, g) = (DVec2::splat(1.0), DVec2::splat(size - 1.0));
        let p = Params::default();
        let fast = ObstacleSet::with_index(&obstacles, p.rho0, true);
        let slow = ObstacleSet::with_index(&obstacles, p.rho0, false);
        for t in Toggles::all_combinations() {
            let a = plan_in(s, g, &bounds, &fast, &p, t);
            let b = plan_in(s, g, &bounds, &slow, &p, t);
            let what = format!("{n} obstacles, {}", t.label());
            assert_eq!(a.outcome, b.outcome, "{what}: outcome");
            assert_eq!(a.path, b.path, "{what}: path bit for bit");
            assert_eq!(a.steps, b.steps, "{what}: steps");
            assert_eq!(a.events, b.events, "{what}: events");
            assert_eq!(
                a.metrics.min_clearance, b.metrics.min_clearance,
                "{what}: clearance"
            );
        }
        let a = rrt_in(s, g, &bounds, &fast, &p, 11);
        let b = rrt_in(s, g, &bounds, &slow, &p, 11);
        assert_eq!(a.result.path, b.result.path, "{n} obstacles: RRT path");
        assert_eq!(a.tree, b.tree, "{n} obstacles: RRT tree");
    }
}

/// The collision judge without square roots decides as the surface distance does, also for
/// points on and a hair off a circle (ours: the faithful planner's per-step cost).
#[test]
fn touches_decides_as_the_nearest_distance_does() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    for n in [5, 60, 300] {
        let discs: Vec<Obstacle> = (0..n)
            .map(|k| {
                Obstacle::new(
                    rng.gen::<f64>() * 20.0,
                    rng.gen::<f64>() * 20.0,
                    if k % 7 == 0 { 0.0 } else { rng.gen::<f64>() },
                )
            })
            .collect();
        let set = ObstacleSet::new(&discs, 1.5);
        for k in 0..20_000 {
            let q = if k % 2 == 0 {
                glam::DVec2::new(rng.gen::<f64>() * 20.0, rng.gen::<f64>() * 20.0)
            } else {
                // On a circle, or within a few ulps of it.
                let o = &discs[rng.gen_range(0..n)];
                let a = rng.gen::<f64>() * std::f64::consts::TAU;
                let r = o.radius * (1.0 + (rng.gen_range(-4..=4) as f64) * f64::EPSILON);
                o.center + glam::DVec2::new(a.cos(), a.sin()) * r
            };
            assert_eq!(
                set.touches(q),
                set.nearest_distance_capped(q) <= 0.0,
                "touches({q}) among {n} discs"
            );
        }
    }
}
