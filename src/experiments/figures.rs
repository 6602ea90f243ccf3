//! SVG figures of the experiments (plotters' SVG backend).
//!
//! - [`paths_svg`]: a scenario with its obstacles, influence radii and the traditional,
//!   improved and RRT paths (the paper's Figs. 6-9).
//! - [`bars_svg`]: grouped bar chart (success rates, path lengths).
//! - [`heatmap_svg`]: a value grid over two parameters (Fig. 10), failures marked.
//! - [`line_svg`]: one value against one parameter.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::table2::ScenarioPaths;
use crate::heatmap::color_at;

/// Series colours: traditional, improved, RRT, then five more for the ablation's eight.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(230, 120, 0),
    RGBColor(0, 100, 230),
    RGBColor(140, 40, 170),
    RGBColor(40, 160, 90),
    RGBColor(200, 40, 60),
    RGBColor(120, 120, 120),
    RGBColor(0, 170, 190),
    RGBColor(110, 70, 20),
];

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

fn finish(root: &Area, result: Result<(), String>) -> Result<(), String> {
    result?;
    root.present().map_err(|e| e.to_string())
}

fn circle_points(cx: f64, cy: f64, r: f64) -> Vec<(f64, f64)> {
    (0..=48)
        .map(|i| {
            let a = i as f64 / 48.0 * std::f64::consts::TAU;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

/// Ours: an imported world's obstacles (and the start and goal when known), to choose a start
/// and a goal from (`apf import --svg`).
pub fn world_svg(
    name: &str,
    bounds: [f64; 4],
    obstacles: &[crate::geometry::Obstacle],
    start: Option<glam::DVec2>,
    goal: Option<glam::DVec2>,
) -> Result<String, String> {
    scene_svg(name, bounds, obstacles, None, &[], [start, goal])
}

/// The comparison figure of one scenario.
pub fn paths_svg(sp: &ScenarioPaths) -> Result<String, String> {
    let s = &sp.scenario;
    scene_svg(
        &s.name,
        s.bounds,
        &s.obstacles,
        Some(s.params.rho0),
        &sp.paths,
        [Some(s.start), Some(s.goal)],
    )
}

/// A scene: its obstacles (with their influence rings when `rho0` is given), `paths` as
/// `(label, points, reached)` with a legend, and the start and the goal when known.
fn scene_svg(
    name: &str,
    bounds: [f64; 4],
    obstacles: &[crate::geometry::Obstacle],
    rho0: Option<f64>,
    paths: &[(&str, Vec<glam::DVec2>, bool)],
    [start, goal]: [Option<glam::DVec2>; 2],
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let [x0, y0, x1, y1] = bounds;
        let side = 620.0;
        let w = side as u32;
        let h = ((side * (y1 - y0) / (x1 - x0)).clamp(300.0, 900.0) + 60.0) as u32;
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        let draw = || -> Result<(), Box<dyn std::error::Error + '_>> {
            root.fill(&WHITE)?;
            let mut chart = ChartBuilder::on(&root)
                .caption(name, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(30)
                .y_label_area_size(36)
                .build_cartesian_2d(x0..x1, y0..y1)?;
            chart
                .configure_mesh()
                .x_desc("x (m)")
                .y_desc("y (m)")
                .light_line_style(WHITE)
                .draw()?;
            for o in obstacles {
                if let Some(rho0) = rho0 {
                    chart.draw_series(std::iter::once(PathElement::new(
                        circle_points(o.center.x, o.center.y, o.radius + rho0),
                        RGBColor(160, 160, 160).stroke_width(1),
                    )))?;
                }
                chart.draw_series(std::iter::once(Polygon::new(
                    circle_points(o.center.x, o.center.y, o.radius.max(0.05)),
                    RGBColor(60, 68, 80).filled(),
                )))?;
            }
            for (i, (label, path, ok)) in paths.iter().enumerate() {
                let color = PALETTE[i % PALETTE.len()];
                let name = format!("{label} ({})", if *ok { "reached" } else { "failed" });
                chart
                    .draw_series(LineSeries::new(
                        path.iter().map(|p| (p.x, p.y)),
                        color.stroke_width(2),
                    ))?
                    .label(name)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3))
                    });
            }
            let marks: Vec<_> = [(start, RGBColor(6, 118, 71)), (goal, RGBColor(180, 35, 24))]
                .into_iter()
                .filter_map(|(p, c)| p.map(|p| Circle::new((p.x, p.y), 5, c.filled())))
                .collect();
            chart.draw_series(marks)?;
            if !paths.is_empty() {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperLeft)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()?;
            }
            Ok(())
        };
        let result = draw().map_err(|e| e.to_string());
        finish(&root, result)?;
    }
    Ok(buf)
}

/// Grouped bars: one group per `groups` label, one bar per series `(name, values)`.
/// `None` values are drawn as a small cross (a failure).
pub fn bars_svg(
    title: &str,
    y_desc: &str,
    groups: &[String],
    series: &[(String, Vec<Option<f64>>)],
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let width = (120 + groups.len() * (20 + 22 * series.len())).clamp(480, 1400) as u32;
        let root = SVGBackend::with_string(&mut buf, (width, 420)).into_drawing_area();
        let ymax = series
            .iter()
            .flat_map(|(_, v)| v.iter().flatten())
            .fold(0.0f64, |a, b| a.max(*b))
            .max(1e-9)
            * 1.15;
        let n = groups.len().max(1) as f64;
        let draw = || -> Result<(), Box<dyn std::error::Error + '_>> {
            root.fill(&WHITE)?;
            let mut chart = ChartBuilder::on(&root)
                .caption(title, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(50)
                .y_label_area_size(50)
                .build_cartesian_2d(0.0..n, 0.0..ymax)?;
            chart
                .configure_mesh()
                .disable_x_mesh()
                .x_labels(0)
                .y_desc(y_desc)
                .draw()?;
            let k = series.len().max(1) as f64;
            let bw = 0.8 / k;
            for (si, (name, values)) in series.iter().enumerate() {
                let color = PALETTE[si % PALETTE.len()];
                let bars = values.iter().enumerate().filter_map(|(g, v)| {
                    let x = g as f64 + 0.1 + si as f64 * bw;
                    v.map(|v| Rectangle::new([(x, 0.0), (x + bw * 0.9, v)], color.filled()))
                });
                chart
                    .draw_series(bars)?
                    .label(name.as_str())
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 12, y + 5)], color.filled())
                    });
                let fails = values
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.is_none())
                    .map(|(g, _)| {
                        let x = g as f64 + 0.1 + (si as f64 + 0.45) * bw;
                        Cross::new((x, ymax * 0.02), 5, color.stroke_width(2))
                    });
                chart.draw_series(fails)?;
            }
            for (g, label) in groups.iter().enumerate() {
                let (px, py) = chart.backend_coord(&(g as f64 + 0.5, 0.0));
                root.draw(&Text::new(
                    label.clone(),
                    (px - 4 * label.len().min(14) as i32, py + 8),
                    ("sans-serif", 13),
                ))?;
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
            Ok(())
        };
        let result = draw().map_err(|e| e.to_string());
        finish(&root, result)?;
    }
    Ok(buf)
}

/// A grid of values over `xs` (columns) and `ys` (rows); `None` cells are failures.
pub fn heatmap_svg(
    title: &str,
    x_desc: &str,
    y_desc: &str,
    xs: &[f64],
    ys: &[f64],
    values: &[Option<f64>],
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (620, 480)).into_drawing_area();
        let (lo, hi) = values
            .iter()
            .flatten()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        let draw = || -> Result<(), Box<dyn std::error::Error + '_>> {
            root.fill(&WHITE)?;
            let (nx, ny) = (xs.len() as f64, ys.len() as f64);
            let mut chart = ChartBuilder::on(&root)
                .caption(title, ("sans-serif", 17))
                .margin(12)
                .x_label_area_size(50)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..nx, 0.0..ny)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(0)
                .y_labels(0)
                .draw()?;
            for (j, _) in ys.iter().enumerate() {
                for (i, _) in xs.iter().enumerate() {
                    let v = values[j * xs.len() + i];
                    let (x, y) = (i as f64, j as f64);
                    let (fill, ink, text) = heat_cell(v, lo, hi);
                    chart.draw_series(std::iter::once(Rectangle::new(
                        [(x + 0.02, y + 0.02), (x + 0.98, y + 0.98)],
                        fill.filled(),
                    )))?;
                    let (px, py) = chart.backend_coord(&(x + 0.5, y + 0.5));
                    root.draw(&Text::new(
                        text,
                        (px - 16, py - 6),
                        ("sans-serif", 13).into_font().color(&ink),
                    ))?;
                }
            }
            for (i, x) in xs.iter().enumerate() {
                let (px, py) = chart.backend_coord(&(i as f64 + 0.5, 0.0));
                root.draw(&Text::new(
                    format!("{x}"),
                    (px - 8, py + 8),
                    ("sans-serif", 13),
                ))?;
            }
            for (j, y) in ys.iter().enumerate() {
                let (px, py) = chart.backend_coord(&(0.0, j as f64 + 0.5));
                root.draw(&Text::new(
                    format!("{y}"),
                    (px - 34, py - 6),
                    ("sans-serif", 13),
                ))?;
            }
            let (px, py) = chart.backend_coord(&(nx / 2.0, 0.0));
            root.draw(&Text::new(
                x_desc.to_string(),
                (px - 20, py + 28),
                ("sans-serif", 14),
            ))?;
            let (px, py) = chart.backend_coord(&(0.0, ny));
            root.draw(&Text::new(
                y_desc.to_string(),
                (px - 56, py - 18),
                ("sans-serif", 14),
            ))?;
            Ok(())
        };
        let result = draw().map_err(|e| e.to_string());
        finish(&root, result)?;
    }
    Ok(buf)
}

/// A heat-map cell of value `v` (`None`: a failure) on the scale `lo..hi`: its fill, the
/// colour of its text (white on the dark half of the ramp) and the text.
fn heat_cell(v: Option<f64>, lo: f64, hi: f64) -> (RGBColor, RGBColor, String) {
    let t = v.map(|v| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 });
    let fill = match t {
        Some(t) => {
            let [r, g, b] = color_at(t);
            RGBColor(r, g, b)
        }
        None => RGBColor(200, 200, 200),
    };
    let ink = if t.is_some_and(|t| t < 0.5) {
        WHITE
    } else {
        BLACK
    };
    let text = v.map_or("fail".to_string(), |v| format!("{v:.1}"));
    (fill, ink, text)
}

/// One series of `(x, value)` points; `None` values are drawn as crosses on the x axis.
pub fn line_svg(
    title: &str,
    x_desc: &str,
    y_desc: &str,
    points: &[(f64, Option<f64>)],
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (620, 400)).into_drawing_area();
        let xmin = points.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let xmax = points.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        let ymax = points
            .iter()
            .filter_map(|p| p.1)
            .fold(0.0f64, f64::max)
            .max(1e-9)
            * 1.15;
        let draw = || -> Result<(), Box<dyn std::error::Error + '_>> {
            root.fill(&WHITE)?;
            let pad = ((xmax - xmin) * 0.05).max(0.1);
            let mut chart = ChartBuilder::on(&root)
                .caption(title, ("sans-serif", 17))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(50)
                .build_cartesian_2d((xmin - pad)..(xmax + pad), 0.0..ymax)?;
            chart
                .configure_mesh()
                .x_desc(x_desc)
                .y_desc(y_desc)
                .draw()?;
            let ok: Vec<(f64, f64)> = points
                .iter()
                .filter_map(|p| p.1.map(|v| (p.0, v)))
                .collect();
            chart.draw_series(LineSeries::new(
                ok.iter().copied(),
                PALETTE[1].stroke_width(2),
            ))?;
            chart.draw_series(ok.iter().map(|&p| Circle::new(p, 4, PALETTE[1].filled())))?;
            chart.draw_series(
                points
                    .iter()
                    .filter(|p| p.1.is_none())
                    .map(|p| Cross::new((p.0, ymax * 0.03), 6, RED.stroke_width(2))),
            )?;
            Ok(())
        };
        let result = draw().map_err(|e| e.to_string());
        finish(&root, result)?;
    }
    Ok(buf)
}

/// Several named series of `(x, y)` points as lines with markers (ours: success against
/// density, length-ratio distributions).
pub fn lines_svg(
    title: &str,
    x_desc: &str,
    y_desc: &str,
    series: &[(String, Vec<(f64, f64)>)],
    y_range: (f64, f64),
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (680, 420)).into_drawing_area();
        let all = series.iter().flat_map(|s| s.1.iter());
        let (xmin, xmax) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.0))
        });
        let (xmin, xmax) = if xmin.is_finite() {
            (xmin, xmax.max(xmin + 1e-9))
        } else {
            (0.0, 1.0)
        };
        let draw = || -> Result<(), Box<dyn std::error::Error + '_>> {
            root.fill(&WHITE)?;
            let pad = (xmax - xmin) * 0.04;
            let mut chart = ChartBuilder::on(&root)
                .caption(title, ("sans-serif", 17))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(50)
                .build_cartesian_2d((xmin - pad)..(xmax + pad), y_range.0..y_range.1)?;
            chart
                .configure_mesh()
                .x_desc(x_desc)
                .y_desc(y_desc)
                .draw()?;
            for (i, (name, pts)) in series.iter().enumerate() {
                let color = PALETTE[i % PALETTE.len()];
                chart
                    .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))?
                    .label(name.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3))
                    });
                if pts.len() <= 12 {
                    chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled())))?;
                }
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::LowerRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
            Ok(())
        };
        let result = draw().map_err(|e| e.to_string());
        finish(&root, result)?;
    }
    Ok(buf)
}
