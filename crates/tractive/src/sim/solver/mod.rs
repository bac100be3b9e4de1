//! Stiff ODE integrator with error control, dense output and event location.
//!
//! The method is ROS34PW2, a linearly implicit Rosenbrock-W method of order 3 (Rang &
//! Angermann 2005): L-stable for the stiff creep and circuit modes, cheap for small dense
//! systems with an inexpensive right-hand side, and tolerant of an old Jacobian, which is
//! therefore reused across steps. Integration runs from event to event: [`Solver::integrate`]
//! stops exactly at the first event (or at `t_stop`), the caller changes the model and maps the
//! state, and calls it again.

mod colouring;
mod dense_output;
#[cfg(feature = "diffsol")]
mod diffsol_bdf;
mod error;
mod event_location;
mod integrator;
mod jacobian;
mod kinematic;
mod lu;
mod method;
mod observer;
mod options;
mod output_clock;
mod sparsity;
mod stats;
mod step_control;
mod structure;
mod system;
mod tableau;
pub mod test_problems;

#[cfg(test)]
mod tests;

pub use colouring::Colouring;
#[cfg(feature = "diffsol")]
pub use diffsol_bdf::DiffsolBdf;
pub use error::SolverError;
pub use integrator::Integrator;
pub use method::{Solver, StopReason};
pub use observer::{NoObserver, Observer};
pub use options::{JacobianReuse, SolverOptions};
pub use output_clock::OutputClock;
pub use sparsity::Sparsity;
pub use stats::SolverStats;
pub use system::{EventFunctions, NoEvents, OdeSystem};
