//! Clutter scenes for the yardstick's cost in wasm (`make bench-yardstick`): writes
//! `target/yardstick/N-SEED.json` for 100, 400 and 1000 discs (density 0.03 per m2, seeds
//! 0-4) and prints the native time of the lazy search and, up to 400 discs, of the whole graph.

#[cfg(not(target_family = "wasm"))]
fn main() {
    use apf::planners::shortest::{shortest_in, shortest_in_eager};
    use apf::random_field::{clutter_scenario, ClutterSpec};
    let dir = std::path::Path::new("target/yardstick");
    std::fs::create_dir_all(dir).expect("target/yardstick");
    let mut rows = Vec::new();
    for n in [100usize, 400, 1000] {
        let spec = ClutterSpec {
            size: (n as f64 / 0.03).sqrt(),
            density: 0.03,
            ..ClutterSpec::default()
        };
        for seed in 0..5 {
            let s = clutter_scenario(&spec, seed);
            std::fs::write(dir.join(format!("{n}-{seed}.json")), s.to_json())
                .expect("write a scene");
            let b = s.bounds_rect();
            let median = |f: &dyn Fn()| {
                let mut t: Vec<f64> = (0..5)
                    .map(|_| {
                        let c = web_time::Instant::now();
                        f();
                        c.elapsed().as_secs_f64() * 1e3
                    })
                    .collect();
                t.sort_by(f64::total_cmp);
                t[2]
            };
            let lazy = median(&|| {
                let _ = shortest_in(s.start, s.goal, &b, &s.obstacles);
            });
            let eager = (n <= 400).then(|| {
                median(&|| {
                    let _ = shortest_in_eager(s.start, s.goal, &b, &s.obstacles);
                })
            });
            rows.push(
                serde_json::json!({"discs": n, "seed": seed, "lazy_ms": lazy, "eager_ms": eager}),
            );
        }
    }
    println!("{}", serde_json::to_string_pretty(&rows).expect("json"));
}

#[cfg(target_family = "wasm")]
fn main() {}
