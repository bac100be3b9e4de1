//! `tractive compare`: overlay runs on the same plots.

use crate::error::CliError;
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
    crate::error::create_output_dir(out)?;
    let figures = crate::plot::write_figures(&refs, out)
        .map_err(|e| CliError::Failure(format!("plots: {e}")))?;
    println!(
        "{} comparison plot files in {}",
        figures.len(),
        out.display()
    );
    Ok(())
}
