//! Ours: an obstacle's keyframed motion (position, velocity and jumps at time t).

use glam::DVec2;

/// Ours: an obstacle's motion along keyframes `(t, position)`, linear between them. Times
/// ascend from 0 and the first keyframe is the obstacle's `center`; with `looped` the motion
/// repeats with the period of the last keyframe's time (jumping back to the first keyframe),
/// without it the disc stays at its last keyframe. Keyframed discs do not bounce.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// `(t, position)`, times ascending from 0.
    pub keyframes: Vec<(f64, DVec2)>,
    /// Repeat with the period of the last keyframe's time.
    pub looped: bool,
}

impl Trajectory {
    /// The last keyframe's time (the period when looped).
    #[must_use]
    pub fn period(&self) -> f64 {
        self.keyframes.last().map_or(0.0, |k| k.0)
    }

    /// The segment `(k, fraction)` at time `t`: between keyframes `k` and `k + 1`; `None` once
    /// a trajectory without `looped` has ended (or has one keyframe).
    fn segment(&self, t: f64) -> Option<(usize, f64)> {
        let period = self.period();
        let u = if self.looped && period > 0.0 {
            t.rem_euclid(period)
        } else {
            t.max(0.0)
        };
        let k = self.keyframes.partition_point(|f| f.0 <= u);
        if k == 0 || k >= self.keyframes.len() {
            return None;
        }
        let (a, b) = (self.keyframes[k - 1], self.keyframes[k]);
        let span = b.0 - a.0;
        Some((k - 1, if span > 0.0 { (u - a.0) / span } else { 0.0 }))
    }

    /// The first jump of a looped trajectory in `(t0, t1]`: the time it wraps, where it was
    /// just before (the last keyframe) and where it goes (the first). `None` when it does not
    /// loop, when its loop closes (last keyframe at the first), or when no wrap falls inside.
    #[must_use]
    pub fn jump(&self, t0: f64, t1: f64) -> Option<(f64, DVec2, DVec2)> {
        let period = self.period();
        let (first, last) = (self.keyframes.first()?.1, self.keyframes.last()?.1);
        if !self.looped || period <= 0.0 || first == last || t1 <= t0 {
            return None;
        }
        let at = ((t0 / period).floor() + 1.0) * period;
        (at <= t1).then_some((at, last, first))
    }

    /// The position at time `t`.
    #[must_use]
    pub fn position(&self, t: f64) -> DVec2 {
        match self.segment(t) {
            Some((k, f)) => self.keyframes[k].1.lerp(self.keyframes[k + 1].1, f),
            None => self.keyframes.last().map_or(DVec2::ZERO, |k| k.1),
        }
    }

    /// The velocity at time `t` (zero once it has ended).
    #[must_use]
    pub fn velocity(&self, t: f64) -> DVec2 {
        match self.segment(t) {
            Some((k, _)) => {
                let (a, b) = (self.keyframes[k], self.keyframes[k + 1]);
                (b.1 - a.1) / (b.0 - a.0)
            }
            None => DVec2::ZERO,
        }
    }
}
