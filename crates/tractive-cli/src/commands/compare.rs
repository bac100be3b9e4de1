//! `tractive compare`: overlay runs on the same plots.

use crate::atomic::ResultDir;
use crate::error::CliError;
use crate::stdout::outln;
use crate::table::SignalTable;
use std::io::Write;
use std::path::{Component, Path, PathBuf};

/// Read each run's timeseries.csv and plot them together into `out`.
///
/// A time series without samples or without the time column is refused; one that lacks signals
/// another run has is plotted with a warning on standard error naming what is missing.
pub fn compare(runs: &[PathBuf], out: &Path) -> Result<(), CliError> {
    let tables = runs
        .iter()
        .map(|dir| read_run(dir))
        .collect::<Result<Vec<_>, _>>()?;
    warn_of_missing_signals(runs, &tables);
    let labels = distinguishing_labels(runs);
    let refs: Vec<(&str, &SignalTable)> = labels.iter().map(String::as_str).zip(&tables).collect();
    let result_dir = ResultDir::create(out)?;
    let figures = crate::plot::write_figures(&refs, result_dir.path())
        .map_err(|e| CliError::Failure(format!("plots: {e}")))?;
    result_dir.commit()?;
    outln!(
        "{} comparison plot files in {}",
        figures.len(),
        out.display()
    )
}

/// The time series of the run in `dir`; one without samples or without the time column is
/// refused.
pub fn read_run(dir: &Path) -> Result<SignalTable, CliError> {
    let path = dir.join("timeseries.csv");
    let table = SignalTable::read_csv(&path).map_err(|e| CliError::Input(e.to_string()))?;
    if table.column("t").is_none() {
        return Err(CliError::Input(format!(
            "{}: no time column `t [s]`: not the time series of a run",
            path.display()
        )));
    }
    if table.columns.first().is_none_or(Vec::is_empty) {
        return Err(CliError::Input(format!(
            "{}: no samples, only the title row: nothing to compare",
            path.display()
        )));
    }
    Ok(table)
}

/// For each run that lacks signals another run has, a warning on standard error: its curves
/// are missing from the figures of those signals.
fn warn_of_missing_signals(runs: &[PathBuf], tables: &[SignalTable]) {
    let mut all: Vec<&str> = Vec::new();
    for name in tables.iter().flat_map(|t| &t.names) {
        if !all.contains(&name.as_str()) {
            all.push(name);
        }
    }
    for (dir, table) in runs.iter().zip(tables) {
        let missing: Vec<&str> = all
            .iter()
            .copied()
            .filter(|name| table.column(name).is_none())
            .collect();
        if !missing.is_empty() {
            // A warning that cannot be written leaves nothing else to do.
            let _ = writeln!(
                std::io::stderr(),
                "warning: {} has {} of the {} signals of the runs compared; its curves are \
                 missing where the figures show {}",
                dir.join("timeseries.csv").display(),
                all.len() - missing.len(),
                all.len(),
                missing.join(", ")
            );
        }
    }
}

/// A label per run: the shortest end of its path that no other run's path ends with (`A/run`
/// and `B/run` for two directories called `run`); the same path given twice is numbered.
pub fn distinguishing_labels(runs: &[PathBuf]) -> Vec<String> {
    let parts: Vec<Vec<String>> = runs
        .iter()
        .map(|dir| {
            dir.components()
                .filter(|c| !matches!(c, Component::CurDir))
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect()
        })
        .collect();
    let suffix = |index: usize, length: usize| {
        let all = &parts[index];
        all[all.len().saturating_sub(length)..].to_vec()
    };
    let shortest: Vec<String> = parts
        .iter()
        .enumerate()
        .map(|(index, own)| {
            let distinct_at = (1..=own.len()).find(|&length| {
                (0..parts.len())
                    .filter(|&other| other != index)
                    .all(|other| suffix(other, length) != suffix(index, length))
            });
            let label = suffix(index, distinct_at.unwrap_or(own.len())).join("/");
            if label.is_empty() {
                runs[index].display().to_string()
            } else {
                label
            }
        })
        .collect();
    shortest
        .iter()
        .enumerate()
        .map(
            |(index, label)| match shortest[..index].iter().filter(|l| *l == label).count() {
                0 => label.clone(),
                earlier => format!("{label} ({})", earlier + 1),
            },
        )
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(paths: &[&str]) -> Vec<String> {
        let runs: Vec<PathBuf> = paths.iter().map(PathBuf::from).collect();
        distinguishing_labels(&runs)
    }

    #[test]
    fn each_run_is_labelled_by_the_shortest_end_of_its_path_no_other_shares() {
        assert_eq!(labels(&["out/slow", "out/fast"]), ["slow", "fast"]);
        assert_eq!(labels(&["A/run", "B/run"]), ["A/run", "B/run"]);
        assert_eq!(
            labels(&["x/a/run", "y/a/run", "c"]),
            ["x/a/run", "y/a/run", "c"]
        );
        assert_eq!(labels(&["run", "A/run"]), ["run", "A/run"]);
        assert_eq!(labels(&["./A/run/", "B/run"]), ["A/run", "B/run"]);
    }

    #[test]
    fn the_same_run_given_twice_is_numbered() {
        assert_eq!(
            labels(&["out", "out", "out"]),
            ["out", "out (2)", "out (3)"]
        );
        assert_eq!(labels(&[".", "."]), [".", ". (2)"]);
    }
}
