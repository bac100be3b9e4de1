//! `tractive calibrate STUDY --measured FILE`: fit scenario values to a measured record, and
//! write the fitted values with their standard errors and correlations, the residuals and the
//! calibrated scenario.

use std::path::Path;

use tractive::compare::Mapping;
use tractive::study::calibrate::{Calibration, Fit, DEFAULT_TIME_COLUMN};

use crate::atomic::{csv_text, write_text, ResultDir};
use crate::error::CliError;
use crate::measured_csv::read_measured;
use crate::stdout::{outln, print_columns};

/// What the command line gives beside the study file.
pub struct Options<'a> {
    /// The measured record.
    pub measured: &'a Path,
    /// `--map` pairs; empty for the study file's.
    pub maps: &'a [Mapping],
    /// `--time-column`; `None` for the study file's, else `t_s`.
    pub time_column: Option<&'a str>,
    /// The result directory.
    pub out: &'a Path,
    /// No table on the terminal.
    pub quiet: bool,
}

/// Check the study and the measured record, fit, write `calibration.json`, `residuals.csv` and
/// `calibrated.toml` into `out`, and print the fitted values.
pub fn calibrate(study_path: &Path, options: &Options<'_>) -> Result<(), CliError> {
    let mut calibration =
        Calibration::load(study_path).map_err(|e| CliError::Input(e.to_string()))?;
    if !options.maps.is_empty() || calibration.maps.is_empty() {
        calibration
            .set_maps(options.maps.to_vec())
            .map_err(|e| match options.maps {
                [] => CliError::Input(format!("{}: {e}", study_path.display())),
                _ => CliError::Input(format!("--map {e}")),
            })?;
    }
    let time_column = options
        .time_column
        .or(calibration.time_column.as_deref())
        .unwrap_or(DEFAULT_TIME_COLUMN);
    let wanted: Vec<&str> = calibration
        .maps
        .iter()
        .map(|m| m.measured.as_str())
        .collect();
    let record = read_measured(options.measured, time_column, &wanted)?;
    let traces = calibration
        .traces(&record.time, &record.columns)
        .map_err(|e| CliError::Input(format!("{}: {e}", options.measured.display())))?;
    let fit = calibration
        .fit(&traces)
        .map_err(|e| CliError::Failure(e.to_string()))?;
    let calibrated = calibration
        .calibrated_toml(&fit)
        .map_err(|e| CliError::Failure(format!("calibrated.toml: {e}")))?;
    let json = serde_json::to_string_pretty(&fit)
        .map_err(|e| CliError::Failure(format!("calibration.json: {e}")))?;

    let result_dir = ResultDir::create(options.out)?;
    let dir = result_dir.path();
    write_text(&dir.join("calibration.json"), &(json + "\n"))?;
    write_text(
        &dir.join("residuals.csv"),
        &residuals_csv(&fit, &traces.measured)?,
    )?;
    write_text(&dir.join("calibrated.toml"), &calibrated)?;
    result_dir.commit()?;

    if !options.quiet {
        print_fit(&fit)?;
        outln!(
            "Results in {}: calibration.json, residuals.csv, calibrated.toml",
            options.out.display()
        )?;
    }
    Ok(())
}

/// `residuals.csv`: the time, then per signal its measured and simulated values and the
/// residual `simulated − measured`, in the signal's unit.
fn residuals_csv(fit: &Fit, measured: &[Vec<f64>]) -> Result<String, CliError> {
    let mut titles = vec!["t [s]".to_string()];
    for s in &fit.signals {
        for part in ["measured", "simulated", "residual"] {
            titles.push(format!("{}_{part} [{}]", s.simulated, s.unit));
        }
    }
    let rows = fit.time.iter().enumerate().map(|(j, t)| {
        let mut row = vec![t.to_string()];
        for (sim, meas) in fit.simulated.iter().zip(measured) {
            row.extend([meas[j], sim[j], sim[j] - meas[j]].map(|v| v.to_string()));
        }
        row
    });
    csv_text("residuals.csv", &titles, rows)
}

/// The fitted values, their standard errors and correlations, and the residuals per signal.
fn print_fit(fit: &Fit) -> Result<(), CliError> {
    let rows: Vec<Vec<String>> = fit
        .parameters
        .iter()
        .map(|p| {
            let (value, error, relative) = match (p.value, p.standard_error) {
                (Some(v), Some(e)) => (
                    format!("{v:.6e}"),
                    format!("{e:.3e}"),
                    format!("{:.2} %", 100.0 * e / v.abs()),
                ),
                _ => ("unidentifiable".into(), "-".into(), "-".into()),
            };
            let note = if p.at_bound { "at a bound" } else { "" };
            vec![
                p.path.clone(),
                format!("{:.6e}", p.start),
                value,
                error,
                relative,
                note.into(),
            ]
        })
        .collect();
    print_columns(
        &["parameter", "start", "fitted", "std error", "relative", ""],
        &rows,
    )?;
    if !fit.unidentifiable.is_empty() {
        outln!(
            "unidentifiable (the measured signals do not determine them; kept at the base \
             scenario's value in calibrated.toml): {}",
            fit.unidentifiable.join(", ")
        )?;
    }
    if fit.parameters.len() > 1 {
        outln!("correlations:")?;
        let headings: Vec<String> = std::iter::once(String::new())
            .chain((1..=fit.parameters.len()).map(|i| format!("[{i}]")))
            .collect();
        let rows: Vec<Vec<String>> = fit
            .parameters
            .iter()
            .zip(&fit.correlation)
            .enumerate()
            .map(|(i, (p, row))| {
                std::iter::once(format!("[{}] {}", i + 1, p.path))
                    .chain(
                        row.iter()
                            .map(|r| r.map_or_else(|| "-".into(), |r| format!("{r:+.3}"))),
                    )
                    .collect()
            })
            .collect();
        print_columns(&headings, &rows)?;
    }
    let rows: Vec<Vec<String>> = fit
        .signals
        .iter()
        .map(|s| {
            vec![
                s.simulated.clone(),
                s.measured.clone(),
                s.unit.to_string(),
                s.samples.to_string(),
                format!("{:.4}", s.residual_rms),
                format!("{:.4}", s.scale),
                format!("{:.3} %", 100.0 * s.residual_rms / s.scale),
            ]
        })
        .collect();
    print_columns(
        &[
            "signal",
            "measured",
            "unit",
            "samples",
            "residual RMS",
            "scale (RMS)",
            "RMS / scale",
        ],
        &rows,
    )?;
    outln!(
        "{}: {} runs, stopped: {}; s² = {:.4e} with {} degrees of freedom",
        fit.method,
        fit.runs,
        fit.stopped,
        fit.residual_variance,
        fit.degrees_of_freedom
    )
}
