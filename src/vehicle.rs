//! Ours: the vehicle (footprint, turning limit, sensing range, LiDAR, moving obstacles), one
//! path for what lives in two layers: the world model ([`crate::world`]: where the discs are
//! at time t, what a sensor returns) and the vehicle in the loop ([`crate::sim::vehicle`]:
//! kinematics, time, the judge over time). The paper's planner with the vehicle is
//! `crate::planners::apf::plan_vehicle`.

pub use crate::sim::vehicle::{active, judge_over_time, replay_over_time, Drive, Vehicle};
pub use crate::world::{footprint_at, inflate, lidar_scan, obstacles_at, position_at};
