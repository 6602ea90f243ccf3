//! Grid maps as worlds: cells merged into exact polygons, the Moving AI and
//! ROS readers and their errors, and the benchmarks' optimal lengths (when
//! `../shared/benchmarks` is present; else the tests say SKIPPED).
#![cfg(not(target_family = "wasm"))]

use apf::geometry::{distance_point_circle, Bounds};
use apf::maps::{read_anyangle, read_movingai, read_ros, read_scen, scenario, Grid, Unknown};
use apf::planners::shortest::{shortest_in, shortest_in_eager};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn grid(w: usize, h: usize, blocked: Vec<bool>) -> Grid {
    Grid::unit(w, h, blocked)
}

fn benchmarks() -> Option<std::path::PathBuf> {
    let dir = std::env::var("APF_BENCHMARKS").map_or_else(
        |_| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/benchmarks"),
        std::path::PathBuf::from,
    );
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "SKIPPED: no benchmark data at {} (set APF_BENCHMARKS)",
            dir.display()
        );
        None
    }
}

#[test]
fn blocked_cells_become_polygons_that_cover_exactly_them() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for case in 0..60 {
        let (w, h) = (rng.gen_range(1..14), rng.gen_range(1..14));
        let p = rng.gen_range(0.1..0.7);
        let g = grid(w, h, (0..w * h).map(|_| rng.gen_bool(p)).collect());
        let obs = g.obstacles();
        // Every polygon is valid as the file format checks it.
        for (k, o) in obs.iter().enumerate() {
            let problems = o.shape.as_ref().unwrap().problems();
            assert!(
                problems.is_empty(),
                "case {case}: polygon {k}: {problems:?}"
            );
        }
        // Area: the blocked cells'.
        let area: f64 = obs.iter().map(|o| o.shape.as_ref().unwrap().area()).sum();
        let blocked = g.blocked.iter().filter(|b| **b).count() as f64;
        assert!(
            (area - blocked).abs() < 1e-9,
            "case {case}: polygons cover {area} cells, {blocked} are blocked"
        );
        // Each cell centre is inside a polygon exactly when the cell is blocked.
        for y in 0..h {
            for x in 0..w {
                let c = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                let inside = obs.iter().any(|o| distance_point_circle(c, o) < 0.0);
                assert_eq!(
                    inside,
                    g.blocked[y * w + x],
                    "case {case}: cell ({x}, {y}) of a {w} x {h} grid"
                );
            }
        }
    }
}

#[test]
fn cells_that_touch_at_a_corner_leave_no_way_between_them() {
    // 2 x 2: (0, 0) and (1, 1) blocked; the free cells (1, 0) and (0, 1) meet only at the
    // corner (1, 1), where the blocked ones meet too: no way through.
    let g = grid(2, 2, vec![true, false, false, true]);
    let obs = g.obstacles();
    assert_eq!(obs.len(), 2, "two polygons sharing a corner");
    let b = Bounds {
        min: DVec2::ZERO,
        max: DVec2::new(2.0, 2.0),
    };
    let (s, t) = (DVec2::new(1.5, 0.5), DVec2::new(0.5, 1.5));
    assert!(
        shortest_in(s, t, &b, &obs).is_none(),
        "the corner is closed (the convention of the 8-connected benchmarks)"
    );
    // A region touching itself at a corner: a ring of cells around a free cell, with a
    // diagonal gap in its wall: the free cell is a hole that meets the outline at the corner.
    let mut cells = vec![true; 9];
    cells[4] = false; // the centre
    cells[0] = false; // the lower-left corner cell: (0,0) free touches the centre at (1,1)
    let g = grid(3, 3, cells);
    let obs = g.obstacles();
    for o in &obs {
        assert!(o.shape.as_ref().unwrap().problems().is_empty());
    }
    let b = Bounds {
        min: DVec2::ZERO,
        max: DVec2::new(3.0, 3.0),
    };
    assert!(
        shortest_in(DVec2::new(0.5, 0.5), DVec2::new(1.5, 1.5), &b, &obs).is_none(),
        "no way into the enclosed cell through the corner"
    );
}

#[test]
fn the_shortest_way_on_a_grid_is_the_same_lazily_and_eagerly_and_never_cuts_a_cell() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for case in 0..30 {
        let (w, h) = (12, 10);
        let g = grid(w, h, (0..w * h).map(|_| rng.gen_bool(0.25)).collect());
        let free: Vec<DVec2> = (0..w * h)
            .filter(|k| !g.blocked[*k])
            .map(|k| DVec2::new((k % w) as f64 + 0.5, (k / w) as f64 + 0.5))
            .collect();
        if free.len() < 2 {
            continue;
        }
        let (s, t) = (free[0], free[free.len() - 1]);
        let obs = g.obstacles();
        let b = Bounds {
            min: DVec2::ZERO,
            max: DVec2::new(w as f64, h as f64),
        };
        let lazy = shortest_in(s, t, &b, &obs);
        let eager = shortest_in_eager(s, t, &b, &obs);
        assert_eq!(
            lazy.as_ref().map(|p| p.length.to_bits()),
            eager.as_ref().map(|p| p.length.to_bits()),
            "case {case}"
        );
        if let Some(p) = lazy {
            // Sampled densely, the drawn path never enters a blocked cell's interior.
            for seg in p.path.windows(2) {
                for k in 0..=200 {
                    let q = seg[0].lerp(seg[1], f64::from(k) / 200.0);
                    let (x, y) = (q.x.floor() as usize, q.y.floor() as usize);
                    let (fx, fy) = (q.x - q.x.floor(), q.y - q.y.floor());
                    let interior = fx > 1e-6 && fx < 1.0 - 1e-6 && fy > 1e-6 && fy < 1.0 - 1e-6;
                    if x < w && y < h && interior {
                        assert!(
                            !g.blocked[y * w + x],
                            "case {case}: the path enters cell ({x}, {y}) at {q}"
                        );
                    }
                }
            }
            assert!(p.length >= (t - s).length() - 1e-9);
        }
    }
}

#[test]
fn moving_ai_maps_and_scenario_files_are_read_with_errors_that_say_where() {
    let text = "type octile\nheight 2\nwidth 3\nmap\n.@.\nT.G\n";
    let g = read_movingai(text, "t.map").unwrap();
    assert_eq!((g.width, g.height), (3, 2));
    assert_eq!(
        g.blocked,
        vec![false, true, false, true, false, false],
        "row 0 is y 0"
    );
    for (bad, word) in [
        ("height 2\nwidth 3\nmap\n", "type octile"),
        ("type octile\nheight 2\nwidth 3\nmap\n.@.\n", "has 1 rows"),
        ("type octile\nheight 1\nwidth 3\nmap\n.@\n", "row 0 has 2"),
        ("type octile\nheight 1\nwidth 3\nmap\n.x.\n", "`x`"),
        ("type octile\nheight 0\nwidth 3\nmap\n", "at least 1"),
    ] {
        let e = read_movingai(bad, "t.map").unwrap_err().to_string();
        assert!(e.contains(word) && e.contains("t.map"), "{bad:?}: {e}");
    }
    let cases = read_scen(
        "version 1\n0\tmaps/x.map\t3\t2\t0\t0\t2\t1\t2.41421\n",
        "t.scen",
    )
    .unwrap();
    assert_eq!(cases.len(), 1);
    assert_eq!(
        cases[0].start,
        DVec2::new(0.5, 0.5),
        "a point is its cell's centre"
    );
    assert_eq!(cases[0].goal, DVec2::new(2.5, 1.5));
    let e = read_scen("version 1\n0\tm\t3\t2\t0\n", "t.scen")
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 2") && e.contains("9 fields"), "{e}");
    // A start in a blocked cell is refused by name.
    let e = scenario(&g, "t", DVec2::new(1.5, 0.5), DVec2::new(2.5, 1.5), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("start"), "{e}");
}

#[test]
fn a_ros_map_follows_origin_resolution_thresholds_and_negate() {
    let dir = std::env::temp_dir().join(format!("apf-ros-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // 3 x 2 PGM, top row first: black (occupied), white (free), grey 205 (unknown);
    // bottom row: white, black, white.
    let mut pgm = b"P5\n# a comment\n3 2\n255\n".to_vec();
    pgm.extend_from_slice(&[0, 254, 205, 254, 0, 254]);
    std::fs::write(dir.join("m.pgm"), &pgm).unwrap();
    let yaml = "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
    std::fs::write(dir.join("m.yaml"), yaml).unwrap();
    let g = read_ros(&dir.join("m.yaml"), Unknown::Blocked).unwrap();
    assert_eq!((g.width, g.height, g.resolution), (3, 2, 0.5));
    assert_eq!(g.origin, DVec2::new(-1.0, 2.0));
    // Grid row 0 is the image's bottom row.
    assert_eq!(
        g.blocked,
        vec![false, true, false, true, false, true],
        "unknown as blocked"
    );
    let free = read_ros(&dir.join("m.yaml"), Unknown::Free).unwrap();
    assert_eq!(
        free.blocked,
        vec![false, true, false, true, false, false],
        "unknown as free"
    );
    // The cell (1, 0) is [-0.5, 0] x [2, 2.5] in the scene.
    let obs = g.obstacles();
    assert!(obs
        .iter()
        .any(|o| distance_point_circle(DVec2::new(-0.25, 2.25), o) < 0.0));
    assert!(obs
        .iter()
        .all(|o| distance_point_circle(DVec2::new(-0.75, 2.25), o) > 0.0));
    // Negated: black is free.
    std::fs::write(dir.join("n.yaml"), yaml.replace("negate: 0", "negate: 1")).unwrap();
    let n = read_ros(&dir.join("n.yaml"), Unknown::Blocked).unwrap();
    assert_eq!(n.blocked, vec![true, false, true, false, true, true]);
    // A PNG works the same.
    let file = std::fs::File::create(dir.join("m.png")).unwrap();
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), 3, 2);
    enc.set_color(png::ColorType::Grayscale);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()
        .unwrap()
        .write_image_data(&[0, 254, 205, 254, 0, 254])
        .unwrap();
    std::fs::write(dir.join("p.yaml"), yaml.replace("m.pgm", "m.png")).unwrap();
    let p = read_ros(&dir.join("p.yaml"), Unknown::Blocked).unwrap();
    assert_eq!(p.blocked, g.blocked, "PNG and PGM agree");
    // Errors name what is wrong.
    for (bad, word) in [
        (yaml.replace("resolution: 0.5\n", ""), "resolution"),
        (yaml.replace("[-1.0, 2.0, 0.0]", "[1, 2]"), "origin"),
        (yaml.replace("[-1.0, 2.0, 0.0]", "[1, 2, 0.3]"), "yaw"),
        (yaml.replace("m.pgm", "missing.pgm"), "missing.pgm"),
        (format!("{yaml}mode: scale\n"), "mode"),
    ] {
        std::fs::write(dir.join("bad.yaml"), &bad).unwrap();
        let e = read_ros(&dir.join("bad.yaml"), Unknown::Blocked)
            .unwrap_err()
            .to_string();
        assert!(e.contains(word), "{bad:?}: {e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn shortest_is_never_longer_than_the_moving_ai_optimum() {
    let Some(dir) = benchmarks() else { return };
    let m = dir.join("movingai");
    let g = read_movingai(
        &std::fs::read_to_string(m.join("arena.map")).unwrap(),
        "arena",
    )
    .unwrap();
    let cases = read_scen(
        &std::fs::read_to_string(m.join("arena.map.scen")).unwrap(),
        "arena.scen",
    )
    .unwrap();
    let obs = g.obstacles();
    let bounds = g.rect();
    let mut compared = 0;
    for (k, c) in cases.iter().enumerate() {
        let p = shortest_in(c.start, c.goal, &bounds, &obs)
            .unwrap_or_else(|| panic!("arena case {k}: unreachable, the file says {}", c.optimal));
        // The file rounds to about six digits.
        assert!(
            p.length <= c.optimal * (1.0 + 1e-5) + 1e-5,
            "arena case {k}: shortest {} is longer than the 8-connected optimum {}",
            p.length,
            c.optimal
        );
        compared += 1;
    }
    assert!(compared > 100, "{compared} cases");
}

#[test]
fn the_any_angle_problems_optimal_lengths_are_matched() {
    let Some(dir) = benchmarks() else { return };
    let a = dir.join("anyangle/def_i0EREKID_iED_iED_iP");
    let g = read_anyangle(
        &std::fs::read_to_string(a.join("maze.txt")).unwrap(),
        "maze",
    )
    .unwrap();
    let obs = g.obstacles();
    let bounds = g.rect();
    let mut n = 0;
    for e in std::fs::read_dir(&a).unwrap() {
        let p = e.unwrap().path();
        if !p.extension().is_some_and(|x| x == "problem") {
            continue;
        }
        let t = std::fs::read_to_string(&p).unwrap();
        let get = |k: &str| -> f64 {
            t.lines()
                .find(|l| l.starts_with(k))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("{}: no {k}", p.display()))
        };
        let (s, goal) = (
            DVec2::new(get("sx:"), get("sy:")),
            DVec2::new(get("ex:"), get("ey:")),
        );
        let want = get("shortestPathLength:");
        let got = shortest_in(s, goal, &bounds, &obs)
            .unwrap_or_else(|| panic!("{}: unreachable", p.display()))
            .length;
        // The published lengths are single-precision sums (7 significant digits).
        assert!(
            (got - want).abs() <= 2e-5,
            "{}: shortest {got}, published {want}",
            p.display()
        );
        n += 1;
    }
    assert_eq!(n, 5, "the five problems");
}
