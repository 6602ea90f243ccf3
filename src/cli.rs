//! The `apf` command line (native only).
//!
//! - `apf plan FILE`: one planning run, JSON or text on stdout.
//! - `apf check FILE...`: validate scenario files, every problem reported.
//!
//! Exit codes: 0 goal reached (or every file valid), 1 planning ran but did not reach the goal,
//! 2 bad input or usage (message on stderr; for `check`, each problem on stderr).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

use crate::error::Error;
use crate::params::Improvements;
use crate::planner::{plan, Event, PlanResult};
use crate::rrt::rrt;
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

/// Which planner to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlannerChoice {
    /// Classic APF: all improvements off.
    Traditional,
    /// The paper's method: all improvements on.
    Improved,
    /// The RRT baseline.
    Rrt,
}

/// Output format of `plan`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlanFormat {
    /// The JSON result contract.
    Json,
    /// A human-readable summary.
    Text,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Plan one path on a scenario file and print the result.
    Plan {
        /// Scenario JSON file (the format of scenarios/*.json).
        file: PathBuf,
        /// Planner to run.
        #[arg(long, value_enum, default_value = "improved")]
        planner: PlannerChoice,
        /// APF toggles to switch on, overriding --planner's: any of field,subgoal,adaptive, or none.
        #[arg(long)]
        improvements: Option<String>,
        /// Override a parameter, e.g. --param k_rep=100 (repeatable; applied after the file's).
        #[arg(long = "param", value_name = "NAME=VALUE")]
        params: Vec<String>,
        /// RRT seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Output format.
        #[arg(long, value_enum, default_value = "json")]
        format: PlanFormat,
    },
    /// Validate scenario files and report every problem found.
    Check {
        /// Scenario JSON files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
}

/// Read and validate a scenario file; the error names the file.
pub fn load_scenario(path: &Path) -> Result<Scenario, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    Scenario::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Apply `NAME=VALUE` overrides to a scenario's parameters.
pub fn apply_params(scenario: &mut Scenario, overrides: &[String]) -> Result<(), Error> {
    for text in overrides {
        let (name, value) = text
            .split_once('=')
            .ok_or_else(|| Error::Invalid(format!("--param expects NAME=VALUE, got `{text}`")))?;
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| Error::Invalid(format!("--param {name}: `{value}` is not a number")))?;
        scenario.params.set(name.trim(), value)?;
    }
    Ok(())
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
                    serde_json::to_value(reason)
                        .ok()
                        .and_then(|v| v.as_str().map(String::from))
                        .unwrap_or_default()
                ),
            };
    }
    out
}

fn run_plan(
    file: &Path,
    planner: PlannerChoice,
    improvements: Option<&str>,
    params: &[String],
    seed: u64,
    format: PlanFormat,
) -> Result<(PlanResult, PlanFormat), String> {
    let mut scenario = load_scenario(file)?;
    apply_params(&mut scenario, params).map_err(|e| e.to_string())?;
    let result = match planner {
        PlannerChoice::Rrt => {
            if improvements.is_some() {
                return Err("--improvements applies to APF planners, not rrt".into());
            }
            rrt(&scenario, seed).map_err(|e| e.to_string())?.result
        }
        PlannerChoice::Traditional | PlannerChoice::Improved => {
            let toggles = match improvements {
                Some(list) => Improvements::parse_list(list).map_err(|e| e.to_string())?,
                None if planner == PlannerChoice::Improved => Improvements::IMPROVED,
                None => Improvements::TRADITIONAL,
            };
            plan(&scenario, toggles).map_err(|e| e.to_string())?
        }
    };
    Ok((result, format))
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
        Command::Plan {
            file,
            planner,
            improvements,
            params,
            seed,
            format,
        } => match run_plan(
            &file,
            planner,
            improvements.as_deref(),
            &params,
            seed,
            format,
        ) {
            Ok((result, format)) => {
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
    }
}
