//! Ours: `robust` and `guided` on a LiDAR (discs perceived from hit points,
//! `apf::perception::discs`). Strict success on the paper's random fields (section 4.7,
//! seeds 0-99) and on BARN's 50 test worlds, for a 360-beam LiDAR reaching 4 m at 0, 0.5
//! and 1 cm of range noise (and a 180-beam one at 2 cm); traditional APF on the same LiDAR
//! for comparison. Then among moving discs (discs tracked from the scans,
//! `apf::perception::tracking`): the crowd and looping sweeps (seeds 0-99; the tracker was tuned
//! on seeds 1000-1099), with `robust` told every disc within the same 4 m exactly as the
//! reference. `cargo run --release --example lidar` (figures in docs/vehicle.md, about eight minutes;
//! `-- moving` for the moving part alone, about two).

#[cfg(not(target_family = "wasm"))]
fn main() {
    use apf::planners::Planner;

    let planners = [Planner::Traditional, Planner::Robust, Planner::Guided];
    if std::env::args().nth(1).as_deref() != Some("moving") {
        static_part(&planners);
    }
    moving_part(&planners);
}

#[cfg(not(target_family = "wasm"))]
fn moving_part(planners: &[apf::planners::Planner]) {
    use apf::experiments::crowd::{crowd_scenario, trial_in, Verdict};
    use apf::experiments::looping::looping_scenario;
    use apf::planners::{IndexedScene, Planner};

    println!();
    println!("world | noise (m) | traditional / robust / guided on the LiDAR: success % (collisions) | robust told every disc within 4 m | median arrival (s) robust LiDAR / told");
    type Make = fn(usize, u64) -> apf::Scenario;
    let sweeps: [(&str, usize, f64, Make); 6] = [
        ("crowd", 5, 25.0, crowd_scenario),
        ("crowd", 10, 25.0, crowd_scenario),
        ("crowd", 20, 25.0, crowd_scenario),
        ("looping", 5, 60.0, looping_scenario),
        ("looping", 10, 60.0, looping_scenario),
        ("looping", 15, 60.0, looping_scenario),
    ];
    for noise in [0.0, 0.01] {
        for (name, n, limit, make) in sweeps {
            let (mut ok, mut hit) = ([0; 3], [0; 3]);
            let mut told = 0;
            let (mut arrive, mut arrive_told) = (Vec::new(), Vec::new());
            for seed in 0..100 {
                let mut s = make(n, seed);
                s.params.sensor_range = 4.0;
                let exact = IndexedScene::new(&s).expect("a valid case");
                let t = trial_in(&exact, Planner::Robust, seed, limit).expect("a crowd case plans");
                told += usize::from(t.verdict == Verdict::Success);
                arrive_told.extend(t.arrival);
                s.params.lidar_beams = 360;
                s.params.lidar_noise = noise;
                s.params.lidar_seed = seed;
                let ctx = IndexedScene::new(&s).expect("a valid case");
                for (k, p) in planners.iter().enumerate() {
                    let t = trial_in(&ctx, *p, seed, limit).expect("a crowd case plans");
                    ok[k] += usize::from(t.verdict == Verdict::Success);
                    hit[k] += usize::from(t.verdict == Verdict::Collision);
                    if *p == Planner::Robust {
                        arrive.extend(t.arrival);
                    }
                }
            }
            let median = |v: &[f64]| apf::sweep::quantile(v, 0.5).unwrap_or(f64::NAN);
            println!(
                "{name} {n} | {noise} | {} ({}) / {} ({}) / {} ({}) | {told} | {:.1} / {:.1}",
                ok[0],
                hit[0],
                ok[1],
                hit[1],
                ok[2],
                hit[2],
                median(&arrive),
                median(&arrive_told)
            );
        }
    }
}

#[cfg(not(target_family = "wasm"))]
fn static_part(planners: &[apf::planners::Planner]) {
    use apf::experiments::barn::{load, trial, Verdict};
    use apf::planners::{IndexedScene, Planner};
    use apf::random_field::{random_scenario, FieldSpec};

    let dir = apf::experiments::barn::default_dir();
    let worlds = load(&dir, None).unwrap_or_else(|e| panic!("{e}"));
    println!("beams | noise (m) | random fields: traditional / robust / guided (of 100) | BARN test: traditional / robust / guided (of 50), robust's failures");
    for (beams, noise) in [(360, 0.0), (360, 0.005), (360, 0.01), (180, 0.02)] {
        let set = |p: &mut apf::params::Params| {
            p.sensor_range = 4.0;
            p.lidar_beams = beams;
            p.lidar_noise = noise;
        };
        let mut fields = [0; 3];
        for seed in 0..100 {
            let mut s = random_scenario(&FieldSpec::default(), seed);
            set(&mut s.params);
            let ctx = IndexedScene::new(&s).expect("a random field is valid");
            for (k, p) in planners.iter().enumerate() {
                let ok = ctx
                    .run(*p, None, seed)
                    .is_ok_and(|r| r.result.metrics.strict_success);
                fields[k] += usize::from(ok);
            }
        }
        let mut barn = [0; 3];
        let (mut collided, mut timed_out) = (0, 0);
        for w in worlds.iter().filter(|w| w.entry.world % 6 == 0) {
            let mut w = w.clone();
            set(&mut w.scenario.params);
            for (k, p) in planners.iter().enumerate() {
                let v = trial(&w, *p, 1.0).map(|t| t.verdict);
                barn[k] += usize::from(v == Ok(Verdict::Success));
                if *p == Planner::Robust {
                    collided += usize::from(v == Ok(Verdict::Collision));
                    timed_out += usize::from(v == Ok(Verdict::Timeout));
                }
            }
        }
        println!(
            "{beams} | {noise} | {} / {} / {} | {} / {} / {} (robust: {collided} collisions, {timed_out} timeouts)",
            fields[0], fields[1], fields[2], barn[0], barn[1], barn[2]
        );
    }
}

#[cfg(target_family = "wasm")]
fn main() {}
