//! Standard ODE test problems shared by the solver's tests and benchmarks.

use nalgebra::DMatrix;

use super::system::OdeSystem;

/// Van der Pol oscillator y₁' = y₂, y₂' = μ(1 − y₁²)y₂ − y₁ (van der Pol 1926; Hairer & Wanner
/// 1996, §IV.1, unscaled time); stiff for large μ, with relaxation period ≈ (3 − 2 ln 2)μ.
#[derive(Debug, Clone, Copy)]
pub struct VanDerPol {
    /// Stiffness parameter μ.
    pub mu: f64,
    /// Whether `jacobian` supplies the analytic Jacobian (else the solver differentiates).
    pub analytic_jacobian: bool,
}

impl OdeSystem for VanDerPol {
    fn dimension(&self) -> usize {
        2
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = self.mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
    }

    fn jacobian(&mut self, _t: f64, y: &[f64], jac: &mut DMatrix<f64>) -> bool {
        if self.analytic_jacobian {
            jac[(0, 0)] = 0.0;
            jac[(0, 1)] = 1.0;
            jac[(1, 0)] = -2.0 * self.mu * y[0] * y[1] - 1.0;
            jac[(1, 1)] = self.mu * (1.0 - y[0] * y[0]);
        }
        self.analytic_jacobian
    }
}

/// Robertson's chemical kinetics (Robertson 1966; Hairer & Wanner 1996, eq. IV.1.4):
/// y₁' = −0.04y₁ + 10⁴y₂y₃, y₂' = 0.04y₁ − 10⁴y₂y₃ − 3·10⁷y₂², y₃' = 3·10⁷y₂²; Σy conserved.
#[derive(Debug, Clone, Copy, Default)]
pub struct Robertson;

impl OdeSystem for Robertson {
    fn dimension(&self) -> usize {
        3
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let slow = 0.04 * y[0];
        let coupling = 1e4 * y[1] * y[2];
        let fast = 3e7 * y[1] * y[1];
        dy[0] = -slow + coupling;
        dy[1] = slow - coupling - fast;
        dy[2] = fast;
    }

    fn jacobian(&mut self, _t: f64, y: &[f64], jac: &mut DMatrix<f64>) -> bool {
        jac[(0, 0)] = -0.04;
        jac[(0, 1)] = 1e4 * y[2];
        jac[(0, 2)] = 1e4 * y[1];
        jac[(1, 0)] = 0.04;
        jac[(1, 1)] = -1e4 * y[2] - 6e7 * y[1];
        jac[(1, 2)] = -1e4 * y[1];
        jac[(2, 0)] = 0.0;
        jac[(2, 1)] = 6e7 * y[1];
        jac[(2, 2)] = 0.0;
        true
    }
}

/// Linear stiff chain y₀' = −k₀(y₀ − 1), y_i' = −k_i(y_i − y_{i−1}), with rates k_i spaced
/// logarithmically from `fastest` down to `slowest` (1/s): a cascade of first-order lags whose
/// states all tend to 1, no analytic Jacobian.
#[derive(Debug, Clone)]
pub struct StiffChain {
    rates: Vec<f64>,
}

impl StiffChain {
    /// A chain of `length` ≥ 2 lags with rates from `fastest` to `slowest`, 1/s.
    pub fn new(length: usize, fastest: f64, slowest: f64) -> Self {
        let last = length.max(2) - 1;
        let ratio = (slowest / fastest).ln();
        let rates = (0..=last)
            .map(|i| fastest * (ratio * i as f64 / last as f64).exp())
            .collect();
        Self { rates }
    }
}

impl OdeSystem for StiffChain {
    fn dimension(&self) -> usize {
        self.rates.len()
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let mut upstream = 1.0;
        for ((d, &yi), &k) in dy.iter_mut().zip(y).zip(&self.rates) {
            *d = -k * (yi - upstream);
            upstream = yi;
        }
    }
}
