//! Fuzz target: scenario parsing + validation + one APF and one RRT run.
//!
//! `make fuzz` (or `RUSTC_BOOTSTRAP=1 cargo fuzz run scenario -- -max_total_time=300`).
//! Budgets are clamped so a single input stays fast; everything else is the real code path.
#![no_main]

use apf::{plan, rrt, Improvements, Scenario};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(mut s) = Scenario::from_json(text) else { return };
    s.params.max_iterations = s.params.max_iterations.min(3000);
    s.params.rrt_max_samples = s.params.rrt_max_samples.min(2000);
    s.obstacles.truncate(2000);
    for t in [Improvements::TRADITIONAL, Improvements::IMPROVED] {
        let r = plan(&s, t).expect("a validated scenario plans");
        assert!(r.path.iter().all(|p| p.is_finite()), "non-finite path point");
        assert!(r.metrics.steps <= s.params.max_iterations);
    }
    let run = rrt(&s, 0).expect("a validated scenario plans");
    assert!(run.result.path.iter().all(|p| p.is_finite()));
});
