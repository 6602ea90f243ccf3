//! Force equations against hand-computed values, gradients against finite differences,
//! Theorem 1, and the traditional field's failure at a GNRON goal.

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::field::{
    attractive_force, attractive_potential, force_breakdown, potential, repulsive_force_improved,
    repulsive_force_traditional, repulsive_potential_improved, repulsive_potential_traditional,
    FieldKind,
};
use apf::spatial::ObstacleSet;
use apf::{Obstacle, Params};
use common::{assert_close, assert_vec_close, scenario};
use glam::DVec2;

const OBS: Obstacle = Obstacle::disc(DVec2::ZERO, 1.0);

#[test]
fn attractive_force_and_potential_match_eq_1_and_2() {
    let q = DVec2::new(3.0, 0.0);
    let goal = DVec2::new(3.0, 4.0);
    assert_vec_close(
        attractive_force(q, goal, 5.0),
        DVec2::new(0.0, 20.0),
        1e-12,
        "F_att = -k_att (q - goal)",
    );
    assert_close(attractive_potential(q, goal, 5.0), 40.0, 1e-12, "U_att");
}

#[test]
fn traditional_repulsion_matches_eq_3_and_4_by_hand() {
    // rho = |(3,0)| - 1 = 2; k_rep (1/2 - 1/3) / 2^2 = 80 * (1/6) / 4 = 10/3.
    let q = DVec2::new(3.0, 0.0);
    let f = repulsive_force_traditional(q, &OBS, 80.0, 3.0);
    assert_vec_close(f, DVec2::new(10.0 / 3.0, 0.0), 1e-12, "Eq. 4 force");
    let u = repulsive_potential_traditional(q, &OBS, 80.0, 3.0);
    assert_close(u, 0.5 * 80.0 / 36.0, 1e-12, "Eq. 3 potential");
}

#[test]
fn repulsion_is_zero_outside_influence_and_inside_obstacle() {
    let far = DVec2::new(4.5, 0.0); // rho = 3.5 > rho0
    assert_eq!(
        repulsive_force_traditional(far, &OBS, 80.0, 3.0),
        DVec2::ZERO
    );
    let inside = DVec2::new(0.5, 0.0); // rho < 0
    assert_eq!(
        repulsive_force_traditional(inside, &OBS, 80.0, 3.0),
        DVec2::ZERO
    );
    let (a, b) = repulsive_force_improved(far, &OBS, DVec2::new(9.0, 9.0), 80.0, 3.0, 2.0);
    assert_eq!((a, b), (DVec2::ZERO, DVec2::ZERO));
}

#[test]
fn improved_repulsion_matches_eq_7_and_8_by_hand_for_n_2_and_3() {
    let q = DVec2::new(3.0, 0.0);
    let goal = DVec2::new(3.0, 4.0); // rho_g = 4, grad rho_g = (0, -1)
                                     // n = 2: rep1 = 80 (1/6) 16 / 4 = 160/3 along +x; rep2 = -(80/36) (q - goal) = (0, 80/9).
    let (r1, r2) = repulsive_force_improved(q, &OBS, goal, 80.0, 3.0, 2.0);
    assert_vec_close(r1, DVec2::new(160.0 / 3.0, 0.0), 1e-10, "Eq. 7, n = 2");
    assert_vec_close(r2, DVec2::new(0.0, 80.0 / 9.0), 1e-10, "Eq. 8, n = 2");
    // n = 3: rep1 = 80 (1/6) 64 / 4 = 640/3; rep2 = -(3/2) 80 (1/36) 16 (0, -1) = (0, 160/3).
    let (r1, r2) = repulsive_force_improved(q, &OBS, goal, 80.0, 3.0, 3.0);
    assert_vec_close(r1, DVec2::new(640.0 / 3.0, 0.0), 1e-9, "Eq. 7, n = 3");
    assert_vec_close(r2, DVec2::new(0.0, 160.0 / 3.0), 1e-9, "Eq. 8, n = 3");
    let u = repulsive_potential_improved(q, &OBS, goal, 80.0, 3.0, 2.0);
    assert_close(u, 0.5 * 80.0 / 36.0 * 16.0, 1e-10, "Eq. 5 potential");
}

/// Central finite difference of the total potential.
fn numeric_gradient(f: impl Fn(DVec2) -> f64, q: DVec2) -> DVec2 {
    let h = 1e-6;
    DVec2::new(
        (f(q + DVec2::X * h) - f(q - DVec2::X * h)) / (2.0 * h),
        (f(q + DVec2::Y * h) - f(q - DVec2::Y * h)) / (2.0 * h),
    )
}

#[test]
fn force_is_the_negated_gradient_of_the_potential_for_both_fields() {
    let obstacles = [
        Obstacle::new(5.0, 5.0, 1.0),
        Obstacle::new(8.0, 4.0, 0.5),
        Obstacle::new(6.0, 8.0, 0.0),
    ];
    let set = ObstacleSet::new(&obstacles, 3.0);
    let goal = DVec2::new(9.0, 9.0);
    for n in [2.0, 3.0, 2.5] {
        let params = Params {
            n,
            ..Params::default()
        };
        for kind in [FieldKind::Traditional, FieldKind::Improved] {
            for q in [
                DVec2::new(3.5, 4.0),
                DVec2::new(6.3, 6.1),
                DVec2::new(7.0, 5.2),
                DVec2::new(5.2, 8.4),
                DVec2::new(8.7, 8.1),
            ] {
                let f = force_breakdown(q, goal, &set, &params, kind).total;
                let g = numeric_gradient(|p| potential(p, goal, &set, &params, kind), q);
                let tol = 1e-5 * f.length().max(1.0);
                assert_vec_close(
                    -g,
                    f,
                    tol,
                    &format!("-grad U vs F, {kind:?}, n = {n}, at {q}"),
                );
            }
        }
    }
}

#[test]
fn theorem_1_improved_repulsion_is_exactly_zero_at_the_goal() {
    let goal = DVec2::new(10.0, 10.0);
    let obstacles = [
        Obstacle::new(11.5, 10.0, 0.5),
        Obstacle::new(10.0, 8.8, 0.3),
        Obstacle::new(8.0, 11.0, 0.0),
    ];
    let set = ObstacleSet::new(&obstacles, 3.0);
    for n in [2.0, 3.0] {
        let params = Params {
            n,
            ..Params::default()
        };
        for o in &obstacles {
            let (r1, r2) = repulsive_force_improved(goal, o, goal, 80.0, 3.0, n);
            assert_eq!(r1, DVec2::ZERO, "Eq. 7 at the goal, n = {n}");
            assert_eq!(r2, DVec2::ZERO, "Eq. 8 at the goal, n = {n}");
        }
        let b = force_breakdown(goal, goal, &set, &params, FieldKind::Improved);
        assert_eq!(
            b.repulsive,
            DVec2::ZERO,
            "total improved repulsion, n = {n}"
        );
        assert_eq!(b.total, DVec2::ZERO, "resultant at the goal, n = {n}");
        // Nearby it shrinks at least linearly with the distance to the goal, O(rho_g^(n-1)).
        let at = |d: f64| {
            force_breakdown(
                goal + DVec2::splat(d),
                goal,
                &set,
                &params,
                FieldKind::Improved,
            )
            .repulsive
            .length()
        };
        let (a, b) = (at(1e-3), at(1e-6));
        assert!(
            b > 0.0 && a / b > 900.0,
            "repulsion 1 mm: {a}, 1 um: {b}; expected ratio >= 900"
        );
    }
}

#[test]
fn traditional_field_has_nonzero_force_at_the_gnron_goal() {
    let s = scenario("s2_gnron");
    let set = ObstacleSet::new(&s.obstacles, s.params.rho0);
    let b = force_breakdown(s.goal, s.goal, &set, &s.params, FieldKind::Traditional);
    // At the goal F_att = 0, so the resultant is the repulsion; it must push the equilibrium
    // beyond the goal tolerance: |F_rep| > k_att * goal_tolerance.
    let needed = s.params.k_att * s.params.goal_tolerance;
    assert!(
        b.total.length() > needed,
        "traditional resultant at the S2 goal is {}, expected more than {needed}",
        b.total.length()
    );
    let improved = force_breakdown(s.goal, s.goal, &set, &s.params, FieldKind::Improved);
    assert_eq!(
        improved.total,
        DVec2::ZERO,
        "improved resultant at the S2 goal"
    );
}

#[test]
fn breakdown_parts_add_up() {
    let obstacles = [Obstacle::new(5.0, 5.0, 1.0), Obstacle::new(7.0, 5.5, 0.5)];
    let set = ObstacleSet::new(&obstacles, 3.0);
    let q = DVec2::new(6.0, 7.0);
    let goal = DVec2::new(12.0, 12.0);
    let b = force_breakdown(q, goal, &set, &Params::default(), FieldKind::Improved);
    assert_vec_close(
        b.rep1 + b.rep2,
        b.repulsive,
        1e-9,
        "rep1 + rep2 = repulsive",
    );
    assert_vec_close(
        b.attractive + b.repulsive,
        b.total,
        1e-9,
        "att + rep = total",
    );
    let t = force_breakdown(q, goal, &set, &Params::default(), FieldKind::Traditional);
    assert_eq!(
        (t.rep1, t.rep2),
        (DVec2::ZERO, DVec2::ZERO),
        "traditional has no Eq. 7/8 parts"
    );
}

#[test]
fn the_chart_profile_is_the_potential_and_force_magnitude_at_each_point() {
    let s = scenario("s3_u_trap");
    let set = ObstacleSet::new(&s.obstacles, s.params.rho0);
    let path = [s.start, DVec2::new(5.0, 5.0), DVec2::new(7.5, 6.0)];
    let sub = DVec2::new(2.0, 9.0);
    // The second and third points head for a sub-goal: a shorter target list repeats its last.
    let targets = [s.goal, sub];
    for kind in [
        FieldKind::Traditional,
        FieldKind::Improved,
        FieldKind::Bounded,
    ] {
        let got = apf::field::profile(&path, &targets, &set, &s.params, kind);
        assert_eq!(got.len(), 6, "two numbers per point");
        for (i, q) in path.iter().enumerate() {
            let t = if i == 0 { s.goal } else { sub };
            assert_eq!(
                got[2 * i],
                potential(*q, t, &set, &s.params, kind),
                "U at point {i}"
            );
            let f = force_breakdown(*q, t, &set, &s.params, kind).total.length();
            assert_eq!(got[2 * i + 1], f, "|F| at point {i}");
        }
    }
    assert!(
        apf::field::profile(&path, &[], &set, &s.params, FieldKind::Improved).is_empty(),
        "no target: no profile"
    );
}
