//! Command errors and the exit code each one ends the program with.

use std::io;

/// A failed command.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The user's input is unusable: an option, a scenario value, an input file (exit code 2).
    #[error("{0}")]
    Input(String),
    /// The work failed: the solver, or writing a result (exit code 1).
    #[error("{0}")]
    Failure(String),
    /// Standard output could not be written, e.g. on a full disk (exit code 1).
    #[error("cannot write to standard output: {0}")]
    Stdout(io::Error),
    /// The reader of standard output went away (a closed pipe): the program ends quietly with
    /// exit code 0, as Unix tools do.
    #[error("standard output was closed")]
    StdoutClosed,
}

impl CliError {
    /// Process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Failure(_) | CliError::Stdout(_) => 1,
            CliError::StdoutClosed => 0,
        }
    }
}
