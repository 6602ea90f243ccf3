//! The WebAssembly boundary: the only module that knows about JavaScript.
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

use glam::DVec2;
use js_sys::{Float64Array, Uint8ClampedArray};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::field::{force_breakdown, sample_field, sample_potential, FieldKind};
use crate::geometry::Obstacle;
use crate::heatmap;
use crate::params::{limits, Improvements, Params};
use crate::planners::apf::PlanResult;
use crate::planners::rrt::rrt_in;
use crate::planners::{Context, Planner, PLANNERS};
use crate::raster::Raster;
use crate::scenario::Scenario;

/// Installs the panic hook in development builds so a bug shows a Rust message in the console.
#[wasm_bindgen(start)]
pub fn start() {
    #[cfg(debug_assertions)]
    console_error_panic_hook::set_once();
}

fn js_err(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&e.to_string()))
}

/// A scenario from a JS object in the scenario format, or from JSON text.
fn scenario_from_js(value: JsValue) -> Result<Scenario, Error> {
    if let Some(text) = value.as_string() {
        return Scenario::parse(&text);
    }
    if value.is_undefined() || value.is_null() {
        return Err(Error::Json(
            "expected a scenario object or JSON text, got nothing".into(),
        ));
    }
    let scenario =
        serde_wasm_bindgen::from_value(value.clone()).map_err(|e| Error::Json(e.to_string()))?;
    reject_unknown_keys::<Scenario>(&value)?;
    Ok(scenario)
}

/// serde-wasm-bindgen skips keys a struct does not name, so `deny_unknown_fields` would go
/// unenforced; re-read the object's JSON text to report an unknown key as the CLI does.
/// (Only that error is taken from the second pass: JSON text turns NaN into null, which the
/// first pass already read faithfully for validation to name.)
fn reject_unknown_keys<T: serde::de::DeserializeOwned>(value: &JsValue) -> Result<(), Error> {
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

fn field_kind(name: &str) -> Result<FieldKind, Error> {
    match name {
        "traditional" => Ok(FieldKind::Traditional),
        "improved" => Ok(FieldKind::Improved),
        "bounded" => Ok(FieldKind::Bounded),
        other => Err(Error::Invalid(format!(
            "field must be \"traditional\", \"improved\" or \"bounded\", got \"{other}\""
        ))),
    }
}

fn finite_point(what: &str, x: f64, y: f64) -> Result<DVec2, Error> {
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

/// A plan result with `path` (`[x0, y0, ...]`) and `steps` as `Float64Array`s; every other key
/// as in the CLI's JSON shape.
fn packed(r: &PlanResult) -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    struct Head<'a> {
        planner: &'a str,
        improvements: &'a Improvements,
        outcome: &'a crate::planners::apf::Outcome,
        events: &'a [crate::planners::apf::Event],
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

fn flat(points: &[DVec2]) -> Float64Array {
    let mut v = Vec::with_capacity(points.len() * 2);
    for p in points {
        v.push(p.x);
        v.push(p.y);
    }
    Float64Array::from(v.as_slice())
}

/// The field sampled on a grid: typed arrays ready for painting.
#[wasm_bindgen]
pub struct FieldSample {
    nx: usize,
    ny: usize,
    potential: Vec<f64>,
    force: Vec<f64>,
}

#[wasm_bindgen]
impl FieldSample {
    /// Columns.
    #[wasm_bindgen(getter)]
    pub fn nx(&self) -> usize {
        self.nx
    }
    /// Rows (row 0 is the top, largest y).
    #[wasm_bindgen(getter)]
    pub fn ny(&self) -> usize {
        self.ny
    }
    /// `nx * ny` potentials, row-major from the top row.
    #[wasm_bindgen(getter)]
    pub fn potential(&self) -> Float64Array {
        Float64Array::from(self.potential.as_slice())
    }
    /// `2 * nx * ny` force components (`fx, fy` interleaved), same order.
    #[wasm_bindgen(getter)]
    pub fn force(&self) -> Float64Array {
        Float64Array::from(self.force.as_slice())
    }
}

/// The field painted as an image: RGBA bytes plus the legend's range.
#[wasm_bindgen]
pub struct FieldImage {
    rgba: Vec<u8>,
    min: f64,
    max: f64,
    contours: Vec<f64>,
}

#[wasm_bindgen]
impl FieldImage {
    /// `4 * nx * ny` bytes for `new ImageData(rgba, nx, ny)`.
    #[wasm_bindgen(getter)]
    pub fn rgba(&self) -> Uint8ClampedArray {
        Uint8ClampedArray::from(self.rgba.as_slice())
    }
    /// Potential at the bottom of the colour ramp.
    #[wasm_bindgen(getter)]
    pub fn min(&self) -> f64 {
        self.min
    }
    /// Potential at the top of the colour ramp (98th percentile; higher values saturate).
    #[wasm_bindgen(getter)]
    pub fn max(&self) -> f64 {
        self.max
    }
    /// Equipotential segments `[x0, y0, x1, y1, ...]` in metres (empty unless requested).
    #[wasm_bindgen(getter)]
    pub fn contours(&self) -> Float64Array {
        Float64Array::from(self.contours.as_slice())
    }
}

/// Scenes up to this many obstacles get the shortest-path yardstick with every `plan()` (a few
/// milliseconds at most); larger ones only when `yardstick()` or `shortestPath()` is called.
pub const LIVE_YARDSTICK_MAX_OBSTACLES: usize = 50;

/// The scene being edited, with its parameters, toggles and last plan.
#[wasm_bindgen]
pub struct World {
    scenario: Scenario,
    improvements: Improvements,
    /// The validated scene, indexed, with the cached shortest and guidance paths.
    ctx: Context,
    last: Option<PlanResult>,
    /// Field buffers reused from frame to frame (`paintField`, `fieldImage`).
    raster: Raster,
}

// Rust-only helpers.
impl World {
    fn build(scenario: Scenario) -> Result<Self, Error> {
        let ctx = Context::new(&scenario)?;
        Ok(Self {
            scenario,
            improvements: Improvements::IMPROVED,
            ctx,
            last: None,
            raster: Raster::new(),
        })
    }

    /// Apply `edit` to a copy of the scene; keep it only if the result validates.
    fn edit(&mut self, edit: impl FnOnce(&mut Scenario) -> Result<(), Error>) -> Result<(), Error> {
        let mut next = self.scenario.clone();
        edit(&mut next)?;
        next.validate()?;
        let reindex = next.obstacles != self.scenario.obstacles
            || next.params.rho0 != self.scenario.params.rho0
            || next.params.robot_radius != self.scenario.params.robot_radius;
        self.scenario = next;
        let s = &self.scenario;
        // Any edit can change the shortest path, so the caches go; the obstacle index is
        // rebuilt only when the obstacles or rho0 changed (a start or goal drag reuses it).
        if reindex {
            let obstacles = crate::planners::planning_obstacles(s);
            self.ctx = Context::from_parts(s.start, s.goal, s.bounds_rect(), obstacles, s.params);
        } else {
            self.ctx.reset(s.start, s.goal, s.bounds_rect(), s.params);
        }
        self.ctx.discs.clone_from(&s.obstacles);
        self.ctx.velocities.clone_from(&s.velocities);
        self.ctx.start_heading = s.start_heading;
        self.last = None;
        Ok(())
    }

    /// An infallible change of the scene, validated as a whole ([`World::edit`]), for JS.
    fn apply(&mut self, change: impl FnOnce(&mut Scenario)) -> Result<(), JsError> {
        self.edit(|s| {
            change(s);
            Ok(())
        })
        .map_err(js_err)
    }

    fn check_index(&self, index: usize) -> Result<(), Error> {
        let len = self.scenario.obstacles.len();
        if index >= len {
            return Err(Error::IndexOutOfRange { index, len });
        }
        Ok(())
    }

    fn run_plan(&mut self) -> Result<&PlanResult, Error> {
        let mut result = self.ctx.run_toggles(self.improvements)?;
        result.metrics.set_yardstick(self.live_yardstick());
        Ok(self.last.insert(result))
    }

    /// The yardstick for plans made while editing: only for scenes small enough that the exact
    /// search fits in a frame ([`LIVE_YARDSTICK_MAX_OBSTACLES`]); `yardstick()` asks for any.
    fn live_yardstick(&self) -> Option<f64> {
        if self.scenario.obstacles.len() > LIVE_YARDSTICK_MAX_OBSTACLES {
            return None;
        }
        self.ctx.yardstick()
    }

    /// Sample and colour the field into the reused raster; the colour scale.
    fn fill_raster(
        &mut self,
        nx: usize,
        ny: usize,
        kind: FieldKind,
        target: DVec2,
        fixed: Option<heatmap::Scale>,
    ) -> Result<heatmap::Scale, JsError> {
        let s = &self.scenario;
        self.raster
            .sample(
                &s.bounds_rect(),
                nx,
                ny,
                target,
                &s.obstacles,
                &s.params,
                kind,
                false,
            )
            .map_err(js_err)?;
        Ok(self.raster.colorize_on(fixed))
    }

    /// The last raster as a [`crate::field::FieldGrid`] (for contours).
    fn raster_grid(&self) -> crate::field::FieldGrid {
        crate::field::FieldGrid {
            nx: self.raster.nx,
            ny: self.raster.ny,
            bounds: self.scenario.bounds_rect(),
            potential: self.raster.potential.clone(),
            force: Vec::new(),
        }
    }

    fn target_or_goal(&self, tx: Option<f64>, ty: Option<f64>) -> Result<DVec2, Error> {
        match (tx, ty) {
            (Some(x), Some(y)) => finite_point("target", x, y),
            _ => Ok(self.scenario.goal),
        }
    }
}

// The JavaScript surface.
#[wasm_bindgen]
impl World {
    /// A world from a scenario object (the `scenarios/*.json` format) or its JSON text.
    /// Throws an `Error` listing every problem when the scenario is invalid.
    #[wasm_bindgen(constructor)]
    pub fn new(scenario: JsValue) -> Result<World, JsError> {
        scenario_from_js(scenario)
            .and_then(World::build)
            .map_err(js_err)
    }

    /// The scene as a scenario object (with the current parameters as overrides).
    pub fn scenario(&self) -> Result<JsValue, JsError> {
        to_js(&self.scenario)
    }

    /// The scene as pretty scenario JSON text.
    #[wasm_bindgen(js_name = scenarioJson)]
    pub fn scenario_json(&self) -> String {
        self.scenario.to_json()
    }

    /// Replace the whole scene; on error the old scene stays.
    #[wasm_bindgen(js_name = loadScenario)]
    pub fn load_scenario(&mut self, scenario: JsValue) -> Result<(), JsError> {
        let next = scenario_from_js(scenario).map_err(js_err)?;
        self.apply(|s| *s = next)
    }

    /// Number of obstacles.
    #[wasm_bindgen(js_name = obstacleCount)]
    pub fn obstacle_count(&self) -> usize {
        self.scenario.obstacles.len()
    }

    /// Move obstacle `index` so its centre is at `(x, y)`.
    #[wasm_bindgen(js_name = moveObstacle)]
    pub fn move_obstacle(&mut self, index: usize, x: f64, y: f64) -> Result<(), JsError> {
        self.check_index(index).map_err(js_err)?;
        let c = finite_point("obstacle centre", x, y).map_err(js_err)?;
        self.apply(|s| s.obstacles[index].center = c)
    }

    /// Set obstacle `index`'s radius (>= 0).
    #[wasm_bindgen(js_name = resizeObstacle)]
    pub fn resize_obstacle(&mut self, index: usize, radius: f64) -> Result<(), JsError> {
        self.check_index(index).map_err(js_err)?;
        self.apply(|s| s.obstacles[index].radius = radius)
    }

    /// Add an obstacle; returns its index.
    #[wasm_bindgen(js_name = addObstacle)]
    pub fn add_obstacle(&mut self, x: f64, y: f64, radius: f64) -> Result<usize, JsError> {
        let c = finite_point("obstacle centre", x, y).map_err(js_err)?;
        self.edit(|s| {
            if s.obstacles.len() >= limits::MAX_OBSTACLES {
                return Err(Error::Limit {
                    what: "obstacles",
                    count: s.obstacles.len() + 1,
                    limit: limits::MAX_OBSTACLES,
                });
            }
            s.obstacles.push(Obstacle { center: c, radius });
            if !s.velocities.is_empty() {
                s.velocities.push(DVec2::ZERO);
            }
            Ok(())
        })
        .map_err(js_err)?;
        Ok(self.scenario.obstacles.len() - 1)
    }

    /// Remove obstacle `index` (later indices shift down by one).
    #[wasm_bindgen(js_name = removeObstacle)]
    pub fn remove_obstacle(&mut self, index: usize) -> Result<(), JsError> {
        self.check_index(index).map_err(js_err)?;
        self.apply(|s| {
            s.obstacles.remove(index);
            if index < s.velocities.len() {
                s.velocities.remove(index);
            }
        })
    }

    /// Obstacles as a flat `Float64Array` `[x, y, r, ...]`.
    #[wasm_bindgen(js_name = obstaclesArray)]
    pub fn obstacles_array(&self) -> Float64Array {
        let mut v = Vec::with_capacity(self.scenario.obstacles.len() * 3);
        for o in &self.scenario.obstacles {
            v.extend_from_slice(&[o.center.x, o.center.y, o.radius]);
        }
        Float64Array::from(v.as_slice())
    }

    /// Move the start.
    #[wasm_bindgen(js_name = setStart)]
    pub fn set_start(&mut self, x: f64, y: f64) -> Result<(), JsError> {
        let p = finite_point("start", x, y).map_err(js_err)?;
        self.apply(|s| s.start = p)
    }

    /// Move the goal.
    #[wasm_bindgen(js_name = setGoal)]
    pub fn set_goal(&mut self, x: f64, y: f64) -> Result<(), JsError> {
        let p = finite_point("goal", x, y).map_err(js_err)?;
        self.apply(|s| s.goal = p)
    }

    /// Set one parameter by its JSON name (`k_att`, `rho0`, ...).
    #[wasm_bindgen(js_name = setParam)]
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), JsError> {
        self.edit(|s| s.params.set(name, value)).map_err(js_err)
    }

    /// One parameter's value.
    #[wasm_bindgen(js_name = getParam)]
    pub fn get_param(&self, name: &str) -> Result<f64, JsError> {
        self.scenario.params.get(name).map_err(js_err)
    }

    /// All parameters as an object keyed by JSON name.
    pub fn params(&self) -> Result<JsValue, JsError> {
        to_js(&self.scenario.params)
    }

    /// Replace all parameters from an object (missing keys take Table 1 defaults).
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(&mut self, params: JsValue) -> Result<(), JsError> {
        let p: Params = serde_wasm_bindgen::from_value(params.clone())
            .map_err(|e| JsError::new(&format!("invalid parameters: {e}")))?;
        reject_unknown_keys::<Params>(&params).map_err(js_err)?;
        self.apply(|s| s.params = p)
    }

    /// Table 1 defaults as an object.
    #[wasm_bindgen(js_name = defaultParams)]
    pub fn default_params() -> Result<JsValue, JsError> {
        to_js(&Params::default())
    }

    /// Switch the paper's three improvements; the ingredients of ours are switched off (use
    /// `setToggle` / `setToggles` for those).
    #[wasm_bindgen(js_name = setImprovements)]
    pub fn set_improvements(&mut self, field: bool, subgoal: bool, adaptive: bool) {
        self.improvements = Improvements {
            field,
            subgoal,
            adaptive,
            ..Improvements::TRADITIONAL
        };
        self.last = None;
    }

    /// Every toggle as `{field, subgoal, adaptive, bounded, ...}`.
    pub fn improvements(&self) -> Result<JsValue, JsError> {
        to_js(&self.improvements)
    }

    /// Plan with the current scene and toggles: `{planner, improvements, outcome, path, steps,
    /// events, metrics}`, the CLI's JSON shape.
    pub fn plan(&mut self) -> Result<JsValue, JsError> {
        let r = self.run_plan().map_err(js_err)?;
        to_js(r)
    }

    /// `plan()` with the path and the steps as `Float64Array`s (`path` is `[x0, y0, x1, ...]`):
    /// one structured value crosses instead of one array per point, which is most of the cost
    /// of `plan()` in JavaScript. Every other key as in `plan()`.
    #[wasm_bindgen(js_name = planPacked)]
    pub fn plan_packed(&mut self) -> Result<JsValue, JsError> {
        let r = self.run_plan().map_err(js_err)?;
        packed(r)
    }

    /// `planWith(name, seed)` in the packed shape of `planPacked()`.
    #[wasm_bindgen(js_name = planWithPacked)]
    pub fn plan_with_packed(&self, name: &str, seed: Option<f64>) -> Result<JsValue, JsError> {
        let planner = Planner::from_name(name).map_err(js_err)?;
        let seed = whole_seed(seed.unwrap_or(0.0))?;
        let run = self.ctx.run(planner, None, seed).map_err(js_err)?;
        packed(&run.result)
    }

    /// Run the planner named `name` (`traditional`, `improved`, `rrt`, `shortest`, `robust`,
    /// `guided`; see [`planners`]) with its own preset toggles, without changing this world's
    /// toggles or last plan. `seed` (default 0) drives RRT. Same result shape as `plan()`.
    #[wasm_bindgen(js_name = planWith)]
    pub fn plan_with(&self, name: &str, seed: Option<f64>) -> Result<JsValue, JsError> {
        let planner = Planner::from_name(name).map_err(js_err)?;
        let seed = whole_seed(seed.unwrap_or(0.0))?;
        let run = self.ctx.run(planner, None, seed).map_err(js_err)?;
        to_js(&run.result)
    }

    /// The exact shortest path (ours): `{length, path}` with `path` a `Float64Array`
    /// `[x0, y0, ...]` that touches but never enters a disc, or `null` when the goal is
    /// unreachable. Throws for scenes beyond the size the exact search handles.
    #[wasm_bindgen(js_name = shortestPath)]
    pub fn shortest_path(&self) -> Result<JsValue, JsError> {
        let Some(sp) = self.ctx.shortest().map_err(js_err)? else {
            return Ok(JsValue::NULL);
        };
        let out = js_sys::Object::new();
        js_sys::Reflect::set(&out, &"length".into(), &sp.length.into())
            .and_then(|_| js_sys::Reflect::set(&out, &"path".into(), &flat(&sp.path)))
            .map_err(|_| JsError::new("cannot build the shortest-path object"))?;
        Ok(out.into())
    }

    /// The shortest length for the yardstick, or `undefined` when the goal is unreachable or
    /// the scene has more obstacles than the automatic yardstick handles (300). `plan()`
    /// includes it only up to 50 obstacles, so a drag stays within a frame.
    pub fn yardstick(&self) -> Option<f64> {
        self.ctx.yardstick()
    }

    /// Switch one toggle by name (the paper's `field`, `subgoal`, `adaptive` or ours:
    /// `bounded`, `sliding`, `walls`, `damping`, `inflate`, `sensing`, `tangent`, `follow`,
    /// `waypoints`). Throws for an unknown name.
    #[wasm_bindgen(js_name = setToggle)]
    pub fn set_toggle(&mut self, name: &str, on: bool) -> Result<(), JsError> {
        let mut next = self.improvements;
        next.set(name, on).map_err(js_err)?;
        self.improvements = next;
        self.last = None;
        Ok(())
    }

    /// Replace every toggle from an object `{field: true, ...}` (missing keys are off) or a
    /// preset name (`traditional`, `improved`, `robust`, `guided`).
    #[wasm_bindgen(js_name = setToggles)]
    pub fn set_toggles(&mut self, toggles: JsValue) -> Result<(), JsError> {
        let next = if let Some(name) = toggles.as_string() {
            let planner = Planner::from_name(&name).map_err(js_err)?;
            let info = planner.info();
            if !info.toggles {
                return Err(JsError::new(&format!(
                    "`{name}` is not an APF planner; its toggles cannot be set"
                )));
            }
            info.preset
        } else {
            let imp: Improvements = serde_wasm_bindgen::from_value(toggles.clone())
                .map_err(|e| JsError::new(&format!("invalid toggles: {e}")))?;
            reject_unknown_keys::<Improvements>(&toggles).map_err(js_err)?;
            imp
        };
        self.improvements = next;
        self.last = None;
        Ok(())
    }

    /// The last plan's path as `[x0, y0, x1, y1, ...]` (plans first if the scene changed).
    #[wasm_bindgen(js_name = pathArray)]
    pub fn path_array(&mut self) -> Float64Array {
        if self.last.is_none() {
            let _ = self.run_plan();
        }
        flat(self.last.as_ref().map_or(&[][..], |r| &r.path))
    }

    /// The last plan's step sizes (plans first if the scene changed).
    #[wasm_bindgen(js_name = stepsArray)]
    pub fn steps_array(&mut self) -> Float64Array {
        if self.last.is_none() {
            let _ = self.run_plan();
        }
        Float64Array::from(self.last.as_ref().map_or(&[][..], |r| &r.steps[..]))
    }

    /// RRT with `seed` (a whole number in `[0, 2^53]`): `{result, tree}` where `result` has the
    /// plan shape (the packed shape of `planPacked()` when `packed` is true) and `tree` is a
    /// `Float64Array` of edges `[x0, y0, x1, y1, ...]`.
    #[wasm_bindgen(js_name = planRrt)]
    pub fn plan_rrt(&self, seed: f64, packed_result: Option<bool>) -> Result<JsValue, JsError> {
        let seed = whole_seed(seed)?;
        let s = &self.scenario;
        let mut run = rrt_in(
            s.start,
            s.goal,
            &s.bounds_rect(),
            &self.ctx.obstacles,
            &s.params,
            seed,
        );
        run.result.metrics.set_yardstick(self.live_yardstick());
        let out = js_sys::Object::new();
        let result = if packed_result.unwrap_or(false) {
            packed(&run.result)?
        } else {
            to_js(&run.result)?
        };
        js_sys::Reflect::set(&out, &"result".into(), &result)
            .map_err(|_| JsError::new("cannot build the RRT result object"))?;
        let mut edges = Vec::with_capacity(run.tree.len() * 4);
        for (a, b) in &run.tree {
            edges.extend_from_slice(&[a.x, a.y, b.x, b.y]);
        }
        js_sys::Reflect::set(&out, &"tree".into(), &Float64Array::from(edges.as_slice()))
            .map_err(|_| JsError::new("cannot build the RRT result object"))?;
        Ok(out.into())
    }

    /// Sample `field` (`"traditional"` or `"improved"`) on an `nx` x `ny` grid over the bounds,
    /// toward `(tx, ty)` or, when omitted, the goal.
    #[wasm_bindgen(js_name = sampleField)]
    pub fn sample_field(
        &self,
        nx: usize,
        ny: usize,
        field: &str,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<FieldSample, JsError> {
        let kind = field_kind(field).map_err(js_err)?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        let s = &self.scenario;
        let g = sample_field(
            &s.bounds_rect(),
            nx,
            ny,
            target,
            &self.ctx.obstacles,
            &s.params,
            kind,
        )
        .map_err(js_err)?;
        Ok(FieldSample {
            nx,
            ny,
            potential: g.potential,
            force: g.force,
        })
    }

    /// The potential painted as RGBA on a log scale (one `putImageData`), with the legend's
    /// range and, when `contour_levels > 0`, that many equipotential lines.
    #[wasm_bindgen(js_name = fieldImage)]
    pub fn field_image(
        &mut self,
        nx: usize,
        ny: usize,
        field: &str,
        contour_levels: usize,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<FieldImage, JsError> {
        let kind = field_kind(field).map_err(js_err)?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        check_levels(contour_levels)?;
        let scale = self.fill_raster(nx, ny, kind, target, None)?;
        let contours = if contour_levels > 0 {
            heatmap::contours(&self.raster_grid(), contour_levels)
        } else {
            Vec::new()
        };
        Ok(FieldImage {
            rgba: self.raster.rgba.clone(),
            min: scale.min,
            max: scale.max,
            contours,
        })
    }

    /// Paint the potential of `field` toward `(tx, ty)` (default: the goal) into `ctx`, an
    /// `OffscreenCanvas` 2-D context, at `nx` x `ny` pixels (the canvas is resized to that):
    /// sampling, colours and `putImageData` all happen here, in Rust, with buffers reused from
    /// the previous call. Returns `{min, max}`, the potentials at the ends of the colour ramp:
    /// the field's own (its minimum and 98th percentile), or `scale_min`..`scale_max` when both
    /// are given (a scale shared across fields; values beyond it saturate).
    #[wasm_bindgen(js_name = paintField)]
    #[allow(clippy::too_many_arguments)]
    pub fn paint_field(
        &mut self,
        ctx: &web_sys::OffscreenCanvasRenderingContext2d,
        nx: usize,
        ny: usize,
        field: &str,
        tx: Option<f64>,
        ty: Option<f64>,
        scale_min: Option<f64>,
        scale_max: Option<f64>,
    ) -> Result<JsValue, JsError> {
        let kind = field_kind(field).map_err(js_err)?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        let fixed = fixed_scale(scale_min, scale_max)?;
        let scale = self.fill_raster(nx, ny, kind, target, fixed)?;
        let canvas = ctx.canvas();
        let (w, h) = (nx as u32, ny as u32);
        if canvas.width() != w {
            canvas.set_width(w);
        }
        if canvas.height() != h {
            canvas.set_height(h);
        }
        let image = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
            wasm_bindgen::Clamped(&self.raster.rgba),
            w,
            h,
        )
        .map_err(|_| JsError::new("cannot wrap the heat map in an ImageData"))?;
        ctx.put_image_data(&image, 0.0, 0.0)
            .map_err(|_| JsError::new("cannot paint the heat map into the canvas"))?;
        to_js(&scale)
    }

    /// The potentials of the last `paintField` / `fieldImage` grid, row-major from the top row
    /// (for checking the picture against the native sampler).
    #[wasm_bindgen(js_name = fieldPotential)]
    pub fn field_potential(&self) -> Float64Array {
        Float64Array::from(self.raster.potential.as_slice())
    }

    /// Equipotential segments `[x0, y0, x1, y1, ...]` of `field` on an `nx` x `ny` grid at
    /// `levels` log-spaced levels (contours need far fewer cells than the picture).
    pub fn contours(
        &self,
        nx: usize,
        ny: usize,
        field: &str,
        levels: usize,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<Float64Array, JsError> {
        let kind = field_kind(field).map_err(js_err)?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        check_levels(levels)?;
        let s = &self.scenario;
        let g = sample_potential(
            &s.bounds_rect(),
            nx,
            ny,
            target,
            &self.ctx.obstacles,
            &s.params,
            kind,
        )
        .map_err(js_err)?;
        Ok(Float64Array::from(heatmap::contours(&g, levels).as_slice()))
    }

    /// Ours, for the page's charts: `[U_0, |F|_0, U_1, |F|_1, ...]` along `path` (flat
    /// `[x0, y0, x1, y1, ...]`), point `i` toward `targets` point `i` (flat too; a shorter list
    /// repeats its last point, an empty one means the goal).
    pub fn profile(
        &self,
        path: &[f64],
        field: &str,
        targets: &[f64],
    ) -> Result<Float64Array, JsError> {
        let kind = field_kind(field).map_err(js_err)?;
        let pts = |flat: &[f64], what: &str| -> Result<Vec<DVec2>, JsError> {
            if flat.len() % 2 != 0 {
                return Err(JsError::new(&format!(
                    "{what} must hold x, y pairs; got {} numbers",
                    flat.len()
                )));
            }
            flat.chunks_exact(2)
                .map(|c| finite_point(what, c[0], c[1]).map_err(js_err))
                .collect()
        };
        let path = pts(path, "path")?;
        let mut targets = pts(targets, "target")?;
        if targets.is_empty() {
            targets.push(self.scenario.goal);
        }
        let out = crate::field::profile(
            &path,
            &targets,
            &self.ctx.obstacles,
            &self.scenario.params,
            kind,
        );
        Ok(Float64Array::from(out.as_slice()))
    }

    /// Ours: the discs at time `t` (s) of a scene with moving obstacles, flat `[x, y, r, ...]`
    /// (the scene's radii, not inflated); the same positions the planner met (a result's
    /// `times` give each path point's time).
    #[wasm_bindgen(js_name = obstaclesAt)]
    pub fn obstacles_at(&self, t: f64) -> Result<Float64Array, JsError> {
        if !t.is_finite() || t < 0.0 {
            return Err(JsError::new(&format!(
                "time must be a finite number >= 0, got {t}"
            )));
        }
        let s = &self.scenario;
        let now = crate::vehicle::obstacles_at(&s.obstacles, &s.velocities, &s.bounds_rect(), t);
        let mut v = Vec::with_capacity(now.len() * 3);
        for o in &now {
            v.extend_from_slice(&[o.center.x, o.center.y, o.radius]);
        }
        Ok(Float64Array::from(v.as_slice()))
    }

    /// Ours: the LiDAR hit points `[x0, y0, ...]` seen from `(x, y)` at time `t` for scan
    /// number `step` (the planner's step index), exactly as the planner saw them; empty when
    /// `lidar_beams` is 0.
    #[wasm_bindgen(js_name = lidarScan)]
    pub fn lidar_scan(&self, x: f64, y: f64, t: f64, step: f64) -> Result<Float64Array, JsError> {
        let q = finite_point("point", x, y).map_err(js_err)?;
        if !t.is_finite() || t < 0.0 || !step.is_finite() || step < 0.0 || step.fract() != 0.0 {
            return Err(JsError::new(&format!(
                "lidarScan needs a time >= 0 and a whole step >= 0, got {t} and {step}"
            )));
        }
        let s = &self.scenario;
        if s.params.lidar_beams == 0 {
            return Ok(Float64Array::new_with_length(0));
        }
        let now = crate::vehicle::footprint_at(
            &s.obstacles,
            &s.velocities,
            &s.bounds_rect(),
            t,
            &s.params,
        );
        let hits = crate::vehicle::lidar_scan(q, &now, &s.params, step as u64);
        let flat: Vec<f64> = hits.iter().flat_map(|p| [p.x, p.y]).collect();
        Ok(Float64Array::from(flat.as_slice()))
    }

    /// Ours: set obstacle `index`'s velocity (m/s); `(0, 0)` stops it.
    #[wasm_bindgen(js_name = setVelocity)]
    pub fn set_velocity(&mut self, index: usize, vx: f64, vy: f64) -> Result<(), JsError> {
        self.check_index(index).map_err(js_err)?;
        self.edit(|s| {
            if s.velocities.is_empty() {
                s.velocities = vec![DVec2::ZERO; s.obstacles.len()];
            }
            s.velocities[index] = DVec2::new(vx, vy);
            if s.velocities.iter().all(|v| *v == DVec2::ZERO) {
                s.velocities.clear();
            }
            Ok(())
        })
        .map_err(js_err)
    }

    /// The force breakdown at `(x, y)` toward `(tx, ty)` (default: the goal) for `field`:
    /// `{attractive, repulsive, rep1, rep2, total}`, each `[fx, fy]`; `rep1`/`rep2` are the
    /// improved field's Eq. (7)/(8) parts (zero for the traditional field).
    #[wasm_bindgen(js_name = forceAt)]
    pub fn force_at(
        &self,
        x: f64,
        y: f64,
        field: &str,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<JsValue, JsError> {
        let kind = field_kind(field).map_err(js_err)?;
        let q = finite_point("point", x, y).map_err(js_err)?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        let b = force_breakdown(q, target, &self.ctx.obstacles, &self.scenario.params, kind);
        to_js(&b)
    }
}

/// A colour scale given by the caller: both ends finite with `min < max`, or neither given.
fn fixed_scale(min: Option<f64>, max: Option<f64>) -> Result<Option<heatmap::Scale>, JsError> {
    match (min, max) {
        (None, None) => Ok(None),
        (Some(min), Some(max)) if min.is_finite() && max.is_finite() && min < max => {
            Ok(Some(heatmap::Scale { min, max }))
        }
        (min, max) => Err(JsError::new(&format!(
            "a shared colour scale needs finite scale_min < scale_max; got {min:?} and {max:?}"
        ))),
    }
}

/// Validate a scenario object or JSON text: an array of messages, empty when valid.
#[wasm_bindgen(js_name = validateScenario)]
pub fn validate_scenario(scenario: JsValue) -> Vec<String> {
    match scenario_from_js(scenario) {
        Err(e) => vec![e.to_string()],
        Ok(s) => s.problems().iter().map(|e| e.to_string()).collect(),
    }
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

fn check_levels(levels: usize) -> Result<(), JsError> {
    if levels > 64 {
        return Err(JsError::new(&format!(
            "contour_levels must be at most 64, got {levels}"
        )));
    }
    Ok(())
}

fn whole_seed(seed: f64) -> Result<u64, JsError> {
    if seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 9007199254740992.0 {
        Ok(seed as u64)
    } else {
        Err(JsError::new(&format!(
            "seed must be a whole number in [0, 2^53], got {seed}"
        )))
    }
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

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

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
        kind: &str,
        fields: usize,
        seed: f64,
        densities: Option<Vec<f64>>,
    ) -> Result<SweepRun, JsError> {
        use crate::sweep::SweepKind;
        let seed = whole_seed(seed)?;
        let kind = match kind {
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

    /// The rows so far: `[{density, random, planner, label, ours, fields, reachable,
    /// reachable_margin, successes, success_rate, ci_low, ci_high, paper_successes,
    /// ratio_median, ratio_p90, ratio_min, ratio_max, min_clearance}]` (ratios over the strict
    /// successes; `null` when there are none).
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
                }
            })
            .collect();
        to_js(&rows)
    }
}
