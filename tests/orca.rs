//! ORCA (ours, `apf::orca`) against the conditions of reciprocal velocity obstacles (van den
//! Berg et al. 2009): the half-planes of a pair are reciprocal, velocities chosen inside them
//! keep the pair apart for the whole horizon, the preferred velocity is kept when it is
//! allowed, the solver's answer is optimal against a brute-force search, and a crowd swapping
//! across a circle never overlaps.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::orca::{half_plane, half_planes, solve, toward, velocity, Agent, Crowd, Settings};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn random_pair(rng: &mut ChaCha8Rng) -> (Agent, Agent) {
    let disc = |rng: &mut ChaCha8Rng| Agent {
        position: DVec2::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0)),
        velocity: DVec2::new(rng.gen_range(-1.5..1.5), rng.gen_range(-1.5..1.5)),
        radius: rng.gen_range(0.1..0.6),
    };
    loop {
        let (a, b) = (disc(rng), disc(rng));
        if (a.position - b.position).length() > a.radius + b.radius + 1e-3 {
            return (a, b);
        }
    }
}

/// The closest the pair comes over `[0, tau]` moving at `va` and `vb`.
fn closest(a: &Agent, va: DVec2, b: &Agent, vb: DVec2, tau: f64) -> f64 {
    let p = b.position - a.position;
    let v = vb - va;
    let t = if v.length_squared() > 0.0 {
        (-p.dot(v) / v.length_squared()).clamp(0.0, tau)
    } else {
        0.0
    };
    (p + v * t).length()
}

#[test]
fn the_half_planes_of_a_pair_are_reciprocal() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..2000 {
        let (a, b) = random_pair(&mut rng);
        let ha = half_plane(&a, &b, 5.0, 0.25);
        let hb = half_plane(&b, &a, 5.0, 0.25);
        let (ua, ub) = (ha.point - a.velocity, hb.point - b.velocity);
        assert!(
            (ha.direction + hb.direction).length() < 1e-9 && (ua + ub).length() < 1e-9,
            "ORCA_A|B and ORCA_B|A must mirror each other (opposite directions, u/2 and -u/2): {ha:?} {hb:?} for {a:?} {b:?}"
        );
        assert!(
            (ha.direction.length() - 1.0).abs() < 1e-9,
            "a unit direction"
        );
    }
}

#[test]
fn velocities_inside_both_half_planes_keep_the_pair_apart_for_the_horizon() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let tau = 5.0;
    for _ in 0..2000 {
        let (a, b) = random_pair(&mut rng);
        let (pa, pb) = (
            DVec2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)),
            DVec2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)),
        );
        // A generous top speed, so each half-plane leaves room.
        let va = velocity(&a, &[b], pa, 10.0, tau, 0.25);
        let vb = velocity(&b, &[a], pb, 10.0, tau, 0.25);
        let gap = closest(&a, va, &b, vb, tau);
        assert!(
            gap >= a.radius + b.radius - 1e-6,
            "after ORCA the pair must stay apart for {tau} s: closest {gap} < {} ({a:?} {b:?} -> {va} {vb})",
            a.radius + b.radius
        );
    }
}

#[test]
fn an_allowed_preferred_velocity_is_kept() {
    // Two agents far apart and moving apart: nothing to avoid.
    let a = Agent {
        position: DVec2::new(0.0, 0.0),
        velocity: DVec2::new(-1.0, 0.0),
        radius: 0.3,
    };
    let b = Agent {
        position: DVec2::new(3.0, 0.0),
        velocity: DVec2::new(1.0, 0.0),
        radius: 0.3,
    };
    let v = velocity(&a, &[b], DVec2::new(-1.0, 0.2), 2.0, 5.0, 0.25);
    assert!(
        (v - DVec2::new(-1.0, 0.2)).length() < 1e-12,
        "the preferred velocity satisfies every half-plane, so it is the answer; got {v}"
    );
    // Too fast a preference is cut to the top speed along its direction.
    let v = velocity(&a, &[], DVec2::new(-3.0, 4.0), 1.0, 5.0, 0.25);
    assert!((v - DVec2::new(-0.6, 0.8)).length() < 1e-12, "got {v}");
}

#[test]
fn head_on_agents_turn_aside_to_opposite_sides() {
    let a = Agent {
        position: DVec2::new(-2.0, 0.0),
        velocity: DVec2::new(1.0, 0.0),
        radius: 0.3,
    };
    let b = Agent {
        position: DVec2::new(2.0, 0.001),
        velocity: DVec2::new(-1.0, 0.0),
        radius: 0.3,
    };
    let va = velocity(&a, &[b], DVec2::new(1.0, 0.0), 1.0, 5.0, 0.25);
    let vb = velocity(&b, &[a], DVec2::new(-1.0, 0.0), 1.0, 5.0, 0.25);
    assert!(
        va.y * vb.y < 0.0,
        "reciprocity: each takes half the dodge, to opposite sides; got {va} and {vb}"
    );
    assert!(
        (va + vb).length() < 1e-9,
        "the symmetric pair dodges symmetrically: {va} {vb}"
    );
}

/// The largest violation of `lines` at `v`.
fn worst(lines: &[apf::orca::HalfPlane], v: DVec2) -> f64 {
    lines.iter().map(|l| l.violation(v)).fold(0.0, f64::max)
}

#[test]
fn the_solver_is_optimal_against_a_brute_force_search() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let speed = 1.0;
    // Candidate velocities: a fine polar grid over the speed disc.
    let grid: Vec<DVec2> = (0..=200)
        .flat_map(|i| {
            (0..360).map(move |k| {
                DVec2::from_angle(f64::from(k).to_radians()) * speed * f64::from(i) / 200.0
            })
        })
        .collect();
    for case in 0..300 {
        let me = Agent {
            position: DVec2::ZERO,
            velocity: DVec2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)),
            radius: 0.3,
        };
        let others: Vec<Agent> = (0..rng.gen_range(1..8))
            .map(|_| Agent {
                position: DVec2::from_angle(rng.gen_range(0.0..std::f64::consts::TAU))
                    * rng.gen_range(0.7..3.0),
                velocity: DVec2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)),
                radius: 0.3,
            })
            .collect();
        let preferred = DVec2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0));
        let lines = half_planes(&me, &others, 5.0, 0.25);
        let v = solve(&lines, preferred, speed);
        assert!(v.length() <= speed + 1e-9, "within the top speed: {v}");
        let feasible: Vec<&DVec2> = grid.iter().filter(|c| worst(&lines, **c) <= 0.0).collect();
        if feasible.is_empty() {
            // Infeasible: the answer violates the worst half-plane no more than any candidate.
            let best = grid
                .iter()
                .map(|c| worst(&lines, *c))
                .fold(f64::INFINITY, f64::min);
            assert!(
                worst(&lines, v) <= best + 1e-6,
                "case {case}: with no velocity allowed ORCA minimises the worst violation: {} > {best}",
                worst(&lines, v)
            );
        } else {
            assert!(
                worst(&lines, v) <= 1e-9,
                "case {case}: feasible, so the answer must be inside every half-plane"
            );
            let best = feasible
                .iter()
                .map(|c| (**c - preferred).length())
                .fold(f64::INFINITY, f64::min);
            assert!(
                (v - preferred).length() <= best + 1e-9,
                "case {case}: the answer must be the allowed velocity closest to the preferred one: {} > {best}",
                (v - preferred).length()
            );
        }
    }
}

#[test]
fn a_crowd_swapping_across_a_circle_with_safety_space_never_touches_and_arrives() {
    let n = 20;
    let radius = 0.3;
    let starts: Vec<DVec2> = (0..n)
        .map(|i| {
            // A little asymmetry: an exactly symmetric circle is ORCA's known deadlock.
            let a = std::f64::consts::TAU * i as f64 / n as f64 + 0.02 * (7.0 * i as f64).sin();
            DVec2::from_angle(a) * 6.0
        })
        .collect();
    let mut crowd = Crowd {
        agents: starts
            .iter()
            .map(|p| Agent {
                position: *p,
                velocity: DVec2::ZERO,
                // CrowdNav's ORCA keeps 0.15 m of safety space and 0.01 m more.
                radius: radius + 0.16,
            })
            .collect(),
        max_speeds: vec![1.0; n],
        settings: Settings::default(),
    };
    let mut closest_pair = f64::INFINITY;
    for _ in 0..400 {
        let before: Vec<DVec2> = crowd.agents.iter().map(|a| a.position).collect();
        let preferred: Vec<DVec2> = crowd
            .agents
            .iter()
            .zip(&starts)
            .map(|(a, s)| toward(a.position, -*s, 1.0))
            .collect();
        crowd.step(&preferred);
        // Each agent moves straight within a step: check the closest approach of every pair
        // over the step, not only at its ends.
        for i in 0..n {
            for j in i + 1..n {
                let (a, b) = (&crowd.agents[i], &crowd.agents[j]);
                let start_a = Agent {
                    position: before[i],
                    ..*a
                };
                let start_b = Agent {
                    position: before[j],
                    ..*b
                };
                let gap = closest(&start_a, a.velocity, &start_b, b.velocity, 0.25);
                closest_pair = closest_pair.min(gap);
            }
        }
    }
    assert!(
        closest_pair >= 2.0 * radius,
        "humans of {radius} m must never overlap while swapping; closest centres {closest_pair} m"
    );
    for (a, s) in crowd.agents.iter().zip(&starts) {
        assert!(
            (a.position + *s).length() < 0.1,
            "every agent reaches the opposite point within 100 s: {} is {} m off",
            a.position,
            (a.position + *s).length()
        );
    }
}
