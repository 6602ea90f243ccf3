//! Ours: tracking discs from LiDAR scans among moving obstacles
//! (`apf::perception::tracking`), and `robust` / `guided` driving on the tracks.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::geometry::Obstacle;
use apf::params::Params;
use apf::perception::discs::fit_circle_geometric;
use apf::perception::tracking::{Seen, Tracker, SETTLE};
use apf::world::lidar_scan;
use glam::DVec2;

fn lidar(noise: f64) -> Params {
    Params {
        sensor_range: 5.0,
        lidar_beams: 360,
        lidar_noise: noise,
        ..Default::default()
    }
}

/// Scan `discs(t)` from `q(t)` every 0.1 s for `steps` steps; the tracks after each scan.
fn follow(
    p: &Params,
    steps: u64,
    q: impl Fn(f64) -> DVec2,
    discs: impl Fn(f64) -> Vec<Obstacle>,
) -> (Tracker, Vec<Vec<Seen>>) {
    let mut tracker = Tracker::new();
    let mut all = Vec::new();
    for step in 0..steps {
        let t = step as f64 * 0.1;
        let hits = lidar_scan(q(t), &discs(t), p, step);
        tracker.update(q(t), t, &hits, p);
        all.push(tracker.seen(t, p));
    }
    (tracker, all)
}

fn nearest(seen: &[Seen], c: DVec2) -> Option<Seen> {
    seen.iter()
        .copied()
        .min_by(|a, b| (a.center - c).length().total_cmp(&(b.center - c).length()))
}

#[test]
fn the_geometric_circle_fit_recovers_a_circle_from_a_short_arc() {
    let c = DVec2::new(1.0, 2.0);
    let pts: Vec<DVec2> = (0..9)
        .map(|k| c + DVec2::from_angle(1.0 + 0.05 * f64::from(k)) * 0.6)
        .collect();
    let (fc, r) = fit_circle_geometric(c + DVec2::new(0.1, -0.05), 0.5, &pts);
    assert!((fc - c).length() < 1e-6, "centre {fc:?}, expected {c:?}");
    assert!((r - 0.6).abs() < 1e-6, "radius {r}, expected 0.6");
}

#[test]
fn a_moving_disc_is_tracked_with_its_velocity() {
    let v = DVec2::new(-0.8, 0.6);
    let disc = |t: f64| vec![Obstacle::disc(DVec2::new(3.0, -1.0) + v * t, 0.5)];
    for (noise, pos, vel) in [(0.0, 1e-3, 1e-2), (0.01, 0.05, 0.2)] {
        let p = lidar(noise);
        let (tracker, all) = follow(&p, 20, |_| DVec2::ZERO, disc);
        // From the fourth scan on (three centres), every scan.
        for (k, seen) in all.iter().enumerate().skip(3) {
            let c = disc(k as f64 * 0.1)[0].center;
            let s = nearest(seen, c).expect("the disc has a track");
            assert!(
                (s.center - c).length() <= pos,
                "noise {noise}, scan {k}: track at {:?}, disc at {c:?} (within {pos} m expected)",
                s.center
            );
            assert!(
                (s.velocity - v).length() <= vel,
                "noise {noise}, scan {k}: velocity {:?}, expected {v:?} within {vel} m/s",
                s.velocity
            );
            assert!(s.known, "a track seen three times has a trusted velocity");
            assert!(
                s.radius >= 0.5 - 1e-6,
                "the reported radius covers the disc (got {})",
                s.radius
            );
        }
        assert!(
            tracker.still().is_empty(),
            "a moving disc never joins the still map (noise {noise})"
        );
    }
}

#[test]
fn a_still_disc_joins_the_map_and_a_new_track_trusts_no_velocity() {
    let p = lidar(0.005);
    let disc = Obstacle::disc(DVec2::new(2.0, 0.5), 0.4);
    let steps = (SETTLE / 0.1).ceil() as u64 + 3;
    let (tracker, all) = follow(
        &p,
        steps,
        |t| DVec2::new(0.2 * t, 0.0),
        |_| vec![disc.clone()],
    );
    let first = nearest(&all[0], disc.center).expect("seen at once");
    assert!(!first.known, "one scan gives no velocity");
    assert_eq!(first.velocity, DVec2::ZERO);
    assert_eq!(
        tracker.still().len(),
        1,
        "the still disc settled into the map"
    );
    let d = tracker.still()[0].clone();
    assert!(
        (d.center - disc.center).length() + disc.radius <= d.radius + 1e-9,
        "the map's disc {d:?} holds the true one {disc:?}"
    );
    assert!(
        all.last().unwrap().is_empty(),
        "once settled it is no longer a track"
    );
}

#[test]
fn a_turn_is_followed_within_a_few_scans() {
    // Straight at (0, 1) m/s for 1 s, then at (1, 0).
    let at = |t: f64| {
        let c = DVec2::new(2.5, -1.0);
        if t <= 1.0 {
            c + DVec2::Y * t
        } else {
            c + DVec2::Y + DVec2::X * (t - 1.0)
        }
    };
    let p = lidar(0.0);
    let (_, all) = follow(
        &p,
        20,
        |_| DVec2::ZERO,
        |t| vec![Obstacle::disc(at(t), 0.5)],
    );
    for (k, seen) in all.iter().enumerate().skip(13) {
        let s = nearest(seen, at(k as f64 * 0.1)).expect("tracked through the turn");
        assert!(
            (s.velocity - DVec2::X).length() < 0.05,
            "scan {k} (0.3 s after the turn or later): velocity {:?}, expected (1, 0)",
            s.velocity
        );
    }
}

#[test]
fn two_overlapping_discs_get_two_tracks() {
    let p = lidar(0.0);
    let discs = |t: f64| {
        vec![
            Obstacle::disc(DVec2::new(3.0, -0.35 + 0.5 * t), 0.5),
            Obstacle::disc(DVec2::new(3.2, 0.35 - 0.5 * t), 0.5),
        ]
    };
    let (_, all) = follow(&p, 4, |_| DVec2::ZERO, discs);
    let d = discs(0.3);
    for o in &d {
        let s = nearest(&all[3], o.center).expect("a track");
        assert!(
            (s.center - o.center).length() < 0.01,
            "disc at {:?}: nearest track at {:?} (the seam between them splits the scan)",
            o.center,
            s.center
        );
    }
}

/// Held-out seeds (5000-5039; tuned on 1000-1099, reported on 0-99): with a 360-beam LiDAR of
/// 4 m and 1 cm noise, `robust` crosses crowds of 10 and looping worlds of 10 discs, and
/// `guided` too, never touching a disc in a success (strict success is judged over time).
#[cfg(not(target_family = "wasm"))]
#[test]
fn robust_and_guided_drive_on_tracks_among_moving_discs() {
    use apf::experiments::crowd::{crowd_scenario, trial_in, Verdict};
    use apf::experiments::looping::looping_scenario;
    use apf::planners::{IndexedScene, Planner};
    let cases = 40;
    for (name, limit, make) in [
        (
            "crowds of 10",
            25.0,
            crowd_scenario as fn(usize, u64) -> apf::Scenario,
        ),
        ("looping worlds of 10", 60.0, looping_scenario),
    ] {
        for planner in [Planner::Robust, Planner::Guided] {
            let mut ok = 0;
            for seed in 5000..5000 + cases {
                let mut s = make(10, seed);
                s.params.sensor_range = 4.0;
                s.params.lidar_beams = 360;
                s.params.lidar_noise = 0.01;
                s.params.lidar_seed = seed;
                let ctx = IndexedScene::new(&s).expect("a valid case");
                let t = trial_in(&ctx, planner, seed, limit).expect("the case plans");
                ok += usize::from(t.verdict == Verdict::Success);
            }
            assert!(
                ok * 100 >= 85 * cases as usize,
                "{} on a LiDAR crosses at least 85 % of {name} (got {ok} of {cases})",
                planner.name()
            );
        }
    }
}

/// Ours: the page's picture of the tracks (`tracking::replay`) follows the moving
/// discs of a run: at the run's middle every disc within 3 m of the robot and in plain view
/// has a track within 0.3 m of where it really is.
#[cfg(not(target_family = "wasm"))]
#[test]
fn the_replayed_tracks_follow_the_moving_discs() {
    use apf::experiments::crowd::crowd_scenario;
    use apf::planners::{tracking::replay, IndexedScene, Planner};
    let mut s = crowd_scenario(5, 5100);
    s.params.sensor_range = 4.0;
    s.params.lidar_beams = 360;
    s.params.lidar_seed = 5100;
    let r = IndexedScene::new(&s)
        .unwrap()
        .run(Planner::Robust, None, 0)
        .unwrap()
        .result;
    let mid = r.path.len() / 2;
    let (tracks, _) = replay(&s, &r.path, &r.times, mid);
    assert!(
        !tracks.is_empty(),
        "a crowd of 5 has tracks at the middle of the run"
    );
    let t = r.times[mid];
    let now = apf::world::Motion::of(&s).discs_at(&s.obstacles, &s.bounds_rect(), t);
    let q = r.path[mid];
    for o in now.iter().filter(|o| (o.center - q).length() < 3.0) {
        // In plain view: no other disc between the robot and this one.
        let hidden = now.iter().any(|b| {
            !std::ptr::eq(b, o) && apf::geometry::segment_circle_entry(q, o.center, b).is_some()
        });
        if hidden {
            continue;
        }
        let best = tracks
            .iter()
            .map(|k| (k.center - o.center).length())
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 0.3,
            "a disc at {} (t = {t:.2} s) has no track within 0.3 m (nearest {best:.3} m)",
            o.center
        );
    }
}

/// A long wall the vehicle drives along (1 mm of noise, a 30 m laser, as DynaBARN's
/// walls through the Jackal's) is still structure from the first scan: no track slides along
/// it, and its hits are mapped as still discs on its surface.
#[test]
fn a_wall_driven_along_is_mapped_at_once_and_never_tracked_as_a_mover() {
    let p = Params {
        sensor_range: 30.0,
        lidar_beams: 720,
        lidar_noise: 0.001,
        ..Default::default()
    };
    let wall = Obstacle::shaped(
        DVec2::new(0.0, 2.0),
        apf::shape::Shape::new(apf::shape::Spec::Box {
            size: DVec2::new(20.0, 0.5),
            yaw: 0.0,
        }),
    );
    let (tracker, all) = follow(
        &p,
        30,
        |t| DVec2::new(-3.0 + 2.0 * t, 0.0),
        |_| vec![wall.clone()],
    );
    for (k, seen) in all.iter().enumerate() {
        let q = DVec2::new(-3.0 + 0.2 * k as f64, 0.0);
        // Far along the wall, where its hits grow sparse (a beam every 0.7 m at 12 m), a
        // fragment may appear before it settles; none is near the vehicle and none is
        // trusted to move.
        let wrong: Vec<&Seen> = seen
            .iter()
            .filter(|s| (s.center.y - 1.75).abs() < 1.0)
            .filter(|s| (s.known && s.velocity != DVec2::ZERO) || (s.center - q).length() < 4.0)
            .collect();
        assert!(
            wrong.is_empty(),
            "scan {k}: expected no trusted moving track on the wall's face and none within 4 m, got {wrong:?}"
        );
    }
    let on_face = tracker
        .still()
        .iter()
        .filter(|o| (o.center.y - o.radius - 1.75).abs() < 0.05)
        .count();
    assert!(
        on_face >= 10,
        "the wall's face is mapped as still discs on it: {on_face} of {}",
        tracker.still().len()
    );
}

/// ... while discs side by side in a row (a queue of people) are not a wall: each is tracked.
#[test]
fn a_row_of_discs_side_by_side_is_not_a_wall() {
    let p = Params {
        sensor_range: 30.0,
        lidar_beams: 720,
        lidar_noise: 0.001,
        ..Default::default()
    };
    let row = |t: f64| -> Vec<Obstacle> {
        (0..6)
            .map(|k| Obstacle::disc(DVec2::new(-2.5 + f64::from(k), 3.0 + 0.5 * t), 0.45))
            .collect()
    };
    let (_, all) = follow(&p, 10, |_| DVec2::ZERO, row);
    let last = all.last().expect("scans");
    for o in row(0.9) {
        let s = nearest(last, o.center).expect("a track");
        assert!(
            (s.center - o.center).length() < 0.05 && s.velocity.y > 0.3,
            "disc at {:?}: expected a track moving up at 0.5 m/s, nearest {s:?}",
            o.center
        );
    }
}

/// A 270-degree laser does not see behind the vehicle: a track there coasts (it is not taken
/// for gone because no beam returned from where the laser does not look).
#[test]
fn a_track_behind_a_narrow_laser_coasts_instead_of_vanishing() {
    let p = Params {
        sensor_range: 10.0,
        lidar_beams: 540,
        lidar_fov: 270.0,
        ..Default::default()
    };
    let mut tracker = Tracker::new();
    let disc = |t: f64| Obstacle::disc(DVec2::new(2.0 - 0.5 * t, 0.0), 0.3);
    // Facing +x the disc is in view for a second; then the vehicle faces -x.
    for step in 0..15u64 {
        let t = step as f64 * 0.1;
        let facing = if t < 1.0 { 0.0 } else { std::f64::consts::PI };
        let hits = apf::world::laser_scan(DVec2::ZERO, facing, &[disc(t)], &p, step).hits();
        tracker.update_facing(DVec2::ZERO, Some(facing), t, &hits, &p);
    }
    let seen = tracker.seen(1.4, &p);
    let s = nearest(&seen, disc(1.4).center).expect("the disc is still tracked behind");
    assert!(
        (s.center - disc(1.4).center).length() < 0.1,
        "predicted where it went: {s:?}, expected near {:?}",
        disc(1.4).center
    );
}

/// Where a beam from `q` along `d` first meets the circle `(c, r)`, if it does.
fn ray_circle(q: DVec2, d: DVec2, c: DVec2, r: f64) -> Option<f64> {
    let m = q - c;
    let b = m.dot(d);
    let disc = b * b - (m.length_squared() - r * r);
    if disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t > 0.0).then_some(t)
}

#[test]
fn a_short_flat_arc_never_becomes_a_giant_track_that_swallows_a_mover() {
    // A 1 m piece of a 6 m circle (too short to be a wall) at 3 m, and a disc of 0.4 m moving
    // beside it whose centre lies inside that circle: a giant track fitted to the arc would
    // take the disc for a fragment of itself.
    let p = Params {
        sensor_range: 30.0,
        ..lidar(0.0)
    };
    let (big, big_r) = (DVec2::new(9.0, 0.0), 6.0);
    let mover = |t: f64| DVec2::new(4.0, 1.5 + 0.5 * t);
    let q = DVec2::ZERO;
    let mut tracker = Tracker::new();
    let mut seen = Vec::new();
    for step in 0..12_u32 {
        let t = f64::from(step) * 0.1;
        let hits: Vec<DVec2> = (0..360)
            .filter_map(|k| {
                let d = DVec2::from_angle(f64::from(k).to_radians());
                let arc = ray_circle(q, d, big, big_r).filter(|s| (q + d * s).y.abs() <= 0.5);
                let disc = ray_circle(q, d, mover(t), 0.4);
                let s = match (arc, disc) {
                    (Some(a), Some(b)) => a.min(b),
                    (a, b) => a.or(b)?,
                };
                Some(q + d * s)
            })
            .collect();
        tracker.update(q, t, &hits, &p);
        seen = tracker.seen(t, &p);
        let cap = apf::perception::discs::max_track_radius(&p);
        for s in &seen {
            assert!(
                s.radius <= cap + 1e-9,
                "scan {step}: a track of radius {:.2} m at {:?}, expected none above {cap} m",
                s.radius,
                s.center
            );
        }
    }
    let end = mover(1.1);
    let k = nearest(&seen, end).expect("some track");
    assert!(
        (k.center - end).length() < 0.05 && (k.radius - 0.4).abs() < 0.05,
        "the mover at {end:?} (r 0.4) should be tracked; nearest track {:?} r {:.2}",
        k.center,
        k.radius
    );
    assert!(
        k.known && (k.velocity - DVec2::new(0.0, 0.5)).length() < 0.1,
        "its velocity should be known as (0, 0.5); got {:?} (known {})",
        k.velocity,
        k.known
    );
}

/// Two people of 0.3 m walking side by side 0.62-0.70 m apart past the robot, 1 cm of noise
/// (20 seeds): each keeps a track of its own size on its centre. With noise the hits of both
/// within the gate fit one circle of up to 1.35 m, which used to replace an established track
/// and swallow the pair (a third of the person-scans lost; CrowdNav's crowds collided).
#[test]
fn two_people_side_by_side_keep_their_own_tracks_through_noise() {
    let p = lidar(0.01);
    let (mut worst, mut good, mut total) = (0.0f64, 0, 0);
    for seed in 0..20u64 {
        let discs = move |t: f64| {
            let y = -2.0 + 0.8 * t;
            let gap = 0.62 + 0.02 * (seed % 5) as f64;
            vec![
                Obstacle::disc(DVec2::new(2.0, y), 0.3),
                Obstacle::disc(DVec2::new(2.0 + gap, y + 0.05 * (seed / 5) as f64), 0.3),
            ]
        };
        let mut tracker = Tracker::new();
        for step in 0..50u64 {
            let t = step as f64 * 0.1;
            let hits = lidar_scan(DVec2::ZERO, &discs(t), &p, step + 100 * seed);
            tracker.update(DVec2::ZERO, t, &hits, &p);
            let seen = tracker.seen(t, &p);
            for s in seen.iter().filter(|s| s.known) {
                worst = worst.max(s.radius);
            }
            if step >= 5 {
                for o in discs(t) {
                    total += 1;
                    if seen
                        .iter()
                        .any(|s| (s.center - o.center).length() < 0.05 && s.radius < 0.45)
                    {
                        good += 1;
                    }
                }
            }
        }
    }
    assert!(
        worst < 1.0,
        "an established track of {worst:.2} m: the pair fitted as one circle (at most 1.0 m expected)"
    );
    assert!(
        good * 10 >= total * 9,
        "each person tracked within 5 cm at its own size in {good} of {total} scans (at least 90 % expected)"
    );
}

/// A disc of 1 m entering the 5 m range is first fitted from a sliver (0.75 m at 1 cm of
/// noise); the next scan gives it its size.
#[test]
fn a_disc_first_seen_as_a_sliver_takes_its_size_at_the_next_scan() {
    let p = lidar(0.01);
    let (c0, v) = (DVec2::new(6.2, 0.0), DVec2::new(-0.8, 0.0));
    let mut tracker = Tracker::new();
    let mut first = None;
    for step in 0..12u64 {
        let t = step as f64 * 0.1;
        let hits = lidar_scan(DVec2::ZERO, &[Obstacle::disc(c0 + v * t, 1.0)], &p, step);
        tracker.update(DVec2::ZERO, t, &hits, &p);
        if let Some(s) = nearest(&tracker.seen(t, &p), c0 + v * t) {
            let since = *first.get_or_insert(step);
            if step > since {
                assert!(
                    (s.radius - 1.0).abs() < 0.06 && (s.center - (c0 + v * t)).length() < 0.05,
                    "scan {step}: a track of {:.2} m {:.2} m off the centre (1 m on it expected)",
                    s.radius,
                    (s.center - (c0 + v * t)).length()
                );
            }
        }
    }
    assert!(first.is_some(), "the disc was never tracked");
}
