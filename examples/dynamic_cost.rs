//! What a step of the time-aware `robust` costs among moving discs (ours): scenes of
//! 10 to 300 discs, every one moving at 0.5 m/s in a seeded direction, the vehicle at 1 m/s;
//! the median over 5 seeds of plan time per step (waits count as steps), and the space-time
//! yardstick's time per scene. `cargo run --release --example dynamic_cost` (figures in docs/vehicle.md).

use apf::planners::{IndexedScene, Planner};
use apf::random_field::{random_scenario, FieldSpec};
use glam::DVec2;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    println!("discs | robust us/step | spacetime ms/scene");
    for n in [10usize, 30, 100, 300] {
        let size = (n as f64 / 0.03).sqrt().max(20.0);
        let spec = FieldSpec {
            size,
            count: (n, n),
            radius: (0.3, 0.8),
            ..FieldSpec::default()
        };
        let (mut per_step, mut yard) = (Vec::new(), Vec::new());
        for seed in 0..5u64 {
            let mut s = random_scenario(&spec, seed);
            s.velocities = (0..s.obstacles.len())
                .map(|i| DVec2::from_angle(i as f64 * 2.3 + seed as f64) * 0.5)
                .collect();
            let ctx = IndexedScene::new(&s).expect("generated scenes are valid");
            let t = web_time::Instant::now();
            let r = ctx
                .run_toggles(Planner::Robust.info().preset)
                .expect("robust runs");
            per_step.push(t.elapsed().as_secs_f64() * 1e6 / r.steps.len().max(1) as f64);
            let t = web_time::Instant::now();
            let _ = ctx.earliest_arrival();
            yard.push(t.elapsed().as_secs_f64() * 1e3);
        }
        println!("{n:5} | {:14.1} | {:18.1}", median(per_step), median(yard));
    }
}
