//! Plane geometry in f64: frames, angles and polylines. Plain Rust, used by importers and features.

use std::f64::consts::PI;

/// Wraps an angle to (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let mut r = (a + PI).rem_euclid(2.0 * PI) - PI;
    if r <= -PI {
        r += 2.0 * PI;
    }
    r
}

/// A 2-D pose: the origin and orientation of a local frame in the global one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

impl Pose {
    pub fn new(x: f64, y: f64, heading: f64) -> Self {
        Self { x, y, heading }
    }

    /// Global point -> this frame.
    pub fn to_local(&self, p: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.heading.sin_cos();
        let dx = p[0] - self.x;
        let dy = p[1] - self.y;
        [c * dx + s * dy, -s * dx + c * dy]
    }

    /// Global vector (velocity, acceleration) -> this frame (rotation only).
    pub fn rotate_to_local(&self, v: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.heading.sin_cos();
        [c * v[0] + s * v[1], -s * v[0] + c * v[1]]
    }

    /// This frame -> global point.
    pub fn to_global(&self, p: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.heading.sin_cos();
        [self.x + c * p[0] - s * p[1], self.y + s * p[0] + c * p[1]]
    }

    pub fn heading_to_local(&self, h: f64) -> f64 {
        wrap_angle(h - self.heading)
    }
}

pub fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Cumulative arc length at each vertex (first is 0).
pub fn arc_lengths(line: &[[f64; 2]]) -> Vec<f64> {
    let mut s = Vec::with_capacity(line.len());
    let mut acc = 0.0;
    for (i, p) in line.iter().enumerate() {
        if i > 0 {
            acc += dist(line[i - 1], *p);
        }
        s.push(acc);
    }
    s
}

pub fn polyline_length(line: &[[f64; 2]]) -> f64 {
    line.windows(2).map(|w| dist(w[0], w[1])).sum()
}

/// Drops consecutive duplicate points (zero-length segments have no heading).
pub fn dedup(line: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(line.len());
    for p in line {
        if out.last().is_none_or(|q| dist(*q, *p) > 1e-6) {
            out.push(*p);
        }
    }
    out
}

/// Point and heading at arc length `s` along the polyline (clamped to its ends).
pub fn interpolate(line: &[[f64; 2]], cum: &[f64], s: f64) -> ([f64; 2], f64) {
    debug_assert!(line.len() >= 2 && cum.len() == line.len());
    let total = *cum.last().unwrap();
    let s = s.clamp(0.0, total);
    // First vertex with cum >= s, so the segment is (i-1, i).
    let i = cum.partition_point(|&c| c < s).clamp(1, line.len() - 1);
    let (a, b) = (line[i - 1], line[i]);
    let seg = cum[i] - cum[i - 1];
    let t = if seg > 0.0 {
        (s - cum[i - 1]) / seg
    } else {
        0.0
    };
    let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    (p, (b[1] - a[1]).atan2(b[0] - a[0]))
}

/// Resamples a polyline every `spacing` metres from arc length `start`, at most `max_points`
/// points, each with the heading of its segment. Returns nothing for a degenerate line.
pub fn resample(
    line: &[[f64; 2]],
    spacing: f64,
    start: f64,
    max_points: usize,
) -> Vec<([f64; 2], f64)> {
    let line = dedup(line);
    if line.len() < 2 {
        return Vec::new();
    }
    let cum = arc_lengths(&line);
    let total = *cum.last().unwrap();
    let mut out = Vec::new();
    let mut k = 0usize;
    while out.len() < max_points {
        let s = start + k as f64 * spacing;
        if s > total + 1e-9 {
            break;
        }
        out.push(interpolate(&line, &cum, s));
        k += 1;
    }
    out
}

/// Closest point of a polyline to `p`: (arc length there, distance, segment heading).
pub fn project(line: &[[f64; 2]], cum: &[f64], p: [f64; 2]) -> (f64, f64, f64) {
    let mut best = (0.0, f64::INFINITY, 0.0);
    for i in 1..line.len() {
        let (a, b) = (line[i - 1], line[i]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = [a[0] + t * dx, a[1] + t * dy];
        let d = dist(p, q);
        if d < best.1 {
            best = (cum[i - 1] + t * len2.sqrt(), d, dy.atan2(dx));
        }
    }
    best
}

/// Corners of an oriented box (centre, heading, length along heading, width across).
pub fn box_corners(cx: f64, cy: f64, heading: f64, length: f64, width: f64) -> [[f64; 2]; 4] {
    let (s, c) = heading.sin_cos();
    let (hl, hw) = (length / 2.0, width / 2.0);
    let mut out = [[0.0; 2]; 4];
    for (k, (a, b)) in [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)]
        .iter()
        .enumerate()
    {
        out[k] = [cx + c * a - s * b, cy + s * a + c * b];
    }
    out
}

/// Separating-axis test for two convex quadrilaterals; touching counts as overlapping.
pub fn boxes_overlap(a: &[[f64; 2]; 4], b: &[[f64; 2]; 4]) -> bool {
    for poly in [a, b] {
        for i in 0..4 {
            let p = poly[i];
            let q = poly[(i + 1) % 4];
            let axis = [-(q[1] - p[1]), q[0] - p[0]];
            let proj = |pts: &[[f64; 2]; 4]| {
                let mut lo = f64::INFINITY;
                let mut hi = f64::NEG_INFINITY;
                for v in pts {
                    let d = v[0] * axis[0] + v[1] * axis[1];
                    lo = lo.min(d);
                    hi = hi.max(d);
                }
                (lo, hi)
            };
            let (a0, a1) = proj(a);
            let (b0, b1) = proj(b);
            if a1 < b0 - 1e-9 || b1 < a0 - 1e-9 {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_range() {
        for a in [-10.0, -PI, -1.0, 0.0, 1.0, PI, 3.5, 10.0] {
            let w = wrap_angle(a);
            assert!(w > -PI - 1e-12 && w <= PI + 1e-12, "{a} -> {w}");
            assert!(
                ((w - a) / (2.0 * PI)).fract().abs() < 1e-9
                    || ((w - a) / (2.0 * PI)).fract().abs() > 1.0 - 1e-9
            );
        }
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
    }

    #[test]
    fn pose_round_trip() {
        let pose = Pose::new(3.0, -2.0, 0.7);
        let p = [10.0, 5.0];
        let l = pose.to_local(p);
        let g = pose.to_global(l);
        assert!(dist(p, g) < 1e-12);
        // A point straight ahead of the pose is on the local +x axis.
        let ahead = pose.to_global([4.0, 0.0]);
        let back = pose.to_local(ahead);
        assert!((back[0] - 4.0).abs() < 1e-12 && back[1].abs() < 1e-12);
    }

    #[test]
    fn resample_l_shape() {
        // 10 m east then 10 m north: 0.5 m spacing gives 41 points, the corner exactly hit.
        let line = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]];
        let pts = resample(&line, 0.5, 0.0, 1000);
        assert_eq!(pts.len(), 41);
        assert!(dist(pts[20].0, [10.0, 0.0]) < 1e-9);
        assert!(dist(pts[40].0, [10.0, 10.0]) < 1e-9);
        assert!((pts[30].1 - PI / 2.0).abs() < 1e-9);
        for w in pts.windows(2) {
            let d = dist(w[0].0, w[1].0);
            // Chord across the corner is shorter than the arc spacing, never longer.
            assert!(d <= 0.5 + 1e-9 && d > 0.35, "{d}");
        }
        assert_eq!(resample(&line, 0.5, 0.0, 7).len(), 7);
        assert_eq!(resample(&[[1.0, 1.0], [1.0, 1.0]], 0.5, 0.0, 10).len(), 0);
    }

    #[test]
    fn project_onto_polyline() {
        let line = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]];
        let cum = arc_lengths(&line);
        let (s, d, h) = project(&line, &cum, [4.0, 1.0]);
        assert!((s - 4.0).abs() < 1e-9 && (d - 1.0).abs() < 1e-9 && h.abs() < 1e-9);
        let (s, d, h) = project(&line, &cum, [11.0, 6.0]);
        assert!((s - 16.0).abs() < 1e-9 && (d - 1.0).abs() < 1e-9 && (h - PI / 2.0).abs() < 1e-9);
    }

    #[test]
    fn boxes_touch_and_miss() {
        let a = box_corners(0.0, 0.0, 0.0, 4.0, 2.0);
        // Side by side, exactly touching at y = 1.
        assert!(boxes_overlap(&a, &box_corners(0.0, 2.0, 0.0, 4.0, 2.0)));
        assert!(!boxes_overlap(&a, &box_corners(0.0, 2.01, 0.0, 4.0, 2.0)));
        // A 45-degree box whose corner just reaches the front face x = 2.
        let h = (2.0f64).sqrt() / 2.0; // half diagonal of a 1x1 box
        assert!(boxes_overlap(
            &a,
            &box_corners(2.0 + h, 0.0, PI / 4.0, 1.0, 1.0)
        ));
        assert!(!boxes_overlap(
            &a,
            &box_corners(2.0 + h + 0.01, 0.0, PI / 4.0, 1.0, 1.0)
        ));
    }
}
