//! Forward finite-difference approximation of ∂f/∂y and ∂f/∂t.

use nalgebra::DMatrix;

use super::system::OdeSystem;

/// √ε of f64: the increment that balances truncation and rounding in a forward difference.
const SQRT_EPSILON: f64 = 1.490_116_119_384_765_6e-8;

/// Fills `jac` column by column with (f(t, y + δ_j e_j) − f(t, y))/δ_j, δ_j = √ε·max(|y_j|,
/// `scale`) (Dennis & Schnabel 1996, §5.4), for the columns before `columns`; the others are
/// set to zero (the system's quadratures). `y` is restored on return; `f0` is f(t, y).
/// Returns the number of right-hand-side evaluations spent.
#[allow(clippy::too_many_arguments)]
pub(crate) fn finite_difference(
    system: &mut impl OdeSystem,
    t: f64,
    y: &mut [f64],
    f0: &[f64],
    scale: f64,
    columns: usize,
    work: &mut [f64],
    jac: &mut DMatrix<f64>,
) -> usize {
    let n = y.len();
    let columns = columns.min(n);
    for j in columns..n {
        jac.column_mut(j).fill(0.0);
    }
    for j in 0..columns {
        let yj = y[j];
        y[j] = yj + SQRT_EPSILON * yj.abs().max(scale);
        let delta = y[j] - yj;
        system.rhs(t, y, work);
        y[j] = yj;
        for (i, w) in work.iter().enumerate() {
            jac[(i, j)] = (w - f0[i]) / delta;
        }
    }
    columns
}

/// Fills `dfdt` with (f(t + δ_t, y) − f(t, y))/δ_t, δ_t = √ε·max(|t|, 1 s).
pub(crate) fn time_derivative(
    system: &mut impl OdeSystem,
    t: f64,
    y: &[f64],
    f0: &[f64],
    work: &mut [f64],
    dfdt: &mut [f64],
) {
    let shifted = t + SQRT_EPSILON * t.abs().max(1.0);
    let delta_t = shifted - t;
    system.rhs(shifted, y, work);
    for (i, d) in dfdt.iter_mut().enumerate() {
        *d = (work[i] - f0[i]) / delta_t;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::solver::test_problems::VanDerPol;

    /// Forward differences agree with the analytic Van der Pol Jacobian to O(√ε) relative.
    #[test]
    fn finite_differences_match_the_analytic_jacobian() {
        let mut system = VanDerPol {
            mu: 1000.0,
            analytic_jacobian: true,
        };
        let mut y = [1.3, -0.7];
        let mut f0 = [0.0; 2];
        system.rhs(0.0, &y, &mut f0);
        let mut exact = DMatrix::zeros(2, 2);
        assert!(system.jacobian(0.0, &y, &mut exact));
        let mut approx = DMatrix::zeros(2, 2);
        let mut work = [0.0; 2];
        finite_difference(
            &mut system,
            0.0,
            &mut y,
            &f0,
            0.1,
            2,
            &mut work,
            &mut approx,
        );
        assert_eq!(y, [1.3, -0.7]);
        for (a, e) in approx.iter().zip(exact.iter()) {
            assert!((a - e).abs() <= 1e-6 * e.abs().max(1.0), "{a} vs {e}");
        }
        let mut dfdt = [1.0; 2];
        time_derivative(&mut system, 0.0, &y, &f0, &mut work, &mut dfdt);
        assert_eq!(dfdt, [0.0, 0.0]);
    }
}
