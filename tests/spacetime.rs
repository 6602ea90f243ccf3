//! Ours: the space-time yardstick — the earliest arrival through a moving scene —
//! and the `arrival_time` / `time_ratio` every moving result carries.
#![cfg(not(target_family = "wasm"))]

mod common;

use apf::experiments::crowd::crowd_scenario;
use apf::experiments::vehicle::moving_field;
use apf::geometry::distance_point_circle;
use apf::planners::{run, IndexedScene, Planner};
use apf::world::Motion;
use apf::{Outcome, Scenario};
use common::scenario;
use glam::DVec2;

fn scenes() -> Vec<Scenario> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut out: Vec<Scenario> = ["s7_crossing", "s8_oncoming", "s9_overtaking"]
        .iter()
        .map(|n| {
            let text = std::fs::read_to_string(dir.join(format!("{n}.json"))).unwrap();
            Scenario::from_json(&text).unwrap()
        })
        .collect();
    out.extend((0..6).map(|i| moving_field(0, i, 0.8)));
    out.extend((0..4).map(|i| crowd_scenario(10, i)));
    out
}

/// An independent, deliberately conservative time-expanded search: a 0.25 m grid, moves of one
/// cell along an axis (or waiting) per layer of `h / speed`, and every disc's footprint grown by
/// a cell and by a layer of its travel at both ends of the layer. Its arrival (s), if any.
fn conservative_arrival(s: &Scenario) -> Option<f64> {
    let p = s.params;
    let b = s.bounds_rect();
    let m = Motion::of(s);
    let h = 0.25;
    let dt = h / p.robot_speed;
    let (nx, ny) = (
        ((b.max.x - b.min.x) / h).floor() as i64,
        ((b.max.y - b.min.y) / h).floor() as i64,
    );
    let centre = |i: i64, j: i64| b.min + DVec2::new((i as f64 + 0.5) * h, (j as f64 + 0.5) * h);
    let vmax = 3.0;
    let free = |q: DVec2, t: f64| {
        m.footprint_at(&s.obstacles, &b, t, &p)
            .iter()
            .all(|o| distance_point_circle(q, o) > h + vmax * dt)
    };
    let start = (
        ((s.start.x - b.min.x) / h).floor() as i64,
        ((s.start.y - b.min.y) / h).floor() as i64,
    );
    let mut now = vec![start];
    let mut seen = std::collections::HashSet::new();
    for k in 1..400 {
        let t = k as f64 * dt;
        seen.clear();
        let mut next = Vec::new();
        for &(i, j) in &now {
            for (di, dj) in [(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)] {
                let (a, c) = (i + di, j + dj);
                if a < 0 || c < 0 || a >= nx || c >= ny || !seen.insert((a, c)) {
                    continue;
                }
                let q = centre(a, c);
                if free(q, t) && free(q, t - dt) {
                    if (q - s.goal).length() <= p.goal_tolerance {
                        return Some(t);
                    }
                    next.push((a, c));
                }
            }
        }
        if next.is_empty() {
            return None;
        }
        now = next;
    }
    None
}

#[test]
fn spacetime_solves_what_a_conservative_search_solves_and_arrives_no_later() {
    let mut compared = 0;
    for s in scenes() {
        let r = run(&s, Planner::Spacetime, None, 0).unwrap().result;
        let mine = r.metrics.arrival_time;
        if let Some(theirs) = conservative_arrival(&s) {
            compared += 1;
            assert_eq!(
                r.outcome,
                Outcome::Reached,
                "{}: the conservative search arrives at {theirs} s",
                s.name
            );
            let mine = mine.unwrap();
            assert!(
                mine <= theirs + 1e-9,
                "{}: spacetime arrives at {mine} s, later than the conservative {theirs} s",
                s.name
            );
        }
        if r.outcome == Outcome::Reached {
            assert!(
                r.metrics.strict_success,
                "{}: the yardstick's own path is clear at every instant",
                s.name
            );
            assert_eq!(
                r.metrics.time_ratio,
                Some(1.0),
                "{}: its own time ratio is 1",
                s.name
            );
            // It never drives faster than robot_speed, and a wait stays put.
            for k in 1..r.path.len() {
                let (d, dt) = (
                    (r.path[k] - r.path[k - 1]).length(),
                    r.times[k] - r.times[k - 1],
                );
                assert!(
                    dt >= 0.0 && d <= dt * s.params.robot_speed + 1e-9,
                    "{}: step {k} too fast",
                    s.name
                );
            }
        }
    }
    assert!(
        compared >= 8,
        "the conservative search solves most of these scenes ({compared})"
    );
}

#[test]
fn no_planner_arrives_earlier_than_the_yardstick_beyond_its_grid() {
    for s in scenes() {
        let ctx = IndexedScene::new(&s).unwrap();
        let Some(earliest) = ctx.earliest_arrival() else {
            continue;
        };
        for p in [
            Planner::Traditional,
            Planner::Improved,
            Planner::Robust,
            Planner::Guided,
        ] {
            let r = ctx.run(p, None, 0).unwrap().result;
            let m = r.metrics;
            assert_eq!(
                m.earliest_arrival,
                Some(earliest),
                "{}: every moving result carries the yardstick",
                s.name
            );
            if !m.strict_success {
                continue;
            }
            let arrival = m
                .arrival_time
                .expect("a reached moving result has its arrival time");
            assert_eq!(arrival, *r.times.last().unwrap());
            assert!(
                m.time_ratio.unwrap() >= 0.97,
                "{} with {}: {arrival} s against the earliest {earliest} s",
                s.name,
                p.name()
            );
        }
    }
}

#[test]
fn an_enclosed_goal_is_unreachable_and_static_results_carry_no_time_fields() {
    let ring: Vec<String> = (0..24)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 24.0;
            format!(
                r#"{{"center": [{}, {}], "radius": 0.5}}"#,
                10.0 + 2.0 * a.cos(),
                10.0 + 2.0 * a.sin()
            )
        })
        .collect();
    let json = format!(
        r#"{{"bounds": [0, 0, 20, 20], "start": [2, 2], "goal": [10, 10],
            "obstacles": [{}, {{"center": [15, 3], "radius": 0.5, "velocity": [0, 1]}}]}}"#,
        ring.join(",")
    );
    let s = Scenario::from_json(&json).unwrap();
    let r = run(&s, Planner::Spacetime, None, 0).unwrap().result;
    assert_eq!(
        r.outcome,
        Outcome::Unreachable,
        "the goal inside a closed ring"
    );
    let static_json = serde_json::to_string(
        &run(&scenario("s1_open"), Planner::Robust, None, 0)
            .unwrap()
            .result,
    )
    .unwrap();
    assert!(
        !static_json.contains("time_ratio"),
        "static results keep their JSON shape"
    );
}

/// The issue's targets for the time-aware `robust` on held-out seeds (neither the tuning seeds
/// 1000-1299 nor the reported 0-99): looping worlds >= 95 % strict, crowds with a median
/// arrival within 1.3x of the yardstick's, and no success that touched a disc.
#[test]
fn robust_meets_the_moving_world_targets_on_unseen_seeds() {
    use apf::experiments::crowd::{trial_in, Verdict};
    use apf::experiments::looping::looping_scenario;
    let cases = 40;
    let mut ok = 0;
    for seed in 5000..5000 + cases {
        let s = looping_scenario(10, seed);
        let ctx = IndexedScene::new(&s).expect("a looping world is valid");
        let t = trial_in(&ctx, Planner::Robust, seed, 60.0).expect("the case plans");
        ok += usize::from(t.verdict == Verdict::Success);
    }
    assert!(
        ok * 100 >= 95 * cases as usize,
        "robust crosses at least 95 % of looping worlds with 10 discs (got {ok} of {cases})"
    );
    let mut ratios = Vec::new();
    for seed in 5000..5000 + cases {
        let s = crowd_scenario(10, seed);
        let ctx = IndexedScene::new(&s).expect("a crowd case is valid");
        let t = trial_in(&ctx, Planner::Robust, seed, 25.0).expect("the case plans");
        if let Some(r) = t.time_ratio {
            ratios.push(r);
        }
    }
    assert!(
        ratios.len() * 100 >= 95 * cases as usize,
        "robust crosses at least 95 % of crowds of 10 (got {} of {cases})",
        ratios.len()
    );
    let median = apf::sweep::quantile(&ratios, 0.5).unwrap();
    assert!(
        median <= 1.3,
        "robust's median arrival in crowds of 10 is within 1.3x of the yardstick's (got {median:.3})"
    );
}
