//! tractive: electromechanical simulation of an electric rail vehicle pulling its train.
//!
//! The library is pure physics and simulation: no command-line handling, no plotting. Data flows
//! one way: a [`scenario::Scenario`] is validated, built into a model, integrated by the solver
//! and recorded as named signals.

pub mod compare;
pub mod contact;
pub mod control;
pub mod drive;
pub mod electric;
pub mod scenario;
pub mod sim;
pub mod study;
pub mod track;
pub mod train;
pub mod vehicle;
