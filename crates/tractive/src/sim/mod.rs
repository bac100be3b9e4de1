//! Simulation engine: state layout, model assembly, solver, events, recorder.
pub mod solver;
