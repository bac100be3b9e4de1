//! Report pages: one self-contained HTML file (figures inline, nothing fetched) for a run or a
//! study directory. [`page`] is the skeleton and the escaping, [`run`] and [`study`] the
//! sections of each kind, [`figures`] the embedded images.

mod base64;
mod figures;
mod json;
mod metrics;
mod numbers;
mod page;
pub mod run;
pub mod study;
mod table;

use crate::error::CliError;
use std::path::Path;

/// The text of the file `path`; a missing or unreadable file is bad input named by its path.
fn read_text(path: &Path) -> Result<String, CliError> {
    std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("{}: cannot read: {e}", path.display())))
}
