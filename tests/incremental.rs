//! Ours: what an edit lets the page keep. The exact shortest path (the yardstick)
//! and the guidance path are kept across an edit only when they provably stay the shortest
//! paths (`IndexedScene::inherit_shortest`); kept or searched again, they equal a fresh search.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::Obstacle;
use apf::planners::IndexedScene;
use apf::Scenario;
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A cloud of `n` small discs in 30 x 30 m like the page's frame-budget scenes.
fn cloud(rng: &mut ChaCha8Rng, n: usize) -> Scenario {
    let mut s = Scenario::from_json(
        r#"{"bounds": [0,0,30,30], "start": [1,1], "goal": [28,28], "obstacles": []}"#,
    )
    .expect("a valid empty scene");
    while s.obstacles.len() < n {
        let c = DVec2::new(rng.gen::<f64>() * 30.0, rng.gen::<f64>() * 30.0);
        if (c - s.start).length() > 1.5 && (c - s.goal).length() > 1.5 {
            s.obstacles
                .push(Obstacle::disc(c, rng.gen_range(0.05..0.6)));
        }
    }
    s
}

/// One random edit of the kind the page makes: move, resize, add or delete a disc, move the
/// start, or change a parameter.
fn edit(rng: &mut ChaCha8Rng, s: &mut Scenario) {
    let n = s.obstacles.len();
    let free = |s: &Scenario, o: &Obstacle| {
        (o.center - s.start).length() > o.radius + 0.2
            && (o.center - s.goal).length() > o.radius + 0.2
    };
    for _ in 0..50 {
        let mut next = s.clone();
        match rng.gen_range(0..10) {
            0..=4 => {
                let i = rng.gen_range(0..n);
                next.obstacles[i].center +=
                    DVec2::new(rng.gen_range(-1.5..1.5), rng.gen_range(-1.5..1.5));
            }
            5 => next.obstacles[rng.gen_range(0..n)].radius = rng.gen_range(0.0..1.0),
            6 => next.obstacles.push(Obstacle::disc(
                DVec2::new(rng.gen::<f64>() * 30.0, rng.gen::<f64>() * 30.0),
                0.3,
            )),
            7 => {
                next.obstacles.remove(rng.gen_range(0..n));
            }
            8 => next.start += DVec2::new(rng.gen_range(-0.3..0.3), rng.gen_range(-0.3..0.3)),
            _ => next.params.k_att = rng.gen_range(0.5..2.0),
        }
        if next.obstacles.iter().all(|o| free(&next, o)) && next.validate().is_ok() {
            *s = next;
            return;
        }
    }
}

fn to_polyline(p: DVec2, line: &[DVec2]) -> f64 {
    line.windows(2)
        .map(|w| {
            let ab = w[1] - w[0];
            let t = if ab.length_squared() > 0.0 {
                ((p - w[0]).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p - (w[0] + ab * t)).length()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn a_kept_shortest_path_equals_a_fresh_search_after_any_edit() {
    let mut rng = ChaCha8Rng::seed_from_u64(19);
    let (mut kept, mut total, mut ties, mut guidance_kept) = (0, 0, 0, 0);
    for round in 0..6 {
        let mut s = cloud(&mut rng, [40, 150, 300][round % 3]);
        let mut ctx = IndexedScene::new(&s).expect("a valid cloud");
        let _ = ctx.shortest().expect("a scene the exact search handles");
        let _ = ctx.guidance().expect("a scene the exact search handles");
        for _ in 0..40 {
            edit(&mut rng, &mut s);
            let guidance_time = ctx
                .guidance()
                .expect("searchable")
                .map(|g| g.time_ms.to_bits());
            let before = ctx.take_shortest();
            ctx = IndexedScene::new(&s).expect("the edited cloud stays valid");
            let inherited = before.is_some_and(|b| ctx.inherit_shortest(b));
            let fresh = IndexedScene::new(&s).expect("valid");
            // The guidance path (robust's `waypoints`): kept or searched, a fresh search's.
            let (got, want) = (
                ctx.guidance().expect("searchable"),
                fresh.guidance().expect("searchable"),
            );
            match (got, want) {
                (Some(g), Some(w)) => {
                    assert!(
                        (g.length - w.length).abs() <= 1e-12 * w.length,
                        "round {round}: guidance length {} vs a fresh search's {}",
                        g.length,
                        w.length
                    );
                    guidance_kept += usize::from(Some(g.time_ms.to_bits()) == guidance_time);
                }
                (g, w) => assert_eq!(
                    g.is_some(),
                    w.is_some(),
                    "round {round}: guidance reachable exactly when a fresh search says so"
                ),
            }
            let want = fresh.shortest().expect("searchable");
            let got = ctx.shortest().expect("searchable");
            // Equal in exact arithmetic (the proof of `beyond_reach`); in floating point two
            // paths round a tight cluster of overlapping discs can tie to the last bits, and
            // which of them a search meets first depends on the order it meets the discs.
            match (got, want) {
                (Some(g), Some(w)) => assert!(
                    (g.length - w.length).abs() <= 1e-12 * w.length,
                    "round {round}: the {} shortest length {} must equal a fresh search's {}",
                    if inherited { "kept" } else { "searched" },
                    g.length,
                    w.length
                ),
                (g, w) => assert_eq!(
                    g.is_some(),
                    w.is_some(),
                    "round {round}: reachable exactly when a fresh search says so"
                ),
            }
            if let (Some(g), Some(w)) = (got, want) {
                if g.path != w.path {
                    // A tie (see above): both are shortest paths, drawn a hair apart.
                    ties += 1;
                    let gap = g
                        .path
                        .iter()
                        .map(|p| to_polyline(*p, &w.path))
                        .fold(0.0, f64::max);
                    assert!(inherited && gap < 1e-2, "round {round}: a different path must be a kept tie within 1 cm, got {gap} m");
                }
                for p in &g.path {
                    for o in &s.obstacles {
                        assert!(
                            (*p - o.center).length() >= o.radius - 1e-9,
                            "round {round}: the kept path enters a disc of the edited scene at {p}"
                        );
                    }
                }
            }
            kept += usize::from(inherited);
            total += 1;
        }
    }
    // Most of a cloud lies outside the thin ellipse round a near-straight shortest path:
    // most edits keep it (the share is what the page saves during a drag).
    eprintln!("kept {kept} of {total}, ties {ties}, guidance kept {guidance_kept}");
    assert!(
        guidance_kept * 4 >= total,
        "the guidance path is kept in many edits too ({guidance_kept} of {total})"
    );
    assert!(
        kept * 3 >= total,
        "expected at least a third of the edits to keep the shortest path, kept {kept} of {total}"
    );
    assert!(
        kept < total,
        "edits near the path or of the start must search again ({kept} of {total} kept)"
    );
}

/// The shortest length of a scene the search handles and whose goal is reachable.
fn length(ctx: &IndexedScene) -> f64 {
    ctx.shortest()
        .expect("searchable")
        .expect("reachable")
        .length
}

#[test]
fn moving_a_disc_onto_the_shortest_path_is_never_kept() {
    let s = Scenario::from_json(
        r#"{"bounds": [0,0,20,10], "start": [1,5], "goal": [19,5], "obstacles": [{"center": [10, 9], "radius": 0.5}]}"#,
    )
    .expect("valid");
    let mut ctx = IndexedScene::new(&s).expect("valid");
    let straight = length(&ctx);
    assert!(
        (straight - 18.0).abs() < 1e-9,
        "nothing in the way: 18 m, got {straight}"
    );
    let mut onto = s.clone();
    onto.obstacles[0].center = DVec2::new(10.0, 5.0);
    let before = ctx.take_shortest().expect("computed");
    let mut next = IndexedScene::new(&onto).expect("valid");
    assert!(
        !next.inherit_shortest(before),
        "a disc moved onto the path changes the shortest path"
    );
    let around = length(&next);
    assert!(
        around > 18.0,
        "the path goes round the disc now ({around} m)"
    );
    // And back off it: the disc that forced the detour is within reach, so it is searched again.
    let before = next.take_shortest().expect("computed");
    let mut back = IndexedScene::new(&s).expect("valid");
    assert!(
        !back.inherit_shortest(before),
        "removing the disc the path wraps round shortens it"
    );
    assert_eq!(length(&back), straight);
}

/// A scene written as JSON and read back is the same scene to the bit (serde_json's
/// `float_roundtrip`): a worker that gets the scene text plans as one that got the edits.
#[test]
fn a_scene_written_and_read_back_is_the_same_to_the_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..20 {
        let mut s = cloud(&mut rng, 60);
        s.params.k_rep = rng.gen_range(50.0..150.0);
        let back = Scenario::parse(&s.to_json()).expect("the written scene parses");
        for (a, b) in s.obstacles.iter().zip(&back.obstacles) {
            assert_eq!(
                a.center.to_array().map(f64::to_bits),
                b.center.to_array().map(f64::to_bits),
                "a centre read back changed"
            );
            assert_eq!(
                a.radius.to_bits(),
                b.radius.to_bits(),
                "a radius read back changed"
            );
        }
        assert_eq!(
            s.params.k_rep.to_bits(),
            back.params.k_rep.to_bits(),
            "a parameter read back changed"
        );
    }
}
