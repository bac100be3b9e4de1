//! Forward finite-difference approximation of ∂f/∂y and ∂f/∂t.

use nalgebra::DMatrix;

use super::system::OdeSystem;

/// √ε of f64: the increment that balances truncation and rounding in a forward difference.
const SQRT_EPSILON: f64 = 1.490_116_119_384_765_6e-8;

/// Fills `jac` column by column with (f(t, y + δ_j e_j) − f(t, y))/δ_j, δ_j = √ε·max(|y_j|,
/// `scale`) (Dennis & Schnabel 1996, §5.4). `y` is restored on return; `f0` is f(t, y).
pub(crate) fn finite_difference(
    system: &mut impl OdeSystem,
    t: f64,
    y: &mut [f64],
    f0: &[f64],
    scale: f64,
    work: &mut [f64],
    jac: &mut DMatrix<f64>,
) {
    let n = y.len();
    for j in 0..n {
        let yj = y[j];
        y[j] = yj + SQRT_EPSILON * yj.abs().max(scale);
        let delta = y[j] - yj;
        system.rhs(t, y, work);
        y[j] = yj;
        for (i, w) in work.iter().enumerate() {
            jac[(i, j)] = (w - f0[i]) / delta;
        }
    }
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
