//! Ours: the memory of sensed discs behind `robust` and `guided` — its grid search,
//! and the loops it ends (every BARN world, the clutter seeds that used to circle).
#![cfg(not(target_family = "wasm"))]

use apf::experiments::barn::{self, Verdict};
use apf::geometry::{Bounds, Obstacle};
use apf::planners::memory::{cell_size, Grid};
use apf::planners::{IndexedScene, Planner};
use apf::random_field::{clutter_scenario, ClutterSpec};
use apf::sim::{Event, FollowEndReason};
use apf::Toggles;
use glam::DVec2;

fn bounds(w: f64, h: f64) -> Bounds {
    Bounds {
        min: DVec2::ZERO,
        max: DVec2::new(w, h),
    }
}

fn disc(x: f64, y: f64, r: f64) -> Obstacle {
    Obstacle::disc(DVec2::new(x, y), r)
}

fn length(path: &[DVec2]) -> f64 {
    path.windows(2).map(|s| (s[1] - s[0]).length()).sum()
}

#[test]
fn an_empty_grid_gives_a_way_within_one_cell_per_turn_of_the_straight_line() {
    let g = Grid::new(&bounds(10.0, 10.0), 0.1);
    let (a, b) = (DVec2::new(0.55, 0.55), DVec2::new(9.45, 3.15));
    let way = g
        .search(a, b)
        .expect("an empty grid connects any two points");
    assert_eq!(way.first(), Some(&a), "the way starts where asked");
    assert_eq!(way.last(), Some(&b), "the way ends at the goal");
    let straight = (b - a).length();
    // An octile path is at most 8 % longer than the straight line (1 / cos 22.5 deg).
    assert!(
        length(&way) <= straight * 1.083 + 0.3,
        "way {} m against a straight line of {straight} m",
        length(&way)
    );
}

#[test]
fn a_wall_of_discs_separates_and_a_gap_in_it_lets_through() {
    let b = bounds(10.0, 10.0);
    let mut g = Grid::new(&b, 0.1);
    // A full wall across x = 5.
    for k in 0..=20 {
        g.add(&disc(5.0, k as f64 * 0.5, 0.4));
    }
    assert!(
        g.search(DVec2::new(1.0, 5.0), DVec2::new(9.0, 5.0))
            .is_none(),
        "a wall from side to side leaves no way"
    );
    // The same wall with a gap around y = 5 (discs at 4 and 6 leave 4.4..5.6 free).
    let mut g = Grid::new(&b, 0.1);
    for k in (0..=20).filter(|k| *k != 9 && *k != 10 && *k != 11) {
        g.add(&disc(5.0, k as f64 * 0.5, 0.4));
    }
    let way = g
        .search(DVec2::new(1.0, 5.0), DVec2::new(9.0, 5.0))
        .expect("the gap lets a way through");
    let wall: Vec<Obstacle> = (0..=20)
        .filter(|k| *k != 9 && *k != 10 && *k != 11)
        .map(|k| disc(5.0, k as f64 * 0.5, 0.4))
        .collect();
    for p in &way[1..way.len() - 1] {
        for o in &wall {
            assert!(
                (*p - o.center).length() >= o.radius,
                "vertex {p} lies inside the disc at {}",
                o.center
            );
        }
    }
    let crossing = way.iter().find(|p| (p.x - 5.0).abs() < 0.1).unwrap();
    assert!(
        (4.4..=5.6).contains(&crossing.y),
        "the way crosses the wall in the gap, not at y = {}",
        crossing.y
    );
}

#[test]
fn no_diagonal_squeeze_between_two_blocked_cells() {
    // Two tiny discs block cells (1,2) and (2,1) of a 0.1 m grid, which meet only at a corner:
    // from cell (1,1) to cell (2,2) the search may not step diagonally between them.
    let b = bounds(0.4, 0.4);
    let mut g = Grid::new(&b, 0.1);
    g.add(&disc(0.15, 0.25, 0.01));
    g.add(&disc(0.25, 0.15, 0.01));
    let way = g
        .search(DVec2::new(0.15, 0.15), DVec2::new(0.25, 0.25))
        .expect("round the outside");
    assert!(
        way.len() > 2,
        "the way goes round the two blocked cells, not diagonally between them: {way:?}"
    );
}

#[test]
fn the_cell_size_is_half_the_largest_step_unless_the_grid_would_be_huge() {
    assert_eq!(cell_size(&bounds(10.0, 10.0), 0.1), 0.05);
    let big = cell_size(&bounds(1000.0, 1000.0), 0.1);
    assert!(
        (1000.0 / big).powi(2) <= 250_001.0,
        "a 1 km square gets at most 250 000 cells, not {}",
        (1000.0 / big).powi(2)
    );
}

/// The BARN worlds (public benchmark data, not part of the project: `../shared/benchmarks`, or
/// `APF_BENCHMARKS`), or None with a line saying that the test did not run and why.
fn barn_data() -> Option<std::path::PathBuf> {
    let dir = barn::default_dir();
    if barn::present(&dir) {
        Some(dir)
    } else {
        eprintln!(
            "SKIPPED: the BARN worlds are not at {} (set APF_BENCHMARKS to the benchmarks folder)",
            dir.display()
        );
        None
    }
}

/// The target: `robust` and `guided` reach every one of the 300 BARN worlds, strictly
/// (inside the bounds, the 0.27 m disc never touching a cylinder, within 100 s at 0.5 m/s).
#[test]
fn robust_and_guided_reach_every_barn_world_strictly() {
    let Some(dir) = barn_data() else { return };
    let worlds = barn::load(&dir, None).expect("the BARN worlds load");
    assert_eq!(worlds.len(), 300);
    for planner in [Planner::Robust, Planner::Guided] {
        let failed: Vec<usize> = worlds
            .iter()
            .filter(|w| {
                barn::trial(w, planner, barn::ROBOT_SPEED)
                    .map_or(true, |t| t.verdict != Verdict::Success)
            })
            .map(|w| w.entry.world)
            .collect();
        assert!(
            failed.is_empty(),
            "{} should reach every BARN world; failed: {failed:?}",
            planner.name()
        );
    }
}

/// World 24 is the one whose loop was diagnosed: boundary following started and ended again
/// every few steps; now the recurring minimum makes the vehicle plan over its memory.
#[test]
fn a_recurring_minimum_in_barn_world_24_plans_over_the_memory() {
    let Some(dir) = barn_data() else { return };
    let worlds = barn::load(&dir, None).unwrap();
    let w = worlds.iter().find(|w| w.entry.world == 24).unwrap();
    let ctx = IndexedScene::new(&w.scenario).unwrap();
    let r = ctx.run_toggles(Toggles::ROBUST).unwrap();
    assert!(r.metrics.strict_success, "world 24: {:?}", r.outcome);
    let replans: Vec<&Event> = r
        .events
        .iter()
        .filter(|e| matches!(e, Event::Replan { .. }))
        .collect();
    assert!(
        !replans.is_empty(),
        "a replan over the memory, events: {:?}",
        r.events
    );
    let follows = r
        .events
        .iter()
        .filter(|e| matches!(e, Event::FollowStart { .. }))
        .count();
    assert!(
        follows < 20,
        "no follow/leave loop: {follows} follow starts"
    );
    if let Event::Replan {
        remembered, length, ..
    } = replans[0]
    {
        assert!(*remembered > 0 && *remembered <= w.scenario.obstacles.len());
        assert!(*length > 0.0);
    }
}

/// Seeds 942 and 1066 at 0.045 discs/m² used to circle a disc that almost touches a wall until
/// the budget ran out; a follow longer than the straight way now asks the memory.
#[test]
fn a_follow_longer_than_the_straight_way_asks_the_memory() {
    let spec = ClutterSpec {
        density: 0.045,
        ..ClutterSpec::default()
    };
    for seed in [942, 1066] {
        let s = clutter_scenario(&spec, seed);
        let ctx = IndexedScene::new(&s).unwrap();
        let r = ctx.run_toggles(Toggles::ROBUST).unwrap();
        assert!(
            r.metrics.strict_success,
            "seed {seed}: robust should reach the goal, got {:?}",
            r.outcome
        );
        assert!(
            r.events.iter().any(|e| matches!(
                e,
                Event::FollowEnd {
                    reason: FollowEndReason::Replanned,
                    ..
                }
            )),
            "seed {seed}: the long follow ends by a replan"
        );
    }
}
