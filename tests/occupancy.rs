//! The physical laser and the occupancy grid: the scan against a brute-force ray
//! cast, the grid's update against a brute-force reference, the discs it gives the planners,
//! and a BARN gap that noise must not close.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use std::collections::{HashMap, HashSet};

use apf::geometry::Obstacle;
use apf::params::Params;
use apf::perception::occupancy::{OccupancyGrid, L_HIT, L_MAX, L_MIN, L_MISS, L_OCCUPIED};
use apf::world::{beam_angle, laser_scan, Beam, Scan};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn laser(beams: usize, fov: f64, range: f64) -> Params {
    Params {
        lidar_beams: beams,
        lidar_fov: fov,
        sensor_range: range,
        ..Params::default()
    }
}

/// Distance along the ray to a disc (0 from inside), by the quadratic, for every beam and
/// every obstacle: no culling.
fn brute_ray(o: DVec2, dir: DVec2, d: &Obstacle) -> Option<f64> {
    let f = o - d.center;
    let c = f.length_squared() - d.radius * d.radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = f.dot(dir);
    let disc = b * b - c;
    if b > 0.0 || disc < 0.0 {
        return None;
    }
    Some(-b - disc.sqrt())
}

fn random_discs(rng: &mut ChaCha8Rng, n: usize) -> Vec<Obstacle> {
    (0..n)
        .map(|_| {
            Obstacle::disc(
                DVec2::new(rng.gen_range(-8.0..8.0), rng.gen_range(-8.0..8.0)),
                rng.gen_range(0.05..1.0),
            )
        })
        .collect()
}

#[test]
fn the_scan_sees_what_a_brute_force_ray_cast_sees() {
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    for case in 0..60 {
        let discs = random_discs(&mut rng, 40);
        let q = DVec2::new(rng.gen_range(-3.0..3.0), rng.gen_range(-3.0..3.0));
        if discs.iter().any(|d| (q - d.center).length() <= d.radius) {
            continue;
        }
        let heading = rng.gen_range(-4.0..4.0);
        let fov = [360.0, 270.0, 90.0, 359.0][case % 4];
        let beams = [720, 360, 7, 100][case % 4];
        let mut p = laser(beams, fov, 6.0);
        p.lidar_offset = [0.0, -0.065, 0.2, 0.0][case % 4];
        let scan = laser_scan(q, heading, &discs, &p, 0);
        let origin = q + DVec2::from_angle(heading) * p.lidar_offset;
        assert_eq!(scan.origin, origin);
        assert_eq!(
            scan.beams.len(),
            beams,
            "case {case}: every beam reports (no min range)"
        );
        for (b, beam) in scan.beams.iter().enumerate() {
            let a = beam_angle(b, beams, heading, &p);
            let dir = DVec2::new(a.cos(), a.sin());
            assert!((beam.dir - dir).length() < 1e-12);
            let best = discs
                .iter()
                .filter_map(|d| brute_ray(origin, dir, d))
                .fold(f64::INFINITY, f64::min);
            if best <= 6.0 {
                assert!(
                    beam.hit && (beam.range - best).abs() < 1e-12,
                    "case {case} beam {b}: expected a hit at {best}, got {beam:?}"
                );
            } else {
                assert!(
                    !beam.hit && beam.range == 6.0,
                    "case {case} beam {b}: expected no return, got {beam:?}"
                );
            }
        }
    }
}

#[test]
fn the_field_of_view_the_minimum_range_and_the_mount_are_the_lasers() {
    // A disc straight behind the vehicle: seen all round, not over 270 degrees facing away.
    let behind = [Obstacle::disc(DVec2::new(-2.0, 0.0), 0.3)];
    let all = laser_scan(DVec2::ZERO, 0.0, &behind, &laser(720, 360.0, 10.0), 0);
    assert!(!all.hits().is_empty(), "a 360-degree laser sees behind");
    let front = laser_scan(DVec2::ZERO, 0.0, &behind, &laser(720, 270.0, 10.0), 0);
    assert!(
        front.hits().is_empty(),
        "270 degrees facing +x must not see a disc at 180 degrees, saw {:?}",
        front.hits()
    );
    // Over 270 degrees the first and last beams are at -135 and +135 degrees.
    let p = laser(720, 270.0, 10.0);
    assert!((beam_angle(0, 720, 0.0, &p) + 135f64.to_radians()).abs() < 1e-12);
    assert!((beam_angle(719, 720, 0.0, &p) - 135f64.to_radians()).abs() < 1e-12);
    // A return closer than the minimum range is dropped, not reported as free.
    let near = [Obstacle::disc(DVec2::new(0.15, 0.0), 0.1)];
    let mut p = laser(360, 360.0, 10.0);
    p.lidar_min_range = 0.1;
    let scan = laser_scan(DVec2::ZERO, 0.0, &near, &p, 0);
    assert!(scan.beams.iter().all(|b| !b.hit || b.range >= 0.1));
    assert!(
        scan.beams.len() < 360,
        "beams blocked under 0.1 m must be left out, {} reported",
        scan.beams.len()
    );
}

/// The cells the segment from `a` along `dir` crosses (its open interior) before `until`,
/// with the distance where it enters each: by clipping against every cell of its box.
fn brute_crossed(a: DVec2, dir: DVec2, until: f64, cell: f64) -> HashMap<(i64, i64), f64> {
    let b = a + dir * until;
    let lo = a.min(b);
    let hi = a.max(b);
    let mut out = HashMap::new();
    for i in (lo.x / cell).floor() as i64..=(hi.x / cell).floor() as i64 {
        for j in (lo.y / cell).floor() as i64..=(hi.y / cell).floor() as i64 {
            let (x0, x1) = (i as f64 * cell, (i + 1) as f64 * cell);
            let (y0, y1) = (j as f64 * cell, (j + 1) as f64 * cell);
            let (mut t0, mut t1) = (0.0_f64, until);
            for (p, d, l, h) in [(a.x, dir.x, x0, x1), (a.y, dir.y, y0, y1)] {
                if d == 0.0 {
                    if p <= l || p >= h {
                        t0 = f64::INFINITY;
                    }
                    continue;
                }
                let (mut u, mut v) = ((l - p) / d, (h - p) / d);
                if u > v {
                    std::mem::swap(&mut u, &mut v);
                }
                t0 = t0.max(u);
                t1 = t1.min(v);
            }
            // Crossed when the segment spends a positive length inside (corner touches are
            // ties either way, and never happen for these random beams).
            if t1 - t0 > 1e-9 {
                out.insert((i, j), t0);
            }
        }
    }
    out
}

#[test]
fn a_beam_crosses_the_cells_a_brute_force_clip_finds() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for case in 0..400 {
        let cell = [0.05, 0.025, 0.1, 0.37][case % 4];
        let grid = OccupancyGrid::new(cell, 0.0, None);
        let a = DVec2::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0));
        let dir = DVec2::from_angle(rng.gen_range(-4.0..4.0));
        let until = rng.gen_range(0.0..6.0);
        let got: HashMap<(i64, i64), f64> = grid.crossed(a, dir, until).into_iter().collect();
        let want = brute_crossed(a, dir, until, cell);
        let got_keys: HashSet<_> = got.keys().copied().collect();
        let want_keys: HashSet<_> = want.keys().copied().collect();
        // A cell the brute force sees only for a sliver (< 1e-9 m) may go either way.
        let differ: Vec<_> = got_keys.symmetric_difference(&want_keys).collect();
        assert!(
            differ.is_empty(),
            "case {case}: cells {differ:?} differ (walk {} cells, brute force {})",
            got.len(),
            want.len()
        );
        for (k, s) in &got {
            assert!(
                (s - want[k]).abs() < 1e-9,
                "case {case}: cell {k:?} entered at {s}, brute force {}",
                want[k]
            );
        }
    }
}

/// The reference update: each cell once per scan, hits first, a hit cell never cleared in
/// the same scan, clearing up to one cell before each hit (to the reach without one).
fn reference_update(cells: &mut HashMap<(i64, i64), f32>, scan: &Scan, cell: f64) {
    let key = |p: DVec2| ((p.x / cell).floor() as i64, (p.y / cell).floor() as i64);
    let hit: HashSet<(i64, i64)> = scan
        .beams
        .iter()
        .filter(|b| b.hit)
        .map(|b| key(b.end(scan.origin)))
        .collect();
    let mut free = HashSet::new();
    for b in &scan.beams {
        let until = if b.hit { b.range - cell } else { b.range };
        if until <= 0.0 {
            continue;
        }
        for k in brute_crossed(scan.origin, b.dir, until, cell).keys() {
            if !hit.contains(k) {
                free.insert(*k);
            }
        }
    }
    for k in hit {
        let l = cells.entry(k).or_insert(0.0);
        *l = (*l + L_HIT).min(L_MAX);
    }
    for k in free {
        let l = cells.entry(k).or_insert(0.0);
        *l = (*l + L_MISS).max(L_MIN);
    }
}

#[test]
fn the_grid_update_matches_a_brute_force_reference() {
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let cell = 0.1;
    let discs = random_discs(&mut rng, 25);
    let mut grid = OccupancyGrid::new(cell, 0.0, None);
    let mut reference: HashMap<(i64, i64), f32> = HashMap::new();
    let p = laser(181, 270.0, 5.0);
    let mut scans = 0;
    while scans < 12 {
        let q = DVec2::new(rng.gen_range(-6.0..6.0), rng.gen_range(-6.0..6.0));
        if discs
            .iter()
            .any(|d| (q - d.center).length() <= d.radius + 0.05)
        {
            continue;
        }
        let scan = laser_scan(q, rng.gen_range(-3.0..3.0), &discs, &p, scans);
        grid.update(&scan);
        reference_update(&mut reference, &scan, cell);
        scans += 1;
    }
    let mut touched = 0;
    for (k, want) in &reference {
        let got = grid.get(*k).logodds;
        assert_eq!(got, *want, "cell {k:?}: log-odds {got}, reference {want}");
        touched += 1;
    }
    let extra = grid
        .cells()
        .filter(|(k, _)| !reference.contains_key(k))
        .count();
    assert_eq!(
        extra, 0,
        "the grid touched {extra} cells the reference did not"
    );
    assert!(
        touched > 1000,
        "the scans should touch many cells, touched {touched}"
    );
    assert!(
        grid.cells().any(|(_, c)| c.logodds >= L_OCCUPIED),
        "some cells must be confirmed occupied"
    );
}

#[test]
fn confirmed_cells_become_discs_on_the_true_surface() {
    let disc = Obstacle::disc(DVec2::new(2.0, 0.0), 0.5);
    let mut grid = OccupancyGrid::new(0.05, 0.0, None);
    let p = laser(720, 270.0, 10.0);
    let mut total = 0;
    for k in 0..4 {
        let q = DVec2::new(0.0, -0.3 + 0.2 * k as f64);
        let up = grid.update(&laser_scan(q, 0.0, std::slice::from_ref(&disc), &p, k));
        total += up.new.len();
        for o in &up.new {
            let off = ((o.center - disc.center).length() - disc.radius).abs();
            assert!(
                off < 0.005,
                "a cell's disc must sit on the surface (within the sagitta), off by {off}"
            );
            assert!(
                (o.radius - 0.001).abs() < 1e-12,
                "no noise: 1 mm, got {}",
                o.radius
            );
        }
    }
    assert!(total > 10, "the facing arc makes many cells, got {total}");
    // One hit is not enough: a cell needs two hits before it is an obstacle.
    let mut once = OccupancyGrid::new(0.05, 0.0, None);
    let first = once.update(&Scan {
        origin: DVec2::ZERO,
        beams: vec![Beam {
            dir: DVec2::X,
            range: 1.0,
            hit: true,
        }],
    });
    assert!(first.new.is_empty(), "one hit confirms nothing");
    let second = once.update(&Scan {
        origin: DVec2::ZERO,
        beams: vec![Beam {
            dir: DVec2::X,
            range: 1.0,
            hit: true,
        }],
    });
    assert_eq!(second.new.len(), 1, "a second hit confirms the cell");
}

#[test]
fn noise_does_not_close_a_barn_gap_the_vehicle_fits() {
    // Two BARN cylinders 0.6 m apart (surface to surface): the 0.54 m Jackal fits with 3 cm
    // each side. Approach the gap from 3 m to 0.5 m; with 1 mm and 1 cm of noise the discs the
    // grid gives must leave the vehicle (and a 1 cm margin) room at the gap's middle.
    let r = 0.075;
    let cyl = [
        Obstacle::disc(DVec2::new(-0.3 - r, 0.0), r),
        Obstacle::disc(DVec2::new(0.3 + r, 0.0), r),
    ];
    for (noise, seed0) in [(0.001, 5000), (0.01, 6000)] {
        for seed in seed0..seed0 + 10 {
            let mut p = laser(720, 270.0, 30.0);
            p.lidar_noise = noise;
            p.lidar_seed = seed;
            p.lidar_min_range = 0.1;
            let bounds = apf::geometry::Bounds {
                min: DVec2::new(-2.25, -4.0),
                max: DVec2::new(2.25, 4.0),
            };
            let mut grid = OccupancyGrid::new(0.05, noise, Some(bounds));
            for k in 0..26 {
                let q = DVec2::new(0.0, -3.0 + 0.1 * k as f64);
                grid.update(&laser_scan(q, std::f64::consts::FRAC_PI_2, &cyl, &p, k));
            }
            let room = grid
                .discs()
                .iter()
                .map(|o| (o.center - DVec2::ZERO).length() - o.radius)
                .fold(f64::INFINITY, f64::min);
            assert!(
                room >= 0.27 + 0.01,
                "noise {noise}, seed {seed}: the gap's middle keeps {room:.4} m, the vehicle needs 0.28"
            );
            assert!(
                room < 0.32,
                "noise {noise}, seed {seed}: the cylinders' near sides (0.3 m from the middle) must be seen, nearest disc at {room:.4} m"
            );
        }
    }
}
