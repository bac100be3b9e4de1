//! Every line a command prints goes through here, so that a closed pipe ends the program
//! quietly and any other write failure is reported instead of panicking.

use std::fmt;
use std::io::{self, Write};

use crate::error::CliError;

/// Write formatted text to standard output.
pub fn print(text: fmt::Arguments<'_>) -> Result<(), CliError> {
    io::stdout().lock().write_fmt(text).map_err(classify)
}

/// Push out what is still buffered; called once before the program ends.
pub fn flush() -> Result<(), CliError> {
    io::stdout().lock().flush().map_err(classify)
}

fn classify(error: io::Error) -> CliError {
    if error.kind() == io::ErrorKind::BrokenPipe {
        CliError::StdoutClosed
    } else {
        CliError::Stdout(error)
    }
}

/// `print!` through [`print`]: evaluates to `Result<(), CliError>`.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::stdout::print(format_args!($($arg)*))
    };
}

/// `println!` through [`print`]: evaluates to `Result<(), CliError>`.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::stdout::print(format_args!("{}\n", format_args!($($arg)*)))
    };
}

pub(crate) use {out, outln};

/// Print `headings` and each row of `cells` right-aligned, each column as wide as its widest entry.
pub fn print_columns<H: AsRef<str>>(headings: &[H], cells: &[Vec<String>]) -> Result<(), CliError> {
    let widths: Vec<usize> = headings
        .iter()
        .enumerate()
        .map(|(j, h)| {
            cells
                .iter()
                .map(|row| row[j].chars().count())
                .chain([h.as_ref().chars().count()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |fields: &[String]| {
        fields
            .iter()
            .zip(&widths)
            .map(|(f, w)| format!("{f:>w$}"))
            .collect::<Vec<_>>()
            .join("  ")
    };
    let headings: Vec<String> = headings.iter().map(|h| h.as_ref().to_string()).collect();
    outln!("{}", line(&headings))?;
    for row in cells {
        outln!("{}", line(row))?;
    }
    Ok(())
}
