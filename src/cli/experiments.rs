//! The experiment subcommands (`table`, `ablation`, ..., `report`): each checks its options,
//! runs and prints its table, with `--out` and `--results-md`.

use std::path::Path;

use crate::planners::Planner;
use crate::scenario::Scenario;

use super::args::{
    parse_planner, BarnArgs, Command, CrowdnavArgs, DynabarnArgs, ExperimentArgs, RobustnessArgs,
    TableFormat, VehicleArgs,
};
use super::failure::Failure;
use super::plan::{load_scenario, parse_overrides};

pub(super) fn run_opts(jobs: Option<usize>) -> Result<crate::experiments::RunOptions, String> {
    let mut o = crate::experiments::RunOptions::default();
    if let Some(j) = jobs {
        if j == 0 || j > 1024 {
            return Err(format!("--jobs must be between 1 and 1024, got {j}"));
        }
        o.jobs = j;
    }
    Ok(o)
}

pub(super) fn load_named(path: &Path) -> Result<(String, Scenario), String> {
    let s = load_scenario(path)?;
    let stem = path
        .file_stem()
        .unwrap_or_default()
        .to_string_lossy()
        .to_string();
    Ok((stem, s))
}

/// Refresh the block of `table` in the RESULTS.md at `md` (`--results-md`).
pub(super) fn refresh_results_md(
    md: &Path,
    table: &crate::experiments::Table,
) -> Result<(), String> {
    use crate::experiments::report;
    let text = std::fs::read_to_string(md).map_err(|e| format!("{}: {e}", md.display()))?;
    let filled = report::fill(&text, &[(table.name.clone(), table.markdown(false))])?;
    std::fs::write(md, filled).map_err(|e| format!("{}: {e}", md.display()))
}

pub(super) fn emit(
    common: &ExperimentArgs,
    out: crate::experiments::report::Output,
) -> Result<(), String> {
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

pub(super) fn run_experiment(command: Command) -> Result<(), String> {
    use crate::experiments::{load_dir, report, short_name};
    match command {
        Command::Table {
            scenarios,
            trials,
            common,
        } => {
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
        Command::Robustness(args) => run_robustness(args),
        Command::Vehicle(args) => run_vehicle(args),
        Command::Crowd {
            cases,
            seed,
            humans,
            common,
        } => run_crowd(cases, seed, &humans, &common),
        Command::Looping {
            cases,
            seed,
            discs,
            common,
        } => run_looping(cases, seed, &discs, &common),
        Command::Barn(args) => run_barn(args),
        Command::Crowdnav(args) => run_crowdnav(args),
        Command::Dynabarn(args) => run_dynabarn(args),
        // Run by the caller (`cli::run`), never here.
        Command::Plan { .. }
        | Command::Report { .. }
        | Command::Check { .. }
        | Command::Field { .. }
        | Command::Import { .. }
        | Command::Movingai { .. } => Ok(()),
    }
}

/// `list` (option `--flag`) holds 1 to 20 `what`, each from 1 to `max`.
fn sizes_within(
    flag: &str,
    what: &str,
    list: &[usize],
    max: usize,
    why: &str,
) -> Result<(), String> {
    if list.is_empty() || list.len() > 20 || list.iter().any(|n| *n == 0 || *n > max) {
        return Err(format!(
            "--{flag} must be 1 to 20 {what} between 1 and {max}{why}, got {list:?}"
        ));
    }
    Ok(())
}

/// `apf crowd`: the crowd sweep, `cases` seeded cases per size from `seed`.
fn run_crowd(
    cases: usize,
    seed: u64,
    humans: &[usize],
    common: &ExperimentArgs,
) -> Result<(), String> {
    sizes_within(
        "humans",
        "crowd sizes",
        humans,
        60,
        " (the 4 m circle holds no more)",
    )?;
    emit(
        common,
        crate::experiments::report::crowd_output(cases, seed, humans, run_opts(common.jobs)?)?,
    )
}

/// `apf looping`: the looping-discs sweep, `cases` seeded cases per disc count from `seed`.
fn run_looping(
    cases: usize,
    seed: u64,
    discs: &[usize],
    common: &ExperimentArgs,
) -> Result<(), String> {
    sizes_within("discs", "disc counts", discs, 100, "")?;
    emit(
        common,
        crate::experiments::report::looping_output(cases, seed, discs, run_opts(common.jobs)?)?,
    )
}

/// The run through a vehicle's laser that `--vehicle`, `--seeds`, `--planners` and `--param`
/// describe, every part checked (the preset, the seed count, each planner, the overrides
/// after the preset, all together).
pub(super) fn vehicle_run(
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

/// `apf report`: every experiment, refreshing RESULTS.md and `out`, or (`check`) saying
/// whether RESULTS.md is up to date.
pub(super) fn run_report(
    scenarios: &Path,
    focus: &Path,
    out: &Path,
    results_md: &Path,
    check: bool,
    jobs: Option<usize>,
) -> Result<(), Failure> {
    use crate::experiments::{load_dir, report};
    let list = load_dir(scenarios)?;
    let focus = load_named(focus)?;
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
        if let Some(why) = report::check(&outputs, results_md)? {
            return Err(Failure::NoBecause(why));
        }
        println!("{} is up to date", results_md.display());
    } else {
        report::write(&outputs, results_md, out)?;
        println!("refreshed {} and {}/", results_md.display(), out.display());
    }
    Ok(())
}

/// `apf robustness`: the checks of its options, then the report.
fn run_robustness(args: RobustnessArgs) -> Result<(), String> {
    use crate::experiments::{report, short_name};
    let RobustnessArgs {
        fields,
        seed,
        sigma,
        noise_trials,
        scenario,
        clutter_fields,
        densities,
        common,
    } = args;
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
    if !(0.0..=100.0).contains(&sigma) {
        return Err(format!("--sigma must be in [0, 100] m, got {sigma}"));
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
        report::robustness_output(&short_name(&stem), &s, &settings, run_opts(common.jobs)?)?,
    )
}

/// `apf barn`: told (the paper's settings) or through `--vehicle`'s laser.
fn run_barn(args: BarnArgs) -> Result<(), String> {
    let BarnArgs {
        dir,
        worlds,
        robot_speed,
        vehicle,
        seeds,
        planners,
        params,
        results_md,
        common,
    } = args;
    if vehicle.is_none() && (!planners.is_empty() || !params.is_empty()) {
        return Err(
            "--planners and --param go with --vehicle (the told run keeps the paper's settings)"
                .into(),
        );
    }
    if vehicle.is_none() && seeds.is_some() {
        // Accepted as before (scripts may pass it to every run), but said, not ignored.
        eprintln!("warning: --seeds has no effect without --vehicle (the told run has no laser noise to seed)");
    }
    let seeds = seeds.unwrap_or(10);
    if vehicle.is_some() && robot_speed.is_some() {
        return Err(
            "--robot-speed does not go with --vehicle: the vehicle drives at its own speed".into(),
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
            let (t, trials) =
                crate::experiments::barn::run_vehicle(&list, &dir, run, run_opts(common.jobs)?)?;
            (t, trials.len())
        }
        None => {
            let (t, trials) =
                crate::experiments::barn::run(&list, &dir, robot_speed, run_opts(common.jobs)?)?;
            (t, trials.len())
        }
    };
    publish(&common, table, results_md.as_deref())
}

/// `apf crowdnav`: the episodes run, or written out with `--export`.
fn run_crowdnav(args: CrowdnavArgs) -> Result<(), String> {
    let CrowdnavArgs {
        episodes,
        seed,
        humans,
        noise,
        told,
        seen,
        results_md,
        export,
        common,
    } = args;
    use crate::experiments::crowdnav;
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
    let planners = |names: &[String], default: &[Planner]| -> Result<Vec<Planner>, String> {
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
        let files = setup.humans.iter().flat_map(|&n| {
            (0..episodes as u64).map(move |i| {
                let s = crowdnav::episode(n, seed + i);
                (format!("crowdnav_{n}_{}.json", seed + i), s)
            })
        });
        return write_scenarios(&dir, files);
    }
    let (table, _) = crowdnav::run(&setup, run_opts(common.jobs)?)?;
    publish(&common, table, results_md.as_deref())
}

/// `apf dynabarn`: the worlds run through the vehicle's laser and told, or written out.
fn run_dynabarn(args: DynabarnArgs) -> Result<(), String> {
    let DynabarnArgs {
        file,
        worlds,
        vehicle,
        seeds,
        planners,
        params,
        results_md,
        export,
        common,
    } = args;
    use crate::experiments::dynabarn;
    // A bad preset, seed count, planner or parameter fails before the worlds are read.
    let run = vehicle_run(&vehicle, seeds, &planners, &params)?;
    let file = file.unwrap_or_else(dynabarn::default_file);
    let list = dynabarn::load(&file, worlds)?;
    if let Some(dir) = export {
        let files = list
            .iter()
            .map(|w| (format!("dynabarn_{}.json", w.index), w.scenario.clone()));
        return write_scenarios(&dir, files);
    }
    let (table, _) = dynabarn::run(&list, &run, run_opts(common.jobs)?)?;
    publish(&common, table, results_md.as_deref())
}

/// `apf vehicle`: the checks of its options, then the sweeps over speed and range.
fn run_vehicle(args: VehicleArgs) -> Result<(), String> {
    use crate::experiments::report;
    let VehicleArgs {
        fields,
        seed,
        speeds,
        ranges,
        common,
    } = args;
    if speeds.is_empty()
        || speeds.len() > 50
        || speeds
            .iter()
            .any(|v| !(v.is_finite() && (0.0..=crate::params::limits::MAX_SPEED).contains(v)))
    {
        return Err(format!(
            "--speeds must be 1 to 50 finite speeds in [0, 1e4] m/s, got {speeds:?}"
        ));
    }
    if ranges.is_empty() || ranges.len() > 50 || ranges.iter().any(|r| r.is_nan() || *r <= 0.0) {
        return Err(format!(
            "--ranges must be 1 to 50 ranges > 0 m (inf = unlimited), got {ranges:?}"
        ));
    }
    emit(
        &common,
        report::vehicle_output(fields, seed, &speeds, &ranges, run_opts(common.jobs)?)?,
    )
}

/// Refresh the table's block of `results_md` when given, then print the table.
fn publish(
    common: &ExperimentArgs,
    table: crate::experiments::Table,
    results_md: Option<&Path>,
) -> Result<(), String> {
    if let Some(md) = results_md {
        refresh_results_md(md, &table)?;
    }
    emit(common, (vec![table], Vec::new()))
}

/// `--export`: write each (file name, scenario) into `dir` (created if missing).
fn write_scenarios(
    dir: &Path,
    files: impl Iterator<Item = (String, Scenario)>,
) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut count = 0;
    for (name, s) in files {
        let path = dir.join(name);
        std::fs::write(&path, s.to_json()).map_err(|e| format!("{}: {e}", path.display()))?;
        count += 1;
    }
    eprintln!("wrote {count} scenario files to {}", dir.display());
    Ok(())
}
