//! The moving scene of the [`World`] handle and what its LiDAR sees: the discs at a time, a
//! scan, the occupancy grid and the tracks replayed along a plan's path.

use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use super::convert::{finite_point, js_err, to_js};
use super::world::World;

#[wasm_bindgen]
impl World {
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
        let s = self.scene.scenario();
        let now = crate::world::Motion::of(s).discs_at(&s.obstacles, &s.bounds_rect(), t);
        let mut v = Vec::with_capacity(now.len() * 3);
        for o in &now {
            v.extend_from_slice(&[o.center.x, o.center.y, o.radius]);
        }
        Ok(Float64Array::from(v.as_slice()))
    }

    /// Ours: the LiDAR hit points `[x0, y0, ...]` seen from `(x, y)` at time `t` for scan
    /// number `step` (the planner's step index), exactly as the planner saw them; empty when
    /// `lidar_beams` is 0.
    ///
    /// With the physical laser (`lidar_grid > 0`) the laser sees the true surfaces
    /// from its mount over its field of view about `heading` (radians; default toward the
    /// goal from the start, as at the first scan).
    #[wasm_bindgen(js_name = lidarScan)]
    pub fn lidar_scan(
        &self,
        x: f64,
        y: f64,
        t: f64,
        step: f64,
        heading: Option<f64>,
    ) -> Result<Float64Array, JsError> {
        let q = finite_point("point", x, y).map_err(js_err)?;
        if heading.is_some_and(|h| !h.is_finite()) {
            return Err(JsError::new(&format!(
                "lidarScan: heading must be a finite angle in radians, got {}",
                heading.unwrap_or(f64::NAN)
            )));
        }
        if !t.is_finite() || t < 0.0 || !step.is_finite() || step < 0.0 || step.fract() != 0.0 {
            return Err(JsError::new(&format!(
                "lidarScan needs a time >= 0 and a whole step >= 0, got {t} and {step}"
            )));
        }
        let s = self.scene.scenario();
        if s.params.lidar_beams == 0 {
            return Ok(Float64Array::new_with_length(0));
        }
        if s.params.lidar_grid > 0.0 {
            let now = crate::world::Motion::of(s).discs_at(&s.obstacles, &s.bounds_rect(), t);
            let h = heading
                .unwrap_or_else(|| crate::world::initial_facing(s.start_heading, s.start, s.goal));
            let scan = crate::world::laser_scan(q, h, &now, &s.params, step as u64);
            let flat: Vec<f64> = scan.hits().iter().flat_map(|p| [p.x, p.y]).collect();
            return Ok(Float64Array::from(flat.as_slice()));
        }
        let now =
            crate::world::Motion::of(s).footprint_at(&s.obstacles, &s.bounds_rect(), t, &s.params);
        let p = &s.params;
        let hits = if p.lidar_shaped() {
            let h = heading
                .unwrap_or_else(|| crate::world::initial_facing(s.start_heading, s.start, s.goal));
            crate::world::laser_scan(q, h, &now, p, step as u64).hits()
        } else {
            crate::vehicle::lidar_scan(q, &now, p, step as u64)
        };
        let flat: Vec<f64> = hits.iter().flat_map(|p| [p.x, p.y]).collect();
        Ok(Float64Array::from(flat.as_slice()))
    }

    /// Ours: what a vehicle with the physical laser (`lidar_grid > 0`) saw along
    /// `path` (`[x0, y0, ...]`, a plan's path; `times` its times when the scene moves): the
    /// occupancy grid its scans build, replayed scan by scan as the planner took them
    /// (`perception::occupancy::replay`). Returns `{cell, occupied, free, unknown, discs}`:
    /// `cell` the side (m); `occupied` / `free` / `unknown` the lower-left corners
    /// `[x0, y0, ...]` of the cells the scans touched in each state (every other cell of the
    /// map is unknown); `discs` `[x, y, r, ...]` the confirmed cells as the planner meets them
    /// (before the footprint). Empty without a LiDAR; throws on an odd or non-finite path.
    #[wasm_bindgen(js_name = seenMap)]
    pub fn seen_map(&self, path: &[f64], times: Option<Vec<f64>>) -> Result<JsValue, JsError> {
        let times = times.unwrap_or_default();
        let pts = self.plan_path("seenMap", path, &times)?;
        let grid = crate::perception::occupancy::replay(self.scene.scenario(), &pts, &times);
        #[derive(serde::Serialize)]
        struct Seen {
            cell: f64,
            occupied: Vec<f64>,
            free: Vec<f64>,
            unknown: Vec<f64>,
            discs: Vec<f64>,
        }
        let mut out = Seen {
            cell: grid.cell_size(),
            occupied: Vec::new(),
            free: Vec::new(),
            unknown: Vec::new(),
            discs: grid
                .discs()
                .iter()
                .flat_map(|o| [o.center.x, o.center.y, o.radius])
                .collect(),
        };
        if self.scene.scenario().params.lidar_beams > 0 {
            let c = grid.cell_size();
            for (k, cell) in grid.cells() {
                let corner = [k.0 as f64 * c, k.1 as f64 * c];
                use crate::perception::occupancy::State;
                match cell.state() {
                    State::Occupied => out.occupied.extend_from_slice(&corner),
                    State::Free => out.free.extend_from_slice(&corner),
                    State::Unknown => out.unknown.extend_from_slice(&corner),
                }
            }
        }
        to_js(&out)
    }

    /// Ours: what the robot's LiDAR tracker believes at path point `upto` of a run
    /// among moving obstacles (`path` `[x0, y0, ...]` and `times` of a plan; the fitted-disc
    /// LiDAR, `lidar_grid` 0), replayed scan by scan: `{tracks, still}`, `tracks`
    /// `[x, y, vx, vy, r, known, ...]` (each track's estimated disc, grown by the footprint as
    /// the scan sees it, its velocity in m/s, and 1 once its velocity is trusted), `still`
    /// `[x, y, r, ...]` the discs it has settled as standing still. Empty without a LiDAR.
    #[wasm_bindgen(js_name = seenTracks)]
    pub fn seen_tracks(
        &self,
        path: &[f64],
        times: Vec<f64>,
        upto: usize,
    ) -> Result<JsValue, JsError> {
        let pts = self.plan_path("seenTracks", path, &times)?;
        if pts.is_empty() {
            return Err(JsError::new("seenTracks: the path is empty"));
        }
        let (tracks, still) =
            crate::perception::tracking::replay(self.scene.scenario(), &pts, &times, upto);
        #[derive(serde::Serialize)]
        struct Tracks {
            tracks: Vec<f64>,
            still: Vec<f64>,
        }
        to_js(&Tracks {
            tracks: tracks
                .iter()
                .flat_map(|t| {
                    [
                        t.center.x,
                        t.center.y,
                        t.velocity.x,
                        t.velocity.y,
                        t.radius,
                        f64::from(u8::from(t.known)),
                    ]
                })
                .collect(),
            still: still
                .iter()
                .flat_map(|o| [o.center.x, o.center.y, o.radius])
                .collect(),
        })
    }
}
