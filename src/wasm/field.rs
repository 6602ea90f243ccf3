//! The field of the [`World`]'s scene as pictures and numbers: sampled grids, the heat map
//! painted into an `OffscreenCanvas` from Rust (web-sys), contours and profiles along a path.

use glam::DVec2;
use js_sys::{Float64Array, Uint8ClampedArray};
use wasm_bindgen::prelude::*;

use super::convert::{check_levels, field_kind, finite_point, js_err, to_js};
use super::world::World;
use crate::error::Error;
use crate::field::{force_breakdown, FieldKind};
use crate::heatmap;
use crate::raster::{sample_field, sample_potential};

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

// Rust-only helpers for the pictures.
impl World {
    /// Sample and colour the field into the reused raster; the colour scale.
    fn fill_raster(
        &mut self,
        nx: usize,
        ny: usize,
        kind: FieldKind,
        target: DVec2,
        fixed: Option<heatmap::Scale>,
    ) -> Result<heatmap::Scale, JsError> {
        let s = self.scene.scenario();
        // Ours: in a moving scene, the discs where they are at the picture's time.
        let moved = (self.field_time > 0.0 && s.moving()).then(|| {
            crate::world::Motion::of(s).discs_at(&s.obstacles, &s.bounds_rect(), self.field_time)
        });
        self.raster
            .sample(
                &s.bounds_rect(),
                nx,
                ny,
                target,
                moved.as_deref().unwrap_or(&s.obstacles),
                &s.params,
                kind,
                false,
            )
            .map_err(js_err)?;
        Ok(self.raster.colorize_on(fixed))
    }

    /// The last raster as a [`crate::heatmap::FieldGrid`] (for contours).
    fn raster_grid(&self) -> crate::heatmap::FieldGrid {
        crate::heatmap::FieldGrid {
            nx: self.raster.nx,
            ny: self.raster.ny,
            bounds: self.scene.scenario().bounds_rect(),
            potential: self.raster.potential.clone(),
            force: Vec::new(),
        }
    }

    pub(super) fn target_or_goal(&self, tx: Option<f64>, ty: Option<f64>) -> Result<DVec2, Error> {
        match (tx, ty) {
            (Some(x), Some(y)) => finite_point("target", x, y),
            _ => Ok(self.scene.scenario().goal),
        }
    }
}

// The JavaScript surface for the pictures.
#[wasm_bindgen]
impl World {
    /// Sample `field` (`"traditional"` or `"improved"`) on an `nx` x `ny` grid over the bounds,
    /// toward `(tx, ty)` or, when omitted, the goal.
    #[wasm_bindgen(js_name = sampleField)]
    pub fn sample_field(
        &self,
        nx: usize,
        ny: usize,
        #[wasm_bindgen(unchecked_param_type = "string")] field: JsValue,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<FieldSample, JsError> {
        let kind = field_kind(&field, "sampleField")?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        let s = self.scene.scenario();
        let g = sample_field(
            &s.bounds_rect(),
            nx,
            ny,
            target,
            &self.scene.context().obstacles,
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
        #[wasm_bindgen(unchecked_param_type = "string")] field: JsValue,
        contour_levels: usize,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<FieldImage, JsError> {
        let kind = field_kind(&field, "fieldImage")?;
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

    /// Ours: the time (s) at which `paintField` and `contours` place the discs of a moving
    /// scene (the page sets it to the robot's moment during playback); 0, the default, is the
    /// scene as edited.
    #[wasm_bindgen(js_name = setFieldTime)]
    pub fn set_field_time(&mut self, t: f64) -> Result<(), JsError> {
        if !t.is_finite() || t < 0.0 {
            return Err(JsError::new(&format!(
                "the field's time must be a finite number >= 0, got {t}"
            )));
        }
        self.field_time = t;
        Ok(())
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
        #[wasm_bindgen(unchecked_param_type = "string")] field: JsValue,
        tx: Option<f64>,
        ty: Option<f64>,
        scale_min: Option<f64>,
        scale_max: Option<f64>,
    ) -> Result<JsValue, JsError> {
        let kind = field_kind(&field, "paintField")?;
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
        #[wasm_bindgen(unchecked_param_type = "string")] field: JsValue,
        levels: usize,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<Float64Array, JsError> {
        let kind = field_kind(&field, "contours")?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        check_levels(levels)?;
        let s = self.scene.scenario();
        let moved = (self.field_time > 0.0 && s.moving()).then(|| {
            let now = crate::world::Motion::of(s).footprint_at(
                &s.obstacles,
                &s.bounds_rect(),
                self.field_time,
                &s.params,
            );
            crate::spatial::ObstacleSet::new(&now, s.params.rho0)
        });
        let g = sample_potential(
            &s.bounds_rect(),
            nx,
            ny,
            target,
            moved.as_ref().unwrap_or(&self.scene.context().obstacles),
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
        #[wasm_bindgen(unchecked_param_type = "string")] field: JsValue,
        targets: &[f64],
    ) -> Result<Float64Array, JsError> {
        let kind = field_kind(&field, "profile")?;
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
            targets.push(self.scene.scenario().goal);
        }
        let out = crate::field::profile(
            &path,
            &targets,
            &self.scene.context().obstacles,
            &self.scene.scenario().params,
            kind,
        );
        Ok(Float64Array::from(out.as_slice()))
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

#[wasm_bindgen]
impl World {
    /// The force breakdown at `(x, y)` toward `(tx, ty)` (default: the goal) for `field`:
    /// `{attractive, repulsive, rep1, rep2, total}`, each `[fx, fy]`; `rep1`/`rep2` are the
    /// improved field's Eq. (7)/(8) parts (zero for the traditional field).
    #[wasm_bindgen(js_name = forceAt)]
    pub fn force_at(
        &self,
        x: f64,
        y: f64,
        #[wasm_bindgen(unchecked_param_type = "string")] field: JsValue,
        tx: Option<f64>,
        ty: Option<f64>,
    ) -> Result<JsValue, JsError> {
        let kind = field_kind(&field, "forceAt")?;
        let q = finite_point("point", x, y).map_err(js_err)?;
        let target = self.target_or_goal(tx, ty).map_err(js_err)?;
        let b = force_breakdown(
            q,
            target,
            &self.scene.context().obstacles,
            &self.scene.scenario().params,
            kind,
        );
        to_js(&b)
    }
}
