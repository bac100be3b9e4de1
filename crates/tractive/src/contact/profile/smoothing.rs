//! Resampling to uniform spacing and smoothing of measured (noisy) profiles.
//!
//! Smoothing is a local least-squares fit of a parabola z ≈ a + b·t + c·t² (t = y − yᵢ) to the
//! `half_window` neighbours on each side of every point, the smoothed value being a — the
//! Savitzky–Golay filter of degree 2, which keeps any parabola exactly and, on uniform spacing,
//! scales the standard deviation of white noise by √c₀, c₀ = 3(3m² + 3m − 1)/((2m − 1)(2m + 1)
//! (2m + 3)) for m = `half_window` (Savitzky & Golay 1964; 0.42 for m = 6). The effective smoothing
//! length is 2·m·spacing: pick it shorter than the smallest radius of interest (13 mm corners).
//! Near the ends the window is shifted inwards so it still holds 2m + 1 points.

use super::curve::Profile;
use super::error::{Problem, ProfileError};

fn parameter(message: String) -> ProfileError {
    ProfileError::Points {
        index: 0,
        problem: Problem::Parameter(message),
    }
}

/// Most points a resampled profile may have: 1 µm spacing over a 100 mm profile.
pub const MAX_RESAMPLED_POINTS: usize = 100_000;

/// The profile sampled at uniform `spacing` (m) over its whole range (the last interval may be
/// shorter), re-splined through those points.
pub fn resample(profile: &Profile, spacing: f64) -> Result<Profile, ProfileError> {
    let (lo, hi) = profile.y_range();
    if !(spacing.is_finite() && spacing > 0.0 && spacing <= (hi - lo) / 3.0) {
        return Err(parameter(format!(
            "resampling spacing {spacing} m must be positive and at most a third of the span"
        )));
    }
    let count = (hi - lo) / spacing;
    if count > MAX_RESAMPLED_POINTS as f64 {
        return Err(parameter(format!(
            "resampling spacing {spacing} m gives {count:.0} points over the {:.1} mm span, more than {MAX_RESAMPLED_POINTS}",
            (hi - lo) * 1e3
        )));
    }
    let n = ((hi - lo) / spacing).floor() as usize;
    let mut pts: Vec<[f64; 2]> = (0..=n)
        .map(|i| {
            let y = lo + i as f64 * spacing;
            [y, profile.value(y)]
        })
        .collect();
    if hi - pts[n][0] > 1e-3 * spacing {
        pts.push([hi, profile.value(hi)]);
    }
    Profile::from_points(profile.kind(), &pts)
}

/// The profile's points smoothed by the local quadratic least-squares fit over `half_window`
/// points each side (≥ 1), re-splined.
pub fn smooth(profile: &Profile, half_window: usize) -> Result<Profile, ProfileError> {
    let pts = profile.points(1e-4);
    let n = pts.len();
    let width = half_window.saturating_mul(2).saturating_add(1);
    if half_window == 0 || width > n {
        return Err(parameter(format!(
            "smoothing half-window {half_window} must be at least 1 and fit in {n} points"
        )));
    }
    let smoothed: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let start = i.saturating_sub(half_window).min(n - width);
            [
                pts[i][0],
                local_quadratic(&pts[start..start + width], pts[i][0]),
            ]
        })
        .collect();
    Profile::from_points(profile.kind(), &smoothed)
}

/// Value at `y0` of the least-squares parabola through `window` (normal equations in the
/// scaled offset t = (y − y0)/h for conditioning).
fn local_quadratic(window: &[[f64; 2]], y0: f64) -> f64 {
    let h = (window[window.len() - 1][0] - window[0][0])
        .abs()
        .max(f64::MIN_POSITIVE);
    let mut s = [0.0f64; 5];
    let mut r = [0.0f64; 3];
    for p in window {
        let t = (p[0] - y0) / h;
        let mut tk = 1.0;
        for (k, sk) in s.iter_mut().enumerate() {
            *sk += tk;
            if k < 3 {
                r[k] += tk * p[1];
            }
            tk *= t;
        }
    }
    // Solve [[s0 s1 s2][s1 s2 s3][s2 s3 s4]]·[a b c] = r for a by Cramer's rule.
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let a = [[s[0], s[1], s[2]], [s[1], s[2], s[3]], [s[2], s[3], s[4]]];
    let mut a0 = a;
    for (row, rk) in a0.iter_mut().zip(r) {
        row[0] = rk;
    }
    det3(a0) / det3(a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::profile::{s1002, ProfileKind, S1002Params};

    /// Deterministic pseudo-noise in [−1, 1] (a linear congruential sequence).
    fn noise(i: usize) -> f64 {
        let x = (i as u64)
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((x >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    #[test]
    fn keeps_a_parabola_exactly() {
        let pts: Vec<[f64; 2]> = (0..101)
            .map(|i| {
                let y = -0.05 + 0.001 * i as f64 + 2e-4 * noise(i).abs();
                [y, 3.0 * y * y - 0.1 * y + 0.002]
            })
            .collect();
        let p = Profile::from_points(ProfileKind::Rail, &pts).unwrap();
        let s = smooth(&p, 4).unwrap();
        for q in &pts {
            let want = q[1];
            assert!((s.value(q[0]) - want).abs() < 1e-13, "at {}", q[0]);
        }
    }

    #[test]
    fn reduces_noise_on_the_s1002_tread() {
        let exact = s1002::wheel(&S1002Params::default()).unwrap();
        let sigma = 0.02e-3;
        let pts: Vec<[f64; 2]> = (0..=500)
            .map(|i| {
                let y = -0.02 + 1e-4 * i as f64;
                [y, exact.value(y) + sigma * noise(i)]
            })
            .collect();
        let noisy = Profile::from_points(ProfileKind::Wheel, &pts).unwrap();
        let smoothed = smooth(&noisy, 6).unwrap();
        let rms = |p: &Profile| {
            let e: f64 = pts
                .iter()
                .map(|q| (p.value(q[0]) - exact.value(q[0])).powi(2))
                .sum();
            (e / pts.len() as f64).sqrt()
        };
        let (before, after) = (rms(&noisy), rms(&smoothed));
        // Uniform noise of half-width σ has rms σ/√3; m = 6 should cut it by about 2.
        assert!(
            (before - sigma / 3f64.sqrt()).abs() < 0.1 * before,
            "rms before {before}"
        );
        assert!(after < 0.6 * before, "rms after {after} vs before {before}");
    }

    #[test]
    fn resampling_gives_uniform_spacing_on_the_curve() {
        let exact = s1002::wheel(&S1002Params::default()).unwrap();
        let r = resample(&exact, 0.5e-3).unwrap();
        let pts = r.points(0.5e-3);
        assert_eq!(pts.len(), 261);
        for w in pts.windows(2) {
            assert!((w[1][0] - w[0][0] - 0.5e-3).abs() < 1e-12);
        }
        for p in &pts {
            assert!((p[1] - exact.value(p[0])).abs() < 1e-15);
        }
        assert!(resample(&exact, 0.0).is_err());
    }

    #[test]
    fn sizes_beyond_the_bounds_are_refused_before_allocating() {
        let exact = s1002::wheel(&S1002Params::default()).unwrap();
        // 1e-10 m over 130 mm would be 1.3e9 points (tens of GB).
        let e = resample(&exact, 1e-10).unwrap_err().to_string();
        assert!(e.contains("more than 100000"), "{e}");
        for half_window in [0, 10_000, usize::MAX] {
            assert!(smooth(&exact, half_window).is_err(), "{half_window}");
        }
    }
}
