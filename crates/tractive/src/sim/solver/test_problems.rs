//! Standard ODE test problems shared by the solver's tests and benchmarks.

use nalgebra::DMatrix;

use super::sparsity::Sparsity;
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

/// Diffusion coefficient α of the Brusselator with diffusion (Hairer & Wanner 1996, §IV.1).
const BRUSSELATOR_ALPHA: f64 = 1.0 / 50.0;

/// The Brusselator with diffusion on N interior grid points x_i = i/(N + 1) (Lefever & Nicolis
/// 1971; Hairer & Wanner 1996, eq. IV.1.6'), method of lines:
/// u_i' = 1 + u_i²v_i − 4u_i + α(N+1)²(u_{i−1} − 2u_i + u_{i+1}),
/// v_i' = 3u_i − u_i²v_i + α(N+1)²(v_{i−1} − 2v_i + v_{i+1}), α = 1/50, with the boundary
/// values u_0 = u_{N+1} = 1, v_0 = v_{N+1} = 3 and the start u_i = 1 + sin 2πx_i, v_i = 3.
/// States interleaved (u_1, v_1, u_2, v_2, …), so ∂f/∂y is banded: each derivative reads its
/// own point and the same species at the two neighbours, 2N states, 4 entries per row. The
/// diffusion eigenvalues reach −4α(N+1)² (−338 for N = 64): stiff over t ∈ [0, 10].
#[derive(Debug, Clone, Copy)]
pub struct Brusselator {
    /// Number of interior grid points N.
    pub points: usize,
    /// Whether `sparsity` declares the banded pattern (else the solver treats ∂f/∂y as dense).
    pub declare_sparsity: bool,
}

impl Brusselator {
    /// The initial state u_i = 1 + sin 2πx_i, v_i = 3, interleaved.
    pub fn initial_state(&self) -> Vec<f64> {
        let spacing = 1.0 / (self.points + 1) as f64;
        (1..=self.points)
            .flat_map(|i| {
                let x = i as f64 * spacing;
                [1.0 + (2.0 * std::f64::consts::PI * x).sin(), 3.0]
            })
            .collect()
    }
}

impl OdeSystem for Brusselator {
    fn dimension(&self) -> usize {
        2 * self.points
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.points;
        let diffusion = BRUSSELATOR_ALPHA * ((n + 1) * (n + 1)) as f64;
        for i in 0..n {
            let (u, v) = (y[2 * i], y[2 * i + 1]);
            let (u_left, v_left) = if i == 0 {
                (1.0, 3.0)
            } else {
                (y[2 * i - 2], y[2 * i - 1])
            };
            let (u_right, v_right) = if i + 1 == n {
                (1.0, 3.0)
            } else {
                (y[2 * i + 2], y[2 * i + 3])
            };
            let reaction = u * u * v;
            dy[2 * i] = 1.0 + reaction - 4.0 * u + diffusion * (u_left - 2.0 * u + u_right);
            dy[2 * i + 1] = 3.0 * u - reaction + diffusion * (v_left - 2.0 * v + v_right);
        }
    }

    fn is_autonomous(&self) -> bool {
        true
    }

    fn sparsity(&self) -> Option<Sparsity> {
        if !self.declare_sparsity {
            return None;
        }
        let n = self.points;
        let mut pattern = Sparsity::new(2 * n);
        for i in 0..n {
            let (u, v) = (2 * i, 2 * i + 1);
            for row in [u, v] {
                pattern.add(row, u);
                pattern.add(row, v);
                if i > 0 {
                    pattern.add(row, row - 2);
                }
                if i + 1 < n {
                    pattern.add(row, row + 2);
                }
            }
        }
        Some(pattern)
    }
}
