//! Planner parameters (paper Table 1) and the three improvement toggles.
//!
//! - [`Params`]: every tunable number, with Table 1 defaults and the JSON names of the scenario
//!   format; [`Params::set`] changes one by name, [`Params::validate`] checks ranges.
//! - [`Improvements`]: the three switches (`field`, `subgoal`, `adaptive`).
//! - [`limits`]: the documented hard limits enforced on every input.

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// Hard limits: anything beyond them is rejected with [`Error::Limit`] or [`Error::Param`].
pub mod limits {
    /// Largest absolute value of a coordinate, radius or length in a scene.
    pub const MAX_COORD: f64 = 1e7;
    /// Most obstacles a scene may hold.
    pub const MAX_OBSTACLES: usize = 200_000;
    /// Largest `max_iterations`.
    pub const MAX_ITERATIONS: usize = 1_000_000;
    /// Largest `rrt_max_samples`.
    pub const MAX_RRT_SAMPLES: usize = 200_000;
    /// Largest field-sampling grid side (cells per axis).
    pub const MAX_GRID: usize = 2048;
    /// Largest gain (`k_att`, `k_rep`).
    pub const MAX_GAIN: f64 = 1e6;
    /// Largest distance-factor exponent `n`.
    pub const MAX_N: f64 = 10.0;
    /// Largest trap window `K` and escape-step budget.
    pub const MAX_WINDOW: usize = 100_000;
}

/// All planner parameters. Field names are the scenario format's JSON names.
///
/// Defaults are paper Table 1; RRT's own three have no Table 1 value and are ours.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// Attractive gain, Eq. (1)-(2).
    pub k_att: f64,
    /// Repulsive gain, Eq. (3)-(8).
    pub k_rep: f64,
    /// Obstacle influence radius rho0 (m), measured from the obstacle surface.
    pub rho0: f64,
    /// Distance-factor exponent n of the improved field, Eq. (5)-(8).
    pub n: f64,
    /// Smallest adaptive step delta_min (m), Eq. (11).
    pub step_min: f64,
    /// Largest adaptive step delta_max (m), Eq. (11).
    pub step_max: f64,
    /// Step used when the adaptive step is off (m).
    pub step_fixed: f64,
    /// Iteration budget N_max of Algorithm 1.
    pub max_iterations: usize,
    /// Goal-reaching threshold d_goal (m).
    pub goal_tolerance: f64,
    /// Trap-detection window K (steps), Eq. (9).
    pub trap_window: usize,
    /// Trap-detection threshold epsilon_trap (m), Eq. (9).
    pub trap_threshold: f64,
    /// Sub-goal distance d_sub (m), Eq. (10); Table 1 gives 1.5 rho0 = 4.5.
    pub subgoal_distance: f64,
    /// Escape-step budget N_esc before the original goal is restored.
    pub max_escape_steps: usize,
    /// RRT extend step (m).
    pub rrt_step: f64,
    /// RRT probability of sampling the goal instead of a uniform point.
    pub rrt_goal_bias: f64,
    /// RRT sample budget.
    pub rrt_max_samples: usize,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            k_att: 5.0,
            k_rep: 80.0,
            rho0: 3.0,
            n: 2.0,
            step_min: 0.1,
            step_max: 0.5,
            step_fixed: 0.1,
            max_iterations: 3000,
            goal_tolerance: 0.5,
            trap_window: 10,
            trap_threshold: 0.5,
            subgoal_distance: 4.5,
            max_escape_steps: 200,
            rrt_step: 0.5,
            rrt_goal_bias: 0.1,
            rrt_max_samples: 20_000,
        }
    }
}

/// Every parameter name, in documentation order.
pub const PARAM_NAMES: [&str; 16] = [
    "k_att",
    "k_rep",
    "rho0",
    "n",
    "step_min",
    "step_max",
    "step_fixed",
    "max_iterations",
    "goal_tolerance",
    "trap_window",
    "trap_threshold",
    "subgoal_distance",
    "max_escape_steps",
    "rrt_step",
    "rrt_goal_bias",
    "rrt_max_samples",
];

fn bad(name: &str, value: f64, reason: impl Into<String>) -> Error {
    Error::Param {
        name: name.to_string(),
        value,
        reason: reason.into(),
    }
}

fn to_count(name: &str, value: f64, max: usize) -> Result<usize, Error> {
    if !value.is_finite() {
        return Err(bad(name, value, "must be a finite whole number"));
    }
    if value.fract() != 0.0 {
        return Err(bad(name, value, "must be a whole number"));
    }
    if value < 1.0 || value > max as f64 {
        return Err(bad(name, value, format!("must be between 1 and {max}")));
    }
    Ok(value as usize)
}

impl Params {
    /// The value of parameter `name`, or [`Error::UnknownParam`].
    pub fn get(&self, name: &str) -> Result<f64, Error> {
        Ok(match name {
            "k_att" => self.k_att,
            "k_rep" => self.k_rep,
            "rho0" => self.rho0,
            "n" => self.n,
            "step_min" => self.step_min,
            "step_max" => self.step_max,
            "step_fixed" => self.step_fixed,
            "max_iterations" => self.max_iterations as f64,
            "goal_tolerance" => self.goal_tolerance,
            "trap_window" => self.trap_window as f64,
            "trap_threshold" => self.trap_threshold,
            "subgoal_distance" => self.subgoal_distance,
            "max_escape_steps" => self.max_escape_steps as f64,
            "rrt_step" => self.rrt_step,
            "rrt_goal_bias" => self.rrt_goal_bias,
            "rrt_max_samples" => self.rrt_max_samples as f64,
            other => return Err(Error::UnknownParam(other.to_string())),
        })
    }

    /// Set parameter `name` to `value`, then validate the whole set.
    ///
    /// On error `self` is left unchanged, so a rejected edit never loses the last good values.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), Error> {
        let mut next = *self;
        match name {
            "k_att" => next.k_att = value,
            "k_rep" => next.k_rep = value,
            "rho0" => next.rho0 = value,
            "n" => next.n = value,
            "step_min" => next.step_min = value,
            "step_max" => next.step_max = value,
            "step_fixed" => next.step_fixed = value,
            "max_iterations" => {
                next.max_iterations = to_count(name, value, limits::MAX_ITERATIONS)?
            }
            "goal_tolerance" => next.goal_tolerance = value,
            "trap_window" => next.trap_window = to_count(name, value, limits::MAX_WINDOW)?,
            "trap_threshold" => next.trap_threshold = value,
            "subgoal_distance" => next.subgoal_distance = value,
            "max_escape_steps" => {
                next.max_escape_steps = to_count(name, value, limits::MAX_WINDOW)?
            }
            "rrt_step" => next.rrt_step = value,
            "rrt_goal_bias" => next.rrt_goal_bias = value,
            "rrt_max_samples" => {
                next.rrt_max_samples = to_count(name, value, limits::MAX_RRT_SAMPLES)?
            }
            other => return Err(Error::UnknownParam(other.to_string())),
        }
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Every range problem in this parameter set (empty when valid).
    #[must_use]
    pub fn problems(&self) -> Vec<Error> {
        let mut errors = Vec::new();
        let positive = |name: &str, v: f64, max: f64, errors: &mut Vec<Error>| {
            if !v.is_finite() {
                errors.push(bad(name, v, "must be a finite number"));
            } else if v <= 0.0 {
                errors.push(bad(name, v, "must be > 0"));
            } else if v > max {
                errors.push(bad(name, v, format!("must be at most {max:e}")));
            }
        };
        positive("k_att", self.k_att, limits::MAX_GAIN, &mut errors);
        positive("k_rep", self.k_rep, limits::MAX_GAIN, &mut errors);
        positive("rho0", self.rho0, limits::MAX_COORD, &mut errors);
        if !self.n.is_finite() || self.n < 1.0 || self.n > limits::MAX_N {
            errors.push(bad(
                "n",
                self.n,
                format!(
                    "must be between 1 and {} (Theorem 1 needs n >= 2)",
                    limits::MAX_N
                ),
            ));
        }
        positive("step_min", self.step_min, limits::MAX_COORD, &mut errors);
        positive("step_max", self.step_max, limits::MAX_COORD, &mut errors);
        positive(
            "step_fixed",
            self.step_fixed,
            limits::MAX_COORD,
            &mut errors,
        );
        if self.step_min.is_finite() && self.step_max.is_finite() && self.step_min > self.step_max {
            errors.push(Error::StepRange {
                step_min: self.step_min,
                step_max: self.step_max,
            });
        }
        let count = |name: &str, v: usize, max: usize, errors: &mut Vec<Error>| {
            if v == 0 || v > max {
                errors.push(bad(name, v as f64, format!("must be between 1 and {max}")));
            }
        };
        count(
            "max_iterations",
            self.max_iterations,
            limits::MAX_ITERATIONS,
            &mut errors,
        );
        positive(
            "goal_tolerance",
            self.goal_tolerance,
            limits::MAX_COORD,
            &mut errors,
        );
        count(
            "trap_window",
            self.trap_window,
            limits::MAX_WINDOW,
            &mut errors,
        );
        positive(
            "trap_threshold",
            self.trap_threshold,
            limits::MAX_COORD,
            &mut errors,
        );
        positive(
            "subgoal_distance",
            self.subgoal_distance,
            limits::MAX_COORD,
            &mut errors,
        );
        count(
            "max_escape_steps",
            self.max_escape_steps,
            limits::MAX_WINDOW,
            &mut errors,
        );
        positive("rrt_step", self.rrt_step, limits::MAX_COORD, &mut errors);
        if !self.rrt_goal_bias.is_finite() || !(0.0..=1.0).contains(&self.rrt_goal_bias) {
            errors.push(bad(
                "rrt_goal_bias",
                self.rrt_goal_bias,
                "must be a probability in [0, 1]",
            ));
        }
        count(
            "rrt_max_samples",
            self.rrt_max_samples,
            limits::MAX_RRT_SAMPLES,
            &mut errors,
        );
        errors
    }

    /// `Ok` when every parameter is in range, else the problem(s).
    pub fn validate(&self) -> Result<(), Error> {
        Error::from_list(self.problems())
    }
}

/// The three improvements of the paper, each independently switchable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Improvements {
    /// Goal-distance-weighted repulsive field, Eq. (5)-(8).
    pub field: bool,
    /// Trap detection (Eq. 9) plus virtual sub-goal escape (Eq. 10).
    pub subgoal: bool,
    /// Adaptive step size, Eq. (11).
    pub adaptive: bool,
}

impl Improvements {
    /// Classic APF: all three off.
    pub const TRADITIONAL: Self = Self {
        field: false,
        subgoal: false,
        adaptive: false,
    };
    /// The paper's method: all three on.
    pub const IMPROVED: Self = Self {
        field: true,
        subgoal: true,
        adaptive: true,
    };

    /// All eight combinations, in binary order (field is the high bit).
    #[must_use]
    pub fn all_combinations() -> [Self; 8] {
        let mut out = [Self::TRADITIONAL; 8];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = Self {
                field: i & 4 != 0,
                subgoal: i & 2 != 0,
                adaptive: i & 1 != 0,
            };
        }
        out
    }

    /// Parse `"field,subgoal,adaptive"` (any subset, any order) or `"none"`.
    pub fn parse_list(text: &str) -> Result<Self, Error> {
        let mut out = Self::TRADITIONAL;
        let text = text.trim();
        if text.is_empty() || text == "none" {
            return Ok(out);
        }
        for part in text.split(',') {
            match part.trim() {
                "field" => out.field = true,
                "subgoal" => out.subgoal = true,
                "adaptive" => out.adaptive = true,
                "all" => out = Self::IMPROVED,
                other => {
                    return Err(Error::Invalid(format!(
                        "unknown improvement `{other}`; use field, subgoal, adaptive, all or none"
                    )))
                }
            }
        }
        Ok(out)
    }

    /// A short label: `traditional`, `improved`, or the list of what is on (`field+adaptive`).
    #[must_use]
    pub fn label(&self) -> String {
        if *self == Self::TRADITIONAL {
            return "traditional".into();
        }
        if *self == Self::IMPROVED {
            return "improved".into();
        }
        let mut parts = Vec::new();
        if self.field {
            parts.push("field");
        }
        if self.subgoal {
            parts.push("subgoal");
        }
        if self.adaptive {
            parts.push("adaptive");
        }
        parts.join("+")
    }
}
