//! One module per subcommand.

pub mod calibrate;
pub mod compare;
pub mod contact;
pub mod measured;
pub mod motor;
pub mod optimise;
pub mod report;
pub mod run;
pub mod signals;
pub mod sweep;
pub mod sweep_merge;
