//! What a system declares about itself, checked once per integration: quadratures, per-state
//! absolute tolerances and the sparsity pattern with its column colouring.

use super::colouring::Colouring;
use super::error::SolverError;
use super::options::SolverOptions;
use super::sparsity::Sparsity;
use super::system::OdeSystem;

/// The declared structure of the system being integrated.
#[derive(Debug, Clone)]
pub(crate) struct Structure {
    /// Trailing quadrature states (see `OdeSystem::quadrature_count`).
    pub(crate) quadratures: usize,
    /// Absolute tolerance of each state, atol·s_i, in its unit.
    pub(crate) absolute: Vec<f64>,
    /// Floor of each finite-difference increment, atol_i/rtol, in the state's unit.
    pub(crate) difference_scales: Vec<f64>,
    /// The declared sparsity pattern with its column colouring, if any.
    pub(crate) pattern: Option<(Sparsity, Colouring)>,
}

impl Structure {
    /// The structure of an undeclared system of n states: no quadratures, atol for every
    /// state, dense Jacobian.
    pub(crate) fn new(n: usize, options: &SolverOptions) -> Self {
        Self {
            quadratures: 0,
            absolute: vec![options.absolute_tolerance; n],
            difference_scales: vec![options.absolute_tolerance / options.relative_tolerance; n],
            pattern: None,
        }
    }

    /// Takes what `system` (of the n states this structure was made for) declares: scales
    /// s_i positive and finite, one per state, giving atol_i = atol·s_i; a pattern of
    /// dimension n whose trailing quadrature columns are empty, coloured here (or the colouring
    /// of the last call kept, when the pattern is the same).
    pub(crate) fn learn(
        &mut self,
        system: &impl OdeSystem,
        options: &SolverOptions,
    ) -> Result<(), SolverError> {
        let n = self.absolute.len();
        self.quadratures = system.quadrature_count().min(n);
        let atol = options.absolute_tolerance;
        match system.absolute_tolerance_scales() {
            None => self.absolute.fill(atol),
            Some(scales) => {
                if scales.len() != n {
                    return Err(SolverError::DimensionMismatch {
                        what: "absolute tolerance scales",
                        expected: n,
                        found: scales.len(),
                    });
                }
                for (index, (a, &value)) in self.absolute.iter_mut().zip(&scales).enumerate() {
                    if !(value.is_finite() && value > 0.0) {
                        return Err(SolverError::InvalidToleranceScale { index, value });
                    }
                    *a = atol * value;
                }
            }
        }
        for (d, a) in self.difference_scales.iter_mut().zip(&self.absolute) {
            *d = a / options.relative_tolerance;
        }
        self.pattern = match system.sparsity() {
            None => None,
            Some(pattern) => {
                if pattern.dimension() != n {
                    return Err(SolverError::DimensionMismatch {
                        what: "sparsity pattern",
                        expected: n,
                        found: pattern.dimension(),
                    });
                }
                for index in n - self.quadratures..n {
                    if let Some(&row) = pattern.rows_of(index).first() {
                        return Err(SolverError::QuadratureInPattern { index, row });
                    }
                }
                match self.pattern.take() {
                    Some((known, colouring)) if known == pattern => Some((known, colouring)),
                    _ => {
                        let colouring = Colouring::greedy(&pattern);
                        Some((pattern, colouring))
                    }
                }
            }
        };
        Ok(())
    }
}
