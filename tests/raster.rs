//! The per-obstacle raster ([`apf::raster::Raster`]) against the point-wise field: the same
//! potential and force at every cell, for every field kind, on the paper's scenes and random
//! clouds, and colours equal to the exact ramp.

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::field::{force_breakdown, potential, FieldKind};
use apf::heatmap::{color_at, log_scale, scale_of};
use apf::random_field::{clutter_scenario, ClutterSpec};
use apf::raster::Raster;
use apf::spatial::ObstacleSet;
use apf::Scenario;
use common::{scenario, SCENARIOS};
use glam::DVec2;

const KINDS: [FieldKind; 3] = [
    FieldKind::Traditional,
    FieldKind::Improved,
    FieldKind::Bounded,
];

/// Sample `s` toward its goal on an `nx` x `ny` grid over its bounds.
fn sample_scene(r: &mut Raster, s: &Scenario, nx: usize, ny: usize, kind: FieldKind) {
    r.sample(
        &s.bounds_rect(),
        nx,
        ny,
        s.goal,
        &s.obstacles,
        &s.params,
        kind,
        false,
    )
    .expect("valid grid");
}

/// Relative closeness with an absolute floor, so huge values next to a surface compare by
/// their leading digits and zeros compare exactly enough.
fn close(a: f64, b: f64) -> bool {
    if a.is_infinite() || b.is_infinite() {
        return a == b;
    }
    (a - b).abs() <= 1e-11 * (1.0 + a.abs().max(b.abs()))
}

fn check_scene(s: &Scenario, nx: usize, ny: usize, target: DVec2, what: &str) {
    let set = ObstacleSet::new(&s.obstacles, s.params.rho0);
    let bounds = s.bounds_rect();
    let mut r = Raster::new();
    for kind in KINDS {
        r.sample(&bounds, nx, ny, target, &s.obstacles, &s.params, kind, true)
            .expect("valid grid");
        assert_eq!(r.potential.len(), nx * ny, "{what}: one potential per cell");
        assert_eq!(
            r.force.len(),
            2 * nx * ny,
            "{what}: two force components per cell"
        );
        let size = bounds.size();
        for j in 0..ny {
            for i in 0..nx {
                let q = DVec2::new(
                    bounds.min.x + (i as f64 + 0.5) * size.x / nx as f64,
                    bounds.max.y - (j as f64 + 0.5) * size.y / ny as f64,
                );
                let cell = j * nx + i;
                let u = potential(q, target, &set, &s.params, kind);
                let b = force_breakdown(q, target, &set, &s.params, kind);
                let f = b.total;
                // The sum cancels large terms near a balance point: compare against their size.
                let size = 1.0
                    + b.attractive.length()
                    + b.repulsive.length()
                    + b.rep1.length()
                    + b.rep2.length();
                assert!(
                    close(r.potential[cell], u),
                    "{what} {kind:?} cell ({i}, {j}) at {q}: raster potential {}, point-wise {u}",
                    r.potential[cell]
                );
                for (c, want) in [(0, f.x), (1, f.y)] {
                    let got = r.force[2 * cell + c];
                    assert!(
                        (got - want).abs() <= 1e-11 * size,
                        "{what} {kind:?} cell ({i}, {j}) at {q}: raster force[{c}] {got}, point-wise {want}"
                    );
                }
            }
        }
    }
}

#[test]
fn raster_equals_the_point_wise_field_on_every_paper_scene() {
    for (name, _) in SCENARIOS {
        let s = scenario(name);
        check_scene(&s, 61, 47, s.goal, name);
        // Toward a sub-goal-like target off the goal as well.
        check_scene(&s, 20, 33, s.start.lerp(s.goal, 0.4), name);
    }
}

#[test]
fn raster_equals_the_point_wise_field_on_random_clouds_and_other_exponents() {
    for seed in 0..4 {
        let spec = ClutterSpec {
            size: 30.0,
            density: 0.06,
            ..ClutterSpec::default()
        };
        let mut s = clutter_scenario(&spec, seed);
        s.params.n = [2.0, 3.0, 1.0, 2.5][seed as usize];
        s.params.rho0 = [3.0, 1.5, 6.0, 0.7][seed as usize];
        check_scene(&s, 40, 40, s.goal, &format!("cloud seed {seed}"));
    }
}

#[test]
fn raster_colours_equal_the_exact_ramp_within_one_lookup_step() {
    let s = scenario("s5_complex");
    let mut r = Raster::new();
    sample_scene(&mut r, &s, 128, 96, FieldKind::Improved);
    let scale = r.colorize();
    assert_eq!(
        scale,
        scale_of(&r.potential),
        "same scale as the sorting reference"
    );
    assert_eq!(r.rgba.len(), 4 * 128 * 96);
    for (k, &v) in r.potential.iter().enumerate() {
        let want = color_at(log_scale(v, scale));
        for (c, &w) in want.iter().enumerate() {
            let got = r.rgba[4 * k + c];
            assert!(
                got.abs_diff(w) <= 1,
                "cell {k} channel {c}: lookup colour {got}, exact {w}"
            );
        }
        assert_eq!(r.rgba[4 * k + 3], 255, "opaque");
    }
}

#[test]
fn raster_rejects_empty_and_huge_grids_and_reuses_its_buffers() {
    let s = scenario("s1_open");
    let mut r = Raster::new();
    let b = s.bounds_rect();
    for (nx, ny) in [(0, 5), (5, 0), (4096, 2)] {
        let e = r
            .sample(
                &b,
                nx,
                ny,
                s.goal,
                &s.obstacles,
                &s.params,
                FieldKind::Improved,
                false,
            )
            .expect_err("grid size out of range");
        assert!(e.to_string().contains("must be between 1 and"), "{e}");
    }
    sample_scene(&mut r, &s, 1, 1, FieldKind::Traditional);
    assert_eq!(r.potential.len(), 1);
    sample_scene(&mut r, &s, 64, 64, FieldKind::Traditional);
    let cap = r.potential.capacity();
    sample_scene(&mut r, &s, 64, 64, FieldKind::Improved);
    assert_eq!(
        r.potential.capacity(),
        cap,
        "no reallocation at a stable size"
    );
}

#[test]
fn dragging_one_obstacle_updates_the_sums_incrementally_to_the_fresh_result() {
    let spec = ClutterSpec {
        size: 30.0,
        density: 0.08,
        ..ClutterSpec::default()
    };
    let mut s = clutter_scenario(&spec, 3);
    let mut live = Raster::new();
    for step in 0..150 {
        // Move obstacle 0 (and every tenth frame a second one), as a drag does.
        s.obstacles[0].center.x += 0.05 * ((step % 7) as f64 - 3.0);
        s.obstacles[0].center.y += 0.04;
        if step % 10 == 0 {
            s.obstacles[5].radius = 0.3 + 0.01 * step as f64 % 1.0;
        }
        sample_scene(&mut live, &s, 90, 90, FieldKind::Improved);
        let mut fresh = Raster::new();
        sample_scene(&mut fresh, &s, 90, 90, FieldKind::Improved);
        for (k, (a, f)) in live.potential.iter().zip(&fresh.potential).enumerate() {
            assert_eq!(
                a.to_bits(),
                f.to_bits(),
                "frame {step}, cell {k}: incremental {a}, fresh {f} (must be bit for bit)"
            );
        }
    }
}

#[test]
fn a_shared_colour_scale_paints_on_the_given_ends_and_its_own_scale_changes_nothing() {
    let s = scenario("s5_complex");
    let mut r = Raster::new();
    sample_scene(&mut r, &s, 64, 48, FieldKind::Improved);
    let own = r.colorize();
    let own_rgba = r.rgba.clone();
    assert_eq!(
        r.colorize_on(Some(own)),
        own,
        "the field's own scale, given back"
    );
    assert_eq!(r.rgba, own_rgba, "the same scale paints the same picture");
    // A scale ten times wider: every pixel is at most as far up the ramp, and the legend ends
    // are the given ones.
    let wide = apf::heatmap::Scale {
        min: own.min,
        max: own.min + 10.0 * (own.max - own.min),
    };
    assert_eq!(r.colorize_on(Some(wide)), wide);
    let top = color_at(1.0);
    let saturated = |rgba: &[u8]| rgba.chunks_exact(4).filter(|p| p[..3] == top).count();
    assert!(
        saturated(&r.rgba) < saturated(&own_rgba),
        "a wider scale saturates fewer pixels ({} vs {})",
        saturated(&r.rgba),
        saturated(&own_rgba)
    );
    // A degenerate scale is ignored in favour of the field's own.
    let bad = apf::heatmap::Scale { min: 1.0, max: 1.0 };
    assert_eq!(r.colorize_on(Some(bad)), own);
}
