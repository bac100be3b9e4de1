//! `tractive sweep`: run every case of a study (or one share of them, `--shard I/N`) and write
//! the results table, each case's scenario and summary, the resolved study and the plots.

use crate::atomic::{csv_text, write_text, ResultDir};
use crate::error::CliError;
use crate::progress::CaseProgress;
use crate::stdout::{outln, print_columns};
use std::collections::HashMap;
use std::io::{self, Write};
use std::path::Path;
use std::time::Instant;
use tractive::study::resume::{case_key, Journal};
use tractive::study::{CaseResult, CaseStatus, Cell, Shard, Study, StudyTable};

/// The journal of finished cases inside `--out`, for `--resume`.
pub const JOURNAL: &str = ".sweep-journal";

/// Short headings of the default metrics (`tractive::study::DEFAULT_METRICS`).
const HEADINGS: [(&str, &str); 4] = [
    ("time_to_80_kmh_s", "to 80 km/h [s]"),
    ("peak_main_current_a", "peak I [A]"),
    ("energy_from_line_mj", "E line [MJ]"),
    ("final_speed_kmh", "v end [km/h]"),
];

/// The heading of `metric` in tables and plots: a short one for the default metrics, else its
/// name.
pub fn heading(metric: &str) -> &str {
    HEADINGS
        .iter()
        .find(|(name, _)| *name == metric)
        .map_or(metric, |(_, heading)| heading)
}

/// Check the study, run its cases (those of `shard` only, a spec `I/N`, when given) on `jobs`
/// threads (0: every core) and write the results.
///
/// Each finished case is recorded in `out/.sweep-journal/` as it finishes; with `resume`, the
/// cases recorded there (by the hash of their resolved scenario) are taken from it instead of
/// run, so an interrupted sweep goes on where it stopped. Without `resume` the journal starts
/// afresh.
pub fn sweep(
    study_path: &Path,
    out: &Path,
    jobs: usize,
    shard: Option<&str>,
    resume: bool,
    quiet: bool,
) -> Result<(), CliError> {
    let shard = shard
        .map(str::parse::<Shard>)
        .transpose()
        .map_err(|e| CliError::Input(format!("--shard {e}")))?;
    let study = Study::load(study_path).map_err(|e| CliError::Input(e.to_string()))?;
    let study = match shard {
        Some(shard) => study.shard(shard),
        None => study,
    };
    let journal = Journal::new(&out.join(JOURNAL));
    let journal_error =
        |e: io::Error| CliError::Failure(format!("{}: {e}", out.join(JOURNAL).display()));
    let mut done = if resume {
        journal.recorded_cases(&study.cases)
    } else {
        journal.clear().map_err(journal_error)?;
        HashMap::new()
    };
    let result_dir = ResultDir::create(out)?;
    let dir = result_dir.path();
    let remaining = Study {
        cases: study
            .cases
            .iter()
            .filter(|c| !done.contains_key(&c.number))
            .cloned()
            .collect(),
        ..study.clone()
    };
    let progress = CaseProgress::new(remaining.cases.len(), quiet);
    let started = Instant::now();
    let keys: HashMap<usize, String> = remaining
        .cases
        .iter()
        .filter_map(|c| Some((c.number, case_key(c)?)))
        .collect();
    let ran = remaining
        .run(jobs, &|result| {
            if let Some(key) = keys.get(&result.number) {
                if let Err(e) = journal.record(key, result) {
                    writeln!(
                        io::stderr(),
                        "warning: case {}: not recorded for --resume: {e}",
                        result.number
                    )
                    .ok();
                }
            }
            progress.case_done();
            crate::interrupt::checkpoint();
        })
        .map_err(|e| CliError::Failure(e.to_string()))?;
    let wall = started.elapsed();
    progress.finish();
    let resumed = done.len();
    for result in ran {
        done.insert(result.number, result);
    }
    let results: Vec<CaseResult> = study
        .cases
        .iter()
        .filter_map(|c| done.remove(&c.number))
        .collect();

    let table = StudyTable::of(&study, &results);
    write_cases(&study, &results, &dir.join("cases"))?;
    let figures = write_table(&study, &table, dir)?;
    result_dir.commit()?;

    let ok = results
        .iter()
        .filter(|r| r.status == CaseStatus::Ok)
        .count();
    if !quiet {
        print_table(&study, &table)?;
        if resume {
            outln!(
                "{resumed} of {} cases taken from {JOURNAL}, {} run",
                results.len(),
                results.len() - resumed
            )?;
        }
        outln!(
            "{ok} of {} cases ok in {:.1} s. Results in {}: study.csv, study.toml, cases/, {} plot files",
            results.len(),
            wall.as_secs_f64(),
            out.display(),
            figures
        )?;
    }
    for failed in results.iter().filter(|r| r.status == CaseStatus::Failed) {
        let error = failed.error.as_deref().unwrap_or_default();
        writeln!(io::stderr(), "case {}: failed: {error}", failed.number).ok();
    }
    if ok == 0 && !results.is_empty() {
        return Err(CliError::Failure(
            "every case of the study failed (see study.csv)".into(),
        ));
    }
    Ok(())
}

/// `study.csv` (and `study.parquet` in builds with Parquet support), `study.toml` and the
/// plots of `table` into `dir`; the number of plot files.
pub fn write_table(study: &Study, table: &StudyTable, dir: &Path) -> Result<usize, CliError> {
    write_text(&dir.join("study.csv"), &study_csv(table)?)?;
    #[cfg(feature = "parquet")]
    crate::parquet_rows::write_study(&dir.join("study.parquet"), table)
        .map_err(|e| CliError::Failure(format!("cannot write {e}")))?;
    write_text(&dir.join("study.toml"), &study.resolved_toml())?;
    let plots = dir.join("plots");
    let plot_error = |e: crate::plot::PlotError| CliError::Failure(format!("plots: {e}"));
    let mut figures = crate::plot::write_sweep_figures(study, table, &plots).map_err(plot_error)?;
    figures.extend(crate::plot::write_heat_maps(study, table, &plots).map_err(plot_error)?);
    Ok(figures.len())
}

/// The results table as CSV.
fn study_csv(table: &StudyTable) -> Result<String, CliError> {
    let rows = table.rows.iter().map(|row| row.iter().map(Cell::to_string));
    csv_text("study.csv", &table.columns, rows)
}

/// `cases/NNNN/`: the resolved `scenario.toml`, the `summary.json`, and `error.txt` for a
/// failed case.
fn write_cases(study: &Study, results: &[CaseResult], dir: &Path) -> Result<(), CliError> {
    for (case, result) in study.cases.iter().zip(results) {
        let case_dir = dir.join(format!("{:04}", case.number));
        std::fs::create_dir_all(&case_dir)
            .map_err(|e| CliError::Failure(format!("cannot create {}: {e}", case_dir.display())))?;
        if let Ok(scenario) = &case.scenario {
            write_text(&case_dir.join("scenario.toml"), &scenario.to_toml())?;
        }
        if let Some(summary) = &result.summary {
            let json = serde_json::to_string_pretty(summary)
                .map_err(|e| CliError::Failure(format!("summary.json: {e}")))?;
            write_text(&case_dir.join("summary.json"), &(json + "\n"))?;
        }
        if let Some(error) = &result.error {
            write_text(&case_dir.join("error.txt"), &format!("{error}\n"))?;
        }
    }
    Ok(())
}

/// A short table: case, varied inputs, status and the study's metrics.
pub fn print_table(study: &Study, table: &StudyTable) -> Result<(), CliError> {
    let varied = study.varied_paths();
    let mut wanted: Vec<&str> = vec!["case"];
    wanted.extend(&varied);
    wanted.push("status");
    wanted.extend(study.metrics.iter().map(String::as_str));
    let headings: Vec<&str> = wanted.iter().map(|name| heading(name)).collect();
    let indices: Vec<Option<usize>> = wanted
        .iter()
        .map(|name| table.columns.iter().position(|c| c == name))
        .collect();
    let cells: Vec<Vec<String>> = table
        .rows
        .iter()
        .map(|row| {
            indices
                .iter()
                .map(|i| i.map_or(String::new(), |i| short(&row[i])))
                .collect()
        })
        .collect();
    print_columns(&headings, &cells)
}

/// A cell for the terminal: numbers to at most four decimals, `-` for none.
fn short(cell: &Cell) -> String {
    match cell {
        Cell::Number(x) if x.fract() == 0.0 && x.abs() < 1e9 => format!("{x}"),
        Cell::Number(x) => format!("{x:.4}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string(),
        Cell::Text(text) => text.clone(),
        Cell::Empty => "-".to_string(),
    }
}
