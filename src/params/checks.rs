//! Ours: the range checks of [`Params::problems`], one group of parameters at a time in the
//! order of the messages (the paper's field and steps, the loop, RRT, our toggles, the
//! sensors, the vehicle's motion).

use crate::error::Error;
use crate::params::bad;
use crate::params::limits;
use crate::params::Params;

/// The problems found so far, with the three common checks.
#[derive(Default)]
struct Problems(Vec<Error>);

impl Problems {
    fn push(&mut self, e: Error) {
        self.0.push(e);
    }

    /// A finite number > 0 and at most `max`.
    fn positive(&mut self, name: &str, v: f64, max: f64) {
        if !v.is_finite() {
            self.push(bad(name, v, "must be a finite number"));
        } else if v <= 0.0 {
            self.push(bad(name, v, "must be > 0"));
        } else if v > max {
            self.push(bad(name, v, format!("must be at most {max:e}")));
        }
    }

    /// A count between 1 and `max`.
    fn count(&mut self, name: &str, v: usize, max: usize) {
        if v == 0 || v > max {
            self.push(bad(name, v as f64, format!("must be between 1 and {max}")));
        }
    }

    /// A length between 0 and [`limits::MAX_COORD`].
    fn length(&mut self, name: &str, v: f64) {
        if !v.is_finite() || !(0.0..=limits::MAX_COORD).contains(&v) {
            self.push(bad(
                name,
                v,
                format!("must be between 0 and {:e} m", limits::MAX_COORD),
            ));
        }
    }
}

impl Params {
    /// Every range problem in this parameter set (empty when valid).
    #[must_use]
    pub fn problems(&self) -> Vec<Error> {
        let mut found = Problems::default();
        self.check_field(&mut found);
        self.check_loop(&mut found);
        self.check_rrt(&mut found);
        self.check_ours(&mut found);
        self.check_sensors(&mut found);
        self.check_motion(&mut found);
        found.0
    }

    /// The paper's field (Eqs. 1-5) and its step sizes.
    fn check_field(&self, found: &mut Problems) {
        found.positive("k_att", self.k_att, limits::MAX_GAIN);
        found.positive("k_rep", self.k_rep, limits::MAX_GAIN);
        found.positive("rho0", self.rho0, limits::MAX_COORD);
        if !self.n.is_finite() || self.n < 1.0 || self.n > limits::MAX_N {
            found.push(bad(
                "n",
                self.n,
                format!(
                    "must be between 1 and {} (Theorem 1 needs n >= 2)",
                    limits::MAX_N
                ),
            ));
        }
        found.positive("step_min", self.step_min, limits::MAX_COORD);
        found.positive("step_max", self.step_max, limits::MAX_COORD);
        found.positive("step_fixed", self.step_fixed, limits::MAX_COORD);
        if self.step_min.is_finite() && self.step_max.is_finite() && self.step_min > self.step_max {
            found.push(Error::StepRange {
                step_min: self.step_min,
                step_max: self.step_max,
            });
        }
    }

    /// The loop: its length, the goal, the trap detector and the escape.
    fn check_loop(&self, found: &mut Problems) {
        found.count(
            "max_iterations",
            self.max_iterations,
            limits::MAX_ITERATIONS,
        );
        found.positive("goal_tolerance", self.goal_tolerance, limits::MAX_COORD);
        found.count("trap_window", self.trap_window, limits::MAX_WINDOW);
        found.positive("trap_threshold", self.trap_threshold, limits::MAX_COORD);
        found.positive("subgoal_distance", self.subgoal_distance, limits::MAX_COORD);
        found.count(
            "max_escape_steps",
            self.max_escape_steps,
            limits::MAX_WINDOW,
        );
    }

    /// The RRT baseline.
    fn check_rrt(&self, found: &mut Problems) {
        found.positive("rrt_step", self.rrt_step, limits::MAX_COORD);
        if !self.rrt_goal_bias.is_finite() || !(0.0..=1.0).contains(&self.rrt_goal_bias) {
            found.push(bad(
                "rrt_goal_bias",
                self.rrt_goal_bias,
                "must be a probability in [0, 1]",
            ));
        }
        found.count(
            "rrt_max_samples",
            self.rrt_max_samples,
            limits::MAX_RRT_SAMPLES,
        );
    }

    /// Our toggles' distances and the vehicle's size.
    fn check_ours(&self, found: &mut Problems) {
        if !self.safety_margin.is_finite()
            || self.safety_margin < 0.0
            || self.safety_margin > limits::MAX_COORD
        {
            found.push(bad(
                "safety_margin",
                self.safety_margin,
                format!("must be between 0 and {:e} m", limits::MAX_COORD),
            ));
        }
        found.positive("sensing_radius", self.sensing_radius, limits::MAX_COORD);
        found.positive("factor_distance", self.factor_distance, limits::MAX_COORD);
        found.length("robot_radius", self.robot_radius);
        found.length("min_turn_radius", self.min_turn_radius);
    }

    /// The sensor range and the LiDAR.
    fn check_sensors(&self, found: &mut Problems) {
        found.length("lidar_noise", self.lidar_noise);
        if self.sensor_range.is_nan()
            || self.sensor_range <= 0.0
            || (self.sensor_range.is_finite() && self.sensor_range > limits::MAX_COORD)
        {
            found.push(bad(
                "sensor_range",
                self.sensor_range,
                "must be > 0 m (or unset, JSON null / infinity, to see everything)",
            ));
        }
        if self.lidar_beams > limits::MAX_BEAMS {
            found.push(bad(
                "lidar_beams",
                self.lidar_beams as f64,
                format!("must be between 0 and {}", limits::MAX_BEAMS),
            ));
        }
        if self.lidar_beams > 0 && !self.sensor_range.is_finite() {
            found.push(bad(
                "lidar_beams",
                self.lidar_beams as f64,
                "a LiDAR needs a finite sensor_range (its beams' reach)",
            ));
        }
        if !self.lidar_fov.is_finite() || self.lidar_fov <= 0.0 || self.lidar_fov > 360.0 {
            found.push(bad(
                "lidar_fov",
                self.lidar_fov,
                "must be > 0 and at most 360 degrees",
            ));
        }
        found.length("lidar_min_range", self.lidar_min_range);
        if self.lidar_min_range.is_finite()
            && self.sensor_range.is_finite()
            && self.lidar_min_range >= self.sensor_range
        {
            found.push(bad(
                "lidar_min_range",
                self.lidar_min_range,
                format!(
                    "must be below sensor_range ({} m): the LiDAR would report nothing",
                    self.sensor_range
                ),
            ));
        }
        if !self.lidar_offset.is_finite() || self.lidar_offset.abs() > limits::MAX_COORD {
            found.push(bad(
                "lidar_offset",
                self.lidar_offset,
                format!(
                    "must be a finite length of at most {:e} m",
                    limits::MAX_COORD
                ),
            ));
        }
        if !self.lidar_grid.is_finite()
            || self.lidar_grid < 0.0
            || (self.lidar_grid > 0.0 && self.lidar_grid < limits::MIN_GRID_CELL)
            || self.lidar_grid > limits::MAX_COORD
        {
            found.push(bad(
                "lidar_grid",
                self.lidar_grid,
                format!(
                    "must be 0 (no grid) or a cell size between {} and {:e} m",
                    limits::MIN_GRID_CELL,
                    limits::MAX_COORD
                ),
            ));
        }
    }

    /// The vehicle's turn rate and speed, and the crowding weight.
    fn check_motion(&self, found: &mut Problems) {
        if !self.max_turn_rate.is_finite()
            || self.max_turn_rate < 0.0
            || self.max_turn_rate > limits::MAX_SPEED
        {
            found.push(bad(
                "max_turn_rate",
                self.max_turn_rate,
                format!(
                    "must be 0 (turning takes no time) or a rate of at most {:e} rad/s",
                    limits::MAX_SPEED
                ),
            ));
        }
        if !self.robot_speed.is_finite()
            || self.robot_speed <= 0.0
            || self.robot_speed > limits::MAX_SPEED
        {
            found.push(bad(
                "robot_speed",
                self.robot_speed,
                format!("must be > 0 and at most {:e} m/s", limits::MAX_SPEED),
            ));
        }
        if !(self.crowd_weight.is_finite() && (0.0..=100.0).contains(&self.crowd_weight)) {
            found.push(bad(
                "crowd_weight",
                self.crowd_weight,
                "must be between 0 (off) and 100",
            ));
        }
    }
}
