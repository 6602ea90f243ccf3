//! What the screen needs of a path (ours): a path of a million steps drawn on a
//! canvas of a thousand pixels needs a few thousand of its points, not all of them.
//!
//! [`decimate`] keeps the points a drawing cannot do without: the ends, every point the
//! caller names (the steps of events: traps, sub-goals, follow starts and ends), and as few
//! others as keep every dropped point within `tolerance` of the kept polyline that replaces
//! it (Douglas & Peucker 1973, on each stretch between two named points, with an explicit
//! stack so a long stretch cannot overflow). Every kept vertex is a point of the path, so the
//! drawing is the path itself at a coarser sampling, exact where it matters.

use glam::DVec2;

/// Indices (ascending) of the points of `path` to draw: the first and last, every index in
/// `keep` (out-of-range ones are ignored), and enough others that each dropped point lies
/// within `tolerance` of the segment between the kept points around it. A tolerance of 0 or
/// less (or not finite) keeps every point.
#[must_use]
pub fn decimate(path: &[DVec2], keep: &[usize], tolerance: f64) -> Vec<usize> {
    let n = path.len();
    if n <= 2 || !(tolerance > 0.0 && tolerance.is_finite()) {
        return (0..n).collect();
    }
    let mut forced: Vec<usize> = keep.iter().copied().filter(|&i| i < n).collect();
    forced.push(0);
    forced.push(n - 1);
    forced.sort_unstable();
    forced.dedup();
    let mut out = Vec::with_capacity(forced.len() * 2);
    let mut stack: Vec<(usize, usize)> = Vec::new();
    for w in forced.windows(2) {
        out.push(w[0]);
        // Douglas-Peucker on [w0, w1]: the kept interior indices, in order.
        let mut inner: Vec<usize> = Vec::new();
        stack.push((w[0], w[1]));
        while let Some((a, b)) = stack.pop() {
            if b <= a + 1 {
                continue;
            }
            let (pa, pb) = (path[a], path[b]);
            let (mut far, mut at) = (-1.0f64, a);
            for (i, p) in path.iter().enumerate().take(b).skip(a + 1) {
                let d = distance_to_segment(*p, pa, pb);
                if d > far {
                    far = d;
                    at = i;
                }
            }
            if far > tolerance {
                inner.push(at);
                stack.push((at, b));
                stack.push((a, at));
            }
        }
        inner.sort_unstable();
        out.extend(inner);
    }
    out.push(n - 1);
    out
}

/// Distance from `p` to the segment `a`-`b`.
fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).length()
}
