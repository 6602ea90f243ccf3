//! The command line as clap reads it: every subcommand, its options and their help (the
//! planner and toggle lists from the registries).

use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

use crate::planners::Planner;

#[derive(Parser, Debug)]
#[command(
    name = "apf",
    version,
    about = "Improved Artificial Potential Field planner: plan, check and reproduce the paper's experiments"
)]
pub(super) struct Cli {
    #[command(subcommand)]
    pub(super) command: Command,
}

/// `--planner`'s help, from the registry ([`crate::planners::PLANNERS`]).
pub(super) fn planner_help() -> String {
    let names: Vec<&str> = crate::planners::PLANNERS.iter().map(|p| p.name).collect();
    format!("Planner to run: {}", names.join(", "))
}

/// `--improvements`' help, from the toggle registry ([`crate::params::TOGGLE_INFO`]).
pub(super) fn toggles_help() -> String {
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

/// `--param`'s help: what it does, then every parameter with its unit and default (from the
/// parameters' one declaration).
pub(super) fn params_help() -> String {
    let defaults = crate::params::Params::default();
    let list = crate::params::PARAM_INFO
        .iter()
        .map(|p| {
            let d = defaults.get(p.name).unwrap_or(f64::NAN);
            let d = if d.is_finite() {
                d.to_string()
            } else {
                "unlimited".into()
            };
            if p.unit == "—" {
                format!("{} ({d})", p.name)
            } else {
                format!("{} ({}, {d})", p.name, p.unit)
            }
        })
        .collect::<Vec<_>>()
        .join(", ");
    format!(
        "Override a parameter, e.g. --param k_rep=100 (repeatable; applied after the file's and the vehicle's, all together). The parameters (unit, default): {list}"
    )
}

/// The most seeded cases, fields, trials or episodes an experiment runs per setting.
const MAX_COUNT: usize = 100_000;

/// A count of cases, fields, trials or episodes: a whole number from 1 to [`MAX_COUNT`],
/// checked as clap reads it (a usage error, exit 2, naming the option).
pub(super) fn count(text: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(v) if (1..=MAX_COUNT).contains(&v) => Ok(v),
        Ok(v) => Err(format!("must be between 1 and {MAX_COUNT}, got {v}")),
        Err(_) => Err(format!("must be a whole number between 1 and {MAX_COUNT}")),
    }
}

pub(super) fn parse_planner(text: &str) -> Result<Planner, String> {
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

/// The field `apf field` samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FieldChoice {
    /// The classic repulsive field, Eq. (3).
    Traditional,
    /// The goal-distance-weighted field, Eq. (5).
    Improved,
    /// Ours: the bounded goal-distance factor.
    Bounded,
}

/// Output format of `apf field`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FieldFormat {
    /// `{nx, ny, bounds, field, target, potential, force}`.
    Json,
    /// Rows `i,j,x,y,potential,fx,fy`.
    Csv,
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
pub(super) struct ExperimentArgs {
    /// Table format on stdout.
    #[arg(long, value_enum, default_value = "markdown")]
    pub(super) format: TableFormat,
    /// Also write <table>.md/.csv/.json and SVG figures into this folder.
    #[arg(long, value_name = "DIR")]
    pub(super) out: Option<PathBuf>,
    /// Worker threads (1 = serial; default: all cores). Results do not depend on it.
    #[arg(long)]
    pub(super) jobs: Option<usize>,
}

#[derive(Subcommand, Debug)]
pub(super) enum Command {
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
        #[arg(long = "param", value_name = "NAME=VALUE", long_help = params_help())]
        params: Vec<String>,
        /// Ours: a vehicle preset applied before the --param overrides: `jackal` (the BARN
        /// challenge's robot and laser; docs/vehicle.md, "The Jackal").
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
        /// The field sampled.
        #[arg(long, value_enum, default_value = "improved")]
        field: FieldChoice,
        /// Attract toward this point instead of the goal, e.g. --target 10,4 (--target=-1,2
        /// for a negative first coordinate).
        #[arg(long, value_delimiter = ',')]
        target: Option<Vec<f64>>,
        /// Override a parameter, e.g. --param rho0=2 (repeatable).
        #[arg(long = "param", value_name = "NAME=VALUE")]
        params: Vec<String>,
        /// Output format.
        #[arg(long, value_enum, default_value = "json")]
        format: FieldFormat,
    },
    /// Ours: the BARN benchmark: success, collision, timeout and the challenge's score per
    /// planner on the test set (50 worlds), the training set (250) and all 300, beside the
    /// challenge's published DWA runs.
    Barn(BarnArgs),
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
        #[arg(long, default_value_t = 50, value_parser = count)]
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
    Robustness(RobustnessArgs),
    /// Ours: success and clearance against obstacle speed and against sensing range
    /// (seeded random fields of section 4.7)
    Vehicle(VehicleArgs),
    /// Ours: circle crossing in the style of CrowdNav (N non-reactive humans, 25 s limit):
    /// strict success, collisions, timeouts and arrival time per planner
    Crowd {
        /// Seeded cases per crowd size.
        #[arg(long, default_value_t = 100, value_parser = count)]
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
        #[arg(long, default_value_t = 100, value_parser = count)]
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
    Crowdnav(CrowdnavArgs),
    /// Ours: the 60 DynaBARN worlds (the challenge's 300-359) through a vehicle's own laser
    /// and told, side by side (table dynabarn_<vehicle>)
    Dynabarn(DynabarnArgs),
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

/// The options of `apf import` beyond the file.
#[derive(Debug, clap::Args)]
pub(super) struct ImportArgs {
    /// A benchmark's task convention: `barn` (start (-2.25, 3), goal (-2.25, 13), success
    /// within 1 m, the Jackal's 0.27 m footprint, bounds [-4.5, 0, 0, 14]) or `none`.
    #[arg(long, default_value = "none")]
    pub(super) convention: String,
    /// Start, e.g. --start=-2.25,3 (overrides the convention's).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub(super) start: Option<Vec<f64>>,
    /// Goal, e.g. --goal=-2.25,13 (overrides the convention's).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub(super) goal: Option<Vec<f64>>,
    /// Bounds xmin,ymin,xmax,ymax (default: the convention's, or the discs' extent + 1 m).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub(super) bounds: Option<Vec<f64>>,
    /// Scenario name (default: the world's).
    #[arg(long)]
    pub(super) name: Option<String>,
    /// Write the scenario to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub(super) out: Option<PathBuf>,
    /// A folder of Gazebo models for `<include>`s (`model://NAME` is DIR/NAME/model.sdf),
    /// like GAZEBO_MODEL_PATH (repeatable, searched in order).
    #[arg(long = "models", value_name = "DIR")]
    pub(super) models: Vec<PathBuf>,
    /// The height slice MIN..MAX (m): shapes entirely below MIN (ground slabs) or above
    /// MAX (lintels) are dropped (default 0.05..1.5, what a ground robot meets).
    #[arg(long, value_name = "MIN..MAX", allow_hyphen_values = true)]
    pub(super) height: Option<String>,
    /// Leave out a model, by name or full name `outer::inner` (repeatable).
    #[arg(long = "skip", value_name = "NAME")]
    pub(super) skip: Vec<String>,
    /// Also draw the imported world to this SVG file (start and goal optional: without
    /// them only the picture is written, to choose them from).
    #[arg(long, value_name = "FILE")]
    pub(super) svg: Option<PathBuf>,
    /// A ROS map's unknown cells (between free_thresh and occupied_thresh): `blocked` (the
    /// safe choice) or `free`.
    #[arg(long, default_value = "blocked")]
    pub(super) unknown: String,
}

// The options of `apf barn` (its help is the variant's).
#[derive(clap::Args, Debug)]
pub(super) struct BarnArgs {
    /// Folder of the BARN scenarios (with index.json and dwa.json); default
    /// $APF_BENCHMARKS/barn/scenarios, else ../shared/benchmarks/barn/scenarios.
    #[arg(long)]
    pub(super) dir: Option<PathBuf>,
    /// Only the first N worlds of the index (a quick look).
    #[arg(long)]
    pub(super) worlds: Option<usize>,
    /// Travel speed (m/s) for the travel time and the score (default: 0.5, the top speed
    /// of the challenge's DWA configuration; not with --vehicle, whose own speed counts).
    #[arg(long)]
    pub(super) robot_speed: Option<f64>,
    /// Ours: run the planners through a vehicle's own laser instead of telling them the
    /// cylinders: `jackal` (the challenge's robot, laser and limits; table barn_jackal).
    #[arg(long)]
    pub(super) vehicle: Option<String>,
    /// With --vehicle: laser noise seeds per world and planner (0 to N-1; default 10).
    #[arg(long)]
    pub(super) seeds: Option<u64>,
    /// With --vehicle: the planners, comma-separated (default
    /// traditional,improved,robust,guided: those that can run through a laser).
    #[arg(long, value_delimiter = ',')]
    pub(super) planners: Vec<String>,
    /// With --vehicle: set a parameter after the preset, e.g. --param lidar_noise=0.01
    /// (repeatable, all together).
    #[arg(long = "param", value_name = "NAME=VALUE")]
    pub(super) params: Vec<String>,
    /// Also refresh the `barn` block of this RESULTS.md.
    #[arg(long, value_name = "FILE")]
    pub(super) results_md: Option<PathBuf>,
    #[command(flatten)]
    pub(super) common: ExperimentArgs,
}

// The options of `apf robustness` (its help is the variant's).
#[derive(clap::Args, Debug)]
pub(super) struct RobustnessArgs {
    /// Number of random fields.
    #[arg(long, default_value_t = 100, value_parser = count)]
    pub(super) fields: usize,
    /// First seed (field i uses seed + i; noise draw t uses seed + t).
    #[arg(long, default_value_t = 0)]
    pub(super) seed: u64,
    /// Standard deviation of the obstacle-position noise (m).
    #[arg(long, default_value_t = 0.3)]
    pub(super) sigma: f64,
    /// Number of noisy draws.
    #[arg(long, default_value_t = 50, value_parser = count)]
    pub(super) noise_trials: usize,
    /// Scenario for the noise test (the paper uses S5).
    #[arg(long, default_value = "scenarios/s5_complex.json")]
    pub(super) scenario: PathBuf,
    /// Ours: cluttered 30 x 30 m scenes per density in the density sweep.
    #[arg(long, default_value_t = 100, value_parser = count)]
    pub(super) clutter_fields: usize,
    /// Ours: densities of the sweep, discs per square metre, comma-separated.
    #[arg(long, default_value = "0.015,0.03,0.045", value_delimiter = ',')]
    pub(super) densities: Vec<f64>,
    #[command(flatten)]
    pub(super) common: ExperimentArgs,
}

// The options of `apf crowdnav` (its help is the variant's).
#[derive(clap::Args, Debug)]
pub(super) struct CrowdnavArgs {
    /// Seeded episodes per crowd size.
    #[arg(long, default_value_t = 500, value_parser = count)]
    pub(super) episodes: usize,
    /// First seed (episode i uses seed + i; the planners were tuned on 1000-1499).
    #[arg(long, default_value_t = 0)]
    pub(super) seed: u64,
    /// Crowd sizes, comma-separated.
    #[arg(long, default_value = "5,10,20", value_delimiter = ',')]
    pub(super) humans: Vec<usize>,
    /// The laser's range noise (m, one standard deviation).
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub(super) noise: f64,
    /// Planners run told, comma-separated (default
    /// traditional,improved,rrt,spacetime,robust,guided; "none" for none).
    #[arg(long, value_delimiter = ',')]
    pub(super) told: Vec<String>,
    /// Planners run through the laser, comma-separated (default
    /// traditional,improved,robust,guided; "none" for none).
    #[arg(long, value_delimiter = ',')]
    pub(super) seen: Vec<String>,
    /// Also refresh the `crowdnav` block of this RESULTS.md.
    #[arg(long, value_name = "FILE")]
    pub(super) results_md: Option<PathBuf>,
    /// Instead of running, write each episode as a scenario file
    /// DIR/crowdnav_<humans>_<seed>.json (for `apf plan` and the page's Import).
    #[arg(long, value_name = "DIR")]
    pub(super) export: Option<PathBuf>,
    #[command(flatten)]
    pub(super) common: ExperimentArgs,
}

// The options of `apf dynabarn` (its help is the variant's).
#[derive(clap::Args, Debug)]
pub(super) struct DynabarnArgs {
    /// The DynaBARN worlds file; default
    /// $APF_BENCHMARKS/dynabarn/dynabarn_60_worlds.json, else
    /// ../shared/benchmarks/dynabarn/dynabarn_60_worlds.json.
    #[arg(long)]
    pub(super) file: Option<PathBuf>,
    /// Only the first N worlds of the file (a quick look).
    #[arg(long)]
    pub(super) worlds: Option<usize>,
    /// The vehicle preset.
    #[arg(long, default_value = "jackal")]
    pub(super) vehicle: String,
    /// Laser noise seeds per world and planner (0 to N-1).
    #[arg(long, default_value_t = 10)]
    pub(super) seeds: u64,
    /// The planners, comma-separated (default traditional,improved,robust,guided).
    #[arg(long, value_delimiter = ',')]
    pub(super) planners: Vec<String>,
    /// Set a parameter after the preset, e.g. --param lidar_noise=0.01 (repeatable, all
    /// together).
    #[arg(long = "param", value_name = "NAME=VALUE")]
    pub(super) params: Vec<String>,
    /// Also refresh the `dynabarn_<vehicle>` block of this RESULTS.md.
    #[arg(long, value_name = "FILE")]
    pub(super) results_md: Option<PathBuf>,
    /// Instead of running, write each world as a scenario file DIR/dynabarn_<index>.json
    /// (for `apf plan` and the page's Import); the preset is not applied.
    #[arg(long, value_name = "DIR")]
    pub(super) export: Option<PathBuf>,
    #[command(flatten)]
    pub(super) common: ExperimentArgs,
}

// The options of `apf vehicle` (its help is the variant's).
#[derive(clap::Args, Debug)]
pub(super) struct VehicleArgs {
    /// Random fields per speed and per range.
    #[arg(long, default_value_t = 100, value_parser = count)]
    pub(super) fields: usize,
    /// First seed (field i uses seed + i).
    #[arg(long, default_value_t = 0)]
    pub(super) seed: u64,
    /// Obstacle speeds (m/s), comma-separated.
    #[arg(long, default_value = "0,0.25,0.5,1,1.5", value_delimiter = ',')]
    pub(super) speeds: Vec<f64>,
    /// Sensor ranges (m), comma-separated; `inf` = unlimited.
    #[arg(long, default_value = "1,2,4,8,inf", value_delimiter = ',')]
    pub(super) ranges: Vec<f64>,
    #[command(flatten)]
    pub(super) common: ExperimentArgs,
}
