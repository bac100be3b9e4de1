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
    /// Positions eliminated from the stage systems with their velocities (see
    /// `OdeSystem::kinematic_pairs`).
    pub(crate) kinematic: Vec<(usize, usize)>,
    /// Absolute tolerance of each state, atol·s_i, in its unit.
    pub(crate) absolute: Vec<f64>,
    /// Floor of each finite-difference increment, atol_i/rtol, in the state's unit.
    pub(crate) difference_scales: Vec<f64>,
    /// The pattern finite differences fill, with its column colouring, if the system declared
    /// one: the declared pattern less the analytic entries when those are taken.
    pub(crate) pattern: Option<(Sparsity, Colouring)>,
    /// The analytic entries the system fills itself (see `OdeSystem::analytic_pattern`), when
    /// they save colours.
    pub(crate) analytic: Option<Sparsity>,
    /// The pattern and analytic entries the system declared at the last call, from which the
    /// two above were made.
    declared: Option<(Sparsity, Option<Sparsity>)>,
}

impl Structure {
    /// The structure of an undeclared system of n states: no quadratures, atol for every
    /// state, dense Jacobian.
    pub(crate) fn new(n: usize, options: &SolverOptions) -> Self {
        Self {
            quadratures: 0,
            kinematic: Vec::new(),
            absolute: vec![options.absolute_tolerance; n],
            difference_scales: vec![options.absolute_tolerance / options.relative_tolerance; n],
            pattern: None,
            analytic: None,
            declared: None,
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
        let pattern = system.sparsity();
        self.kinematic = system.kinematic_pairs();
        self.check_kinematic(n, pattern.as_ref())?;
        let Some(pattern) = pattern else {
            (self.pattern, self.analytic, self.declared) = (None, None, None);
            return Ok(());
        };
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
        let declared = (pattern, system.analytic_pattern());
        if self.declared.as_ref() != Some(&declared) || self.pattern.is_none() {
            let (differenced, colouring, analytic) = Self::split(&declared.0, &declared.1)?;
            self.pattern = Some((differenced, colouring));
            self.analytic = analytic;
            self.declared = Some(declared);
        }
        Ok(())
    }

    /// The sparsity pattern the system declared, analytic entries included, if any.
    pub(crate) fn declared_pattern(&self) -> Option<&Sparsity> {
        self.declared.as_ref().map(|(pattern, _)| pattern)
    }

    /// The kinematic pairs' rules: q and u leading states and different, each q once, no u a
    /// q, and row q of a declared `pattern` the one entry u.
    fn check_kinematic(&self, n: usize, pattern: Option<&Sparsity>) -> Result<(), SolverError> {
        let m = n - self.quadratures;
        let mut position = vec![false; m];
        for &(q, _) in self.kinematic.iter().filter(|&&(q, _)| q < m) {
            position[q] = true;
        }
        let mut seen = vec![false; m];
        for &(q, u) in &self.kinematic {
            let fail = |rule| Err(SolverError::InvalidKinematicPair { q, u, rule });
            if q >= m || u >= m || q == u {
                return fail("both must be leading states (not quadratures) and differ");
            }
            if std::mem::replace(&mut seen[q], true) {
                return fail("a position may be paired once");
            }
            if position[u] {
                return fail("the velocity may not be a position of another pair");
            }
            if let Some(p) = pattern {
                if (0..n).any(|c| p.contains(q, c) != (c == u)) {
                    return fail("the pattern must give the position's row the one entry u");
                }
            }
        }
        Ok(())
    }

    /// The pattern to difference with its colouring, and the analytic entries to take: the
    /// declared `pattern` less `analytic` when that needs fewer colours, else the whole pattern
    /// and none.
    fn split(
        pattern: &Sparsity,
        analytic: &Option<Sparsity>,
    ) -> Result<(Sparsity, Colouring, Option<Sparsity>), SolverError> {
        let whole = Colouring::greedy(pattern);
        let Some(analytic) = analytic else {
            return Ok((pattern.clone(), whole, None));
        };
        if analytic.dimension() != pattern.dimension() {
            return Err(SolverError::DimensionMismatch {
                what: "analytic Jacobian pattern",
                expected: pattern.dimension(),
                found: analytic.dimension(),
            });
        }
        let outside = (0..analytic.dimension())
            .flat_map(|column| {
                analytic
                    .rows_of(column)
                    .iter()
                    .map(move |&row| (row, column))
            })
            .find(|&(row, column)| !pattern.contains(row, column));
        if let Some((row, column)) = outside {
            return Err(SolverError::AnalyticOutsidePattern { row, column });
        }
        let differenced = pattern.without(analytic);
        let colouring = Colouring::greedy(&differenced);
        Ok(if colouring.colour_count() < whole.colour_count() {
            (differenced, colouring, Some(analytic.clone()))
        } else {
            (pattern.clone(), whole, None)
        })
    }
}
