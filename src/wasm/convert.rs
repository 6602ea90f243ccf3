//! Conversions at the JavaScript edge: errors, structured values, scenarios, checked numbers.

use glam::DVec2;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::field::FieldKind;
use crate::scenario::Scenario;

pub(super) fn js_err(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

pub(super) fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

/// A scenario from a JS object in the scenario format, or from JSON text.
pub(super) fn scenario_from_js(value: JsValue) -> Result<Scenario, Error> {
    if let Some(text) = value.as_string() {
        return Scenario::parse(&text);
    }
    if value.is_undefined() || value.is_null() {
        return Err(Error::Json(
            "expected a scenario object or JSON text, got nothing".into(),
        ));
    }
    let scenario =
        serde_path_to_error::deserialize(serde_wasm_bindgen::Deserializer::from(value.clone()))
            .map_err(|e| Error::Json(crate::scenario::located(&e)))?;
    reject_unknown_keys::<Scenario>(&value)?;
    Ok(scenario)
}

/// serde-wasm-bindgen skips keys a struct does not name, so `deny_unknown_fields` would go
/// unenforced; re-read the object's JSON text to report an unknown key as the CLI does.
/// (Only that error is taken from the second pass: JSON text turns NaN into null, which the
/// first pass already read faithfully for validation to name.)
pub(super) fn reject_unknown_keys<T: serde::de::DeserializeOwned>(
    value: &JsValue,
) -> Result<(), Error> {
    let Some(text) = js_sys::JSON::stringify(value)
        .ok()
        .and_then(|t| t.as_string())
    else {
        return Ok(());
    };
    match serde_json::from_str::<T>(&text) {
        Err(e) if e.to_string().contains("unknown field") => Err(Error::Json(e.to_string())),
        _ => Ok(()),
    }
}

/// A string argument from JavaScript, or an error naming `what` (`"setParam: name"`) and what
/// came instead. Every string parameter of the module arrives as a `JsValue` and passes here:
/// wasm-bindgen's own `&str` glue reads the argument's `length` without checking its type,
/// and given a number or an object writes outside the module's memory.
pub(super) fn js_string(value: &JsValue, what: &str) -> Result<String, JsError> {
    value.as_string().ok_or_else(|| {
        let got = if value.is_undefined() {
            "nothing".to_string()
        } else if value.is_null() {
            "null".to_string()
        } else if let Some(n) = value.as_f64() {
            format!("the number {n}")
        } else {
            format!(
                "a value of type {}",
                value.js_typeof().as_string().unwrap_or_default()
            )
        };
        JsError::new(&format!("{what} must be a string, got {got}"))
    })
}

/// The field named by the JavaScript argument of `call` (`"sampleField"`): a string, one of
/// `"traditional"`, `"improved"` or `"bounded"`.
pub(super) fn field_kind(value: &JsValue, call: &str) -> Result<FieldKind, JsError> {
    match js_string(value, &format!("{call}: field"))?.as_str() {
        "traditional" => Ok(FieldKind::Traditional),
        "improved" => Ok(FieldKind::Improved),
        "bounded" => Ok(FieldKind::Bounded),
        other => Err(js_err(Error::Invalid(format!(
            "field must be \"traditional\", \"improved\" or \"bounded\", got \"{other}\""
        )))),
    }
}

pub(super) fn finite_point(what: &str, x: f64, y: f64) -> Result<DVec2, Error> {
    for (axis, v) in [("x", x), ("y", y)] {
        if !v.is_finite() {
            return Err(Error::NonFinite {
                field: format!("{what}.{axis}"),
                value: v,
            });
        }
    }
    Ok(DVec2::new(x, y))
}

pub(super) fn check_levels(levels: usize) -> Result<(), JsError> {
    if levels > 64 {
        return Err(JsError::new(&format!(
            "contour_levels must be at most 64, got {levels}"
        )));
    }
    Ok(())
}

pub(super) fn whole_seed(seed: f64) -> Result<u64, JsError> {
    if seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 9007199254740992.0 {
        Ok(seed as u64)
    } else {
        Err(JsError::new(&format!(
            "seed must be a whole number in [0, 2^53], got {seed}"
        )))
    }
}
