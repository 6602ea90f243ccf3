//! Criterion benchmarks: `make bench` (`cargo bench --bench planner`).
//!
//! - one `plan()` per scenario and planner (traditional, improved), one RRT per scenario;
//! - one resultant-force evaluation (S5, improved field);
//! - field sampling at 256 x 256 (S5, improved field);
//! - ours: the exact shortest path, lazy A* and the whole graph (40 and 400 clutter discs).
//!
//! Each benchmark also checks its answer (the outcome the scenario expects), so a speed-up
//! that breaks the planner does not go unnoticed.

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    native::benches();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::hint::black_box;
    use std::path::Path;

    use apf::field::{resultant_force, FieldKind};
    use apf::raster::sample_field;
    use apf::scenario::Expectation;
    use apf::spatial::ObstacleSet;
    use apf::{plan, rrt, Outcome, Scenario, Toggles};
    use criterion::{criterion_group, Criterion};
    use glam::DVec2;

    fn scenarios() -> Vec<(String, Scenario)> {
        apf::experiments::load_dir(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios"))
            .expect("scenarios load")
    }

    fn bench_plan(c: &mut Criterion) {
        let mut g = c.benchmark_group("plan");
        for (name, s) in scenarios() {
            for (label, t, want) in [
                ("traditional", Toggles::TRADITIONAL, s.expect.traditional),
                ("improved", Toggles::IMPROVED, s.expect.improved),
            ] {
                let r = plan(&s, t).unwrap();
                if let Some(w) = want {
                    assert_eq!(
                        r.outcome == Outcome::Reached,
                        w == Expectation::Reach,
                        "{name} {label}"
                    );
                }
                g.bench_function(format!("{name}/{label}"), |b| {
                    b.iter(|| plan(black_box(&s), t).unwrap())
                });
            }
        }
        g.finish();
    }

    fn bench_rrt(c: &mut Criterion) {
        let mut g = c.benchmark_group("rrt");
        for (name, s) in scenarios() {
            assert_eq!(
                rrt(&s, 0).unwrap().result.outcome,
                Outcome::Reached,
                "{name}"
            );
            g.bench_function(&name, |b| b.iter(|| rrt(black_box(&s), 0).unwrap()));
        }
        g.finish();
    }

    fn bench_field(c: &mut Criterion) {
        let s = scenarios()
            .into_iter()
            .find(|(n, _)| n == "s5_complex")
            .expect("S5")
            .1;
        let set = ObstacleSet::new(&s.obstacles, s.params.rho0);
        let q = DVec2::new(8.0, 9.0);
        assert!(resultant_force(q, s.goal, &set, &s.params, FieldKind::Improved).is_finite());
        c.bench_function("force/s5_improved", |b| {
            b.iter(|| resultant_force(black_box(q), s.goal, &set, &s.params, FieldKind::Improved))
        });
        c.bench_function("field/s5_256x256", |b| {
            b.iter(|| {
                sample_field(
                    &s.bounds_rect(),
                    256,
                    256,
                    s.goal,
                    &set,
                    &s.params,
                    FieldKind::Improved,
                )
                .unwrap()
            })
        });
        // The same grid into buffers kept between calls (what the wasm World does per frame):
        // fresh 4 MB buffers cost about as much as the sampling itself.
        let mut raster = apf::raster::Raster::new();
        c.bench_function("field/s5_256x256_reused", |b| {
            b.iter(|| {
                raster
                    .sample(
                        &s.bounds_rect(),
                        256,
                        256,
                        s.goal,
                        &s.obstacles,
                        &s.params,
                        FieldKind::Improved,
                        true,
                    )
                    .unwrap()
            })
        });
        // What the page paints per frame: potential only, reused buffers, then the colours.
        for side in [256usize, 512] {
            c.bench_function(&format!("heatmap/s5_{side}x{side}"), |b| {
                b.iter(|| {
                    raster
                        .sample(
                            &s.bounds_rect(),
                            side,
                            side,
                            s.goal,
                            &s.obstacles,
                            &s.params,
                            FieldKind::Improved,
                            false,
                        )
                        .unwrap();
                    black_box(raster.colorize())
                })
            });
        }
        let cloud = apf::random_field::clutter_scenario(
            &apf::random_field::ClutterSpec {
                size: 180.0,
                density: 0.03,
                ..Default::default()
            },
            1,
        );
        // A full pass over the cloud (fresh buffers), and a drag frame (one disc moved: only
        // its old and new cells are summed again).
        c.bench_function(
            &format!("heatmap/cloud{}_512x512_full", cloud.obstacles.len()),
            |b| {
                b.iter(|| {
                    let mut fresh = apf::raster::Raster::new();
                    fresh
                        .sample(
                            &cloud.bounds_rect(),
                            512,
                            512,
                            cloud.goal,
                            &cloud.obstacles,
                            &cloud.params,
                            FieldKind::Improved,
                            false,
                        )
                        .unwrap();
                    black_box(fresh.colorize())
                })
            },
        );
        let mut moving = cloud.obstacles.clone();
        let mut flip = 1.0;
        c.bench_function(
            &format!("heatmap/cloud{}_512x512_drag_frame", cloud.obstacles.len()),
            |b| {
                b.iter(|| {
                    flip = -flip;
                    moving[0].center.x += 0.01 * flip;
                    raster
                        .sample(
                            &cloud.bounds_rect(),
                            512,
                            512,
                            cloud.goal,
                            &moving,
                            &cloud.params,
                            FieldKind::Improved,
                            false,
                        )
                        .unwrap();
                    black_box(raster.colorize())
                })
            },
        );
    }

    /// Ours: the exact shortest path, lazy A* against the whole graph (which it must equal).
    fn bench_shortest(c: &mut Criterion) {
        use apf::planners::shortest::{shortest_in, shortest_in_eager};
        use apf::random_field::{clutter_scenario, ClutterSpec};
        let mut g = c.benchmark_group("shortest");
        g.sample_size(10);
        for n in [40usize, 400] {
            let spec = ClutterSpec {
                size: (n as f64 / 0.03).sqrt(),
                density: 0.03,
                ..ClutterSpec::default()
            };
            let s = clutter_scenario(&spec, 0);
            let b = s.bounds_rect();
            let lazy = shortest_in(s.start, s.goal, &b, &s.obstacles).map(|p| p.length);
            g.bench_function(format!("lazy/{n}"), |bch| {
                bch.iter(|| shortest_in(black_box(s.start), s.goal, &b, &s.obstacles))
            });
            if n <= 40 {
                let eager = shortest_in_eager(s.start, s.goal, &b, &s.obstacles).map(|p| p.length);
                assert_eq!(
                    lazy, eager,
                    "the lazy search finds the whole graph's length"
                );
                g.bench_function(format!("eager/{n}"), |bch| {
                    bch.iter(|| shortest_in_eager(black_box(s.start), s.goal, &b, &s.obstacles))
                });
            }
        }
        g.finish();
    }

    criterion_group!(benches, bench_plan, bench_rrt, bench_field, bench_shortest);
}
