//! Metrics on hand-made paths.

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::metrics::{min_clearance, path_length, smoothness, wrap_angle, Metrics};
use apf::spatial::ObstacleSet;
use apf::Obstacle;
use common::assert_close;
use glam::DVec2;
use std::f64::consts::{FRAC_PI_2, PI};

fn pts(p: &[(f64, f64)]) -> Vec<DVec2> {
    p.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

#[test]
fn straight_line_has_its_length_and_no_turns() {
    let p = pts(&[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)]);
    assert_close(path_length(&p), 3.0 * 2f64.sqrt(), 1e-12, "length");
    assert_close(smoothness(&p), 0.0, 1e-12, "smoothness");
}

#[test]
fn right_angle_turns_by_half_pi() {
    let p = pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)]);
    assert_close(path_length(&p), 2.0, 1e-12, "length");
    assert_close(smoothness(&p), FRAC_PI_2, 1e-12, "smoothness");
}

#[test]
fn zig_zag_sums_absolute_turns() {
    // Headings +45, -45, +45 degrees: two turns of 90 degrees each.
    let p = pts(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0), (3.0, 1.0)]);
    assert_close(smoothness(&p), PI, 1e-12, "smoothness");
    assert_close(path_length(&p), 3.0 * 2f64.sqrt(), 1e-12, "length");
}

#[test]
fn turn_across_the_angle_seam_is_wrapped() {
    // Heading from 170 to -170 degrees is a 20 degree turn, not 340.
    let a = 170f64.to_radians();
    let b = (-170f64).to_radians();
    let p = vec![
        DVec2::ZERO,
        DVec2::new(a.cos(), a.sin()),
        DVec2::new(a.cos() + b.cos(), a.sin() + b.sin()),
    ];
    assert_close(smoothness(&p), 20f64.to_radians(), 1e-9, "wrapped turn");
    assert_close(wrap_angle(3.0 * PI), PI, 1e-12, "wrap 3 pi");
}

#[test]
fn repeated_points_do_not_count_as_turns() {
    let p = pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 0.0), (2.0, 0.0)]);
    assert_close(
        smoothness(&p),
        0.0,
        1e-12,
        "smoothness with a repeated point",
    );
}

#[test]
fn clearance_is_the_smallest_surface_distance_start_included() {
    let obstacles = [Obstacle::new(0.0, 3.0, 1.0), Obstacle::new(10.0, 0.0, 0.0)];
    let set = ObstacleSet::new(&obstacles, 3.0);
    let p = pts(&[(0.0, 0.5), (5.0, 0.0), (9.0, 0.0)]);
    // Start: 2.5 - 1 = 1.5 to the disc; last point: 1.0 to the point obstacle.
    assert_close(min_clearance(&p, &set).unwrap(), 1.0, 1e-12, "clearance");
    let bounds = apf::geometry::Bounds::from_array([-1.0, -1.0, 12.0, 5.0]);
    let m = Metrics::of_path(&p, &set, &bounds, glam::DVec2::new(9.0, 0.0), true, 0.0);
    assert_eq!(m.steps, 2);
    assert!(m.success);
    assert!(
        m.strict_success,
        "inside the bounds and clear of every disc"
    );
    assert_eq!(m.goal_gap, 0.0);
}

#[test]
fn honest_flags_catch_a_path_that_leaves_the_map_or_cuts_a_disc() {
    let obstacles = [Obstacle::new(5.0, 0.0, 1.0)];
    let set = ObstacleSet::new(&obstacles, 3.0);
    let bounds = apf::geometry::Bounds::from_array([0.0, -3.0, 10.0, 3.0]);
    let goal = glam::DVec2::new(9.0, 0.0);
    // Both points are outside the disc, but the segment between them crosses it.
    let cut = pts(&[(3.0, 0.5), (7.0, 0.5), (9.0, 0.0)]);
    let m = Metrics::of_path(&cut, &set, &bounds, goal, true, 0.0);
    assert!(
        !m.segments_clear,
        "the segment (3, 0.5)-(7, 0.5) enters the disc"
    );
    assert!(
        !m.strict_success,
        "a success that cuts a disc is not a strict success"
    );
    let outside = pts(&[(1.0, 0.0), (1.0, 4.0), (9.0, 0.4)]);
    let m = Metrics::of_path(&outside, &set, &bounds, goal, true, 0.0);
    assert_eq!(m.points_outside, 1, "(1, 4) lies above the bounds");
    assert!(!m.inside_bounds && !m.strict_success);
    let mut m = Metrics::of_path(&outside, &set, &bounds, goal, true, 0.0);
    m.set_yardstick(Some(8.0));
    assert_close(
        m.length_ratio.unwrap(),
        (m.length + 0.4) / 8.0,
        1e-12,
        "ratio counts the gap left to the goal",
    );
}
