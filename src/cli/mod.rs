//! The `apf` command line (native only).
//!
//! - `apf plan FILE`: one planning run, JSON or text on stdout.
//! - `apf check FILE...`: validate scenario files, every problem reported.
//! - `apf import FILE.world`: ours, a Gazebo/SDF world (a BARN world) as a scenario.
//! - `apf table | ablation | steps | sensitivity | robustness`: the paper's experiments
//!   (`--format markdown|csv|json`, `--out DIR` for table files and SVG figures).
//! - `apf report`: every experiment, refreshing `RESULTS.md` and `results/`.
//!
//! Exit codes ([`Failure`]): 0 goal reached (or every file valid, or RESULTS.md up to date), 1
//! the command ran and the answer is no (the goal was not reached, a task failed, RESULTS.md
//! is out of date), 2 bad input or usage (message on stderr; for `check`, each problem).
//!
//! The files: `args.rs` (every subcommand and option), `plan.rs` (`plan`, `field` and the
//! scenario loading they share), `import.rs` (`import`, `movingai`), `experiments.rs` (the
//! tables and `report`), `failure.rs` (the exit codes); this one runs the command.

mod args;
mod experiments;
mod failure;
mod import;
mod plan;

use std::process::ExitCode;

use clap::Parser;

use self::args::{Cli, Command, PlanFormat};
use self::experiments::{run_experiment, run_report};
pub use self::failure::Failure;
use self::import::{run_import, run_movingai};
pub use self::plan::{apply_params, load_scenario, parse_overrides, result_text};
use self::plan::{run_field, run_plan};
use crate::scenario::Scenario;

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
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}

/// Run one command; what it prints goes to stdout, its failure to the caller.
fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Field {
            file,
            nx,
            ny,
            field,
            target,
            params,
            format,
        } => {
            let text = run_field(&file, nx, ny, field, target.as_deref(), &params, format)?;
            println!("{text}");
            Ok(())
        }
        Command::Plan {
            file,
            planner,
            improvements,
            params,
            vehicle,
            seed,
            format,
        } => {
            let result = run_plan(
                &file,
                planner,
                improvements.as_deref(),
                &params,
                vehicle.as_deref(),
                seed,
            )?;
            match format {
                PlanFormat::Json => println!("{}", result.to_json()),
                PlanFormat::Text => print!("{}", result_text(&result)),
            }
            Failure::unless(result.metrics.success)
        }
        Command::Movingai {
            map,
            scen,
            first,
            planners,
            format,
        } => {
            let (text, ok) = run_movingai(&map, &scen, first, &planners, &format)?;
            println!("{text}");
            Failure::unless(ok)
        }
        Command::Import { file, args } => Ok(run_import(&file, args)?),
        Command::Check { files } => check(&files),
        Command::Report {
            scenarios,
            focus,
            out,
            results_md,
            check,
            jobs,
        } => run_report(&scenarios, &focus, &out, &results_md, check, jobs),
        other => Ok(run_experiment(other)?),
    }
}

/// `apf check`: every problem of every file on stderr; a usage failure when any has one.
fn check(files: &[std::path::PathBuf]) -> Result<(), Failure> {
    let mut bad = 0;
    for f in files {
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
        Ok(())
    } else {
        Err(Failure::Reported)
    }
}
