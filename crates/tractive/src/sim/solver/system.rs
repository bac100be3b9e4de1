//! What the integrator needs from a model: its right-hand side and its event functions.

use nalgebra::DMatrix;

use super::sparsity::Sparsity;

/// An ODE system y' = f(t, y) of fixed dimension.
pub trait OdeSystem {
    /// Number of state components.
    fn dimension(&self) -> usize;

    /// Writes f(t, y) into `dy`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);

    /// Writes the Jacobian ∂f/∂y at (t, y) into `jac` (dimension × dimension) and returns true,
    /// or returns false when no analytic Jacobian exists; the integrator then uses forward
    /// finite differences with increments scaled to each component.
    fn jacobian(&mut self, t: f64, y: &[f64], jac: &mut DMatrix<f64>) -> bool {
        let _ = (t, y, jac);
        false
    }

    /// Number of trailing states that are quadratures (q' = g(y), q in no right-hand side):
    /// their Jacobian columns are exactly zero, so finite differences skip them.
    fn quadrature_count(&self) -> usize {
        0
    }

    /// Whether f does not depend on t explicitly: then ∂f/∂t = 0 and costs no evaluation.
    fn is_autonomous(&self) -> bool {
        false
    }

    /// Which states each derivative reads (see [`Sparsity`]), or `None` to treat ∂f/∂y as
    /// dense. With a pattern, finite-difference Jacobians cost one evaluation per column
    /// colour instead of one per column. The trailing quadrature columns (see
    /// `quadrature_count`) must be empty in a declared pattern.
    fn sparsity(&self) -> Option<Sparsity> {
        None
    }

    /// The entries of ∂f/∂y that the system computes itself ([`OdeSystem::analytic_jacobian`]),
    /// a part of the declared [`OdeSystem::sparsity`] (ignored without one), or `None` (the
    /// default) when finite differences give every entry. Finite differences then skip them:
    /// a column whose every entry is analytic is not perturbed, and two columns that share only
    /// analytic rows may share a colour. The solver takes them where that saves evaluations
    /// (fewer colours) and differences the whole pattern otherwise.
    fn analytic_pattern(&self) -> Option<Sparsity> {
        None
    }

    /// Writes the entries of [`OdeSystem::analytic_pattern`] at (t, y) into `jac`, leaving every
    /// other entry as it is, and returns the number of right-hand-side evaluations it spent.
    fn analytic_jacobian(&mut self, t: f64, y: &[f64], jac: &mut DMatrix<f64>) -> usize {
        let _ = (t, y, jac);
        0
    }

    /// Pairs (q, u) of states whose derivative is exactly another state, q′ = y_u and nothing
    /// else (a position and its velocity), both leading states (not quadratures), each q
    /// once and no u a q. The stage systems then eliminate each q: one row and column fewer
    /// to factorise per pair. A declared sparsity pattern must give row q the one entry u.
    fn kinematic_pairs(&self) -> Vec<(usize, usize)> {
        Vec::new()
    }

    /// Called at the end of every accepted step (or at the located event point) with the new
    /// (t, y); unless it is an event point, the last `rhs` call was at this point.
    fn step_accepted(&mut self, t: f64, y: &[f64]) {
        let _ = (t, y);
    }

    /// Per-state factors s_i of the absolute tolerance, or `None` for all 1: state i is held
    /// to atol·s_i + rtol·|y_i| (in the unit of y_i) in the error norm, the initial-step
    /// estimate and the finite-difference increments. A state in kA next to one in A gets a
    /// factor 10⁻³. Each factor must be positive and finite, one per state.
    fn absolute_tolerance_scales(&self) -> Option<Vec<f64>> {
        None
    }
}

/// Root functions g_k(t, y) that stop the integration.
///
/// Only upward crossings fire: event k fires where g_k goes from negative to ≥ 0. Write g so
/// that the event is g rising through zero (negate it for the opposite direction). A function
/// that is already ≥ 0 at the start of an `integrate` call must first become negative before it
/// can fire again, so an event does not re-fire at the point where it was located.
pub trait EventFunctions {
    /// Number of event functions.
    fn count(&self) -> usize;

    /// Writes g_k(t, y) for every k into `out` (length `count()`).
    fn evaluate(&self, t: f64, y: &[f64], out: &mut [f64]);
}

/// The empty set of event functions: integrate to `t_stop` without events.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoEvents;

impl EventFunctions for NoEvents {
    fn count(&self) -> usize {
        0
    }

    fn evaluate(&self, _t: f64, _y: &[f64], _out: &mut [f64]) {}
}
