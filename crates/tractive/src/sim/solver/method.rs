//! The interface of an integration method, shared by our Rosenbrock-W integrator and any other.

use super::error::SolverError;
use super::observer::Observer;
use super::output_clock::OutputClock;
use super::stats::SolverStats;
use super::system::{EventFunctions, OdeSystem};

/// Checks the arguments of an `integrate` call on a solver of n states: the system and the
/// state have n components, t ≤ t_stop are finite (s), and y is finite.
pub(crate) fn check_call(
    n: usize,
    system: &impl OdeSystem,
    t: f64,
    y: &[f64],
    t_stop: f64,
) -> Result<(), SolverError> {
    for (what, found) in [("system dimension", system.dimension()), ("state", y.len())] {
        if found != n {
            return Err(SolverError::DimensionMismatch {
                what,
                expected: n,
                found,
            });
        }
    }
    if !(t.is_finite() && t_stop.is_finite() && t_stop >= t) {
        return Err(SolverError::InvalidInterval { t, t_stop });
    }
    if let Some(index) = y.iter().position(|v| !v.is_finite()) {
        return Err(SolverError::NonFiniteState { t, index });
    }
    Ok(())
}

/// Why `Solver::integrate` returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// t reached `t_stop` exactly.
    ReachedStop,
    /// Event function `index` rose through zero; t and y are the located event point.
    Event {
        /// Index of the event function that fired (the lowest one if several fire together).
        index: usize,
    },
}

/// A method that integrates an [`OdeSystem`] from event to event.
pub trait Solver {
    /// Integrates from (t, y) towards `t_stop` ≥ t. Returns at `t_stop` or at the first event
    /// (see [`EventFunctions`] for the crossing rule); t and y are updated to the point reached,
    /// also on error (then to the last accepted point). Samples due on `clock` in
    /// [t, reached point] go to `observer.sample` from the dense output, and every accepted
    /// step end (or the event point) to `observer.accepted`. Each call starts afresh, because
    /// the caller may have changed the model at the event where the last one stopped.
    #[allow(clippy::too_many_arguments)]
    fn integrate<S: OdeSystem, E: EventFunctions, O: Observer>(
        &mut self,
        system: &mut S,
        events: &E,
        t: &mut f64,
        y: &mut [f64],
        t_stop: f64,
        observer: &mut O,
        clock: &mut OutputClock,
    ) -> Result<StopReason, SolverError>;

    /// Work counters since construction.
    fn stats(&self) -> SolverStats;

    /// Set the step budget (`SolverOptions::max_steps`) of the following `integrate` calls; a
    /// caller with a budget over several calls passes what is left of it (at least 1).
    fn set_max_steps(&mut self, max_steps: usize);
}
