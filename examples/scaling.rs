//! Plan time against obstacle count, grid index vs linear scan: `make scaling`
//! (`cargo run --release --example scaling`), which prints a markdown table and writes
//! `results/scaling.svg`.
//!
//! Scene: a LiDAR-like cloud of point obstacles at a constant density of 0.05 per m^2, in a
//! square that grows with the count; start and goal 30 m apart at its centre, 1 m clear. The
//! robot therefore sees the same local clutter at every size, and only the cost of finding the
//! obstacles within rho0 changes. Each figure is the median of several runs of the improved
//! planner on a prebuilt obstacle set; index build time is listed separately. Both paths are
//! checked to be identical.

// plotters is a native-only dependency: on wasm32 (`wasm-pack test` builds every example)
// this example compiles to an empty program.
#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::time::Instant;

    use apf::geometry::Bounds;
    use apf::planner::plan_in;
    use apf::spatial::ObstacleSet;
    use apf::{Obstacle, Params, Toggles};
    use glam::DVec2;
    use plotters::prelude::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    const DENSITY: f64 = 0.05;

    fn scene(n: usize) -> (Vec<Obstacle>, DVec2, DVec2, Bounds) {
        let side = (n as f64 / DENSITY).sqrt().max(40.0);
        let mid = DVec2::splat(side / 2.0);
        let (start, goal) = (mid - DVec2::new(15.0, 0.0), mid + DVec2::new(15.0, 0.0));
        let mut rng = ChaCha8Rng::seed_from_u64(n as u64);
        let mut obs = Vec::with_capacity(n);
        while obs.len() < n {
            let c = DVec2::new(rng.gen::<f64>() * side, rng.gen::<f64>() * side);
            if (c - start).length() > 1.0 && (c - goal).length() > 1.0 {
                obs.push(Obstacle::disc(c, 0.0));
            }
        }
        (obs, start, goal, Bounds::from_array([0.0, 0.0, side, side]))
    }

    fn median_ms(reps: usize, mut f: impl FnMut()) -> f64 {
        let mut t: Vec<f64> = (0..reps)
            .map(|_| {
                let c = Instant::now();
                f();
                c.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        t.sort_by(f64::total_cmp);
        t[t.len() / 2]
    }

    pub fn main() -> Result<(), Box<dyn std::error::Error>> {
        let p = Params::default();
        let counts = [10usize, 100, 1_000, 10_000, 100_000];
        let mut rows = Vec::new();
        println!(
        "| obstacles | steps | linear scan (ms) | grid index (ms) | speed-up | index build (ms) |"
    );
        println!("|---:|---:|---:|---:|---:|---:|");
        for &n in &counts {
            let (obs, s, g, b) = scene(n);
            let linear = ObstacleSet::with_index(&obs, p.rho0, false);
            let indexed = ObstacleSet::with_index(&obs, p.rho0, true);
            let a = plan_in(s, g, &b, &linear, &p, Toggles::IMPROVED);
            let c = plan_in(s, g, &b, &indexed, &p, Toggles::IMPROVED);
            assert_eq!(a.path, c.path, "{n}: index and scan must agree");
            let reps = if n >= 100_000 {
                3
            } else if n >= 10_000 {
                5
            } else {
                15
            };
            let t_lin = median_ms(reps, || {
                std::hint::black_box(plan_in(s, g, &b, &linear, &p, Toggles::IMPROVED));
            });
            let t_idx = median_ms(15, || {
                std::hint::black_box(plan_in(s, g, &b, &indexed, &p, Toggles::IMPROVED));
            });
            let t_build = median_ms(5, || {
                std::hint::black_box(ObstacleSet::with_index(&obs, p.rho0, true));
            });
            println!(
                "| {n} | {} | {t_lin:.3} | {t_idx:.3} | {:.1}x | {t_build:.2} |",
                a.metrics.steps,
                t_lin / t_idx
            );
            rows.push((n as f64, t_lin, t_idx));
        }
        std::fs::create_dir_all("results")?;
        let root = SVGBackend::new("results/scaling.svg", (640, 420)).into_drawing_area();
        root.fill(&WHITE)?;
        let ymax = rows.iter().map(|r| r.1.max(r.2)).fold(0.0, f64::max) * 2.0;
        let ymin = rows
            .iter()
            .map(|r| r.1.min(r.2))
            .fold(f64::INFINITY, f64::min)
            / 2.0;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Improved APF plan time vs obstacle count",
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d((5f64..2e5).log_scale(), (ymin..ymax).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("point obstacles")
            .y_desc("plan time (ms)")
            .draw()?;
        for (label, idx, color) in [
            ("linear scan", 1, RGBColor(230, 120, 0)),
            ("grid index", 2, RGBColor(0, 100, 230)),
        ] {
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .map(|r| (r.0, if idx == 1 { r.1 } else { r.2 }))
                .collect();
            chart
                .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3))
                });
            chart.draw_series(pts.iter().map(|&q| Circle::new(q, 4, color.filled())))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .border_style(BLACK)
            .draw()?;
        root.present()?;
        println!("\nwrote results/scaling.svg");
        Ok(())
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> Result<(), Box<dyn std::error::Error>> {
    native::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
