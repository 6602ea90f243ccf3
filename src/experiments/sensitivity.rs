//! Parameter sensitivity on one scenario (section 4.6; the paper uses S5): the gain grid
//! k_att in {1, 2, 3, 5, 7, 10} x k_rep in {50, 80, 100, 150, 200}, and rho0 from 2.0 to
//! 5.0 m in 0.5 m steps (with d_sub = 1.5 rho0, as Table 1 defines it), improved APF.

use super::{col, run_all, Cell, RunOptions, Table};
use crate::params::Toggles;
use crate::planners::plan;
use crate::scenario::Scenario;

/// k_att values of the grid.
pub const K_ATT: [f64; 6] = [1.0, 2.0, 3.0, 5.0, 7.0, 10.0];
/// k_rep values of the grid.
pub const K_REP: [f64; 5] = [50.0, 80.0, 100.0, 150.0, 200.0];
/// rho0 values of the sweep.
pub const RHO0: [f64; 7] = [2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0];

/// One grid cell: the varied values, success and path length (when reached).
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// k_att used.
    pub k_att: f64,
    /// k_rep used.
    pub k_rep: f64,
    /// rho0 used.
    pub rho0: f64,
    /// Outcome name.
    pub outcome: &'static str,
    /// Path length when reached.
    pub length: Option<f64>,
}

fn run_point(base: &Scenario, k_att: f64, k_rep: f64, rho0: f64) -> Point {
    let mut s = base.clone();
    s.params.k_att = k_att;
    s.params.k_rep = k_rep;
    s.params.rho0 = rho0;
    if rho0 != base.params.rho0 {
        s.params.subgoal_distance = 1.5 * rho0;
    }
    match plan(&s, Toggles::IMPROVED) {
        Ok(r) => Point {
            k_att,
            k_rep,
            rho0,
            outcome: r.outcome.as_str(),
            length: r.metrics.success.then_some(r.metrics.length),
        },
        Err(_) => Point {
            k_att,
            k_rep,
            rho0,
            outcome: "invalid",
            length: None,
        },
    }
}

/// Run the gain grid and the rho0 sweep on `scenario` (named `name` in captions).
pub fn run(
    name: &str,
    scenario: &Scenario,
    opts: RunOptions,
) -> (Vec<Table>, Vec<Point>, Vec<Point>) {
    let p = scenario.params;
    let mut jobs: Vec<(f64, f64, f64)> = Vec::new();
    for a in K_ATT {
        for r in K_REP {
            jobs.push((a, r, p.rho0));
        }
    }
    for rho in RHO0 {
        jobs.push((p.k_att, p.k_rep, rho));
    }
    let all = run_all("sensitivity", &jobs, opts, |&(a, r, rho)| {
        run_point(scenario, a, r, rho)
    });
    let (grid, sweep) = all.split_at(K_ATT.len() * K_REP.len());
    let row = |pt: &Point| {
        vec![
            Cell::Num(pt.k_att, 1),
            Cell::Num(pt.k_rep, 0),
            Cell::Num(pt.rho0, 1),
            Cell::text(pt.outcome),
            pt.length.map_or(Cell::Missing, |l| Cell::Num(l, 2)),
        ]
    };
    let columns = vec![
        col("k_att", "k_att"),
        col("k_rep", "k_rep"),
        col("rho0", "rho0 (m)"),
        col("outcome", "Outcome"),
        col("length", "Length (m)"),
    ];
    let ok_grid = grid.iter().filter(|p| p.length.is_some()).count();
    let ok_sweep = sweep.iter().filter(|p| p.length.is_some()).count();
    let tables = vec![
        Table {
            name: "sensitivity_gains".into(),
            title: format!(
                "Sensitivity on {name}: k_att x k_rep, improved APF ({ok_grid} of {} reach the goal)",
                grid.len()
            ),
            columns: columns.clone(),
            rows: grid.iter().map(row).collect(),
        },
        Table {
            name: "sensitivity_rho0".into(),
            title: format!(
                "Sensitivity on {name}: influence radius rho0 (d_sub = 1.5 rho0), improved APF ({ok_sweep} of {} reach the goal)",
                sweep.len()
            ),
            columns,
            rows: sweep.iter().map(row).collect(),
        },
    ];
    (tables, grid.to_vec(), sweep.to_vec())
}
