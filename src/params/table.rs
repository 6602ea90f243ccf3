//! Each parameter declared once: `declare_params!` turns one line per parameter (its doc,
//! type, default, how its number is read, and how the page shows it) into `Params`, its
//! `Default`, `PARAM_NAMES`, `PARAM_INFO`, `get` and `assign` (the declarations are in
//! `params/mod.rs`).

use serde::Serialize;

use crate::error::Error;

/// How a parameter's number is read (by `Params::set`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Kind {
    /// Any number; `Params::validate` bounds it.
    Real,
    /// A whole number from 1 to `max`.
    Count {
        /// The largest.
        max: usize,
    },
    /// A whole number from `min` to `max`.
    Whole {
        /// The smallest.
        min: usize,
        /// The largest.
        max: usize,
    },
}

/// One parameter as the page and the help show it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParamInfo {
    /// The scenario format's JSON name (also `--param NAME=...` and `setParam`).
    pub name: &'static str,
    /// The group the page lists it under (English; the page translates it).
    pub group: &'static str,
    /// A short label (English; the page translates it).
    pub label: &'static str,
    /// Its unit ("m", "rad/s", ...; "—" when it has none).
    pub unit: &'static str,
    /// How its number is read (`kind`, with `min` / `max` for whole numbers).
    #[serde(flatten)]
    pub kind: Kind,
    /// The page's slider: lowest, highest, step (the planner validates every value itself).
    pub slider: [f64; 3],
    /// Whether the slider's top position means "unlimited" (stored as infinity).
    pub unlimited: bool,
}

/// A parameter's Rust type: how its value reads as a number and from one.
pub(super) trait Value: Copy {
    fn number(self) -> f64;
    fn read(name: &str, value: f64, kind: Kind) -> Result<Self, Error>;
}

impl Value for f64 {
    fn number(self) -> f64 {
        self
    }

    fn read(_: &str, value: f64, _: Kind) -> Result<Self, Error> {
        Ok(value)
    }
}

impl Value for usize {
    fn number(self) -> f64 {
        self as f64
    }

    fn read(name: &str, value: f64, kind: Kind) -> Result<Self, Error> {
        match kind {
            Kind::Count { max } => to_count(name, value, max),
            Kind::Whole { min, max } => to_whole(name, value, min, max),
            Kind::Real => to_whole(name, value, 0, usize::MAX),
        }
    }
}

impl Value for u64 {
    fn number(self) -> f64 {
        self as f64
    }

    fn read(name: &str, value: f64, kind: Kind) -> Result<Self, Error> {
        usize::read(name, value, kind).map(|v| v as u64)
    }
}

/// [`Error::Param`]: parameter `name` cannot be `value`, for `reason`.
pub(crate) fn bad(name: &str, value: f64, reason: impl Into<String>) -> Error {
    Error::Param {
        name: name.to_string(),
        value,
        reason: reason.into(),
    }
}

fn to_whole(name: &str, value: f64, min: usize, max: usize) -> Result<usize, Error> {
    if !value.is_finite() || value.fract() != 0.0 {
        return Err(bad(name, value, "must be a whole number"));
    }
    if value < min as f64 || value > max as f64 {
        return Err(bad(name, value, format!("must be between {min} and {max}")));
    }
    Ok(value as usize)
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

/// The parameters from one declaration each:
/// `/// doc` `name: type = default, kind, group, label, unit, [slider lo, hi, step] (unlimited)?;`
macro_rules! declare_params {
    ($(
        $(#[$attr:meta])*
        $name:ident: $ty:ty = $default:expr, $kind:expr,
            $group:literal, $label:literal, $unit:literal, [$lo:expr, $hi:expr, $step:expr]
            $($unlimited:ident)?;
    )*) => {
        /// All planner parameters. Field names are the scenario format's JSON names.
        ///
        /// Defaults are paper Table 1; RRT's own three have no Table 1 value and are ours.
        #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
        #[serde(default, deny_unknown_fields)]
        pub struct Params {
            $( $(#[$attr])* pub $name: $ty, )*
        }

        impl Default for Params {
            fn default() -> Self {
                Self { $( $name: $default, )* }
            }
        }

        /// Every parameter name, in documentation order.
        pub const PARAM_NAMES: [&str; PARAM_COUNT] = [$( stringify!($name) ),*];

        /// How many parameters there are.
        const PARAM_COUNT: usize = [$( stringify!($name) ),*].len();

        /// Every parameter as the page and the help show it, in [`PARAM_NAMES`]'s order.
        pub const PARAM_INFO: [ParamInfo; PARAM_COUNT] = [$(
            ParamInfo {
                name: stringify!($name),
                group: $group,
                label: $label,
                unit: $unit,
                kind: $kind,
                slider: [$lo, $hi, $step],
                unlimited: declare_params!(@unlimited $($unlimited)?),
            }
        ),*];

        impl Params {
            /// The value of parameter `name`, or [`Error::UnknownParam`] (listing
            /// [`PARAM_NAMES`]).
            pub fn get(&self, name: &str) -> Result<f64, Error> {
                match name {
                    $( stringify!($name) => Ok(table::Value::number(self.$name)), )*
                    other => Err(Error::unknown_param(other)),
                }
            }

            /// Set one parameter without validating the set (the whole-number checks apply).
            fn assign(&mut self, name: &str, value: f64) -> Result<(), Error> {
                match name {
                    $( stringify!($name) => self.$name = <$ty as table::Value>::read(name, value, $kind)?, )*
                    other => return Err(Error::unknown_param(other)),
                }
                Ok(())
            }
        }
    };
    (@unlimited unlimited) => { true };
    (@unlimited) => { false };
}

pub(super) use declare_params;
