//! Helpers shared by the native and the wasm test suites.
#![allow(dead_code)]

use apf::Scenario;

/// The six paper scenarios, compiled in so the same tests run under wasm (no file system).
pub const SCENARIOS: [(&str, &str); 6] = [
    ("s1_open", include_str!("../../scenarios/s1_open.json")),
    ("s2_gnron", include_str!("../../scenarios/s2_gnron.json")),
    ("s3_u_trap", include_str!("../../scenarios/s3_u_trap.json")),
    ("s4_narrow", include_str!("../../scenarios/s4_narrow.json")),
    (
        "s5_complex",
        include_str!("../../scenarios/s5_complex.json"),
    ),
    (
        "s6_symmetric",
        include_str!("../../scenarios/s6_symmetric.json"),
    ),
];

/// Load one of [`SCENARIOS`] by name.
pub fn scenario(name: &str) -> Scenario {
    let text = SCENARIOS
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| panic!("no scenario named {name}"))
        .1;
    Scenario::from_json(text).unwrap_or_else(|e| panic!("scenario {name} must load: {e}"))
}

/// Assert `|a - b| <= tol`, printing both values and the allowed error.
#[track_caller]
pub fn assert_close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: got {a}, expected {b} (allowed error {tol}, actual error {})",
        (a - b).abs()
    );
}

/// Assert two vectors agree per component within `tol`.
#[track_caller]
pub fn assert_vec_close(a: glam::DVec2, b: glam::DVec2, tol: f64, what: &str) {
    assert!(
        (a - b).abs().max_element() <= tol,
        "{what}: got {a}, expected {b} (allowed error {tol} per component)"
    );
}

/// Native golden results (`cargo run --release --example golden`), compiled in for wasm.
pub const GOLDEN: [(&str, &str); 6] = [
    ("s1_open", include_str!("../golden/s1_open.json")),
    ("s2_gnron", include_str!("../golden/s2_gnron.json")),
    ("s3_u_trap", include_str!("../golden/s3_u_trap.json")),
    ("s4_narrow", include_str!("../golden/s4_narrow.json")),
    ("s5_complex", include_str!("../golden/s5_complex.json")),
    ("s6_symmetric", include_str!("../golden/s6_symmetric.json")),
];

/// Compare a result (as JSON) with the golden entry `key` of scenario `name`: same outcome,
/// same number of points, every coordinate within 1e-9.
#[track_caller]
pub fn assert_matches_golden(name: &str, key: &str, result: &serde_json::Value) {
    let golden: serde_json::Value = serde_json::from_str(
        GOLDEN
            .iter()
            .find(|(n, _)| *n == name)
            .expect("golden file")
            .1,
    )
    .unwrap();
    let want = &golden[key];
    assert_eq!(result["outcome"], want["outcome"], "{name}/{key}: outcome");
    let (got, exp) = (
        result["path"].as_array().expect("path array"),
        want["path"].as_array().expect("golden path"),
    );
    assert_eq!(got.len(), exp.len(), "{name}/{key}: path length in points");
    for (i, (a, b)) in got.iter().zip(exp).enumerate() {
        for c in 0..2 {
            let (x, y) = (a[c].as_f64().unwrap(), b[c].as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-9,
                "{name}/{key}: point {i} coordinate {c}: got {x}, golden {y} (allowed 1e-9)"
            );
        }
    }
}
