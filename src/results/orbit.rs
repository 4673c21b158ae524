//! Orbit size: peak-to-peak of x and y, and the maximum orbit diameter.
//!
//! The maximum orbit diameter is the largest distance between any two points of the orbit. It
//! equals the largest peak-to-peak a single proximity probe would read over all mounting angles
//! (the width of the orbit in its widest direction), so it does not depend on how the probes are
//! oriented. For a circle of radius r sampled with diametrically opposite points it is exactly 2r;
//! for an ellipse it is twice the major semi-axis. Computed exactly with a convex hull and rotating
//! calipers (O(n log n)).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct OrbitSize {
    /// max x - min x [m].
    pub x_pp: f64,
    /// max y - min y [m].
    pub y_pp: f64,
    /// Largest distance between two orbit points [m] (see the module notes).
    pub max_diameter: f64,
    /// Mean position (orbit centre) [m].
    pub centre: (f64, f64),
}

fn peak_to_peak(v: &[f64]) -> f64 {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &a| {
            (lo.min(a), hi.max(a))
        });
    if hi >= lo {
        hi - lo
    } else {
        0.0
    }
}

/// Size of the orbit traced by (x[i], y[i]). Empty input gives zeros; unequal lengths use the
/// shorter one.
pub fn orbit_size(x: &[f64], y: &[f64]) -> OrbitSize {
    let n = x.len().min(y.len());
    let (x, y) = (&x[..n], &y[..n]);
    let centre = if n > 0 {
        (
            x.iter().sum::<f64>() / n as f64,
            y.iter().sum::<f64>() / n as f64,
        )
    } else {
        (0.0, 0.0)
    };
    OrbitSize {
        x_pp: peak_to_peak(x),
        y_pp: peak_to_peak(y),
        max_diameter: max_diameter(x, y),
        centre,
    }
}

fn cross(o: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

fn dist(a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
fn convex_hull(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.retain(|p| p.0.is_finite() && p.1.is_finite());
    pts.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop(); // the last point starts the other chain
    }
    hull
}

/// Directions of the lower bound in `diameter_candidates`.
const BOUND_DIRECTIONS: usize = 16;

/// The points that can end a longest chord. With c the centre of the bounding box, R the
/// largest distance from c and L <= D a lower bound on the diameter (the largest extent over a
/// few directions: two points are that far apart along it), an end p of a longest chord
/// (p, q) has D = |p - q| <= |p - c| + R, so |p - c| >= L - R. On a long orbit record that
/// keeps a few percent of the points, and the hull's sort with them.
fn diameter_candidates(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let points = x.iter().copied().zip(y.iter().copied());
    let finite = || {
        points
            .clone()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
    };
    let (mut lo, mut hi) = (
        (f64::INFINITY, f64::INFINITY),
        (f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for p in finite() {
        lo = (lo.0.min(p.0), lo.1.min(p.1));
        hi = (hi.0.max(p.0), hi.1.max(p.1));
    }
    if !(lo.0 <= hi.0) {
        return Vec::new();
    }
    let c = (0.5 * (lo.0 + hi.0), 0.5 * (lo.1 + hi.1));
    let directions: [(f64, f64); BOUND_DIRECTIONS] = std::array::from_fn(|k| {
        let a = std::f64::consts::PI * k as f64 / BOUND_DIRECTIONS as f64;
        (a.cos(), a.sin())
    });
    let (mut low, mut high) = (
        [f64::INFINITY; BOUND_DIRECTIONS],
        [f64::NEG_INFINITY; BOUND_DIRECTIONS],
    );
    let mut r2: f64 = 0.0;
    for p in finite() {
        let d = (p.0 - c.0, p.1 - c.1);
        r2 = r2.max(d.0 * d.0 + d.1 * d.1);
        for (k, u) in directions.iter().enumerate() {
            let s = d.0 * u.0 + d.1 * u.1;
            low[k] = low[k].min(s);
            high[k] = high[k].max(s);
        }
    }
    let bound = (0..BOUND_DIRECTIONS)
        .map(|k| high[k] - low[k])
        .fold(0.0, f64::max);
    // A hair below the bound, so that round-off cannot drop an end of the longest chord
    // (compared squared: a square root per point costs more than the hull of the survivors).
    let r = r2.sqrt();
    let keep = (bound - r - 1e-9 * r).max(0.0);
    let keep2 = keep * keep;
    finite()
        .filter(|p| (p.0 - c.0).powi(2) + (p.1 - c.1).powi(2) >= keep2)
        .collect()
}

/// Largest distance between two of the points (x[i], y[i]).
pub fn max_diameter(x: &[f64], y: &[f64]) -> f64 {
    let hull = convex_hull(diameter_candidates(x, y));
    let m = hull.len();
    match m {
        0 | 1 => 0.0,
        2 => dist(hull[0], hull[1]),
        _ => {
            // Rotating calipers: for each hull edge, advance the antipodal vertex while the
            // triangle area (distance from the edge) grows.
            let mut best: f64 = 0.0;
            let mut j = 1;
            for i in 0..m {
                let ni = (i + 1) % m;
                while cross(hull[i], hull[ni], hull[(j + 1) % m]).abs()
                    > cross(hull[i], hull[ni], hull[j]).abs()
                {
                    j = (j + 1) % m;
                }
                best = best
                    .max(dist(hull[i], hull[j]))
                    .max(dist(hull[ni], hull[j]));
            }
            best
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn circle_pp_and_diameter_are_exact() {
        let (r, n) = (3.5e-5, 400);
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / n as f64;
                (1e-6 + r * a.cos(), -2e-6 + r * a.sin())
            })
            .unzip();
        let o = orbit_size(&x, &y);
        assert!((o.x_pp - 2.0 * r).abs() < 1e-15 * r.max(1.0));
        assert!((o.y_pp - 2.0 * r).abs() < 1e-12 * r);
        assert!((o.max_diameter - 2.0 * r).abs() < 1e-12 * r);
        assert!((o.centre.0 - 1e-6).abs() < 1e-15 && (o.centre.1 + 2e-6).abs() < 1e-15);
    }

    #[test]
    fn diameter_matches_brute_force_on_irregular_orbits() {
        let n = 300;
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|i| {
                let t = i as f64 * 0.0731;
                (
                    2.0 * t.cos() + 0.7 * (-0.4 * t + 0.3).cos() + 0.1 * (7.0 * t).sin(),
                    1.2 * t.sin() + 0.7 * (-0.4 * t + 0.3).sin(),
                )
            })
            .unzip();
        let mut brute: f64 = 0.0;
        for i in 0..n {
            for j in 0..n {
                brute = brute.max(dist((x[i], y[i]), (x[j], y[j])));
            }
        }
        assert!((max_diameter(&x, &y) - brute).abs() < 1e-12 * brute);
        // Ellipse: twice the major semi-axis, whatever its orientation.
        let (ex, ey): (Vec<f64>, Vec<f64>) = (0..360)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / 360.0;
                let (u, v) = (3.0 * a.cos(), 1.0 * a.sin());
                let r = 0.6f64;
                (u * r.cos() - v * r.sin(), u * r.sin() + v * r.cos())
            })
            .unzip();
        assert!((max_diameter(&ex, &ey) - 6.0).abs() < 1e-12);
        assert_eq!(max_diameter(&[1.0], &[2.0]), 0.0);
        assert_eq!(max_diameter(&[0.0, 3.0], &[0.0, 4.0]), 5.0);
        assert_eq!(max_diameter(&[], &[]), 0.0);
    }

    #[test]
    fn the_candidates_keep_the_longest_chord_of_long_records() {
        // A drifting, wobbling orbit: the diameter of the candidates is the brute-force one.
        let n = 3000;
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|i| {
                let t = i as f64 * 0.1047;
                let r = 1.0 + 0.3 * (i as f64 * 1e-3).sin() + 0.05 * (3.3 * t).cos();
                (r * t.cos() + 1e-4 * i as f64, 0.8 * r * t.sin())
            })
            .unzip();
        let mut brute: f64 = 0.0;
        for i in 0..n {
            for j in i + 1..n {
                brute = brute.max(dist((x[i], y[i]), (x[j], y[j])));
            }
        }
        assert_eq!(max_diameter(&x, &y), brute);
        let kept = diameter_candidates(&x, &y).len();
        assert!(kept < n / 4, "{kept} of {n} points kept");
    }
}
