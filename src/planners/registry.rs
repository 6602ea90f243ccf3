//! The registry of planners: the one list (name, label, a sentence for a learner, whether
//! the toggles apply, the preset toggles, whether it is ours) that the CLI, the wasm API, the
//! experiments and the page read.

use serde::Serialize;

use crate::error::Error;
use crate::params::Toggles;

/// The planners, in the order every list shows them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Planner {
    /// Classic APF (all toggles off).
    Traditional,
    /// The paper's method (its three toggles on).
    Improved,
    /// The RRT baseline.
    Rrt,
    /// Ours: the exact shortest path, the yardstick.
    Shortest,
    /// Ours: the earliest arrival through a moving scene, the space-time yardstick.
    Spacetime,
    /// Ours: the local planner that never gets stuck.
    Robust,
    /// Ours: the shortest path's waypoints followed by the APF.
    Guided,
}

/// One registry entry.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PlannerInfo {
    /// The planner.
    pub planner: Planner,
    /// Its name on the command line, in the wasm API and in results.
    pub name: &'static str,
    /// A short human label.
    pub label: &'static str,
    /// One sentence for a learner.
    pub description: &'static str,
    /// Whether the toggles (`--improvements`) apply.
    pub toggles: bool,
    /// The toggles it uses by default (its preset).
    pub preset: Toggles,
    /// Beyond the paper (ours) rather than the paper's or its baseline.
    pub ours: bool,
}

/// The registry.
pub const PLANNERS: [PlannerInfo; 7] = [
    PlannerInfo {
        planner: Planner::Traditional,
        name: "traditional",
        label: "Traditional APF",
        description: "Classic artificial potential field: Eq. 2 attraction plus Eq. 4 repulsion, fixed step.",
        toggles: true,
        preset: Toggles::TRADITIONAL,
        ours: false,
    },
    PlannerInfo {
        planner: Planner::Improved,
        name: "improved",
        label: "Improved APF (paper)",
        description: "The paper's method: goal-weighted repulsion (Eq. 5-8), virtual sub-goal (Eq. 9-10), adaptive step (Eq. 11).",
        toggles: true,
        preset: Toggles::IMPROVED,
        ours: false,
    },
    PlannerInfo {
        planner: Planner::Rrt,
        name: "rrt",
        label: "RRT",
        description: "The paper's sampling baseline: a seeded rapidly-exploring random tree.",
        toggles: false,
        preset: Toggles::TRADITIONAL,
        ours: false,
    },
    PlannerInfo {
        planner: Planner::Shortest,
        name: "shortest",
        label: "Shortest path (yardstick)",
        description: "Ours: the exact shortest collision-free path for a point (tangent visibility graph), the limit no planner can beat.",
        toggles: false,
        preset: Toggles::TRADITIONAL,
        ours: true,
    },
    PlannerInfo {
        planner: Planner::Spacetime,
        name: "spacetime",
        label: "Space-time (yardstick)",
        description: "Ours: the earliest arrival possible at robot_speed, knowing where every moving disc will be (a time-expanded grid search that may wait), the limit for moving scenes.",
        toggles: false,
        preset: Toggles::TRADITIONAL,
        ours: true,
    },
    PlannerInfo {
        planner: Planner::Robust,
        name: "robust",
        label: "Robust APF (ours)",
        description: "Ours, local: bounded goal-distance factor, walls, damping, safety margin, limited sensing, TangentBug heading and boundary-following escape.",
        toggles: true,
        preset: Toggles::ROBUST,
        ours: true,
    },
    PlannerInfo {
        planner: Planner::Guided,
        name: "guided",
        label: "Guided APF (ours)",
        description: "Ours, global + local: the APF follows the waypoints of the shortest path among the inflated discs while repulsion keeps clearance.",
        toggles: true,
        preset: Toggles::GUIDED,
        ours: true,
    },
];

impl Planner {
    /// Every planner, in registry order.
    pub const ALL: [Planner; 7] = [
        Planner::Traditional,
        Planner::Improved,
        Planner::Rrt,
        Planner::Shortest,
        Planner::Spacetime,
        Planner::Robust,
        Planner::Guided,
    ];

    /// The planners of the static sweeps (`apf robustness`, the page's Robustness panel):
    /// every one but `spacetime`, the yardstick of moving scenes.
    pub const STATIC: [Planner; 6] = [
        Planner::Traditional,
        Planner::Improved,
        Planner::Rrt,
        Planner::Shortest,
        Planner::Robust,
        Planner::Guided,
    ];

    /// Its registry entry.
    #[must_use]
    pub fn info(self) -> &'static PlannerInfo {
        PLANNERS
            .iter()
            .find(|p| p.planner == self)
            .unwrap_or(&PLANNERS[0])
    }

    /// Its name (`traditional`, ...).
    #[must_use]
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// The planner with this name, or an error listing the names.
    pub fn from_name(name: &str) -> Result<Self, Error> {
        PLANNERS
            .iter()
            .find(|p| p.name == name.trim())
            .map(|p| p.planner)
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "unknown planner `{name}`; use one of {}",
                    PLANNERS.map(|p| p.name).join(", ")
                ))
            })
    }
}
