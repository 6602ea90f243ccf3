//! The [`World`] handle: the scene being edited, its toggles and last plan, every validated
//! edit and planning (every planner of the registry). The field pictures of the same handle
//! live in `field.rs`, the moving scene's discs and what its LiDAR sees in `sensing.rs`.

use glam::DVec2;
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use super::convert::{
    finite_point, js_err, js_string, reject_unknown_keys, scenario_from_js, to_js, whole_seed,
};
use super::packed::{flat, packed};
use crate::error::Error;
use crate::geometry::Obstacle;
use crate::params::{Params, Toggles};
use crate::planners::{Planner, Scene};
use crate::raster::Raster;
use crate::scenario::Scenario;
use crate::sim::PlanResult;

/// Scenes up to this many obstacles get the shortest-path yardstick with every `plan()` (the
/// lazy search: a few milliseconds at BARN's size, about 10 ms for 400 discs of clutter);
/// larger ones only when `yardstick()` or `shortestPath()` is called.
pub const LIVE_YARDSTICK_MAX_OBSTACLES: usize = 400;

/// The scene being edited, with its parameters, toggles and last plan.
#[wasm_bindgen]
pub struct World {
    /// The validated scene and its context (indexed, with the cached shortest and guidance
    /// paths): every edit goes through it.
    pub(super) scene: Scene,
    pub(super) improvements: Toggles,
    pub(super) last: Option<PlanResult>,
    /// Field buffers reused from frame to frame (`paintField`, `fieldImage`).
    pub(super) raster: Raster,
    /// Ours: the time at which the field places moving discs (`setFieldTime`).
    pub(super) field_time: f64,
}

/// One obstacle entry from a JS object or JSON text (ours), with an unknown key
/// refused as the scenario file refuses it.
fn obstacle_from_js(value: &JsValue, index: usize) -> Result<Obstacle, Error> {
    if let Some(text) = value.as_string() {
        return crate::scenario::parse_obstacle(&text, index);
    }
    if value.is_undefined() || value.is_null() || !value.is_object() {
        return Err(Error::Json(format!(
            "obstacles[{index}]: expected an obstacle object such as {{\"box\": {{\"center\": [x, y], \"size\": [w, h]}}}}"
        )));
    }
    let o = crate::scenario::obstacle_from(
        serde_wasm_bindgen::Deserializer::from(value.clone()),
        index,
    )?;
    // serde-wasm-bindgen skips unknown keys: the JSON text names them (see `reject_unknown_keys`).
    if let Some(text) = js_sys::JSON::stringify(value)
        .ok()
        .and_then(|t| t.as_string())
    {
        if let Err(e) = crate::scenario::parse_obstacle(&text, index) {
            if e.to_string().contains("unknown field") {
                return Err(e);
            }
        }
    }
    Ok(o)
}

// Rust-only helpers.
impl World {
    fn build(scenario: Scenario) -> Result<Self, Error> {
        Ok(Self {
            scene: Scene::new(scenario)?,
            improvements: Toggles::IMPROVED,
            last: None,
            raster: Raster::new(),
            field_time: 0.0,
        })
    }

    /// Apply `edit` to the scene ([`Scene::edit`]); the last plan goes with a kept edit.
    fn edit(&mut self, edit: impl FnOnce(&mut Scenario) -> Result<(), Error>) -> Result<(), Error> {
        self.scene.edit(edit)?;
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

    /// The registry planner `name` with its preset, `seed` (default 0) for RRT.
    fn run_named(&self, name: &str, seed: Option<f64>) -> Result<crate::planners::Run, JsError> {
        let planner = Planner::from_name(name).map_err(js_err)?;
        let seed = whole_seed(seed.unwrap_or(0.0))?;
        self.scene
            .context()
            .run(planner, None, seed)
            .map_err(js_err)
    }

    /// Add `o` at the end ([`Scene::add_obstacle`]); returns its index.
    fn push_obstacle(&mut self, o: Obstacle) -> Result<usize, Error> {
        let i = self.scene.add_obstacle(o)?;
        self.last = None;
        Ok(i)
    }

    /// Put obstacle `index` at `o` ([`Scene::replace_obstacle`]).
    fn replace_obstacle(&mut self, index: usize, o: Obstacle) -> Result<(), JsError> {
        self.scene.replace_obstacle(index, o).map_err(js_err)?;
        self.last = None;
        Ok(())
    }

    /// A plan's path `[x0, y0, ...]` and its `times` as handed back by JavaScript, checked
    /// (`what` names the call in the errors): pairs of finite numbers, no longer than any plan,
    /// times finite and >= 0.
    pub(super) fn plan_path(
        &self,
        what: &str,
        path: &[f64],
        times: &[f64],
    ) -> Result<Vec<DVec2>, JsError> {
        if path.len() % 2 != 0 {
            return Err(JsError::new(&format!(
                "{what}: the path must be [x0, y0, x1, y1, ...], got {} numbers",
                path.len()
            )));
        }
        let most = self.scene.scenario().params.max_iterations + 1;
        if path.len() / 2 > most {
            return Err(JsError::new(&format!(
                "{what}: a path of {} points is longer than any plan (max_iterations + 1 = {most})",
                path.len() / 2
            )));
        }
        if let Some(k) = path.iter().position(|v| !v.is_finite()) {
            return Err(JsError::new(&format!(
                "{what}: path[{k}] = {} is not a finite number",
                path[k]
            )));
        }
        if let Some(k) = times.iter().position(|v| !v.is_finite() || *v < 0.0) {
            return Err(JsError::new(&format!(
                "{what}: times[{k}] = {} is not a time >= 0",
                times[k]
            )));
        }
        Ok(path.chunks(2).map(|c| DVec2::new(c[0], c[1])).collect())
    }

    fn check_index(&self, index: usize) -> Result<(), Error> {
        self.scene.obstacle(index).map(|_| ())
    }

    /// The plan of this world's toggles, through the one dispatcher of every planner (the
    /// yardstick live up to [`LIVE_YARDSTICK_MAX_OBSTACLES`]; in a moving scene the arrival
    /// against the space-time yardstick).
    fn run_plan(&mut self) -> Result<&PlanResult, Error> {
        self.run_plan_within(LIVE_YARDSTICK_MAX_OBSTACLES)
    }

    /// [`World::run_plan`] with the yardstick up to `yardstick_max` obstacles.
    fn run_plan_within(&mut self, yardstick_max: usize) -> Result<&PlanResult, Error> {
        let run = self.scene.context().run_within(
            Planner::Improved,
            Some(self.improvements),
            0,
            yardstick_max,
        )?;
        Ok(self.last.insert(run.result))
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
        to_js(self.scene.scenario())
    }

    /// The scene as pretty scenario JSON text.
    #[wasm_bindgen(js_name = scenarioJson)]
    pub fn scenario_json(&self) -> String {
        self.scene.scenario().to_json()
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
        self.scene.scenario().obstacles.len()
    }

    /// Move obstacle `index` so its centre is at `(x, y)`; a keyframed trajectory moves with
    /// it (every keyframe shifted by the same offset).
    #[wasm_bindgen(js_name = moveObstacle)]
    pub fn move_obstacle(&mut self, index: usize, x: f64, y: f64) -> Result<(), JsError> {
        self.check_index(index).map_err(js_err)?;
        let c = finite_point("obstacle centre", x, y).map_err(js_err)?;
        let moved = Obstacle {
            center: c,
            ..self.scene.scenario().obstacles[index].clone()
        };
        self.replace_obstacle(index, moved)
    }

    /// Set obstacle `index`'s radius (>= 0).
    #[wasm_bindgen(js_name = resizeObstacle)]
    pub fn resize_obstacle(&mut self, index: usize, radius: f64) -> Result<(), JsError> {
        self.check_index(index).map_err(js_err)?;
        let o = &self.scene.scenario().obstacles[index];
        if !o.is_disc() {
            // Ours: a shape's growth is not part of the file, so a resize would be
            // lost on export; its size is edited in the file for now.
            return Err(js_err(Error::Invalid(format!(
                "obstacle {} is a {}: the page resizes discs only (edit a shape's size in the \
                 scenario file: Export, edit, Import)",
                index + 1,
                crate::scenario::kind_name(o)
            ))));
        }
        self.apply(|s| s.obstacles[index].radius = radius)
    }

    /// Add an obstacle; returns its index.
    #[wasm_bindgen(js_name = addObstacle)]
    pub fn add_obstacle(&mut self, x: f64, y: f64, radius: f64) -> Result<usize, JsError> {
        let c = finite_point("obstacle centre", x, y).map_err(js_err)?;
        self.push_obstacle(Obstacle::disc(c, radius))
            .map_err(js_err)
    }

    /// Ours: add one obstacle given in the scenario format (`{box: {center, size,
    /// yaw}}`, `{wall: {from, to, thickness}}`, `{polygon: [[x, y], ...], holes}` or a disc
    /// `{center, radius}`; an object or its JSON text, without motion); returns its index.
    /// Throws, with nothing changed, for an entry the scenario file would refuse.
    #[wasm_bindgen(js_name = addShape)]
    pub fn add_shape(&mut self, obstacle: JsValue) -> Result<usize, JsError> {
        let o =
            obstacle_from_js(&obstacle, self.scene.scenario().obstacles.len()).map_err(js_err)?;
        self.push_obstacle(o).map_err(js_err)
    }

    /// Ours: replace obstacle `index` by another entry in the scenario format (a
    /// box turned or resized, a wall's ends moved, a polygon scaled, or any other kind). Its
    /// velocity stays; a keyframed trajectory moves by the change of the obstacle's anchor.
    /// Throws, with nothing changed, for an entry the scenario file would refuse.
    #[wasm_bindgen(js_name = setShape)]
    pub fn set_shape(&mut self, index: usize, obstacle: JsValue) -> Result<(), JsError> {
        self.check_index(index).map_err(js_err)?;
        let o = obstacle_from_js(&obstacle, index).map_err(js_err)?;
        self.replace_obstacle(index, o)
    }

    /// Remove obstacle `index` (later indices shift down by one).
    #[wasm_bindgen(js_name = removeObstacle)]
    pub fn remove_obstacle(&mut self, index: usize) -> Result<(), JsError> {
        self.scene.remove_obstacle(index).map_err(js_err)?;
        self.last = None;
        Ok(())
    }

    /// Obstacles as a flat `Float64Array` `[x, y, r, ...]`.
    #[wasm_bindgen(js_name = obstaclesArray)]
    pub fn obstacles_array(&self) -> Float64Array {
        let mut v = Vec::with_capacity(self.scene.scenario().obstacles.len() * 3);
        for o in &self.scene.scenario().obstacles {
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
    pub fn set_param(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        value: f64,
    ) -> Result<(), JsError> {
        let name = &js_string(&name, "setParam: name")?;
        self.edit(|s| s.params.set(name, value)).map_err(js_err)
    }

    /// One parameter's value.
    #[wasm_bindgen(js_name = getParam)]
    pub fn get_param(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<f64, JsError> {
        let name = &js_string(&name, "getParam: name")?;
        self.scene.scenario().params.get(name).map_err(js_err)
    }

    /// All parameters as an object keyed by JSON name.
    pub fn params(&self) -> Result<JsValue, JsError> {
        to_js(&self.scene.scenario().params)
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

    /// Switch the paper's three improvements; the toggles of ours are switched off (use
    /// `setToggle` / `setToggles` for those).
    #[wasm_bindgen(js_name = setImprovements)]
    pub fn set_improvements(&mut self, field: bool, subgoal: bool, adaptive: bool) {
        self.improvements = Toggles {
            field,
            subgoal,
            adaptive,
            ..Toggles::TRADITIONAL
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
    ///
    /// @deprecated Legacy, kept for existing callers: `plan()` is the form for people,
    /// `planFlat()` (read back with `www/js/flat.js`) the fast one for pages.
    #[wasm_bindgen(js_name = planPacked)]
    pub fn plan_packed(&mut self) -> Result<JsValue, JsError> {
        let r = self.run_plan().map_err(js_err)?;
        packed(r)
    }

    /// Ours: `planPacked()` as one `Float64Array` in the layout of `flatLayout()`
    /// (`www/js/flat.js` reads it back into the object of `planPacked()`): one copy instead
    /// of a result object built key by key through the boundary.
    ///
    /// Ours: `yardstickMax` (optional) computes the yardstick for scenes of up to
    /// that many obstacles (at most 1000, as `yardstick()`) instead of the live 400; the page
    /// asks for it once the pointer rests, so a 500-wall house gets its ratio.
    #[wasm_bindgen(js_name = planFlat)]
    pub fn plan_flat(&mut self, yardstick_max: Option<usize>) -> Result<Float64Array, JsError> {
        let r = self
            .run_plan_within(yardstick_max.unwrap_or(LIVE_YARDSTICK_MAX_OBSTACLES))
            .map_err(js_err)?;
        Ok(super::flat::flat_result(r))
    }

    /// Ours: `planWithPacked(name, seed)` in the layout of `planFlat()`.
    #[wasm_bindgen(js_name = planWithFlat)]
    pub fn plan_with_flat(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        seed: Option<f64>,
    ) -> Result<Float64Array, JsError> {
        let name = &js_string(&name, "planWithFlat: name")?;
        Ok(super::flat::flat_result(
            &self.run_named(name, seed)?.result,
        ))
    }

    /// `planWith(name, seed)` in the packed shape of `planPacked()`.
    ///
    /// @deprecated Legacy, kept for existing callers: `planWith()` is the form for people,
    /// `planWithFlat()` the fast one for pages.
    #[wasm_bindgen(js_name = planWithPacked)]
    pub fn plan_with_packed(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        seed: Option<f64>,
    ) -> Result<JsValue, JsError> {
        let name = &js_string(&name, "planWithPacked: name")?;
        packed(&self.run_named(name, seed)?.result)
    }

    /// Run the planner named `name` (`traditional`, `improved`, `rrt`, `shortest`, `robust`,
    /// `guided`; see [`planners`]) with its own preset toggles, without changing this world's
    /// toggles or last plan. `seed` (default 0) drives RRT. Same result shape as `plan()`.
    #[wasm_bindgen(js_name = planWith)]
    pub fn plan_with(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        seed: Option<f64>,
    ) -> Result<JsValue, JsError> {
        let name = &js_string(&name, "planWith: name")?;
        to_js(&self.run_named(name, seed)?.result)
    }

    /// The exact shortest path (ours): `{length, path}` with `path` a `Float64Array`
    /// `[x0, y0, ...]` that touches but never enters a disc, or `null` when the goal is
    /// unreachable. Throws for scenes beyond the size the exact search handles.
    #[wasm_bindgen(js_name = shortestPath)]
    pub fn shortest_path(&self) -> Result<JsValue, JsError> {
        let Some(sp) = self.scene.context().shortest().map_err(js_err)? else {
            return Ok(JsValue::NULL);
        };
        let out = js_sys::Object::new();
        js_sys::Reflect::set(&out, &"length".into(), &sp.length.into())
            .and_then(|_| js_sys::Reflect::set(&out, &"path".into(), &flat(&sp.path)))
            .map_err(|_| JsError::new("cannot build the shortest-path object"))?;
        Ok(out.into())
    }

    /// The shortest length for the yardstick, or `undefined` when the goal is unreachable or
    /// the scene has more obstacles than the automatic yardstick handles (1000). `plan()`
    /// includes it up to 400 obstacles, so a drag stays within a frame.
    pub fn yardstick(&self) -> Option<f64> {
        self.scene.context().yardstick()
    }

    /// Switch one toggle by name (the paper's `field`, `subgoal`, `adaptive` or ours:
    /// `bounded`, `sliding`, `walls`, `damping`, `inflate`, `sensing`, `tangent`, `follow`,
    /// `waypoints`). Throws for an unknown name.
    #[wasm_bindgen(js_name = setToggle)]
    pub fn set_toggle(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
        on: bool,
    ) -> Result<(), JsError> {
        let name = &js_string(&name, "setToggle: name")?;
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
            let imp: Toggles = serde_wasm_bindgen::from_value(toggles.clone())
                .map_err(|e| JsError::new(&format!("invalid toggles: {e}")))?;
            reject_unknown_keys::<Toggles>(&toggles).map_err(js_err)?;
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
        // Through the registry like `planWith('rrt', seed)`: among moving discs the path is
        // judged where the discs are at every instant, not at t = 0 only.
        let run = self
            .scene
            .context()
            .run_within(Planner::Rrt, None, seed, LIVE_YARDSTICK_MAX_OBSTACLES)
            .map_err(js_err)?;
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

    /// Ours: the scene's parameters with vehicle preset `name` applied (`jackal`),
    /// for `setParams`; throws naming the presets for an unknown name.
    #[wasm_bindgen(js_name = vehicleParams)]
    pub fn vehicle_params(
        &self,
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<JsValue, JsError> {
        let name = &js_string(&name, "vehicleParams: name")?;
        let mut p = self.scene.scenario().params;
        crate::vehicle::apply_preset(name, &mut p).map_err(|e| JsError::new(&e))?;
        to_js(&p)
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
}
