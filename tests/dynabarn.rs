//! DynaBARN through the laser: a loop that teleports back to its start (as
//! Gazebo's animations do) is judged as a jump, not a sweep across the arena; the challenge's
//! DynaBARN score as its `run.py` computes it and as intended; the 60 worlds load; the planner's
//! clock keeps the vehicle's when turns take time (`apf dynabarn`: tests/cli.rs).

#![cfg(not(target_family = "wasm"))]
use apf::experiments::dynabarn::{self, official_score, straight_score};
use apf::geometry::Obstacle;
use apf::planners::{IndexedScene, Planner};
use apf::scenario::{Scenario, Trajectory};
use glam::DVec2;

/// A disc round three corners of a square every 0.4 s, jumping from (3, -3) back to (-3, 3)
/// across the origin, which the vehicle crosses just as it jumps.
fn jumping_disc() -> Trajectory {
    Trajectory {
        keyframes: vec![
            (0.0, DVec2::new(-3.0, 3.0)),
            (0.2, DVec2::new(-3.0, -3.0)),
            (0.4, DVec2::new(3.0, -3.0)),
        ],
        looped: true,
    }
}

#[test]
fn a_loop_that_does_not_close_jumps_back_to_its_start() {
    let t = jumping_disc();
    assert_eq!(
        t.jump(0.3, 0.45),
        Some((0.4, DVec2::new(3.0, -3.0), DVec2::new(-3.0, 3.0))),
        "the wrap at 0.4 s: from the last keyframe to the first"
    );
    assert_eq!(t.jump(0.41, 0.79), None, "no wrap inside (0.41, 0.79]");
    assert_eq!(
        t.jump(0.79, 0.8).map(|j| j.0),
        Some(0.8),
        "the next wrap, one period on (the interval's end is inside)"
    );
    let closed = Trajectory {
        keyframes: vec![(0.0, DVec2::ZERO), (1.0, DVec2::X), (2.0, DVec2::ZERO)],
        looped: true,
    };
    assert_eq!(closed.jump(1.5, 2.5), None, "a closed loop never jumps");
    let once = Trajectory {
        looped: false,
        ..jumping_disc()
    };
    assert_eq!(
        once.jump(0.3, 0.5),
        None,
        "a trajectory that does not loop stops"
    );
}

#[test]
fn the_judge_counts_a_jump_as_a_jump_not_a_sweep_across_the_vehicle() {
    let disc = Obstacle::disc(DVec2::new(-3.0, 3.0), 0.2);
    let s = Scenario {
        name: "jump".into(),
        description: String::new(),
        bounds: [-5.0, -5.0, 5.0, 5.0],
        start: DVec2::new(-0.4, 0.0),
        goal: DVec2::new(1.6, 0.0),
        velocities: Vec::new(),
        trajectories: vec![Some(jumping_disc())],
        obstacles: vec![disc],
        start_heading: None,
        params: apf::params::Params {
            robot_speed: 1.0,
            rho0: 0.5,
            robot_radius: 0.1,
            ..Default::default()
        },
        expect: Default::default(),
    };
    let r = IndexedScene::new(&s)
        .expect("a valid scene")
        .run(Planner::Traditional, None, 0)
        .expect("runs")
        .result;
    assert_eq!(
        r.outcome,
        apf::Outcome::Reached,
        "the vehicle drives across"
    );
    let on_axis = r.path.iter().any(|p| p.x.abs() < 0.06);
    assert!(on_axis, "the path crosses the jump's line near the origin");
    let c = r.metrics.min_clearance.expect("a clearance");
    assert!(
        r.metrics.segments_clear && c > 2.0,
        "the disc never comes near (it jumps, it does not sweep through): clearance {c}, segments clear {}",
        r.metrics.segments_clear
    );
}

#[test]
fn the_dynabarn_score_as_the_challenges_run_py_computes_it_and_as_intended() {
    // run.py: path_length = -20 - 11 = -31 m, opt = -15.5 s, clip(t, -31, -124) = -124.
    for t in [5.0, 20.0, 60.0, 99.0] {
        assert!(
            (official_score(true, t) - 0.125).abs() < 1e-12,
            "every success scores 0.125 whatever its time (t = {t}), got {}",
            official_score(true, t)
        );
    }
    assert_eq!(official_score(false, 20.0), 0.0, "a failure scores 0");
    // As intended: opt = 20 m / 2 m/s = 10 s, clip(t, 20, 80).
    for (t, want) in [(12.0, 0.5), (40.0, 0.25), (100.0, 0.125)] {
        assert!(
            (straight_score(true, t) - want).abs() < 1e-12,
            "t = {t}: expected {want}, got {}",
            straight_score(true, t)
        );
    }
}

/// The worlds are public data in `../shared/benchmarks`, not in the project.
fn worlds() -> Option<Vec<dynabarn::DynaWorld>> {
    let file = dynabarn::default_file();
    if !file.is_file() {
        eprintln!(
            "SKIPPED: the DynaBARN worlds are not at {} (set APF_BENCHMARKS)",
            file.display()
        );
        return None;
    }
    Some(dynabarn::load(&file, None).expect("the DynaBARN worlds load"))
}

#[test]
fn the_sixty_worlds_load_as_the_challenge_sets_them() {
    let Some(ws) = worlds() else { return };
    assert_eq!(ws.len(), 60, "60 DynaBARN worlds");
    let idx: Vec<usize> = ws.iter().map(|w| w.index).collect();
    assert_eq!(
        idx,
        (300..360).collect::<Vec<_>>(),
        "the challenge's indices 300-359"
    );
    assert_eq!(ws.iter().filter(|w| w.test).count(), 10, "10 held out");
    for w in &ws {
        let s = &w.scenario;
        assert_eq!(s.start, DVec2::new(11.0, 0.0), "{}: start", s.name);
        assert_eq!(s.goal, DVec2::new(-9.0, 0.0), "{}: goal", s.name);
        // The challenge's own 3.14 (not quite pi): facing -x.
        let h = s.start_heading.expect("a start heading");
        assert!(
            (h - std::f64::consts::PI).abs() < 0.002,
            "{}: facing -x, got {h}",
            s.name
        );
        assert_eq!(s.params.goal_tolerance, 1.0, "{}: within 1 m", s.name);
        let walls = s.trajectories.iter().filter(|t| t.is_none()).count();
        let discs = s.obstacles.len() - walls;
        assert_eq!(walls, 3, "{}: three walls", s.name);
        assert!((5..=24).contains(&discs), "{}: {discs} discs", s.name);
        let back = Scenario::from_json(&s.to_json()).expect("the export reads back");
        assert_eq!(
            back.obstacles.len(),
            s.obstacles.len(),
            "{}: round trip",
            s.name
        );
    }
}

#[test]
fn told_robust_and_guided_keep_the_vehicles_clock_when_turns_take_time() {
    // The Jackal turns at pi rad/s from facing -x; a planner whose clock ran behind the
    // vehicle's (it counted a sharp turn's step as its drive alone) judged every disc where it
    // had been, and was hit on these worlds in the first seconds.
    let Some(ws) = worlds() else { return };
    let run = dynabarn::Run::new("jackal", 1);
    for w in ws.iter().filter(|w| [305, 329].contains(&w.index)) {
        for p in [Planner::Robust, Planner::Guided] {
            let t = dynabarn::trial(w, &run, p, None).expect("runs");
            assert_eq!(
                t.verdict,
                apf::experiments::barn::Verdict::Success,
                "{} told on world {}: expected to arrive untouched, got {:?}",
                p.info().label,
                w.index,
                t.verdict
            );
        }
    }
}

#[test]
fn told_robust_keeps_a_way_out_when_discs_turn_at_their_keyframes() {
    // Training worlds where told `robust` was hit before it kept a way out: a disc reversing
    // or turning at its keyframe inside the Jackal's turning reach (332, 346, 355), and the
    // robot pinned between the west wall and a disc's lane 1.9 m from the goal (325). Each
    // motion now needs a turn and a run (or a halt) that keeps 0.15 m over 1.5 s from every
    // disc, whether it goes on, reverses or turns square.
    let Some(ws) = worlds() else { return };
    let run = dynabarn::Run::new("jackal", 1);
    for index in [325, 332, 346, 355] {
        let w = ws.iter().find(|w| w.index == index).expect("the world");
        assert!(!w.test, "world {index} is a training world");
        let t = dynabarn::trial(w, &run, Planner::Robust, None).expect("runs");
        assert_eq!(
            t.verdict,
            apf::experiments::barn::Verdict::Success,
            "told robust on world {index}: expected to arrive untouched, got {:?}",
            t.verdict
        );
    }
}

#[test]
fn through_the_laser_the_jackal_neither_dithers_nor_loses_a_disc_in_a_giant_track() {
    // Training worlds whose noise seed 0 ended in a collision before two fixes: a short arc
    // fitted as a 2.5-12 m track that swallowed the disc inside it (349, hit 1.7 s in), and a
    // vehicle that swapped headings every decision, paying turning time each swap, until a
    // disc caught it (334, 337, 344, 352). Single runs among fast discs are chaotic (a
    // centimetre elsewhere decides), so the check is over noise seeds 0-4: with the fixes
    // `robust` arrives untouched in 22 of 25 and `guided` in 16 of 20 (349 aside).
    let Some(ws) = worlds() else { return };
    let run = dynabarn::Run::new("jackal", 1);
    for (planner, least, with_349) in [(Planner::Robust, 20, true), (Planner::Guided, 14, false)] {
        let mut arrived = 0;
        let mut runs = Vec::new();
        for index in [334, 337, 344, 349, 352] {
            if index == 349 && !with_349 {
                continue;
            }
            let w = ws.iter().find(|w| w.index == index).expect("the world");
            assert!(!w.test, "world {index} is a training world");
            for seed in 0..5 {
                let t = dynabarn::trial(w, &run, planner, Some(seed)).expect("runs");
                if t.verdict == apf::experiments::barn::Verdict::Success {
                    arrived += 1;
                } else {
                    runs.push(format!("{index}/{seed}: {:?}", t.verdict));
                }
            }
        }
        assert!(
            arrived >= least,
            "{} through the laser: arrived untouched in {arrived} runs, at least {least} expected (failed: {})",
            planner.info().label,
            runs.join(", ")
        );
    }
}
