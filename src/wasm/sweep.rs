//! The page's Robustness panel: a seed sweep run a trial at a time ([`crate::sweep`]).

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::convert::{js_err, js_string, to_js, whole_seed};

/// A seed sweep run a trial at a time (the page's Robustness panel runs it in a worker): the
/// trials and numbers of `apf robustness` for the same seeds ([`crate::sweep`]).
#[wasm_bindgen(js_name = Sweep)]
pub struct SweepRun {
    inner: crate::sweep::Sweep,
}

#[wasm_bindgen(js_class = Sweep)]
impl SweepRun {
    /// `kind` is `"random"` (the paper's random fields) or `"density"` (ours; `densities` in
    /// discs per m^2, default 0.015, 0.03, 0.045); `fields` scenes per density from `seed`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "string")] kind: JsValue,
        fields: usize,
        seed: f64,
        densities: Option<Vec<f64>>,
    ) -> Result<SweepRun, JsError> {
        use crate::sweep::SweepKind;
        let seed = whole_seed(seed)?;
        let kind = match js_string(&kind, "Sweep: kind")?.as_str() {
            "random" => SweepKind::Random,
            "density" => SweepKind::Density(
                densities.unwrap_or_else(|| crate::sweep::DEFAULT_DENSITIES.to_vec()),
            ),
            other => {
                return Err(JsError::new(&format!(
                    "sweep kind must be \"random\" or \"density\", got \"{other}\""
                )))
            }
        };
        let inner = crate::sweep::Sweep::new(kind, fields, seed).map_err(js_err)?;
        Ok(SweepRun { inner })
    }

    /// Trials in the whole sweep.
    pub fn total(&self) -> usize {
        self.inner.total()
    }

    /// Trials run so far.
    pub fn done(&self) -> usize {
        self.inner.done()
    }

    /// Run up to `n` more trials.
    pub fn step(&mut self, n: usize) {
        self.inner.step(n);
    }

    /// Ours: trials `from..to` of the sweep (density-major), run here without
    /// touching this sweep's own trials, as one `Float64Array` for `pushTrials` (a pool of
    /// workers each runs some; the page puts them back in order).
    #[wasm_bindgen(js_name = runTrials)]
    pub fn run_trials(&self, from: usize, to: usize) -> Result<js_sys::Float64Array, JsError> {
        let total = self.inner.total();
        if from > to || to > total {
            return Err(JsError::new(&format!(
                "trials {from}..{to} are outside the sweep's 0..{total}"
            )));
        }
        let mut out = Vec::with_capacity((to - from) * crate::sweep::Trial::flat_len());
        for k in from..to {
            crate::sweep::Trial::to_flat(self.inner.trial_at(k).as_ref(), &mut out);
        }
        Ok(js_sys::Float64Array::from(out.as_slice()))
    }

    /// Ours: append trials from `runTrials` (the next ones in order); returns how
    /// many trials the sweep now has. Throws for an array that is not whole trials.
    #[wasm_bindgen(js_name = pushTrials)]
    pub fn push_trials(&mut self, flat: &[f64]) -> Result<usize, JsError> {
        let n = crate::sweep::Trial::flat_len();
        if flat.len() % n != 0 {
            return Err(JsError::new(&format!(
                "expected whole trials of {n} numbers each, got {} numbers",
                flat.len()
            )));
        }
        for t in flat.chunks(n) {
            self.inner.push(crate::sweep::Trial::from_flat(t));
        }
        Ok(self.inner.done())
    }

    /// The rows so far: `[{density, random, planner, label, ours, fields, reachable,
    /// reachable_margin, successes, success_rate, ci_low, ci_high, paper_successes,
    /// ratio_median, ratio_p90, ratio_min, ratio_max, min_clearance, failed}]` (ratios over
    /// the strict successes, `null` when there are none; `failed`: ours, the first 50 scenes,
    /// by index within their density from 0, reachable but not a strict success).
    pub fn summary(&self) -> Result<JsValue, JsError> {
        #[derive(Serialize)]
        struct Row<'a> {
            density: Option<f64>,
            random: bool,
            planner: &'a str,
            label: &'a str,
            ours: bool,
            fields: usize,
            reachable: usize,
            reachable_margin: usize,
            successes: usize,
            success_rate: f64,
            ci_low: f64,
            ci_high: f64,
            paper_successes: usize,
            ratio_median: Option<f64>,
            ratio_p90: Option<f64>,
            ratio_min: Option<f64>,
            ratio_max: Option<f64>,
            min_clearance: Option<f64>,
            failed: Vec<usize>,
        }
        let rows: Vec<Row> = self
            .inner
            .summary()
            .iter()
            .map(|c| {
                let (ci_low, ci_high) = crate::sweep::wilson(c.successes, c.reachable);
                let info = c.planner.info();
                Row {
                    density: (!c.random).then_some(c.density),
                    random: c.random,
                    planner: info.name,
                    label: info.label,
                    ours: info.ours,
                    fields: c.fields,
                    reachable: c.reachable,
                    reachable_margin: c.reachable_margin,
                    successes: c.successes,
                    success_rate: c.success_rate(),
                    ci_low,
                    ci_high,
                    paper_successes: c.paper_successes,
                    ratio_median: crate::sweep::quantile(&c.ratios, 0.5),
                    ratio_p90: crate::sweep::quantile(&c.ratios, 0.9),
                    ratio_min: c.ratios.first().copied(),
                    ratio_max: c.ratios.last().copied(),
                    min_clearance: c.min_clearance,
                    failed: c.failures.iter().copied().take(50).collect(),
                }
            })
            .collect();
        to_js(&rows)
    }
}

/// Ours: scene `index` (from 0) of a sweep from `seed` as scenario JSON: a random
/// field, or with `density` a cluttered scene; the trial of the sweep ran every planner on it
/// (RRT with seed `index`).
#[wasm_bindgen(js_name = sweepScene)]
pub fn sweep_scene(seed: f64, index: usize, density: Option<f64>) -> Result<String, JsError> {
    let seed = whole_seed(seed)?;
    if let Some(d) = density {
        if !(d.is_finite() && d > 0.0 && d <= 1.0) {
            return Err(JsError::new(&format!(
                "a density must be in (0, 1] discs per square metre, got {d}"
            )));
        }
    }
    if index >= crate::sweep::MAX_SWEEP_FIELDS {
        return Err(JsError::new(&format!(
            "a scene index must be below {}, got {index}",
            crate::sweep::MAX_SWEEP_FIELDS
        )));
    }
    Ok(crate::sweep::sweep_scene(density, seed, index).to_json())
}
