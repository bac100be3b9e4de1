//! `tractive sweep merge`: join the results of a study's shares (`tractive sweep --shard I/N`,
//! each in its own directory) into the results one run of the whole study writes.

use super::sweep::{print_table, write_table};
use crate::atomic::ResultDir;
use crate::error::CliError;
use crate::stdout::outln;
use std::path::Path;
use tractive::study::{CaseStatus, Cell, Study, StudyTable, TablePart};

/// Read every share in `dirs`, check that they are shares of one study, and write the joined
/// results into `out`: `study.csv`, `study.toml`, `cases/` and the plots.
pub fn merge(dirs: &[impl AsRef<Path>], out: &Path, quiet: bool) -> Result<(), CliError> {
    let first = dirs[0].as_ref();
    let study_file = first.join("study.toml");
    let study_text = read(&study_file)?;
    let study = Study::from_text(&study_file.display().to_string(), &study_text, first)
        .map_err(|e| CliError::Input(e.to_string()))?;
    let mut parts = Vec::new();
    for dir in dirs {
        let dir = dir.as_ref();
        let own = dir.join("study.toml");
        if read(&own)? != study_text {
            return Err(CliError::Input(format!(
                "{}: a different study from {}; merge only the shares of one study",
                own.display(),
                study_file.display()
            )));
        }
        parts.push(read_part(&dir.join("study.csv"))?);
    }
    let table = StudyTable::merge(&study, &parts).map_err(|e| CliError::Input(e.to_string()))?;

    let result_dir = ResultDir::create(out)?;
    let cases = result_dir.path().join("cases");
    for dir in dirs {
        copy_cases(&dir.as_ref().join("cases"), &cases)?;
    }
    let figures = write_table(&study, &table, result_dir.path())?;
    result_dir.commit()?;
    if !quiet {
        print_table(&study, &table)?;
        let ok = table
            .rows
            .iter()
            .filter(|row| row.contains(&Cell::Text(CaseStatus::Ok.as_str().into())))
            .count();
        outln!(
            "{ok} of {} cases ok, from {} shares. Results in {}: study.csv, study.toml, cases/, \
             {figures} plot files",
            table.rows.len(),
            dirs.len(),
            out.display()
        )?;
    }
    Ok(())
}

fn read(path: &Path) -> Result<String, CliError> {
    std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("cannot read {}: {e}", path.display())))
}

/// A share's `study.csv` as a table part.
fn read_part(path: &Path) -> Result<TablePart, CliError> {
    let fail = |e: csv::Error| CliError::Input(format!("{}: {e}", path.display()));
    let text = read(path)?;
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let columns = reader
        .headers()
        .map_err(fail)?
        .iter()
        .map(String::from)
        .collect();
    let rows = reader
        .records()
        .map(|record| record.map(|r| r.iter().map(String::from).collect()))
        .collect::<Result<Vec<Vec<String>>, csv::Error>>()
        .map_err(fail)?;
    Ok(TablePart {
        origin: path.display().to_string(),
        columns,
        rows,
    })
}

/// Copy each case directory of a share (`cases/NNNN/` with its files) into `into`.
fn copy_cases(from: &Path, into: &Path) -> Result<(), CliError> {
    let failure = |path: &Path, e: std::io::Error| {
        CliError::Failure(format!("cannot copy {}: {e}", path.display()))
    };
    let entries = std::fs::read_dir(from).map_err(|e| failure(from, e))?;
    for entry in entries {
        let case = entry.map_err(|e| failure(from, e))?.path();
        let target = into.join(case.file_name().unwrap_or_default());
        std::fs::create_dir_all(&target).map_err(|e| failure(&target, e))?;
        for file in std::fs::read_dir(&case).map_err(|e| failure(&case, e))? {
            let file = file.map_err(|e| failure(&case, e))?.path();
            let name = file.file_name().unwrap_or_default();
            std::fs::copy(&file, target.join(name)).map_err(|e| failure(&file, e))?;
        }
    }
    Ok(())
}
