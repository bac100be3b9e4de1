//! Simulation engine: components and their assembly into a system, controller events, solver,
//! recorder and summary.

mod assembly;
pub mod component;
pub mod components;
pub mod dependencies;
pub mod dwell;
pub mod findings;
pub mod ledger;
pub mod partials;
pub mod ports;
mod recorder;
pub mod recording;
pub mod run;
pub mod running_limits;
pub mod signals;
pub mod sink;
pub mod solver;
pub mod states;
pub mod summary;
pub mod system;
#[cfg(test)]
mod system_tests;
pub mod tracker;

pub use findings::Findings;
pub use recording::Recording;
pub use run::{
    recorded_signals, simulate, simulate_into, EventKind, LoggedEvent, SimError, Simulation,
};
pub use signals::{Signal, SignalSet};
pub use sink::RowSink;
pub use system::{BuildError, System};
