//! The `apf` command line (native only).
//!
//! - `apf plan FILE`: one planning run, JSON or text on stdout.
//! - `apf check FILE...`: validate scenario files, every problem reported.
//! - `apf import FILE.world`: ours, a Gazebo/SDF world (a BARN world) as a scenario.
//! - `apf table | ablation | steps | sensitivity | robustness`: the paper's experiments
//!   (`--format markdown|csv|json`, `--out DIR` for table files and SVG figures).
//! - `apf report`: every experiment, refreshing `RESULTS.md` and `results/`.
//!
//! Exit codes: 0 goal reached (or every file valid), 1 planning ran but did not reach the goal,
//! 2 bad input or usage (message on stderr; for `check`, each problem on stderr).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use crate::error::Error;
use crate::params::Improvements;
use crate::planners::apf::{Event, PlanResult};
use crate::planners::{Context, Planner};
use crate::scenario::Scenario;

#[derive(Parser, Debug)]
#[command(
    name = "apf",
    version,
    about = "Improved Artificial Potential Field planner: plan, check and reproduce the paper's experiments"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// `--planner`'s help, from the registry ([`crate::planners::PLANNERS`]).
fn planner_help() -> String {
    let names: Vec<&str> = crate::planners::PLANNERS.iter().map(|p| p.name).collect();
    format!("Planner to run: {}", names.join(", "))
}

/// `--improvements`' help, from the toggle registry ([`crate::params::TOGGLE_INFO`]).
fn toggles_help() -> String {
    let of = |ours: bool| {
        crate::params::TOGGLE_INFO
            .iter()
            .filter(|t| t.ours == ours)
            .map(|t| t.name)
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "APF toggles to switch on, overriding --planner's preset: any of {} (the paper's), {} (ours), a preset (all, robust, guided), or none",
        of(false),
        of(true)
    )
}

fn parse_planner(text: &str) -> Result<Planner, String> {
    Planner::from_name(text).map_err(|e| e.to_string())
}

/// Output format of `plan`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlanFormat {
    /// The JSON result contract.
    Json,
    /// A human-readable summary.
    Text,
}

/// Output format of the experiment subcommands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TableFormat {
    /// Markdown tables.
    Markdown,
    /// CSV with a header row.
    Csv,
    /// JSON rows.
    Json,
}

/// Options every experiment takes.
#[derive(clap::Args, Debug, Clone)]
struct ExperimentArgs {
    /// Table format on stdout.
    #[arg(long, value_enum, default_value = "markdown")]
    format: TableFormat,
    /// Also write <table>.md/.csv/.json and SVG figures into this folder.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Worker threads (1 = serial; default: all cores). Results do not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Plan one path on a scenario file and print the result.
    Plan {
        /// Scenario JSON file (the format of scenarios/*.json).
        file: PathBuf,
        #[arg(long, default_value = "improved", value_parser = parse_planner, help = planner_help())]
        planner: Planner,
        #[arg(long, help = toggles_help())]
        improvements: Option<String>,
        /// Override a parameter, e.g. --param k_rep=100 (repeatable; applied after the file's
        /// and the vehicle's, all together).
        #[arg(long = "param", value_name = "NAME=VALUE")]
        params: Vec<String>,
        /// Ours: a vehicle preset applied before the --param overrides: `jackal` (the BARN
        /// challenge's robot and laser; README, "The Jackal").
        #[arg(long)]
        vehicle: Option<String>,
        /// RRT seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Output format.
        #[arg(long, value_enum, default_value = "json")]
        format: PlanFormat,
    },
    /// Sample the potential (and force) of a scenario on a grid, as the page's heat map
    /// does (cell centres, row 0 at the top): JSON `{nx, ny, bounds, field, target, potential,
    /// force}` or CSV rows `i,j,x,y,potential,fx,fy`.
    Field {
        /// Scenario JSON file.
        file: PathBuf,
        /// Columns.
        #[arg(long, default_value_t = 64)]
        nx: usize,
        /// Rows.
        #[arg(long, default_value_t = 64)]
        ny: usize,
        /// traditional (Eq. 3), improved (Eq. 5) or bounded (ours).
        #[arg(long, default_value = "improved")]
        field: String,
        /// Attract toward this point instead of the goal, e.g. --target 10,4 (--target=-1,2
        /// for a negative first coordinate).
        #[arg(long, value_delimiter = ',')]
        target: Option<Vec<f64>>,
        /// Override a parameter, e.g. --param rho0=2 (repeatable).
        #[arg(long = "param", value_name = "NAME=VALUE")]
        params: Vec<String>,
        /// Output format: json or csv.
        #[arg(long, default_value = "json")]
        format: String,
    },
    /// Ours: the BARN benchmark: success, collision, timeout and the challenge's score per
    /// planner on the test set (50 worlds), the training set (250) and all 300, beside the
    /// challenge's published DWA runs.
    Barn {
        /// Folder of the BARN scenarios (with index.json and dwa.json); default
        /// $APF_BENCHMARKS/barn/scenarios, else ../shared/benchmarks/barn/scenarios.
        #[arg(long)]
        dir: Option<PathBuf>,
        /// Only the first N worlds of the index (a quick look).
        #[arg(long)]
        worlds: Option<usize>,
        /// Travel speed (m/s) for the travel time and the score (default: 0.5, the top speed
        /// of the challenge's DWA configuration; not with --vehicle, whose own speed counts).
        #[arg(long)]
        robot_speed: Option<f64>,
        /// Ours: run the planners through a vehicle's own laser instead of telling them the
        /// cylinders: `jackal` (the challenge's robot, laser and limits; table barn_jackal).
        #[arg(long)]
        vehicle: Option<String>,
        /// With --vehicle: laser noise seeds per world and planner (0 to N-1).
        #[arg(long, default_value_t = 10)]
        seeds: u64,
        /// With --vehicle: the planners, comma-separated (default
        /// traditional,improved,robust,guided: those that can run through a laser).
        #[arg(long, value_delimiter = ',')]
        planners: Vec<String>,
        /// With --vehicle: set a parameter after the preset, e.g. --param lidar_noise=0.01
        /// (repeatable, all together).
        #[arg(long = "param", value_name = "NAME=VALUE")]
        params: Vec<String>,
        /// Also refresh the `barn` block of this RESULTS.md.
        #[arg(long, value_name = "FILE")]
        results_md: Option<PathBuf>,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Ours: the cases of a Moving AI scenario file (.scen) on its map: each planner's success
    /// and length beside the file's optimal 8-connected length (exit 1 if `shortest` is ever
    /// longer than it)
    Movingai {
        /// The Moving AI .map file.
        map: PathBuf,
        /// Its .scen file.
        scen: PathBuf,
        /// How many cases, from the first.
        #[arg(long, default_value_t = 20)]
        first: usize,
        /// Planners to run, comma-separated (shortest always runs: it is the comparison).
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "traditional,improved,rrt,robust,guided,shortest"
        )]
        planners: Vec<String>,
        /// Output: a text table or JSON rows.
        #[arg(long, default_value = "text")]
        format: String,
    },
    /// Ours: a Gazebo/SDF world file (e.g. a BARN world), a Moving AI `.map` or a ROS map
    /// (`.yaml` + PGM/PNG) as a scenario on stdout; what could not be expressed is listed on
    /// stderr.
    Import {
        /// The .world (SDF) file.
        file: PathBuf,
        #[command(flatten)]
        args: ImportArgs,
    },
    /// Validate scenario files and report every problem found.
    Check {
        /// Scenario JSON files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Table 2: traditional APF, improved APF and RRT on every scenario.
    Table {
        /// Folder of scenario files.
        #[arg(long, default_value = "scenarios")]
        scenarios: PathBuf,
        /// Runs per method (RRT seeds 0..trials).
        #[arg(long, default_value_t = 50)]
        trials: usize,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// All eight toggle combinations on every scenario.
    Ablation {
        /// Folder of scenario files.
        #[arg(long, default_value = "scenarios")]
        scenarios: PathBuf,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Adaptive step vs fixed 0.1 m vs fixed 0.5 m on every scenario.
    Steps {
        /// Folder of scenario files.
        #[arg(long, default_value = "scenarios")]
        scenarios: PathBuf,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// k_att x k_rep grid and rho0 sweep (section 4.6).
    Sensitivity {
        /// Scenario to vary (the paper uses S5).
        #[arg(long, default_value = "scenarios/s5_complex.json")]
        scenario: PathBuf,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Random obstacle fields and Gaussian obstacle noise (section 4.7).
    Robustness {
        /// Number of random fields.
        #[arg(long, default_value_t = 100)]
        fields: usize,
        /// First seed (field i uses seed + i; noise draw t uses seed + t).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Standard deviation of the obstacle-position noise (m).
        #[arg(long, default_value_t = 0.3)]
        sigma: f64,
        /// Number of noisy draws.
        #[arg(long, default_value_t = 50)]
        noise_trials: usize,
        /// Scenario for the noise test (the paper uses S5).
        #[arg(long, default_value = "scenarios/s5_complex.json")]
        scenario: PathBuf,
        /// Ours: cluttered 30 x 30 m scenes per density in the density sweep.
        #[arg(long, default_value_t = 100)]
        clutter_fields: usize,
        /// Ours: densities of the sweep, discs per square metre, comma-separated.
        #[arg(long, default_value = "0.015,0.03,0.045", value_delimiter = ',')]
        densities: Vec<f64>,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Ours: success and clearance against obstacle speed and against sensing range
    /// (seeded random fields of section 4.7)
    Vehicle {
        /// Random fields per speed and per range.
        #[arg(long, default_value_t = 100)]
        fields: usize,
        /// First seed (field i uses seed + i).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Obstacle speeds (m/s), comma-separated.
        #[arg(long, default_value = "0,0.25,0.5,1,1.5", value_delimiter = ',')]
        speeds: Vec<f64>,
        /// Sensor ranges (m), comma-separated; `inf` = unlimited.
        #[arg(long, default_value = "1,2,4,8,inf", value_delimiter = ',')]
        ranges: Vec<f64>,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Ours: circle crossing in the style of CrowdNav (N non-reactive humans, 25 s limit):
    /// strict success, collisions, timeouts and arrival time per planner
    Crowd {
        /// Seeded cases per crowd size.
        #[arg(long, default_value_t = 100)]
        cases: usize,
        /// First seed (case i uses seed + i).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Crowd sizes, comma-separated.
        #[arg(long, default_value = "5,10,20", value_delimiter = ',')]
        humans: Vec<usize>,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Ours: looping keyframe worlds in the style of DynaBARN (N discs of 0.5 m at 0.5-2 m/s,
    /// 20 x 20 m, 60 s limit): strict success, collisions, timeouts, arrival per planner
    Looping {
        /// Seeded cases per disc count.
        #[arg(long, default_value_t = 100)]
        cases: usize,
        /// First seed (case i uses seed + i).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Disc counts, comma-separated.
        #[arg(long, default_value = "5,10,15", value_delimiter = ',')]
        discs: Vec<usize>,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Ours: crowds that avoid each other (ORCA), in the style of CrowdNav++'s circle crossing
    /// (12 m arena, 5 m sensor, 50 s): every planner told and through the laser (table crowdnav)
    Crowdnav {
        /// Seeded episodes per crowd size.
        #[arg(long, default_value_t = 500)]
        episodes: usize,
        /// First seed (episode i uses seed + i; the planners were tuned on 1000-1499).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Crowd sizes, comma-separated.
        #[arg(long, default_value = "5,10,20", value_delimiter = ',')]
        humans: Vec<usize>,
        /// The laser's range noise (m, one standard deviation).
        #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
        noise: f64,
        /// Planners run told, comma-separated (default
        /// traditional,improved,rrt,spacetime,robust,guided; "none" for none).
        #[arg(long, value_delimiter = ',')]
        told: Vec<String>,
        /// Planners run through the laser, comma-separated (default
        /// traditional,improved,robust,guided; "none" for none).
        #[arg(long, value_delimiter = ',')]
        seen: Vec<String>,
        /// Also refresh the `crowdnav` block of this RESULTS.md.
        #[arg(long, value_name = "FILE")]
        results_md: Option<PathBuf>,
        /// Instead of running, write each episode as a scenario file
        /// DIR/crowdnav_<humans>_<seed>.json (for `apf plan` and the page's Import).
        #[arg(long, value_name = "DIR")]
        export: Option<PathBuf>,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Ours: the 60 DynaBARN worlds (the challenge's 300-359) through a vehicle's own laser
    /// and told, side by side (table dynabarn_<vehicle>)
    Dynabarn {
        /// The DynaBARN worlds file; default
        /// $APF_BENCHMARKS/dynabarn/dynabarn_60_worlds.json, else
        /// ../shared/benchmarks/dynabarn/dynabarn_60_worlds.json.
        #[arg(long)]
        file: Option<PathBuf>,
        /// Only the first N worlds of the file (a quick look).
        #[arg(long)]
        worlds: Option<usize>,
        /// The vehicle preset.
        #[arg(long, default_value = "jackal")]
        vehicle: String,
        /// Laser noise seeds per world and planner (0 to N-1).
        #[arg(long, default_value_t = 10)]
        seeds: u64,
        /// The planners, comma-separated (default traditional,improved,robust,guided).
        #[arg(long, value_delimiter = ',')]
        planners: Vec<String>,
        /// Set a parameter after the preset, e.g. --param lidar_noise=0.01 (repeatable, all
        /// together).
        #[arg(long = "param", value_name = "NAME=VALUE")]
        params: Vec<String>,
        /// Also refresh the `dynabarn_<vehicle>` block of this RESULTS.md.
        #[arg(long, value_name = "FILE")]
        results_md: Option<PathBuf>,
        /// Instead of running, write each world as a scenario file DIR/dynabarn_<index>.json
        /// (for `apf plan` and the page's Import); the preset is not applied.
        #[arg(long, value_name = "DIR")]
        export: Option<PathBuf>,
        #[command(flatten)]
        common: ExperimentArgs,
    },
    /// Run every experiment with the paper's settings; refresh RESULTS.md and results/.
    Report {
        /// Folder of scenario files.
        #[arg(long, default_value = "scenarios")]
        scenarios: PathBuf,
        /// Scenario for sensitivity and noise.
        #[arg(long, default_value = "scenarios/s5_complex.json")]
        focus: PathBuf,
        /// Where tables and figures go.
        #[arg(long, default_value = "results")]
        out: PathBuf,
        /// The results document whose generated blocks are refreshed.
        #[arg(long, default_value = "RESULTS.md")]
        results_md: PathBuf,
        /// Only check that RESULTS.md is up to date (exit 1 if not).
        #[arg(long)]
        check: bool,
        /// Worker threads.
        #[arg(long)]
        jobs: Option<usize>,
    },
}

fn run_opts(jobs: Option<usize>) -> Result<crate::experiments::RunOptions, String> {
    let mut o = crate::experiments::RunOptions::default();
    if let Some(j) = jobs {
        if j == 0 || j > 1024 {
            return Err(format!("--jobs must be between 1 and 1024, got {j}"));
        }
        o.jobs = j;
    }
    Ok(o)
}

fn load_named(path: &Path) -> Result<(String, Scenario), String> {
    let s = load_scenario(path)?;
    let stem = path
        .file_stem()
        .unwrap_or_default()
        .to_string_lossy()
        .to_string();
    Ok((stem, s))
}

/// Refresh the block of `table` in the RESULTS.md at `md` (`--results-md`).
fn refresh_results_md(md: &Path, table: &crate::experiments::Table) -> Result<(), String> {
    use crate::experiments::report;
    let text = std::fs::read_to_string(md).map_err(|e| format!("{}: {e}", md.display()))?;
    let filled = report::fill(&text, &[(table.name.clone(), table.markdown(false))])?;
    std::fs::write(md, filled).map_err(|e| format!("{}: {e}", md.display()))
}

fn emit(common: &ExperimentArgs, out: crate::experiments::report::Output) -> Result<(), String> {
    use crate::experiments::{render, Format};
    let format = match common.format {
        TableFormat::Markdown => Format::Markdown,
        TableFormat::Csv => Format::Csv,
        TableFormat::Json => Format::Json,
    };
    if let Some(dir) = &common.out {
        crate::experiments::report::save(dir, &out)?;
    }
    println!("{}", render(&out.0, format).trim_end());
    Ok(())
}

fn run_experiment(command: Command) -> Result<(), String> {
    use crate::experiments::{load_dir, report, short_name};
    match command {
        Command::Table {
            scenarios,
            trials,
            common,
        } => {
            if trials == 0 || trials > 100_000 {
                return Err(format!(
                    "--trials must be between 1 and 100000, got {trials}"
                ));
            }
            let list = load_dir(&scenarios)?;
            emit(
                &common,
                report::table2_output(&list, trials, run_opts(common.jobs)?)?,
            )
        }
        Command::Ablation { scenarios, common } => {
            let list = load_dir(&scenarios)?;
            emit(
                &common,
                report::ablation_output(&list, run_opts(common.jobs)?)?,
            )
        }
        Command::Steps { scenarios, common } => {
            let list = load_dir(&scenarios)?;
            emit(
                &common,
                report::steps_output(&list, run_opts(common.jobs)?)?,
            )
        }
        Command::Sensitivity { scenario, common } => {
            let (stem, s) = load_named(&scenario)?;
            emit(
                &common,
                report::sensitivity_output(&short_name(&stem), &s, run_opts(common.jobs)?)?,
            )
        }
        Command::Robustness {
            fields,
            seed,
            sigma,
            noise_trials,
            scenario,
            clutter_fields,
            densities,
            common,
        } => {
            if clutter_fields == 0 || clutter_fields > 100_000 {
                return Err(format!(
                    "--clutter-fields must be between 1 and 100000, got {clutter_fields}"
                ));
            }
            if densities.is_empty()
                || densities.len() > 50
                || densities
                    .iter()
                    .any(|d| !(d.is_finite() && *d > 0.0 && *d <= 1.0))
            {
                return Err(format!(
                    "--densities must be 1 to 50 numbers in (0, 1] discs per square metre, got {densities:?}"
                ));
            }
            if fields == 0 || fields > 100_000 {
                return Err(format!(
                    "--fields must be between 1 and 100000, got {fields}"
                ));
            }
            if !(0.0..=100.0).contains(&sigma) {
                return Err(format!("--sigma must be in [0, 100] m, got {sigma}"));
            }
            if noise_trials == 0 || noise_trials > 100_000 {
                return Err(format!(
                    "--noise-trials must be between 1 and 100000, got {noise_trials}"
                ));
            }
            let (stem, s) = load_named(&scenario)?;
            let settings = report::Settings {
                fields,
                seed,
                sigma,
                noise_trials,
                clutter_fields,
                densities,
                ..report::Settings::default()
            };
            emit(
                &common,
                report::robustness_output(
                    &short_name(&stem),
                    &s,
                    &settings,
                    run_opts(common.jobs)?,
                )?,
            )
        }
        Command::Vehicle {
            fields,
            seed,
            speeds,
            ranges,
            common,
        } => {
            if fields == 0 || fields > 100_000 {
                return Err(format!(
                    "--fields must be between 1 and 100000, got {fields}"
                ));
            }
            if speeds.is_empty()
                || speeds.len() > 50
                || speeds.iter().any(|v| {
                    !(v.is_finite() && (0.0..=crate::params::limits::MAX_SPEED).contains(v))
                })
            {
                return Err(format!(
                    "--speeds must be 1 to 50 finite speeds in [0, 1e4] m/s, got {speeds:?}"
                ));
            }
            if ranges.is_empty()
                || ranges.len() > 50
                || ranges.iter().any(|r| r.is_nan() || *r <= 0.0)
            {
                return Err(format!(
                    "--ranges must be 1 to 50 ranges > 0 m (inf = unlimited), got {ranges:?}"
                ));
            }
            emit(
                &common,
                report::vehicle_output(fields, seed, &speeds, &ranges, run_opts(common.jobs)?)?,
            )
        }
        Command::Crowd {
            cases,
            seed,
            humans,
            common,
        } => {
            if cases == 0 || cases > 100_000 {
                return Err(format!("--cases must be between 1 and 100000, got {cases}"));
            }
            if humans.is_empty() || humans.len() > 20 || humans.iter().any(|n| *n == 0 || *n > 60) {
                return Err(format!(
                    "--humans must be 1 to 20 crowd sizes between 1 and 60 (the 4 m circle holds no more), got {humans:?}"
                ));
            }
            emit(
                &common,
                report::crowd_output(cases, seed, &humans, run_opts(common.jobs)?)?,
            )
        }
        Command::Looping {
            cases,
            seed,
            discs,
            common,
        } => {
            if cases == 0 || cases > 100_000 {
                return Err(format!("--cases must be between 1 and 100000, got {cases}"));
            }
            if discs.is_empty() || discs.len() > 20 || discs.iter().any(|n| *n == 0 || *n > 100) {
                return Err(format!(
                    "--discs must be 1 to 20 disc counts between 1 and 100, got {discs:?}"
                ));
            }
            emit(
                &common,
                report::looping_output(cases, seed, &discs, run_opts(common.jobs)?)?,
            )
        }
        Command::Report {
            scenarios,
            focus,
            out,
            results_md,
            check,
            jobs,
        } => {
            let list = load_dir(&scenarios)?;
            let focus = load_named(&focus)?;
            let settings = report::Settings::default();
            if settings.barn_dir.is_none() {
                eprintln!(
                    "note: the BARN worlds are not at {} (set APF_BENCHMARKS): the barn block of {} is left as it is",
                    crate::experiments::barn::default_dir().display(),
                    results_md.display()
                );
            }
            let outputs = report::all(&list, &focus, &settings, run_opts(jobs)?)?;
            if check {
                report::check(&outputs, &results_md)?;
                println!("{} is up to date", results_md.display());
            } else {
                report::write(&outputs, &results_md, &out)?;
                println!("refreshed {} and {}/", results_md.display(), out.display());
            }
            Ok(())
        }
        Command::Barn {
            dir,
            worlds,
            robot_speed,
            vehicle,
            seeds,
            planners,
            params,
            results_md,
            common,
        } => {
            if vehicle.is_none() && (!planners.is_empty() || !params.is_empty()) {
                return Err(
                    "--planners and --param go with --vehicle (the told run keeps the paper's settings)"
                        .into(),
                );
            }
            if vehicle.is_some() && robot_speed.is_some() {
                return Err(
                    "--robot-speed does not go with --vehicle: the vehicle drives at its own speed"
                        .into(),
                );
            }
            let robot_speed = robot_speed.unwrap_or(crate::experiments::barn::ROBOT_SPEED);
            if !(robot_speed.is_finite() && robot_speed > 0.0) {
                return Err(format!("--robot-speed must be > 0 m/s, got {robot_speed}"));
            }
            let run = match &vehicle {
                Some(v) => {
                    // A bad preset, seed count, planner or parameter fails before the worlds
                    // are read.
                    Some(vehicle_run(v, seeds, &planners, &params)?)
                }
                None => None,
            };
            let dir = dir.unwrap_or_else(crate::experiments::barn::default_dir);
            let list = crate::experiments::barn::load(&dir, worlds)?;
            let (table, _) = match &run {
                Some(run) => {
                    let (t, trials) = crate::experiments::barn::run_vehicle(
                        &list,
                        &dir,
                        run,
                        run_opts(common.jobs)?,
                    )?;
                    (t, trials.len())
                }
                None => {
                    let (t, trials) = crate::experiments::barn::run(
                        &list,
                        &dir,
                        robot_speed,
                        run_opts(common.jobs)?,
                    )?;
                    (t, trials.len())
                }
            };
            if let Some(md) = results_md {
                refresh_results_md(&md, &table)?;
            }
            emit(&common, (vec![table], Vec::new()))
        }
        Command::Crowdnav {
            episodes,
            seed,
            humans,
            noise,
            told,
            seen,
            results_md,
            export,
            common,
        } => {
            use crate::experiments::crowdnav;
            if episodes == 0 || episodes > 100_000 {
                return Err(format!(
                    "--episodes must be between 1 and 100000, got {episodes}"
                ));
            }
            if humans.is_empty() || humans.len() > 20 || humans.iter().any(|n| *n == 0 || *n > 60) {
                return Err(format!(
                    "--humans must be 1 to 20 crowd sizes between 1 and 60 (the circle holds no more), got {humans:?}"
                ));
            }
            if !(noise.is_finite() && (0.0..=1.0).contains(&noise)) {
                return Err(format!(
                    "--noise must be a range noise between 0 and 1 m, got {noise}"
                ));
            }
            let planners =
                |names: &[String], default: &[Planner]| -> Result<Vec<Planner>, String> {
                    match names {
                        [] => Ok(default.to_vec()),
                        [one] if one.trim() == "none" => Ok(Vec::new()),
                        _ => names.iter().map(|p| parse_planner(p.trim())).collect(),
                    }
                };
            let setup = crowdnav::Setup {
                humans,
                episodes,
                seed,
                noise,
                told: planners(&told, &crowdnav::TOLD)?,
                seen: planners(&seen, &crowdnav::SEEN)?,
            };
            if let Some(p) = setup.seen.iter().find(|p| !crowdnav::SEEN.contains(p)) {
                return Err(format!(
                    "--seen: {} cannot run through the laser (it plans over a known world); use one of traditional, improved, robust, guided",
                    p.info().name
                ));
            }
            if let Some(dir) = export {
                std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                let mut count = 0;
                for &n in &setup.humans {
                    for i in 0..episodes as u64 {
                        let path = dir.join(format!("crowdnav_{n}_{}.json", seed + i));
                        std::fs::write(&path, crowdnav::episode(n, seed + i).to_json())
                            .map_err(|e| format!("{}: {e}", path.display()))?;
                        count += 1;
                    }
                }
                eprintln!("wrote {count} scenario files to {}", dir.display());
                return Ok(());
            }
            let (table, _) = crowdnav::run(&setup, run_opts(common.jobs)?)?;
            if let Some(md) = results_md {
                refresh_results_md(&md, &table)?;
            }
            emit(&common, (vec![table], Vec::new()))
        }
        Command::Dynabarn {
            file,
            worlds,
            vehicle,
            seeds,
            planners,
            params,
            results_md,
            export,
            common,
        } => {
            use crate::experiments::dynabarn;
            // A bad preset, seed count, planner or parameter fails before the worlds are read.
            let run = vehicle_run(&vehicle, seeds, &planners, &params)?;
            let file = file.unwrap_or_else(dynabarn::default_file);
            let list = dynabarn::load(&file, worlds)?;
            if let Some(dir) = export {
                std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                for w in &list {
                    let path = dir.join(format!("dynabarn_{}.json", w.index));
                    std::fs::write(&path, w.scenario.to_json())
                        .map_err(|e| format!("{}: {e}", path.display()))?;
                }
                eprintln!("wrote {} scenario files to {}", list.len(), dir.display());
                return Ok(());
            }
            let (table, _) = dynabarn::run(&list, &run, run_opts(common.jobs)?)?;
            if let Some(md) = results_md {
                refresh_results_md(&md, &table)?;
            }
            emit(&common, (vec![table], Vec::new()))
        }
        Command::Plan { .. }
        | Command::Check { .. }
        | Command::Field { .. }
        | Command::Import { .. }
        | Command::Movingai { .. } => Ok(()),
    }
}

/// The run through a vehicle's laser that `--vehicle`, `--seeds`, `--planners` and `--param`
/// describe, every part checked (the preset, the seed count, each planner, the overrides
/// after the preset, all together).
fn vehicle_run(
    vehicle: &str,
    seeds: u64,
    planners: &[String],
    params: &[String],
) -> Result<crate::experiments::barn::VehicleRun, String> {
    let mut check = crate::params::Params::default();
    crate::vehicle::apply_preset(vehicle, &mut check)?;
    if seeds == 0 {
        return Err("--seeds must be at least 1".into());
    }
    let mut run = crate::experiments::barn::VehicleRun::new(vehicle, seeds);
    if !planners.is_empty() {
        run.planners = planners
            .iter()
            .map(|p| parse_planner(p.trim()))
            .collect::<Result<_, _>>()?;
    }
    run.overrides = parse_overrides(params).map_err(|e| e.to_string())?;
    let set: Vec<(&str, f64)> = run
        .overrides
        .iter()
        .map(|(n, v)| (n.as_str(), *v))
        .collect();
    check.set_many(&set).map_err(|e| e.to_string())?;
    Ok(run)
}

/// Read and validate a scenario file; the error names the file.
pub fn load_scenario(path: &Path) -> Result<Scenario, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    Scenario::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Apply `NAME=VALUE` overrides to a scenario's parameters.
/// All are applied together and validated once, so their order does not matter.
pub fn apply_params(scenario: &mut Scenario, overrides: &[String]) -> Result<(), Error> {
    let values = parse_overrides(overrides)?;
    let set: Vec<(&str, f64)> = values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    scenario.params.set_many(&set)
}

/// `NAME=VALUE` overrides as names and numbers (not yet checked against the parameters).
pub fn parse_overrides(overrides: &[String]) -> Result<Vec<(String, f64)>, Error> {
    let mut values = Vec::with_capacity(overrides.len());
    for text in overrides {
        let (name, value) = text
            .split_once('=')
            .ok_or_else(|| Error::Invalid(format!("--param expects NAME=VALUE, got `{text}`")))?;
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| Error::Invalid(format!("--param {name}: `{value}` is not a number")))?;
        values.push((name.trim().to_string(), value));
    }
    Ok(values)
}

fn json_name<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default()
}

/// A human-readable summary of a result.
#[must_use]
pub fn result_text(r: &PlanResult) -> String {
    let m = &r.metrics;
    let mut out = format!(
        "planner     {}\noutcome     {}\nsteps       {}\nlength      {:.3} m\nsmoothness  {:.3} rad\nclearance   {}\ntime        {:.3} ms\n",
        r.planner,
        r.outcome.as_str(),
        m.steps,
        m.length,
        m.smoothness,
        m.min_clearance
            .map_or("- (no obstacles)".to_string(), |c| format!("{c:.3} m")),
        m.time_ms
    );
    if let Some(last) = r.path.last() {
        out += &format!("end         ({:.3}, {:.3})\n", last.x, last.y);
    }
    if let Some(kept) = m.margin_kept {
        out += &format!("margin      {kept:.3} m kept from the discs\n");
    }
    out += &format!(
        "yardstick   {}\nbounds      {}\nsegments    {}\n",
        match (m.length_ratio, m.shortest_length) {
            (Some(ratio), Some(s)) =>
                format!("length ratio {ratio:.3} (shortest possible {s:.3} m)"),
            _ => "- (no shortest path: unreachable or scene too large)".into(),
        },
        if m.inside_bounds {
            "inside".to_string()
        } else {
            format!("left the map ({} points outside)", m.points_outside)
        },
        if m.segments_clear {
            "clear of every disc"
        } else {
            "a segment cuts into a disc"
        }
    );
    for e in &r.events {
        out +=
            &match e {
                Event::Trap {
                    step,
                    point,
                    subgoal,
                    side,
                    escape,
                    ..
                } => format!(
                "event       step {step}: trap at ({:.2}, {:.2}); sub-goal ({:.2}, {:.2}) {}{}\n",
                point.x,
                point.y,
                subgoal.x,
                subgoal.y,
                match side {
                    crate::planner::Side::Clockwise => "clockwise",
                    crate::planner::Side::Counterclockwise => "counter-clockwise",
                },
                if *escape { "" } else { " (diagnostic: sub-goal off)" }
            ),
                Event::Release {
                    step,
                    point,
                    reason,
                } => format!(
                    "event       step {step}: goal restored at ({:.2}, {:.2}): {}\n",
                    point.x,
                    point.y,
                    json_name(reason)
                ),
                Event::FollowStart {
                    step,
                    point,
                    side,
                    goal_distance,
                } => format!(
                    "event       step {step}: boundary following from ({:.2}, {:.2}), obstacle on the {}, {:.2} m from the goal\n",
                    point.x,
                    point.y,
                    json_name(side),
                    goal_distance
                ),
                Event::FollowEnd {
                    step,
                    point,
                    reason,
                } => format!(
                    "event       step {step}: boundary following ended at ({:.2}, {:.2}): {}\n",
                    point.x,
                    point.y,
                    json_name(reason)
                ),
                Event::Replan {
                    step,
                    point,
                    remembered,
                    length,
                } => format!(
                    "event       step {step}: minimum recurred at ({:.2}, {:.2}); planned {length:.2} m over the {remembered} discs seen so far\n",
                    point.x,
                    point.y,
                ),
            };
    }
    out
}

fn run_plan(
    file: &Path,
    planner: Planner,
    improvements: Option<&str>,
    params: &[String],
    vehicle: Option<&str>,
    seed: u64,
) -> Result<PlanResult, String> {
    let mut scenario = load_scenario(file)?;
    if let Some(v) = vehicle {
        crate::vehicle::apply_preset(v, &mut scenario.params)?;
    }
    apply_params(&mut scenario, params).map_err(|e| e.to_string())?;
    let toggles = improvements
        .map(Improvements::parse_list)
        .transpose()
        .map_err(|e| e.to_string())?;
    let ctx = Context::new(&scenario).map_err(|e| e.to_string())?;
    Ok(ctx
        .run(planner, toggles, seed)
        .map_err(|e| e.to_string())?
        .result)
}

/// `apf field`: the sampled field as JSON or CSV text.
fn run_field(
    file: &Path,
    nx: usize,
    ny: usize,
    field: &str,
    target: Option<&[f64]>,
    overrides: &[String],
    format: &str,
) -> Result<String, String> {
    use crate::field::FieldKind;
    use crate::raster::sample_field;
    let kind = match field {
        "traditional" => FieldKind::Traditional,
        "improved" => FieldKind::Improved,
        "bounded" => FieldKind::Bounded,
        other => {
            return Err(format!(
                "--field must be traditional, improved or bounded, got `{other}`"
            ))
        }
    };
    if format != "json" && format != "csv" {
        return Err(format!("--format must be json or csv, got `{format}`"));
    }
    let mut scenario = load_scenario(file)?;
    apply_params(&mut scenario, overrides).map_err(|e| e.to_string())?;
    scenario.validate().map_err(|e| e.to_string())?;
    let target = match target {
        Some([x, y]) if x.is_finite() && y.is_finite() => glam::DVec2::new(*x, *y),
        Some(t) => {
            return Err(format!(
                "--target must be two finite numbers x,y, got {t:?}"
            ))
        }
        None => scenario.goal,
    };
    let set = crate::spatial::ObstacleSet::new(&scenario.obstacles, scenario.params.rho0);
    let g = sample_field(
        &scenario.bounds_rect(),
        nx,
        ny,
        target,
        &set,
        &scenario.params,
        kind,
    )
    .map_err(|e| e.to_string())?;
    if format == "csv" {
        let mut out = String::from("i,j,x,y,potential,fx,fy");
        for j in 0..ny {
            for i in 0..nx {
                let q = g.point(i, j);
                let k = j * nx + i;
                out.push_str(&format!(
                    "\n{i},{j},{},{},{},{},{}",
                    q.x,
                    q.y,
                    g.potential[k],
                    g.force[2 * k],
                    g.force[2 * k + 1]
                ));
            }
        }
        return Ok(out);
    }
    // Infinite potentials (none occur outside the discs, but a disc edge may land on a cell)
    // are written as null, as JSON has no infinity.
    let finite = |v: f64| v.is_finite().then_some(v);
    let value = serde_json::json!({
        "nx": nx,
        "ny": ny,
        "bounds": scenario.bounds,
        "field": field,
        "target": [target.x, target.y],
        "potential": g.potential.iter().map(|&v| finite(v)).collect::<Vec<_>>(),
        "force": g.force.iter().map(|&v| finite(v)).collect::<Vec<_>>(),
    });
    Ok(value.to_string())
}

fn point_arg(what: &str, v: Option<Vec<f64>>) -> Result<Option<glam::DVec2>, String> {
    match v.as_deref() {
        None => Ok(None),
        Some([x, y]) if x.is_finite() && y.is_finite() => Ok(Some(glam::DVec2::new(*x, *y))),
        Some(other) => Err(format!(
            "--{what} must be two finite numbers x,y, got {other:?}"
        )),
    }
}

/// The options of `apf import` beyond the file.
#[derive(Debug, clap::Args)]
struct ImportArgs {
    /// A benchmark's task convention: `barn` (start (-2.25, 3), goal (-2.25, 13), success
    /// within 1 m, the Jackal's 0.27 m footprint, bounds [-4.5, 0, 0, 14]) or `none`.
    #[arg(long, default_value = "none")]
    convention: String,
    /// Start, e.g. --start=-2.25,3 (overrides the convention's).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    start: Option<Vec<f64>>,
    /// Goal, e.g. --goal=-2.25,13 (overrides the convention's).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    goal: Option<Vec<f64>>,
    /// Bounds xmin,ymin,xmax,ymax (default: the convention's, or the discs' extent + 1 m).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    bounds: Option<Vec<f64>>,
    /// Scenario name (default: the world's).
    #[arg(long)]
    name: Option<String>,
    /// Write the scenario to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// A folder of Gazebo models for `<include>`s (`model://NAME` is DIR/NAME/model.sdf),
    /// like GAZEBO_MODEL_PATH (repeatable, searched in order).
    #[arg(long = "models", value_name = "DIR")]
    models: Vec<PathBuf>,
    /// The height slice MIN..MAX (m): shapes entirely below MIN (ground slabs) or above
    /// MAX (lintels) are dropped (default 0.05..1.5, what a ground robot meets).
    #[arg(long, value_name = "MIN..MAX", allow_hyphen_values = true)]
    height: Option<String>,
    /// Leave out a model, by name or full name `outer::inner` (repeatable).
    #[arg(long = "skip", value_name = "NAME")]
    skip: Vec<String>,
    /// Also draw the imported world to this SVG file (start and goal optional: without
    /// them only the picture is written, to choose them from).
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// A ROS map's unknown cells (between free_thresh and occupied_thresh): `blocked` (the
    /// safe choice) or `free`.
    #[arg(long, default_value = "blocked")]
    unknown: String,
}

fn height_arg(text: Option<&str>) -> Result<Option<(f64, f64)>, String> {
    let Some(t) = text else { return Ok(None) };
    let bad = || format!("--height expects MIN..MAX in metres (e.g. 0.05..1.5), got `{t}`");
    let (a, b) = t.split_once("..").ok_or_else(bad)?;
    let (a, b): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(format!(
            "--height: MIN must be below MAX, both finite, got {a}..{b}"
        ));
    }
    Ok(Some((a, b)))
}

fn run_import(file: &Path, args: ImportArgs) -> Result<(), String> {
    use crate::import::{
        import_geometry, import_sdf_in, Convention, ImportOptions, DEFAULT_HEIGHT,
    };
    let ImportArgs {
        convention,
        start,
        goal,
        bounds,
        name,
        out,
        models,
        height,
        skip,
        svg,
        unknown,
    } = args;
    let out = out.as_deref();
    let unknown = match unknown.trim() {
        "blocked" => crate::maps::Unknown::Blocked,
        "free" => crate::maps::Unknown::Free,
        other => return Err(format!("unknown --unknown `{other}`; use blocked or free")),
    };
    let convention = match convention.trim() {
        "none" => Convention::None,
        "barn" => Convention::Barn,
        other => return Err(format!("unknown --convention `{other}`; use barn or none")),
    };
    let bounds = match bounds.as_deref() {
        None => None,
        Some([a, b, c, d]) => Some([*a, *b, *c, *d]),
        Some(other) => {
            return Err(format!(
                "--bounds must be four numbers xmin,ymin,xmax,ymax, got {other:?}"
            ))
        }
    };
    for d in &models {
        if !d.is_dir() {
            return Err(format!("--models {}: not a folder", d.display()));
        }
    }
    let height = height_arg(height.as_deref())?;
    let opts = ImportOptions {
        convention,
        start: point_arg("start", start)?,
        goal: point_arg("goal", goal)?,
        bounds,
        name,
        models,
        height,
        skip,
    };
    if let Some(grid) = crate::maps::read_file(file, unknown) {
        return import_map(
            file,
            &grid.map_err(|e| e.to_string())?,
            &opts,
            svg.as_deref(),
            out,
        );
    }
    let text = std::fs::read_to_string(file)
        .map_err(|e| format!("{}: cannot read: {e}", file.display()))?;
    let slice = height.unwrap_or(DEFAULT_HEIGHT);
    let problem_given =
        opts.convention != Convention::None || (opts.start.is_some() && opts.goal.is_some());
    if !problem_given {
        if let Some(svg) = &svg {
            // The world alone, to choose a start and a goal from.
            let g = import_geometry(&text, &opts, file.parent())
                .map_err(|e| format!("{}: {e}", file.display()))?;
            for w in &g.warnings {
                eprintln!("{}: warning: {w}", file.display());
            }
            eprintln!("{}: {}", file.display(), g.summary.line(slice));
            let bounds = opts
                .bounds
                .unwrap_or_else(|| crate::import::extent(&g.obstacles, &[]));
            let picture =
                crate::experiments::figures::world_svg(&g.name, bounds, &g.obstacles, None, None)?;
            std::fs::write(svg, picture)
                .map_err(|e| format!("{}: cannot write: {e}", svg.display()))?;
            eprintln!(
                "{}: wrote {} (no --start/--goal given: no scenario written)",
                file.display(),
                svg.display()
            );
            return Ok(());
        }
    }
    let imported = import_sdf_in(&text, &opts, file.parent())
        .map_err(|e| format!("{}: {e}", file.display()))?;
    for w in &imported.warnings {
        eprintln!("{}: warning: {w}", file.display());
    }
    eprintln!("{}: {}", file.display(), imported.summary.line(slice));
    write_imported(&imported.scenario, svg.as_deref(), out)
}

/// An imported scenario: its picture to `svg` when asked, its JSON to `out` or stdout.
fn write_imported(s: &Scenario, svg: Option<&Path>, out: Option<&Path>) -> Result<(), String> {
    if let Some(svg) = svg {
        let picture = crate::experiments::figures::world_svg(
            &s.name,
            s.bounds,
            &s.obstacles,
            Some(s.start),
            Some(s.goal),
        )?;
        std::fs::write(svg, picture)
            .map_err(|e| format!("{}: cannot write: {e}", svg.display()))?;
    }
    let json = s.to_json();
    match out {
        Some(p) => std::fs::write(p, json + "\n")
            .map_err(|e| format!("{}: cannot write: {e}", p.display()))?,
        None => println!("{json}"),
    }
    Ok(())
}

/// `apf import` of a grid map (Moving AI `.map`, ROS `.yaml`): its polygons as a scenario.
fn import_map(
    file: &Path,
    grid: &crate::maps::Grid,
    opts: &crate::import::ImportOptions,
    svg: Option<&Path>,
    out: Option<&Path>,
) -> Result<(), String> {
    let name = opts.name.clone().unwrap_or_else(|| {
        file.file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string()
    });
    let blocked = grid.blocked.iter().filter(|b| **b).count();
    let (start, goal) = match (opts.start, opts.goal) {
        (Some(a), Some(b)) => (a, b),
        _ if svg.is_some() => {
            let obstacles = grid.obstacles();
            let bounds = opts.bounds.unwrap_or_else(|| grid.bounds());
            let picture =
                crate::experiments::figures::world_svg(&name, bounds, &obstacles, None, None)?;
            let svg = svg.expect("checked");
            std::fs::write(svg, picture)
                .map_err(|e| format!("{}: cannot write: {e}", svg.display()))?;
            eprintln!(
                "{}: a {} x {} map, {blocked} blocked cells as {} polygons; wrote {} (no --start/--goal given: no scenario written)",
                file.display(),
                grid.width,
                grid.height,
                obstacles.len(),
                svg.display()
            );
            return Ok(());
        }
        _ => {
            return Err(format!(
                "{}: a map needs --start=X,Y and --goal=X,Y (scene coordinates: a Moving AI cell (x, y) is [x, x+1] x [y, y+1], its centre x+0.5, y+0.5); add --svg FILE to see it first",
                file.display()
            ))
        }
    };
    let s = crate::maps::scenario(grid, &name, start, goal, opts.bounds)
        .map_err(|e| format!("{}: {e}", file.display()))?;
    eprintln!(
        "{}: a {} x {} map, {blocked} blocked cells as {} polygons",
        file.display(),
        grid.width,
        grid.height,
        s.obstacles.len()
    );
    write_imported(&s, svg, out)
}

/// `apf movingai`: the output and whether `shortest` was never longer than the optimum.
fn run_movingai(
    map: &Path,
    scen: &Path,
    first: usize,
    planners: &[String],
    format: &str,
) -> Result<(String, bool), String> {
    use crate::maps::{read_movingai, read_scen, scenario};
    if format != "text" && format != "json" {
        return Err(format!("--format must be text or json, got `{format}`"));
    }
    if first == 0 || first > 100_000 {
        return Err(format!("--first must be between 1 and 100000, got {first}"));
    }
    let mut chosen: Vec<Planner> = Vec::new();
    for p in planners {
        let p = parse_planner(p.trim())?;
        if p != Planner::Shortest && !chosen.contains(&p) {
            chosen.push(p);
        }
    }
    let read = |p: &Path| {
        std::fs::read_to_string(p).map_err(|e| format!("{}: cannot read: {e}", p.display()))
    };
    let grid = read_movingai(&read(map)?, &map.display().to_string()).map_err(|e| e.to_string())?;
    let cases = read_scen(&read(scen)?, &scen.display().to_string()).map_err(|e| e.to_string())?;
    let name = map
        .file_stem()
        .unwrap_or_default()
        .to_string_lossy()
        .to_string();
    let mut rows = Vec::new();
    let mut ok = true;
    let mut lines = vec![format!(
        "{:>5} {:>10} {:>10} {:>6}  {}",
        "case",
        "optimal",
        "shortest",
        "ratio",
        chosen
            .iter()
            .map(|p| format!("{:>14}", p.name()))
            .collect::<Vec<_>>()
            .join(" ")
    )];
    for (k, c) in cases.iter().take(first).enumerate() {
        if c.start == c.goal {
            continue;
        }
        let s = scenario(&grid, &format!("{name} case {k}"), c.start, c.goal, None)
            .map_err(|e| format!("{}: case {k}: {e}", scen.display()))?;
        let ctx = crate::planners::Context::new(&s).map_err(|e| e.to_string())?;
        let short = ctx.shortest().map_err(|e| e.to_string())?.map(|p| p.length);
        // The file rounds its lengths to about six digits (1.41421 for the square root of 2).
        let longer = short.map_or(true, |l| l > c.optimal * (1.0 + 1e-5) + 1e-5);
        ok &= !longer;
        let mut cells = Vec::new();
        let mut json = Vec::new();
        for p in &chosen {
            let r = ctx.run(*p, None, 0).map_err(|e| e.to_string())?.result;
            let m = &r.metrics;
            cells.push(if m.strict_success {
                format!("{:>14}", format!("{:.3}", m.length))
            } else {
                format!("{:>14}", r.outcome.as_str())
            });
            json.push(
                serde_json::json!({"planner": p.name(), "outcome": r.outcome.as_str(),
                "strict_success": m.strict_success, "length": m.length}),
            );
        }
        lines.push(format!(
            "{k:>5} {:>10.5} {:>10} {:>6}  {}{}",
            c.optimal,
            short.map_or("-".into(), |l| format!("{l:.5}")),
            short.map_or("-".into(), |l| format!("{:.3}", l / c.optimal)),
            cells.join(" "),
            if longer { "  LONGER THAN OPTIMAL" } else { "" }
        ));
        rows.push(
            serde_json::json!({"case": k, "start": [c.start.x, c.start.y],
            "goal": [c.goal.x, c.goal.y], "optimal_8_connected": c.optimal,
            "shortest": short, "planners": json}),
        );
    }
    let text = if format == "json" {
        serde_json::to_string_pretty(&serde_json::json!({"map": name, "cases": rows,
            "shortest_never_longer": ok}))
        .map_err(|e| e.to_string())?
    } else {
        lines.push(format!(
            "shortest is {} longer than the 8-connected optimum, within the file's rounding (lengths in cells; a planner's length only when it succeeds strictly, and it stops within goal_tolerance of the goal)",
            if ok { "never" } else { "SOMETIMES" }
        ));
        lines.join("\n")
    };
    Ok((text, ok))
}

/// Entry point of the binary.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        Command::Field {
            file,
            nx,
            ny,
            field,
            target,
            params,
            format,
        } => match run_field(&file, nx, ny, &field, target.as_deref(), &params, &format) {
            Ok(text) => {
                println!("{text}");
                ExitCode::SUCCESS
            }
            Err(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(2)
            }
        },
        Command::Plan {
            file,
            planner,
            improvements,
            params,
            vehicle,
            seed,
            format,
        } => match run_plan(
            &file,
            planner,
            improvements.as_deref(),
            &params,
            vehicle.as_deref(),
            seed,
        ) {
            Ok(result) => {
                match format {
                    PlanFormat::Json => println!("{}", result.to_json()),
                    PlanFormat::Text => print!("{}", result_text(&result)),
                }
                if result.metrics.success {
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(1)
                }
            }
            Err(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(2)
            }
        },
        Command::Movingai {
            map,
            scen,
            first,
            planners,
            format,
        } => match run_movingai(&map, &scen, first, &planners, &format) {
            Ok((text, ok)) => {
                println!("{text}");
                if ok {
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(1)
                }
            }
            Err(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(2)
            }
        },
        Command::Import { file, args } => match run_import(&file, args) {
            Ok(()) => ExitCode::SUCCESS,
            Err(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(2)
            }
        },
        Command::Check { files } => {
            let mut bad = 0;
            for f in &files {
                let text = match std::fs::read_to_string(f) {
                    Ok(t) => t,
                    Err(e) => {
                        eprintln!("{}: cannot read: {e}", f.display());
                        bad += 1;
                        continue;
                    }
                };
                let problems = match Scenario::parse(&text) {
                    Err(e) => vec![e],
                    Ok(s) => s.problems(),
                };
                if problems.is_empty() {
                    println!("{}: ok", f.display());
                } else {
                    bad += 1;
                    for p in problems {
                        eprintln!("{}: {p}", f.display());
                    }
                }
            }
            if bad == 0 {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(2)
            }
        }
        Command::Report { check: true, .. } => match run_experiment(cli.command) {
            Ok(()) => ExitCode::SUCCESS,
            Err(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(if msg.contains("out of date") { 1 } else { 2 })
            }
        },
        other => match run_experiment(other) {
            Ok(()) => ExitCode::SUCCESS,
            Err(msg) => {
                eprintln!("error: {msg}");
                ExitCode::from(2)
            }
        },
    }
}
