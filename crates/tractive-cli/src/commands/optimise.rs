//! `tractive optimise`: search one to three scenario values for the best metric under
//! constraints, and write the optimum, its constraint values and the path of the search.

use crate::atomic::{csv_text, write_text, ResultDir};
use crate::error::CliError;
use crate::stdout::{outln, print_columns};
use std::path::Path;
use tractive::study::{Cell, Optimisation};

/// Check the study, search, write `optimum.json`, `search.csv` and the optimum's
/// `scenario.toml` into `out`, and print the path and the optimum.
pub fn optimise(study_path: &Path, out: &Path, quiet: bool) -> Result<(), CliError> {
    let study = Optimisation::load(study_path).map_err(|e| CliError::Input(e.to_string()))?;
    // No temporary result during the search: a signal ends the program at once.
    let searched = study.run().map_err(|e| CliError::Failure(e.to_string()))?;
    let result_dir = ResultDir::create(out)?;
    let dir = result_dir.path();
    let (columns, rows) = study.path_table(&searched);
    write_text(
        &dir.join("search.csv"),
        &csv_text(
            "search.csv",
            &columns,
            rows.iter().map(|row| row.iter().map(Cell::to_string)),
        )?,
    )?;
    let report = study.report(&searched);
    let json = serde_json::to_string_pretty(&report)
        .map_err(|e| CliError::Failure(format!("optimum.json: {e}")))?;
    write_text(&dir.join("optimum.json"), &(json + "\n"))?;
    let best = searched.best.map(|b| &searched.path[b]);
    if let Some(scenario) = best.and_then(|p| p.detail.scenario_toml.as_ref()) {
        write_text(&dir.join("scenario.toml"), scenario)?;
    }
    result_dir.commit()?;

    if !quiet {
        print_path(&columns, &rows)?;
        outln!(
            "{}: {} runs, {}",
            report.method,
            report.runs,
            report.stopped
        )?;
    }
    let Some(point) = best else {
        return Err(CliError::Failure(format!(
            "no run met every constraint ({} runs, see search.csv in {})",
            report.runs,
            out.display()
        )));
    };
    if !quiet {
        let values: Vec<String> = point.detail.overrides.clone();
        outln!(
            "optimum (run {}): {} gives {} = {}",
            report.run.unwrap_or_default(),
            values.join(", "),
            report.objective.metric,
            short(report.objective.value)
        )?;
        for c in &report.constraints {
            let from = c.bound_from.map_or(String::new(), |p| format!(" ({p})"));
            outln!(
                "  {} = {} {} {}{from}: met",
                c.metric,
                short(c.value),
                c.relation,
                short(c.bound)
            )?;
        }
        outln!(
            "Results in {}: optimum.json, search.csv, scenario.toml",
            out.display()
        )?;
    }
    Ok(())
}

/// The path of the search on the terminal, the error column left out.
fn print_path(columns: &[String], rows: &[Vec<Cell>]) -> Result<(), CliError> {
    let shown = columns.len() - 1;
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|row| {
            row[..shown]
                .iter()
                .map(|cell| match cell {
                    Cell::Number(x) => short(Some(*x)),
                    Cell::Text(text) => text.clone(),
                    Cell::Empty => "-".into(),
                })
                .collect()
        })
        .collect();
    print_columns(&columns[..shown], &cells)
}

/// A number to at most four decimals (a failed run's cost in scientific notation), `-` for none.
fn short(x: Option<f64>) -> String {
    match x {
        None => "-".into(),
        Some(x) if x.abs() >= 1e9 => format!("{x:e}"),
        Some(x) => format!("{x:.4}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string(),
    }
}
