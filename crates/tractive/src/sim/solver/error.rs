//! Typed errors of the ODE integrator.

use thiserror::Error;

/// Everything that can stop an integration before it reaches its goal.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolverError {
    /// A solver option is out of its valid range.
    #[error("invalid solver option `{name}` = {value}: {reason}")]
    InvalidOption {
        /// Name of the option field.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// What the value must satisfy.
        reason: &'static str,
    },
    /// A vector or matrix has the wrong size.
    #[error("dimension mismatch in {what}: expected {expected}, found {found}")]
    DimensionMismatch {
        /// Which quantity has the wrong size.
        what: &'static str,
        /// The integrator's dimension.
        expected: usize,
        /// The size found.
        found: usize,
    },
    /// A per-state absolute tolerance factor (`OdeSystem::absolute_tolerance_scales`) is not
    /// positive and finite.
    #[error("absolute tolerance scale of state {index} = {value}: must be positive and finite")]
    InvalidToleranceScale {
        /// Index of the state.
        index: usize,
        /// The rejected factor.
        value: f64,
    },
    /// A declared sparsity pattern has a derivative reading a trailing quadrature state, which
    /// by definition is in no right-hand side.
    #[error("sparsity pattern: derivative {row} reads quadrature state {index}")]
    QuadratureInPattern {
        /// Index of the quadrature state.
        index: usize,
        /// The derivative declared to read it.
        row: usize,
    },
    /// A declared analytic Jacobian entry (`OdeSystem::analytic_pattern`) lies outside the
    /// declared sparsity pattern.
    #[error("analytic Jacobian entry ({row}, {column}) is outside the sparsity pattern")]
    AnalyticOutsidePattern {
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        column: usize,
    },
    /// A declared kinematic pair (`OdeSystem::kinematic_pairs`) breaks one of its rules.
    #[error("kinematic pair ({q}, {u}): {rule}")]
    InvalidKinematicPair {
        /// The position state.
        q: usize,
        /// The velocity state.
        u: usize,
        /// The rule it breaks.
        rule: &'static str,
    },
    /// The requested end time lies before the current time or is not finite.
    #[error("invalid integration interval: t = {t} s, t_stop = {t_stop} s")]
    InvalidInterval {
        /// Current time, s.
        t: f64,
        /// Requested end time, s.
        t_stop: f64,
    },
    /// The step size fell below the resolution of the time axis.
    #[error("step size underflow at t = {t:.6} s (h = {h:.3e} s)")]
    StepSizeUnderflow {
        /// Time of the last accepted point, s.
        t: f64,
        /// The step size that was too small, s.
        h: f64,
    },
    /// The step budget of one `integrate` call was used up.
    #[error("more than {max_steps} steps needed; stopped at t = {t:.6} s")]
    TooManySteps {
        /// Time of the last accepted point, s.
        t: f64,
        /// The budget (`SolverOptions::max_steps`).
        max_steps: usize,
    },
    /// A state component is NaN or infinite.
    #[error("non-finite state component {index} at t = {t:.6} s")]
    NonFiniteState {
        /// Time, s.
        t: f64,
        /// Index of the offending component.
        index: usize,
    },
    /// The right-hand side (or its Jacobian) returned NaN or infinity.
    #[error("non-finite derivative in component {index} at t = {t:.6} s")]
    NonFiniteDerivative {
        /// Time, s.
        t: f64,
        /// Index of the offending component.
        index: usize,
    },
    /// diffsol's BDF method failed (see `DiffsolBdf`); its message.
    #[cfg(feature = "diffsol")]
    #[error("diffsol BDF failed at t = {t} s: {message}")]
    Diffsol {
        /// Time of the last accepted point, s.
        t: f64,
        /// diffsol's description of the failure.
        message: String,
    },
    /// The iteration matrix I/(hγ) − J stayed singular after step-size reductions.
    #[error("singular iteration matrix at t = {t:.6} s (h = {h:.3e} s)")]
    SingularMatrix {
        /// Time of the last accepted point, s.
        t: f64,
        /// The last step size tried, s.
        h: f64,
    },
}

impl SolverError {
    /// Whether the failure met the integration on its way (the step size, the step budget, a
    /// non-finite value, a singular matrix), rather than refusing its start (an option, a size,
    /// the system's structure or the interval).
    pub fn is_during_run(&self) -> bool {
        match self {
            SolverError::InvalidOption { .. }
            | SolverError::DimensionMismatch { .. }
            | SolverError::InvalidToleranceScale { .. }
            | SolverError::QuadratureInPattern { .. }
            | SolverError::AnalyticOutsidePattern { .. }
            | SolverError::InvalidKinematicPair { .. }
            | SolverError::InvalidInterval { .. } => false,
            SolverError::StepSizeUnderflow { .. }
            | SolverError::TooManySteps { .. }
            | SolverError::NonFiniteState { .. }
            | SolverError::NonFiniteDerivative { .. }
            | SolverError::SingularMatrix { .. } => true,
            #[cfg(feature = "diffsol")]
            SolverError::Diffsol { .. } => true,
        }
    }
}
