//! Ours: the decimated path the page draws (`apf::display::decimate`).

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::display::decimate;
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).length()
}

/// A path like a long run's: a smooth curve in small steps, then (`jitter`) a stretch of
/// random oscillation in place, which no simplification can shorten.
fn run(n: usize, seed: u64, jitter: bool) -> Vec<DVec2> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|i| {
            let t = i as f64 / n as f64;
            if t < 0.7 || !jitter {
                DVec2::new(t * 20.0, (t * 9.0).sin())
            } else {
                DVec2::new(
                    14.0 + rng.gen::<f64>() * 0.05,
                    0.8 + rng.gen::<f64>() * 0.05,
                )
            }
        })
        .collect()
}

#[test]
fn decimated_vertices_are_path_points_within_the_tolerance_and_keep_every_event() {
    for (n, tol, jitter) in [
        (50_000usize, 0.01, false),
        (50_000, 0.01, true),
        (3_000, 0.001, true),
        (10, 0.5, false),
    ] {
        let path = run(n, n as u64, jitter);
        let keep: Vec<usize> = (0..n).step_by(997).chain([n + 5]).collect();
        let idx = decimate(&path, &keep, tol);
        assert_eq!(idx.first(), Some(&0), "the start is drawn");
        assert_eq!(idx.last(), Some(&(n - 1)), "the end is drawn");
        assert!(idx.windows(2).all(|w| w[0] < w[1]), "indices ascend");
        for k in keep.iter().filter(|&&k| k < n) {
            assert!(
                idx.binary_search(k).is_ok(),
                "event step {k} survives decimation"
            );
        }
        // Every dropped point lies within the tolerance of the segment drawn over it.
        for w in idx.windows(2) {
            for p in &path[w[0] + 1..w[1]] {
                let d = distance_to_segment(*p, path[w[0]], path[w[1]]);
                assert!(
                    d <= tol + 1e-12,
                    "a dropped point {d} m off the drawn segment (tolerance {tol})"
                );
            }
        }
        if n > 1000 && !jitter {
            assert!(
                idx.len() < n / 50,
                "a long smooth path is drawn with few points ({} of {n})",
                idx.len()
            );
        }
    }
}

#[test]
fn a_straight_path_is_two_points_and_no_tolerance_keeps_all() {
    let line: Vec<DVec2> = (0..1000)
        .map(|i| DVec2::new(f64::from(i) * 0.01, 1.0))
        .collect();
    assert_eq!(decimate(&line, &[], 1e-6), vec![0, 999]);
    assert_eq!(decimate(&line, &[500], 1e-6), vec![0, 500, 999]);
    assert_eq!(decimate(&line, &[], 0.0).len(), 1000);
    assert_eq!(decimate(&line, &[], f64::NAN).len(), 1000);
    assert_eq!(decimate(&line[..1], &[], 0.1), vec![0]);
    assert!(decimate(&[], &[], 0.1).is_empty());
}
