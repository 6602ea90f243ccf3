//! `RESULTS.md` and `results/`: every experiment with its default settings, in one command
//! (`apf report`, or `make results`).
//!
//! `RESULTS.md` is prose written by hand around generated blocks
//! `<!-- generated:NAME -->` ... `<!-- /generated:NAME -->`; [`write`](fn@write) refreshes the blocks
//! and [`check`] tells whether the committed blocks still match what the code produces now
//! (planning-time cells are masked, as they differ from run to run).

use std::path::Path;

use super::figures::{bars_svg, heatmap_svg, line_svg, lines_svg, paths_svg};
use super::write_tables;
use super::{ablation, density, ours, robustness, sensitivity, short_name, steps, table2, vehicle};
use super::{RunOptions, Table};
use crate::params::Toggles;
use crate::scenario::Scenario;

/// Default settings of the report (the paper's).
#[derive(Debug, Clone)]
pub struct Settings {
    /// Ours: the BARN scenarios (`index.json`, `dwa.json`, the worlds); `None` skips them.
    pub barn_dir: Option<std::path::PathBuf>,
    /// Ours: the public maps and worlds (`../shared/benchmarks`: Moving AI, any-angle,
    /// Gazebo); `None` skips them.
    pub benchmarks_dir: Option<std::path::PathBuf>,
    /// Table 2 trials per method.
    pub trials: usize,
    /// Random fields.
    pub fields: usize,
    /// First random-field seed.
    pub seed: u64,
    /// Obstacle-position noise (m).
    pub sigma: f64,
    /// Noise draws.
    pub noise_trials: usize,
    /// Ours: cluttered scenes per density in the density sweep.
    pub clutter_fields: usize,
    /// Ours: the densities of the sweep (discs per square metre).
    pub densities: Vec<f64>,
    /// Ours: random fields per speed and per range in the vehicle sweeps.
    pub vehicle_fields: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            trials: 50,
            fields: 100,
            seed: 0,
            sigma: 0.3,
            noise_trials: 50,
            clutter_fields: 100,
            densities: density::DENSITIES.to_vec(),
            vehicle_fields: 100,
            // The BARN block needs the challenge's worlds (not part of the project): left as
            // it is in RESULTS.md when they are not here.
            barn_dir: Some(super::barn::default_dir()).filter(|d| super::barn::present(d)),
            benchmarks_dir: super::maps::default_dir(),
        }
    }
}

/// Tables and SVG figures `(file name, svg)`.
pub type Output = (Vec<Table>, Vec<(String, String)>);

/// Table 2 with its path figures.
pub fn table2_output(
    scenarios: &[(String, Scenario)],
    trials: usize,
    opts: RunOptions,
) -> Result<Output, String> {
    let (table, paths) = table2::run(scenarios, trials, opts);
    let mut figs = Vec::new();
    for sp in &paths {
        figs.push((format!("paths_{}.svg", sp.name), paths_svg(sp)?));
    }
    Ok((vec![table], figs))
}

/// Cluttered scenes in the ablation of our toggles.
pub const ABLATION_CLUTTER_FIELDS: usize = 40;

/// The ablation with a bar chart of path lengths per combination.
pub fn ablation_output(
    scenarios: &[(String, Scenario)],
    opts: RunOptions,
) -> Result<Output, String> {
    let (table, runs) = ablation::run(scenarios, opts);
    let ours_table = ours::run(scenarios, ABLATION_CLUTTER_FIELDS, opts);
    let groups: Vec<String> = scenarios.iter().map(|(n, _)| short_name(n)).collect();
    let mut series = Vec::new();
    for t in Toggles::all_combinations() {
        let values = scenarios
            .iter()
            .map(|(n, _)| {
                runs.iter()
                    .find(|(rn, rt, _)| rn == n && *rt == t)
                    .and_then(|(_, _, r)| r.metrics.success.then_some(r.metrics.length))
            })
            .collect();
        series.push((t.label(), values));
    }
    let svg = bars_svg(
        "Ablation: path length per toggle combination (x = failed)",
        "path length (m)",
        &groups,
        &series,
    )?;
    Ok((vec![table, ours_table], vec![("ablation.svg".into(), svg)]))
}

/// The step-size study with a bar chart of path lengths.
pub fn steps_output(scenarios: &[(String, Scenario)], opts: RunOptions) -> Result<Output, String> {
    let (table, runs) = steps::run(scenarios, opts);
    let groups: Vec<String> = scenarios.iter().map(|(n, _)| short_name(n)).collect();
    let series = steps::STRATEGIES
        .iter()
        .map(|(label, _, _)| {
            let values = scenarios
                .iter()
                .map(|(n, _)| {
                    runs.iter()
                        .find(|(rn, rl, _)| rn == n && rl == label)
                        .and_then(|(_, _, r)| r.metrics.success.then_some(r.metrics.length))
                })
                .collect();
            (label.to_string(), values)
        })
        .collect::<Vec<_>>();
    let svg = bars_svg(
        "Step-size study: path length (x = failed)",
        "path length (m)",
        &groups,
        &series,
    )?;
    Ok((vec![table], vec![("steps.svg".into(), svg)]))
}

/// The sensitivity study with the Fig. 10 heat map and the rho0 curve.
pub fn sensitivity_output(
    name: &str,
    scenario: &Scenario,
    opts: RunOptions,
) -> Result<Output, String> {
    let (tables, grid, sweep) = sensitivity::run(name, scenario, opts);
    let values: Vec<Option<f64>> = grid.iter().map(|p| p.length).collect();
    // grid is k_att-major; the heat map wants rows = k_att, columns = k_rep.
    let heat = heatmap_svg(
        &format!("Path length on {name} (improved APF)"),
        "k_rep",
        "k_att",
        &sensitivity::K_REP,
        &sensitivity::K_ATT,
        &values,
    )?;
    let line = line_svg(
        &format!("Path length vs rho0 on {name} (x = failed)"),
        "rho0 (m)",
        "path length (m)",
        &sweep.iter().map(|p| (p.rho0, p.length)).collect::<Vec<_>>(),
    )?;
    Ok((
        tables,
        vec![
            ("sensitivity_gains.svg".into(), heat),
            ("sensitivity_rho0.svg".into(), line),
        ],
    ))
}

/// The robustness study with a bar chart of success rates.
pub fn robustness_output(
    name: &str,
    scenario: &Scenario,
    s: &Settings,
    opts: RunOptions,
) -> Result<Output, String> {
    let (random, summary) = robustness::random_fields(s.fields, s.seed, opts);
    let noise = robustness::noise(name, scenario, s.sigma, s.noise_trials, s.seed, opts);
    let rates = robustness::PLANNERS
        .iter()
        .enumerate()
        .map(|(p, label)| {
            (
                label.to_string(),
                vec![Some(
                    100.0 * summary.successes[p] as f64 / summary.fields.max(1) as f64,
                )],
            )
        })
        .collect::<Vec<_>>();
    let svg = bars_svg(
        &format!("Success on {} random fields", s.fields),
        "success rate (%)",
        &["random fields".to_string()],
        &rates,
    )?;
    let (dens, cells) = density::run(&s.densities, s.clutter_fields, s.seed, opts);
    let mut success = Vec::new();
    let mut cdf = Vec::new();
    for p in crate::planners::Planner::STATIC {
        let mine: Vec<&density::Cellwise> = cells.iter().filter(|c| c.planner == p).collect();
        success.push((
            p.info().label.to_string(),
            mine.iter()
                .map(|c| {
                    (
                        c.density,
                        100.0 * c.successes as f64 / c.reachable.max(1) as f64,
                    )
                })
                .collect(),
        ));
        // Length-ratio distribution over every density, as an empirical CDF (capped at 3).
        let mut all: Vec<f64> = mine.iter().flat_map(|c| c.ratios.iter().copied()).collect();
        all.sort_by(f64::total_cmp);
        let n = all.len().max(1) as f64;
        cdf.push((
            p.info().label.to_string(),
            all.iter()
                .enumerate()
                .map(|(k, r)| (r.min(3.0), (k + 1) as f64 / n))
                .collect(),
        ));
    }
    let success_svg = lines_svg(
        "Ours: strict success vs clutter density",
        "discs per square metre",
        "success (% of reachable goals)",
        &success,
        (0.0, 105.0),
    )?;
    let cdf_svg = lines_svg(
        "Ours: length ratio of successful paths (all densities; ratio capped at 3)",
        "length ratio (path + gap) / shortest",
        "fraction of successes",
        &cdf,
        (0.0, 1.02),
    )?;
    Ok((
        vec![random, noise, dens],
        vec![
            ("robustness.svg".into(), svg),
            ("density_success.svg".into(), success_svg),
            ("density_ratio.svg".into(), cdf_svg),
        ],
    ))
}

/// Ours: the crowd sweep (circle crossing) with its figure.
pub fn crowd_output(
    cases: usize,
    seed: u64,
    humans: &[usize],
    opts: RunOptions,
) -> Result<Output, String> {
    let (table, series) = super::crowd::run(cases, seed, humans, opts)?;
    let svg = lines_svg(
        "Ours: circle crossing, strict success against crowd size (25 s limit)",
        "humans",
        "strict success (%)",
        &series,
        (0.0, 105.0),
    )?;
    Ok((vec![table], vec![("crowd.svg".into(), svg)]))
}

/// Ours: the looping keyframe worlds (DynaBARN style) with their figure.
pub fn looping_output(
    cases: usize,
    seed: u64,
    discs: &[usize],
    opts: RunOptions,
) -> Result<Output, String> {
    let (table, series) = super::looping::run(cases, seed, discs, opts)?;
    let svg = lines_svg(
        "Ours: looping worlds, strict success against disc count (60 s limit)",
        "discs",
        "strict success (%)",
        &series,
        (0.0, 105.0),
    )?;
    Ok((vec![table], vec![("looping.svg".into(), svg)]))
}

/// Ours: the vehicle sweeps (obstacle speed, sensing range) with their figures.
pub fn vehicle_output(
    fields: usize,
    seed: u64,
    speeds: &[f64],
    ranges: &[f64],
    opts: RunOptions,
) -> Result<Output, String> {
    let (speed, speed_cells) = vehicle::speed(fields, seed, speeds, opts);
    let (sense, sense_cells) = vehicle::sensing(fields, seed, ranges, opts);
    let series = |cells: &[vehicle::Cellwise],
                  planners: &[crate::planners::Planner],
                  x: &dyn Fn(f64) -> f64| {
        planners
            .iter()
            .map(|p| {
                (
                    p.info().label.to_string(),
                    cells
                        .iter()
                        .filter(|c| c.planner == *p)
                        .map(|c| (x(c.x), 100.0 * c.successes as f64 / c.fields.max(1) as f64))
                        .collect(),
                )
            })
            .collect::<Vec<_>>()
    };
    let speed_svg = lines_svg(
        "Ours: strict success against obstacle speed (vehicle 1 m/s)",
        "obstacle speed (m/s)",
        "strict success (%)",
        &series(&speed_cells, &vehicle::SPEED_PLANNERS, &|x| x),
        (0.0, 105.0),
    )?;
    // Unlimited range is drawn at twice the largest finite one.
    let top = ranges
        .iter()
        .copied()
        .filter(|r| r.is_finite())
        .fold(1.0, f64::max);
    let sense_svg = lines_svg(
        "Ours: strict success against sensing range (rightmost point: unlimited)",
        "sensor range (m)",
        "strict success (%)",
        &series(&sense_cells, &vehicle::RANGE_PLANNERS, &|x| {
            if x.is_finite() {
                x
            } else {
                2.0 * top
            }
        }),
        (0.0, 105.0),
    )?;
    Ok((
        vec![speed, sense],
        vec![
            ("vehicle_speed.svg".into(), speed_svg),
            ("vehicle_sensing.svg".into(), sense_svg),
        ],
    ))
}

/// Write tables and figures of `out` into `dir`.
pub fn save(dir: &Path, out: &Output) -> Result<(), String> {
    write_tables(dir, &out.0).map_err(|e| format!("{}: {e}", dir.display()))?;
    for (name, svg) in &out.1 {
        std::fs::write(dir.join(name), svg)
            .map_err(|e| format!("{}: {e}", dir.join(name).display()))?;
    }
    Ok(())
}

/// Every experiment with `settings`, on the scenarios and the sensitivity/noise scenario.
pub fn all(
    scenarios: &[(String, Scenario)],
    focus: &(String, Scenario),
    settings: &Settings,
    opts: RunOptions,
) -> Result<Vec<(&'static str, Output)>, String> {
    let name = short_name(&focus.0);
    let mut out = vec![
        ("table2", table2_output(scenarios, settings.trials, opts)?),
        ("ablation", ablation_output(scenarios, opts)?),
        ("steps", steps_output(scenarios, opts)?),
        ("sensitivity", sensitivity_output(&name, &focus.1, opts)?),
        (
            "robustness",
            robustness_output(&name, &focus.1, settings, opts)?,
        ),
        (
            "vehicle",
            vehicle_output(
                settings.vehicle_fields,
                settings.seed,
                &vehicle::SPEEDS,
                &vehicle::RANGES,
                opts,
            )?,
        ),
        (
            "crowd",
            crowd_output(100, settings.seed, &super::crowd::HUMANS, opts)?,
        ),
        (
            "looping",
            looping_output(100, settings.seed, &super::looping::DISCS, opts)?,
        ),
    ];
    if let Some(dir) = &settings.barn_dir {
        let worlds = super::barn::load(dir, None)?;
        let (table, _) = super::barn::run(&worlds, dir, super::barn::ROBOT_SPEED, opts)?;
        out.push(("barn", (vec![table], Vec::new())));
    }
    if let Some(dir) = &settings.benchmarks_dir {
        out.push(("maps", super::maps::output(dir)?));
    }
    Ok(out)
}

fn blocks(outputs: &[(&'static str, Output)], mask: bool) -> Vec<(String, String)> {
    outputs
        .iter()
        .flat_map(|(_, (tables, _))| tables.iter())
        .map(|t| (t.name.clone(), t.markdown(mask)))
        .collect()
}

/// Replace the generated blocks of `text` with `blocks`; errors when a block is missing.
pub fn fill(text: &str, blocks: &[(String, String)]) -> Result<String, String> {
    let mut out = text.to_string();
    for (name, body) in blocks {
        let open = format!("<!-- generated:{name} -->");
        let close = format!("<!-- /generated:{name} -->");
        let a = out
            .find(&open)
            .ok_or_else(|| format!("RESULTS.md has no `{open}` block"))?;
        let b = out[a..]
            .find(&close)
            .ok_or_else(|| format!("RESULTS.md has no `{close}`"))?
            + a;
        out = format!("{}{open}\n{body}{}", &out[..a], &out[b..]);
    }
    Ok(out)
}

/// Mask timing cells of every generated block of `text` (columns titled "...time...").
#[must_use]
pub fn mask_times(text: &str) -> String {
    let mut out = Vec::new();
    let mut time_cols: Vec<usize> = Vec::new();
    for line in text.lines() {
        if line.starts_with('|') {
            let cells: Vec<&str> = line.trim_matches('|').split('|').collect();
            if cells.iter().any(|c| c.to_lowercase().contains("time")) {
                time_cols = cells
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| c.to_lowercase().contains("time"))
                    .map(|(i, _)| i)
                    .collect();
                out.push(line.to_string());
                continue;
            }
            let masked: Vec<String> = cells
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    if time_cols.contains(&i) && !c.contains("---") && c.trim() != "—" {
                        " ~ ".to_string()
                    } else {
                        c.to_string()
                    }
                })
                .collect();
            out.push(format!("|{}|", masked.join("|")));
        } else {
            time_cols.clear();
            out.push(line.to_string());
        }
    }
    out.join("\n")
}

/// Regenerate `results_md` and the files in `out_dir`.
pub fn write(
    outputs: &[(&'static str, Output)],
    results_md: &Path,
    out_dir: &Path,
) -> Result<(), String> {
    for (_, o) in outputs {
        save(out_dir, o)?;
    }
    let text = std::fs::read_to_string(results_md)
        .map_err(|e| format!("{}: {e}", results_md.display()))?;
    let filled = fill(&text, &blocks(outputs, false))?;
    std::fs::write(results_md, filled).map_err(|e| format!("{}: {e}", results_md.display()))
}

/// Whether `results_md`'s generated blocks match `outputs` (timings masked): `Ok(None)` when
/// they do, `Ok(Some(hint))` when it is out of date (the hint names the first line that
/// differs), `Err` when it cannot be read or filled.
pub fn check(
    outputs: &[(&'static str, Output)],
    results_md: &Path,
) -> Result<Option<String>, String> {
    let text = std::fs::read_to_string(results_md)
        .map_err(|e| format!("{}: {e}", results_md.display()))?;
    let want = mask_times(&fill(&text, &blocks(outputs, false))?);
    let have = mask_times(&text);
    if want == have {
        return Ok(None);
    }
    let first = want
        .lines()
        .zip(have.lines())
        .find(|(a, b)| a != b)
        .map(|(a, b)| format!("\n  now:       {a}\n  committed: {b}"))
        .unwrap_or_default();
    Ok(Some(format!(
        "{} is out of date; regenerate it with `make results`{first}",
        results_md.display()
    )))
}
