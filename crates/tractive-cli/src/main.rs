//! Temporary driver for the table and plot modules (the lead's CLI replaces it):
//! `tractive plot OUT_DIR TABLE.csv...` and `tractive recode IN.csv OUT.csv`.

mod atomic;
mod plot;
mod table;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use table::SignalTable;

fn run(args: &[String]) -> Result<(), String> {
    match args {
        [command, out_dir, tables @ ..] if command == "plot" && !tables.is_empty() => {
            let loaded = tables
                .iter()
                .map(|t| SignalTable::read_csv(Path::new(t)).map_err(|e| e.to_string()))
                .collect::<Result<Vec<_>, _>>()?;
            let labels: Vec<String> = tables.iter().map(|t| run_label(Path::new(t))).collect();
            let runs: Vec<(&str, &SignalTable)> =
                labels.iter().map(String::as_str).zip(&loaded).collect();
            let written =
                plot::write_figures(&runs, &PathBuf::from(out_dir)).map_err(|e| e.to_string())?;
            for path in written {
                println!("{}", path.display());
            }
            Ok(())
        }
        [command, input, output] if command == "recode" => {
            let table = SignalTable::read_csv(Path::new(input)).map_err(|e| e.to_string())?;
            table
                .write_csv(Path::new(output))
                .map_err(|e| e.to_string())
        }
        _ => {
            Err("usage: tractive plot OUT_DIR TABLE.csv... | tractive recode IN.csv OUT.csv".into())
        }
    }
}

/// The label of a run: the name of the directory holding its table.
fn run_label(table: &Path) -> String {
    table.parent().and_then(Path::file_name).map_or_else(
        || table.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
