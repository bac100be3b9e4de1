//! Natural cubic spline through samples at increasing abscissae: C² between the samples, its
//! derivative exact for the interpolant (de Boor, A Practical Guide to Splines, 1978, ch. IV).

/// The second derivatives M_j of the natural cubic spline through (x_j, y_j), from the
/// tridiagonal system h_(j−1)·M_(j−1) + 2(h_(j−1) + h_j)·M_j + h_j·M_(j+1) = 6·(δ_j − δ_(j−1)),
/// M_0 = M_n = 0 (δ_j the slope of interval j), solved by the Thomas algorithm.
pub(super) fn second_derivatives(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<f64> = (0..n - 1).map(|j| (y[j + 1] - y[j]) / h[j]).collect();
    // Forward elimination over the interior unknowns 1..n-1.
    let mut diag = vec![0.0; n];
    let mut rhs = vec![0.0; n];
    for j in 1..n - 1 {
        diag[j] = 2.0 * (h[j - 1] + h[j]);
        rhs[j] = 6.0 * (slope[j] - slope[j - 1]);
        if j > 1 {
            let factor = h[j - 1] / diag[j - 1];
            diag[j] -= factor * h[j - 1];
            rhs[j] -= factor * rhs[j - 1];
        }
    }
    for j in (1..n - 1).rev() {
        m[j] = (rhs[j] - h[j] * m[j + 1]) / diag[j];
    }
    m
}

/// Value and derivative at `t` of the spline piece on [x0, x1] with values y0, y1 and second
/// derivatives m0, m1: y = a·y0 + b·y1 + ((a³ − a)·m0 + (b³ − b)·m1)·h²/6, a = (x1 − t)/h, b = 1 − a.
pub(super) fn piece(x: [f64; 2], y: [f64; 2], m: [f64; 2], t: f64) -> (f64, f64) {
    let h = x[1] - x[0];
    let a = (x[1] - t) / h;
    let b = (t - x[0]) / h;
    let value =
        a * y[0] + b * y[1] + ((a * a * a - a) * m[0] + (b * b * b - b) * m[1]) * h * h / 6.0;
    let rate =
        (y[1] - y[0]) / h + ((1.0 - 3.0 * a * a) * m[0] + (3.0 * b * b - 1.0) * m[1]) * h / 6.0;
    (value, rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(x: &[f64], y: &[f64], m: &[f64], t: f64) -> (f64, f64) {
        let k = x.partition_point(|&v| v <= t).clamp(1, x.len() - 1) - 1;
        piece([x[k], x[k + 1]], [y[k], y[k + 1]], [m[k], m[k + 1]], t)
    }

    #[test]
    fn the_spline_interpolates_and_is_twice_continuously_differentiable() {
        let x = [0.0, 0.7, 1.5, 1.9, 3.0, 4.2];
        let y = [0.0, 1.0, -0.5, 0.3, 2.0, 1.0];
        let m = second_derivatives(&x, &y);
        for j in 0..x.len() {
            assert!((eval(&x, &y, &m, x[j]).0 - y[j]).abs() < 1e-14);
        }
        assert_eq!((m[0], m[5]), (0.0, 0.0), "natural ends");
        // First derivatives match at the interior knots from both sides.
        for j in 1..x.len() - 1 {
            let left = piece([x[j - 1], x[j]], [y[j - 1], y[j]], [m[j - 1], m[j]], x[j]).1;
            let right = piece([x[j], x[j + 1]], [y[j], y[j + 1]], [m[j], m[j + 1]], x[j]).1;
            assert!((left - right).abs() < 1e-12, "knot {j}: {left} {right}");
        }
    }

    #[test]
    fn the_derivative_agrees_with_finite_differences_and_a_cosine_is_reproduced() {
        let x: Vec<f64> = (0..=200).map(|k| 0.05 * k as f64).collect();
        let y: Vec<f64> = x.iter().map(|t| (1.3 * t).cos()).collect();
        let m = second_derivatives(&x, &y);
        for t in [1.01, 3.333, 7.77] {
            let (v, d) = eval(&x, &y, &m, t);
            // Cubic-spline error bounds: 5h⁴/384·max|f⁗| = 2.3e-7, h³/24·max|f⁗| = 1.5e-5.
            assert!((v - (1.3 * t).cos()).abs() < 2.4e-7, "value at {t}");
            assert!((d + 1.3 * (1.3 * t).sin()).abs() < 1.5e-5, "rate at {t}");
            let e = 1e-6;
            let fd = (eval(&x, &y, &m, t + e).0 - eval(&x, &y, &m, t - e).0) / (2.0 * e);
            assert!((d - fd).abs() < 1e-8, "{d} against {fd}");
        }
    }
}
