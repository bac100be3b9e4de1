//! Root location of an event function along the dense output.

/// Finds the first time where φ rises through zero in [a, b], given φ(a) < 0 ≤ φ(b), by the
/// Illinois variant of regula falsi (Dowell & Jarratt 1971), with bisection as a fallback.
/// Returns the right end of a bracket narrower than `tolerance`, where φ ≥ 0: restarting there
/// does not see the same crossing again.
pub(crate) fn locate_rising_root(
    mut a: f64,
    mut phi_a: f64,
    mut b: f64,
    mut phi_b: f64,
    tolerance: f64,
    mut phi: impl FnMut(f64) -> f64,
) -> f64 {
    const ILLINOIS_ITERATIONS: usize = 60;
    const MAX_ITERATIONS: usize = 200;
    let mut last_side = 0_i8;
    for iteration in 0..MAX_ITERATIONS {
        let width = b - a;
        if width <= tolerance {
            break;
        }
        let secant = b - phi_b * width / (phi_b - phi_a);
        let mut c = if iteration < ILLINOIS_ITERATIONS && secant.is_finite() {
            secant
        } else {
            a + 0.5 * width
        };
        // Step at least half a tolerance inside the bracket so that it always shrinks.
        c = c.clamp(a + 0.5 * tolerance, b - 0.5 * tolerance);
        let phi_c = phi(c);
        if phi_c >= 0.0 {
            b = c;
            phi_b = phi_c;
            if last_side == 1 {
                phi_a *= 0.5;
            }
            last_side = 1;
        } else if phi_c < 0.0 {
            a = c;
            phi_a = phi_c;
            if last_side == -1 {
                phi_b *= 0.5;
            }
            last_side = -1;
        } else {
            // NaN inside the step: keep the left part, where the crossing started.
            b = c;
            phi_b = 0.0;
            last_side = 0;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locates_roots_of_smooth_and_flat_functions() {
        type Case = (fn(f64) -> f64, f64);
        let cases: [Case; 3] = [
            (|t| t * t - 2.0, std::f64::consts::SQRT_2),
            (|t| (t - 1.2).powi(3), 1.2),
            (|t| if t < 1.7 { -1.0 } else { 1.0 }, 1.7),
        ];
        for (phi, root) in cases {
            let (a, b) = (0.5, 2.5);
            let t = locate_rising_root(a, phi(a), b, phi(b), 1e-12, phi);
            assert!(phi(t) >= 0.0, "right side of the root");
            assert!((t - root).abs() < 2e-12, "{t} vs {root}");
        }
    }

    #[test]
    fn root_at_the_right_end_is_returned_exactly() {
        let phi = |t: f64| t - 2.0;
        let t = locate_rising_root(1.0, -1.0, 2.0, 0.0, 1e-12, phi);
        assert_eq!(t, 2.0);
    }
}
