//! Shapes as obstacles: every shape's distance, nearest point and intersections
//! against brute force written here independently; the exact shortest path among polygons
//! against a plain visibility graph; the scenario format's round trip and its errors.

use apf::geometry::{
    distance_point_circle, gradient_point_circle, segment_circle_entry, segment_enters,
};
use apf::planners::shortest::{shortest_in, shortest_in_eager};
use apf::{Obstacle, Scenario};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::json;

/// Obstacles from the scenario format (so the parser is exercised too).
fn obstacles(list: serde_json::Value) -> Vec<Obstacle> {
    let s = json!({"bounds": [-50, -50, 50, 50], "start": [-49, -49], "goal": [49, 49],
        "obstacles": list});
    Scenario::from_json(&s.to_string())
        .unwrap_or_else(|e| panic!("expected {list} to load, got {e}"))
        .obstacles
}

/// A random shape in the file's format, about `c`.
fn random_shape(rng: &mut ChaCha8Rng, c: DVec2) -> serde_json::Value {
    match rng.gen_range(0..4) {
        0 => json!({"box": {"center": [c.x, c.y],
            "size": [rng.gen_range(0.2..4.0), rng.gen_range(0.2..4.0)],
            "yaw": rng.gen_range(-3.2..3.2)}}),
        1 => {
            let a: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
            let h = DVec2::new(a.cos(), a.sin()) * rng.gen_range(0.5..3.0);
            json!({"wall": {"from": [c.x - h.x, c.y - h.y], "to": [c.x + h.x, c.y + h.y],
                "thickness": rng.gen_range(0.05..0.5)}})
        }
        k => {
            // A star-shaped polygon (simple by construction): 3-60 vertices, sorted angles.
            let n = if k == 2 {
                rng.gen_range(3..9)
            } else {
                rng.gen_range(33..60)
            };
            // Evenly spread angles, each nudged by under 0.3 of a gap: consecutive vertices
            // are less than pi apart seen from the centre, so the polygon holds it.
            let angles: Vec<f64> = (0..n)
                .map(|k| (k as f64 + rng.gen_range(0.0..0.3)) / n as f64 * std::f64::consts::TAU)
                .collect();
            let ring: Vec<[f64; 2]> = angles
                .iter()
                .map(|a| {
                    let r = rng.gen_range(1.2..3.0);
                    [c.x + r * a.cos(), c.y + r * a.sin()]
                })
                .collect();
            if n >= 6 && rng.gen_bool(0.5) {
                // A square hole of half-size 0.2 about the centre (every edge is 0.7 m out).
                let hole: Vec<[f64; 2]> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .iter()
                    .map(|(x, y)| [c.x + 0.2 * x, c.y + 0.2 * y])
                    .collect();
                json!({"polygon": ring, "holes": [hole]})
            } else {
                json!({"polygon": ring})
            }
        }
    }
}

/// The outline's edges in scene coordinates, read back through the public round trip.
fn edges_of(o: &Obstacle) -> Vec<(DVec2, DVec2)> {
    let shape = o.shape.as_ref().expect("a shape");
    shape
        .edges()
        .iter()
        .map(|(a, b)| (o.center + *a, o.center + *b))
        .collect()
}

fn point_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 {
        ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + d * t - p).length()
}

/// Winding number of the edges around `p` (non-zero: inside the outer ring and not in a hole,
/// since a hole's winding cancels its ring's when the two have opposite senses; the even-odd
/// count here is taken instead, which is the format's rule either way).
fn inside(p: DVec2, edges: &[(DVec2, DVec2)]) -> bool {
    let mut count = 0;
    for (a, b) in edges {
        let (lo, hi) = if a.y <= b.y { (a, b) } else { (b, a) };
        if p.y >= lo.y && p.y < hi.y {
            let t = (p.y - lo.y) / (hi.y - lo.y);
            if p.x < lo.x + t * (hi.x - lo.x) {
                count += 1;
            }
        }
    }
    count % 2 == 1
}

/// Brute-force signed distance to the grown shape.
fn brute_distance(p: DVec2, o: &Obstacle) -> f64 {
    let edges = edges_of(o);
    let d = edges
        .iter()
        .map(|(a, b)| point_segment(p, *a, *b))
        .fold(f64::INFINITY, f64::min);
    (if inside(p, &edges) { -d } else { d }) - o.radius
}

#[test]
fn every_shapes_distance_gradient_and_nearest_point_match_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(34);
    for case in 0..300 {
        let list = json!([random_shape(&mut rng, DVec2::ZERO)]);
        let mut o = obstacles(list.clone()).remove(0);
        if case % 3 == 0 {
            o = o.grown(rng.gen_range(0.0..0.6));
        }
        for _ in 0..200 {
            let q = DVec2::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0));
            let want = brute_distance(q, &o);
            let got = distance_point_circle(q, &o);
            assert!(
                (got - want).abs() < 1e-9,
                "{list} grown {}: distance at {q} is {got}, brute force {want}",
                o.radius
            );
            // Outside the grown shape (and anywhere for an ungrown one) the nearest point is on
            // the surface and as far from q as the distance; inside a grown non-convex shape
            // the depth is a bound (docs/scenario-format.md, "Shapes"), so only the sign is asserted there.
            assert_eq!(
                got < 0.0,
                edges_of(&o)
                    .iter()
                    .map(|(a, b)| point_segment(q, *a, *b))
                    .fold(f64::INFINITY, f64::min)
                    < o.radius
                    || inside(q, &edges_of(&o)),
                "{list}: the sign at {q} disagrees with the definition"
            );
            if got < 0.0 && o.radius > 0.0 {
                continue;
            }
            let n = o.nearest_point(q);
            assert!(
                distance_point_circle(n, &o).abs() < 1e-7,
                "{list}: nearest point {n} of {q} is off the surface"
            );
            assert!(
                ((n - q).length() - want.abs()).abs() < 1e-7,
                "{list}: nearest point {n} is {} from {q}, expected {}",
                (n - q).length(),
                want.abs()
            );
            // The gradient points the way the distance grows: a small step along it gains.
            let g = gradient_point_circle(q, &o);
            if want.abs() > 1e-3 && g != DVec2::ZERO {
                let ahead = brute_distance(q + g * 1e-5, &o);
                assert!(
                    ahead > want + 0.9e-5 || ahead > want,
                    "{list}: gradient {g} at {q} does not increase the distance ({want} -> {ahead})"
                );
            }
        }
    }
}

#[test]
fn segment_tests_and_entry_match_a_dense_walk() {
    let mut rng = ChaCha8Rng::seed_from_u64(35);
    for case in 0..200 {
        let list = json!([random_shape(&mut rng, DVec2::ZERO)]);
        let mut o = obstacles(list.clone()).remove(0);
        if case % 2 == 0 {
            o = o.grown(rng.gen_range(0.0..0.5));
        }
        for _ in 0..40 {
            let a = DVec2::new(rng.gen_range(-6.0..6.0), rng.gen_range(-6.0..6.0));
            let b = DVec2::new(rng.gen_range(-6.0..6.0), rng.gen_range(-6.0..6.0));
            const N: usize = 4000;
            let samples: Vec<(f64, f64)> = (0..=N)
                .map(|k| {
                    let t = k as f64 / N as f64;
                    (t, brute_distance(a + (b - a) * t, &o))
                })
                .collect();
            let deepest = samples.iter().map(|s| s.1).fold(f64::INFINITY, f64::min);
            let enters = segment_enters(a, b, &o, 1e-9);
            // The walk's spacing is under 4e-3 m: away from that margin the answer is known.
            if deepest < -1e-2 {
                assert!(
                    enters,
                    "{list}: {a}-{b} goes {deepest} deep, enters said no"
                );
            }
            let len = (b - a).length();
            let entry = segment_circle_entry(a, b, &o);
            match samples.iter().find(|s| s.1 <= 0.0) {
                Some(&(t, _)) => {
                    let s = entry.unwrap_or_else(|| {
                        panic!("{list}: {a}-{b} reaches the shape at t={t}, entry said never")
                    });
                    assert!(
                        s <= t * len + 1e-9 && s >= t * len - 2.0 * len / N as f64 - 1e-9,
                        "{list}: entry {s} m, the walk first touches at {} m",
                        t * len
                    );
                }
                None => {
                    if let Some(s) = entry {
                        let p = a + (b - a) / len * s;
                        assert!(
                            distance_point_circle(p, &o) < 1e-6,
                            "{list}: entry {s} m at {p} is not on the surface"
                        );
                    }
                    if deepest > 1e-2 {
                        assert!(
                            !enters,
                            "{list}: {a}-{b} stays {deepest} away, enters said yes"
                        );
                    }
                }
            }
        }
    }
}

/// The shortest path among polygons (not grown) by a plain visibility graph over every vertex,
/// with its own segment test: cut the segment at every edge it meets and test each piece's
/// middle for being inside a polygon.
fn visibility_length(start: DVec2, goal: DVec2, shapes: &[Vec<(DVec2, DVec2)>]) -> Option<f64> {
    let mut nodes = vec![start, goal];
    for e in shapes {
        nodes.extend(e.iter().map(|(a, _)| *a));
    }
    let blocked = |p: DVec2, q: DVec2| {
        shapes.iter().any(|edges| {
            let d = q - p;
            let mut cuts = vec![0.0, 1.0];
            for (a, b) in edges {
                let e = *b - *a;
                let den = d.perp_dot(e);
                if den.abs() < 1e-15 {
                    continue;
                }
                let t = (*a - p).perp_dot(e) / den;
                let u = (*a - p).perp_dot(d) / den;
                if (-1e-12..=1.0 + 1e-12).contains(&u) && t > 0.0 && t < 1.0 {
                    cuts.push(t);
                }
            }
            cuts.sort_by(f64::total_cmp);
            cuts.windows(2).any(|w| {
                let m = p + d * ((w[0] + w[1]) / 2.0);
                w[1] - w[0] > 1e-12
                    && inside(m, edges)
                    && edges
                        .iter()
                        .map(|(a, b)| point_segment(m, *a, *b))
                        .fold(f64::INFINITY, f64::min)
                        > 1e-9
            })
        })
    };
    let free = |p: DVec2| {
        !shapes.iter().any(|edges| {
            inside(p, edges)
                && edges
                    .iter()
                    .map(|(a, b)| point_segment(p, *a, *b))
                    .fold(f64::INFINITY, f64::min)
                    > 1e-9
        })
    };
    let n = nodes.len();
    let ok: Vec<bool> = nodes.iter().map(|p| free(*p)).collect();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    for _ in 0..n {
        let u = (0..n)
            .filter(|&i| !done[i] && dist[i].is_finite())
            .min_by(|&i, &j| dist[i].total_cmp(&dist[j]))?;
        if u == 1 {
            return Some(dist[1]);
        }
        done[u] = true;
        for v in 0..n {
            if !done[v] && ok[v] && !blocked(nodes[u], nodes[v]) {
                dist[v] = dist[v].min(dist[u] + (nodes[v] - nodes[u]).length());
            }
        }
    }
    None
}

#[test]
fn the_shortest_path_among_polygons_is_the_visibility_graphs() {
    let mut rng = ChaCha8Rng::seed_from_u64(36);
    let bounds = apf::geometry::Bounds {
        min: DVec2::new(-50.0, -50.0),
        max: DVec2::new(50.0, 50.0),
    };
    let mut compared = 0;
    for case in 0..60 {
        let k = rng.gen_range(2..9);
        let list: Vec<serde_json::Value> = (0..k)
            .map(|_| {
                let c = DVec2::new(rng.gen_range(-6.0..6.0), rng.gen_range(-6.0..6.0));
                random_shape(&mut rng, c)
            })
            .collect();
        let obs = obstacles(json!(list));
        let (start, goal) = (
            DVec2::new(-9.0, rng.gen_range(-9.0..9.0)),
            DVec2::new(9.0, 8.5),
        );
        if obs.iter().any(|o| {
            distance_point_circle(start, o) <= 0.01 || distance_point_circle(goal, o) <= 0.01
        }) {
            continue;
        }
        let edges: Vec<Vec<(DVec2, DVec2)>> = obs.iter().map(edges_of).collect();
        let want = visibility_length(start, goal, &edges);
        let got = shortest_in(start, goal, &bounds, &obs);
        let eager = shortest_in_eager(start, goal, &bounds, &obs);
        assert_eq!(
            got.as_ref().map(|p| p.length.to_bits()),
            eager.as_ref().map(|p| p.length.to_bits()),
            "case {case}: the lazy search must equal the whole graph's to the bit"
        );
        match (want, &got) {
            (Some(w), Some(g)) => {
                // The search grows every shape by a hair (1e-7 of the 100 m scene) and rounds
                // its corners: a few 1e-5 m at most on these paths.
                assert!(
                    (g.length - w).abs() < 1e-4,
                    "case {case} {}: shortest {} m, visibility graph {w} m",
                    json!(list),
                    g.length
                );
                for s in g.path.windows(2) {
                    for o in &obs {
                        assert!(
                            !segment_enters(s[0], s[1], o, 1e-9),
                            "case {case}: the drawn path {}-{} enters {:?}",
                            s[0],
                            s[1],
                            o.center
                        );
                    }
                }
                compared += 1;
            }
            (None, None) => {}
            (w, g) => panic!(
                "case {case} {}: visibility graph {w:?}, shortest {:?}",
                json!(list),
                g.as_ref().map(|p| p.length)
            ),
        }
    }
    assert!(compared > 30, "only {compared} scenes compared");
}

#[test]
fn grown_shapes_are_searched_the_same_lazily_and_eagerly_and_kept_clear() {
    let mut rng = ChaCha8Rng::seed_from_u64(37);
    let bounds = apf::geometry::Bounds {
        min: DVec2::new(-10.0, -10.0),
        max: DVec2::new(10.0, 10.0),
    };
    for case in 0..40 {
        let r = rng.gen_range(0.05..0.5);
        let list: Vec<serde_json::Value> = (0..rng.gen_range(2..7))
            .map(|_| {
                let c = DVec2::new(rng.gen_range(-6.0..6.0), rng.gen_range(-6.0..6.0));
                random_shape(&mut rng, c)
            })
            .collect();
        let mut obs: Vec<Obstacle> = obstacles(json!(list))
            .into_iter()
            .map(|o| o.grown(r))
            .collect();
        obs.push(Obstacle::new(
            rng.gen_range(-5.0..5.0),
            rng.gen_range(-5.0..5.0),
            0.6,
        ));
        let (start, goal) = (DVec2::new(-9.5, -9.5), DVec2::new(9.5, 9.5));
        if obs.iter().any(|o| {
            distance_point_circle(start, o) <= 0.01 || distance_point_circle(goal, o) <= 0.01
        }) {
            continue;
        }
        let got = shortest_in(start, goal, &bounds, &obs);
        let eager = shortest_in_eager(start, goal, &bounds, &obs);
        assert_eq!(
            got.as_ref().map(|p| p.length.to_bits()),
            eager.as_ref().map(|p| p.length.to_bits()),
            "case {case}: lazy and whole graph differ"
        );
        if let Some(p) = got {
            // Not shorter than the same polygons without growth; never inside a grown shape.
            let bare: Vec<Obstacle> = obs.iter().map(|o| o.grown(-r.min(o.radius))).collect();
            let thin = shortest_in(start, goal, &bounds, &bare).map(|p| p.length);
            assert!(
                thin.is_some_and(|t| p.length >= t - 1e-6),
                "case {case}: grown {} m shorter than bare {thin:?}",
                p.length
            );
            for s in p.path.windows(2) {
                for o in &obs {
                    assert!(
                        !segment_enters(s[0], s[1], o, 1e-7),
                        "case {case}: the drawn path {}-{} enters a grown shape at {}",
                        s[0],
                        s[1],
                        o.center
                    );
                }
            }
        }
    }
}

#[test]
fn every_shape_round_trips_through_the_file_format() {
    let text = json!({"bounds": [0, 0, 20, 20], "start": [1, 1], "goal": [19, 19],
        "obstacles": [
            {"center": [5, 5], "radius": 1},
            {"box": {"center": [10, 4], "size": [2, 1], "yaw": 0.3}},
            {"box": {"center": [14, 4], "size": [2, 1]}},
            {"wall": {"from": [2, 10], "to": [8, 10], "thickness": 0.2}},
            {"polygon": [[12, 12], [16, 12], [16, 16], [12, 16]], "holes": [[[13, 13], [14, 13], [14, 14]]]},
            {"box": {"center": [4, 16], "size": [1, 1]}, "velocity": [0.5, 0]}
        ]})
    .to_string();
    let s = Scenario::from_json(&text).expect("the scene loads");
    let again = Scenario::from_json(&s.to_json()).expect("and reloads");
    assert_eq!(s.obstacles.len(), again.obstacles.len());
    for (a, b) in s.obstacles.iter().zip(&again.obstacles) {
        assert_eq!(a, b, "an obstacle changed in the round trip");
    }
    let out: serde_json::Value = serde_json::from_str(&s.to_json()).unwrap();
    assert_eq!(out["obstacles"][1]["box"]["yaw"], json!(0.3));
    assert!(
        out["obstacles"][2]["box"].get("yaw").is_none(),
        "yaw 0 is left out"
    );
    assert_eq!(out["obstacles"][3]["wall"]["to"], json!([8.0, 10.0]));
    assert_eq!(out["obstacles"][5]["velocity"], json!([0.5, 0.0]));
}

#[test]
fn bad_shapes_get_an_error_that_names_the_obstacle() {
    let cases = [
        (json!({"box": {"center": [5, 5], "size": [0, 1]}}), "size"),
        (json!({"box": {"center": [5, 5], "size": [-1, 1]}}), "size"),
        (
            json!({"wall": {"from": [2, 2], "to": [6, 2], "thickness": 0}}),
            "thickness",
        ),
        (
            json!({"wall": {"from": [2, 2], "to": [2, 2], "thickness": 0.1}}),
            "wall",
        ),
        (json!({"polygon": [[1, 1], [3, 1]]}), "3"),
        (json!({"polygon": [[1, 1], [3, 1], [5, 1]]}), "area"),
        (
            json!({"polygon": [[10, 10], [14, 14], [14, 10], [10, 14]]}),
            "cross",
        ),
        (
            json!({"polygon": [[10, 10], [14, 10], [14, 14]], "holes": [[[0, 0], [1, 0], [1, 1]]]}),
            "hole",
        ),
        (
            json!({"box": {"center": [5, 5], "size": [1, 1]}, "radius": 1}),
            "exactly one",
        ),
        (
            json!({"center": [5, 5], "radius": 1, "polygon": [[1, 1], [3, 1], [2, 3]]}),
            "exactly one",
        ),
        (
            json!({"box": {"center": [1e12, 5], "size": [1, 1]}}),
            "obstacles[0]",
        ),
        (
            json!({"box": {"center": [1.5, 1.5], "size": [2, 2]}}),
            "start",
        ),
        (
            json!({"wall": {"from": [0, 19], "to": [20, 19], "thickness": 0.5}}),
            "goal",
        ),
    ];
    for (obstacle, word) in cases {
        let text = json!({"bounds": [0, 0, 20, 20], "start": [1, 1], "goal": [19, 19],
            "obstacles": [obstacle]})
        .to_string();
        let err = match Scenario::from_json(&text).and_then(|s| s.validate().map(|_| s)) {
            Ok(_) => panic!("{obstacle} should be refused (expected an error naming {word:?})"),
            Err(e) => e.to_string(),
        };
        assert!(
            err.to_lowercase().contains(&word.to_lowercase()),
            "{obstacle}: the error {err:?} should mention {word:?}"
        );
    }
    // NaN cannot be written in JSON; through the library it is refused the same way.
    let mut s = Scenario::from_json(
        &json!({"bounds": [0, 0, 20, 20], "start": [1, 1], "goal": [19, 19],
            "obstacles": [{"box": {"center": [5, 5], "size": [1, 1]}}]})
        .to_string(),
    )
    .unwrap();
    s.obstacles[0] = s.obstacles[0].at(DVec2::new(f64::NAN, 5.0));
    let err = s
        .validate()
        .expect_err("a NaN anchor is refused")
        .to_string();
    assert!(err.contains("obstacles[0]"), "{err}");
}

fn scene(obstacles: serde_json::Value, start: [f64; 2], goal: [f64; 2]) -> Scenario {
    Scenario::from_json(
        &json!({"bounds": [0, 0, 20, 20], "start": start, "goal": goal, "obstacles": obstacles})
            .to_string(),
    )
    .expect("the test scene loads")
}

#[test]
fn the_shortest_way_round_a_box_is_its_corners() {
    use apf::planners::{run, Planner};
    // From (0.5, 5) to (9.5, 5) past a 2 x 2 box at (5, 5): over the corners (4, 6) and (6, 6).
    let s = Scenario::from_json(
        &json!({"bounds": [0, 0, 10, 10], "start": [0.5, 5], "goal": [9.5, 5],
            "obstacles": [{"box": {"center": [5, 5], "size": [2, 2]}}]})
        .to_string(),
    )
    .unwrap();
    let want = 2.0 * (3.5f64 * 3.5 + 1.0).sqrt() + 2.0;
    let r = run(&s, Planner::Shortest, None, 0).unwrap().result;
    let len = r.metrics.length;
    assert!(
        (len - want).abs() < 1e-4,
        "shortest round the box: {len} m, expected {want} m"
    );
    assert!(
        r.metrics.strict_success,
        "the yardstick's own path is clear"
    );
}

#[test]
fn every_planner_is_honest_in_a_room_with_a_doorway() {
    use apf::planners::{run, Planner};
    let s = scene(
        json!([
            {"wall": {"from": [0, 10], "to": [8, 10], "thickness": 0.2}},
            {"wall": {"from": [10, 10], "to": [20, 10], "thickness": 0.2}},
            {"box": {"center": [5, 5], "size": [2, 1], "yaw": 0.5}},
            {"polygon": [[12, 13], [15, 13], [15, 16], [14, 14]]},
            {"center": [15, 5], "radius": 1}
        ]),
        [2.0, 2.0],
        [18.0, 18.0],
    );
    let shortest = run(&s, Planner::Shortest, None, 0).unwrap().result;
    let yard = shortest.metrics.length;
    // Through the doorway (8..10 on y = 10): longer than the straight line, well under a detour.
    assert!(
        yard > 22.7 && yard < 23.5,
        "the doorway route is {yard} m, expected 22.7-23.5 m"
    );
    for planner in [
        Planner::Traditional,
        Planner::Improved,
        Planner::Rrt,
        Planner::Robust,
        Planner::Guided,
        Planner::Shortest,
        Planner::Spacetime,
    ] {
        let r = run(&s, planner, None, 0).unwrap().result;
        let m = &r.metrics;
        // Whatever a planner claims, the flags are measured against the real shapes: a path
        // that crosses a wall is never a strict success.
        let crosses = r.path.windows(2).any(|w| {
            s.obstacles
                .iter()
                .any(|o| segment_enters(w[0], w[1], o, 1e-6))
        });
        assert!(
            !(m.strict_success && crosses),
            "{planner:?} reports a strict success through a wall"
        );
        if matches!(
            planner,
            Planner::Rrt
                | Planner::Robust
                | Planner::Guided
                | Planner::Shortest
                | Planner::Spacetime
        ) {
            assert!(
                m.strict_success,
                "{planner:?} should pass the doorway: {:?}",
                r.outcome
            );
            let ratio = m.length_ratio.expect("a ratio against the yardstick");
            assert!(
                ratio >= 1.0 - 1e-6,
                "{planner:?} shorter than the yardstick: {ratio}"
            );
        }
    }
}

#[test]
fn a_lidar_sees_a_wall_and_a_moving_box_bounces_at_its_edge() {
    let s = scene(
        json!([{"wall": {"from": [12, 0], "to": [12, 20], "thickness": 0.2}}]),
        [1.0, 1.0],
        [19.0, 19.0],
    );
    let mut p = s.params;
    p.lidar_beams = 4;
    p.sensing_radius = 8.0;
    let hits = apf::world::lidar_scan(DVec2::new(6.0, 10.0), &s.obstacles, &p, 0);
    // Beam 0 looks along +x: it meets the wall's face at x = 11.9.
    assert!(
        hits.iter()
            .any(|h| (h.x - 11.9).abs() < 1e-9 && (h.y - 10.0).abs() < 1e-9),
        "expected a hit at (11.9, 10), got {hits:?}"
    );
    let o = obstacles(json!([{"box": {"center": [5, 5], "size": [2, 1]}}])).remove(0);
    let b = apf::geometry::Bounds {
        min: DVec2::ZERO,
        max: DVec2::new(10.0, 10.0),
    };
    // Moving +x at 1 m/s, its right edge (x + 1) meets x = 10 at t = 4 and it comes back.
    let at = |t: f64| apf::world::position_at(&o, DVec2::new(1.0, 0.0), &b, t);
    assert!((at(4.0).x - 9.0).abs() < 1e-9, "at t = 4: {}", at(4.0));
    assert!(
        (at(6.0).x - 7.0).abs() < 1e-9,
        "at t = 6 it is back at 7: {}",
        at(6.0)
    );
}

#[test]
fn a_shape_is_written_back_digit_for_digit() {
    let obstacles = json!([
        {"polygon": [[0.1, 0.7], [3.3, 0.2], [2.9, 4.1]]},
        {"wall": {"from": [0.3, 10.7], "to": [5.1, 12.3], "thickness": 0.15}}
    ]);
    let s = scene(obstacles.clone(), [10.0, 1.0], [19.0, 19.0]);
    let out: serde_json::Value = serde_json::from_str(&s.to_json()).unwrap();
    assert_eq!(
        out["obstacles"], obstacles,
        "an unmoved shape keeps the file's numbers"
    );
}

#[cfg(not(target_family = "wasm"))]
#[test]
fn the_worlds_of_walls_meet_their_expectations_and_robust_and_the_yardstick_solve_them() {
    use apf::planners::{run, Planner};
    use apf::scenario::Expectation;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/worlds");
    let mut count = 0;
    let mut walls = 0;
    for entry in std::fs::read_dir(dir).expect("scenarios/worlds exists") {
        let path = entry.unwrap().path();
        if !path.extension().is_some_and(|e| e == "json") {
            continue;
        }
        let name = path.display().to_string();
        let s = Scenario::from_json(&std::fs::read_to_string(&path).unwrap())
            .unwrap_or_else(|e| panic!("{name} must load: {e}"));
        // The worlds of walls have shapes; a world of discs (the BARN gap of the lesson on
        // seeing) meets the same checks. A world whose discs move (the walkers of
        // that lesson) is judged over time, where a path planned over the discs at t = 0 (the
        // shortest path) means nothing: robust must still reach it strictly.
        walls += usize::from(s.obstacles.iter().any(|o| !o.is_disc()));
        let moving = s.trajectories.iter().any(Option::is_some)
            || s.velocities.iter().any(|v| *v != DVec2::ZERO);
        let checks = [
            (Planner::Traditional, s.expect.traditional),
            (Planner::Improved, s.expect.improved),
            (Planner::Rrt, s.expect.rrt),
            (Planner::Shortest, (!moving).then_some(Expectation::Reach)),
            (Planner::Robust, Some(Expectation::Reach)),
        ];
        for (planner, want) in checks {
            let Some(want) = want else { continue };
            let r = run(&s, planner, None, 0).unwrap().result;
            let reached = r.outcome == apf::Outcome::Reached;
            assert_eq!(
                reached,
                want == Expectation::Reach,
                "{name}: {planner:?} expected to {want:?}, got {:?}",
                r.outcome
            );
            if reached {
                assert!(
                    r.metrics.strict_success,
                    "{name}: {planner:?} reached but not strictly (through a wall?)"
                );
            }
        }
        count += 1;
    }
    assert!(
        walls >= 5 && count > walls,
        "expected the five worlds of walls and the BARN gap, found {walls} with shapes of {count}"
    );
}
