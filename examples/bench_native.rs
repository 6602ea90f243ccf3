//! Native `plan()` timings per scenario, as JSON for `examples/node/bench.mjs` to compare with
//! the wasm build: `make bench-wasm`.
//!
//! For each scenario and planner (traditional, improved) the median of 1001 timed runs after a
//! warm-up of at least 200 runs (and 250 ms in the first of three rounds over every cell), a
//! cell's figure the median of its three rounds: the protocol of `examples/node/bench.mjs`,
//! whose wasm needs the time to be compiled optimised. Microseconds.

use std::path::Path;
use std::time::Instant;

use apf::{plan, Scenario, Toggles};

const ROUNDS: usize = 3;

fn median_us(mut f: impl FnMut(), warm_ms: u128) -> f64 {
    let warm = Instant::now();
    let mut runs = 0;
    while runs < 200 || warm.elapsed().as_millis() < warm_ms {
        f();
        runs += 1;
    }
    let mut t: Vec<f64> = (0..1001)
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
    let mut cells = Vec::new();
    for f in files {
        let s = Scenario::from_json(&std::fs::read_to_string(&f)?)?;
        let name = f.file_stem().unwrap().to_string_lossy().to_string();
        for (label, t) in [
            ("traditional", Toggles::TRADITIONAL),
            ("improved", Toggles::IMPROVED),
        ] {
            cells.push((name.clone(), label, s.clone(), t, Vec::new()));
        }
    }
    for round in 0..ROUNDS {
        for (_, _, s, t, us) in &mut cells {
            us.push(median_us(
                || {
                    std::hint::black_box(plan(s, *t).unwrap());
                },
                if round == 0 { 250 } else { 0 },
            ));
        }
    }
    let mut out = serde_json::Map::new();
    for (name, label, _, _, mut us) in cells {
        us.sort_by(f64::total_cmp);
        let row = out
            .entry(name)
            .or_insert_with(|| serde_json::Map::new().into());
        row[label] = us[us.len() / 2].into();
    }
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}
