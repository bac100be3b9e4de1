//! Work counters of an integrator.

/// Counters accumulated over the whole life of a solver (an `Integrator` or another `Solver`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct SolverStats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected step attempts (error too large, non-finite values or singular matrix).
    pub rejected_steps: usize,
    /// Calls of `OdeSystem::rhs`, including those for finite-difference Jacobians.
    pub rhs_evaluations: usize,
    /// Jacobian evaluations (analytic or finite-difference).
    pub jacobian_evaluations: usize,
    /// LU factorisations of the iteration matrix.
    pub lu_decompositions: usize,
    /// Events located and returned.
    pub events: usize,
}
