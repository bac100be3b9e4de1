//! `tractive compare`: overlay runs on the same plots.

use crate::atomic::ResultDir;
use crate::error::CliError;
use crate::stdout::outln;
use crate::table::SignalTable;
use std::path::{Path, PathBuf};

/// Read each run's timeseries.csv and plot them together into `out`.
pub fn compare(runs: &[PathBuf], out: &Path) -> Result<(), CliError> {
    let mut tables = Vec::new();
    for dir in runs {
        let table = SignalTable::read_csv(&dir.join("timeseries.csv"))
            .map_err(|e| CliError::Input(e.to_string()))?;
        let label = dir.file_name().map_or_else(
            || dir.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        tables.push((label, table));
    }
    let refs: Vec<(&str, &SignalTable)> = tables.iter().map(|(l, t)| (l.as_str(), t)).collect();
    let result_dir = ResultDir::create(out)?;
    let figures = crate::plot::write_figures(&refs, result_dir.path())
        .map_err(|e| CliError::Failure(format!("plots: {e}")))?;
    result_dir.commit()?;
    outln!(
        "{} comparison plot files in {}",
        figures.len(),
        out.display()
    )?;
    Ok(())
}
