//! Ours: a plan result as one `Float64Array` (`planFlat`, `planWithFlat`)
//! and the layout that reads it (`flatLayout`). Building the result object key by key through
//! the boundary (`planPacked`) costs a fixed 4-6 µs per plan, as much as a short plan itself;
//! one array costs one copy. `www/js/flat.js` turns it back into exactly the object of
//! `planPacked()` (tested equal, key order included, in `tests/node/flat.test.mjs`).
//!
//! Layout (every entry an `f64`):
//! - head, [`HEAD`] entries: layout version, planner (index into `planners`, or -1 for a
//!   label of toggles), the toggles as bits (in `toggles` order), outcome (index into
//!   `outcomes`), path points `n`, steps, times, events;
//! - the metrics in `metrics` order (`NaN` for an absent value);
//! - each event as [`EVENT`] entries: kind (index into `events`), step, point x, y, then by
//!   kind: trap: sub-goal x, y, side, blocked[0], blocked[1], escape; release: reason;
//!   follow start: side (hand), goal distance; follow end: reason; replan: remembered, length;
//! - the path `[x0, y0, ...]`, the steps, the times.

use js_sys::Float64Array;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::convert::to_js;
use crate::metrics::Metrics;
use crate::params::{Toggles, OUR_TOGGLES, PAPER_TOGGLES};
use crate::planners::PLANNERS;
use crate::sim::{Event, FollowEndReason, Hand, Outcome, PlanResult, ReleaseReason, Side};

/// The layout's version (the first entry of every flat result).
pub const FLAT_VERSION: f64 = 1.0;
/// Entries before the metrics.
pub const HEAD: usize = 8;
/// Entries per event.
pub const EVENT: usize = 10;

/// How a metric is read back: `bool`, `number`, `null` (a number or `null`) or `optional`
/// (a number, or no key at all).
const METRICS: [(&str, &str); 18] = [
    ("success", "bool"),
    ("length", "number"),
    ("smoothness", "number"),
    ("min_clearance", "null"),
    ("steps", "number"),
    ("time_ms", "number"),
    ("inside_bounds", "bool"),
    ("points_outside", "number"),
    ("segments_clear", "bool"),
    ("goal_gap", "number"),
    ("strict_success", "bool"),
    ("shortest_length", "null"),
    ("length_ratio", "null"),
    ("max_curvature", "number"),
    ("arrival_time", "optional"),
    ("earliest_arrival", "optional"),
    ("time_ratio", "optional"),
    ("margin_kept", "optional"),
];

const OUTCOMES: [Outcome; 5] = [
    Outcome::Reached,
    Outcome::Collision,
    Outcome::Stalled,
    Outcome::MaxIterations,
    Outcome::Unreachable,
];
const SIDES: [Side; 2] = [Side::Clockwise, Side::Counterclockwise];
const HANDS: [Hand; 2] = [Hand::Left, Hand::Right];
const RELEASES: [ReleaseReason; 4] = [
    ReleaseReason::SubgoalReached,
    ReleaseReason::LeftTrapRegion,
    ReleaseReason::EscapeTimeout,
    ReleaseReason::Retrapped,
];
const FOLLOW_ENDS: [FollowEndReason; 3] = [
    FollowEndReason::Left,
    FollowEndReason::Loop,
    FollowEndReason::Replanned,
];

fn toggles() -> impl Iterator<Item = &'static str> {
    PAPER_TOGGLES.iter().chain(OUR_TOGGLES.iter()).copied()
}

fn index<T: PartialEq>(all: &[T], x: &T) -> f64 {
    all.iter().position(|a| a == x).map_or(-1.0, |i| i as f64)
}

fn metric_values(m: &Metrics) -> [f64; 18] {
    let opt = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let b = |v: bool| f64::from(u8::from(v));
    [
        b(m.success),
        m.length,
        m.smoothness,
        opt(m.min_clearance),
        m.steps as f64,
        m.time_ms,
        b(m.inside_bounds),
        m.points_outside as f64,
        b(m.segments_clear),
        m.goal_gap,
        b(m.strict_success),
        opt(m.shortest_length),
        opt(m.length_ratio),
        m.max_curvature,
        opt(m.arrival_time),
        opt(m.earliest_arrival),
        opt(m.time_ratio),
        opt(m.margin_kept),
    ]
}

fn event_values(e: &Event) -> [f64; EVENT] {
    let b = |v: bool| f64::from(u8::from(v));
    // Kind, step, point, then up to six entries of the kind's own (zeros after them).
    let (kind, step, point, rest): (f64, usize, glam::DVec2, [f64; 6]) = match *e {
        Event::Trap {
            step,
            point,
            subgoal,
            side,
            blocked,
            escape,
        } => (
            0.0,
            step,
            point,
            [
                subgoal.x,
                subgoal.y,
                index(&SIDES, &side),
                b(blocked[0]),
                b(blocked[1]),
                b(escape),
            ],
        ),
        Event::Release {
            step,
            point,
            reason,
        } => (
            1.0,
            step,
            point,
            [index(&RELEASES, &reason), 0.0, 0.0, 0.0, 0.0, 0.0],
        ),
        Event::FollowStart {
            step,
            point,
            side,
            goal_distance,
        } => (
            2.0,
            step,
            point,
            [index(&HANDS, &side), goal_distance, 0.0, 0.0, 0.0, 0.0],
        ),
        Event::FollowEnd {
            step,
            point,
            reason,
        } => (
            3.0,
            step,
            point,
            [index(&FOLLOW_ENDS, &reason), 0.0, 0.0, 0.0, 0.0, 0.0],
        ),
        Event::Replan {
            step,
            point,
            remembered,
            length,
        } => (
            4.0,
            step,
            point,
            [remembered as f64, length, 0.0, 0.0, 0.0, 0.0],
        ),
    };
    let mut out = [0.0; EVENT];
    out[..4].copy_from_slice(&[kind, step as f64, point.x, point.y]);
    out[4..].copy_from_slice(&rest);
    out
}

/// `r` in the flat layout.
pub(super) fn flat_result(r: &PlanResult) -> Float64Array {
    let n = r.path.len();
    let mut v = Vec::with_capacity(
        HEAD + METRICS.len() + EVENT * r.events.len() + 2 * n + r.steps.len() + r.times.len(),
    );
    let bits = toggles()
        .enumerate()
        .filter(|(_, t)| r.improvements.get(t) == Some(true))
        .fold(0u32, |acc, (i, _)| acc | (1 << i));
    let planner = PLANNERS
        .iter()
        .position(|p| p.name == r.planner)
        .map_or(-1.0, |i| i as f64);
    v.extend_from_slice(&[
        FLAT_VERSION,
        planner,
        f64::from(bits),
        index(&OUTCOMES, &r.outcome),
        n as f64,
        r.steps.len() as f64,
        r.times.len() as f64,
        r.events.len() as f64,
    ]);
    v.extend_from_slice(&metric_values(&r.metrics));
    for e in &r.events {
        v.extend_from_slice(&event_values(e));
    }
    for p in &r.path {
        v.push(p.x);
        v.push(p.y);
    }
    v.extend_from_slice(&r.steps);
    v.extend_from_slice(&r.times);
    Float64Array::from(v.as_slice())
}

fn names<T: Serialize>(all: &[T]) -> Vec<String> {
    all.iter()
        .map(|x| {
            serde_json::to_value(x)
                .ok()
                .and_then(|v| v.as_str().map(str::to_owned))
                .unwrap_or_default()
        })
        .collect()
}

/// The layout of a flat result (`planFlat()`): `{version, head, event, planners, toggles,
/// improvementKeys, outcomes, metrics: [[name, how], ...], events, sides, hands,
/// releaseReasons, followEndReasons}`; `www/js/flat.js` reads a flat result with it.
#[wasm_bindgen(js_name = flatLayout)]
pub fn flat_layout() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Layout {
        version: f64,
        head: usize,
        event: usize,
        planners: Vec<&'static str>,
        toggles: Vec<&'static str>,
        outcomes: Vec<String>,
        metrics: Vec<(&'static str, &'static str)>,
        events: [&'static str; 5],
        sides: Vec<String>,
        hands: Vec<String>,
        release_reasons: Vec<String>,
        follow_end_reasons: Vec<String>,
    }
    let out = to_js(&Layout {
        version: FLAT_VERSION,
        head: HEAD,
        event: EVENT,
        planners: PLANNERS.iter().map(|p| p.name).collect(),
        toggles: toggles().collect(),
        outcomes: OUTCOMES.iter().map(|o| o.as_str().to_owned()).collect(),
        metrics: METRICS.to_vec(),
        events: ["trap", "release", "follow_start", "follow_end", "replan"],
        sides: names(&SIDES),
        hands: names(&HANDS),
        release_reasons: names(&RELEASES),
        follow_end_reasons: names(&FOLLOW_ENDS),
    })?;
    // The order in which a result's `improvements` object lists its keys (serde's).
    let keys = js_sys::Object::keys(&to_js(&Toggles::TRADITIONAL)?.into());
    js_sys::Reflect::set(&out, &"improvementKeys".into(), &keys)
        .map_err(|_| JsError::new("cannot build the flat layout"))?;
    Ok(out)
}
