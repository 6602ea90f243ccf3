//! Native `plan()` timings per scenario, as JSON for `examples/node/bench.mjs` to compare with
//! the wasm build: `make bench-wasm`.
//!
//! For each scenario and planner (traditional, improved) the median of 101 timed runs after 200
//! warm-up runs, in microseconds.

use std::path::Path;
use std::time::Instant;

use apf::{plan, Improvements, Scenario};

fn median_us(mut f: impl FnMut()) -> f64 {
    for _ in 0..200 {
        f();
    }
    let mut t: Vec<f64> = (0..101)
        .map(|_| {
            let c = Instant::now();
            f();
            c.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    let mut out = serde_json::Map::new();
    for f in files {
        let s = Scenario::from_json(&std::fs::read_to_string(&f)?)?;
        let name = f.file_stem().unwrap().to_string_lossy().to_string();
        let mut row = serde_json::Map::new();
        for (label, t) in [
            ("traditional", Improvements::TRADITIONAL),
            ("improved", Improvements::IMPROVED),
        ] {
            let us = median_us(|| {
                std::hint::black_box(plan(&s, t).unwrap());
            });
            row.insert(label.into(), us.into());
        }
        out.insert(name, row.into());
    }
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}
