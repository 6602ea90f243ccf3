//! Sensing: what a robot's LiDAR makes of the world, below the planners that use it (ours).
//! Nothing here plans; it imports only the world model and plain data.
//!
//! - [`discs`]: discs fitted to the hits of one scan, and the map of them a robot keeps.
//! - [`tracking`]: discs followed from scan to scan with their velocities, among moving
//!   obstacles.
//! - [`walls`]: long straight runs of hits in a scan, which the tracker maps as walls.
//! - [`occupancy`]: the occupancy grid in log-odds built from the physical laser's scans.
//!
//! The old paths `planners::perception`, `planners::tracking` and `planners::occupancy` still
//! name these modules.

pub mod discs;
pub mod occupancy;
pub mod tracking;
pub mod walls;
