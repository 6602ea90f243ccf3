//! The native build reproduces the committed golden results (the wasm suite checks the same
//! files through the exported API). Regenerate with `cargo run --release --example golden`.

mod common;

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use apf::{plan, rrt, Toggles};
use common::{assert_matches_golden, scenario, GOLDEN};

#[test]
fn core_matches_golden_paths_for_every_scenario() {
    for (name, _) in GOLDEN {
        let s = scenario(name);
        let t = serde_json::to_value(plan(&s, Toggles::TRADITIONAL).unwrap()).unwrap();
        let i = serde_json::to_value(plan(&s, Toggles::IMPROVED).unwrap()).unwrap();
        let r = serde_json::to_value(rrt(&s, 0).unwrap().result).unwrap();
        assert_matches_golden(name, "traditional", &t);
        assert_matches_golden(name, "improved", &i);
        assert_matches_golden(name, "rrt_seed0", &r);
    }
}
