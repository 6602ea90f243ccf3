//! `apf plan` and `apf field`: one planning run or one field raster on a scenario file, and
//! the scenario loading and `--param` overrides every command shares.

use std::path::Path;

use super::args::{FieldChoice, FieldFormat};
use crate::error::Error;
use crate::params::Toggles;
use crate::planners::apf::{Event, PlanResult};
use crate::planners::{IndexedScene, Planner};
use crate::scenario::Scenario;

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

pub(super) fn json_name<T: serde::Serialize>(v: &T) -> String {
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
        out += &event_line(e);
    }
    out
}

/// One `event` line of the text summary.
fn event_line(e: &Event) -> String {
    match e {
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
    }
}

pub(super) fn run_plan(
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
        .map(Toggles::parse_list)
        .transpose()
        .map_err(|e| e.to_string())?;
    let ctx = IndexedScene::new(&scenario).map_err(|e| e.to_string())?;
    Ok(ctx
        .run(planner, toggles, seed)
        .map_err(|e| e.to_string())?
        .result)
}

/// `apf field`: the sampled field as JSON or CSV text.
pub(super) fn run_field(
    file: &Path,
    nx: usize,
    ny: usize,
    field: FieldChoice,
    target: Option<&[f64]>,
    overrides: &[String],
    format: FieldFormat,
) -> Result<String, String> {
    use crate::field::FieldKind;
    use crate::raster::sample_field;
    let kind = match field {
        FieldChoice::Traditional => FieldKind::Traditional,
        FieldChoice::Improved => FieldKind::Improved,
        FieldChoice::Bounded => FieldKind::Bounded,
    };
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
    if format == FieldFormat::Csv {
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
        "field": clap::ValueEnum::to_possible_value(&field).map(|v| v.get_name().to_string()),
        "target": [target.x, target.y],
        "potential": g.potential.iter().map(|&v| finite(v)).collect::<Vec<_>>(),
        "force": g.force.iter().map(|&v| finite(v)).collect::<Vec<_>>(),
    });
    Ok(value.to_string())
}

pub(super) fn point_arg(what: &str, v: Option<Vec<f64>>) -> Result<Option<glam::DVec2>, String> {
    match v.as_deref() {
        None => Ok(None),
        Some([x, y]) if x.is_finite() && y.is_finite() => Ok(Some(glam::DVec2::new(*x, *y))),
        Some(other) => Err(format!(
            "--{what} must be two finite numbers x,y, got {other:?}"
        )),
    }
}
