//! Ours: `robust` and `guided` with a LiDAR — discs perceived from hit points
//! (`apf::perception::discs`), and the planners driving on them.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::{distance_point_circle, Obstacle};
use apf::params::Params;
use apf::perception::discs::{discs_from_scan, fit_circle, DiscMap};
use apf::planners::{run, Planner};
use apf::random_field::{random_scenario, FieldSpec};
use apf::world::lidar_scan;
use glam::DVec2;

fn lidar(beams: usize, noise: f64) -> Params {
    Params {
        sensor_range: 5.0,
        lidar_beams: beams,
        lidar_noise: noise,
        ..Default::default()
    }
}

#[test]
fn the_least_squares_circle_recovers_a_circle_from_points_on_an_arc() {
    let c = DVec2::new(2.0, -1.0);
    let pts: Vec<DVec2> = (0..7)
        .map(|k| c + DVec2::from_angle(0.3 + 0.1 * f64::from(k)) * 0.8)
        .collect();
    let (fc, r) = fit_circle(&pts).expect("an arc has a circle");
    assert!((fc - c).length() < 1e-9, "centre {fc:?}, expected {c:?}");
    assert!((r - 0.8).abs() < 1e-9, "radius {r}, expected 0.8");
    assert!(
        fit_circle(&[DVec2::ZERO, DVec2::X, DVec2::X * 2.0]).is_none(),
        "collinear points have no circle"
    );
}

/// Every true surface point a beam reaches lies inside (or on) a perceived disc, with noise
/// too: the map never shows free space where a disc is.
#[test]
fn perceived_discs_cover_the_surface_the_beams_hit() {
    let truth = vec![
        Obstacle::new(3.0, 0.0, 1.0),
        Obstacle::new(0.0, 2.5, 0.4),
        Obstacle::new(-2.0, -2.0, 0.3),
        Obstacle::new(-2.55, -2.0, 0.3),
    ];
    for noise in [0.0, 0.01, 0.02] {
        let p = lidar(360, noise);
        let q = DVec2::new(0.0, -0.5);
        let exact = lidar_scan(q, &truth, &lidar(360, 0.0), 0);
        let hits = lidar_scan(q, &truth, &p, 0);
        let discs = discs_from_scan(q, &hits, &p);
        assert!(!discs.is_empty(), "discs perceived at noise {noise}");
        for d in &discs {
            assert!(
                distance_point_circle(q, d) > 0.0,
                "the vehicle is outside every perceived disc (noise {noise}): {d:?}"
            );
        }
        let uncovered: Vec<DVec2> = exact
            .iter()
            .copied()
            .filter(|s| {
                !discs
                    .iter()
                    .any(|d| (*s - d.center).length() <= d.radius + 1e-9)
            })
            .collect();
        // With noise a rare hit may fall more than three deviations inside the surface.
        let allowed = if noise == 0.0 { 0 } else { exact.len() / 100 };
        assert!(
            uncovered.len() <= allowed,
            "at noise {noise}, {} of {} surface points lie outside every perceived disc (at most {allowed}): {:?}",
            uncovered.len(),
            exact.len(),
            &uncovered[..uncovered.len().min(5)]
        );
    }
}

#[test]
fn the_map_keeps_what_it_saw_and_adds_only_new_surface() {
    let truth = vec![Obstacle::new(3.0, 0.0, 1.0)];
    let p = lidar(180, 0.0);
    let mut map = DiscMap::new();
    let q = DVec2::new(0.0, 0.0);
    let first = map.update(q, &lidar_scan(q, &truth, &p, 0), &p);
    assert!(!first.is_empty(), "the first scan adds discs");
    let again = map.update(q, &lidar_scan(q, &truth, &p, 1), &p);
    assert!(
        again.is_empty(),
        "the same view again adds nothing: {again:?}"
    );
    let n = map.discs().len();
    let q2 = DVec2::new(3.0, -2.5);
    map.update(q2, &lidar_scan(q2, &truth, &p, 2), &p);
    assert!(map.discs().len() >= n, "discs are only ever added");
    assert_eq!(
        &map.discs()[..n],
        &first[..],
        "earlier discs keep their places"
    );
}

#[test]
fn robust_and_guided_drive_on_a_lidar_and_never_touch_a_disc() {
    // The paper's random fields (section 4.7), a 180-beam LiDAR reaching 4 m, 1 cm noise.
    let mut reached = [0; 2];
    let fields = 30;
    for seed in 0..fields {
        let mut s = random_scenario(&FieldSpec::default(), seed);
        s.params.sensor_range = 4.0;
        s.params.lidar_beams = 180;
        s.params.lidar_noise = 0.01;
        for (k, planner) in [Planner::Robust, Planner::Guided].into_iter().enumerate() {
            let r = run(&s, planner, None, seed)
                .expect("our planners run on a LiDAR")
                .result;
            assert!(
                r.metrics.segments_clear && r.metrics.min_clearance.is_some_and(|c| c > 0.0),
                "field {seed}, {}: no segment touches a disc (clearance {:?})",
                planner.name(),
                r.metrics.min_clearance
            );
            reached[k] += usize::from(r.metrics.strict_success);
        }
    }
    for (k, name) in ["robust", "guided"].iter().enumerate() {
        assert!(
            reached[k] * 100 >= 95 * fields as usize,
            "{name} reaches at least 95 % of the fields on a LiDAR (got {} of {fields})",
            reached[k]
        );
    }
}
