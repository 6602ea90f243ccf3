//! The WebAssembly boundary: the only code that knows about JavaScript, one file a concern:
//! `world.rs` (the handle and its edits and plans), `field.rs` (fields and rasters),
//! `sweep.rs` (seed sweeps), `packed.rs` (typed-array results), `convert.rs` (errors and
//! values at the edge).
//!
//! - [`World`]: an opaque handle on the scene being edited. Edits (`moveObstacle`, `setParam`,
//!   `setImprovements`...) validate first and throw a JS `Error` on bad input, leaving the scene
//!   unchanged; `plan()` returns the CLI's JSON result shape.
//! - [`World::sampleField`] / [`World::fieldImage`]: the field on a grid as typed arrays.
//! - [`World::paintField`]: the heat map painted from Rust into an `OffscreenCanvas` 2-D context
//!   through web-sys (the page's worker calls it; no per-pixel work in JavaScript).
//! - [`World::forceAt`]: the force breakdown (Eq. 2, Eq. 4 or Eqs. 7-8) at one point.
//! - `planPacked()` / `planWithPacked()`: results with the path, steps and times as `Float64Array`s,
//!   one structured value instead of one JS array per point.
//! - [`validateScenario`]: the CLI's validation messages for a scenario object or JSON text.
//!
//! Bulk data crosses as typed arrays (`Float64Array`, `Uint8ClampedArray`); structured values
//! go through serde-wasm-bindgen in its JSON-compatible mode (`None` becomes `null`).

mod convert;
mod field;
mod flat;
mod packed;
mod sensing;
mod sweep;
mod world;

use js_sys::Uint8ClampedArray;
use wasm_bindgen::prelude::*;

use crate::heatmap;
use crate::planners::PLANNERS;
use convert::{scenario_from_js, to_js, whole_seed};
pub use field::{FieldImage, FieldSample};
pub use flat::flat_layout;
pub use sweep::SweepRun;
pub use world::{World, LIVE_YARDSTICK_MAX_OBSTACLES};

/// Installs the panic hook in development builds so a bug shows a Rust message in the console.
#[wasm_bindgen(start)]
pub fn start() {
    #[cfg(debug_assertions)]
    console_error_panic_hook::set_once();
}

/// Validate a scenario object or JSON text: an array of messages, empty when valid.
#[wasm_bindgen(js_name = validateScenario)]
pub fn validate_scenario(scenario: JsValue) -> Vec<String> {
    match scenario_from_js(scenario) {
        Err(e) => vec![e.to_string()],
        Ok(s) => s.problems().iter().map(|e| e.to_string()).collect(),
    }
}

/// Ours: the indices (ascending) of a flat path `[x0, y0, x1, y1, ...]` worth
/// drawing: the ends, every index in `keep` (the steps of events), and as few others as keep
/// each dropped point within `tolerance` (m) of the drawn polyline ([`crate::display::decimate`]).
#[wasm_bindgen(js_name = decimatePath)]
#[must_use]
pub fn decimate_path(path: &[f64], keep: &[u32], tolerance: f64) -> Vec<u32> {
    let points: Vec<glam::DVec2> = path
        .chunks_exact(2)
        .map(|c| glam::DVec2::new(c[0], c[1]))
        .collect();
    let keep: Vec<usize> = keep.iter().map(|&k| k as usize).collect();
    crate::display::decimate(&points, &keep, tolerance)
        .into_iter()
        .map(|i| u32::try_from(i).unwrap_or(u32::MAX))
        .collect()
}

/// The colour ramp of [`World::fieldImage`] as `steps` RGBA pixels, for a legend.
#[wasm_bindgen(js_name = colorRamp)]
pub fn color_ramp(steps: usize) -> Uint8ClampedArray {
    let steps = steps.clamp(2, 4096);
    let mut v = Vec::with_capacity(steps * 4);
    for i in 0..steps {
        let [r, g, b] = heatmap::color_at(i as f64 / (steps - 1) as f64);
        v.extend_from_slice(&[r, g, b, 255]);
    }
    Uint8ClampedArray::from(v.as_slice())
}

/// A seeded random obstacle field (20 x 20 m, 8-15 obstacles; see `random_field`) as a
/// scenario object. `seed` is a whole number in `[0, 2^53]`.
#[wasm_bindgen(js_name = randomScenario)]
pub fn random_scenario(seed: f64) -> Result<JsValue, JsError> {
    let seed = whole_seed(seed)?;
    to_js(&crate::random_field::random_scenario(
        &crate::random_field::FieldSpec::default(),
        seed,
    ))
}

/// Ours: a map opened in the page as scenario JSON: a Moving AI `.map` (`bytes`,
/// no image), or a ROS `.yaml` with the image it names (`image_name`, `image`: PGM or PNG);
/// unknown cells free when `unknown_free`. The start and goal are the first and the last free
/// cell (to be dragged).
#[wasm_bindgen(js_name = mapScenario)]
pub fn map_scenario(
    #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    bytes: &[u8],
    #[wasm_bindgen(unchecked_param_type = "string")] image_name: JsValue,
    image: &[u8],
    unknown_free: bool,
) -> Result<String, JsError> {
    let unknown = if unknown_free {
        crate::maps::Unknown::Free
    } else {
        crate::maps::Unknown::Blocked
    };
    let name = convert::js_string(&name, "mapScenario: name")?;
    let image_name = convert::js_string(&image_name, "mapScenario: imageName")?;
    crate::maps::open_map(&name, bytes, &image_name, image, unknown)
        .map(|s| s.to_json())
        .map_err(convert::js_err)
}

/// The planner registry: `[{planner, name, label, description, toggles, preset, ours}]`, the
/// same list the CLI's `--planner` reads.
#[wasm_bindgen]
pub fn planners() -> Result<JsValue, JsError> {
    to_js(&PLANNERS)
}

/// Every toggle: `[{name, label, description, ours}]`, the paper's three first.
#[wasm_bindgen(js_name = toggleInfo)]
pub fn toggle_info() -> Result<JsValue, JsError> {
    to_js(&crate::params::TOGGLE_INFO)
}

/// Every parameter, declared once in the core: `[{name, group, label, unit, kind, min?, max?,
/// slider: [lo, hi, step], unlimited, default}]` in the scenario format's order (`kind` is
/// `real`, `count` (1 to `max`) or `whole` (`min` to `max`); `default` is `null` for
/// "unlimited"). The page builds its parameter controls from it.
#[wasm_bindgen(js_name = paramInfo)]
pub fn param_info() -> Result<JsValue, JsError> {
    #[derive(serde::Serialize)]
    struct Entry {
        #[serde(flatten)]
        info: crate::params::ParamInfo,
        default: Option<f64>,
    }
    let defaults = crate::params::Params::default();
    let all: Vec<Entry> = crate::params::PARAM_INFO
        .iter()
        .map(|&info| Entry {
            info,
            default: defaults.get(info.name).ok().filter(|v| v.is_finite()),
        })
        .collect();
    to_js(&all)
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
