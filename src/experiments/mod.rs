//! The paper's section 4 experiments, as reusable runners (native only: they use threads).
//!
//! - [`table2`]: Table 2, traditional / improved APF / RRT on every scenario.
//! - [`ablation`]: all eight toggle combinations on every scenario.
//! - [`steps`]: adaptive vs fixed 0.1 m vs fixed 0.5 m steps (section 3.3).
//! - [`sensitivity`]: the k_att x k_rep grid and the rho0 sweep on S5 (section 4.6).
//! - [`robustness`]: seeded random fields and Gaussian obstacle noise on S5 (section 4.7).
//! - [`density`]: ours, the clutter-density sweep of every planner with the length ratio.
//! - [`ours`]: ours, leave-one-out ablation of the robust and guided toggles.
//! - [`report`]: regenerate `RESULTS.md` and the `results/` tables and figures.
//!
//! Every runner returns [`Table`]s (markdown, CSV or JSON) plus the data its figure needs.
//! Trials run on a rayon pool of `jobs` threads and are collected in input order, so a
//! parallel run gives the same tables as `jobs = 1` (planning times aside).

pub mod ablation;
pub mod barn;
pub mod crowd;
pub mod crowdnav;
pub mod density;
pub mod dynabarn;
pub mod figures;
pub mod looping;
pub mod maps;
pub mod ours;
pub mod report;
pub mod robustness;
pub mod sensitivity;
pub mod steps;
pub mod table2;
pub mod vehicle;

use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde_json::{json, Map, Value};

use crate::error::Error;
use crate::scenario::Scenario;

/// One table cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Free text.
    Text(String),
    /// A number shown with `digits` decimals.
    Num(f64, usize),
    /// `mean ± std` with `digits` decimals.
    MeanStd(f64, f64, usize),
    /// No value (a failure: the paper's "—").
    Missing,
}

impl Cell {
    /// A text cell.
    pub fn text(s: impl Into<String>) -> Self {
        Cell::Text(s.into())
    }

    fn display(&self) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Num(v, d) => format!("{v:.d$}", d = *d),
            Cell::MeanStd(m, s, d) => format!("{m:.d$} ± {s:.d$}", d = *d),
            Cell::Missing => "—".into(),
        }
    }
}

/// A column: a snake_case key (CSV, JSON) and a title (markdown).
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Machine name.
    pub key: &'static str,
    /// Human title.
    pub title: &'static str,
    /// Planning times: differ run to run, masked when tables are compared.
    pub volatile: bool,
}

/// Shorthand for a column.
pub const fn col(key: &'static str, title: &'static str) -> Column {
    Column {
        key,
        title,
        volatile: false,
    }
}

/// Shorthand for a timing column.
pub const fn time_col(key: &'static str, title: &'static str) -> Column {
    Column {
        key,
        title,
        volatile: true,
    }
}

/// A result table.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// File stem and section name (`table2`, `sensitivity_gains`, ...).
    pub name: String,
    /// Caption.
    pub title: String,
    /// Columns.
    pub columns: Vec<Column>,
    /// Rows of cells, one per column.
    pub rows: Vec<Vec<Cell>>,
}

/// Output format of the experiment subcommands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// GitHub markdown tables.
    Markdown,
    /// Comma-separated values with a header row (mean/std split into `_mean`/`_std`).
    Csv,
    /// An array of row objects.
    Json,
}

impl Table {
    /// Markdown; with `mask`, timing cells are replaced by `~` (for comparisons).
    #[must_use]
    pub fn markdown(&self, mask: bool) -> String {
        let mut out = format!("**{}**\n\n|", self.title);
        for c in &self.columns {
            out += &format!(" {} |", c.title);
        }
        out += "\n|";
        for (i, _) in self.columns.iter().enumerate() {
            out += if i < 2 { "---|" } else { "---:|" };
        }
        out += "\n";
        for row in &self.rows {
            out += "|";
            for (c, cell) in self.columns.iter().zip(row) {
                let text = if mask && c.volatile && *cell != Cell::Missing {
                    "~".to_string()
                } else {
                    cell.display()
                };
                out += &format!(" {text} |");
            }
            out += "\n";
        }
        out
    }

    /// CSV with a header row.
    #[must_use]
    pub fn csv(&self) -> String {
        let splits: Vec<bool> = (0..self.columns.len())
            .map(|i| self.rows.iter().any(|r| matches!(r[i], Cell::MeanStd(..))))
            .collect();
        let mut head = Vec::new();
        for (c, split) in self.columns.iter().zip(&splits) {
            if *split {
                head.push(format!("{}_mean", c.key));
                head.push(format!("{}_std", c.key));
            } else {
                head.push(c.key.to_string());
            }
        }
        let mut out = head.join(",") + "\n";
        for row in &self.rows {
            let mut cells = Vec::new();
            for (cell, split) in row.iter().zip(&splits) {
                let quote = |s: &str| {
                    if s.contains([',', '"', '\n']) {
                        format!("\"{}\"", s.replace('"', "\"\""))
                    } else {
                        s.to_string()
                    }
                };
                match (cell, split) {
                    (Cell::MeanStd(m, s, _), _) => {
                        cells.push(format!("{m}"));
                        cells.push(format!("{s}"));
                    }
                    (Cell::Missing, true) => {
                        cells.push(String::new());
                        cells.push(String::new());
                    }
                    (Cell::Missing, false) => cells.push(String::new()),
                    (Cell::Num(v, _), _) => cells.push(format!("{v}")),
                    (Cell::Text(t), _) => cells.push(quote(t)),
                }
            }
            out += &(cells.join(",") + "\n");
        }
        out
    }

    /// JSON: `{"name", "title", "rows": [{key: value}]}`; mean/std as `{"mean", "std"}`,
    /// failures as `null`.
    #[must_use]
    pub fn json(&self) -> Value {
        let rows: Vec<Value> = self
            .rows
            .iter()
            .map(|row| {
                let mut m = Map::new();
                for (c, cell) in self.columns.iter().zip(row) {
                    let v = match cell {
                        Cell::Text(t) => json!(t),
                        Cell::Num(v, _) => json!(v),
                        Cell::MeanStd(m, s, _) => json!({"mean": m, "std": s}),
                        Cell::Missing => Value::Null,
                    };
                    m.insert(c.key.to_string(), v);
                }
                Value::Object(m)
            })
            .collect();
        json!({"name": self.name, "title": self.title, "rows": rows})
    }
}

/// Render several tables in one format.
#[must_use]
pub fn render(tables: &[Table], format: Format) -> String {
    match format {
        Format::Markdown => tables
            .iter()
            .map(|t| t.markdown(false))
            .collect::<Vec<_>>()
            .join("\n"),
        Format::Csv => tables
            .iter()
            .map(|t| {
                if tables.len() > 1 {
                    format!("# {}\n{}", t.name, t.csv())
                } else {
                    t.csv()
                }
            })
            .collect::<Vec<_>>()
            .join("\n"),
        Format::Json => {
            let v: Vec<Value> = tables.iter().map(Table::json).collect();
            serde_json::to_string_pretty(&if v.len() == 1 { v[0].clone() } else { json!(v) })
                .unwrap_or_default()
        }
    }
}

/// Write `<name>.md`, `<name>.csv` and `<name>.json` of every table into `dir`.
pub fn write_tables(dir: &Path, tables: &[Table]) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    for t in tables {
        std::fs::write(dir.join(format!("{}.md", t.name)), t.markdown(false))?;
        std::fs::write(dir.join(format!("{}.csv", t.name)), t.csv())?;
        std::fs::write(
            dir.join(format!("{}.json", t.name)),
            serde_json::to_string_pretty(&t.json()).unwrap_or_default() + "\n",
        )?;
    }
    Ok(())
}

/// Mean and sample standard deviation (0 for fewer than two values); `None` when empty.
#[must_use]
pub fn mean_std(values: &[f64]) -> Option<(f64, f64)> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    if values.len() < 2 {
        return Some((mean, 0.0));
    }
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    Some((mean, var.sqrt()))
}

/// A `MeanStd` cell, or `Missing` for no values.
#[must_use]
pub fn mean_std_cell(values: &[f64], digits: usize) -> Cell {
    mean_std(values).map_or(Cell::Missing, |(m, s)| Cell::MeanStd(m, s, digits))
}

/// Shared settings of every runner.
#[derive(Debug, Clone, Copy)]
pub struct RunOptions {
    /// Worker threads; 1 runs serially on the calling thread.
    pub jobs: usize,
    /// Show a progress bar on stderr (hidden anyway when stderr is not a terminal).
    pub progress: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            jobs: std::thread::available_parallelism().map_or(1, |n| n.get()),
            progress: true,
        }
    }
}

/// Map `f` over `items` on `opts.jobs` threads, keeping input order, with a progress bar.
pub fn run_all<T: Sync, R: Send>(
    label: &str,
    items: &[T],
    opts: RunOptions,
    f: impl Fn(&T) -> R + Sync + Send,
) -> Vec<R> {
    let bar = if opts.progress {
        ProgressBar::new(items.len() as u64)
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{prefix:>12} [{bar:30}] {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_prefix(label.to_string());
    let step = |t: &T| {
        let r = f(t);
        bar.inc(1);
        r
    };
    let out = if opts.jobs <= 1 {
        items.iter().map(step).collect()
    } else {
        match rayon::ThreadPoolBuilder::new()
            .num_threads(opts.jobs)
            .build()
        {
            Ok(pool) => pool.install(|| items.par_iter().map(step).collect()),
            Err(_) => items.iter().map(step).collect(),
        }
    };
    bar.finish_and_clear();
    out
}

/// Load every static `*.json` scenario of `dir`, sorted by file name; the stem names it. Scenes
/// with moving obstacles (ours) are left to `apf vehicle`: the paper's experiments are about a
/// static world.
pub fn load_dir(dir: &Path) -> Result<Vec<(String, Scenario)>, String> {
    Ok(load_all(dir)?
        .into_iter()
        .filter(|(_, s)| !s.moving())
        .collect())
}

/// Every `*.json` scenario of `dir`, moving ones included, sorted by file name.
pub fn load_all(dir: &Path) -> Result<Vec<(String, Scenario)>, String> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: cannot read: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(format!("{}: no *.json scenario files", dir.display()));
    }
    files
        .iter()
        .map(|p| {
            let text = std::fs::read_to_string(p)
                .map_err(|e| format!("{}: cannot read: {e}", p.display()))?;
            let s =
                Scenario::from_json(&text).map_err(|e: Error| format!("{}: {e}", p.display()))?;
            let stem = p
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .to_string();
            Ok((stem, s))
        })
        .collect()
}

/// `"S5"` from `"s5_complex"`; the stem itself otherwise.
#[must_use]
pub fn short_name(stem: &str) -> String {
    match stem.split('_').next() {
        Some(p) if p.len() <= 3 && p.starts_with('s') => p.to_uppercase(),
        _ => stem.to_string(),
    }
}
