//! Results as one structured value with typed arrays (`planPacked`, `planWithPacked`,
//! `planRrt(seed, true)`): the path, the steps and the times cross as `Float64Array`s.

use glam::DVec2;
use js_sys::Float64Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::convert::to_js;
use crate::params::Toggles;
use crate::sim::PlanResult;

/// A plan result with `path` (`[x0, y0, ...]`) and `steps` as `Float64Array`s; every other key
/// as in the CLI's JSON shape.
pub(super) fn packed(r: &PlanResult) -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Head<'a> {
        planner: &'a str,
        improvements: &'a Toggles,
        outcome: &'a crate::sim::Outcome,
        events: &'a [crate::sim::Event],
        metrics: &'a crate::metrics::Metrics,
    }
    let out = to_js(&Head {
        planner: &r.planner,
        improvements: &r.improvements,
        outcome: &r.outcome,
        events: &r.events,
        metrics: &r.metrics,
    })?;
    js_sys::Reflect::set(&out, &"path".into(), &flat(&r.path))
        .and_then(|_| {
            js_sys::Reflect::set(
                &out,
                &"steps".into(),
                &Float64Array::from(r.steps.as_slice()),
            )
        })
        .and_then(|_| {
            js_sys::Reflect::set(
                &out,
                &"times".into(),
                &Float64Array::from(r.times.as_slice()),
            )
        })
        .map_err(|_| JsError::new("cannot build the packed result object"))?;
    Ok(out)
}

pub(super) fn flat(points: &[DVec2]) -> Float64Array {
    let mut v = Vec::with_capacity(points.len() * 2);
    for p in points {
        v.push(p.x);
        v.push(p.y);
    }
    Float64Array::from(v.as_slice())
}
