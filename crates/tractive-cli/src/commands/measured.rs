//! `tractive compare RUN --measured FILE`: a run held against a measured record.

use std::io::Write;
use std::path::{Path, PathBuf};

use serde_json::json;
use tractive::compare::{align, error_metrics, ErrorMetrics, SEARCH_FRACTION};
pub use tractive::compare::{parse_mapping, Mapping};

use crate::atomic::{write_file, ResultDir};
use crate::commands::compare::{distinguishing_labels, read_run};
use crate::error::CliError;
use crate::measured_csv::read_measured;
use crate::stdout::outln;
use crate::table::SignalTable;

/// How the measured record is shifted in time onto the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shift {
    /// By the shift that best correlates the first mapped pair.
    Auto,
    /// By this many seconds.
    Given(f64),
}

/// Reads `auto` or a finite number of seconds for `--shift`.
pub fn parse_shift(text: &str) -> Result<Shift, String> {
    if text == "auto" {
        return Ok(Shift::Auto);
    }
    match text.parse::<f64>() {
        Ok(seconds) if seconds.is_finite() => Ok(Shift::Given(seconds)),
        _ => Err(format!(
            "`{text}` is neither `auto` nor a finite number of seconds"
        )),
    }
}

/// The shift applied and how it was found.
struct AppliedShift {
    /// Seconds subtracted from the measured times.
    seconds: f64,
    /// `comparison.json`'s account of it.
    account: serde_json::Value,
    /// The line printed about it.
    line: String,
}

/// Hold the run in `run` against the measured record `measured`: align it, measure the errors
/// of each mapped signal, and write `comparison.json` and the overlaid figures into `out`.
pub fn compare_measured(
    run: &Path,
    measured: &Path,
    maps: &[Mapping],
    time_column: &str,
    shift: Shift,
    out: &Path,
) -> Result<(), CliError> {
    let Some(first) = maps.first() else {
        return Err(CliError::Input(
            "--measured needs at least one --map SIM=MEASURED, e.g. --map I_t=current_A".into(),
        ));
    };
    let table = read_run(run)?;
    let series = run.join("timeseries.csv");
    let mut simulated: Vec<&[f64]> = Vec::new();
    for (index, map) in maps.iter().enumerate() {
        if map.simulated == "t" || maps[..index].iter().any(|m| m.simulated == map.simulated) {
            return Err(CliError::Input(format!(
                "--map {}={}: `{}` is the time or is mapped twice; map each signal once",
                map.simulated, map.measured, map.simulated
            )));
        }
        simulated.push(table.column(&map.simulated).ok_or_else(|| {
            CliError::Input(format!(
                "--map {}={}: {} has no simulated signal `{}`; its signals are {}",
                map.simulated,
                map.measured,
                series.display(),
                map.simulated,
                table.names.join(", ")
            ))
        })?);
    }
    let sim_t = table.column("t").unwrap_or_default();
    let wanted: Vec<&str> = maps.iter().map(|m| m.measured.as_str()).collect();
    let record = read_measured(measured, time_column, &wanted)?;
    let applied = applied_shift(
        shift,
        sim_t,
        simulated[0],
        &record.time,
        &record.columns[0],
        first,
        measured,
    )?;

    let mut rows = Vec::new();
    for ((map, sim_y), meas_y) in maps.iter().zip(&simulated).zip(&record.columns) {
        let metrics = error_metrics(sim_t, sim_y, &record.time, meas_y, applied.seconds)
            .ok_or_else(|| {
                CliError::Input(format!(
                    "{}: no overlap: the measured times {} … {} s shifted by {} s do not meet \
                     the run's {} … {} s",
                    measured.display(),
                    record.time[0],
                    record.time[record.time.len() - 1],
                    applied.seconds,
                    sim_t.first().unwrap_or(&0.0),
                    sim_t.last().unwrap_or(&0.0)
                ))
            })?;
        rows.push((map, table.unit(&map.simulated).unwrap_or("-"), metrics));
    }

    let mut names = vec!["t".to_string()];
    let mut units = vec!["s".to_string()];
    let mut columns = vec![record.time.iter().map(|t| t - applied.seconds).collect()];
    for ((map, unit, _), values) in rows.iter().zip(&record.columns) {
        names.push(map.simulated.clone());
        units.push((*unit).to_string());
        columns.push(values.clone());
    }
    let shifted = SignalTable {
        names,
        units,
        columns,
    };
    let report = json!({
        "run": run.display().to_string(),
        "measured": measured.display().to_string(),
        "time_column": time_column,
        "shift": applied.account,
        "signals": rows.iter().map(|(map, unit, m)| json!({
            "simulated": map.simulated,
            "measured": map.measured,
            "unit": unit,
            "samples": m.samples,
            "overlap_s": [m.start_s, m.end_s],
            "rms": m.rms,
            "max_abs_error": m.max_abs,
            "max_abs_error_at_s": m.max_abs_at_s,
            "nrms": m.nrms,
        })).collect::<Vec<_>>(),
    });
    let text = serde_json::to_string_pretty(&report)
        .map_err(|e| CliError::Failure(format!("comparison.json: {e}")))?;

    let labels = distinguishing_labels(&[run.to_path_buf(), PathBuf::from(measured)]);
    let runs = [(labels[0].as_str(), &table), (labels[1].as_str(), &shifted)];
    let result_dir = ResultDir::create(out)?;
    let json_path = result_dir.path().join("comparison.json");
    write_file(&json_path, |w| w.write_all(text.as_bytes()))
        .map_err(|e| CliError::Failure(format!("comparison.json: {e}")))?;
    let figures = crate::plot::write_figures(&runs, result_dir.path())
        .map_err(|e| CliError::Failure(format!("plots: {e}")))?;
    result_dir.commit()?;

    outln!("{}", applied.line)?;
    print_table(&rows)?;
    outln!(
        "comparison.json and {} plot files in {}",
        figures.len(),
        out.display()
    )
}

/// The shift given, or the one found by [`align`] on the first mapped pair; a best shift at
/// the edge of the range searched is warned of on standard error.
fn applied_shift(
    shift: Shift,
    sim_t: &[f64],
    sim_y: &[f64],
    meas_t: &[f64],
    meas_y: &[f64],
    first: &Mapping,
    measured: &Path,
) -> Result<AppliedShift, CliError> {
    if let Shift::Given(seconds) = shift {
        return Ok(AppliedShift {
            seconds,
            account: json!({ "method": "given", "seconds": seconds }),
            line: format!("shift {seconds} s (given): measured time − shift = simulated time"),
        });
    }
    let found = align(sim_t, sim_y, meas_t, meas_y).map_err(|e| {
        CliError::Input(format!(
            "--shift auto: {}: column `{}` against the simulated `{}`: {e}",
            measured.display(),
            first.measured,
            first.simulated
        ))
    })?;
    if found.at_limit {
        // A warning that cannot be written leaves nothing else to do.
        let _ = writeln!(
            std::io::stderr(),
            "warning: the best shift, {:.3} s, is at the edge of the range searched (±{:.3} s, \
             {} % of the overlap); the true one may lie beyond: give it with --shift SECONDS",
            found.shift_s,
            found.search_s,
            SEARCH_FRACTION * 100.0
        );
    }
    Ok(AppliedShift {
        seconds: found.shift_s,
        account: json!({
            "method": "auto",
            "seconds": found.shift_s,
            "signal": first.simulated,
            "measured_column": first.measured,
            "correlation": found.correlation,
            "grid_step_s": found.step_s,
            "searched_s": [-found.search_s, found.search_s],
            "at_limit": found.at_limit,
        }),
        line: format!(
            "shift {:.4} s (auto: cross-correlation of {} with {}, r = {:.4}, searched ±{:.3} s \
             on a {} s grid): measured time − shift = simulated time",
            found.shift_s,
            first.simulated,
            first.measured,
            found.correlation,
            found.search_s,
            found.step_s
        ),
    })
}

/// Prints one row of errors per mapped signal.
fn print_table(rows: &[(&Mapping, &str, ErrorMetrics)]) -> Result<(), CliError> {
    outln!(
        "{:<12} {:<14} {:<6} {:>7} {:>12} {:>12} {:>9} {:>8}",
        "signal",
        "measured",
        "unit",
        "samples",
        "RMS",
        "max |error|",
        "at [s]",
        "NRMS"
    )?;
    for (map, unit, m) in rows {
        let nrms = m
            .nrms
            .map_or_else(|| "-".to_string(), |n| format!("{:.2} %", 100.0 * n));
        outln!(
            "{:<12} {:<14} {:<6} {:>7} {:>12.4} {:>12.4} {:>9.3} {:>8}",
            map.simulated,
            map.measured,
            unit,
            m.samples,
            m.rms,
            m.max_abs,
            m.max_abs_at_s,
            nrms
        )?;
    }
    Ok(())
}
