//! The crate's one error type.
//!
//! - [`Error`]: every way a scenario, a parameter or an edit can be rejected. Each message names
//!   the field and the offending value, so the CLI, the wasm API and the page can show it as is.

use std::fmt;

/// A 2-D point printed as `(x, y)` inside error messages.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pt(pub f64, pub f64);

impl fmt::Display for Pt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}, {})", self.0, self.1)
    }
}

/// Everything that can be wrong with an input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The text is not JSON, or not JSON of the scenario's shape (unknown key, wrong type).
    #[error("invalid scenario JSON: {0}")]
    Json(String),
    /// A number that must be finite is NaN or infinite.
    #[error("{field} must be a finite number, got {value}")]
    NonFinite {
        /// The field's path, e.g. `obstacles[2].radius`.
        field: String,
        /// What it holds.
        value: f64,
    },
    /// A coordinate or length beyond the supported magnitude.
    #[error("{field} = {} is beyond the supported magnitude of {limit:e}", num(*.value))]
    TooLarge {
        /// The field's path.
        field: String,
        /// What it holds.
        value: f64,
        /// The largest magnitude accepted.
        limit: f64,
    },
    /// An obstacle radius below zero.
    #[error("obstacles[{index}].radius must be >= 0, got {radius}")]
    NegativeRadius {
        /// The obstacle's index.
        index: usize,
        /// Its radius.
        radius: f64,
    },
    /// `bounds` is not `[xmin, ymin, xmax, ymax]` with a positive width and height.
    #[error("bounds must be [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax, got [{0}, {1}, {2}, {3}]")]
    InvalidBounds(f64, f64, f64, f64),
    /// Start or goal outside the scene's bounds.
    #[error("{what} {point} lies outside the bounds [{xmin}, {ymin}, {xmax}, {ymax}]")]
    OutsideBounds {
        /// `start` or `goal`.
        what: &'static str,
        /// Where it is.
        point: Pt,
        /// The bounds' left edge.
        xmin: f64,
        /// The bounds' bottom edge.
        ymin: f64,
        /// The bounds' right edge.
        xmax: f64,
        /// The bounds' top edge.
        ymax: f64,
    },
    /// Start or goal on or inside an obstacle's disc.
    #[error("{what} {point} lies inside obstacles[{index}] (centre {centre}, radius {radius})")]
    InsideObstacle {
        /// `start` or `goal`.
        what: &'static str,
        /// Where it is.
        point: Pt,
        /// The obstacle's index.
        index: usize,
        /// The obstacle's centre.
        centre: Pt,
        /// The obstacle's radius.
        radius: f64,
    },
    /// The goal sits exactly on an obstacle centre; Theorem 1 needs rho(q_goal, q_obs) > 0.
    #[error("goal {point} coincides with the centre of obstacles[{index}]; Theorem 1 needs the goal off every obstacle centre")]
    GoalAtObstacleCentre {
        /// The goal.
        point: Pt,
        /// The obstacle's index.
        index: usize,
    },
    /// A parameter outside its allowed range.
    #[error("parameter {name} = {}: {reason}", num(*.value))]
    Param {
        /// The parameter's name.
        name: String,
        /// The value given.
        value: f64,
        /// What it must be instead.
        reason: String,
    },
    /// `step_min` larger than `step_max`.
    #[error("step_min ({step_min}) must not exceed step_max ({step_max})")]
    StepRange {
        /// The smallest step (m).
        step_min: f64,
        /// The largest step (m).
        step_max: f64,
    },
    /// A parameter name that does not exist.
    #[error("unknown parameter `{name}`; known: {known}")]
    UnknownParam {
        /// The name asked for.
        name: String,
        /// Every parameter's name (`params::PARAM_NAMES`).
        known: String,
    },
    /// An obstacle index that does not exist.
    #[error("obstacle index {index} is out of range (the scene has {len} obstacles)")]
    IndexOutOfRange {
        /// The index asked for.
        index: usize,
        /// How many obstacles there are.
        len: usize,
    },
    /// More of something than the documented limit.
    #[error("{what}: {count} exceeds the limit of {limit}")]
    Limit {
        /// What is counted.
        what: &'static str,
        /// How many there are.
        count: usize,
        /// How many are allowed.
        limit: usize,
    },
    /// An argument outside its range that is not a planner parameter (grid size, improvement name...).
    #[error("{0}")]
    Invalid(String),
    /// Several problems found at once (scenario validation reports them all).
    #[error("{}", join(.0))]
    Many(Vec<Error>),
}

/// A number as a person would write it: plain for ordinary magnitudes, `1e300` for extreme ones.
#[must_use]
pub fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn join(errors: &[Error]) -> String {
    errors
        .iter()
        .map(|e| e.to_string())
        .collect::<Vec<_>>()
        .join("; ")
}

impl Error {
    /// Collapse a list of problems: `Ok` when empty, the single error, or [`Error::Many`].
    pub fn from_list(mut errors: Vec<Error>) -> Result<(), Error> {
        match errors.len() {
            0 => Ok(()),
            1 => Err(errors.remove(0)),
            _ => Err(Error::Many(errors)),
        }
    }

    /// The individual problems (one for a plain error, all of them for [`Error::Many`]).
    #[must_use]
    pub fn problems(&self) -> Vec<&Error> {
        match self {
            Error::Many(list) => list.iter().collect(),
            other => vec![other],
        }
    }
}
