//! Scalar root finding: Newton's method safeguarded by bisection on a bracket.

use super::params::CircuitError;

/// Most bracket expansions (doublings of the initial width).
const MAX_EXPANSIONS: usize = 80;
/// Most Newton/bisection iterations inside the bracket.
const MAX_ITERATIONS: usize = 200;

/// Root of `f` (returning value and derivative) starting from the interval [a, b], which is
/// widened away from `a` until the sign changes; Newton steps that leave the bracket are
/// replaced by bisection (safeguarded Newton, e.g. Press et al., "rtsafe").
pub(super) fn find_root(
    mut f: impl FnMut(f64) -> Result<(f64, f64), CircuitError>,
    a: f64,
    b: f64,
) -> Result<f64, CircuitError> {
    let (fa, _) = f(a)?;
    if fa == 0.0 {
        return Ok(a);
    }
    let width = if b == a { 1.0 } else { b - a };
    let mut b = a + width;
    let mut expansions = 0;
    loop {
        let (fb, _) = f(b)?;
        if fb == 0.0 {
            return Ok(b);
        }
        if fb.is_nan() {
            return Err(CircuitError::NoOperatingPoint {
                reason: "circuit equation not finite",
            });
        }
        if fb.signum() != fa.signum() {
            break;
        }
        expansions += 1;
        if expansions > MAX_EXPANSIONS {
            return Err(CircuitError::NoOperatingPoint {
                reason: "no sign change of the circuit equation found",
            });
        }
        b = a + 2.0 * (b - a);
    }
    let (mut same_as_a, mut other) = (a, b);
    let mut x = 0.5 * (a + b);
    for _ in 0..MAX_ITERATIONS {
        let (fx, dfx) = f(x)?;
        if fx == 0.0 {
            return Ok(x);
        }
        if fx.signum() == fa.signum() {
            same_as_a = x;
        } else {
            other = x;
        }
        let newton = x - fx / dfx;
        let inside = newton.is_finite() && (newton - same_as_a) * (newton - other) < 0.0;
        let next = if inside {
            newton
        } else {
            0.5 * (same_as_a + other)
        };
        let tolerance = 1e-14 * next.abs() + 1e-13;
        if (next - x).abs() <= tolerance || (other - same_as_a).abs() <= tolerance {
            return Ok(next);
        }
        x = next;
    }
    Err(CircuitError::NoOperatingPoint {
        reason: "root finder did not converge",
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cube_root_with_expansion() {
        let root = find_root(|x| Ok((x * x * x - 1000.0, 3.0 * x * x)), 0.0, 1.0).unwrap();
        assert!((root - 10.0).abs() <= 1e-12);
    }

    #[test]
    fn reports_missing_sign_change() {
        let result = find_root(|x| Ok((x * x + 1.0, 2.0 * x)), 0.0, 1.0);
        assert!(matches!(result, Err(CircuitError::NoOperatingPoint { .. })));
    }
}
