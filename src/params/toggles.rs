//! The toggles: the paper's three improvements and the toggles of ours, their presets and
//! their registry (name, label, a sentence for a learner, whether it is ours).

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// Declares the toggles once, each as its doc, its field, its place in documentation order
/// (`@N`), whether it is the paper's or ours, its label and its sentence for a learner; from
/// this come the struct `Toggles` (fields in declaration order, which is the JSON keys' order;
/// ours default to off when a file leaves them out), `Toggles::TRADITIONAL`, the name lookup
/// behind `get` / `set`, and the registry `TOGGLE_INFO` with `OUR_TOGGLES` and `PAPER_TOGGLES`.
macro_rules! declare_toggles {
    ($($(#[doc = $doc:literal])* $field:ident @$place:literal $kind:ident: $label:literal,
        $description:literal;)*) => {
        toggles_struct! { [] $($(#[doc = $doc])* $field $kind;)* }

        /// How many toggles there are.
        const COUNT: usize = [$(stringify!($field)),*].len();

        /// The toggles as declared (in the struct's order).
        const DECLARED: [ToggleInfo; COUNT] = [$(ToggleInfo {
            name: stringify!($field),
            label: $label,
            description: $description,
            ours: toggles_struct!(@ours $kind),
        }),*];

        /// Each declared toggle's place in documentation order.
        const PLACES: [usize; COUNT] = [$($place),*];

        impl Toggles {
            /// Classic APF: all three off.
            pub const TRADITIONAL: Self = Self { $($field: false),* };

            /// The one place a toggle's name meets its field (`get` and `set` go through it).
            fn slot(&mut self, name: &str) -> Option<&mut bool> {
                match name {
                    $(stringify!($field) => Some(&mut self.$field),)*
                    _ => None,
                }
            }
        }
    };
}

/// `declare_toggles!`'s helper: the struct, one field at a time (ours with `serde(default)`).
macro_rules! toggles_struct {
    (@ours paper) => { false };
    (@ours ours) => { true };
    ([$($done:tt)*]) => {
        /// The toggles: the paper's three improvements plus ours, each independently switchable
        /// (JSON key `improvements`, flag `--improvements`). The `robust` and `guided` planners
        /// are presets over ours; with all of ours off the paper's Algorithm 1 runs unchanged.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct Toggles { $($done)* }
    };
    ([$($done:tt)*] $(#[doc = $doc:literal])* $field:ident paper; $($rest:tt)*) => {
        toggles_struct! { [$($done)* $(#[doc = $doc])* pub $field: bool,] $($rest)* }
    };
    ([$($done:tt)*] $(#[doc = $doc:literal])* $field:ident ours; $($rest:tt)*) => {
        toggles_struct! { [$($done)* $(#[doc = $doc])* #[serde(default)] pub $field: bool,] $($rest)* }
    };
}

declare_toggles! {
    /// Goal-distance-weighted repulsive field, Eq. (5)-(8).
    field @0 paper: "Improved repulsive field (Eq. 5-8)",
        "Repulsion is multiplied by the distance to the goal to the power n, so it vanishes at the goal (Theorem 1).";
    /// Trap detection (Eq. 9) plus virtual sub-goal escape (Eq. 10).
    subgoal @1 paper: "Virtual sub-goal escape (Eq. 9-10)",
        "When the robot stops making progress, a temporary goal beside it leads it out of the trap.";
    /// Adaptive step size, Eq. (11).
    adaptive @2 paper: "Adaptive step size (Eq. 11)",
        "Small steps next to obstacles, large steps in the open.";
    /// Ours: the goal-distance factor is bounded, `rho_g^n / (d^n + rho_g^n)`: still zero at the
    /// goal (Theorem 1), but never above the classic repulsion far away. Implies `field`'s form.
    bounded @3 ours: "Bounded goal-distance factor",
        "The goal-distance factor becomes rho_g^n / (d^n + rho_g^n): still zero at the goal, but never stronger than classic repulsion far away.";
    /// Ours: the bounds are walls: no step leaves them (a step that would is turned along the
    /// wall, and boundary following follows walls too). They do not repel: a wall next to the
    /// goal would bring back the paper's "goal non-reachable" problem.
    walls @5 ours: "Bounds are walls",
        "No step leaves the map; a step that would is turned along the wall.";
    /// Ours: sliding repulsion: repulsion acts only while the line of sight to the target is
    /// blocked, and then the summed push may only cancel the part of the attraction that heads
    /// into it, never push the vehicle back: it slides along obstacles instead of bouncing off
    /// (no new equilibria in front of obstacles, no detours where the way is clear).
    sliding @4 ours: "Sliding repulsion",
        "Obstacles act only when they block the line of sight to the target, and then only cancel the motion into them: the robot slides along instead of bouncing back.";
    /// Ours: oscillation suppression: a heading that turns by more than 60 degrees is averaged
    /// with the previous one, so the vehicle cannot flip back and forth.
    damping @6 ours: "Oscillation damping",
        "A heading that turns by more than 60 degrees is averaged with the previous one, so the path cannot zig-zag.";
    /// Ours: obstacles are inflated by `safety_margin` (paper section 5.1), and a step that would
    /// enter an inflated disc is turned along its tangent instead.
    inflate @7 ours: "Safety margin (inflated obstacles)",
        "Every disc is grown by safety_margin and no step enters a grown disc (paper section 5.1).";
    /// Ours: only obstacles within `sensing_radius` are known at each step (a vehicle's sensor).
    sensing @8 ours: "Limited sensing",
        "The robot knows only the obstacles within sensing_radius, like a real sensor.";
    /// Ours: when a sensed obstacle blocks the way to the goal, head for the tangent point of
    /// the sensed discs that minimises `|q - T| + |T - goal|` (TangentBug's motion to goal).
    tangent @9 ours: "Tangent heading (TangentBug)",
        "When an obstacle blocks the way, head for the edge of what is seen that promises the shortest way round.";
    /// Ours: escape a local minimum by following the obstacle boundary, leaving it only where a
    /// free ray reaches closer to the goal than any boundary point so far (TangentBug's leave
    /// rule); a closed loop proves the goal unreachable.
    follow @10 ours: "Boundary following (TangentBug leave rule)",
        "In a local minimum, follow the obstacle's edge and leave it only where the way to the goal gets shorter than ever before; a full loop proves the goal unreachable.";
    /// Ours: global guidance (the paper's section 5.2): attraction to the farthest visible
    /// waypoint of the shortest path among the (inflated) discs instead of the goal.
    waypoints @11 ours: "Global guidance (waypoints)",
        "Steer for the farthest visible point of the shortest path around the grown discs (paper section 5.2).";
}

/// The toggles' former name, kept so code written against it still builds.
pub type Improvements = Toggles;

/// One toggle for a learner: its name, a short label, what it does in plain words, and
/// whether it is ours (beyond the paper).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ToggleInfo {
    /// JSON / CLI name.
    pub name: &'static str,
    /// Short label.
    pub label: &'static str,
    /// What switching it on does.
    pub description: &'static str,
    /// Beyond the paper.
    pub ours: bool,
}

/// Every toggle in documentation order, the paper's three first (the page's checkboxes, the
/// CLI's help and the flat layout's order read this).
pub const TOGGLE_INFO: [ToggleInfo; COUNT] = in_documentation_order(DECLARED, PLACES);

/// The toggles of ours, by name, in documentation order.
pub const OUR_TOGGLES: [&str; COUNT - PAPER_COUNT] = names(true);

/// The paper's three toggles, by name.
pub const PAPER_TOGGLES: [&str; PAPER_COUNT] = names(false);

/// How many of the declared toggles are the paper's.
const PAPER_COUNT: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < COUNT {
        if !DECLARED[i].ours {
            n += 1;
        }
        i += 1;
    }
    n
};

/// `DECLARED` (in the struct's, and so the JSON keys', order) placed at each toggle's `@`
/// place; a place used twice or left out stops the build.
const fn in_documentation_order(
    declared: [ToggleInfo; COUNT],
    places: [usize; COUNT],
) -> [ToggleInfo; COUNT] {
    let mut out = declared;
    let mut taken = [false; COUNT];
    let mut i = 0;
    while i < COUNT {
        assert!(!taken[places[i]], "two toggles declared at one place");
        taken[places[i]] = true;
        out[places[i]] = declared[i];
        i += 1;
    }
    out
}

/// The names of ours (`true`) or the paper's (`false`), in documentation order.
const fn names<const N: usize>(ours: bool) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut i, mut n) = (0, 0);
    while i < COUNT {
        if TOGGLE_INFO[i].ours == ours {
            out[n] = TOGGLE_INFO[i].name;
            n += 1;
        }
        i += 1;
    }
    assert!(
        n == N,
        "a toggle list's length does not match the declarations"
    );
    out
}

impl Toggles {
    /// The paper's method: all three on.
    pub const IMPROVED: Self = Self {
        field: true,
        subgoal: true,
        adaptive: true,
        ..Self::TRADITIONAL
    };
    /// Ours, local: the improved field with a bounded factor, walls, damping, inflation, a
    /// limited sensor, TangentBug heading and boundary-following escape, adaptive step.
    pub const ROBUST: Self = Self {
        field: true,
        subgoal: false,
        adaptive: true,
        bounded: true,
        sliding: true,
        walls: true,
        damping: true,
        inflate: true,
        sensing: true,
        tangent: true,
        follow: true,
        waypoints: false,
    };
    /// Ours, global + local: the shortest path's waypoints with the APF keeping clearance, and
    /// boundary following as the fallback when a step cannot make progress.
    pub const GUIDED: Self = Self {
        field: true,
        subgoal: false,
        adaptive: true,
        bounded: true,
        sliding: true,
        walls: true,
        damping: true,
        inflate: true,
        sensing: false,
        tangent: false,
        follow: true,
        waypoints: true,
    };

    /// Whether any toggle beyond the paper is on (then the extended loop runs).
    #[must_use]
    pub fn beyond_paper(&self) -> bool {
        OUR_TOGGLES.iter().any(|n| self.get(n).unwrap_or(false))
    }

    /// A toggle by name (`field`, ..., `waypoints`), or `None` for an unknown name.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<bool> {
        let mut copy = *self;
        copy.slot(name).map(|on| *on)
    }

    /// Switch a toggle by name; errors for an unknown name.
    pub fn set(&mut self, name: &str, on: bool) -> Result<(), Error> {
        let Some(slot) = self.slot(name) else {
            return Err(Error::Invalid(format!(
                "unknown improvement `{name}`; use {}, {}",
                PAPER_TOGGLES.join(", "),
                OUR_TOGGLES.join(", ")
            )));
        };
        *slot = on;
        Ok(())
    }

    /// All eight combinations of the paper's three toggles, in binary order (field is the
    /// high bit); the toggles of ours are off.
    #[must_use]
    pub fn all_combinations() -> [Self; 8] {
        let mut out = [Self::TRADITIONAL; 8];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = Self {
                field: i & 4 != 0,
                subgoal: i & 2 != 0,
                adaptive: i & 1 != 0,
                ..Self::TRADITIONAL
            };
        }
        out
    }

    /// Parse a comma-separated list of toggle names (any subset, any order), the presets
    /// `all` (= improved), `improved`, `robust`, `guided`, or `none`.
    pub fn parse_list(text: &str) -> Result<Self, Error> {
        let mut out = Self::TRADITIONAL;
        let text = text.trim();
        if text.is_empty() || text == "none" {
            return Ok(out);
        }
        for part in text.split(',') {
            let part = part.trim();
            let preset = match part {
                "all" | "improved" => Some(Self::IMPROVED),
                "robust" => Some(Self::ROBUST),
                "guided" => Some(Self::GUIDED),
                _ => None,
            };
            if let Some(p) = preset {
                for name in PAPER_TOGGLES.iter().chain(OUR_TOGGLES.iter()) {
                    if p.get(name) == Some(true) {
                        out.set(name, true)?;
                    }
                }
                continue;
            }
            out.set(part, true).map_err(|_| {
                Error::Invalid(format!(
                    "unknown improvement `{part}`; use {}, {}, a preset (all, robust, guided) or none",
                    PAPER_TOGGLES.join(", "),
                    OUR_TOGGLES.join(", ")
                ))
            })?;
        }
        Ok(out)
    }

    /// A short label: `traditional`, `improved`, `robust`, `guided`, or the list of what is on
    /// (`field+adaptive`).
    #[must_use]
    pub fn label(&self) -> String {
        for (preset, name) in [
            (Self::TRADITIONAL, "traditional"),
            (Self::IMPROVED, "improved"),
            (Self::ROBUST, "robust"),
            (Self::GUIDED, "guided"),
        ] {
            if *self == preset {
                return name.into();
            }
        }
        PAPER_TOGGLES
            .iter()
            .chain(OUR_TOGGLES.iter())
            .filter(|n| self.get(n) == Some(true))
            .copied()
            .collect::<Vec<_>>()
            .join("+")
    }
}
