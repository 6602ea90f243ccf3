//! What the planners beyond the paper cost: the exact shortest path against the obstacle
//! count, and plan time per step of `robust` / `guided` against the paper's improved APF.
//! `cargo run --release --example beyond_cost` (figures quoted in docs/planners.md).

use apf::planners::{IndexedScene, Planner};
use apf::random_field::{clutter_scenario, ClutterSpec};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    use apf::planners::shortest::{shortest_in, shortest_in_eager};
    println!("shortest path, median of 5 seeds (density 0.03 per m2, area grown with the count), lazy A* / the whole graph:");
    for n in [10usize, 40, 100, 200, 400, 1000] {
        let size = (n as f64 / 0.03).sqrt();
        let spec = ClutterSpec {
            size,
            density: 0.03,
            ..ClutterSpec::default()
        };
        let (mut lazy, mut eager) = (Vec::new(), Vec::new());
        for seed in 0..5 {
            let s = clutter_scenario(&spec, seed);
            let b = s.bounds_rect();
            let t = web_time::Instant::now();
            let l = shortest_in(s.start, s.goal, &b, &s.obstacles);
            lazy.push(t.elapsed().as_secs_f64() * 1e3);
            if n <= 400 {
                let t = web_time::Instant::now();
                let e = shortest_in_eager(s.start, s.goal, &b, &s.obstacles);
                eager.push(t.elapsed().as_secs_f64() * 1e3);
                assert_eq!(l.map(|p| p.length), e.map(|p| p.length), "the same length");
            }
        }
        let e = if eager.is_empty() {
            "-".to_string()
        } else {
            format!("{:.2} ms", median(eager))
        };
        println!("  {n:>5} discs: {:.2} ms / {e}", median(lazy));
    }
    #[cfg(not(target_family = "wasm"))]
    if let Ok(worlds) = apf::experiments::barn::load(&apf::experiments::barn::default_dir(), None) {
        let (mut lazy, mut eager, mut count) = (Vec::new(), Vec::new(), Vec::new());
        for w in worlds.iter().filter(|w| w.entry.world % 6 == 0) {
            let s = &w.scenario;
            let discs = apf::world::inflate(&s.obstacles, s.params.robot_radius);
            let b = s.bounds_rect();
            count.push(discs.len() as f64);
            let t = web_time::Instant::now();
            let _ = shortest_in(s.start, s.goal, &b, &discs);
            lazy.push(t.elapsed().as_secs_f64() * 1e3);
            let t = web_time::Instant::now();
            let _ = shortest_in_eager(s.start, s.goal, &b, &discs);
            eager.push(t.elapsed().as_secs_f64() * 1e3);
        }
        println!(
            "  BARN test worlds (median {} discs, footprint-inflated): {:.2} ms / {:.2} ms",
            median(count),
            median(lazy),
            median(eager)
        );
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
                let ctx = IndexedScene::new(&s).ok()?;
                // Warm the shortest-path caches so guided's time is its own loop.
                let _ = ctx.guidance();
                let r = ctx.run(p, None, 0).ok()?.result;
                (r.metrics.steps > 0).then(|| 1e3 * r.metrics.time_ms / r.metrics.steps as f64)
            })
            .collect();
        println!("  {:12} {:.2} us/step", p.name(), median(per_step));
    }
}
