//! Regenerate the golden results that the native and the wasm suites compare against:
//! `cargo run --release --example golden` (writes `tests/golden/<scenario>.json`).
//!
//! Each file holds, per planner (traditional, improved, RRT seed 0), the outcome and the path
//! of the native build. Regenerate after any intended change to the planner.

use std::path::Path;

use apf::{plan, rrt, Scenario, Toggles};
use serde_json::json;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut entries: Vec<_> = std::fs::read_dir(root.join("scenarios"))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    entries.sort();
    for path in entries {
        let s = Scenario::from_json(&std::fs::read_to_string(&path)?)?;
        let t = plan(&s, Toggles::TRADITIONAL)?;
        let i = plan(&s, Toggles::IMPROVED)?;
        let r = rrt(&s, 0)?.result;
        let out = json!({
            "traditional": {"outcome": t.outcome, "path": t.path},
            "improved": {"outcome": i.outcome, "path": i.path},
            "rrt_seed0": {"outcome": r.outcome, "path": r.path},
        });
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        let dest = root.join("tests/golden").join(format!("{name}.json"));
        std::fs::write(&dest, serde_json::to_string(&out)? + "\n")?;
        println!("wrote {}", dest.display());
    }
    Ok(())
}
