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
