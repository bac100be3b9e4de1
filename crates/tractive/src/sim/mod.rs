//! Simulation engine: state layout, model assembly, solver, events, recorder.

pub mod layout;
pub mod model;
pub mod recording;
pub mod run;
pub mod signals;
pub mod solver;
pub mod summary;

pub use recording::Recording;
pub use run::{simulate, EventKind, LoggedEvent, SimError, Simulation};
pub use signals::{Signal, SIGNALS};
