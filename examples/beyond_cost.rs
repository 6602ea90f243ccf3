//! What the planners beyond the paper cost: the exact shortest path against the obstacle
//! count, and plan time per step of `robust` / `guided` against the paper's improved APF.
//! `cargo run --release --example beyond_cost` (figures quoted in the README).

use apf::planners::{Context, Planner};
use apf::random_field::{clutter_scenario, ClutterSpec};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    println!("shortest path, median of 5 seeds (density 0.03 per m2, area grown with the count):");
    for n in [10usize, 40, 100, 200, 300, 1000] {
        let size = (n as f64 / 0.03).sqrt();
        let spec = ClutterSpec {
            size,
            density: 0.03,
            ..ClutterSpec::default()
        };
        let times: Vec<f64> = (0..5)
            .map(|seed| {
                let s = clutter_scenario(&spec, seed);
                let ctx = Context::new(&s).expect("generated scenes are valid");
                let t = web_time::Instant::now();
                let _ = ctx.shortest();
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        println!("  {n:>5} discs: {:.2} ms", median(times));
    }
    println!("plan time per step, 100 scenes at 0.03 per m2 (microseconds, median):");
    for p in [
        Planner::Traditional,
        Planner::Improved,
        Planner::Robust,
        Planner::Guided,
    ] {
        let per_step: Vec<f64> = (0..100)
            .filter_map(|seed| {
                let s = clutter_scenario(&ClutterSpec::default(), seed);
                let ctx = Context::new(&s).ok()?;
                // Warm the shortest-path caches so guided's time is its own loop.
                let _ = ctx.guidance();
                let r = ctx.run(p, None, 0).ok()?.result;
                (r.metrics.steps > 0).then(|| 1e3 * r.metrics.time_ms / r.metrics.steps as f64)
            })
            .collect();
        println!("  {:12} {:.2} us/step", p.name(), median(per_step));
    }
}
