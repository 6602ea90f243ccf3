//! Ours: walls in a scan — long straight runs of hits, which the tracker maps as still structure
//! at once instead of tracking them as discs (a wall tracked as discs would slide along itself
//! as the view moves).

use glam::DVec2;

/// A straight run of hits at least this long (m) is a wall, not a disc: a disc's arc this long
/// bends away from its chord by more than the fit's tolerance unless its radius is some ten
/// metres (and discs side by side leave gaps in the run, which [`WALL_GAPS`] rejects).
const WALL_LENGTH: f64 = 1.5;
/// The widest gap between neighbouring hits on a wall, in units of the gaps beside it (along a
/// wall seen at a slant the spacing grows smoothly; between two discs in a row it jumps).
const WALL_GAPS: f64 = 3.0;
/// The fewest hits on a wall's run.
const WALL_HITS: usize = 6;
/// How far (m, plus three noise deviations) a wall's hits may lie off their line.
pub(crate) const WALL_TOLERANCE: f64 = 0.01;

/// The hits of a scan from `q` that lie on walls: straight runs of at least [`WALL_HITS`] hits
/// over at least [`WALL_LENGTH`], neighbours in bearing and in space (split where a run bends
/// more than `tolerance` off the chord of its ends, the end-point fit of line extraction).
/// Returns (walls, the rest).
pub(crate) fn split_walls(q: DVec2, hits: &[DVec2], tolerance: f64) -> (Vec<DVec2>, Vec<DVec2>) {
    if hits.len() < WALL_HITS {
        return (Vec::new(), hits.to_vec());
    }
    // By bearing (the hits keep their own order in what is returned).
    let mut order: Vec<(f64, usize)> = hits
        .iter()
        .enumerate()
        .map(|(i, h)| {
            let v = *h - q;
            (v.y.atan2(v.x), i)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    let pts: Vec<DVec2> = order.iter().map(|(_, i)| hits[*i]).collect();
    let mut wall = vec![false; pts.len()];
    let mut lines: Vec<(DVec2, DVec2)> = Vec::new();
    // Runs of neighbours: consecutive in bearing and close in space (a gap of more than a
    // quarter metre and [`WALL_GAPS`] times the one before ends a run).
    let mut start = 0;
    for k in 1..=pts.len() {
        let breaks = k == pts.len() || {
            let gap = (pts[k] - pts[k - 1]).length();
            let before = if k >= start + 2 {
                (pts[k - 1] - pts[k - 2]).length()
            } else {
                gap
            };
            gap > 0.25 && gap > WALL_GAPS * before
        };
        if breaks {
            mark_lines(&pts, start, k - 1, tolerance, &mut wall, &mut lines);
            start = k;
        }
    }
    let mut on_wall = vec![false; hits.len()];
    for ((_, i), w) in order.iter().zip(&wall) {
        // A hit left over between two pieces of a wall, or beyond its end where its hits
        // grow sparse, lies on a wall line found (extended by a metre): it is the wall's.
        on_wall[*i] = *w
            || lines.iter().any(|(a, b)| {
                let d = (*b - *a).normalize_or_zero();
                let h = hits[*i];
                let along = (h - *a).dot(d);
                along >= -1.0
                    && along <= (*b - *a).length() + 1.0
                    && d.perp_dot(h - *a).abs() <= tolerance
            });
    }
    let (mut walls, mut rest) = (Vec::new(), Vec::new());
    for (h, w) in hits.iter().zip(on_wall) {
        if w {
            walls.push(*h);
        } else {
            rest.push(*h);
        }
    }
    (walls, rest)
}

/// Mark the points `lo..=hi` of `pts` that lie on a long straight piece (recursive end-point
/// fit: split at the point farthest off the chord while it is more than `tolerance` off).
fn mark_lines(
    pts: &[DVec2],
    lo: usize,
    hi: usize,
    tolerance: f64,
    wall: &mut [bool],
    lines: &mut Vec<(DVec2, DVec2)>,
) {
    if hi < lo + WALL_HITS - 1 {
        return;
    }
    let (a, b) = (pts[lo], pts[hi]);
    let chord = b - a;
    let len = chord.length();
    let (mut worst, mut far) = (lo, 0.0);
    for (i, p) in pts.iter().enumerate().take(hi).skip(lo + 1) {
        let off = if len > 0.0 {
            (chord.perp_dot(*p - a) / len).abs()
        } else {
            (*p - a).length()
        };
        if off > far {
            (worst, far) = (i, off);
        }
    }
    if far > tolerance {
        mark_lines(pts, lo, worst, tolerance, wall, lines);
        mark_lines(pts, worst, hi, tolerance, wall, lines);
    } else if len >= WALL_LENGTH {
        let gaps: Vec<f64> = pts[lo..=hi]
            .windows(2)
            .map(|w| (w[1] - w[0]).length())
            .collect();
        let even = (0..gaps.len()).all(|k| {
            let beside = [k.checked_sub(1), Some(k + 1)]
                .into_iter()
                .flatten()
                .filter_map(|j| gaps.get(j))
                .fold(f64::INFINITY, |m, g| m.min(*g));
            gaps[k] <= WALL_GAPS * beside + 0.01
        });
        if even {
            wall[lo..=hi].iter_mut().for_each(|w| *w = true);
            lines.push((a, b));
        }
    }
}
