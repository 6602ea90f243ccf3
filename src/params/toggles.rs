//! The toggles: the paper's three improvements and the toggles of ours, their presets and
//! their registry (name, label, a sentence for a learner, whether it is ours).

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// The toggles: the paper's three improvements plus ours, each independently switchable (JSON
/// key `improvements`, flag `--improvements`, as before). The `robust` and `guided` planners
/// are presets over ours; with all of ours off the paper's Algorithm 1 runs unchanged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Toggles {
    /// Goal-distance-weighted repulsive field, Eq. (5)-(8).
    pub field: bool,
    /// Trap detection (Eq. 9) plus virtual sub-goal escape (Eq. 10).
    pub subgoal: bool,
    /// Adaptive step size, Eq. (11).
    pub adaptive: bool,
    /// Ours: the goal-distance factor is bounded, `rho_g^n / (d^n + rho_g^n)`: still zero at the
    /// goal (Theorem 1), but never above the classic repulsion far away. Implies `field`'s form.
    #[serde(default)]
    pub bounded: bool,
    /// Ours: the bounds are walls: no step leaves them (a step that would is turned along the
    /// wall, and boundary following follows walls too). They do not repel: a wall next to the
    /// goal would bring back the paper's "goal non-reachable" problem.
    #[serde(default)]
    pub walls: bool,
    /// Ours: sliding repulsion: repulsion acts only while the line of sight to the target is
    /// blocked, and then the summed push may only cancel the part of the attraction that heads
    /// into it, never push the vehicle back: it slides along obstacles instead of bouncing off
    /// (no new equilibria in front of obstacles, no detours where the way is clear).
    #[serde(default)]
    pub sliding: bool,
    /// Ours: oscillation suppression: a heading that turns by more than 60 degrees is averaged
    /// with the previous one, so the vehicle cannot flip back and forth.
    #[serde(default)]
    pub damping: bool,
    /// Ours: obstacles are inflated by `safety_margin` (paper section 5.1), and a step that would
    /// enter an inflated disc is turned along its tangent instead.
    #[serde(default)]
    pub inflate: bool,
    /// Ours: only obstacles within `sensing_radius` are known at each step (a vehicle's sensor).
    #[serde(default)]
    pub sensing: bool,
    /// Ours: when a sensed obstacle blocks the way to the goal, head for the tangent point of
    /// the sensed discs that minimises `|q - T| + |T - goal|` (TangentBug's motion to goal).
    #[serde(default)]
    pub tangent: bool,
    /// Ours: escape a local minimum by following the obstacle boundary, leaving it only where a
    /// free ray reaches closer to the goal than any boundary point so far (TangentBug's leave
    /// rule); a closed loop proves the goal unreachable.
    #[serde(default)]
    pub follow: bool,
    /// Ours: global guidance (the paper's section 5.2): attraction to the farthest visible
    /// waypoint of the shortest path among the (inflated) discs instead of the goal.
    #[serde(default)]
    pub waypoints: bool,
}

/// The toggles' former name, kept so code written against it still builds.
pub type Improvements = Toggles;

/// The toggles of ours, by name, in documentation order.
pub const OUR_TOGGLES: [&str; 9] = [
    "bounded",
    "sliding",
    "walls",
    "damping",
    "inflate",
    "sensing",
    "tangent",
    "follow",
    "waypoints",
];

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

/// Every toggle, the paper's three first (the page's checkboxes read this).
pub const TOGGLE_INFO: [ToggleInfo; 12] = [
    ToggleInfo { name: "field", label: "Improved repulsive field (Eq. 5-8)", description: "Repulsion is multiplied by the distance to the goal to the power n, so it vanishes at the goal (Theorem 1).", ours: false },
    ToggleInfo { name: "subgoal", label: "Virtual sub-goal escape (Eq. 9-10)", description: "When the robot stops making progress, a temporary goal beside it leads it out of the trap.", ours: false },
    ToggleInfo { name: "adaptive", label: "Adaptive step size (Eq. 11)", description: "Small steps next to obstacles, large steps in the open.", ours: false },
    ToggleInfo { name: "bounded", label: "Bounded goal-distance factor", description: "The goal-distance factor becomes rho_g^n / (d^n + rho_g^n): still zero at the goal, but never stronger than classic repulsion far away.", ours: true },
    ToggleInfo { name: "sliding", label: "Sliding repulsion", description: "Obstacles act only when they block the line of sight to the target, and then only cancel the motion into them: the robot slides along instead of bouncing back.", ours: true },
    ToggleInfo { name: "walls", label: "Bounds are walls", description: "No step leaves the map; a step that would is turned along the wall.", ours: true },
    ToggleInfo { name: "damping", label: "Oscillation damping", description: "A heading that turns by more than 60 degrees is averaged with the previous one, so the path cannot zig-zag.", ours: true },
    ToggleInfo { name: "inflate", label: "Safety margin (inflated obstacles)", description: "Every disc is grown by safety_margin and no step enters a grown disc (paper section 5.1).", ours: true },
    ToggleInfo { name: "sensing", label: "Limited sensing", description: "The robot knows only the obstacles within sensing_radius, like a real sensor.", ours: true },
    ToggleInfo { name: "tangent", label: "Tangent heading (TangentBug)", description: "When an obstacle blocks the way, head for the edge of what is seen that promises the shortest way round.", ours: true },
    ToggleInfo { name: "follow", label: "Boundary following (TangentBug leave rule)", description: "In a local minimum, follow the obstacle's edge and leave it only where the way to the goal gets shorter than ever before; a full loop proves the goal unreachable.", ours: true },
    ToggleInfo { name: "waypoints", label: "Global guidance (waypoints)", description: "Steer for the farthest visible point of the shortest path around the grown discs (paper section 5.2).", ours: true },
];

/// The paper's three toggles, by name.
pub const PAPER_TOGGLES: [&str; 3] = ["field", "subgoal", "adaptive"];

impl Toggles {
    /// Classic APF: all three off.
    pub const TRADITIONAL: Self = Self {
        field: false,
        subgoal: false,
        adaptive: false,
        bounded: false,
        sliding: false,
        walls: false,
        damping: false,
        inflate: false,
        sensing: false,
        tangent: false,
        follow: false,
        waypoints: false,
    };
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

    /// The one place a toggle's name meets its field (`get` and `set` go through it).
    fn slot(&mut self, name: &str) -> Option<&mut bool> {
        Some(match name {
            "field" => &mut self.field,
            "subgoal" => &mut self.subgoal,
            "adaptive" => &mut self.adaptive,
            "bounded" => &mut self.bounded,
            "sliding" => &mut self.sliding,
            "walls" => &mut self.walls,
            "damping" => &mut self.damping,
            "inflate" => &mut self.inflate,
            "sensing" => &mut self.sensing,
            "tangent" => &mut self.tangent,
            "follow" => &mut self.follow,
            "waypoints" => &mut self.waypoints,
            _ => return None,
        })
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
