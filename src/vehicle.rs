//! Ours: the vehicle (footprint, turning limit, sensing range, LiDAR, moving obstacles), one
//! path for what lives in two layers: the world model ([`crate::world`]: where the discs are
//! at time t, what a sensor returns) and the vehicle in the loop ([`crate::sim::vehicle`]:
//! kinematics, time, the judge over time). The paper's planner with the vehicle is
//! `crate::planners::apf::plan_vehicle`.

pub use crate::sim::vehicle::{active, judge_over_time, replay_over_time, Drive, Vehicle};
pub use crate::world::{footprint_at, inflate, lidar_scan, obstacles_at, position_at};

use crate::params::Params;

/// The vehicle presets by name (ours), for `--vehicle` and the page.
pub const PRESETS: [&str; 1] = ["jackal"];

/// Apply vehicle preset `name` to `params` (the task's own parameters — goal tolerance,
/// bounds, budgets — stay as they are). `jackal`: the BARN challenge's Clearpath Jackal — the
/// 0.27 m disc of the BARN convention; its laser: 720 beams over 270 degrees facing forward,
/// 0.1-30 m, Gaussian range noise of 1 mm, mounted 0.065 m behind the centre; up to 2 m/s and
/// pi rad/s; the planners of ours build an occupancy grid of 5 cm cells from the scans and
/// keep a safety margin of 1 cm (tuned on BARN's training worlds). Errors name the preset.
pub fn apply_preset(name: &str, params: &mut Params) -> Result<(), String> {
    let mut p = *params;
    match name {
        "jackal" => {
            p.robot_radius = 0.27;
            p.sensor_range = 30.0;
            p.lidar_beams = 720;
            p.lidar_fov = 270.0;
            p.lidar_min_range = 0.1;
            p.lidar_noise = 0.001;
            p.lidar_offset = -0.065;
            p.lidar_grid = 0.05;
            p.robot_speed = 2.0;
            p.max_turn_rate = std::f64::consts::PI;
            p.safety_margin = 0.01;
        }
        other => {
            return Err(format!(
                "unknown vehicle `{other}`; presets: {}",
                PRESETS.join(", ")
            ))
        }
    }
    p.validate().map_err(|e| format!("vehicle {name}: {e}"))?;
    *params = p;
    Ok(())
}
