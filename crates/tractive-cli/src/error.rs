//! Command errors: bad input (exit code 2) or a failure while working (exit code 1).

use std::fmt;

/// A failed command.
#[derive(Debug)]
pub enum CliError {
    /// The user's input is unusable: scenario, file, argument.
    Input(String),
    /// The work failed: solver, output files.
    Failure(String),
}

impl CliError {
    /// Process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Failure(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Input(m) | CliError::Failure(m) => f.write_str(m),
        }
    }
}

/// Create the output directory given with `--out`; failing that is bad input (exit code 2).
pub fn create_output_dir(path: &std::path::Path) -> Result<(), CliError> {
    std::fs::create_dir_all(path).map_err(|e| {
        CliError::Input(format!(
            "--out {}: cannot create the directory: {e}",
            path.display()
        ))
    })
}
